# ctest -P script (runtime.installed_tools): the build-time tooling of an installed CLI
# (src/cli/cli_tools.h).  Installs into a scratch prefix, moves the installation elsewhere (the
# prefix it was installed to is removed), hides the build and source trees
# (HB_IGNORE_BUILD_TREE=1), and from the moved copy runs `compile` (the solver's R_min_first
# against `run`'s, 1e-8 relative), `verify` on a shipped spec and a 4-point sweep with
# --kernel compiled, and builds a solver with hyperbubble_add_solver() after
# find_package(hyperbubble).  Then, with the installed derive/ and then the installed headers
# moved away, `compile` must fail: the copy, not the trees, supplied them.
#   -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DCONFIG=... -DPYTHON=...
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/run)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                        --config ${CONFIG} OUTPUT_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif()
file(COPY ${WORK_DIR}/prefix/ DESTINATION "${WORK_DIR}/moved copy")
file(REMOVE_RECURSE ${WORK_DIR}/prefix)
set(P "${WORK_DIR}/moved copy")
set(HB "${P}/bin/hyperbubble")
set(SCENE ${WORK_DIR}/run/collapse.toml)
file(COPY_FILE ${SOURCE_DIR}/examples/rayleigh_collapse_neo_hookean.toml ${SCENE})
set(ENV{HB_IGNORE_BUILD_TREE} 1)
set(ENV{HB_KERNEL_CACHE} ${WORK_DIR}/cache)
set(ENV{PYTHONPATH} /nonexistent) # the installed derive/ must come first
unset(ENV{HB_PYTHON})
unset(ENV{CC})

function(hb_run what)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK_DIR}/run RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(rc ${rc} PARENT_SCOPE)
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
  message("${what}: exit ${rc}\n${out}${err}")
endfunction()

# compile, run the solver, compare with `hyperbubble run`
hb_run("compile" "${HB}" compile ${SCENE} -o solver)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK_DIR}/run/solver)
  message(FATAL_ERROR "the installed `hyperbubble compile` failed")
endif()
hb_run("solver" ${WORK_DIR}/run/solver ${SCENE} --summary compiled.json)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the compiled solver failed")
endif()
hb_run("run" "${HB}" run ${SCENE} --summary run.json)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed `hyperbubble run` failed")
endif()
file(READ ${WORK_DIR}/run/compiled.json c)
file(READ ${WORK_DIR}/run/run.json r)
string(JSON c_rmin GET "${c}" R_min_first)
string(JSON r_rmin GET "${r}" R_min_first)
string(JSON c_spec GET "${c}" provenance specialised)
execute_process(COMMAND ${PYTHON} -c
                "import sys; a, b = map(float, sys.argv[1:]); print(abs(a - b) / abs(b)); sys.exit(abs(a - b) > 1e-8 * abs(b))"
                ${c_rmin} ${r_rmin} RESULT_VARIABLE rc OUTPUT_VARIABLE rel OUTPUT_STRIP_TRAILING_WHITESPACE)
message("R_min_first: compiled ${c_rmin}, run ${r_rmin}, relative difference ${rel}")
if(NOT rc EQUAL 0 OR NOT c_spec STREQUAL "ON")
  message(FATAL_ERROR "the compiled solver's R_min_first differs from run's by more than 1e-8")
endif()

# verify a shipped spec, from the installed derive/
hb_run("verify" "${HB}" verify "${P}/share/hyperbubble/python/derive/models/neo_hookean.toml")
if(NOT rc EQUAL 0 OR NOT out MATCHES "neo_hookean")
  message(FATAL_ERROR "the installed `hyperbubble verify` failed")
endif()

# a 4-point sweep with a compiled kernel
hb_run("sweep" "${HB}" sweep ${SCENE} --vary medium.parameters.shear_modulus=1e3:1e5:4:log
       --measure R_min_first --kernel compiled -j 1 -o sweep.csv)
file(STRINGS ${WORK_DIR}/run/sweep.csv rows REGEX ",ok,")
list(LENGTH rows nrows)
if(NOT rc EQUAL 0 OR NOT err MATCHES "compiled kernel .*\\(built now" OR NOT nrows EQUAL 4)
  message(FATAL_ERROR "the installed `hyperbubble sweep --kernel compiled` failed (${nrows} ok rows)")
endif()
# its last point is the scene itself (shear modulus 1e5 Pa)
list(GET rows 3 last)
string(REGEX MATCH "^3,100000,([^,]+),ok," _ "${last}")
execute_process(COMMAND ${PYTHON} -c
                "import sys; a, b = map(float, sys.argv[1:]); sys.exit(abs(a - b) > 1e-8 * abs(b))"
                "${CMAKE_MATCH_1}" ${r_rmin} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the sweep's R_min_first at the scene's point (${last}) differs from run's")
endif()

# hyperbubble_add_solver() in a project that finds the moved copy with find_package
file(WRITE ${WORK_DIR}/project/CMakeLists.txt "cmake_minimum_required(VERSION 3.20)
project(hb_add_solver_test C CXX)
find_package(hyperbubble 0.1 REQUIRED)
hyperbubble_add_solver(collapse_solver \"${SCENE}\" METHOD dop853)
")
hb_run("configure" ${CMAKE_COMMAND} -S ${WORK_DIR}/project -B ${WORK_DIR}/project/build
       "-DCMAKE_PREFIX_PATH=${P}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring a project with hyperbubble_add_solver against the copy failed")
endif()
hb_run("build" ${CMAKE_COMMAND} --build ${WORK_DIR}/project/build)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building hyperbubble_add_solver's solver against the copy failed")
endif()
hb_run("added solver" ${WORK_DIR}/project/build/collapse_solver ${SCENE} --summary added.json)
file(READ ${WORK_DIR}/run/added.json a)
string(JSON a_rmin GET "${a}" R_min_first)
if(NOT rc EQUAL 0 OR NOT a_rmin STREQUAL c_rmin)
  message(FATAL_ERROR "hyperbubble_add_solver's solver: R_min_first ${a_rmin}, compile's ${c_rmin}")
endif()

# without the installed derive/, then without the installed headers, compiling must fail
foreach(hide share/hyperbubble/python include/hyperbubble/compile)
  file(RENAME "${P}/${hide}" "${P}/${hide}.hidden")
  hb_run("compile without ${hide}" "${HB}" compile ${SCENE} -o solver2)
  file(RENAME "${P}/${hide}.hidden" "${P}/${hide}")
  if(rc EQUAL 0 OR EXISTS ${WORK_DIR}/run/solver2)
    message(FATAL_ERROR "`hyperbubble compile` succeeded without the installed ${hide}: "
                        "it used another copy")
  endif()
endforeach()
