/*
 * hb_loop_inline.h — the step loop and the event layer, written once and instantiated by
 * the runtime (hb_solver.c: GSL steppers re-stepped, or src/rk with dense output) and by
 * every specialised solver (hb_compile_loop.h: src/rk inlined, RHS constant-folded), in the
 * style of src/rk/hb_rk_inline.h.  Define, then include (the macros are undefined at the end):
 *
 *   HB_LOOP_PREFIX               prefix of the generated functions, e.g. hb_loop_rt_
 *   HB_LOOP_CTX                  the context type
 *   HB_LOOP_EV(c)                its hb_ev * (hb_events.h); default &(c)->ev
 *   HB_LOOP_STATE_AT(c, t, y, f) y (and f = dy/dtau unless NULL) at t strictly inside the
 *                                accepted step [ev.ta, ev.tb]: dense output or a re-step;
 *                                0 or an HB_RHS_* code
 *   HB_LOOP_DENSE_DEGREE(c)      degree in theta of that dense output, or 0 where state_at
 *                                is a re-step (the step's ends then give a Hermite cubic)
 *   HB_LOOP_STEP(c, tau_stop)    one accepted step from ev.ta, ending by tau_stop: sets
 *                                ev.tb, ev.yb, ev.fb and returns 0, or sets ev.sum's status
 *                                and message and returns nonzero
 *   HB_LOOP_STEP_END(c)          the latest end of a step from ev.ta (forcing's time scale,
 *                                ...), dimensionless, INFINITY for none
 *   HB_LOOP_AFTER_STEP(c)        records of the accepted step (output times): 0, -1 (no
 *                                memory), -2 (the solution inside it could not be evaluated)
 *                                or -3 (the run stops with the status and message it set)
 *   HB_LOOP_ACCEPTED(c)          lvalue (long): accepted steps so far
 *
 * Generated: PREFIX##state_at, PREFIX##locate, PREFIX##r_extrema, PREFIX##events,
 * PREFIX##advance (accepted steps until tau_target; 0, or 1 when the run stopped).
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hb_events.h"

#ifndef HB_LOOP_EV
#define HB_LOOP_EV(c) (&(c)->ev)
#endif
#define HB_LOOP__CAT2(a, b) a##b
#define HB_LOOP__CAT(a, b) HB_LOOP__CAT2(a, b)
#define HB_LOOP__F(name) HB_LOOP__CAT(HB_LOOP_PREFIX, name)

/* y (and f if f != NULL) on the continuous solution inside the accepted step; the ends are
 * the step's own (no evaluation). */
static int HB_LOOP__F(state_at)(HB_LOOP_CTX *c, double tq, double y[2], double f[2]) {
  const hb_ev *e = HB_LOOP_EV(c);
  if (tq <= e->ta) {
    memcpy(y, e->ya, 2 * sizeof(double));
    if (f != NULL) {
      memcpy(f, e->fa, 2 * sizeof(double));
    }
    return 0;
  }
  if (tq >= e->tb) {
    memcpy(y, e->yb, 2 * sizeof(double));
    if (f != NULL) {
      memcpy(f, e->fb, 2 * sizeof(double));
    }
    return 0;
  }
  return HB_LOOP_STATE_AT(c, tq, y, f);
}

/* g(t) = component `comp` of y (0, 1) or of f (2 + j) on the continuous solution. */
static double HB_LOOP__F(g_eval)(HB_LOOP_CTX *c, int comp, double t, int *ok) {
  double y[2] = {0.0, 0.0}, f[2] = {0.0, 0.0};
  if (HB_LOOP__F(state_at)(c, t, y, comp >= 2 ? f : NULL) != 0) {
    *ok = 0;
    return 0.0;
  }
  return comp >= 2 ? f[comp - 2] : y[comp];
}

