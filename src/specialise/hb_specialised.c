/*
 * hb_specialised.c — the library side of hb_specialised.h (specialised solvers and kernels).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "hb_internal.h"
#include "hb_specialised.h"

/* The groups of `cfg`, from the runtime's own set-up (identical numbers). */
void hb_cs_groups(const hb_config *cfg, double g[HB_CS_N_GROUPS]) {
  hb_rhs_ctx c;
  hb_rhs_setup(&c, cfg, NULL);
  memset(g, 0, sizeof(double) * HB_CS_N_GROUPS);
  g[HB_CS_INV_C] = c.inv_c;
  g[HB_CS_MU_H] = c.mu_h;
  g[HB_CS_S_H] = c.S_h;
  g[HB_CS_PV_H] = c.pv_h;
  g[HB_CS_PG_H] = c.pG_h;
  g[HB_CS_K3] = c.k3;
  g[HB_CS_INV_P0] = 1.0 / c.p0;
  g[HB_CS_PSTEP_H] = (cfg->ambient_pressure + cfg->amplitude) / c.p0;
  const double w = 2.0 * M_PI * cfg->frequency;
  g[HB_CS_SA_H] = cfg->sign * cfg->amplitude / c.p0;
  g[HB_CS_W] = w;
  g[HB_CS_TSCALE] = c.tscale;
  g[HB_CS_PHASE] = cfg->phase;
  g[HB_CS_SAW_H] = cfg->sign * cfg->amplitude * w * c.tscale / c.p0;
  g[HB_CS_L_MIN] = c.L_min;
  g[HB_CS_L_MAX] = c.L_max;
}

/* Fill the run-time parameters of a specialised RHS from a loaded scene. */
void hb_cs_params_fill(hb_cs_params *F, const hb_config *cfg, hb_forcing *forcing) {
  memset(F, 0, sizeof *F);
  hb_cs_groups(cfg, F->g);
  for (int i = 0; i < HB_MODEL_MAX_PARAMS; i++)
    F->model[i] = cfg->params[i];
  F->forcing = forcing;
  F->tscale = F->g[HB_CS_TSCALE];
  F->p0 = cfg->ambient_pressure;
}

int hb_cs_forcing_open(const hb_scene *scene, hb_forcing **out) {
  *out = NULL;
  hb_forcing *f = calloc(1, sizeof *f);
  if (f == NULL) {
    return -1;
  }
  if (hb_forcing_init(f, hb_scene_config(scene), scene->tab_interp) != 0) {
    free(f);
    return -1;
  }
  *out = f;
  return 0;
}

void hb_cs_forcing_close(hb_forcing *f) {
  if (f != NULL) {
    hb_forcing_free(f);
    free(f);
  }
}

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
