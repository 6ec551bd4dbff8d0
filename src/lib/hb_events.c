/*
 * hb_events.c — the stepper-independent parts of the event layer (hb_events.h).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hb_events.h"
#include "hb_internal.h"

hb_status hb_ev_fail_status(int why) {
  switch (why) {
  case HB_RHS_DOMAIN:
    return HB_STATUS_LEFT_MODEL_DOMAIN;
  case HB_RHS_NONFINITE:
    return HB_STATUS_NONFINITE;
  case HB_RHS_BOILING:
    return HB_STATUS_WALL_BOILING;
  case HB_RHS_FIELD:
    return HB_STATUS_NONFINITE;
  default:
    return HB_STATUS_STEP_SIZE_UNDERFLOW;
  }
}

const char *hb_ev_fail_reason(int why) {
  switch (why) {
  case HB_RHS_DOMAIN:
    return "the stretch R/R0 left the model's domain";
  case HB_RHS_NONFINITE:
    return "the state or its derivative became non-finite";
  case HB_RHS_NONPOSITIVE:
    return "trial steps kept reaching R <= 0";
  case HB_RHS_BOILING:
    return "the wall boils: p_B fell to the vapour's saturation pressure at the wall "
           "temperature (non-condensable gas fraction at the wall below 1e-6), which the "
           "saturated-wall model of thermal.mass_transfer cannot follow";
  case HB_RHS_FIELD:
    return "a gas field left its domain (T <= 0 K at a node, k outside [0, 1) or no wall "
           "temperature): too few thermal.bubble_points here, or rtol too loose";
  default:
    return "the error test kept failing";
  }
}

void hb_ev_warn(hb_summary *s, const char *msg) {
  if (s->n_warnings < HB_MAX_WARNINGS) {
    snprintf(s->warnings[s->n_warnings++], sizeof s->warnings[0], "%s", msg);
  }
}

void hb_ev_begin(hb_ev *e, const hb_config *cfg) {
  hb_summary *u = &e->sum;
  memset(u, 0, sizeof *u);
  u->status = HB_STATUS_OK;
  e->ta = 0.0;
  e->ya[0] = cfg->initial_radius / e->R0;
  e->ya[1] = cfg->initial_velocity / e->U;
  e->x_ref = e->ya[0];
  e->has_pending = 0;
  e->rtol = cfg->rtol;
  e->atol = cfg->atol;
  u->R_min = u->R_max = cfg->initial_radius;
  u->Rdot_max_abs = fabs(cfg->initial_velocity);
}

int hb_ev_add(hb_ev *e, hb_event_kind kind, double tau, double x) {
  hb_summary *u = &e->sum;
  double R = x * e->R0, t = tau * e->tscale;
  if (kind == HB_EVENT_MIN) {
    u->n_minima++;
    if (!u->has_min_first) {
      u->has_min_first = 1;
      u->R_min_first = R;
      u->t_min_first = t;
    }
  } else {
    u->n_maxima++;
  }
  if (R < u->R_min) {
    u->R_min = R;
  }
  if (R > u->R_max) {
    u->R_max = R;
  }
  return e->sink != NULL ? e->sink(e->sink_ctx, kind, t, R) : 0;
}

void hb_ev_finish(hb_ev *e, const hb_config *cfg, long steps, long rejected, long nrhs) {
  hb_summary *u = &e->sum;
  u->steps = steps;
  u->rejected_steps = rejected;
  u->rhs_evals = nrhs;
  u->R_final = e->ya[0] * e->R0;
  u->t_final = e->ta * e->tscale;
  u->mach_max = isfinite(cfg->sound_speed) ? u->Rdot_max_abs / cfg->sound_speed : 0.0;
  u->n_warnings = 0;
  if (cfg->equation == HB_EQ_KELLER_MIKSIS && u->mach_max > 1.0) {
    hb_ev_warn(u, "max |Rdot|/c exceeds 1: Keller-Miksis is outside its validity");
  } else if (cfg->equation == HB_EQ_RAYLEIGH_PLESSET && isfinite(cfg->sound_speed) &&
             u->mach_max > 0.3) {
    hb_ev_warn(u, "max |Rdot|/c exceeds 0.3: compressibility matters; consider keller_miksis");
  }
  if (u->status == HB_STATUS_OK && u->n_minima == 0 && u->n_maxima == 0 && steps > 0 &&
      fabs(u->R_max - u->R_min) > 1e-6 * cfg->radius) {
    hb_ev_warn(u, "no extremum of R for t > 0 within t_end");
  }
}

void hb_amplitude_init(hb_amplitude *a, const hb_config *cfg) {
  a->t_half = 0.5 * cfg->t_end;
  a->R0 = cfg->radius;
  a->sum = 0.0;
  a->n = 0;
}

void hb_amplitude_add(void *ctx, hb_event_kind kind, double t, double R) {
  hb_amplitude *a = ctx;
  if (kind == HB_EVENT_MAX && t >= a->t_half) {
    a->sum += (R - a->R0) / a->R0;
    a->n++;
  }
}

int hb_amplitude_value(const hb_amplitude *a, double *v) {
  *v = a->n > 0 ? a->sum / (double)a->n : 0.0;
  return a->n > 0;
}

/* ------------------------------------------------------------- polynomial roots on (0, 1) */

