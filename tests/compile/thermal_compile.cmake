# `hyperbubble compile` of thermal scenes (docs/thermal.md, "Compiled solvers"): the specialised
# wall equation in the library's solver and field rounds as km_wall does, so the compiled
# solver's summary is `hyperbubble run`'s byte for byte (less the "specialised": true line of
# its provenance), for the cold wall (imrv2_bubtherm) and for Keller-Miksis + harmonic forcing +
# mass transfer + medium conduction; --check-rhs finds the wall equation bit-identical to
# km_wall; the terms of a group that is 0 are not in the C; folded keys are checked.
#   cmake -DCLI=... -DROOT=... -DWORK=... -P thermal_compile.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
function(hb_run out)  # hb_run(OUT cmd args...): stdout in OUT, fatal unless exit 0
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e
                  WORKING_DIRECTORY ${WORK})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "exit ${rc}: ${ARGN}\n${e}")
  endif()
  set(${out} "${o}" PARENT_SCOPE)
endfunction()
# the compiled summary against run's, given without its "specialised" line (and overrides,
# which a compiled solver's --method is not)
function(same_summary what spec gen)
  string(REPLACE "    \"specialised\": true,\n" "" spec "${spec}")
  if(ARGN)
    string(REGEX REPLACE "\"overrides\": \\[[^]]*\\]" "" spec "${spec}")
    string(REGEX REPLACE "\"overrides\": \\[[^]]*\\]" "" gen "${gen}")
  endif()
  if(NOT spec STREQUAL gen OR NOT gen MATCHES "\"status\": \"ok\"")
    message(FATAL_ERROR "${what}: the compiled solver's summary is not run's:\n${spec}\n---\n${gen}")
  endif()
endfunction()

# 1. the cold-liquid wall, Rayleigh-Plesset, constant p_inf (12 points: quick)
set(_bub ${ROOT}/examples/imrv2_bubtherm.toml)
hb_run(_o ${CLI} compile ${_bub} --set thermal.bubble_points=12 -o ${WORK}/bub)
hb_run(_spec ${WORK}/bub ${_bub} --set thermal.bubble_points=12)
hb_run(_gen ${CLI} run ${_bub} --set thermal.bubble_points=12)
same_summary("imrv2_bubtherm" "${_spec}" "${_gen}")

# 2. Keller-Miksis, harmonic forcing, mass transfer and medium conduction
file(READ ${ROOT}/examples/imrv2_masstrans_medtherm.toml _s)
string(REPLACE "type = \"constant\"" "type = \"harmonic\"\namplitude = 5.0e4\nfrequency = 100.0e3" _s "${_s}")
string(REPLACE "equation = \"rayleigh_plesset\"" "equation = \"keller_miksis\"" _s "${_s}")
string(REPLACE "bubble_points = 32" "bubble_points = 12" _s "${_s}")
string(REPLACE "medium_points = 24" "medium_points = 12" _s "${_s}")
string(REPLACE "t_end = 120.0e-6" "t_end = 40.0e-6" _s "${_s}")
if(NOT _s MATCHES "keller_miksis" OR NOT _s MATCHES "harmonic" OR NOT _s MATCHES "medium_points = 12")
  message(FATAL_ERROR "imrv2_masstrans_medtherm.toml changed: the edits above no longer apply")
endif()
file(WRITE ${WORK}/km.toml "${_s}")
hb_run(_o ${CLI} compile ${WORK}/km.toml -o ${WORK}/km)
file(READ ${WORK}/km.c _c)
if(NOT _c MATCHES "hbs_c_inv_c" OR NOT _c MATCHES "hb_forcing_eval" OR NOT _c MATCHES "dE_ \\* v")
  message(FATAL_ERROR "km.c: the Keller-Miksis wall equation lacks its 1/c, p_inf(t) or dE/dL terms")
