/*
 * hb_compile_loop.h — the time loop of a specialised solver, instantiated once per stepper
 * by hb_compile_driver.h (define HBS_M to a method name of src/rk, e.g. dopri5, then include).
 *
 * The step loop and the event layer are hb_loop_inline.h, the runtime's own (hb_solver.c
 * instantiates it too), with the scene's RHS inlined into the stepper (hb_rk_inline.h,
 * HB_RK_DIM 2, tableau fixed at compile time) and the dense output as state_at: the same
 * acceptance rules, event confirmation, root finder and summary, so that a compiled solver
 * and `hyperbubble run` agree to tolerance (and bit for bit with the same RHS).
 * HBS_RHS(t, y, dy, p) may be defined before the first inclusion (default hbs_rhs).
 */
#ifndef HBS_RHS
#define HBS_RHS(t, y, dy, p) hbs_rhs((t), (y), (dy), (p))
#endif
#ifndef HB_COMPILE_LOOP_ONCE
#define HB_COMPILE_LOOP_ONCE
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hb_specialised.h"
#include "hb_events.h"
#include "hb_kernel.h"
#include "hb_rk.h"

typedef struct hbs_run {
  const hb_config *cfg;
  hb_cs_params *F;
  hb_ev ev; /* the accepted step, pending extremum and summary (hb_events.h) */
  double tau_end, hmin_user;
  long steps;     /* accepted */
  long extra_rhs; /* RHS calls outside the stepper (initial state, R-ddot on the dense output) */
  double *max_t, *max_R; /* optional (--map): located maxima, caller-owned, cap_max entries */
  size_t n_max, cap_max;
  hb_kernel_event_fn on_event; /* optional (kernel): every located extremum */
  void *ev_ctx;
  int stopped;
} hbs_run;

/* every confirmed extremum: to the kernel's host, and the maxima for --map */
static int hbs_sink(void *ctx, hb_event_kind kind, double t, double R) {
  hbs_run *u = ctx;
  if (u->on_event != NULL)
    u->on_event(u->ev_ctx, kind, t, R);
  if (kind == HB_EVENT_MAX && u->n_max < u->cap_max) {
    u->max_t[u->n_max] = t;
    u->max_R[u->n_max++] = R;
  }
  return 0;
}

static void hbs_begin(hbs_run *u) {
  const hb_config *cfg = u->cfg;
  hb_summary *m = &u->ev.sum;
  u->ev.sink = hbs_sink;
  u->ev.sink_ctx = u;
  hb_ev_begin(&u->ev, cfg);
  u->stopped = 0;
  u->steps = 0;
  u->extra_rhs = 0;
  u->n_max = 0;
  u->F->last_fail = HB_RHS_OK;
  u->tau_end = cfg->t_end / u->ev.tscale;
  u->hmin_user = cfg->h_min / u->ev.tscale;
  u->extra_rhs++;
  if (HBS_RHS(0.0, u->ev.ya, u->ev.fa, u->F) != 0) {
    int why = u->F->last_fail;
    m->status = hb_ev_fail_status(why);
    snprintf(m->message, sizeof m->message, "the initial state is invalid: %s",
             hb_ev_fail_reason(why));
    u->stopped = 1;
    return;
  }
  u->ev.tb = u->ev.ta;
  memcpy(u->ev.yb, u->ev.ya, sizeof u->ev.ya);
  memcpy(u->ev.fb, u->ev.fa, sizeof u->ev.fa);
}

static void hbs_step_failed(hbs_run *u, int rc, double tau) {
  hb_summary *m = &u->ev.sum;
  const int why = u->F->last_fail;
  hb_status st = HB_STATUS_STEPPER_FAILURE;
  if (rc == HB_RK_E_MAX_STEPS) {
    st = HB_STATUS_MAX_STEPS;
  } else if (rc == HB_RK_E_STEP_UNDERFLOW || rc == HB_RK_E_NONFINITE || rc == HB_RK_E_REJECTIONS) {
    st = hb_ev_fail_status(why);
    if (rc == HB_RK_E_NONFINITE && why == HB_RHS_OK)
      st = HB_STATUS_NONFINITE;
  }
  m->status = st;
  snprintf(m->message, sizeof m->message, "%s at t = %.9g s (%s)", hb_rk_strerror(rc),
           tau * u->ev.tscale, hb_ev_fail_reason(why));
}

