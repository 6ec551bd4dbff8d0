# hyperbubble run / compile --kernel / sweep --kernel compiled / fit --jacobian analytic on thermal scenes: exit 2 and
# a message naming the file and the key; a thermal sweep in the generic runtime; a boiling wall.
file(MAKE_DIRECTORY ${WORK})
file(READ ${ROOT}/examples/imrv2_bubtherm.toml _scene)
string(REPLACE "bubble_points = 32" "bubble_points = 2" _bad "${_scene}")
file(WRITE ${WORK}/bad_points.toml "${_bad}")
string(REPLACE "[thermal]" "[thermal]\nmass_transfer = true" _mt "${_scene}")
file(WRITE ${WORK}/mass.toml "${_mt}")
function(expect_2 what regex)
  execute_process(COMMAND ${CLI} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${WORK})
  if(NOT rc EQUAL 2 OR NOT err MATCHES "${regex}")
    message(FATAL_ERROR "${what}: exit ${rc}, stderr: ${err}")
  endif()
endfunction()
expect_2("too few points" "bad_points.toml:[0-9]+:[0-9]+: key 'thermal.bubble_points': must be in \\[3, 256\\]"
         run ${WORK}/bad_points.toml)
expect_2("mass transfer" "mass.toml:[0-9]+:[0-9]+: key 'thermal.mass_transfer': needs the saturation law"
         run ${WORK}/mass.toml)
# compile takes thermal scenes (tests/compile/thermal_compile.cmake) but builds no sweep kernel
# of them, and a method the library does not step them with is refused
expect_2("compile --kernel" "imrv2_bubtherm.toml: --kernel: key 'thermal.gas': \"heat_transfer\" has no sweep kernel"
         compile ${ROOT}/examples/imrv2_bubtherm.toml --kernel -o ${WORK}/x.so)
expect_2("compile --method" "--method bogus: .*imrv2_bubtherm.toml: --set solve.method: unknown method \"bogus\""
         compile ${ROOT}/examples/imrv2_bubtherm.toml --method bogus -o ${WORK}/x)
expect_2("sweep --kernel compiled" "imrv2_bubtherm.toml: --kernel compiled: key 'thermal.gas': \"heat_transfer\" has no compiled kernel yet"
         sweep ${ROOT}/examples/imrv2_bubtherm.toml --vary medium.viscosity=0.05:0.1:2 --measure R_max
         --kernel compiled -o ${WORK}/s.csv)
expect_2("sweep --measure T_max, polytropic" "rayleigh_collapse_neo_hookean.toml: --measure T_max needs a thermal scene"
         sweep ${ROOT}/examples/rayleigh_collapse_neo_hookean.toml --vary medium.viscosity=0.05:0.1:2
         --measure T_max -o ${WORK}/s.csv)
# A sweep of a thermal scene runs each point in the library's solver: the same numbers as `run`
# at that point (the same code, so the same bytes), and -j 1 = -j 2 bytes.
set(_sw sweep ${ROOT}/examples/imrv2_bubtherm.toml --set thermal.bubble_points=12 --set solve.t_end=30e-6
        --vary medium.viscosity=0.05,0.2 --vary thermal.conductivity_b=0.005,0.02
        --measure R_min_first --measure T_max --measure gas_mass_drift)
file(REMOVE ${WORK}/t1.csv ${WORK}/t2.csv)
execute_process(COMMAND ${CLI} ${_sw} -j 1 -o ${WORK}/t1.csv RESULT_VARIABLE rc1 ERROR_VARIABLE e1)
execute_process(COMMAND ${CLI} ${_sw} -j 2 -o ${WORK}/t2.csv RESULT_VARIABLE rc2 ERROR_VARIABLE e2)
if(NOT rc1 EQUAL 0 OR NOT rc2 EQUAL 0 OR NOT e1 MATCHES "generic runtime \\(key 'thermal.gas'")
  message(FATAL_ERROR "thermal sweep: exit ${rc1}/${rc2}: ${e1} ${e2}")
endif()
file(READ ${WORK}/t1.csv _t1)
file(READ ${WORK}/t2.csv _t2)
if(NOT _t1 STREQUAL _t2)
  message(FATAL_ERROR "thermal sweep: -j 1 and -j 2 differ:\n${_t1}\n${_t2}")
