# Heat transfer in the gas (docs/thermal.md): limits, conservation, convergence, bad input, and
# IMRv2's trajectories (../shared/peer-references next to the checkout; skipped without them).
set(_hb_th_tests ${CMAKE_CURRENT_LIST_DIR})
set(_hb_th_root ${CMAKE_CURRENT_LIST_DIR}/../..)
if(TARGET hb_models)
  foreach(_t test_thermal test_peer test_thermal_jac test_medium test_energy test_stress test_ros)
    add_executable(${_t} ${_hb_th_tests}/${_t}.c)
    target_link_libraries(${_t} PRIVATE hb_runtime_obj hb_models ${CMOCKA_LIBRARIES} m)
    target_include_directories(${_t} PRIVATE ${CMOCKA_INCLUDE_DIR} ${_hb_th_root}/src/lib)
    target_compile_options(${_t} PRIVATE ${HB_WARNINGS})
    target_compile_definitions(${_t} PRIVATE HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                               HB_PEER_DIR="${PROJECT_SOURCE_DIR}/../shared/peer-references/imrv2")
    set_target_properties(${_t} PROPERTIES LINKER_LANGUAGE CXX)
    if(_t STREQUAL "test_peer")
      # the gas-only cases, those with the medium, those with vapour: each under 30 s
      add_test(NAME thermal.test_peer COMMAND ${_t} gas)
      add_test(NAME thermal.test_peer_medium COMMAND ${_t} medium)
      add_test(NAME thermal.test_peer_vapour COMMAND ${_t} vapour)
      set_tests_properties(thermal.test_peer_medium thermal.test_peer_vapour PROPERTIES
                           TIMEOUT 120 LABELS "thermal;runtime" SKIP_RETURN_CODE 77)
    else()
      add_test(NAME thermal.${_t} COMMAND ${_t})
    endif()
    set_tests_properties(thermal.${_t} PROPERTIES TIMEOUT 120 LABELS "thermal;runtime"
                         SKIP_RETURN_CODE 77)
  endforeach()
endif()
# solve.method = "cvode" (SUNDIALS CVODE, where the build found it: src/lib/lib.cmake)
get_property(_hb_cvode GLOBAL PROPERTY HB_HAVE_CVODE)
if(TARGET hb_models AND _hb_cvode)
  add_executable(test_cvode ${_hb_th_tests}/test_cvode.c)
  target_link_libraries(test_cvode PRIVATE hb_runtime_obj hb_models ${CMOCKA_LIBRARIES} m)
  target_include_directories(test_cvode PRIVATE ${CMOCKA_INCLUDE_DIR} ${_hb_th_root}/src/lib)
  target_compile_options(test_cvode PRIVATE ${HB_WARNINGS})
  target_compile_definitions(test_cvode PRIVATE HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(test_cvode PROPERTIES LINKER_LANGUAGE CXX)
  add_test(NAME thermal.test_cvode COMMAND test_cvode)
  set_tests_properties(thermal.test_cvode PROPERTIES TIMEOUT 120 LABELS "thermal;runtime")
endif()
# A refusal from the CLI: exit status 2, file and key named.
if(TARGET hyperbubble)
  add_test(NAME thermal.cli_refusals
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:hyperbubble> -DROOT=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/thermal_cli -P ${_hb_th_tests}/cli_refusals.cmake)
  set_tests_properties(thermal.cli_refusals PROPERTIES TIMEOUT 60 LABELS "thermal;runtime")
endif()
# Ring-down of a small perturbation against Prosperetti's (1977) linear theory, R0 = 1 um ... 1 mm
# (tests/thermal/ringdown.py; the matrix-pencil reading of the series needs numpy).
if(TARGET hyperbubble AND HB_PACKAGE_PYTHON)
  add_test(NAME thermal.ringdown
           COMMAND ${HB_PACKAGE_PYTHON} ${_hb_th_tests}/ringdown.py $<TARGET_FILE:hyperbubble>
                   ${CMAKE_CURRENT_BINARY_DIR}/thermal_ringdown)
  add_test(NAME thermal.linear_theory_oracle
           COMMAND ${HB_PACKAGE_PYTHON} ${_hb_th_tests}/prosperetti_linear.py)
  set_tests_properties(thermal.ringdown thermal.linear_theory_oracle PROPERTIES TIMEOUT 120
                       LABELS "thermal;runtime")
endif()
# `hyperbubble analyze` on thermal scenes: the C port of Prosperetti's (1977) linear theory
# against the same oracle (tests/thermal/analyze_thermal.py; standard library only).
if(TARGET hyperbubble AND HB_PACKAGE_PYTHON)
  add_test(NAME thermal.analyze
           COMMAND ${HB_PACKAGE_PYTHON} ${_hb_th_tests}/analyze_thermal.py $<TARGET_FILE:hyperbubble>
                   ${CMAKE_CURRENT_BINARY_DIR}/thermal_analyze)
  set_tests_properties(thermal.analyze PROPERTIES TIMEOUT 60 LABELS "thermal;runtime;analyze")
endif()
# generated/hb_thermal_jac_pt.h is what derive/scene_thermal_jac.py emits (bytes under the sympy
# of generated/MANIFEST; its numbers are checked against the C right-hand side by test_thermal_jac)
add_test(NAME thermal.jac_fresh
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR} PYTHONDONTWRITEBYTECODE=1
                 ${HB_PYTHON} -m derive.scene_thermal_jac --check)
set_tests_properties(thermal.jac_fresh PROPERTIES TIMEOUT 120 LABELS "thermal;derive" SKIP_RETURN_CODE 77)
