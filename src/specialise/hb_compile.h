/*
 * hb_compile.h — what `hyperbubble compile` and a compiled (specialised) solver share.
 *
 * The dimensionless groups of a scene, computed in ONE place (from the runtime's own
 * hb_rhs_setup, so a specialised right-hand side folds exactly the numbers the generic one
 * uses): `hyperbubble compile` writes them to the resolved-scene JSON that derive/scene_rhs.py
 * folds into C; a compiled solver recomputes them from the scene it loads (after --set) and
 * uses the free ones at run time and checks the folded ones (a --set of a folded key is an
 * error, not a silently ignored override).  What generated code sees is hb_specialised.h; this
 * header adds the build tree's tools (the RHS equality test).  Not installed.
 */
#ifndef HB_COMPILE_H
#define HB_COMPILE_H

#include <math.h>
#include <string.h>

#include "hb_internal.h"
#include "hb_specialised.h"

typedef int (*hb_cs_rhs_fn)(double tau, const double *y, double *dy, void *params);

/* splitmix64 -> uniform [0, 1) (deterministic random states for the equality test) */
static inline double hb_cs_uniform(unsigned long long *st) {
  unsigned long long z = (*st += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return (double)(z >> 11) * 0x1.0p-53;
}

/*
 * Specialised vs generic RHS (hb_rhs) at n random states (x log-uniform in the model's
 * domain within [0.05, 20], v in [-20, 20], tau in [0, tau_end]).  The error of R-ddot is
 * measured in ulps of the largest term of the sum that forms it, |term|/lhs (a plain relative
 * error is meaningless near equilibrium, where the sum cancels to ~0).  Returns the worst
 * ratio; *n_ok counts states both accept, *n_mismatch those where only one accepts.
 */
static inline double hb_cs_compare_rhs(const hb_config *cfg, hb_forcing *forcing, hb_cs_rhs_fn fn,
                                       hb_cs_params *F, int n, unsigned long long seed, int *n_ok,
                                       int *n_mismatch) {
  hb_rhs_ctx c;
  hb_rhs_setup(&c, cfg, forcing);
  const double lo = log(fmax(c.L_min * 1.0001, 0.05)), hi = log(fmin(c.L_max / 1.0001, 20.0));
  const double tau_end = cfg->t_end / c.tscale;
  double worst = 0.0;
  *n_ok = *n_mismatch = 0;
  for (int i = 0; i < n; i++) {
    const double x = exp(lo + (hi - lo) * hb_cs_uniform(&seed));
    const double v = 40.0 * hb_cs_uniform(&seed) - 20.0;
    const double tau = tau_end * hb_cs_uniform(&seed);
    const double y[2] = {x, v};
    double dg[2] = {0.0, 0.0}, ds[2] = {0.0, 0.0};
    const int rg = hb_rhs(tau, y, dg, &c), rs = fn(tau, y, ds, F);
    if ((rg == 0) != (rs == 0)) {
      (*n_mismatch)++;
      continue;
    }
    if (rg != 0)
      continue;
    (*n_ok)++;
    /* the rounding scale of the terms of (2.19) as hb_equations.c forms them, and of
     * p_inf = p0 + A f(t): where they cancel, p_inf ~ 0 carries the rounding of p0 and A */
    double lhs;
    const double ic = c.inv_c;
    double big = hb_rhs_rounding_scale(&c, tau, y, &lhs);
    big = fmax(big, fmax(1.0, fabs(cfg->amplitude) / c.p0) * (1.0 + fabs(v * ic)));
    const double ulp = big / lhs * 0x1.0p-52;
    const double e = fabs(ds[1] - dg[1]) / (ulp > 0.0 ? ulp : 0x1.0p-1074);
    if (ds[0] != dg[0])
      worst = HUGE_VAL;
    if (e > worst)
      worst = e;
  }
  return worst;
}

#endif /* HB_COMPILE_H */