endif()
execute_process(COMMAND ${CLI} run ${ROOT}/examples/imrv2_bubtherm.toml --set thermal.bubble_points=12
                        --set solve.t_end=30e-6 --set medium.viscosity=0.2 --set thermal.conductivity_b=0.02
                RESULT_VARIABLE rc OUTPUT_VARIABLE _run)
string(REGEX MATCH "\"R_min_first\": ([0-9.e+-]+)" _m "${_run}")
set(_rmin ${CMAKE_MATCH_1})
string(REGEX MATCH "\"T_max\": ([0-9.e+-]+)" _m "${_run}")
set(_tmax ${CMAKE_MATCH_1})
if(NOT rc EQUAL 0 OR NOT _t1 MATCHES "\n3,0.2,0.02,${_rmin},${_tmax},[0-9.e+-]+,ok,")
  message(FATAL_ERROR "thermal sweep: point 3 is not run's R_min_first ${_rmin}, T_max ${_tmax}:\n${_t1}")
endif()
file(WRITE ${WORK}/frames.csv "t_s,R_m\n0,225e-6\n1e-5,200e-6\n2e-5,100e-6\n")
# fit takes thermal scenes with finite differences (tests/fit); the sensitivities are refused
expect_2("fit --jacobian analytic" "imrv2_bubtherm.toml: --jacobian analytic: key 'thermal.gas': sensitivities are not supported for thermal scenes"
         fit ${ROOT}/examples/imrv2_bubtherm.toml --data ${WORK}/frames.csv --free medium.viscosity
         --jacobian analytic)
# solve.method = "cvode" steps the thermal field only (a build without SUNDIALS refuses it first,
# for lacking CVODE, with the same file and key)
expect_2("cvode on a polytropic gas" "laser_cavitation_gel.toml: --set solve.method: method \"cvode\" (is for thermal scenes|needs SUNDIALS CVODE, which this build lacks)"
         run ${ROOT}/examples/laser_cavitation_gel.toml --set solve.method=cvode)
# A boiling wall (docs/thermal.md, "Mass transfer"): a bubble at R0 under a tension of 2 bar
# grows until p_B comes down to p_v,sat(T_w) at the wall; the run ends within a few thousand
# steps with status wall_boiling and a message saying so (exit 1), where it used to crawl on at
# 1 - k_w ~ 3e-8 until solve.max_steps (10^6 steps, minutes).  With medium conduction as well.
file(READ ${ROOT}/examples/imrv2_masstrans.toml _mts)
string(REPLACE "initial_radius = 225.0e-6" "initial_radius = 37.5e-6" _boil "${_mts}")
string(REPLACE "type = \"constant\"" "type = \"step\"\namplitude = -3.0e5" _boil "${_boil}")
string(REPLACE "t_end = 120.0e-6" "t_end = 40.0e-6\nmax_steps = 20000" _boil "${_boil}")
file(WRITE ${WORK}/boil.toml "${_boil}")
string(REPLACE "[thermal]" "[thermal]\nmedium_conduction = true\nmedium_conductivity = 0.55\nmedium_points = 16"
       _boilm "${_boil}")
file(WRITE ${WORK}/boil_medium.toml "${_boilm}")
foreach(_b boil boil_medium)
  execute_process(COMMAND ${CLI} run ${WORK}/${_b}.toml RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err WORKING_DIRECTORY ${WORK})
  if(NOT rc EQUAL 1 OR NOT out MATCHES "\"status\": \"wall_boiling\""
     OR NOT err MATCHES "status wall_boiling: the wall boils at t = [0-9.e-]+ s, R = [0-9.e-]+ m: p_B = [0-9.e+]+ Pa fell to the vapour's saturation pressure")
    message(FATAL_ERROR "${_b}: exit ${rc}, stdout: ${out}, stderr: ${err}")
  endif()
  string(REGEX MATCH "\"steps\": ([0-9]+)" _m "${out}")
  if(NOT CMAKE_MATCH_1 LESS 10000)
    message(FATAL_ERROR "${_b}: ${CMAKE_MATCH_1} steps to the boiling wall")
  endif()
endforeach()
