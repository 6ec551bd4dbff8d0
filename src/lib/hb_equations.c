/*
 * hb_equations.c — the bubble-wall equation in dimensionless form.
 *
 * State y = (x, v) with x = R/R0, v = Rdot/U, time tau = t U/R0,
 * U = sqrt(p0/rho); pressures are scaled by p0 = rho U^2.  Dimensionless
 * groups: mu_h = mu/(rho U R0), S_h = S/(p0 R0), inv_c = U/c (0 if c = inf).
 */
#include <math.h>

#include "hb_internal.h"
#include "hb_thermal.h"

void hb_rhs_setup(hb_rhs_ctx *c, const hb_config *cfg, hb_forcing *f) {
  c->model = cfg->model;
  c->params = cfg->params;
  c->L_min = 0.0;
  c->L_max = INFINITY;
  cfg->model->domain(cfg->params, &c->L_min, &c->L_max);
  c->forcing = f;
  c->equation = cfg->equation;
  c->p0 = cfg->ambient_pressure;
  c->R0 = cfg->radius;
  c->U = sqrt(cfg->ambient_pressure / cfg->density);
  c->tscale = c->R0 / c->U;
  c->inv_c = (cfg->equation == HB_EQ_KELLER_MIKSIS && isfinite(cfg->sound_speed))
                 ? c->U / cfg->sound_speed
                 : 0.0;
  c->mu_h = cfg->viscosity / (cfg->density * c->U * c->R0);
  c->S_h = cfg->surface_tension / (c->p0 * c->R0);
  c->pv_h = cfg->vapour_pressure / c->p0;
  c->pG_h = cfg->gas_pressure / c->p0;
  c->k3 = 3.0 * cfg->polytropic_exponent;
  c->th = NULL;
  c->wall = NULL;
  c->wall_params = NULL;
  c->nrhs = 0;
  c->n_domain = 0;
  c->last_fail = HB_RHS_OK;
}

static int reject(hb_rhs_ctx *c, int why) {
  c->last_fail = why;
  if (why == HB_RHS_DOMAIN) {
    c->n_domain++;
  }
  return why;
}

/*
 * Rayleigh–Plesset (2.17) and Keller–Miksis (2.19)–(2.20), Gaudron et al.
 * (2015), with the erratum fixes (docs/errata.md): E/rho in the bracket of
 * (2.19), and 4 mu Rdot/R (mu = rho nu, in Pa) in p_a of (2.20):
 *
 *   p_a = p_B - 2S/R - 4 mu Rdot/R - E,      p_B = p_v + p_G0 (R0/R)^(3k)   (2.13)
 *   (1 - Rdot/c) R Rddot + 3/2 (1 - Rdot/(3c)) Rdot^2
 *       = (1 + Rdot/c)(p_a - p_inf)/rho + R/(rho c) d(p_a - p_inf)/dt.       (2.19)
 *
 * d p_a/dt = dp_B/dt + 2S Rdot/R^2 - 4 mu (Rddot/R - Rdot^2/R^2) - dE/dL Rdot/R0
 * contains Rddot through the viscous term; it is moved to the left, so Rddot
 * is solved exactly (not lagged):
 *
 *   Rddot [(1 - Rdot/c) R + 4 mu/(rho c)] = (1 + Rdot/c)(p_a - p_inf)/rho
 *       - 3/2 (1 - Rdot/(3c)) Rdot^2
 *       + R/(rho c) [dp_B/dt + 2S Rdot/R^2 + 4 mu Rdot^2/R^2 - dE/dL Rdot/R0 - dp_inf/dt].
 *
 * With c = inf (inv_c = 0) this is exactly (2.17), Rayleigh–Plesset.
 *
 * km_rddot is the one implementation: it returns the right-hand side of the last equation
 * (*lhs_out the bracket Rddot is multiplied by) at (tau, x, v), x in the model's domain.  *scale
 * (when not NULL) gets the largest magnitude of the terms whose sum forms the right-hand side,
 * times (1 + |v/c|): the size of the rounding error of Rddot * lhs, for the specialised-vs-generic
 * equality test (hb_compile.h).  Inlined into both callers; in hb_rhs scale is NULL and its
 * computation is dropped. */
/* The scaled elastic and forcing terms of one evaluation (for km_rddot's rounding scale). */
typedef struct km_terms {
  double E, dE, pinf_h, dpinf_h;
} km_terms;

/* The equation above for a given bubble pressure pB and its tau-derivative dpB (scaled by p0):
 * the right-hand side, *lhs_out the bracket of Rddot, *t the terms it used.  km_rddot takes pB
 * from (2.13), hb_rhs_thermal from (T1) of hb_thermal.c. */
