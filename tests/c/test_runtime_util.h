/* test_runtime_util.h — scene builders shared by the runtime tests. */
#ifndef TEST_RUNTIME_UTIL_H
#define TEST_RUNTIME_UTIL_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hyperbubble.h"

/* The paper's §4 medium and bubble (c = 1500, p_v = 2300, S = 0.05, nu = 1e-6,
 * rho = 1000, p0 = 1 bar, R0 = 10 um), with a 100 bar step, KM, k = 1.4.
 * `model` without [medium.parameters] when eta < 0 (model defaults). */
static inline hb_scene *tu_scene(const char *model, double eta, const char *const *sets) {
  char text[2048], err[1024], params[128] = "";
  if (eta >= 0.0) {
    snprintf(params, sizeof params, "[medium.parameters]\nshear_modulus = %.17g\n", eta);
  }
  snprintf(text, sizeof text,
           "schema = 1\n[medium]\nmodel = \"%s\"\ndensity = 1000.0\nsound_speed = 1500.0\n"
           "viscosity = 1.0e-3\nsurface_tension = 0.05\n%s"
           "[bubble]\nradius = 10.0e-6\npolytropic_exponent = 1.4\nvapour_pressure = 2300.0\n"
           "[forcing]\ntype = \"step\"\nambient_pressure = 1.0e5\namplitude = 1.0e7\n"
           "[solve]\nequation = \"keller_miksis\"\nt_end = 3.0e-7\n",
           model, params);
  hb_scene *s = NULL;
  if (hb_scene_load_string(text, "test-scene", &s, err, sizeof err) != 0) {
    fprintf(stderr, "tu_scene: %s\n", err);
    return NULL;
  }
  for (size_t i = 0; sets != NULL && sets[i] != NULL; i++) {
    if (hb_scene_set(s, sets[i], err, sizeof err) != 0) {
      fprintf(stderr, "tu_scene: %s\n", err);
      hb_scene_free(s);
      return NULL;
    }
  }
  return s;
}

/* Run a scene; returns the solver (caller frees) or NULL. */
static inline hb_solver *tu_run(const hb_scene *s, unsigned record) {
  hb_solver *v = NULL;
  char err[512];
  if (s == NULL || hb_solver_alloc(s, record, &v, err, sizeof err) != 0) {
    return NULL;
  }
  hb_solver_run(v);
  return v;
}

static inline double tu_rel(double a, double b) {
  return fabs(a - b) / fabs(b);
}

#endif
