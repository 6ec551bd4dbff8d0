# models.user_dir: configure a fresh build with -DHB_MODEL_DIRS=<dir with my_model.toml>, build the
# CLI, and check that `hyperbubble models` lists my_model and `elastic` evaluates it.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/models)
file(WRITE ${WORK}/models/my_model.toml [=[
name = "my_model"
description = "Test model: neo-Hookean plus a small I2 term"
reference = "hyperbubble test suite"
linear_shear_modulus = "a + b"
strain_energy = "a/2*(I1 - 3) + b/2*(I2 - 3)"

[[parameters]]
name = "a"
unit = "Pa"
default = 8.0e4
range = [0.0, 1.0e9]

[[parameters]]
name = "b"
unit = "Pa"
default = 2.0e4
range = [0.0, 1.0e9]
]=])
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SRC} -B ${WORK}/build -DHB_MODEL_DIRS=${WORK}/models
                        -DHB_PYTHON=${PYTHON} -DHB_BUILD_TESTS=OFF
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configure with HB_MODEL_DIRS failed:\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build --target hyperbubble -j2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "build with HB_MODEL_DIRS failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${WORK}/build/src/hyperbubble models OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT listing MATCHES "\nmy_model\n")
  message(FATAL_ERROR "hyperbubble models does not list my_model:\n${listing}")
endif()
execute_process(COMMAND ${WORK}/build/src/hyperbubble elastic my_model --stretch 1.000001
                OUTPUT_VARIABLE json RESULT_VARIABLE rc)
# small strain: E = 4 (a + b) eps = 4e5 * 1e-6 = 0.4 Pa (to 1e-5)
if(NOT rc EQUAL 0 OR NOT json MATCHES "\"E\": 0\\.3999")
  message(FATAL_ERROR "hyperbubble elastic my_model gave: ${json}")
endif()
message(STATUS "my_model listed and evaluated: ${json}")