static inline double km_wall(const hb_rhs_ctx *c, double tau, double x, double v, double pB,
                             double dpB, double *lhs_out, km_terms *t) {
  hb_elastic el;
  c->model->elastic(x, c->params, &el);
  double pinf, dpinf;
  hb_forcing_eval(c->forcing, tau * c->tscale, &pinf, &dpinf);
  const double E = el.E / c->p0, dE = el.dE_dL / c->p0; /* dE/dL, scaled */
  const double pinf_h = pinf / c->p0, dpinf_h = dpinf * c->tscale / c->p0;
  const double pa = pB - 2.0 * c->S_h / x - 4.0 * c->mu_h * v / x - E; /* (2.20), fixed */
  const double ic = c->inv_c;
  *lhs_out = (1.0 - v * ic) * x + 4.0 * c->mu_h * ic;
  *t = (km_terms){E, dE, pinf_h, dpinf_h};
  return (1.0 + v * ic) * (pa - pinf_h) - 1.5 * (1.0 - v * ic / 3.0) * v * v +
         x * ic *
             (dpB + 2.0 * c->S_h * v / (x * x) + 4.0 * c->mu_h * v * v / (x * x) - dE * v -
              dpinf_h);
}

static inline double km_rddot(const hb_rhs_ctx *c, double tau, double x, double v, double *lhs_out,
                              double *scale) {
  const double gas = c->pG_h * pow(x, -c->k3); /* (2.13) */
  const double pB = c->pv_h + gas, dpB = -c->k3 * gas * v / x;
  km_terms t;
  double lhs;
  const double rhs = km_wall(c, tau, x, v, pB, dpB, &lhs, &t);
  const double ic = c->inv_c, E = t.E, dE = t.dE, pinf_h = t.pinf_h, dpinf_h = t.dpinf_h;
  if (scale != NULL) {
    const double terms[] = {c->pv_h,
                            gas,
                            2.0 * c->S_h / x,
                            4.0 * c->mu_h * v / x,
                            E,
                            pinf_h,
                            1.5 * v * v,
                            x * ic * c->k3 * gas * v / x,
                            ic * 2.0 * c->S_h * v / x,
                            ic * 4.0 * c->mu_h * v * v / x,
                            x * ic * dE * v,
                            x * ic * dpinf_h};
    double big = 0.0;
    for (size_t k = 0; k < sizeof terms / sizeof terms[0]; k++)
      big = fmax(big, fabs(terms[k]));
    *scale = big * (1.0 + fabs(v * ic));
  }
  *lhs_out = lhs;
  return rhs;
}

/* HB_RHS_OK for a state the equations can be evaluated at, else the rejection: R <= 0, R/R0
 * outside the model's domain, non-finite values. */
static inline int state_check(hb_rhs_ctx *c, double x, double v) {
  if (!isfinite(x) || !isfinite(v)) {
    return reject(c, HB_RHS_NONFINITE);
  }
  if (!(x > 0.0)) {
    return reject(c, HB_RHS_NONPOSITIVE);
  }
  if (!(x > c->L_min && x < c->L_max)) {
    return reject(c, HB_RHS_DOMAIN);
  }
  return HB_RHS_OK;
}

/* Returns HB_RHS_OK, or a positive code (step to be rejected and retried smaller): R <= 0,
 * R/R0 outside the model's domain, non-finite values. */
int hb_rhs(double tau, const double y[], double dydt[], void *vctx) {
  hb_rhs_ctx *c = vctx;
  c->nrhs++;
  const double x = y[0], v = y[1];
  const int bad = state_check(c, x, v);
  if (bad != HB_RHS_OK) {
    return bad;
  }
  double lhs;
  const double rhs = km_rddot(c, tau, x, v, &lhs, NULL);
  dydt[0] = v;
  dydt[1] = rhs / lhs;
  if (!isfinite(dydt[1]) || !(lhs > 0.0)) {
    return reject(c, HB_RHS_NONFINITE);
  }
  return HB_RHS_OK;
}

/* The wall rows of a thermal state (x, v, p = y[0..2], dp/dtau = dp): dydt[0..2], the left-hand
 * side returned.  The wall equation is a compiled solver's (hb_cs_wall_fn: km_wall with the
 * scene's constants folded) where one is set, else km_wall; hb_rhs_thermal and
 * hb_rhs_thermal_wall share it, so a step's end sees the equation its stages saw. */