endif()
hb_run(_spec ${WORK}/km ${WORK}/km.toml)
hb_run(_gen ${CLI} run ${WORK}/km.toml)
same_summary("KM + harmonic + mass transfer + medium conduction" "${_spec}" "${_gen}")
hb_run(_spec ${WORK}/km ${WORK}/km.toml --method msbdf)
hb_run(_gen ${CLI} run ${WORK}/km.toml --set solve.method=msbdf)
same_summary("the same with msbdf" "${_spec}" "${_gen}" no_overrides)
hb_run(_spec ${WORK}/km ${WORK}/km.toml --method rodas4)
hb_run(_gen ${CLI} run ${WORK}/km.toml --set solve.method=rodas4)
same_summary("the same with rodas4" "${_spec}" "${_gen}" no_overrides)
hb_run(_chk ${WORK}/km ${WORK}/km.toml --check-rhs 2000)
if(NOT _chk MATCHES "\"accepted\": 2000, \"bit_identical\": 2000, \"worst_ulps\": 0,")
  message(FATAL_ERROR "km --check-rhs: the wall equation is not km_wall's bits: ${_chk}")
endif()
# the field, initial state and p_inf(t) are read at run time; a folded group is refused
hb_run(_spec ${WORK}/km ${WORK}/km.toml --set thermal.bubble_points=8 --set forcing.frequency=120e3
       --set medium.parameters.shear_modulus=1e4)
hb_run(_gen ${CLI} run ${WORK}/km.toml --set thermal.bubble_points=8 --set forcing.frequency=120e3
       --set medium.parameters.shear_modulus=1e4)
same_summary("run-time keys" "${_spec}" "${_gen}")
execute_process(COMMAND ${WORK}/km ${WORK}/km.toml --set medium.viscosity=0.05 RESULT_VARIABLE rc
                ERROR_VARIABLE e)
if(NOT rc EQUAL 2 OR NOT e MATCHES "group mu_h = .* was folded at compile time")
  message(FATAL_ERROR "km --set medium.viscosity: exit ${rc}: ${e}")
endif()
hb_run(_o ${CLI} compile ${WORK}/km.toml --free medium.viscosity -o ${WORK}/kmfree)
hb_run(_spec ${WORK}/kmfree ${WORK}/km.toml --set medium.viscosity=0.05)
hb_run(_gen ${CLI} run ${WORK}/km.toml --set medium.viscosity=0.05)
same_summary("--free medium.viscosity" "${_spec}" "${_gen}")
execute_process(COMMAND ${WORK}/km ${ROOT}/examples/laser_cavitation_gel.toml RESULT_VARIABLE rc
                ERROR_VARIABLE e)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "km on a polytropic scene: exit ${rc}: ${e}")
endif()

# 3. no surface tension, a Newtonian medium, Rayleigh-Plesset: no S, E, 1/c or dp_B/dt term
file(READ ${_bub} _s)
string(REPLACE "model = \"neo_hookean\"" "model = \"newtonian\"" _s "${_s}")
string(REPLACE "surface_tension = 0.07" "surface_tension = 0.0" _s "${_s}")
string(REPLACE "[medium.parameters]\nshear_modulus = 2.5e3     # Pa\n" "" _s "${_s}")
string(REPLACE "bubble_points = 32" "bubble_points = 12" _s "${_s}")
file(WRITE ${WORK}/newt.toml "${_s}")
hb_run(_o ${CLI} compile ${WORK}/newt.toml -o ${WORK}/newt)
file(READ ${WORK}/newt.c _c)
string(REGEX MATCH "double hbs_wall\\([^}]*}" _wall "${_c}")
if(NOT _wall MATCHES "hbs_c_mu_h" OR _wall MATCHES "S_h|E_|el_|inv_c|dpB \\+|hb_forcing_eval")
  message(FATAL_ERROR "newt.c: the wall equation keeps a term that is 0:\n${_wall}")
endif()
hb_run(_spec ${WORK}/newt ${WORK}/newt.toml)
hb_run(_gen ${CLI} run ${WORK}/newt.toml)
same_summary("Newtonian, S = 0" "${_spec}" "${_gen}")
