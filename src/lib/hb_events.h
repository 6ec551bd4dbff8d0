/*
 * hb_events.h — the event layer's state and its stepper-independent parts, shared by the
 * runtime (hb_solver.c) and the specialised solvers (hb_compile_loop.h): the accepted step's
 * ends, the pending extremum, the summary, the failure reasons, and the real roots of a
 * polynomial on [0, 1] (for the dense output's Rdot).  What depends on how the solution is
 * evaluated inside a step (dense output or re-step) is the template hb_loop_inline.h.
 * Only hyperbubble.h's types: a specialised solver includes it without runtime internals.
 */
#ifndef HB_EVENTS_H
#define HB_EVENTS_H

#include <stddef.h>

#include "hyperbubble.h"

/* Called for every confirmed extremum of R (t in s, R in m); 0, or nonzero to report that
 * it could not be recorded (no memory). */
typedef int (*hb_ev_sink)(void *ctx, hb_event_kind kind, double t, double R);

typedef struct hb_ev {
  /* the accepted step [ta, tb], dimensionless: y = (R/R0, Rdot/U), f = dy/dtau */
  double ta, ya[2], fa[2];
  double tb, yb[2], fb[2];
  double R0, U, tscale; /* m, m/s, s */
  double rtol, atol;
  double x_ref;    /* R/R0 at the last extremum (or t = 0) */
  int has_pending; /* an extremum located but not yet resolved */
  hb_event_kind pend_kind;
  double pend_t, pend_x;
  int isolate_all; /* 1: isolate the roots of Rdot on every step's dense output, unscreened */
  hb_ev_sink sink; /* optional */
  void *sink_ctx;
  hb_summary sum;
} hb_ev;

/* The HB_RHS_* reasons (hb_internal.h) as statuses and as words for messages. */
hb_status hb_ev_fail_status(int why);
const char *hb_ev_fail_reason(int why);

void hb_ev_warn(hb_summary *s, const char *msg);

/* Summary reset and initial state from cfg (R0, U, tscale must be set); fills ya. */
void hb_ev_begin(hb_ev *e, const hb_config *cfg);
/* Global extremes of R and |Rdot| over a state (every step: inline). */
static inline void hb_ev_track(hb_ev *e, const double y[2]) {
  hb_summary *u = &e->sum;
  const double R = y[0] * e->R0, V = (y[1] < 0.0 ? -y[1] : y[1]) * e->U;
  if (R < u->R_min) {
    u->R_min = R;
  }
  if (R > u->R_max) {
    u->R_max = R;
  }
  if (V > u->Rdot_max_abs) {
    u->Rdot_max_abs = V;
  }
}
/* A confirmed extremum at tau of R/R0 = x; the sink's result. */
int hb_ev_add(hb_ev *e, hb_event_kind kind, double tau, double x);
/* Summary fields that depend on the last state, and the warnings. */
void hb_ev_finish(hb_ev *e, const hb_config *cfg, long steps, long rejected, long nrhs);

/* The amplitude of `--measure amplitude` (sweeps, and a compiled solver's --map): the mean of
 * (R_max,i - R0)/R0 over the maxima i located in the latter half of the run, t >= t_end/2. */
typedef struct hb_amplitude {
  double t_half, R0, sum;
  size_t n;
} hb_amplitude;
void hb_amplitude_init(hb_amplitude *a, const hb_config *cfg);
/* an event sink (hb_kernel_event_fn's signature): ctx is the hb_amplitude */
void hb_amplitude_add(void *ctx, hb_event_kind kind, double t, double R);
/* 1 and *v, or 0 when no maximum fell in the latter half (*v = 0) */
int hb_amplitude_value(const hb_amplitude *a, double *v);

/* The real roots in the open interval (0, 1) of p(x) = sum_k c[k] x^k (deg <= 12), ascending,
 * at most deg of them: each is isolated between consecutive roots of p' (recursively) and
 * refined by bisection.  A multiple root (where p' vanishes too) is not reported: where p
 * changes sign there, the sign test of the pieces around it still sees it. */
int hb_poly_roots01(const double *c, int deg, double *roots);

/* The roots in (0, 1) of c0 + c1 x + c2 x^2, ascending (closed form: on every step). */
int hb_quad_roots01(const double c[3], double *roots);

/* Monomial coefficients c[0..n-1] of the polynomial through (x[k], v[k]), k < n <= 13. */
void hb_poly_fit(const double *x, const double *v, int n, double *c);

#endif
