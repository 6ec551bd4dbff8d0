# The C of the project, one folder per part (docs/design.md, "The tree"):
#   rk/          hand-written embedded Runge–Kutta steppers (target hb_rk; template hb_rk_inline.h)
#   lib/         the library libhyperbubble: scene, forcing, equations, solver, events, outputs
#   specialise/  specialised solvers: the contract headers and loop template that generated C
#                includes, and their library side (compiled into libhyperbubble)
#   cli/         the `hyperbubble` command line (run, analyze, compile, sweep, ...)
#   plot/        the plotting scripts the CLI runs (Python + matplotlib)
include(${CMAKE_CURRENT_SOURCE_DIR}/rk/rk.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/lib/lib.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep.cmake)
