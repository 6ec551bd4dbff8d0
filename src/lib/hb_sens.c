/*
 * hb_sens.c — forward sensitivities of R(t) to scene keys (docs/fitting.md, "Sensitivities").
 *
 * The state y = (x, v) of hb_equations.c is integrated together with s_k = d(x, v)/d sigma_k,
 * sigma_k = theta_k / c_k (c_k = |theta_k|, or a natural scale of the key where theta_k = 0), by
 * the forward sensitivity equations
 *
 *   ds_x/dtau = s_v,
 *   ds_v/dtau = F_x s_x + F_v s_v + sum_q F_q dq/dsigma_k,     F_x = dF/dx + F_E E' + F_dE E'',
 *
 * q running over the groups (ic, mu_h, S_h, pv_h, pG_h, k3) and the elastic term E(x; p)/p0 and
 * its stretch derivative.  The partial derivatives of F = Rddot_h come from
 * generated/hb_km_sens.h (derived by derive/scene_sens.py from the one symbolic equation the
 * specialised solvers use); dq/dsigma_k from the resolution of the scene (hb_scene.c: p_G0 by
 * (2.13)-(2.14) or from R_eq, Rdot(0) "paper").  The derivatives of E and dE/dL with respect
 * to a model parameter are the model's elastic_dp (derived symbolically by derive/emit.py); for
 * a model without one (written by hand), a 4-point Richardson central difference of its E(L; p)
 * and dE/dL(L; p) at the current stretch (truncation O(h^4) at h = 1e-3 relative: about 1e-12
 * relative), a pointwise derivative, not a difference of solutions.
 *
 * The augmented system (2 + 2K values) runs on a src/rk method with dense output, the
 * sensitivities in the error norm; R, Rdot and dR/dtheta come from the dense output at the
 * requested times.  R = R0 x(t/T), T = R0/U, so for theta = R0 the time scale contributes:
 * dR/dR0 = x + s_x - v tau.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hb_internal.h"
#include "hb_km_sens.h"
#ifdef HB_HAVE_RK
#include "hb_rk.h"
#endif

enum { G_IC, G_MU, G_S, G_PV, G_PG, G_K3, G_N };

typedef struct sens_key {
  int param;      /* model parameter index, or -1 */
  double scale;   /* c_k: theta = c_k sigma */
  double dg[G_N]; /* d group / d sigma */
  double dx0, dv0;
  int radius; /* theta = R0: the time scale and R = R0 x contribute at output */
} sens_key;

typedef struct sens_ctx {
  hb_rhs_ctx rhs;
  double g[G_N];
  size_t nk, n_param_keys;
  sens_key k[HB_SENS_MAX_KEYS];
  double p[HB_MODEL_MAX_PARAMS]; /* a copy, perturbed for dE/dp */
} sens_ctx;

static int given(const hb_scene *s, const char *key, int *is_string) {
  int found = 0;
  for (size_t i = 0; i < s->n_vals; i++) {
    if (strcmp(s->vals[i].key, key) == 0) {
      found = 1;
      if (is_string != NULL)
        *is_string = s->vals[i].type == HB_TV_STRING;
    }
  }
  return found;
}

/* E/p0 and (dE/dL)/p0 at x for parameter j moved by d (SI). */
static void elastic_at(sens_ctx *c, double x, int j, double d, double *E, double *dE) {
  const double keep = c->p[j];
  hb_elastic el;
  c->p[j] = keep + d;
  c->rhs.model->elastic(x, c->p, &el);
  c->p[j] = keep;
  *E = el.E / c->rhs.p0;
  *dE = el.dE_dL / c->rhs.p0;
}

/* d(E, dE)/d sigma for parameter j: Richardson extrapolation of central differences,
 * (4 D(h/2) - D(h))/3 with D(h) = (f(p + h) - f(p - h))/(2h), error O(h^4). */
