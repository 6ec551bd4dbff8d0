# The Python package (python/hyperbubble) under pytest, with the interpreter that has numpy
# (HB_PACKAGE_PYTHON, python/package.cmake) and PYTHONPATH=build/python.  One ctest per file.
if(HB_PACKAGE_PYTHON)
  execute_process(COMMAND ${HB_PACKAGE_PYTHON} -c "import pytest" RESULT_VARIABLE _hb_no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(_hb_no_pytest EQUAL 0)
    foreach(_t package docs hypothesis)
      add_test(NAME python.${_t}
               COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
                       PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg
                       ${HB_PACKAGE_PYTHON} -m pytest -q -p no:cacheprovider
                       ${CMAKE_CURRENT_LIST_DIR}/test_${_t}.py
               WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
      set_tests_properties(python.${_t} PROPERTIES TIMEOUT 300 LABELS python)
    endforeach()
    # the installed package, with the build tree's package out of the way
    add_test(NAME python.installed
             COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DCONFIG=$<CONFIG>
                     -DWORK_DIR=${PROJECT_BINARY_DIR}/python_installed_test
                     -DPYTHON=${HB_PACKAGE_PYTHON} -DSITEDIR=${HB_INSTALL_PYTHON_SITEDIR}
                     -DSCENE=${PROJECT_SOURCE_DIR}/examples/rayleigh_collapse_neo_hookean.toml
                     -P ${CMAKE_CURRENT_LIST_DIR}/installed.cmake)
    set_tests_properties(python.installed PROPERTIES TIMEOUT 300 LABELS python)
  else()
    message(STATUS "hyperbubble: ${HB_PACKAGE_PYTHON} has no pytest; the Python package is not "
                   "tested (apt-get install python3-pytest)")
  endif()
endif()