/* Anderson–Björck bracketing root of g on [a, b] with g(a) g(b) < 0. */
static double HB_LOOP__F(locate)(HB_LOOP_CTX *c, int comp, double a, double ga, double b,
                                 double gb) {
  int side = 0;
  for (int it = 0; it < 80; it++) {
    double tol = 2.0 * DBL_EPSILON * fmax(fabs(a), fabs(b));
    if (fabs(b - a) <= tol) {
      break;
    }
    double t = (a * gb - b * ga) / (gb - ga);
    if (!(t > fmin(a, b) && t < fmax(a, b))) {
      t = 0.5 * (a + b);
    }
    int ok = 1;
    double gt = HB_LOOP__F(g_eval)(c, comp, t, &ok);
    if (!ok) {
      break;
    }
    if (gt == 0.0) {
      return t;
    }
    if ((gt > 0) == (gb > 0)) {
      double m = 1.0 - gt / gb;
      b = t;
      gb = gt;
      if (side == -1) {
        ga *= m > 0 ? m : 0.5;
      }
      side = -1;
    } else {
      double m = 1.0 - gt / ga;
      a = t;
      ga = gt;
      if (side == 1) {
        gb *= m > 0 ? m : 0.5;
      }
      side = 1;
    }
  }
  return fabs(ga) < fabs(gb) ? a : b;
}

/* Extrema of R on [ta, tb] (the accepted step, or a piece of it, see split()).  An extremum
 * counts once it is resolved: R must differ from the previous extremum (or R(0)) by more than
 * the solver's tolerance on R/R0, and R must then move away from it by as much.  Near a state
 * of rest Rdot flickers around 0 at rounding level; those sign changes are never confirmed, and
 * the end-point checks keep them from costing root finding.  0, or -1 (not recorded). */
static int HB_LOOP__F(r_extrema)(HB_LOOP_CTX *c, double ta, const double ya[2], double tb,
                                 const double yb[2]) {
  hb_ev *e = HB_LOOP_EV(c);
  const double va = ya[1], vb = yb[1];
  const double x_ref = e->has_pending ? e->pend_x : e->x_ref;
  const double tol = e->rtol * fabs(x_ref) + e->atol + 4.0 * DBL_EPSILON * fabs(x_ref);
  if (e->has_pending && fabs(yb[0] - e->pend_x) > tol) {
    e->has_pending = 0;
    e->x_ref = e->pend_x;
    if (hb_ev_add(e, e->pend_kind, e->pend_t, e->pend_x) != 0) {
      return -1;
    }
  }
  /* extremum of R: Rdot changes sign (t = 0 itself excluded: va == 0 there is the start) */
  if (((va < 0.0 && vb >= 0.0) || (va > 0.0 && vb <= 0.0)) &&
      fmax(fabs(ya[0] - x_ref), fabs(yb[0] - x_ref)) > tol) {
    double tr = vb == 0.0 ? tb : HB_LOOP__F(locate)(c, 1, ta, va, tb, vb);
    double y[2];
    if (HB_LOOP__F(state_at)(c, tr, y, NULL) == 0 && fabs(y[0] - e->x_ref) > tol) {
      e->has_pending = 1;
      e->pend_kind = va < 0.0 ? HB_EVENT_MIN : HB_EVENT_MAX;
      e->pend_t = tr;
      e->pend_x = y[0];
      if (fabs(yb[0] - y[0]) > tol) { /* already resolved within this piece */
        e->has_pending = 0;
        e->x_ref = y[0];
        if (hb_ev_add(e, e->pend_kind, tr, y[0]) != 0) {
          return -1;
        }
      }
    }
  }
  return 0;
}

