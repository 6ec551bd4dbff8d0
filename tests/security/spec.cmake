# tests/security/spec.cmake: see security.cmake.  Spec files (derive/, Python unittest): the
# expression language runs no code, names that become C identifiers, user strings escaped in
# the emitted C, nesting and size limits, the symbolic work budget, parameter values.  One ctest
# per module, named security.spec_<topic>, run like tests/python.cmake's (own interpreter,
# source root as working directory and PYTHONPATH).
set(HB_SECURITY_SPEC_TESTS exec escape limits budget parser_fuzz)
foreach(_t IN LISTS HB_SECURITY_SPEC_TESTS)
  add_test(NAME security.spec_${_t}
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR} PYTHONDONTWRITEBYTECODE=1
                   HB_CC=${CMAKE_C_COMPILER} HB_BIN=$<TARGET_FILE:hyperbubble>
                   ${HB_PYTHON} -m unittest -v tests.security.test_spec_${_t}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(security.spec_${_t} PROPERTIES TIMEOUT 300 LABELS "security;python;derive")
endforeach()
