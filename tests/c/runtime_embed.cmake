# ctest -P script: install the build tree into a scratch prefix, build examples/embed
# against it with find_package(hyperbubble), and run it on a bundled scene.
#   -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DCONFIG=...
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                        --config ${CONFIG} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/embed -B ${WORK_DIR}/build
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring examples/embed against the installed tree failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building examples/embed failed")
endif()
execute_process(COMMAND ${WORK_DIR}/build/embed ${SOURCE_DIR}/examples/rayleigh_collapse_neo_hookean.toml
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
message("${out}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "amplitude +1e\\+07 Pa: status ok, R_min 1.2275(98|99)")
  message(FATAL_ERROR "examples/embed did not reproduce the §4.1 minimum radius")
endif()
