/* hb_rk.h — explicit embedded Runge–Kutta pairs with FSAL, PI step control and dense output.
 *
 * Methods (names for hb_rk_method_find), RHS evaluations per accepted step (FSAL reuses the
 * last stage), and why each is hand-written rather than taken from GSL's ode-initval2 (which
 * has rkf45, rkck, rk8pd, msbdf: none FSAL, none with a continuous extension, and a driver
 * that gives no dense output, so an event such as R_min could only be found at step points):
 *   "dopri5"  Dormand–Prince 5(4), 4th-order dense output (Shampine)      6 RHS/step
 *             GSL has no DP5; rkf45/rkck spend 6 fresh stages per step and cannot interpolate.
 *             Measured (docs/performance.md, GSL best / ours at equal error, 5 scenes): 0.79-1.12x
 *             at 1e-6, 0.28-0.70x at 1e-9; kept for its dense output (events).
 *   "tsit5"   Tsitouras 5(4), 4th-order dense output                      6 RHS/step
 *             Not in GSL; DP5's cost with smaller principal error coefficients.
 *             Measured (docs/performance.md, GSL best / ours at equal error, 5 scenes): 0.75-1.10x
 *             at 1e-6, 0.27-0.86x at 1e-9; kept for its dense output (events).
 *   "vern65"  Verner 6(5) "most efficient", 6th-order dense output        8 RHS/step (+3 lazily)
 *             No 6(5) pair in GSL; the paper used Verner's 1978 RK5/6 family.
 *             Measured (docs/performance.md, GSL best / ours at equal error, 5 scenes): 0.88-1.17x
 *             at 1e-6, 0.90-1.01x at 1e-9.
 *   "dop853"  Dormand–Prince 8(5,3), 7th-order dense output (Hairer)    12 RHS/step (+3 lazily)
 *             GSL's rk8pd (8(7)13M) takes 13 RHS/step, is not FSAL and has no dense output.
 *             Measured (docs/performance.md, GSL best / ours at equal error, 5 scenes): 0.87-1.24x
 *             at 1e-6, 0.83-1.18x at 1e-9; specialised (inlined RHS) 1.5-2.7x.
 * The hot loop is hb_rk_inline.h, also usable directly as a fixed-dimension template with the
 * RHS inlined (specialised solvers); this library is an instantiation of it.  Coefficients:
 * hb_rk_tableaux.h, generated and order-checked by derive/tableaux.py.  Design notes:
 * docs/design.md.
 *
 * Conventions (GSL/CVODE style): objects with _alloc/_free; a system is a function pointer plus
 * `void *params`; every function returns a status and leaves the state untouched on failure;
 * no printing, no exit().  Integration runs forward in time (t_end > t).
 */
#ifndef HB_RK_H
#define HB_RK_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Right-hand side dy/dt = f(t, y).  Returns 0 on success, > 0 for a recoverable failure (the
 * trial step is rejected and retried with a smaller step; e.g. a state outside the model's
 * domain), < 0 for a fatal failure (integration stops with HB_RK_E_RHS_FATAL). */
typedef int (*hb_rk_rhs)(double t, const double y[], double dydt[], void *params);

/* The names of the hand-written methods, in the order of their tableaux: the one list, used by
 * hb_rk_method_names(), the scene's check of solve.method and the specialised solvers' method
 * tables. */
#define HB_RK_METHOD_NAMES "dopri5", "tsit5", "vern65", "dop853"

typedef struct hb_rk_method hb_rk_method; /* a tableau and its properties (immutable) */
typedef struct hb_rk hb_rk;               /* stepper state */

enum {
  HB_RK_OK = 0,
  HB_RK_E_MAX_STEPS = -1,      /* control.max_steps accepted steps taken */
  HB_RK_E_STEP_UNDERFLOW = -2, /* step size fell below h_min, or t + h == t */
  HB_RK_E_RHS_FATAL = -3,      /* the RHS returned < 0 */
  HB_RK_E_NONFINITE = -4,      /* too many consecutive rejections for non-finite values or
                                  recoverable RHS failures */
  HB_RK_E_INVALID = -5,        /* invalid argument (tolerances, t_end <= t, t outside step) */
  HB_RK_E_NOT_READY = -6,      /* hb_rk_step/hb_rk_dense before a successful hb_rk_init */
  HB_RK_E_REJECTIONS = -7,     /* too many consecutive rejections on the error test alone */
  HB_RK_E_DENSE_RHS = -8       /* the RHS failed in an extra stage of the dense output */
};

