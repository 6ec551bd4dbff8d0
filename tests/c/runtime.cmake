# Runtime tests: scenes, physics oracles, references, bundled examples, CLI.
# Every test asserts a number fixed by physics or by the scene format.
set(_hb_rt_tests ${CMAKE_CURRENT_LIST_DIR})
set(_hb_rt_root ${CMAKE_CURRENT_LIST_DIR}/../..)

# Registry: the generated models when they exist, else four closed-form scaffold models.
if(TARGET hb_models)
  set(_hb_rt_models hb_models)
  set(_hb_rt_model_src "")
else()
  set(_hb_rt_models "")
  set(_hb_rt_model_src ${_hb_rt_tests}/test_support_models.c ${_hb_rt_root}/src/lib/hb_registry.c)
endif()

function(hb_runtime_test name)
  add_executable(${name} ${_hb_rt_tests}/${name}.c ${_hb_rt_model_src})
  target_link_libraries(${name} PRIVATE hb_runtime_obj ${_hb_rt_models} ${CMOCKA_LIBRARIES} m)
  target_include_directories(${name} PRIVATE ${CMOCKA_INCLUDE_DIR} ${_hb_rt_root}/src/lib
                             ${_hb_rt_root}/src/specialise ${_hb_rt_root}/src/cli)
  target_compile_options(${name} PRIVATE ${HB_WARNINGS})
  target_compile_definitions(${name} PRIVATE HB_SOURCE_DIR="${_hb_rt_root}")
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE CXX)
  add_test(NAME runtime.${name} COMMAND ${name})
  set_tests_properties(runtime.${name} PROPERTIES TIMEOUT 600 LABELS runtime)
endfunction()

foreach(_t test_scene test_forcing test_physics test_reference test_loop)
  hb_runtime_test(${_t})
endforeach()

if(TARGET hyperbubble)
  add_executable(test_cli ${_hb_rt_tests}/test_cli.c)
  target_link_libraries(test_cli PRIVATE ${CMOCKA_LIBRARIES} m)
  target_include_directories(test_cli PRIVATE ${CMOCKA_INCLUDE_DIR})
  target_compile_options(test_cli PRIVATE ${HB_WARNINGS})
  target_compile_definitions(test_cli PRIVATE HB_SOURCE_DIR="${_hb_rt_root}"
                                              HB_CLI="$<TARGET_FILE:hyperbubble>")
  add_test(NAME runtime.test_cli COMMAND test_cli)
  set_tests_properties(runtime.test_cli PROPERTIES TIMEOUT 900 LABELS runtime)
endif()

# The installed package works for an embedding project (examples/embed).
if(TARGET hyperbubble_lib)
  add_test(NAME runtime.embed_installed
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${_hb_rt_root}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/embed_test -DCONFIG=$<CONFIG>
                   -P ${_hb_rt_tests}/runtime_embed.cmake)
  set_tests_properties(runtime.embed_installed PROPERTIES TIMEOUT 600 LABELS runtime)
endif()

# The installed CLI's build-time tooling (compile, verify, sweep kernels) without the trees.
if(TARGET hyperbubble_lib)
  add_test(NAME runtime.installed_tools
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${_hb_rt_root}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed_tools_test -DCONFIG=$<CONFIG>
                   -DPYTHON=${HB_PYTHON} -P ${_hb_rt_tests}/runtime_installed_tools.cmake)
  set_tests_properties(runtime.installed_tools PROPERTIES TIMEOUT 600 LABELS "runtime;extended")
endif()

# tools/bootstrap (the README commands' first step) names exactly what a bare Debian lacks: a dry
# run with two packages reported absent prints the apt-get line for them (nothing is installed).
find_program(HB_DPKG_QUERY dpkg-query)
if(HB_DPKG_QUERY)
  add_test(NAME runtime.bootstrap
           COMMAND ${CMAKE_COMMAND} -E env "HB_BOOTSTRAP_MISSING=libgsl-dev python3-sympy" HB_BOOTSTRAP_DRY_RUN=1
                   sh ${PROJECT_SOURCE_DIR}/tools/bootstrap --tests)
  set_tests_properties(runtime.bootstrap PROPERTIES TIMEOUT 60 LABELS runtime
    PASS_REGULAR_EXPRESSION "apt-get install -y libgsl-dev python3-sympy")
endif()
