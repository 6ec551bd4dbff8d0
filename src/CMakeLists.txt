# Runtime.  Each area keeps its own fragment so that they can grow independently:
#   rk/rk.cmake    — hand-written embedded Runge–Kutta steppers (target hb_rk)
#   runtime.cmake  — scene, forcing, equations, solver, I/O, library and CLI
include(${CMAKE_CURRENT_SOURCE_DIR}/rk/rk.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/runtime.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sweep.cmake)   # sweeps