static void elastic_dp(sens_ctx *c, double x, int j, double scale, double *dEp, double *ddEp) {
  const double h = 1e-3 * scale;
  double Ep, Em, gp, gm, Ep2, Em2, gp2, gm2;
  elastic_at(c, x, j, h, &Ep, &gp);
  elastic_at(c, x, j, -h, &Em, &gm);
  elastic_at(c, x, j, 0.5 * h, &Ep2, &gp2);
  elastic_at(c, x, j, -0.5 * h, &Em2, &gm2);
  const double D1 = (Ep - Em) / (2.0 * h), D2 = (Ep2 - Em2) / h;
  const double G1 = (gp - gm) / (2.0 * h), G2 = (gp2 - gm2) / h;
  *dEp = (4.0 * D2 - D1) / 3.0 * scale;
  *ddEp = (4.0 * G2 - G1) / 3.0 * scale;
}

static int sens_rhs(double tau, const double y[], double dy[], void *vp) {
  sens_ctx *c = vp;
  hb_rhs_ctx *r = &c->rhs;
  r->nrhs++;
  const double x = y[0], v = y[1];
  if (!isfinite(x) || !isfinite(v)) {
    r->last_fail = HB_RHS_NONFINITE;
    return HB_RHS_NONFINITE;
  }
  if (!(x > 0.0)) {
    r->last_fail = HB_RHS_NONPOSITIVE;
    return HB_RHS_NONPOSITIVE;
  }
  if (!(x > r->L_min && x < r->L_max)) {
    r->n_domain++;
    r->last_fail = HB_RHS_DOMAIN;
    return HB_RHS_DOMAIN;
  }
  hb_elastic el;
  r->model->elastic_d2(x, r->params, &el);
  double pinf, dpinf;
  hb_forcing_eval(r->forcing, tau * r->tscale, &pinf, &dpinf);
  double d[HB_KS_N];
  hb_km_sens(x, v, c->g, el.E / r->p0, el.dE_dL / r->p0, pinf / r->p0, dpinf * r->tscale / r->p0,
             d);
  dy[0] = v;
  dy[1] = d[HB_KS_F];
  const double Fx = d[HB_KS_X] + d[HB_KS_E] * el.dE_dL / r->p0 + d[HB_KS_DE] * el.d2E_dL2 / r->p0;
  static const int gi[G_N] = {HB_KS_IC, HB_KS_MU, HB_KS_S, HB_KS_PV, HB_KS_PG, HB_KS_K3};
  int ok = isfinite(dy[1]);
  double dEp_all[HB_MODEL_MAX_PARAMS], dgp_all[HB_MODEL_MAX_PARAMS];
  if (c->n_param_keys > 0 && r->model->elastic_dp != NULL) {
    r->model->elastic_dp(x, r->params, dEp_all, dgp_all);
  }
  for (size_t k = 0; k < c->nk; k++) {
    const sens_key *q = &c->k[k];
    const double sx = y[2 + 2 * k], sv = y[3 + 2 * k];
    double f = Fx * sx + d[HB_KS_V] * sv;
    for (int g = 0; g < G_N; g++)
      if (q->dg[g] != 0.0)
        f += d[gi[g]] * q->dg[g];
    if (q->param >= 0) {
      double dEp, ddEp;
      if (r->model->elastic_dp != NULL) {
        dEp = dEp_all[q->param] * q->scale / r->p0;
        ddEp = dgp_all[q->param] * q->scale / r->p0;
      } else {
        elastic_dp(c, x, q->param, q->scale, &dEp, &ddEp);
      }
      f += d[HB_KS_E] * dEp + d[HB_KS_DE] * ddEp;
    }
    dy[2 + 2 * k] = sv;
    dy[3 + 2 * k] = f;
    ok = ok && isfinite(f);
  }
  if (!ok) {
    r->last_fail = HB_RHS_NONFINITE;
    return HB_RHS_NONFINITE;
  }
  return HB_RHS_OK;
}