/* Split points (theta in (0, 1), ascending) of the accepted step such that Rdot has at most
 * one sign change in each piece; 0 where the step needs no split.  The end-point sign test
 * sees one sign change, or none; a maximum and a minimum of R inside one step (a ripple: Rdot
 * dips through 0 and back, or crosses three times) are two more.  Rdot on the step is a
 * polynomial in theta: the dense output's (degree d: fitted through d + 1 of its values, which
 * reproduces it), or, where the solution inside the step is a re-step, the cubic Hermite
 * interpolant of the ends (va, vb, h aa, h ab), which costs nothing.  Its real roots on (0, 1)
 * are isolated between the roots of its derivative (hb_poly_roots01); the step is cut at the
 * critical point between each pair of consecutive roots.  The Hermite cubic is only a guess of
 * the solution, so there the step is cut at every extremum of it that comes near 0, and
 * r_extrema() then tests the true Rdot at the cut.  Screen first (no evaluation): a step whose
 * Hermite cubic of Rdot is monotone, or whose extrema lie farther from 0 than the larger end
 * (the peaks of a plain oscillation), has at most the sign change its ends show.  Without this
 * a loose tolerance, or even rtol = 1e-12, steps over such pairs: on a 50 x 50 fig. 4 map, one
 * point lost a maximum at rtol 1e-12 and the amplitude of §3.2 moved by 0.0058 (figures.md). */
static int HB_LOOP__F(split_points)(HB_LOOP_CTX *c, double *cut) {
  const hb_ev *e = HB_LOOP_EV(c);
  const double va = e->ya[1], vb = e->yb[1], h = e->tb - e->ta;
  double herm[4];
  hb_ev_rdot_hermite(e, herm);
  const int deg = HB_LOOP_DENSE_DEGREE(c);
  if (!hb_ev_hermite_near0(herm, va, vb) && !(e->isolate_all && deg > 0)) {
    return 0;
  }
  double crit[12], root[12];
  if (deg <= 0 || deg > 12) {
    const double dherm[3] = {herm[1], 2.0 * herm[2], 3.0 * herm[3]};
    const int nc = hb_quad_roots01(dherm, crit);
    const double vmax = fmax(fabs(va), fabs(vb));
    int n = 0;
    for (int i = 0; i < nc; i++) {
      const double th = crit[i];
      const double vh = herm[0] + th * (herm[1] + th * (herm[2] + th * herm[3]));
      if (hb_ev_near0(vh, va, vb, vmax)) {
        cut[n++] = th;
      }
    }
    return n;
  }
  /* the dense output's Rdot through its values at the Chebyshev–Lobatto points */
  double th[13], v[13], p[13], dp[12];
  for (int k = 0; k <= deg; k++) {
    th[k] = 0.5 * (1.0 - cos(3.14159265358979323846 * k / deg)); /* pi */
    double y[2];
    if (k == 0) {
      v[k] = va;
    } else if (k == deg) {
      v[k] = vb;
    } else if (HB_LOOP__F(state_at)(c, e->ta + th[k] * h, y, NULL) == 0) {
      v[k] = y[1];
    } else {
      return 0;
    }
  }
  hb_poly_fit(th, v, deg + 1, p);
  const int nr = hb_poly_roots01(p, deg, root);
  if (nr < 2) {
    return 0; /* the sign test of the ends sees it */
  }
  for (int k = 1; k <= deg; k++) {
    dp[k - 1] = k * p[k];
  }
  const int nc = hb_poly_roots01(dp, deg - 1, crit);
  int n = 0;
  for (int i = 0; i + 1 < nr; i++) {
    for (int j = 0; j < nc; j++) {
      if (crit[j] > root[i] && crit[j] < root[i + 1]) {
        cut[n++] = crit[j];
        break;
      }
    }
  }
  return n;
}

