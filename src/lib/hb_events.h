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

#include <math.h>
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

/* The real roots of c0 + c1 x + c2 x^2, unordered (0, 1 or 2 of them): q = -(c1 + sign(c1)
 * sqrt(disc))/2, the roots q/c2 and c0/q, without cancellation.  Inline: the screen below runs
 * on every accepted step of the runtime and of the compiled solvers' lanes. */
static inline int hb_quad_roots(const double c[3], double r[2]) {
  int n = 0;
  if (c[2] == 0.0) {
    if (c[1] != 0.0) {
      r[n++] = -c[0] / c[1];
    }
  } else {
    const double disc = c[1] * c[1] - 4.0 * c[2] * c[0];
    if (disc >= 0.0) {
      const double q = -0.5 * (c[1] + copysign(sqrt(disc), c[1]));
      r[n++] = q / c[2];
      if (q != 0.0) {
        r[n++] = c[0] / q;
      }
    }
  }
  return n;
}

/* Rdot on the accepted step as the cubic Hermite interpolant of its ends' Rdot and R-ddot,
 * sum_k herm[k] theta^k with theta = (t - ta)/(tb - ta). */
static inline void hb_ev_rdot_hermite(const hb_ev *e, double herm[4]) {
  const double va = e->ya[1], vb = e->yb[1], h = e->tb - e->ta;
  const double ha = h * e->fa[1], hb = h * e->fb[1];
  herm[0] = va;
  herm[1] = ha;
  herm[2] = 3.0 * (vb - va) - 2.0 * ha - hb;
  herm[3] = 2.0 * (va - vb) + ha + hb;
}

/* An extremum vh of Rdot inside the step near 0 (below half the ends' larger |Rdot|), or beyond
 * it (of the other sign than both ends): a pair of extrema of R may hide there. */
static inline int hb_ev_near0(double vh, double va, double vb, double vmax) {
  return fabs(vh) < 0.5 * vmax || ((vh > 0.0) != (va > 0.0) && (vh > 0.0) != (vb > 0.0));
}

/* 1 where a critical point in (0, 1) of the Hermite cubic herm (hb_ev_rdot_hermite) of Rdot,
 * whose ends are va and vb, is near 0 (hb_ev_near0): the screen of the event layer's
 * split_points (hb_loop_inline.h) and of the compiled lanes' quiet steps. */
static inline int hb_ev_hermite_near0(const double herm[4], double va, double vb) {
  const double c[3] = {herm[1], 2.0 * herm[2], 3.0 * herm[3]};
  double r[2];
  const int n = hb_quad_roots(c, r);
  const double vmax = fmax(fabs(va), fabs(vb));
  for (int i = 0; i < n; i++) {
    const double th = r[i];
    if (th > 0.0 && th < 1.0 &&
        hb_ev_near0(herm[0] + th * (herm[1] + th * (herm[2] + th * herm[3])), va, vb, vmax)) {
      return 1;
    }
  }
  return 0;
}

/* Monomial coefficients c[0..n-1] of the polynomial through (x[k], v[k]), k < n <= 13. */
void hb_poly_fit(const double *x, const double *v, int n, double *c);

#endif