/* The derivatives of the groups and of the initial state with respect to one key. */
static int setup_key(const hb_scene *s, const sens_ctx *c, const char *key, sens_key *q, char *err,
                     size_t errlen) {
  const hb_config *cfg = &s->cfg;
  const hb_rhs_ctx *r = &c->rhs;
  const double p0 = r->p0, R0 = cfg->radius, U = r->U, rho = cfg->density;
  const double S = cfg->surface_tension, k = cfg->polytropic_exponent;
  const double kc = cfg->sound_speed;
  int v_paper = 0;
  const int has_v = given(s, "bubble.initial_velocity", &v_paper);
  v_paper = has_v && v_paper;
  const int pg_given = given(s, "bubble.gas_pressure", NULL);
  const int req_given = given(s, "bubble.equilibrium_radius", NULL);
  double Req = R0;
  for (size_t i = 0; i < s->n_vals; i++)
    if (strcmp(s->vals[i].key, "bubble.equilibrium_radius") == 0)
      Req = s->vals[i].num;
  const double ratio = pow(Req / R0, 3.0 * k); /* (R_eq/R0)^(3k) */
  memset(q, 0, sizeof *q);
  q->param = -1;
  double theta, nat;
  const char *pfx = "medium.parameters.";
  if (strncmp(key, pfx, strlen(pfx)) == 0) {
    const char *name = key + strlen(pfx);
    for (int j = 0; j < cfg->model->n_params; j++)
      if (strcmp(cfg->model->params[j].name, name) == 0)
        q->param = j;
    if (q->param < 0) {
      snprintf(err, errlen, "key '%s': model '%s' has no such parameter", key, cfg->model->name);
      return 2;
    }
    theta = cfg->params[q->param];
    nat = strcmp(cfg->model->params[q->param].unit, "Pa") == 0 ? p0 : 1.0;
  } else if (strcmp(key, "medium.viscosity") == 0) {
    theta = cfg->viscosity;
    nat = rho * U * R0;
    q->dg[G_MU] = 1.0 / nat;
  } else if (strcmp(key, "medium.surface_tension") == 0) {
    theta = S;
    nat = p0 * R0;
    q->dg[G_S] = 1.0 / nat;
    q->dg[G_PG] = pg_given ? 0.0 : (req_given ? 2.0 / Req * ratio : 2.0 / R0) / p0;
  } else if (strcmp(key, "bubble.gas_pressure") == 0) {
    theta = cfg->gas_pressure;
    nat = p0;
    q->dg[G_PG] = 1.0 / p0;
  } else if (strcmp(key, "bubble.vapour_pressure") == 0) {
    theta = cfg->vapour_pressure;
    nat = p0;
    q->dg[G_PV] = 1.0 / p0;
    q->dg[G_PG] = pg_given ? 0.0 : -(req_given ? ratio : 1.0) / p0;
    q->dv0 = v_paper ? 1.0 / (rho * kc * U) : 0.0;
  } else if (strcmp(key, "bubble.polytropic_exponent") == 0) {
    theta = k;
    nat = 1.0;
    q->dg[G_K3] = 3.0;
    q->dg[G_PG] = req_given && !pg_given ? cfg->gas_pressure * 3.0 * log(Req / R0) / p0 : 0.0;
  } else if (strcmp(key, "medium.sound_speed") == 0) {
    if (!isfinite(kc)) {
      snprintf(err, errlen, "key '%s': no sensitivity at an infinite sound speed", key);
      return 2;
    }
    theta = kc;
    nat = kc;
    q->dg[G_IC] = -r->inv_c / kc;
    q->dv0 = v_paper ? -cfg->initial_velocity / kc / U : 0.0;
  } else if (strcmp(key, "bubble.equilibrium_radius") == 0) {
    theta = Req;
    nat = R0;
    q->dg[G_PG] = (cfg->gas_pressure * 3.0 * k / Req - 2.0 * S / (Req * Req) * ratio) / p0;
  } else if (strcmp(key, "bubble.radius") == 0) {
    if (cfg->forcing != HB_FORCING_CONSTANT) {
      snprintf(err, errlen,
               "key '%s': sensitivities to R0 (the time scale) need constant forcing; use "
               "--jacobian fd",
               key);
      return 2;
    }
    theta = R0;
    nat = R0;
    q->radius = 1;
    q->dg[G_MU] = -r->mu_h / R0;
    q->dg[G_S] = -r->S_h / R0;
    q->dg[G_PG] = pg_given
                      ? 0.0
                      : (req_given ? -3.0 * k * cfg->gas_pressure / R0 : -2.0 * S / (R0 * R0)) / p0;
    q->dx0 = given(s, "bubble.initial_radius", NULL) ? -cfg->initial_radius / (R0 * R0) : 0.0;
  } else if (strcmp(key, "bubble.initial_radius") == 0) {
    theta = cfg->initial_radius;
    nat = R0;
    q->dx0 = 1.0 / R0;
  } else if (strcmp(key, "bubble.initial_velocity") == 0) {
    if (v_paper) {
      snprintf(err, errlen, "key '%s': the scene sets it to \"paper\"; give a number", key);
      return 2;
    }
    theta = cfg->initial_velocity;
    nat = U;
    q->dv0 = 1.0 / U;
  } else {
    snprintf(err, errlen,
             "key '%s': no forward sensitivity for it (supported: medium.parameters.*, "
             "medium.viscosity, medium.surface_tension, medium.sound_speed, bubble.radius, "
             "bubble.initial_radius, bubble.initial_velocity, bubble.gas_pressure, "
             "bubble.vapour_pressure, bubble.polytropic_exponent, bubble.equilibrium_radius); "
             "use --jacobian fd",
             key);
    return 2;
  }
  q->scale = theta != 0.0 ? fabs(theta) : nat;
  for (int g = 0; g < G_N; g++)
    q->dg[g] *= q->scale;
  q->dx0 *= q->scale;
  q->dv0 *= q->scale;
  return 0;
}