/* Events within the accepted step [ta, tb]: 0, -1 (not recorded) or -2 (no evaluation). */
static int HB_LOOP__F(events)(HB_LOOP_CTX *c) {
  hb_ev *e = HB_LOOP_EV(c);
  const double va = e->ya[1], vb = e->yb[1];
  double cut[12];
  const int ncut = HB_LOOP__F(split_points)(c, cut);
  double tp = e->ta, yp[2] = {e->ya[0], e->ya[1]};
  for (int k = 0; k <= ncut; k++) {
    double tq = e->tb, yq[2] = {e->yb[0], e->yb[1]};
    if (k < ncut) {
      tq = e->ta + cut[k] * (e->tb - e->ta);
      if (!(tq > tp && tq < e->tb) || HB_LOOP__F(state_at)(c, tq, yq, NULL) != 0) {
        continue;
      }
    }
    if (HB_LOOP__F(r_extrema)(c, tp, yp, tq, yq) != 0) {
      return -1;
    }
    tp = tq;
    memcpy(yp, yq, sizeof yp);
  }
  /* extremum of Rdot: Rddot changes sign; only worth locating when it may raise
   * max |Rdot| (the error control keeps the interior within a step close to the ends) */
  const double aa = e->fa[1], ab = e->fb[1];
  const double vmax = e->sum.Rdot_max_abs / e->U;
  if (((aa < 0.0 && ab > 0.0) || (aa > 0.0 && ab < 0.0)) &&
      fmax(fabs(va), fabs(vb)) >= 0.5 * vmax) {
    double tr = HB_LOOP__F(locate)(c, 3, e->ta, aa, e->tb, ab);
    double y[2];
    if (HB_LOOP__F(state_at)(c, tr, y, NULL) == 0) {
      hb_ev_track(e, y);
    }
  }
  return 0;
}

/* Accepted steps until tau_target or a failure (ev.sum's status set): 0, or 1 if stopped. */
static int HB_LOOP__F(advance)(HB_LOOP_CTX *c, double tau_target, long max_steps) {
  hb_ev *e = HB_LOOP_EV(c);
  while (e->ta < tau_target) {
    if (HB_LOOP_ACCEPTED(c) >= max_steps) {
      e->sum.status = HB_STATUS_MAX_STEPS;
      snprintf(e->sum.message, sizeof e->sum.message,
               "solve.max_steps = %ld accepted steps reached at t = %.9g s", max_steps,
               e->ta * e->tscale);
      return 1;
    }
    /* the forcing's time scale bounds every step, whatever the stepper: the error control
     * alone can step over a short pulse where R = R0 at both ends */
    double tau_stop = fmin(tau_target, HB_LOOP_STEP_END(c));
    if (!(tau_stop > e->ta)) {
      tau_stop = tau_target; /* the limit is below the resolution of t */
    }
    if (HB_LOOP_STEP(c, tau_stop) != 0) {
      return 1;
    }
    HB_LOOP_ACCEPTED(c)++;
    hb_ev_track(e, e->yb);
    int rec = HB_LOOP__F(events)(c);
    rec = rec != 0 ? rec : HB_LOOP_AFTER_STEP(c);
    if (rec == -1 || rec == -2) {
      e->sum.status = HB_STATUS_STEPPER_FAILURE;
      snprintf(e->sum.message, sizeof e->sum.message, "%s",
               rec == -2 ? "the solution inside an accepted step could not be evaluated for "
                           "the output times (the re-step failed)"
                         : "out of memory while recording");
    }
    e->ta = e->tb;
    memcpy(e->ya, e->yb, sizeof e->ya);
    memcpy(e->fa, e->fb, sizeof e->fa);
    if (rec != 0) {
      return 1;
    }
  }
  return 0;
}

#undef HB_LOOP__F
#undef HB_LOOP__CAT
#undef HB_LOOP__CAT2
#undef HB_LOOP_PREFIX
#undef HB_LOOP_CTX
#undef HB_LOOP_EV
#undef HB_LOOP_STATE_AT
#undef HB_LOOP_DENSE_DEGREE
#undef HB_LOOP_STEP
#undef HB_LOOP_STEP_END
#undef HB_LOOP_AFTER_STEP
#undef HB_LOOP_ACCEPTED
