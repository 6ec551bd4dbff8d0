# Test suite: cmocka for C, unittest for derive/.  One fragment per area.
find_package(cmocka REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/python.cmake OPTIONAL)     # derive/ unit tests, freshness
include(${CMAKE_CURRENT_SOURCE_DIR}/c/models.cmake OPTIONAL)   # generated models vs oracles
include(${CMAKE_CURRENT_SOURCE_DIR}/c/rk.cmake OPTIONAL)       # stepper order tests
include(${CMAKE_CURRENT_SOURCE_DIR}/c/runtime.cmake OPTIONAL)  # solver, scenes, CLI
include(${CMAKE_CURRENT_SOURCE_DIR}/c/sweep.cmake OPTIONAL)    # sweeps: resume, MPI, resonance
include(${CMAKE_CURRENT_SOURCE_DIR}/c/sweep_kernel.cmake OPTIONAL) # sweeps' compiled kernels
include(${CMAKE_CURRENT_SOURCE_DIR}/c/robust.cmake OPTIONAL)    # stress suite, bad input
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz.cmake OPTIONAL)     # libFuzzer targets (HB_FUZZ)
include(${CMAKE_CURRENT_SOURCE_DIR}/c/compile.cmake OPTIONAL)  # specialised solvers vs generic
include(${CMAKE_CURRENT_SOURCE_DIR}/security/security.cmake)   # hostile input (docs/security.md)