/* Consecutive rejected trials after which hb_rk_step gives up (never accepts silently). */
#define HB_RK_MAX_CONSECUTIVE_REJECTIONS 50

typedef struct {
  double rtol;    /* relative tolerance (>= 0) */
  double atol;    /* absolute tolerance (>= 0, rtol + atol > 0), in units of y */
  double h_init;  /* first trial step; 0 = automatic (Hairer's algorithm) */
  double h_min;   /* smallest step allowed (0 = none; steps clipped to t_end are exempt) */
  double h_max;   /* largest step allowed (0 = none) */
  long max_steps; /* accepted steps allowed over the life of the stepper (<= 0: unlimited) */
} hb_rk_control;

const hb_rk_method *hb_rk_method_find(const char *name); /* NULL if unknown */
const char *hb_rk_method_name(const hb_rk_method *m);
int hb_rk_method_order(const hb_rk_method *m);
int hb_rk_method_order_embedded(const hb_rk_method *m);
int hb_rk_method_order_dense(const hb_rk_method *m);
int hb_rk_method_stages(const hb_rk_method *m); /* RHS evaluations per accepted step (FSAL) */
/* Names of all methods, NULL-terminated (for CLIs and tests). */
const char *const *hb_rk_method_names(void);

/* Allocates everything the stepper needs; nothing is allocated while stepping.  NULL if out of
 * memory or dim == 0. */
hb_rk *hb_rk_alloc(const hb_rk_method *m, size_t dim);
void hb_rk_free(hb_rk *r);

/* Sets the system and the initial value, evaluates f(t0, y0) and picks the first step.
 * Returns HB_RK_OK, HB_RK_E_INVALID, HB_RK_E_RHS_FATAL or HB_RK_E_NONFINITE (f(t0, y0) failed
 * or is not finite).  May be called again to restart. */
int hb_rk_init(hb_rk *r, hb_rk_rhs f, void *params, double t0, const double *y0,
               const hb_rk_control *ctl);

/* Takes ONE accepted step, never past t_end (a step that would come within 1% of t_end is
 * stretched to land on it exactly).  Returns HB_RK_OK or a negative HB_RK_E_* code; on error
 * the state (t, y, dydt, dense output of the last step) is unchanged. */
int hb_rk_step(hb_rk *r, double t_end);

double hb_rk_t(const hb_rk *r);           /* time of the current state */
double hb_rk_t_prev(const hb_rk *r);      /* start of the last accepted step (= t before any) */
const double *hb_rk_y(const hb_rk *r);    /* current state, dim values */
const double *hb_rk_dydt(const hb_rk *r); /* f(t, y) (the FSAL stage) */
double hb_rk_h_next(const hb_rk *r);      /* step size the controller proposes next */

/* Continuous extension of the last accepted step at t in [t_prev, t]; exact at both ends.
 * For vern65 and dop853 the first call after a step evaluates 3 extra stages (counted in
 * hb_rk_nrhs); this is why the state is a cache behind a const pointer.  Returns HB_RK_OK,
 * HB_RK_E_INVALID (t outside the step), HB_RK_E_DENSE_RHS or HB_RK_E_RHS_FATAL. */
int hb_rk_dense(const hb_rk *r, double t, double *y_out);

long hb_rk_nsteps(const hb_rk *r);    /* accepted steps */
long hb_rk_nrejected(const hb_rk *r); /* rejected trial steps */
long hb_rk_nrhs(const hb_rk *r);      /* RHS evaluations */

const char *hb_rk_strerror(int code);

#ifdef __cplusplus
}
#endif

#endif /* HB_RK_H */