/* the forcing's time scale bounds every step (hb_forcing_step_end) */
static double hbs_step_end(const hbs_run *u) {
  if (u->F->forcing == NULL)
    return INFINITY;
  return hb_forcing_step_end(u->F->forcing, u->ev.ta * u->ev.tscale) / u->ev.tscale;
}

#endif /* HB_COMPILE_LOOP_ONCE */

#define HBS__CAT2(a, b) a##b
#define HBS__CAT(a, b) HBS__CAT2(a, b)
#define HBS__F(name) HBS__CAT(HBS__CAT(hbs_, HBS_M), HBS__CAT(_, name))

#define HB_RK_PREFIX HBS__CAT(HBS__CAT(hbs_, HBS_M), _rk_)
#define HB_RK_DIM 2
#define HB_RK_METHOD (&HBS__CAT(hb_rk_method_, HBS_M))
#define HB_RK_RHS(t, y, dy, p) HBS_RHS(t, y, dy, p)
#include "hb_rk_inline.h"
#define HBS__RK(name) HBS__CAT(HBS__CAT(hbs_, HBS_M), HBS__CAT(_rk_, name))

/* the stepper's state of the run in progress */
typedef struct {
  hbs_run *u;
  HBS__RK(state) s;
} HBS__F(ctx);

/* y (and f if f != NULL) inside the accepted step, on the dense output */
static int HBS__F(inside)(HBS__F(ctx) * c, double tq, double y[2], double f[2]) {
  if (HBS__RK(dense)(&c->s, tq, y) != HB_RK_OK) /* extra dense stages: counted in s.nrhs */
    return HB_RHS_NONFINITE;
  if (f == NULL)
    return 0;
  c->u->extra_rhs++;
  return HBS_RHS(tq, y, f, c->u->F);
}

static int HBS__F(step)(HBS__F(ctx) * c, double tau_stop) {
  hbs_run *u = c->u;
  int rc = HBS__RK(step)(&c->s, tau_stop);
  if (rc != HB_RK_OK) {
    hbs_step_failed(u, rc, c->s.t);
    return 1;
  }
  u->ev.tb = c->s.t;
  memcpy(u->ev.yb, HBS__RK(y)(&c->s), 2 * sizeof(double));
  memcpy(u->ev.fb, HBS__RK(dydt)(&c->s), 2 * sizeof(double));
  return 0;
}

#define HB_LOOP_PREFIX HBS__CAT(HBS__CAT(hbs_, HBS_M), _loop_)
#define HB_LOOP_CTX HBS__F(ctx)
#define HB_LOOP_STATE_AT(c, t, y, f) HBS__F(inside)((c), (t), (y), (f))
#define HB_LOOP_DENSE_DEGREE(c) (HBS__CAT(hb_rk_method_, HBS_M).dense_degree)
#define HB_LOOP_STEP(c, tau_stop) HBS__F(step)((c), (tau_stop))
#define HB_LOOP_STEP_END(c) hbs_step_end((c)->u)
#define HB_LOOP_AFTER_STEP(c) 0
#define HB_LOOP_ACCEPTED(c) ((c)->u->steps)
#define HB_LOOP_EV(c) (&(c)->u->ev)
#include "hb_loop_inline.h"

/* One solve from t = 0 to t_end; fills u->ev.sum. */
static void HBS__F(run)(hbs_run *u) {
  const hb_config *cfg = u->cfg;
  hb_summary *m = &u->ev.sum;
  HBS__F(ctx) c;
  c.u = u;
  hbs_begin(u);
  if (u->stopped)
    return;
  hb_rk_control ctl = {cfg->rtol,    cfg->atol, cfg->h_init / u->ev.tscale,
                       u->hmin_user, 0.0,       cfg->max_steps};
  int st = HBS__RK(init)(&c.s, u->F, 0.0, u->ev.ya, &ctl);
  if (st != HB_RK_OK) {
    m->status = HB_STATUS_STEPPER_FAILURE;
    snprintf(m->message, sizeof m->message, "%s", hb_rk_strerror(st));
    hb_ev_finish(&u->ev, cfg, 0, 0, c.s.nrhs + u->extra_rhs);
    return;
  }
  HBS__CAT(HBS__CAT(hbs_, HBS_M), _loop_advance)(&c, u->tau_end, cfg->max_steps);
  hb_ev_finish(&u->ev, cfg, c.s.nsteps, c.s.nrejected, c.s.nrhs + u->extra_rhs);
}

#undef HBS__RK
#undef HBS__F
#undef HBS__CAT
#undef HBS__CAT2
#undef HBS_M
