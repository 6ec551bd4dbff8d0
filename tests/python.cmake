# derive/ unit tests (Python unittest, tests/python/).  One ctest per test module, named
# derive.<module>; each runs in its own interpreter from the source root, so derivations are
# cached within a module only.  Set HB_TEST_SLOW=0 in the environment to skip the slow parts
# (the fuzzed full pipeline); CI runs everything.
set(HB_PYTHON_TESTS spec mechanics elastic mirror determinism cli spec_fuzz generators)
# Kill limits, generous for a shared 2-core machine (typical run: 10-100 s each, ~6 min in all).
set(HB_PYTHON_TEST_TIMEOUT_elastic 900)
set(HB_PYTHON_TEST_TIMEOUT_mirror 900)
set(HB_PYTHON_TEST_TIMEOUT_spec_fuzz 900)
foreach(_t IN LISTS HB_PYTHON_TESTS)
  add_test(NAME derive.${_t}
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR} PYTHONDONTWRITEBYTECODE=1
                   ${HB_PYTHON} -m unittest -v tests.python.test_${_t}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(DEFINED HB_PYTHON_TEST_TIMEOUT_${_t})
    set(_timeout ${HB_PYTHON_TEST_TIMEOUT_${_t}})
  else()
    set(_timeout 600)
  endif()
  set_tests_properties(derive.${_t} PROPERTIES TIMEOUT ${_timeout} LABELS "python;derive")
endforeach()
