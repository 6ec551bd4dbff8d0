/*
 * hb_elastic_eval.c — the elastic term E(L) of a model and dE/dL over an array of stretches,
 * for hosts that evaluate a law on many points at once (the Python package's hb.elastic).
 * One loop over the model's own `elastic` (the function the right-hand side calls), so the
 * values are bit-identical to those the solver uses.
 */
#include <math.h>
#include <stdio.h>

#include "hyperbubble.h"

int hb_elastic_eval(const hb_model *m, const double *params, size_t n, const double *L, double *E,
                    double *dE_dL, char *err, size_t errlen) {
  if (m == NULL || (m->n_params > 0 && params == NULL) ||
      (n > 0 && (L == NULL || E == NULL || dE_dL == NULL))) {
    if (err != NULL && errlen > 0) {
      snprintf(err, errlen, "hb_elastic_eval: NULL argument");
    }
    return HB_E_ARG;
  }
  for (int k = 0; k < m->n_params; k++) {
    const hb_param_info *q = &m->params[k];
    double v = params[k];
    if (!isfinite(v) || v < q->min_value || v > q->max_value) {
      if (err != NULL && errlen > 0) {
        snprintf(err, errlen, "parameter '%s' = %g: expected a finite number in [%g, %g] %s",
                 q->name, v, q->min_value, q->max_value, q->unit);
      }
      return HB_E_ARG;
    }
  }
  double lo, hi;
  m->domain(params, &lo, &hi);
  for (size_t i = 0; i < n; i++) {
    double x = L[i];
    if (x > lo && x < hi) {
      hb_elastic e;
      m->elastic(x, params, &e);
      E[i] = e.E;
      dE_dL[i] = e.dE_dL;
    } else {
      E[i] = NAN;
      dE_dL[i] = NAN;
    }
  }
  return 0;
}
