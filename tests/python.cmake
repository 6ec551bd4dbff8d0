# derive/ unit tests (Python unittest, tests/python/).  One ctest per test module, named
# derive.<module>; each runs in its own interpreter from the source root, so derivations are
# cached within a module only.  Modules that take longer than ~30 s are split: the quick classes
# stay in derive.<module> (the README's test set), the slow ones run as derive.<module>_extended
# with the label `extended` (ctest -L extended; .ci/run runs both).  HB_TEST_SLOW=0 in the
# environment skips the slow parts within a module (the fuzzed full pipeline).
set(HB_PYTHON_TESTS spec mechanics elastic mirror determinism cli spec_fuzz generators)
# module -> "fast classes|extended classes" (empty: the whole module in the fast set)
set(HB_PYTHON_SPLIT_mirror "GaussLegendre AtTheReference|MirrorAccuracy")
set(HB_PYTHON_SPLIT_spec_fuzz "Regressions|SpecFuzz")
set(HB_PYTHON_SPLIT_elastic "ClosedForms Limits|EveryModel")
# Kill limits, generous for a shared 2-core machine.
set(HB_PYTHON_TEST_TIMEOUT 600)
set(HB_PYTHON_TEST_TIMEOUT_extended 900)

function(hb_python_test name timeout labels)
  set(_targets "")
  foreach(_u IN LISTS ARGN)
    list(APPEND _targets tests.python.${_u})
  endforeach()
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR} PYTHONDONTWRITEBYTECODE=1
                   ${HB_PYTHON} -m unittest -v ${_targets}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS "${labels}")
endfunction()

foreach(_t IN LISTS HB_PYTHON_TESTS)
  if(DEFINED HB_PYTHON_SPLIT_${_t})
    string(REPLACE "|" ";" _parts "${HB_PYTHON_SPLIT_${_t}}")
    list(GET _parts 0 _fast)
    list(GET _parts 1 _slow)
    separate_arguments(_fast)
    separate_arguments(_slow)
    list(TRANSFORM _fast PREPEND test_${_t}.)
    list(TRANSFORM _slow PREPEND test_${_t}.)
    hb_python_test(derive.${_t} ${HB_PYTHON_TEST_TIMEOUT} "python;derive" ${_fast})
    hb_python_test(derive.${_t}_extended ${HB_PYTHON_TEST_TIMEOUT_extended} "python;derive;extended" ${_slow})
  else()
    hb_python_test(derive.${_t} ${HB_PYTHON_TEST_TIMEOUT} "python;derive" test_${_t})
  endif()
endforeach()

# Every class of a split module runs in one of its two parts: a class added later and not named
# above would silently drop out of both.
foreach(_t IN LISTS HB_PYTHON_TESTS)
  if(DEFINED HB_PYTHON_SPLIT_${_t})
    file(STRINGS ${PROJECT_SOURCE_DIR}/tests/python/test_${_t}.py _classes REGEX "^class [A-Za-z_0-9]+\\((unittest\\.TestCase|TempDirCase)\\)")
    string(REPLACE "|" " " _named " ${HB_PYTHON_SPLIT_${_t}} ")
    foreach(_c IN LISTS _classes)
      string(REGEX REPLACE "^class ([A-Za-z_0-9]+).*" "\\1" _c "${_c}")
      if(NOT _named MATCHES " ${_c} ")
        message(FATAL_ERROR "tests/python.cmake: test_${_t}.py class ${_c} is in neither part of HB_PYTHON_SPLIT_${_t}")
      endif()
    endforeach()
  endif()
endforeach()
