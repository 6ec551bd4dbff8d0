# hyperbubble run / compile / sweep / fit --jacobian analytic on thermal scenes: exit 2 and a message naming the
# file and the key.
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
expect_2("compile" "imrv2_bubtherm.toml: key 'thermal.gas'.*not supported for thermal scenes yet"
         compile ${ROOT}/examples/imrv2_bubtherm.toml -o ${WORK}/x)
expect_2("sweep" "imrv2_bubtherm.toml: key 'thermal.gas'.*not supported for thermal scenes yet"
         sweep ${ROOT}/examples/imrv2_bubtherm.toml --vary medium.viscosity=0.05:0.1:2 --measure R_max -o ${WORK}/s.csv)
file(WRITE ${WORK}/frames.csv "t_s,R_m\n0,225e-6\n1e-5,200e-6\n2e-5,100e-6\n")
# fit takes thermal scenes with finite differences (tests/fit); the sensitivities are refused
expect_2("fit --jacobian analytic" "imrv2_bubtherm.toml: --jacobian analytic: key 'thermal.gas': sensitivities are not supported for thermal scenes"
         fit ${ROOT}/examples/imrv2_bubtherm.toml --data ${WORK}/frames.csv --free medium.viscosity
         --jacobian analytic)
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
