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
# solve.method = "cvode" steps the thermal field only
expect_2("cvode on a polytropic gas" "laser_cavitation_gel.toml: --set solve.method: method \"cvode\" is for thermal scenes"
         run ${ROOT}/examples/laser_cavitation_gel.toml --set solve.method=cvode)