static double thermal_wall(const hb_rhs_ctx *c, double tau, const double y[], double dp,
                           double dydt[]) {
  const double x = y[0], v = y[1];
  double lhs;
  km_terms t;
  const double rhs = c->wall != NULL ? c->wall(tau, x, v, y[2], dp, &lhs, c->wall_params)
                                     : km_wall(c, tau, x, v, y[2], dp, &lhs, &t);
  dydt[0] = v;
  dydt[1] = rhs / lhs;
  dydt[2] = dp;
  return lhs;
}

/* hb_thermal_rhs's or hb_thermal_dp's refusal as an HB_RHS_* code: -2 the wall boils; else a
 * field's domain (HB_RHS_FIELD) where the state itself is finite with p > 0, or non-finite */
static int thermal_refusal(const hb_rhs_ctx *c, const double y[], int trc) {
  if (trc == -2) {
    return HB_RHS_BOILING;
  }
  for (size_t i = 0; i < c->th->dim; i++) {
    if (!isfinite(y[i])) {
      return HB_RHS_NONFINITE;
    }
  }
  return y[2] > 0.0 ? HB_RHS_FIELD : HB_RHS_NONFINITE;
}

int hb_rhs_thermal(double tau, const double y[], double dydt[], void *vctx) {
  hb_rhs_ctx *c = vctx;
  c->nrhs++;
  const double x = y[0], v = y[1];
  const int bad = state_check(c, x, v);
  if (bad != HB_RHS_OK) {
    return bad;
  }
  double dp = 0.0;
  const int trc = hb_thermal_rhs(c->th, y, &dp, dydt);
  if (trc != 0) {
    return reject(c, thermal_refusal(c, y, trc));
  }
  const double lhs = thermal_wall(c, tau, y, dp, dydt);
  for (size_t i = 0; i < c->th->dim; i++) {
    if (!isfinite(dydt[i])) {
      return reject(c, HB_RHS_NONFINITE);
    }
  }
  if (!(lhs > 0.0)) {
    return reject(c, HB_RHS_NONFINITE);
  }
  return HB_RHS_OK;
}

double hb_rhs_wall(const hb_rhs_ctx *c, double tau, double x, double v, double pB, double dpB,
                   double *lhs, double *scale) {
  km_terms t;
  const double rhs = km_wall(c, tau, x, v, pB, dpB, lhs, &t);
  if (scale != NULL) {
    const double ic = c->inv_c;
    const double terms[] = {pB,
                            2.0 * c->S_h / x,
                            4.0 * c->mu_h * v / x,
                            t.E,
                            t.pinf_h,
                            1.5 * v * v,
                            x * ic * dpB,
                            ic * 2.0 * c->S_h * v / x,
                            ic * 4.0 * c->mu_h * v * v / x,
                            x * ic * t.dE * v,
                            x * ic * t.dpinf_h};
    double big = 0.0;
    for (size_t k = 0; k < sizeof terms / sizeof terms[0]; k++)
      big = fmax(big, fabs(terms[k]));
    *scale = big * (1.0 + fabs(v * ic));
  }
  return rhs;
}

int hb_rhs_thermal_wall(double tau, const double y[], double dydt[3], void *vctx) {
  hb_rhs_ctx *c = vctx;
  const double x = y[0], v = y[1];
  const int bad = state_check(c, x, v);
  if (bad != HB_RHS_OK) {
    return bad;
  }
  double dp = 0.0;
  const int trc = hb_thermal_dp(c->th, y, &dp);
  if (trc != 0) {
    return reject(c, thermal_refusal(c, y, trc));
  }
  const double lhs = thermal_wall(c, tau, y, dp, dydt);
  if (!isfinite(dydt[1]) || !isfinite(dp) || !(lhs > 0.0)) {
    return reject(c, HB_RHS_NONFINITE);
  }
  return HB_RHS_OK;
}

double hb_rhs_rounding_scale(const hb_rhs_ctx *c, double tau, const double y[], double *lhs) {
  double scale = 0.0;
  (void)km_rddot(c, tau, y[0], y[1], lhs, &scale);
  return scale;
}

void hb_rhs_pressures(const hb_rhs_ctx *c, double tau, const double y[], double *pB, double *pinf,
                      double *E) {
  hb_elastic el = {0.0, 0.0, 0.0};
  double dp;
  if (y[0] > c->L_min && y[0] < c->L_max) {
    c->model->elastic(y[0], c->params, &el);
  }
  hb_forcing_eval(c->forcing, tau * c->tscale, pinf, &dp);
  *pB = c->th != NULL ? c->p0 * y[2] /* (T1): y is the whole thermal state */
                      : c->p0 * (c->pv_h + c->pG_h * pow(y[0], -c->k3)); /* (2.13) */
  *E = el.E;
}
