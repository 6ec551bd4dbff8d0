# `hyperbubble fit` (docs/fitting.md): recovery of the bundled gel example, noise-free
# recovery, covariance against a direct computation, bounds, every refusal of bad input.
if(TARGET hyperbubble)
  foreach(_cls Recovery Covariance Determinism Plot BadInput)
    add_test(NAME fit.${_cls}
             COMMAND ${CMAKE_COMMAND} -E env HB_CLI=$<TARGET_FILE:hyperbubble>
                     HB_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                     ${HB_PYTHON} -m unittest -v test_fit.${_cls}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/fit)
    set_tests_properties(fit.${_cls} PROPERTIES TIMEOUT 60 LABELS fit)
  endforeach()
endif()
