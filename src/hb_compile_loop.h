/*
 * hb_compile_loop.h — the time loop of a specialised solver, instantiated once per stepper
 * by hb_compile_driver.h (define HBS_M to a method name of src/rk, e.g. dopri5, then include).
 *
 * It is hb_solver.c's loop for the src/rk path (begin / advance_to / events_in_step / finish),
 * with the scene's RHS inlined into the stepper (hb_rk_inline.h, HB_RK_DIM 2, tableau fixed at
 * compile time): the same acceptance rules, the same event confirmation and root finder, the
 * same summary fields, so that a compiled solver and `hyperbubble run` agree to tolerance.
 */
#define HBS__CAT2(a, b) a##b
#define HBS__CAT(a, b) HBS__CAT2(a, b)
#define HBS__F(name) HBS__CAT(HBS__CAT(hbs_, HBS_M), HBS__CAT(_, name))

#define HB_RK_PREFIX HBS__CAT(HBS__CAT(hbs_, HBS_M), _rk_)
#define HB_RK_DIM 2
#define HB_RK_METHOD (&HBS__CAT(hb_rk_method_, HBS_M))
#define HB_RK_RHS(t, y, dy, p) hbs_rhs((t), (y), (dy), (p))
#include "hb_rk_inline.h"
#define HBS__RK(name) HBS__CAT(HBS__CAT(hbs_, HBS_M), HBS__CAT(_rk_, name))

/* y (and f if f != NULL) on the continuous solution inside the accepted step */
static int HBS__F(state_at)(hbs_run *u, HBS__RK(state) * s, double tq, double y[2], double f[2]) {
  if (tq <= u->ta) {
    memcpy(y, u->ya, 2 * sizeof(double));
    if (f != NULL)
      memcpy(f, u->fa, 2 * sizeof(double));
    return 0;
  }
  if (tq >= u->tb) {
    memcpy(y, u->yb, 2 * sizeof(double));
    if (f != NULL)
      memcpy(f, u->fb, 2 * sizeof(double));
    return 0;
  }
  if (HBS__RK(dense)(s, tq, y) != HB_RK_OK) /* extra dense stages: counted in s->nrhs */
    return HB_RHS_NONFINITE;
  if (f == NULL)
    return 0;
  u->extra_rhs++;
  return hbs_rhs(tq, y, f, u->F);
}

static double HBS__F(g_eval)(hbs_run *u, HBS__RK(state) * s, int comp, double t, int *ok) {
  double y[2] = {0.0, 0.0}, f[2] = {0.0, 0.0};
  if (HBS__F(state_at)(u, s, t, y, comp >= 2 ? f : NULL) != 0) {
    *ok = 0;
    return 0.0;
  }
  return comp >= 2 ? f[comp - 2] : y[comp];
}

/* Anderson–Björck bracketing root (as hb_solver.c's locate) */
static double HBS__F(locate)(hbs_run *u, HBS__RK(state) * s, int comp, double a, double ga,
                             double b, double gb) {
  int side = 0;
  for (int it = 0; it < 80; it++) {
    double tol = 2.0 * DBL_EPSILON * fmax(fabs(a), fabs(b));
    if (fabs(b - a) <= tol)
      break;
    double c = (a * gb - b * ga) / (gb - ga);
    if (!(c > fmin(a, b) && c < fmax(a, b)) || side == 2)
      c = 0.5 * (a + b);
    int ok = 1;
    double gc = HBS__F(g_eval)(u, s, comp, c, &ok);
    if (!ok)
      break;
    if (gc == 0.0)
      return c;
    if ((gc > 0) == (gb > 0)) {
      double m = 1.0 - gc / gb;
      b = c;
      gb = gc;
      if (side == -1)
        ga *= m > 0 ? m : 0.5;
      side = -1;
    } else {
      double m = 1.0 - gc / ga;
      a = c;
      ga = gc;
      if (side == 1)
        gb *= m > 0 ? m : 0.5;
      side = 1;
    }
  }
  return fabs(ga) < fabs(gb) ? a : b;
}

/* Extrema of R on [ta, tb] (a whole step, or a piece of it, see events()). */
static void HBS__F(r_extrema)(hbs_run *u, HBS__RK(state) * s, double ta, const double ya[2],
                              double tb, const double yb[2]) {
  const hb_config *cfg = u->cfg;
  const double va = ya[1], vb = yb[1];
  const double x_ref = u->has_pending ? u->pend_x : u->x_ref;
  const double tol = cfg->rtol * fabs(x_ref) + cfg->atol + 4.0 * DBL_EPSILON * fabs(x_ref);
  if (u->has_pending && fabs(yb[0] - u->pend_x) > tol) {
    u->has_pending = 0;
    u->x_ref = u->pend_x;
    hbs_add_event(u, u->pend_kind, u->pend_t, u->pend_x);
  }
  if (((va < 0.0 && vb >= 0.0) || (va > 0.0 && vb <= 0.0)) &&
      fmax(fabs(ya[0] - x_ref), fabs(yb[0] - x_ref)) > tol) {
    double tr = vb == 0.0 ? tb : HBS__F(locate)(u, s, 1, ta, va, tb, vb);
    double y[2];
    if (HBS__F(state_at)(u, s, tr, y, NULL) == 0 && fabs(y[0] - u->x_ref) > tol) {
      u->has_pending = 1;
      u->pend_kind = va < 0.0 ? HB_EVENT_MIN : HB_EVENT_MAX;
      u->pend_t = tr;
      u->pend_x = y[0];
      if (fabs(yb[0] - y[0]) > tol) {
        u->has_pending = 0;
        u->x_ref = y[0];
        hbs_add_event(u, u->pend_kind, tr, y[0]);
      }
    }
  }
}

