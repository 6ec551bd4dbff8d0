# models.user_dir: configure a fresh build with -DHB_MODEL_DIRS=<dir with two specs>, build the
# CLI, check that `hyperbubble models` lists both and `elastic` evaluates them; then that rebuilds
# derive only what changed: a no-op build runs no derivation, touching a spec re-derives nothing,
# editing one spec re-derives that one only.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/models)
function(write_spec file name b)
  file(WRITE ${file} "
name = \"${name}\"
description = \"Test model: neo-Hookean plus a small I2 term\"
reference = \"hyperbubble test suite\"
linear_shear_modulus = \"a + b\"
strain_energy = \"a/2*(I1 - 3) + b/2*(I2 - 3)\"

[[parameters]]
name = \"a\"
unit = \"Pa\"
default = 8.0e4
range = [0.0, 1.0e9]

[[parameters]]
name = \"b\"
unit = \"Pa\"
default = ${b}
range = [0.0, 1.0e9]
")
endfunction()
write_spec(${WORK}/models/my_model.toml my_model 2.0e4)
write_spec(${WORK}/models/my_other.toml my_other 1.0e4)

execute_process(COMMAND ${CMAKE_COMMAND} -S ${SRC} -B ${WORK}/build -DHB_MODEL_DIRS=${WORK}/models
                        -DHB_PYTHON=${PYTHON} -DHB_BUILD_TESTS=OFF
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configure with HB_MODEL_DIRS failed:\n${err}")
endif()

# build(WHAT): builds the CLI, leaves the output in `out` and the derive lines in `derived`
# (models derived anew) and `unchanged` (models taken from the cache).
function(build what)
  string(TIMESTAMP t0 "%s")
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build --target hyperbubble -j2
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  string(TIMESTAMP t1 "%s")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what}: build with HB_MODEL_DIRS failed:\n${o}\n${e}")
  endif()
  string(REGEX MATCHALL "derive: [a-z_]+ +[a-z_]+ +max err" d "${o}")
  string(REGEX MATCHALL "derive: [a-z_]+ +unchanged" u "${o}")
  math(EXPR dt "${t1} - ${t0}")
  message(STATUS "${what}: ${dt} s; derived: ${d}; unchanged: ${u}")
  set(out "${o}" PARENT_SCOPE)
  set(derived "${d}" PARENT_SCOPE)
  set(unchanged "${u}" PARENT_SCOPE)
endfunction()
function(expect_noop what)
  build("${what}")
  if(out MATCHES "derive:")
    message(FATAL_ERROR "${what}: a build with nothing changed ran the derivation:\n${out}")
  endif()
endfunction()
function(expect_E model value)
  execute_process(COMMAND ${WORK}/build/src/hyperbubble elastic ${model} --stretch 1.000001
                  OUTPUT_VARIABLE json RESULT_VARIABLE rc)
  # small strain: E = 4 (a + b) eps (to 1e-5)
  if(NOT rc EQUAL 0 OR NOT json MATCHES "\"E\": ${value}")
    message(FATAL_ERROR "hyperbubble elastic ${model} gave: ${json} (expected E = ${value}...)")
  endif()
endfunction()

build("first build")
list(LENGTH derived n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "first build: expected my_model and my_other derived, got '${derived}':\n${out}")
endif()
execute_process(COMMAND ${WORK}/build/src/hyperbubble models OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT listing MATCHES "\nmy_model\n" OR NOT listing MATCHES "\nmy_other\n")
  message(FATAL_ERROR "hyperbubble models does not list my_model and my_other:\n${listing}")
endif()
expect_E(my_model "0\\.3999")   # 4e5 * 1e-6
expect_E(my_other "0\\.3599")   # 3.6e5 * 1e-6

expect_noop("no-op build")

# A new timestamp on an unchanged spec: the rule runs once (a hash check), derives nothing, and
# the build after it is a no-op again.
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1)
execute_process(COMMAND ${CMAKE_COMMAND} -E touch ${WORK}/models/my_model.toml ${WORK}/models/my_other.toml)
build("touch, no content change")
if(derived OR NOT unchanged MATCHES "my_model" OR NOT unchanged MATCHES "my_other")
  message(FATAL_ERROR "touch without an edit re-derived '${derived}':\n${out}")
endif()
expect_noop("no-op build after touch")

# Edit one spec: only it is derived again, and the CLI sees the new default.
write_spec(${WORK}/models/my_other.toml my_other 5.0e4)
build("edit one spec")
if(NOT derived MATCHES "my_other" OR derived MATCHES "my_model" OR NOT unchanged MATCHES "my_model")
  message(FATAL_ERROR "editing my_other re-derived '${derived}' (expected my_other only):\n${out}")
endif()
expect_E(my_other "0\\.5199")   # 5.2e5 * 1e-6
expect_E(my_model "0\\.3999")
expect_noop("no-op build after the edit")
message(STATUS "user models rebuild only what changed")
