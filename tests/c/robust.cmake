# Robustness: the random-scene stress suite, its regression scenes and the
# table-driven bad-input test of the CLI.  The CI-sized stress run (10^4 scenes) is a
# stage of .ci/run of its own (target stress_ci); ctest runs a 300-scene smoke of it.
set(_hb_rb_root ${CMAKE_CURRENT_LIST_DIR}/../..)
set(_hb_rb_stress ${_hb_rb_root}/tests/stress)

if(TARGET hyperbubble_lib)
  add_executable(hb_stress ${_hb_rb_stress}/hb_stress.c ${_hb_rb_stress}/hb_stress_gen.c)
  target_link_libraries(hb_stress PRIVATE hyperbubble_lib m)
  target_compile_options(hb_stress PRIVATE ${HB_WARNINGS})
  set_target_properties(hb_stress PROPERTIES LINKER_LANGUAGE CXX)

  set(HB_STRESS_SEED 20261213 CACHE STRING "Seed of the stress suite's scenes")
  add_test(NAME stress.smoke
           COMMAND hb_stress --seed ${HB_STRESS_SEED} --count 300 --budget-steps 400 --jobs 2
                   --tol-sample 30 --wall 180 --out ${CMAKE_CURRENT_BINARY_DIR}/stress_smoke.json)
  # scene 100 of the seed (Ogden, bsimp) alone takes ~35 CPU-s per run since the ripple rule finds
  # its 88 maxima (56 before); the timeout only guards a hang (hb_stress has --wall per scene)
  set_tests_properties(stress.smoke PROPERTIES TIMEOUT 900 LABELS stress)

  add_executable(test_stress_gen ${CMAKE_CURRENT_LIST_DIR}/test_stress_gen.c
                                 ${_hb_rb_stress}/hb_stress_gen.c)
  target_link_libraries(test_stress_gen PRIVATE hyperbubble_lib ${CMOCKA_LIBRARIES} m)
  target_include_directories(test_stress_gen PRIVATE ${CMOCKA_INCLUDE_DIR} ${_hb_rb_stress})
  target_compile_options(test_stress_gen PRIVATE ${HB_WARNINGS})
  set_target_properties(test_stress_gen PROPERTIES LINKER_LANGUAGE CXX)
  add_test(NAME stress.generator COMMAND test_stress_gen)
  set_tests_properties(stress.generator PROPERTIES TIMEOUT 120 LABELS stress)

  file(GLOB _hb_rb_regressions CONFIGURE_DEPENDS ${_hb_rb_stress}/regressions/*.toml)
  if(_hb_rb_regressions)
    add_test(NAME stress.regressions COMMAND hb_stress --replay ${_hb_rb_regressions})
    set_tests_properties(stress.regressions PROPERTIES TIMEOUT 300 LABELS stress)
  endif()

  # CI-sized run (.ci/run): cmake --build build --target stress_ci
  add_custom_target(stress_ci
    COMMAND hb_stress --seed ${HB_STRESS_SEED} --count 10000 --budget-steps 400 --jobs 2
            --tol-sample 500 --wall 180 --out ${CMAKE_BINARY_DIR}/stress_report.json
    DEPENDS hb_stress USES_TERMINAL VERBATIM)
endif()

if(TARGET hyperbubble)
  add_executable(test_bad_input ${CMAKE_CURRENT_LIST_DIR}/test_bad_input.c)
  target_link_libraries(test_bad_input PRIVATE ${CMOCKA_LIBRARIES})
  target_include_directories(test_bad_input PRIVATE ${CMOCKA_INCLUDE_DIR})
  target_compile_options(test_bad_input PRIVATE ${HB_WARNINGS})
  target_compile_definitions(test_bad_input PRIVATE HB_SOURCE_DIR="${_hb_rb_root}"
                                                    HB_CLI="$<TARGET_FILE:hyperbubble>")
  add_test(NAME robust.test_bad_input COMMAND test_bad_input)
  set_tests_properties(robust.test_bad_input PROPERTIES TIMEOUT 300 LABELS robust)
endif()