/* A maximum and a minimum of R inside one step (a ripple): Rdot keeps its sign at both ends
 * but has an interior extremum that moves it towards 0 (Rddot changes sign against Rdot).  The
 * extremum of Rdot is located; if Rdot has crossed 0 there, the step is split at it and each
 * half has one sign change (hb_solver.c's ripple(), the same rule).  Such steps are rare: in a
 * plain oscillation the extrema of Rdot are its peaks, away from 0.  Returns 1 if it split. */
static int HBS__F(ripple)(hbs_run *u, HBS__RK(state) * s) {
  const double va = u->ya[1], vb = u->yb[1], aa = u->fa[1], ab = u->fb[1];
  if (!((va > 0.0 && vb > 0.0 && aa < 0.0 && ab > 0.0) ||
        (va < 0.0 && vb < 0.0 && aa > 0.0 && ab < 0.0)))
    return 0;
  const double tm = HBS__F(locate)(u, s, 3, u->ta, aa, u->tb, ab);
  double ym[2];
  if (!(tm > u->ta && tm < u->tb) || HBS__F(state_at)(u, s, tm, ym, NULL) != 0 ||
      (va > 0.0 ? ym[1] > 0.0 : ym[1] < 0.0))
    return 0;
  HBS__F(r_extrema)(u, s, u->ta, u->ya, tm, ym);
  HBS__F(r_extrema)(u, s, tm, ym, u->tb, u->yb);
  return 1;
}

/* Events within the accepted step [ta, tb], as hb_solver.c's events_in_step.  With
 * u->probe = P > 0 (the --map mode) the step is first cut into P + 1 pieces on the dense
 * output, so that two sign changes of Rdot inside one long step (a maximum and a minimum of a
 * fast ripple) are both found; the runtime has that limit (docs/design.md, Known limits). */
static void HBS__F(events)(hbs_run *u, HBS__RK(state) * s) {
  double va = u->ya[1], vb = u->yb[1];
  if (u->probe > 0) {
    double tp = u->ta, yp[2] = {u->ya[0], u->ya[1]};
    for (int k = 1; k <= u->probe + 1; k++) {
      double tq = k == u->probe + 1 ? u->tb : u->ta + (u->tb - u->ta) * k / (u->probe + 1);
      double yq[2];
      if (HBS__F(state_at)(u, s, tq, yq, NULL) != 0)
        break;
      HBS__F(r_extrema)(u, s, tp, yp, tq, yq);
      tp = tq;
      yp[0] = yq[0];
      yp[1] = yq[1];
    }
  } else if (!HBS__F(ripple)(u, s)) {
    HBS__F(r_extrema)(u, s, u->ta, u->ya, u->tb, u->yb);
  }
  double aa = u->fa[1], ab = u->fb[1];
  double vmax = u->sum.Rdot_max_abs / u->U;
  if (((aa < 0.0 && ab > 0.0) || (aa > 0.0 && ab < 0.0)) &&
      fmax(fabs(va), fabs(vb)) >= 0.5 * vmax) {
    double tr = HBS__F(locate)(u, s, 3, u->ta, aa, u->tb, ab);
    double y[2];
    if (HBS__F(state_at)(u, s, tr, y, NULL) == 0)
      hbs_track(u, y);
  }
}

/* One solve from t = 0 to t_end; fills u->sum. */
static void HBS__F(run)(hbs_run *u) {
  const hb_config *cfg = u->cfg;
  hb_summary *m = &u->sum;
  HBS__RK(state) s;
  hbs_begin(u);
  if (u->stopped)
    return;
  hb_rk_control ctl = {cfg->rtol,    cfg->atol, cfg->h_init / u->tscale,
                       u->hmin_user, 0.0,       cfg->max_steps};
  int st = HBS__RK(init)(&s, u->F, 0.0, u->ya, &ctl);
  if (st != HB_RK_OK) {
    m->status = HB_STATUS_STEPPER_FAILURE;
    snprintf(m->message, sizeof m->message, "%s", hb_rk_strerror(st));
    hbs_finish(u, 0, 0, s.nrhs);
    return;
  }
  long steps = 0;
  while (u->ta < u->tau_end) {
    if (steps >= cfg->max_steps) {
      m->status = HB_STATUS_MAX_STEPS;
      snprintf(m->message, sizeof m->message,
               "solve.max_steps = %ld accepted steps reached at t = %.9g s", cfg->max_steps,
               u->ta * u->tscale);
      break;
    }
    /* the forcing's time scale bounds every step (hb_forcing_step_end, as hb_solver.c's
     * advance_to: the error control alone can step over a short pulse) */
    double tau_stop = u->tau_end;
    if (u->F->forcing != NULL) {
      tau_stop =
          fmin(u->tau_end, hb_forcing_step_end(u->F->forcing, u->ta * u->tscale) / u->tscale);
      if (!(tau_stop > u->ta))
        tau_stop = u->tau_end; /* the limit is below the resolution of t */
    }
    int rc = HBS__RK(step)(&s, tau_stop);
    if (rc != HB_RK_OK) {
      hbs_step_failed(u, rc, s.t);
      break;
    }
    u->tb = s.t;
    memcpy(u->yb, HBS__RK(y)(&s), 2 * sizeof(double));
    memcpy(u->fb, HBS__RK(dydt)(&s), 2 * sizeof(double));
    steps++;
    hbs_track(u, u->yb);
    HBS__F(events)(u, &s);
    u->ta = u->tb;
    memcpy(u->ya, u->yb, sizeof u->ya);
    memcpy(u->fa, u->fb, sizeof u->fa);
  }
  hbs_finish(u, s.nsteps, s.nrejected, s.nrhs);
}

#undef HBS__RK
#undef HBS__F
#undef HBS__CAT
#undef HBS__CAT2
#undef HBS_M