static double horner(const double *c, int deg, double x) {
  double p = c[deg];
  for (int k = deg - 1; k >= 0; k--) {
    p = p * x + c[k];
  }
  return p;
}

int hb_poly_roots01(const double *c, int deg, double *roots) {
  while (deg > 0 && c[deg] == 0.0) {
    deg--;
  }
  if (deg <= 0 || deg > 12) {
    return 0;
  }
  /* p is monotone between consecutive critical points (roots of p'), so each such interval
   * holds at most one root, found where p changes sign */
  double dc[12], crit[12];
  for (int k = 1; k <= deg; k++) {
    dc[k - 1] = k * c[k];
  }
  const int nc = hb_poly_roots01(dc, deg - 1, crit);
  double knots[14];
  int nk = 0;
  knots[nk++] = 0.0;
  for (int i = 0; i < nc; i++) {
    knots[nk++] = crit[i];
  }
  knots[nk++] = 1.0;
  int nr = 0;
  for (int i = 0; i + 1 < nk; i++) {
    double a = knots[i], b = knots[i + 1];
    double pa = horner(c, deg, a), pb = horner(c, deg, b);
    if (!((pa < 0.0 && pb > 0.0) || (pa > 0.0 && pb < 0.0))) {
      continue;
    }
    for (int it = 0; it < 200 && b - a > 4.0 * 0x1.0p-53 * fmax(a, b); it++) {
      const double m = 0.5 * (a + b), pm = horner(c, deg, m);
      if (pm == 0.0) {
        a = b = m;
        break;
      }
      if ((pm < 0.0) == (pa < 0.0)) {
        a = m;
        pa = pm;
      } else {
        b = m;
      }
    }
    const double r = 0.5 * (a + b);
    if (r > 0.0 && r < 1.0) {
      roots[nr++] = r;
    }
  }
  return nr;
}

int hb_quad_roots01(const double c[3], double *roots) {
  double r[2];
  const int n = hb_quad_roots(c, r);
  if (n == 2 && r[1] < r[0]) {
    const double t = r[0];
    r[0] = r[1];
    r[1] = t;
  }
  int m = 0;
  for (int i = 0; i < n; i++) {
    if (r[i] > 0.0 && r[i] < 1.0 && (m == 0 || roots[m - 1] != r[i])) {
      roots[m++] = r[i];
    }
  }
  return m;
}

void hb_poly_fit(const double *x, const double *v, int n, double *c) {
  /* Newton divided differences, then expanded to monomials */
  double d[13] = {0.0};
  if (n < 1 || n > 13) {
    return;
  }
  for (int i = 0; i < n; i++) {
    d[i] = v[i];
  }
  for (int j = 1; j < n; j++) {
    for (int i = n - 1; i >= j; i--) {
      d[i] = (d[i] - d[i - 1]) / (x[i] - x[i - j]);
    }
  }
  for (int i = 0; i < n; i++) {
    c[i] = 0.0;
  }
  c[0] = d[n - 1];
  int deg = 0;
  for (int i = n - 2; i >= 0; i--) {
    /* c <- c * (X - x[i]) + d[i] */
    c[deg + 1] = c[deg];
    for (int k = deg; k >= 1; k--) {
      c[k] = c[k - 1] - x[i] * c[k];
    }
    c[0] = -x[i] * c[0] + d[i];
    deg++;
  }
}
