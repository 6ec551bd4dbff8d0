/*
 * hb_compiled.h — what a specialised solver's translation unit (generated RHS + the loop
 * instantiated by hb_compile_driver.h) hands to the ordinary code that drives it
 * (compiled_main.c, in libhyperbubble): its identity and two entry points.  Nothing of the
 * program (options, --map, --check-rhs, the summary JSON) sits in the generated file.
 */
#ifndef HB_COMPILED_H
#define HB_COMPILED_H

#include <stddef.h>

#include "hb_kernel.h"
#include "hb_specialised.h"
#include "hyperbubble.h"

#define HB_COMPILED_ABI 2 /* 2: wall (thermal scenes) */

typedef struct hb_compiled_solver {
  int abi; /* HB_COMPILED_ABI */
  const char *scene_path, *model_name, *equation, *forcing, *default_method;
  const char *const *free_keys; /* NULL-terminated */
  const char *const *methods;   /* NULL-terminated: the steppers compiled in */
  /* the specialised RHS, params an hb_cs_params (hb_compile.h); NULL for a thermal scene */
  int (*rhs)(double tau, const double *y, double *dy, void *params);
  /* the loaded scene against what was folded (g: its groups, hb_cs_groups): 0, or 2 with the
   * reason in err */
  int (*check_scene)(const hb_config *cfg, const double *g, char *err, size_t errlen);
  /* Solve `scene` with `method` (NULL: the default) `repeat` >= 1 times; *best_s (if not
   * NULL) the fastest solve in s.  Every located extremum goes to on_event (if not NULL);
   * isolate_all: root isolation of Rdot on every step's dense output (hb_events.h).
   * HB_KERNEL_SOLVED with *sum, or HB_KERNEL_SETUP / HB_KERNEL_MISMATCH with err. */
  int (*solve)(const hb_scene *scene, const char *method, long repeat, double *best_s,
               hb_kernel_event_fn on_event, void *ctx, int isolate_all, hb_summary *sum, char *err,
               size_t errlen);
  /* a thermal scene's specialised wall equation (solved in the library's solver, with the
   * library's field; docs/thermal.md), else NULL */
  hb_cs_wall_fn wall;
} hb_compiled_solver;

/* main() of every compiled solver (compiled_main.c): its options are documented there. */
int hb_compiled_main(int argc, char **argv, const hb_compiled_solver *solver);

/* Defined by the generated translation unit (hb_compile_driver.h), run by solver_main.c. */
extern const hb_compiled_solver hb_compiled_this_solver;

#endif
