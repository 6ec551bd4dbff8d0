# Specialised solvers (`hyperbubble compile`): tests/compile/test_compile.py.
#   * RHS equality for every model x equation x forcing x medium variant (one TU per model),
#   * every bundled scene: compiles warning-free, --check-rhs, solution matches `hyperbubble run`,
#   * folded keys refused by --set, --free keys honoured.
# Included from tests/CMakeLists.txt:  include(${CMAKE_CURRENT_SOURCE_DIR}/c/compile.cmake)
find_package(tomlplusplus REQUIRED)  # imported targets are directory-scoped: find it here too
if(TARGET hyperbubble)
  string(REPLACE ";" " " _hbc_warn "${HB_WARNINGS}")
  set(_hbc_inc "-I${PROJECT_SOURCE_DIR}/src/specialise -I${PROJECT_SOURCE_DIR}/src/lib")
  string(APPEND _hbc_inc " -I${PROJECT_SOURCE_DIR}/src/rk -I${PROJECT_SOURCE_DIR}/generated")
  if(DEFINED HB_DERIVED)
    string(APPEND _hbc_inc " -I${HB_DERIVED}/user")
  endif()
  add_test(NAME compile.specialised
    COMMAND ${CMAKE_COMMAND} -E env
      HB_CLI=$<TARGET_FILE:hyperbubble> HB_PYTHON=${HB_PYTHON} HB_CC=${CMAKE_C_COMPILER}
      "HB_CFLAGS=-O1 -std=c11 ${_hbc_warn}" "HB_INCLUDES=${_hbc_inc}"
      "HB_LIBS=$<TARGET_FILE:hyperbubble_lib> $<TARGET_FILE:GSL::gsl> $<TARGET_FILE:GSL::gslcblas> $<TARGET_FILE:tomlplusplus::tomlplusplus> -lstdc++ -lm"
      PYTHONPATH=${PROJECT_SOURCE_DIR} PYTHONDONTWRITEBYTECODE=1
      ${HB_PYTHON} -m unittest -v tests.compile.test_compile
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(compile.specialised PROPERTIES LABELS "compile;extended" TIMEOUT 900)
endif()
# Thermal scenes: the specialised wall equation in the library's solver, summaries byte-identical
# to `hyperbubble run`'s (tests/compile/thermal_compile.cmake, ~5 s).
if(TARGET hyperbubble)
  add_test(NAME compile.thermal
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:hyperbubble> -DROOT=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/compile_thermal
                   -P ${PROJECT_SOURCE_DIR}/tests/compile/thermal_compile.cmake)
  set_tests_properties(compile.thermal PROPERTIES TIMEOUT 60 LABELS "compile;thermal")
endif()
