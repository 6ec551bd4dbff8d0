/*
 * solver_main.c — the program of a specialised solver: compiled and linked beside the
 * generated translation unit (`hyperbubble compile`, hyperbubble_add_solver()), which defines
 * hb_compiled_this_solver.  The options are hb_compiled_main's (compiled_main.c), so that no
 * header holds a program and every solver has the same command line.
 */
#include "hb_compiled.h"

int main(int argc, char **argv) {
  return hb_compiled_main(argc, argv, &hb_compiled_this_solver);
}
