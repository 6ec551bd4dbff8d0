# Test suite: cmocka for C, unittest for derive/.  One fragment per area.
find_package(cmocka REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/python.cmake)     # derive/ unit tests, freshness
include(${CMAKE_CURRENT_SOURCE_DIR}/c/models.cmake)   # generated models vs oracles
include(${CMAKE_CURRENT_SOURCE_DIR}/c/rk.cmake)       # stepper order tests
include(${CMAKE_CURRENT_SOURCE_DIR}/c/runtime.cmake)  # solver, scenes, CLI
include(${CMAKE_CURRENT_SOURCE_DIR}/thermal/thermal.cmake) # heat transfer in the gas
include(${CMAKE_CURRENT_SOURCE_DIR}/c/sweep.cmake)    # sweeps: resume, MPI, resonance
include(${CMAKE_CURRENT_SOURCE_DIR}/c/sweep_kernel.cmake) # sweeps' compiled kernels
include(${CMAKE_CURRENT_SOURCE_DIR}/c/robust.cmake)    # stress suite, bad input
include(${CMAKE_CURRENT_SOURCE_DIR}/c/fit.cmake)       # hyperbubble fit: recovery, covariance
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz.cmake)     # libFuzzer targets (HB_FUZZ)
include(${CMAKE_CURRENT_SOURCE_DIR}/c/compile.cmake)  # specialised solvers vs generic
include(${CMAKE_CURRENT_SOURCE_DIR}/security/security.cmake)   # hostile input (docs/security.md)
include(${CMAKE_CURRENT_SOURCE_DIR}/python_pkg/package.cmake) # the Python package (pytest)
