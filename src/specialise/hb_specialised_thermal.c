/*
 * hb_specialised_thermal.c — the library side of a compiled solver of a thermal scene
 * (hb_specialised.h, hb_cs_solve_thermal): the library's solver with the specialised wall
 * equation.  Its own file, so that code that only needs the groups (hb_specialised.c, the RHS
 * equality test) does not pull the solver and SUNDIALS into its link.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "hb_internal.h"
#include "hb_specialised.h"

/* A compiled solver of a thermal scene: the library's solver (field, stepper, events, summary:
 * PATH_THERMAL / PATH_CVODE of hb_solver.c) with the specialised wall equation plugged into
 * hb_rhs_thermal, so that only km_wall differs from `hyperbubble run`. */
int hb_cs_solve_thermal(const hb_scene *scene, const char *method, hb_cs_wall_fn wall,
                        hb_cs_params *F, long repeat, double *best_s,
                        void (*on_event)(void *ctx, hb_event_kind kind, double t, double R),
                        void *ctx, hb_summary *sum, char *err, size_t errlen) {
  hb_scene *own = NULL;
  const hb_config *cfg = hb_scene_config(scene);
  if (method != NULL && strcmp(method, cfg->method) != 0) {
    /* the solver's method on a copy of the scene, as `--set solve.method=M` would set it */
    char set[64];
    snprintf(set, sizeof set, "solve.method=%s", method);
    if (hb_scene_clone(scene, &own, err, errlen) != 0 || hb_scene_set(own, set, err, errlen) != 0) {
      hb_scene_free(own);
      return 2;
    }
    scene = own;
  }
  hb_solver *s = NULL;
  if (hb_solver_alloc(scene, on_event != NULL ? HB_RECORD_EVENTS : 0u, &s, err, errlen) != 0) {
    hb_scene_free(own);
    return 2;
  }
  hb_solver_set_wall_(s, wall, F);
  double best = -1.0;
  for (long r = 0; r < (repeat > 0 ? repeat : 1); r++) {
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    hb_solver_run(s);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    const double dt = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    if (best < 0.0 || dt < best)
      best = dt;
  }
  if (best_s != NULL)
    *best_s = best;
  *sum = *hb_solver_summary(s);
  const hb_event *ev = hb_solver_events(s);
  for (size_t i = 0; on_event != NULL && i < hb_solver_event_count(s); i++)
    on_event(ctx, ev[i].kind, ev[i].t, ev[i].R);
  hb_solver_free(s);
  hb_scene_free(own);
  return 0;
}
