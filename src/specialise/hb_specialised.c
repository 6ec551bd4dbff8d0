/*
 * hb_specialised.c — the library side of hb_specialised.h (specialised solvers and kernels).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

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