int hb_sensitivities(const hb_scene *s, const char *const *keys, size_t nkeys, const double *times,
                     size_t n, double *R, double *Rdot, double *dR, long *n_rhs, char *err,
                     size_t errlen) {
  const hb_config *cfg = &s->cfg;
  if (n_rhs != NULL)
    *n_rhs = 0;
  if (cfg->thermal) {
    snprintf(err, errlen,
             "key 'thermal.gas': sensitivities are not supported for thermal scenes yet "
             "(docs/thermal.md)");
    return 2;
  }
  if (nkeys > HB_SENS_MAX_KEYS) {
    snprintf(err, errlen, "at most %d keys", HB_SENS_MAX_KEYS);
    return 2;
  }
#ifndef HB_HAVE_RK
  (void)keys, (void)times, (void)n, (void)R, (void)Rdot, (void)dR;
  snprintf(err, errlen, "built without src/rk: no stepper with dense output for sensitivities");
  return 2;
#else
  const hb_rk_method *m = hb_rk_method_find(cfg->method);
  if (m == NULL) {
    snprintf(err, errlen,
             "key 'solve.method': \"%s\" is not a method of src/rk; sensitivities need an "
             "explicit stepper with dense output (dopri5, tsit5, vern65, dop853): the implicit "
             "GSL methods would need second derivatives for their Jacobian",
             cfg->method);
    return 2;
  }
  for (size_t i = 0; i < n; i++) {
    if (!(times[i] >= 0.0) || (i > 0 && !(times[i] > times[i - 1]))) {
      snprintf(err, errlen, "times must be >= 0 and increasing (time %zu is %g s)", i, times[i]);
      return 2;
    }
  }
  sens_ctx *c = calloc(1, sizeof *c);
  hb_forcing f;
  if (c == NULL || hb_forcing_init(&f, cfg, s->tab_interp) != 0) {
    free(c);
    snprintf(err, errlen, "out of memory");
    return 2;
  }
  hb_rhs_setup(&c->rhs, cfg, &f);
  memcpy(c->p, cfg->params, sizeof c->p);
  c->g[G_IC] = c->rhs.inv_c;
  c->g[G_MU] = c->rhs.mu_h;
  c->g[G_S] = c->rhs.S_h;
  c->g[G_PV] = c->rhs.pv_h;
  c->g[G_PG] = c->rhs.pG_h;
  c->g[G_K3] = c->rhs.k3;
  c->nk = nkeys;
  int rc = 0;
  for (size_t k = 0; k < nkeys && rc == 0; k++) {
    rc = setup_key(s, c, keys[k], &c->k[k], err, errlen);
    c->n_param_keys += c->k[k].param >= 0;
  }
  const size_t dim = 2 + 2 * nkeys;
  double *y = malloc(dim * sizeof *y);
  hb_rk *rk = rc == 0 ? hb_rk_alloc(m, dim) : NULL;
  if (rc == 0 && (rk == NULL || y == NULL)) {
    snprintf(err, errlen, "out of memory");
    rc = 2;
  }
  const double ts = c->rhs.tscale;
  if (rc == 0) {
    y[0] = cfg->initial_radius / cfg->radius;
    y[1] = cfg->initial_velocity / c->rhs.U;
    for (size_t k = 0; k < nkeys; k++) {
      y[2 + 2 * k] = c->k[k].dx0;
      y[3 + 2 * k] = c->k[k].dv0;
    }
    const double tau_end = n > 0 ? times[n - 1] / ts : 0.0;
    const double hmin = fmax(cfg->h_min / ts, 4.0 * DBL_EPSILON * tau_end);
    hb_rk_control ctl = {cfg->rtol, cfg->atol, cfg->h_init / ts, hmin, 0.0, cfg->max_steps};
    int st = hb_rk_init(rk, sens_rhs, c, 0.0, y, &ctl);
    if (st != HB_RK_OK) {
      snprintf(err, errlen, "the initial state is invalid: %s", hb_rk_strerror(st));
      rc = 1;
    }
    for (size_t i = 0; i < n && rc == 0; i++) {
      const double tau = times[i] / ts;
      while (rc == 0 && hb_rk_t(rk) < tau) {
        double stop = fmin(tau_end, hb_forcing_step_end(&f, hb_rk_t(rk) * ts) / ts);
        if (!(stop > hb_rk_t(rk)))
          stop = tau_end;
        st = hb_rk_step(rk, stop);
        if (st != HB_RK_OK) {
          snprintf(err, errlen, "%s at t = %.9g s", hb_rk_strerror(st), hb_rk_t(rk) * ts);
          rc = 1;
        }
      }
      if (rc == 0 && (st = hb_rk_dense(rk, tau, y)) != HB_RK_OK) {
        snprintf(err, errlen, "%s at t = %.9g s", hb_rk_strerror(st), times[i]);
        rc = 1;
      }
      if (rc == 0) {
        R[i] = cfg->radius * y[0];
        Rdot[i] = c->rhs.U * y[1];
        for (size_t k = 0; k < nkeys; k++) {
          const sens_key *q = &c->k[k];
          double dRs = cfg->radius * y[2 + 2 * k]; /* dR/dsigma at fixed tau */
          if (q->radius)
            dRs += cfg->radius * (y[0] - y[1] * tau);
          dR[i * nkeys + k] = dRs / q->scale;
        }
      }
    }
  }
  if (n_rhs != NULL)
    *n_rhs = c->rhs.nrhs;
  hb_rk_free(rk);
  free(y);
  hb_forcing_free(&f);
  free(c);
  return rc;
#endif
}
