# `hyperbubble fit` (docs/fitting.md): recovery of the bundled gel example, noise-free
# recovery, covariance against a direct computation, bounds, every refusal of bad input.
if(TARGET hyperbubble)
  foreach(_cls Recovery Covariance Determinism Plot BadInput Analytic Multi RunSensitivities Thermal
               ModelSelection)
    add_test(NAME fit.${_cls}
             COMMAND ${CMAKE_COMMAND} -E env HB_CLI=$<TARGET_FILE:hyperbubble>
                     HB_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                     ${HB_PYTHON} -m unittest -v test_fit.${_cls}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/fit)
    set_tests_properties(fit.${_cls} PROPERTIES TIMEOUT 60 LABELS fit)
  endforeach()
  # --models: about 8 s of CPU (eleven fits), more wall time on a loaded machine
  set_tests_properties(fit.ModelSelection PROPERTIES TIMEOUT 120)
  add_test(NAME fit.ModelSelectionFung
           COMMAND ${CMAKE_COMMAND} -E env HB_CLI=$<TARGET_FILE:hyperbubble>
                   HB_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   ${HB_PYTHON} -m unittest -v test_fit.ModelSelectionFung
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/fit)
  set_tests_properties(fit.ModelSelectionFung PROPERTIES TIMEOUT 600 LABELS "fit;extended")
endif()

# Forward sensitivities (src/lib/hb_sens.c): generated/hb_km_sens.h against hb_rhs, and
# dR/dtheta against central differences of the solution for every shipped model and key class.
if(TARGET hb_models)
  add_executable(test_sens ${CMAKE_CURRENT_LIST_DIR}/test_sens.c)
  target_link_libraries(test_sens PRIVATE hb_runtime_obj hb_models ${CMOCKA_LIBRARIES} m)
  target_include_directories(test_sens PRIVATE ${CMOCKA_INCLUDE_DIR}
                             ${CMAKE_CURRENT_LIST_DIR}/../../src/lib
                             ${CMAKE_CURRENT_LIST_DIR}/../../src/specialise
                             ${CMAKE_CURRENT_LIST_DIR}/../../generated)
  target_compile_options(test_sens PRIVATE ${HB_WARNINGS})
  target_compile_definitions(test_sens PRIVATE HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(test_sens PROPERTIES LINKER_LANGUAGE CXX)
  add_test(NAME fit.sensitivities COMMAND test_sens)
  set_tests_properties(fit.sensitivities PROPERTIES TIMEOUT 120 LABELS fit)
endif()
# generated/hb_km_sens.h is what derive/scene_sens.py emits from derive/scene_rhs.py's equation
add_test(NAME fit.km_sens_fresh
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR} PYTHONDONTWRITEBYTECODE=1
                 ${HB_PYTHON} -m derive.scene_sens --check)
set_tests_properties(fit.km_sens_fresh PROPERTIES TIMEOUT 120 LABELS fit SKIP_RETURN_CODE 77)
