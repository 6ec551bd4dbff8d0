# Hostile-input regression tests (docs/security.md): every attack of the trust model has a test
# here, next to a benign twin that must still succeed, so that a refusal cannot come from
# something unrelated breaking.  Label "security".  One fragment per area:
#   spec.cmake    spec files: expression language, identifiers, emitted C, symbolic budget (Python)
#   output.cmake  what the tool writes: clobbering, checked writes, --plot, --resume journal
#   input.cmake   scene files and the CLI: injection into compiled solvers, nesting, NUL, sizes,
#                 integer ranges, interrupting the compiler, the smaller gaps
include(${CMAKE_CURRENT_LIST_DIR}/spec.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/output.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/input.cmake)
