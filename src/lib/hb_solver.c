/*
 * hb_solver.c — time integration, guarded steps, located events, series.
 *
 * Steppers: GSL odeiv2 (rk2 ... rk8pd, implicit rk*imp/bsimp with a
 * finite-difference Jacobian, msbdf through gsl_odeiv2_evolve_apply),
 * when src/rk is built, the hand-written embedded RK pairs (hb_rk.h), and for
 * thermal scenes, when CVODE is found, SUNDIALS CVODE one step at a time with
 * its dense output (hb_cvode.h).
 *
 * Guarded stepping: for the GSL steppers this file runs its own
 * step/control loop rather than gsl_odeiv2_evolve_apply, because GSL's
 * standard control accepts a step whose error estimate is NaN.  A trial step
 * is rejected and retried with half the step when the RHS reports a problem
 * (R <= 0, outside the model's domain, non-finite) or when the new state or
 * its error estimate is not finite.  A step below the minimum or too many
 * steps end the run with a named status; nothing is accepted silently.
 *
 * Events: every sign change of Rdot within an accepted step is located as a
 * root of Rdot(t) on the continuous solution (re-stepping from the step's
 * start with a partial step for GSL; dense output for hb_rk), by an
 * Anderson–Björck bracketing iteration.  Extrema of Rdot (roots of Rddot)
 * are located the same way for max |Rdot|.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "hb_events.h"
#include "hb_internal.h"
#include "hb_thermal.h"
#include "hb_thermal_jac.h"
#ifdef HB_HAVE_RK
#include "hb_rk.h"
#include "hb_rk_method.h"
#endif
#ifdef HB_HAVE_CVODE
#include "hb_cvode.h"
#endif
#include "hb_ros.h"

typedef enum { PATH_GSL, PATH_GSL_EVOLVE, PATH_RK, PATH_THERMAL, PATH_CVODE, PATH_ROS } step_path;

/* re-stepped states kept per accepted thermal step (root finding revisits the step ~10 times) */
#define HB_TH_CACHE 8

struct hb_solver {
  const hb_scene *scene;
  const hb_config *cfg;
  unsigned record;
  hb_forcing forcing;
  hb_rhs_ctx rhs;
  gsl_odeiv2_system sys;
  step_path path;
  const gsl_odeiv2_step_type *gsl_type;
  gsl_odeiv2_driver *drv;        /* owns step, control, evolve */
  gsl_odeiv2_step *restep;       /* explicit methods: a partial step of their own type */
  gsl_odeiv2_driver *restep_drv; /* implicit methods: error-controlled rk4imp re-steps */
#ifdef HB_HAVE_RK
  const hb_rk_method *rk_method;
  hb_rk *rk;
#endif
  hb_ev ev; /* the accepted step [ta, tb] (dimensionless), pending extremum, summary */
  long steps, rejected;
  /* records */
  hb_sample *series;
  size_t n_series, cap_series;
  hb_event *events;
  size_t n_events, cap_events;
  hb_profile *profiles;
  size_t n_profiles;
  size_t next_out, next_prof;
  /* series times: the scene's output times, or the caller's (hb_solver_set_output_times) */
  const double *out_times;
  size_t n_out_times;
  double *own_times; /* the caller's, copied; NULL when the scene's are used */
  /* run state */
  double h, hmin_user, tau_end;
  int started, stopped;
  double nat_period; /* natural_stop(): damped period at the state of rest, 0: no limit */
  /* thermal scenes (PATH_THERMAL): the whole state at the step's ends (ev holds its first
   * two components) and at the last re-step, tq_th */
  hb_thermal *th;
  int th_explicit; /* a thermal scene stepped by an explicit GSL method (finish's hint) */
  double *th_a, *th_b, *th_q, *th_w, tq_th;
  double mass0;
  /* the states re-stepped inside the current step (thermal_state_at starts from the latest
   * of them before tq): times th_ct, states th_c (HB_TH_CACHE x dim), th_cn of them valid */
  double *th_c, th_ct[HB_TH_CACHE];
  int th_cn, th_ci;
#ifdef HB_HAVE_CVODE
  hb_cvode *cv; /* PATH_CVODE: the whole thermal state, one CVODE step per accepted step */
#endif
  hb_ros *ros; /* PATH_ROS: the whole thermal state, one Rosenbrock step per accepted step */
  /* thermal.conserve_gas: p follows from the gas amount (held_expand, held_rhs_gsl): CVODE
   * and the Rosenbrock methods step z, the state without p; the GSL methods the whole state
   * with p's rate 0 and p ignored.  Work of dim (held_y, held_f: the last right-hand side's
   * state and rates; held_jy, held_z) and dim x dim (held_j); held_p the last p (vapour's
   * first guess); held_jac_full the whole system's Jacobian for the GSL methods, held_jac_fy
   * (CVODE's and the Rosenbrock methods' signature) for z's */
  double *held_y, *held_f, *held_jy, *held_z, *held_j, held_p;
  int held_ok;
  int (*held_jac_full)(double, const double *, double *, double *, void *);
  int (*held_jac_fy)(double, const double *, const double *, double *, double *, void *);
};

/* ------------------------------------------------------------- helpers */

static int grow(void **p, size_t *cap, size_t n, size_t size) {
  if (n < *cap) {
    return 0;
  }
  size_t nc = *cap ? 2 * *cap : 256;
  void *q = realloc(*p, nc * size);
  if (q == NULL) {
    return -1;
  }
  *p = q;
  *cap = nc;
  return 0;
}

/* Finite-difference Jacobian for the implicit GSL steppers (2x2: cheap). */
static int jacobian(double tau, const double y[], double *dfdy, double dfdt[], void *vctx) {
  double f0[2], f1[2];
  int st = hb_rhs(tau, y, f0, vctx);
  if (st != 0) {
    return st;
  }
  for (int j = 0; j < 2; j++) {
    double h = sqrt(DBL_EPSILON) * fmax(fabs(y[j]), 1e-3);
    double yy[2] = {y[0], y[1]};
    yy[j] += h;
    st = hb_rhs(tau, yy, f1, vctx);
    if (st != 0) {
      return st;
    }
    dfdy[0 * 2 + j] = (f1[0] - f0[0]) / h;
    dfdy[1 * 2 + j] = (f1[1] - f0[1]) / h;
  }
  double ht = sqrt(DBL_EPSILON) * fmax(fabs(tau), 1e-3);
  st = hb_rhs(tau + ht, y, f1, vctx);
  if (st != 0) {
    return st;
  }
  dfdt[0] = (f1[0] - f0[0]) / ht;
  dfdt[1] = (f1[1] - f0[1]) / ht;
  return 0;
}

static const gsl_odeiv2_step_type *gsl_type_find(const char *name, int *implicit) {
  static const struct {
    const char *name;
    int implicit;
  } names[] = {{"rk2", 0},    {"rk4", 0},    {"rkf45", 0},  {"rkck", 0},  {"rk8pd", 0},
               {"rk1imp", 1}, {"rk2imp", 1}, {"rk4imp", 1}, {"bsimp", 1}, {"msbdf", 2}};
  const gsl_odeiv2_step_type *types[] = {
      gsl_odeiv2_step_rk2,   gsl_odeiv2_step_rk4,    gsl_odeiv2_step_rkf45,  gsl_odeiv2_step_rkck,
      gsl_odeiv2_step_rk8pd, gsl_odeiv2_step_rk1imp, gsl_odeiv2_step_rk2imp, gsl_odeiv2_step_rk4imp,
      gsl_odeiv2_step_bsimp, gsl_odeiv2_step_msbdf};
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
    if (strcmp(names[i].name, name) == 0) {
      *implicit = names[i].implicit;
      return types[i];
    }
  }
  return NULL;
}

/* ------------------------------------------------------------- natural-period step limit */

/* Stress scenes 14709-14711 of seed 20261213 (and 921, 1578, 2911, 2962): an implicit
 * method's error control lets a lightly damped bubble ring with steps of 1/4 of its period and
 * more (bsimp crossed 2.6 periods in 10 steps), and a maximum and a minimum of R then lie
 * between two step ends where Rdot has one sign, which neither the sign test of r_extrema()
 * nor the ripple split (hb_loop_inline.h) sees (1 maximum and 2 minima for rk8pd's 2 and 3).  So
 * the implicit GSL methods (rk1imp, rk2imp, rk4imp, bsimp, msbdf) end a step from x = R/R0 by
 * HB_NATURAL_STEP_FRACTION of the damped period 2 pi/omega_d, omega_d^2 = omega^2 - beta^2, of the
 * linearisation of (2.17) (hb_linear_oscillation, hb_analyze.c, which gives hb_analyze's
 * omega2_at_R0), where
 *   - that oscillation is underdamped (omega^2 > beta^2), both about the state of rest under
 *     the scene's p_inf (after the step for step forcing) and at x: an overdamped or unstable
 *     rest, or none, sets no limit, so a stiff bubble that creeps to rest keeps its long
 *     implicit steps (the reason to pick an implicit method);
 *   - and the bubble oscillates freely by more than the tolerance that resolves an extremum
 *     (r_extrema()), and fast enough to add extrema to those of the drift of its state of
 *     rest under p_inf(t).  That rest moves at x_eq' = -p_inf'/K (K = rho R0^2 x omega^2, the
 *     static balance's stiffness at x); the free oscillation about it, read off the step's
 *     start, has the displacement d = -(x'' + 2 beta (x' - x_eq'))/omega^2 and the amplitude
 *     A^2 = d^2 + ((x' - x_eq')/omega)^2, and it can turn x' only where omega A > |x_eq'|.  A
 *     bubble at rest, and one that follows a slow drive quasi-statically, keep their long
 *     steps (stress scene 1029: quadratic_kv driven at 1.8 kHz, 426 kHz natural, took 4x the
 *     steps without the drift term, for no extremum more).
 * The linear period is a heuristic: a large oscillation has another period.  The limit takes
 * the longer of the periods at x and at the rest: the one at the rest alone bounds the whole
 * approach of a collapse onto a stiff rest by that rest's short period (Gent near its locking
 * stretch, step forcing, scene 1417: 6400 rk2imp steps where rk8pd takes 35); the one at x
 * alone bounds a start far out on a stiffening model by its local stiffness (Fung at 3 R0,
 * scene 885: 400 steps for 2e-11 s).  A large expansion, where the gas is soft, gets the rest's
 * period (conservative); a violent collapse is shorter, and the error control resolves it.
 * beta leaves out Keller-Miksis radiation damping (the limit may bind where that damping makes
 * the bubble overdamped).  The explicit methods' error control resolves the oscillation
 * without it (rk8pd: 21 steps, 2 maxima and 3 minima on scene 14711).
 *
 * The fraction, 1/8, is the harmonic drive's (hb_forcing.c).  The extrema of a linear
 * oscillation are half a period apart, so 1/4 would hold at most one per step, but the
 * oscillation is not linear: at 1/4, stress scene 1695 (mooney_rivlin, 27 MHz, rtol 6e-5) still
 * lost a minimum that rk8pd and 1/8 find.  The shorter steps cost bsimp little: its long steps
 * are expensive (extrapolation, and re-steps in 16 rk4imp sub-steps to locate events); scene
 * 100 (Ogden, 88 periods) took 191 steps and 738267 RHS evaluations without the limit, 376 and
 * 643390 at 1/4, 699 and 619840 at 1/8 (past its stress budget of 400 steps). */
#define HB_NATURAL_STEP_FRACTION 0.125

/* The damped period 2 pi/omega_d (dimensionless) of the linearisation at x, or INFINITY where
 * it is not underdamped; *w2, *beta: omega^2 and beta (dimensionless). */
static double damped_period(const hb_solver *s, double x, double *w2, double *beta) {
  const double ts = s->rhs.tscale;
  hb_linear_oscillation(s->cfg, x, w2, beta);
  *w2 *= ts * ts; /* dimensionless, as x' = dx/dtau */
  *beta *= ts;
  const double wd2 = *w2 - *beta * *beta;
  return wd2 > 0.0 && isfinite(wd2) ? 2.0 * M_PI / sqrt(wd2) : INFINITY;
}

/* At alloc: the damped period about the state of rest; 0 (no limit) where there is none. */
static void natural_setup(hb_solver *s) {
  const hb_config *c = s->cfg;
  double L = 1.0, w2, beta;
  double p_rest = c->ambient_pressure + (c->forcing == HB_FORCING_STEP ? c->amplitude : 0.0);
  s->nat_period = 0.0;
  if (hb_equilibrium_stretch(c, p_rest, &L) == 0) {
    double T = damped_period(s, L, &w2, &beta);
    s->nat_period = isfinite(T) ? T : 0.0;
  }
}

/* The end of a step from ta under the limit, or INFINITY. */
static double natural_stop(hb_solver *s) {
  if (!(s->nat_period > 0.0)) {
    return INFINITY;
  }
  const hb_config *c = s->cfg;
  const double ts = s->rhs.tscale, x = s->ev.ya[0];
  double w2 = 0.0, beta = 0.0, p = 0.0, dp = 0.0;
  const double T = damped_period(s, x, &w2, &beta);
  if (!isfinite(T)) {
    return INFINITY;
  }
  /* x_eq' = -p_inf'/K, K = rho R0^2 x omega^2 (Pa), in units of dx/dtau */
  hb_forcing_eval(&s->forcing, s->ev.ta * ts, &p, &dp);
  const double v_eq = -dp * ts * ts * ts / (c->density * c->radius * c->radius * x * w2);
  const double v = s->ev.ya[1] - v_eq, d = (s->ev.fa[1] + 2.0 * beta * v) / w2;
  const double A = sqrt(d * d + v * v / w2), tol = c->rtol * fabs(x) + c->atol;
  if (!(A > tol && sqrt(w2) * A > fabs(v_eq))) {
    return INFINITY;
  }
  return s->ev.ta + HB_NATURAL_STEP_FRACTION * fmax(T, s->nat_period);
}

/* ------------------------------------------------------------- thermal scenes */

/* Finite-difference Jacobian of the whole thermal state (docs/thermal.md: N + 3 evaluations of
 * hb_rhs_thermal, each O(N^2); the symbolic one is not derived yet). */
static int jacobian_thermal(double tau, const double y[], double *dfdy, double dfdt[], void *vctx) {
  hb_rhs_ctx *c = vctx;
  const size_t n = c->th->dim;
  double buf[2 * (HB_THERMAL_MAX_DIM)];
  double *f0 = buf, *f1 = buf + n, yy[HB_THERMAL_MAX_DIM];
  int st = hb_rhs_thermal(tau, y, f0, vctx);
  if (st != 0) {
    return st;
  }
  memcpy(yy, y, n * sizeof *yy);
  for (size_t j = 0; j < n; j++) {
    const double h = sqrt(DBL_EPSILON) * fmax(fabs(y[j]), 1e-3);
    yy[j] = y[j] + h;
    st = hb_rhs_thermal(tau, yy, f1, vctx);
    yy[j] = y[j];
    if (st != 0) {
      return st;
    }
    for (size_t i = 0; i < n; i++) {
      dfdy[i * n + j] = (f1[i] - f0[i]) / h;
    }
  }
  const double ht = sqrt(DBL_EPSILON) * fmax(fabs(tau), 1e-3);
  st = hb_rhs_thermal(tau + ht, y, f1, vctx);
  if (st != 0) {
    return st;
  }
  for (size_t i = 0; i < n; i++) {
    dfdt[i] = (f1[i] - f0[i]) / ht;
  }
  return 0;
}

/* The gas amount as an invariant of the time integration (thermal.conserve_gas;
 * docs/thermal.md, "The gas amount"): CVODE steps z = (x, v, phi_1 .., psi .., k ..), the
 * state without p (the GSL methods: the whole state, p's rate 0 and its value ignored), and p
 * is the value for which the discrete amount m(y) of (T4)/(V6) is the initial m0
 * (hb_thermal_p_of_mass).  The right-hand side is the whole system's (its
 * correction (C1)-(C2) included, so that the energy identity holds as in the whole state)
 * without the row of p: on m = m0 it is the same system, and no integrator's error can move
 * m, which a BDF's did by ~1e3 rtol over a violent collapse. */

/* p (y[2]) from the gas amount, the rest of y given */
static int held_fix(hb_solver *s, double *y) {
  y[2] = s->held_p;
  if (hb_thermal_p_of_mass(s->th, s->mass0, y) != 0) {
    s->rhs.last_fail = HB_RHS_FIELD;
    return HB_RHS_FIELD;
  }
  s->held_p = y[2];
  return 0;
}

/* The GSL methods' system: the whole state, y[2] ignored (p from the amount) and its rate 0,
 * so that component carries no error and couples to nothing; each state the solver records
 * gets its p by held_fix. */
static int held_rhs_gsl(double tau, const double y[], double dydt[], void *ctx) {
  hb_solver *s = ctx;
  double *yy = s->held_y;
  memcpy(yy, y, s->th->dim * sizeof *yy);
  int st = held_fix(s, yy);
  if (st == 0) {
    st = hb_rhs_thermal(tau, yy, dydt, &s->rhs);
  }
  if (st != 0) {
    return st;
  }
  dydt[2] = 0.0;
  return 0;
}

/* dp/dy_j = -(dm/dy_j)/(dm/dp) at y (p already the amount's) into gm (dim; gm[2] = 0): 0, or
 * HB_RHS_FIELD where the wall is refused */
static int held_dp(const hb_thermal *th, const double *y, double *gm) {
  double e = 0.0, kw = 0.0;
  if ((th->m > 0 || th->mt) && hb_thermal_wall_state(th, y, &e, &kw) != 0) {
    return HB_RHS_FIELD;
  }
  hb_thermal_mass_grad(th, y, e, kw, gm);
  const double mp = gm[2];
  for (size_t j = 0; j < th->dim; j++) {
    gm[j] = j == 2 ? 0.0 : -gm[j] / mp;
  }
  return 0;
}

/* Its Jacobian: the whole system's at the state with p from the amount, through the chain rule
 * (column j gains column p times dp/dy_j; p's row and column 0); dfdt as the whole system's */
static int held_jac_gsl(double tau, const double y[], double *dfdy, double dfdt[], void *ctx) {
  hb_solver *s = ctx;
  const size_t n = s->th->dim;
  double *yy = s->held_jy, dp[HB_THERMAL_MAX_DIM + 2];
  memcpy(yy, y, n * sizeof *yy);
  int st = held_fix(s, yy);
  st = st != 0 ? st : s->held_jac_full(tau, yy, dfdy, dfdt, &s->rhs);
  st = st != 0 ? st : held_dp(s->th, yy, dp);
  if (st != 0) {
    return st;
  }
  for (size_t i = 0; i < n; i++) {
    double *row = dfdy + i * n;
    const double a = i == 2 ? 0.0 : row[2];
    for (size_t j = 0; j < n; j++) {
      row[j] = i == 2 || j == 2 ? 0.0 : row[j] + a * dp[j];
    }
  }
  dfdt[2] = 0.0;
  return 0;
}

/* y from z (CVODE's, the Rosenbrock methods'), p from the amount */
static int held_expand(hb_solver *s, const double *z, double *y) {
  y[0] = z[0];
  y[1] = z[1];
  memcpy(y + 3, z + 2, (s->th->dim - 3) * sizeof *y);
  return held_fix(s, y);
}

static void held_reduce(const hb_solver *s, const double *y, double *z) {
  z[0] = y[0];
  z[1] = y[1];
  memcpy(z + 2, y + 3, (s->th->dim - 3) * sizeof *z);
}

static int held_rhs(double tau, const double z[], double dzdt[], void *ctx) {
  hb_solver *s = ctx;
  s->held_ok = 0;
  int st = held_expand(s, z, s->held_y);
  if (st == 0) {
    st = hb_rhs_thermal(tau, s->held_y, s->held_f, &s->rhs);
  }
  if (st != 0) {
    return st;
  }
  s->held_ok = 1;
  held_reduce(s, s->held_f, dzdt);
  return 0;
}

/* The Jacobian for z: the whole state's (held_jac_fy: CVODE's Newton matrix
 * hb_thermal_newton_fy, the Rosenbrock methods' exact hb_thermal_jacobian_fy) by the chain rule
 * through p(z), dp/dz_j = -(dm/dy_j)/(dm/dp) (hb_thermal_mass_grad); df/dt without p's row */
static int held_jac(double tau, const double z[], const double fz[], double *dfdz, double dfdt[],
                    void *ctx) {
  (void)fz;
  hb_solver *s = ctx;
  const hb_thermal *th = s->th;
  const size_t n = th->dim, m = n - 1;
  double *y = s->held_jy, dp[HB_THERMAL_MAX_DIM + 2];
  int st = held_expand(s, z, y);
  if (st != 0) {
    return st;
  }
  const int same = s->held_ok && memcmp(y, s->held_y, n * sizeof *y) == 0;
  double ft[HB_THERMAL_MAX_DIM];
  st =
      s->held_jac_fy(tau, y, same ? s->held_f : NULL, s->held_j, dfdt != NULL ? ft : NULL, &s->rhs);
  if (st != 0) {
    return st;
  }
  st = held_dp(th, y, dp); /* over y's components */
  if (st != 0) {
    return st;
  }
  for (size_t i = 0; i < m; i++) {
    const double *row = s->held_j + (i < 2 ? i : i + 1) * n;
    double *out = dfdz + i * m;
    const double a = row[2];
    out[0] = row[0] + a * dp[0];
    out[1] = row[1] + a * dp[1];
    for (size_t j = 2; j < m; j++) {
      out[j] = row[j + 1] + a * dp[j + 1];
    }
    if (dfdt != NULL) {
      dfdt[i] = ft[i < 2 ? i : i + 1]; /* p(z) does not depend on t */
    }
  }
  return 0;
}

/* The thermal stepper: the scene's GSL method on the whole state through
 * gsl_odeiv2_evolve_apply (checked afterwards, as step_gsl_evolve), re-steps inside a step by
 * an error-controlled driver (rk4imp for the implicit methods, else the method itself). */
static int thermal_setup(hb_solver *s, int implicit, char *err, size_t errlen) {
  const int tight = strcmp(s->cfg->method, "cvode_tight") == 0;
  const int cvode = tight || strcmp(s->cfg->method, "cvode") == 0;
  const int ros = strcmp(s->cfg->method, "rodas5p") == 0 || strcmp(s->cfg->method, "rodas4") == 0;
  s->th_explicit = !implicit && !cvode && !ros;
  if (s->gsl_type == NULL && !cvode && !ros) {
    if (err != NULL && errlen > 0) {
      snprintf(err, errlen, "method \"%s\" is not supported for thermal scenes yet",
               s->cfg->method);
    }
    return HB_E_ARG;
  }
  if (hb_thermal_alloc(s->cfg, s->rhs.R0, s->rhs.U, s->rhs.p0, &s->th) != 0) {
    return HB_E_NOMEM;
  }
  const size_t n = s->th->dim;
  s->th_a = calloc((4 + HB_TH_CACHE) * n, sizeof *s->th_a);
  if (s->th_a == NULL) {
    return HB_E_NOMEM;
  }
  s->th_b = s->th_a + n;
  s->th_q = s->th_a + 2 * n;
  s->th_w = s->th_a + 3 * n;
  s->th_c = s->th_a + 4 * n;
  s->rhs.th = s->th;
  s->sys.function = hb_rhs_thermal;
  /* the generated Jacobian (hb_thermal_jac.c) where it holds for the model, else differences */
  s->sys.jacobian = hb_thermal_jac_covers(s->th) ? hb_thermal_jacobian : jacobian_thermal;
  s->sys.dimension = n;
  if (s->th->conserve) {
    /* p from the gas amount (held_expand, held_rhs_gsl) */
    s->held_y = calloc(4 * n + n * n, sizeof *s->held_y);
    if (s->held_y == NULL) {
      return HB_E_NOMEM;
    }
    s->held_f = s->held_y + n;
    s->held_jy = s->held_y + 2 * n;
    s->held_z = s->held_y + 3 * n;
    s->held_j = s->held_y + 4 * n;
    s->held_jac_full = s->sys.jacobian;
    s->sys.function = held_rhs_gsl;
    s->sys.jacobian = held_jac_gsl;
    s->sys.params = s;
  }
  if (ros) {
    /* a Rosenbrock method needs the exact Jacobian of what it integrates: the generated one
     * with the gas amount's correction (hb_thermal_jacobian_fy), where it holds */
    if (!hb_thermal_jac_covers(s->th)) {
      if (err != NULL && errlen > 0) {
        snprintf(err, errlen, "method \"%s\" needs the generated Jacobian of this model",
                 s->cfg->method);
      }
      return HB_E_ARG;
    }
    s->path = PATH_ROS;
    const hb_ros_method m = strcmp(s->cfg->method, "rodas4") == 0 ? HB_ROS_RODAS4 : HB_ROS_RODAS5P;
    if (s->held_y != NULL) {
      s->held_jac_fy = hb_thermal_jacobian_fy;
      s->ros = hb_ros_alloc(n - 1, m, held_rhs, held_jac, s);
    } else {
      s->ros = hb_ros_alloc(n, m, hb_rhs_thermal, hb_thermal_jacobian_fy, &s->rhs);
    }
    if (s->ros == NULL) {
      return HB_E_NOMEM;
    }
    natural_setup(s);
    return 0;
  }
  if (cvode) {
#ifdef HB_HAVE_CVODE
    /* CVODE's BDF on the whole state, its interpolant for every state inside a step; the
     * natural-period limit as for the implicit GSL methods (its steps are as long) */
    s->path = PATH_CVODE;
    /* the generated Jacobian where it holds, else CVODE's difference quotients (jac NULL) */
    const int jac = hb_thermal_jac_covers(s->th);
    if (s->th->conserve) {
      s->held_jac_fy = hb_thermal_newton_fy;
      s->cv = hb_cvode_alloc(n - 1, held_rhs, jac ? held_jac : NULL, s, tight);
    } else {
      s->cv = hb_cvode_alloc(n, hb_rhs_thermal, jac ? hb_thermal_newton_fy : NULL, &s->rhs, tight);
    }
    if (s->cv == NULL) {
      return HB_E_NOMEM;
    }
    natural_setup(s);
    return 0;
#else
    if (err != NULL && errlen > 0) {
      snprintf(err, errlen, "method \"%s\" is not available in this build (no SUNDIALS CVODE)",
               s->cfg->method);
    }
    return HB_E_ARG;
#endif
  }
  s->path = PATH_THERMAL;
  s->drv = gsl_odeiv2_driver_alloc_standard_new(&s->sys, s->gsl_type, 1e-6, s->cfg->atol,
                                                s->cfg->rtol, 1.0, 0.0);
  /* re-steps of the implicit methods: rk4imp (rk2imp, with Newton solves half as wide, ran
   * imrv2_bubtherm 1.2-1.5x faster but failed its re-steps on the 1 and 10 um ring-downs of
   * thermal.ringdown and on thermal.test_thermal's collapse) */
  s->restep_drv = gsl_odeiv2_driver_alloc_y_new(
      &s->sys, implicit ? gsl_odeiv2_step_rk4imp : s->gsl_type, 1e-6, s->cfg->atol, s->cfg->rtol);
  if (s->drv == NULL || s->restep_drv == NULL) {
    return HB_E_NOMEM;
  }
  gsl_odeiv2_driver_set_nmax(s->restep_drv, 1000000);
  if (implicit) {
    natural_setup(s);
  }
  return 0;
}

/* The end of a trial step of the whole thermal state at (t, s->th_b): taken as the step's end
 * (ev.tb, yb, fb; 0) where it moved on from ev.ta, R stayed positive, the state is finite and
 * the right-hand side accepts it (hb_rhs_thermal_wall: its refusals, and fb, without the
 * fields' O(N^2) derivatives, which were one right-hand side per step); else -1. */
static int thermal_end(hb_solver *s, double t) {
  const size_t n = s->th->dim;
  const double *y = s->th_b;
  int ok = t > s->ev.ta && y[0] > 0.0;
  for (size_t i = 0; ok && i < n; i++) {
    ok = isfinite(y[i]);
  }
  if (!ok || hb_rhs_thermal_wall(t, y, s->th_w, &s->rhs) != 0) {
    return -1;
  }
  s->ev.tb = t;
  memcpy(s->ev.yb, y, sizeof s->ev.yb);
  memcpy(s->ev.fb, s->th_w, sizeof s->ev.fb);
  return 0;
}

/* One accepted step of the whole state from th_b (the state at ev.ta) towards tau_stop. */
static int step_thermal(hb_solver *s, double tau_stop, double tau_end, double *h,
                        double hmin_user) {
  const size_t n = s->th->dim;
  memcpy(s->th_a, s->th_b, n * sizeof *s->th_a);
  s->tq_th = NAN; /* the re-step cache belongs to the previous step */
  s->th_cn = 0;
  for (;;) {
    double hmin = fmax(hmin_user, 4.0 * DBL_EPSILON * fmax(fabs(s->ev.ta), 1e-6 * tau_end));
    if (*h < hmin) {
      s->ev.sum.status = hb_ev_fail_status(s->rhs.last_fail);
      snprintf(s->ev.sum.message, sizeof s->ev.sum.message,
               "step size fell below the minimum at t = %.9g s, R/R0 = %.9g: %s",
               s->ev.ta * s->rhs.tscale, s->ev.ya[0], hb_ev_fail_reason(s->rhs.last_fail));
      return 1;
    }
    if (s->steps + s->rejected >= 20 * s->cfg->max_steps) {
      s->ev.sum.status = HB_STATUS_MAX_STEPS;
      snprintf(s->ev.sum.message, sizeof s->ev.sum.message, "too many trial steps");
      return 1;
    }
    double t = s->ev.ta, *y = s->th_b;
    memcpy(y, s->th_a, n * sizeof *y);
    size_t failed0 = s->drv->e->failed_steps;
    int rc = gsl_odeiv2_evolve_apply(s->drv->e, s->drv->c, s->drv->s, &s->sys, &t, tau_stop, h, y);
    s->rejected += (long)(s->drv->e->failed_steps - failed0);
    if (rc == GSL_SUCCESS && s->held_y != NULL && held_fix(s, y) != 0) {
      rc = GSL_EBADFUNC; /* no p holds the amount there: a shorter step */
    }
    if (rc == GSL_SUCCESS && thermal_end(s, t) == 0) {
      return 0;
    }
    s->rejected++;
    *h *= 0.5;
    gsl_odeiv2_evolve_reset(s->drv->e);
    gsl_odeiv2_step_reset(s->drv->s);
  }
}

/* One accepted step of the whole state with a stepper that retries its own trial steps, not
 * past tau_stop: CVODE (CV_ONE_STEP: error test, Newton convergence, states the right-hand
 * side refuses) or the Rosenbrock stepper (hb_ros.c); either fails only at its minimum step or
 * after repeated failures.  With the gas held they step z and y = th_b is its expansion. */
static int step_own(hb_solver *s, double tau_stop) {
  const size_t n = s->th->dim;
  memcpy(s->th_a, s->th_b, n * sizeof *s->th_a);
  s->tq_th = NAN;
  s->th_cn = 0;
  if (s->steps + s->rejected >= 20 * s->cfg->max_steps) {
    s->ev.sum.status = HB_STATUS_MAX_STEPS;
    snprintf(s->ev.sum.message, sizeof s->ev.sum.message, "too many trial steps");
    return 1;
  }
  double t = s->ev.ta, *y = s->th_b, *out = s->held_y != NULL ? s->held_z : y;
  char msg[200] = "";
  int rc;
  const char *who = "the Rosenbrock step accepted";
#ifdef HB_HAVE_CVODE
  if (s->cv != NULL) {
    rc = hb_cvode_step(s->cv, tau_stop, &t, out, msg, sizeof msg);
    s->rejected = hb_cvode_rejected(s->cv);
    who = "CVODE accepted";
  } else
#endif
  {
    rc = hb_ros_step(s->ros, tau_stop, &t, out, msg, sizeof msg);
    s->rejected = hb_ros_rejected(s->ros);
  }
  /* no p holding the amount at the accepted state: the refusal below */
  const int lost = rc == 0 && s->held_y != NULL && held_expand(s, s->held_z, y) != 0;
  if (rc == 0 && !lost && thermal_end(s, t) == 0) {
    return 0;
  }
  memcpy(y, s->th_a, n * sizeof *y); /* the last accepted state stays the run's */
  const int why = rc == 0 && s->rhs.last_fail == HB_RHS_OK ? HB_RHS_NONFINITE : s->rhs.last_fail;
  s->ev.sum.status = hb_ev_fail_status(why);
  snprintf(s->ev.sum.message, sizeof s->ev.sum.message, "%s%s at t = %.9g s, R/R0 = %.9g: %s",
           rc != 0 ? msg : who, rc != 0 ? "" : " a state the right-hand side refuses",
           s->ev.ta * s->rhs.tscale, s->ev.ya[0], hb_ev_fail_reason(why));
  return 1;
}

/* The whole thermal state at tq in [ev.ta, ev.tb] into yq (re-stepped, and kept in th_q for
 * the series); 0 or an HB_RHS_* code.  The re-step starts from the latest state already
 * re-stepped inside this step before tq (th_c), else from th_a: locating an event evaluates
 * the step ~10 times at converging times, and re-stepping each from ta cost 70% of a run
 * (docs/thermal_performance.md).  Each re-step is under the run's tolerances, so a state from
 * the cache carries that error, as one from ta does. */
static int thermal_state_at(hb_solver *s, double tq, double *yq) {
  const size_t n = s->th->dim;
  if (tq <= s->ev.ta || tq >= s->ev.tb) {
    memcpy(yq, tq <= s->ev.ta ? s->th_a : s->th_b, n * sizeof *yq);
    return 0;
  }
  if (yq != s->th_q && tq == s->tq_th) {
    memcpy(yq, s->th_q, n * sizeof *yq);
    return 0;
  }
  if (s->path == PATH_CVODE || s->path == PATH_ROS) {
    /* the stepper's interpolant on its last step, which is [ta, tb] (CVodeGetDky, the
     * Rosenbrock pair's dense output); with the gas held, of z, expanded */
    double *out = s->held_y != NULL ? s->held_z : yq;
    int rc;
#ifdef HB_HAVE_CVODE
    if (s->cv != NULL) {
      rc = hb_cvode_dense(s->cv, tq, out);
    } else
#endif
    {
      rc = hb_ros_dense(s->ros, tq, out);
    }
    if (rc != 0 || (s->held_y != NULL && held_expand(s, s->held_z, yq) != 0)) {
      s->tq_th = NAN;
      return HB_RHS_NONFINITE;
    }
    if (yq != s->th_q) {
      memcpy(s->th_q, yq, n * sizeof *yq);
    }
    s->tq_th = tq;
    return 0;
  }
  double t = s->ev.ta;
  const double *from = s->th_a;
  for (int i = 0; i < s->th_cn; i++) {
    if (s->th_ct[i] <= tq && s->th_ct[i] > t) {
      t = s->th_ct[i];
      from = s->th_c + (size_t)i * n;
    }
  }
  memcpy(yq, from, n * sizeof *yq);
  if (t < tq) {
    /* the whole interval as the first try: it lies inside a step the run's method accepted
     * (from the step's start with 1/16 of it, a 200-point series cost 1.7x the run's time) */
    gsl_odeiv2_driver_reset_hstart(s->restep_drv, tq - t);
    int st = gsl_odeiv2_driver_apply(s->restep_drv, &t, tq, yq);
    if (st == GSL_SUCCESS && s->held_y != NULL) {
      st = held_fix(s, yq);
    }
    for (size_t i = 0; st == GSL_SUCCESS && i < n; i++) {
      if (!isfinite(yq[i])) {
        st = HB_RHS_NONFINITE;
      }
    }
    if (st != GSL_SUCCESS) {
      s->tq_th = NAN;
      return st > 0 && st <= HB_RHS_FIELD ? st : HB_RHS_NONFINITE;
    }
    const int slot = s->th_cn < HB_TH_CACHE ? s->th_cn++ : (s->th_ci++ % HB_TH_CACHE);
    s->th_ct[slot] = tq;
    memcpy(s->th_c + (size_t)slot * n, yq, n * sizeof *yq);
  }
  if (yq != s->th_q) {
    memcpy(s->th_q, yq, n * sizeof *yq);
  }
  s->tq_th = tq;
  return 0;
}

/* Peak centre temperature and gas-amount drift (T4) over the accepted steps; with mass
 * transfer, a boiling wall (HB_THERMAL_BOILING_MARGIN) stops the run: 0, or -3 with the status
 * and message set. */
static int thermal_track(hb_solver *s) {
  hb_summary *u = &s->ev.sum;
  const double T = hb_thermal_centre(s->th, s->th_b) * s->cfg->ambient_temperature;
  const double d = fabs(hb_thermal_mass(s->th, s->th_b) / s->mass0 - 1.0);
  u->T_max = fmax(u->T_max, T);
  u->gas_mass_drift = fmax(u->gas_mass_drift, d);
  const double kw = s->th->mt ? hb_thermal_wall_vapour(s->th, s->th_b) : 0.0;
  if (s->th->mt && !(kw < 1.0 - HB_THERMAL_BOILING_MARGIN)) {
    u->status = HB_STATUS_WALL_BOILING;
    snprintf(u->message, sizeof u->message,
             "the wall boils at t = %.9g s, R = %.6g m: p_B = %.6g Pa fell to the vapour's "
             "saturation pressure at the wall temperature (wall vapour fraction %.9g), which "
             "the saturated wall of thermal.mass_transfer cannot follow",
             s->ev.tb * s->rhs.tscale, s->ev.yb[0] * s->cfg->radius, s->th_b[2] * s->rhs.p0, kw);
    return -3;
  }
  return 0;
}

/* ------------------------------------------------------------- alloc */

int hb_solver_alloc(const hb_scene *scene, unsigned record, hb_solver **out, char *err,
                    size_t errlen) {
  *out = NULL;
  if (scene == NULL) {
    return HB_E_ARG;
  }
  hb_solver *s = calloc(1, sizeof *s);
  if (s == NULL) {
    return HB_E_NOMEM;
  }
  s->scene = scene;
  s->cfg = hb_scene_config(scene);
  s->record = record;
  s->out_times = s->cfg->output_times;
  s->n_out_times = s->cfg->n_output_times;
  if (hb_forcing_init(&s->forcing, s->cfg, scene->tab_interp) != 0) {
    free(s);
    return HB_E_NOMEM;
  }
  hb_rhs_setup(&s->rhs, s->cfg, &s->forcing);
  s->sys.function = hb_rhs;
  s->sys.jacobian = jacobian;
  s->sys.dimension = 2;
  s->sys.params = &s->rhs;

  int implicit = 0;
  s->gsl_type = gsl_type_find(s->cfg->method, &implicit);
  if (s->cfg->thermal) {
    int rc = thermal_setup(s, implicit, err, errlen);
    if (rc != 0) {
      hb_solver_free(s);
      return rc;
    }
  } else if (s->gsl_type != NULL) {
    s->path = implicit == 2 ? PATH_GSL_EVOLVE : PATH_GSL;
    s->drv = gsl_odeiv2_driver_alloc_standard_new(&s->sys, s->gsl_type, 1e-6, s->cfg->atol,
                                                  s->cfg->rtol, 1.0, 0.0);
    /* partial steps of an accepted step (state_inside) */
    if (implicit) {
      s->restep_drv = gsl_odeiv2_driver_alloc_y_new(&s->sys, gsl_odeiv2_step_rk4imp, 1e-6,
                                                    s->cfg->atol, s->cfg->rtol);
      if (s->restep_drv != NULL) {
        gsl_odeiv2_driver_set_nmax(s->restep_drv, 100000);
      }
    } else {
      s->restep = gsl_odeiv2_step_alloc(s->gsl_type, 2);
    }
    if (s->drv == NULL || (s->restep == NULL && s->restep_drv == NULL)) {
      hb_solver_free(s);
      return HB_E_NOMEM;
    }
    if (implicit) {
      natural_setup(s);
    }
  } else {
#ifdef HB_HAVE_RK
    s->path = PATH_RK;
    s->rk_method = hb_rk_method_find(s->cfg->method);
    if (s->rk_method != NULL) {
      s->rk = hb_rk_alloc(s->rk_method, 2);
    }
    if (s->rk == NULL) {
      if (err != NULL && errlen > 0) {
        snprintf(err, errlen, "cannot set up method \"%s\"", s->cfg->method);
      }
      hb_solver_free(s);
      return HB_E_ARG;
    }
#else
    if (err != NULL && errlen > 0) {
      snprintf(err, errlen, "method \"%s\" is not available in this build", s->cfg->method);
    }
    hb_solver_free(s);
    return HB_E_ARG;
#endif
  }
  if (record & HB_RECORD_PROFILES) {
    size_t n = s->cfg->n_profile_times;
    int np = s->cfg->profile_points;
    s->profiles = calloc(n + 1, sizeof *s->profiles);
    if (s->profiles == NULL) {
      hb_solver_free(s);
      return HB_E_NOMEM;
    }
    for (size_t i = 0; i < n; i++) {
      hb_profile *p = &s->profiles[i];
      p->r = calloc((size_t)np * 7, sizeof(double));
      if (p->r == NULL) {
        hb_solver_free(s);
        return HB_E_NOMEM;
      }
      p->stretch = p->r + np;
      p->tau_rr = p->r + 2 * np;
      p->tau_tt = p->r + 3 * np;
      p->visc_rr = p->r + 4 * np;
      p->visc_tt = p->r + 5 * np;
      p->p = p->r + 6 * np;
    }
  }
  s->ev.sum.status = HB_STATUS_NOT_RUN;
  *out = s;
  return 0;
}

int hb_solver_set_output_times(hb_solver *s, const double *times, size_t n, char *err,
                               size_t errlen) {
  if (s == NULL || (times == NULL && n > 0)) {
    return HB_E_ARG;
  }
  /* the rules of the scene's output.times (hb_scene.c), with the caller's argument named */
  double t_end = s->cfg->t_end;
  for (size_t i = 0; i < n; i++) {
    double t = times[i];
    if (!isfinite(t) || t < 0.0 || t > t_end * (1.0 + 1e-12)) {
      if (err != NULL && errlen > 0) {
        snprintf(err, errlen, "times: element %zu = %g is outside [0, t_end = %g]", i, t, t_end);
      }
      return HB_E_ARG;
    }
    if (i > 0 && !(t >= times[i - 1])) {
      if (err != NULL && errlen > 0) {
        snprintf(err, errlen, "times: must be in increasing order (element %zu)", i);
      }
      return HB_E_ARG;
    }
  }
  double *copy = NULL;
  if (n > 0) {
    copy = malloc(n * sizeof *copy);
    if (copy == NULL) {
      return HB_E_NOMEM;
    }
    memcpy(copy, times, n * sizeof *copy);
  }
  free(s->own_times);
  s->own_times = copy;
  s->out_times = n > 0 ? copy : s->cfg->output_times;
  s->n_out_times = n > 0 ? n : s->cfg->n_output_times;
  return 0;
}

void hb_solver_free(hb_solver *s) {
  if (s == NULL) {
    return;
  }
  hb_thermal_free(s->th);
  free(s->th_a);
#ifdef HB_HAVE_CVODE
  hb_cvode_free(s->cv);
#endif
  free(s->held_y);
  hb_ros_free(s->ros);
  free(s->own_times);
  if (s->drv != NULL) {
    gsl_odeiv2_driver_free(s->drv);
  }
  if (s->restep != NULL) {
    gsl_odeiv2_step_free(s->restep);
  }
  if (s->restep_drv != NULL) {
    gsl_odeiv2_driver_free(s->restep_drv);
  }
#ifdef HB_HAVE_RK
  if (s->rk != NULL) {
    hb_rk_free(s->rk);
  }
#endif
  hb_forcing_free(&s->forcing);
  if (s->profiles != NULL) {
    for (size_t i = 0; i < s->cfg->n_profile_times; i++) {
      free(s->profiles[i].r);
    }
  }
  free(s->profiles);
  free(s->series);
  free(s->events);
  free(s);
}

/* ------------------------------------------------------------- continuous solution */

/* The state (and, if f != NULL, its derivative) at tq strictly inside the last accepted
 * step, for hb_loop_inline.h.  Returns 0 or an HB_RHS_* code. */
static int state_inside(hb_solver *s, double tq, double y[2], double f[2]) {
  int st;
  if (s->path == PATH_THERMAL || s->path == PATH_CVODE || s->path == PATH_ROS) {
    st = thermal_state_at(s, tq, s->th_q);
    if (st != 0) {
      return st;
    }
    memcpy(y, s->th_q, 2 * sizeof *y);
    if (f != NULL) {
      st = hb_rhs_thermal_wall(tq, s->th_q, s->th_w, &s->rhs); /* Rdot, Rddot: O(N) */
      memcpy(f, s->th_w, 2 * sizeof *f);
    }
    return st;
  }
#ifdef HB_HAVE_RK
  if (s->path == PATH_RK) {
    st = hb_rk_dense(s->rk, tq, y);
    if (st != HB_RK_OK) {
      return HB_RHS_NONFINITE;
    }
    return f != NULL ? hb_rhs(tq, y, f, &s->rhs) : 0;
  }
#endif
  memcpy(y, s->ev.ya, sizeof s->ev.ya);
  if (s->restep_drv != NULL) {
    /* implicit methods take long steps where the problem is stiff, where an explicit re-step
     * is unstable: the A-stable rk4imp re-steps them from the step's start under its own
     * error control with the run's tolerances (a fixed number of sub-steps has no bound on
     * the error of the located events; stress scenes 82669, 92814 lost extrema so) */
    double t = s->ev.ta;
    gsl_odeiv2_driver_reset_hstart(s->restep_drv, (tq - t) / 16.0);
    st = gsl_odeiv2_driver_apply(s->restep_drv, &t, tq, y);
    if (st != GSL_SUCCESS || !isfinite(y[0]) || !isfinite(y[1])) {
      return st > 0 && st <= HB_RHS_FIELD ? st : HB_RHS_NONFINITE;
    }
    return f != NULL ? hb_rhs(tq, y, f, &s->rhs) : 0;
  }
  /* explicit GSL methods re-step with their own type: one partial step is at least as
   * accurate as the accepted one */
  double yerr[2], fin[2] = {s->ev.fa[0], s->ev.fa[1]};
  gsl_odeiv2_step_reset(s->restep);
  st = gsl_odeiv2_step_apply(s->restep, s->ev.ta, tq - s->ev.ta, y, yerr, fin, f, &s->sys);
  if (st != GSL_SUCCESS) {
    return st > 0 ? st : HB_RHS_NONFINITE;
  }
  return 0;
}

static int dense_degree(const hb_solver *s) {
  if (s->path == PATH_ROS) {
    return hb_ros_degree(s->ros);
  }
#ifdef HB_HAVE_CVODE
  if (s->path == PATH_CVODE) {
    return hb_cvode_order(s->cv); /* the interpolant of a BDF step of order q has degree q */
  }
#endif
#ifdef HB_HAVE_RK
  if (s->path == PATH_RK) {
    return s->rk_method->dense_degree;
  }
#endif
  (void)s;
  return 0;
}

/* ------------------------------------------------------------- records */

static int add_sample(hb_solver *s, double tau, const double y[2], const double f[2]) {
  if (grow((void **)&s->series, &s->cap_series, s->n_series, sizeof *s->series) != 0) {
    return -1;
  }
  hb_sample *p = &s->series[s->n_series++];
  const hb_rhs_ctx *c = &s->rhs;
  p->t = tau * c->tscale;
  p->R = y[0] * c->R0;
  p->Rdot = y[1] * c->U;
  p->Rddot = f[1] * c->U * c->U / c->R0;
  p->T_wall = p->T_centre = p->wall_vapour = 0.0;
  if (s->th != NULL) {
    /* p_B and the temperatures from the whole state at tau (the step's ends, or the last
     * re-step, which state_inside made for this tau) */
    if (thermal_state_at(s, tau, s->th_w) != 0) {
      return -2;
    }
    hb_rhs_pressures(c, tau, s->th_w, &p->pB, &p->pinf, &p->E);
    p->T_wall = hb_thermal_wall(s->th, s->th_w) * s->cfg->ambient_temperature;
    p->T_centre = hb_thermal_centre(s->th, s->th_w) * s->cfg->ambient_temperature;
    p->wall_vapour = hb_thermal_wall_vapour(s->th, s->th_w);
  } else {
    hb_rhs_pressures(c, tau, y, &p->pB, &p->pinf, &p->E);
  }
  p->p_emit = 0.0;
  double r = s->cfg->emitted_pressure_distance;
  if (r > 0.0) {
    /* incompressible far field: p - p_inf = rho (R^2 Rddot + 2 R Rdot^2)/r */
    p->p_emit = s->cfg->density * (p->R * p->R * p->Rddot + 2.0 * p->R * p->Rdot * p->Rdot) / r;
  }
  return 0;
}

/*
 * Radial profile at one instant (incompressible near field, §2):
 *   hoop stretch lam = r/r_o with r_o = (r^3 - R^3 + R0^3)^(1/3)     (2.15)
 *   elastic deviatoric stress tau_rr, tau_tt from model->stress(lam)
 *   viscous stress 2 mu du/dr = -4 mu R^2 Rdot/r^3, 2 mu u/r = 2 mu R^2 Rdot/r^3
 *   pressure from integrating (2.6) from r to infinity:
 *   p = p_inf + rho[(R^2 Rddot + 2 R Rdot^2)/r - R^4 Rdot^2/(2 r^4)] + tau_rr + E(lam),
 *   using 2 int_r^inf (tau_tt - tau_rr)/r' dr' = E(lam) (hb_model.h definition of E).
 */
static void fill_profile(hb_solver *s, hb_profile *p, double tau, const double y[2],
                         const double f[2]) {
  const hb_rhs_ctx *c = &s->rhs;
  const hb_config *cfg = s->cfg;
  double R = y[0] * c->R0, V = y[1] * c->U, A = f[1] * c->U * c->U / c->R0;
  double pinf, dp;
  hb_forcing_eval(c->forcing, tau * c->tscale, &pinf, &dp);
  p->t = tau * c->tscale;
  p->R = R;
  p->Rdot = V;
  p->Rddot = A;
  p->n = cfg->profile_points;
  double q = pow(cfg->profile_r_max, 1.0 / (p->n - 1));
  for (int i = 0; i < p->n; i++) {
    double r = R * pow(q, i);
    double ro3 = r * r * r - R * R * R + c->R0 * c->R0 * c->R0;
    double lam = r / cbrt(ro3);
    double tau2[2] = {0.0, 0.0};
    hb_elastic el = {0.0, 0.0, 0.0};
    if (lam > c->L_min && lam < c->L_max) {
      c->model->stress(lam, c->params, tau2);
      c->model->elastic(lam, c->params, &el);
    }
    double r3 = r * r * r;
    p->r[i] = r;
    p->stretch[i] = lam;
    p->tau_rr[i] = tau2[0];
    p->tau_tt[i] = tau2[1];
    p->visc_rr[i] = -4.0 * cfg->viscosity * R * R * V / r3;
    p->visc_tt[i] = 2.0 * cfg->viscosity * R * R * V / r3;
    p->p[i] = pinf +
              cfg->density *
                  ((R * R * A + 2.0 * R * V * V) / r - R * R * R * R * V * V / (2.0 * r3 * r)) +
              tau2[0] + el.E;
  }
}

static int rt_state_at(hb_solver *s, double tq, double y[2], double f[2]);

/* Outputs requested at times in (ta, tb]; the first call (ta = tb = 0) takes t = 0. */
static int outputs_in_step(hb_solver *s) {
  const hb_config *cfg = s->cfg;
  if (s->th != NULL && thermal_track(s) != 0) {
    return -3;
  }
  double ts = s->rhs.tscale;
  double y[2], f[2];
  if (s->record & HB_RECORD_SERIES) {
    if (s->n_out_times == 0) {
      if (add_sample(s, s->ev.tb, s->ev.yb, s->ev.fb) != 0) {
        return -1;
      }
    } else {
      while (s->next_out < s->n_out_times && s->out_times[s->next_out] / ts <= s->ev.tb) {
        double tq = s->out_times[s->next_out] / ts;
        if (rt_state_at(s, tq, y, f) != 0) {
          return -2; /* the solution inside the step could not be evaluated */
        }
        if (add_sample(s, tq, y, f) != 0) {
          return -1;
        }
        /* the time asked for, not (t / t*) t*, which can differ from it in the last bit */
        s->series[s->n_series - 1].t = s->out_times[s->next_out];
        s->next_out++;
      }
    }
  }
  if ((s->record & HB_RECORD_PROFILES) && s->profiles != NULL) {
    while (s->next_prof < cfg->n_profile_times &&
           cfg->profile_times[s->next_prof] / ts <= s->ev.tb) {
      double tq = cfg->profile_times[s->next_prof] / ts;
      if (rt_state_at(s, tq, y, f) != 0) {
        return -2;
      }
      fill_profile(s, &s->profiles[s->next_prof], tq, y, f);
      s->next_prof++;
      s->n_profiles = s->next_prof;
    }
  }
  return 0;
}

/* ------------------------------------------------------------- stepping */

/* The last accepted state lies on an edge of the model's domain (1e-6 relative).
 * Where dE/dL diverges there (Gent at I1 - 3 = J_m), the steps shrink to underflow
 * on the edge without a trial crossing it: that is the strain leaving the domain. */
static int at_domain_edge(const hb_solver *s) {
  double x = s->ev.ya[0];
  return fabs(x - s->rhs.L_min) <= 1e-6 * x || fabs(s->rhs.L_max - x) <= 1e-6 * x;
}

static int finite2(const double *a) {
  return isfinite(a[0]) && isfinite(a[1]);
}

/* One accepted step with a GSL stepper and our own guarded control loop, ending by
 * tau_stop; tau_end (>= tau_stop) sets the minimum step.
 * Returns 0 (accepted), or sets the summary's status and returns 1. */
static int step_gsl(hb_solver *s, double tau_stop, double tau_end, double *h, double hmin_user) {
  gsl_odeiv2_step *st = s->drv->s;
  gsl_odeiv2_control *ctl = s->drv->c;
  int why = -1;
  long domain0 = s->rhs.n_domain; /* trials of this step that left the domain */
  for (;;) {
    double hmin = fmax(hmin_user, 4.0 * DBL_EPSILON * fmax(fabs(s->ev.ta), 1e-6 * tau_end));
    double hh = *h, tnew;
    int clipped = 0;
    if (s->ev.ta + hh >= tau_stop) {
      hh = tau_stop - s->ev.ta;
      clipped = 1;
    }
    if (hh < hmin && !clipped) {
      /* trials that crossed the domain's edge make it a domain failure, even if the
       * last ones failed the error test (E grows without bound at the edge) */
      if (s->rhs.n_domain > domain0 || at_domain_edge(s)) {
        why = HB_RHS_DOMAIN;
      }
      s->ev.sum.status = hb_ev_fail_status(why);
      snprintf(s->ev.sum.message, sizeof s->ev.sum.message,
               "step size %.3g s fell below the minimum %.3g s at t = %.9g s, R/R0 = %.9g: %s",
               hh * s->rhs.tscale, hmin * s->rhs.tscale, s->ev.ta * s->rhs.tscale, s->ev.ya[0],
               hb_ev_fail_reason(why));
      if (why == HB_RHS_DOMAIN) {
        size_t n = strlen(s->ev.sum.message);
        snprintf(s->ev.sum.message + n, sizeof s->ev.sum.message - n, " (%.6g, %.6g)", s->rhs.L_min,
                 s->rhs.L_max);
      }
      return 1;
    }
    if (s->steps + s->rejected >= 20 * s->cfg->max_steps) {
      s->ev.sum.status = HB_STATUS_MAX_STEPS;
      snprintf(s->ev.sum.message, sizeof s->ev.sum.message,
               "%ld trial steps (%ld rejected) without reaching t_end", s->steps + s->rejected,
               s->rejected);
      return 1;
    }
    double y[2] = {s->ev.ya[0], s->ev.ya[1]}, yerr[2], fin[2] = {s->ev.fa[0], s->ev.fa[1]}, fout[2];
    int rc = gsl_odeiv2_step_apply(st, s->ev.ta, hh, y, yerr, fin, fout, &s->sys);
    if (rc != GSL_SUCCESS || !finite2(y) || !finite2(yerr) || !finite2(fout) || !(y[0] > 0.0)) {
      why = rc > 0 ? s->rhs.last_fail : (!(y[0] > 0.0) ? HB_RHS_NONPOSITIVE : HB_RHS_NONFINITE);
      s->rejected++;
      *h = 0.5 * hh;
      gsl_odeiv2_step_reset(st);
      continue;
    }
    double hnew = hh;
    int adj = gsl_odeiv2_control_hadjust(ctl, st, y, yerr, fout, &hnew);
    if (adj == GSL_ODEIV_HADJ_DEC) {
      why = -1;
      s->rejected++;
      *h = hnew;
      continue;
    }
    tnew = clipped ? tau_stop : s->ev.ta + hh;
    s->ev.tb = tnew;
    memcpy(s->ev.yb, y, sizeof y);
    memcpy(s->ev.fb, fout, sizeof fout);
    /* a clipped step (t_end, or the forcing's step limit) must not shrink the proposal */
    *h = clipped ? fmax(*h, hnew) : hnew;
    return 0;
  }
}

/* msbdf: GSL's own evolve loop towards tau_stop, with the result checked afterwards. */
static int step_gsl_evolve(hb_solver *s, double tau_stop, double tau_end, double *h,
                           double hmin_user) {
  for (;;) {
    double hmin = fmax(hmin_user, 4.0 * DBL_EPSILON * fmax(fabs(s->ev.ta), 1e-6 * tau_end));
    if (*h < hmin) {
      s->ev.sum.status = hb_ev_fail_status(s->rhs.last_fail);
      snprintf(s->ev.sum.message, sizeof s->ev.sum.message,
               "step size fell below the minimum at t = %.9g s: %s", s->ev.ta * s->rhs.tscale,
               hb_ev_fail_reason(s->rhs.last_fail));
      return 1;
    }
    if (s->steps + s->rejected >= 20 * s->cfg->max_steps) {
      s->ev.sum.status = HB_STATUS_MAX_STEPS;
      snprintf(s->ev.sum.message, sizeof s->ev.sum.message, "too many trial steps");
      return 1;
    }
    double t = s->ev.ta, y[2] = {s->ev.ya[0], s->ev.ya[1]};
    size_t failed0 = s->drv->e->failed_steps;
    int rc = gsl_odeiv2_evolve_apply(s->drv->e, s->drv->c, s->drv->s, &s->sys, &t, tau_stop, h, y);
    s->rejected += (long)(s->drv->e->failed_steps - failed0);
    double f[2];
    if (rc == GSL_SUCCESS && finite2(y) && y[0] > 0.0 && hb_rhs(t, y, f, &s->rhs) == 0 &&
        t > s->ev.ta) {
      s->ev.tb = t;
      memcpy(s->ev.yb, y, sizeof y);
      memcpy(s->ev.fb, f, sizeof f);
      return 0;
    }
    s->rejected++;
    *h *= 0.5;
    gsl_odeiv2_evolve_reset(s->drv->e);
    gsl_odeiv2_step_reset(s->drv->s);
  }
}

#ifdef HB_HAVE_RK
static int rk_rhs(double t, const double y[], double dydt[], void *p) {
  return hb_rhs(t, y, dydt, p);
}

static int step_rk(hb_solver *s, double tau_stop) {
  long domain0 = s->rhs.n_domain;
  int rc = hb_rk_step(s->rk, tau_stop);
  if (rc != HB_RK_OK) {
    hb_status st = HB_STATUS_STEPPER_FAILURE;
    if (rc == HB_RK_E_MAX_STEPS) {
      st = HB_STATUS_MAX_STEPS;
    } else if (rc == HB_RK_E_STEP_UNDERFLOW || rc == HB_RK_E_NONFINITE ||
               rc == HB_RK_E_REJECTIONS) {
      st = s->rhs.last_fail == HB_RHS_DOMAIN      ? HB_STATUS_LEFT_MODEL_DOMAIN
           : s->rhs.last_fail == HB_RHS_NONFINITE ? HB_STATUS_NONFINITE
                                                  : HB_STATUS_STEP_SIZE_UNDERFLOW;
      if (rc == HB_RK_E_NONFINITE && s->rhs.last_fail == HB_RHS_OK) {
        st = HB_STATUS_NONFINITE;
      }
      if (s->rhs.n_domain > domain0 || at_domain_edge(s)) {
        st = HB_STATUS_LEFT_MODEL_DOMAIN;
      }
    }
    s->ev.sum.status = st;
    snprintf(
        s->ev.sum.message, sizeof s->ev.sum.message, "%s at t = %.9g s (%s)", hb_rk_strerror(rc),
        hb_rk_t(s->rk) * s->rhs.tscale,
        hb_ev_fail_reason(st == HB_STATUS_LEFT_MODEL_DOMAIN ? HB_RHS_DOMAIN : s->rhs.last_fail));
    if (st == HB_STATUS_LEFT_MODEL_DOMAIN) {
      size_t n = strlen(s->ev.sum.message);
      snprintf(s->ev.sum.message + n, sizeof s->ev.sum.message - n,
               ", R/R0 = %.9g, domain (%.6g, %.6g)", s->ev.ya[0], s->rhs.L_min, s->rhs.L_max);
    }
    return 1;
  }
  s->ev.tb = hb_rk_t(s->rk);
  memcpy(s->ev.yb, hb_rk_y(s->rk), sizeof s->ev.yb);
  memcpy(s->ev.fb, hb_rk_dydt(s->rk), sizeof s->ev.fb);
  return 0;
}
#endif

/* One accepted step with the solver's stepper, ending by tau_stop: 0, or 1 (status set). */
static int step_any(hb_solver *s, double tau_stop) {
  switch (s->path) {
  case PATH_GSL:
    return step_gsl(s, tau_stop, s->tau_end, &s->h, s->hmin_user);
  case PATH_GSL_EVOLVE:
    return step_gsl_evolve(s, tau_stop, s->tau_end, &s->h, s->hmin_user);
  case PATH_THERMAL:
    return step_thermal(s, tau_stop, s->tau_end, &s->h, s->hmin_user);
  case PATH_CVODE: /* only where CVODE is built (thermal_setup) */
  case PATH_ROS:
    return step_own(s, tau_stop);
  default:
#ifdef HB_HAVE_RK
    return step_rk(s, tau_stop);
#else
    return 1;
#endif
  }
}

/* The latest end of a step from ta: the forcing's time scale and, for the implicit GSL
 * methods, a fraction of the natural period while the bubble rings (natural_stop()). */
static double step_end(hb_solver *s) {
  const double ts = s->rhs.tscale;
  return fmin(hb_forcing_step_end(&s->forcing, s->ev.ta * ts) / ts, natural_stop(s));
}

/* the step loop and the event layer (hb_loop_inline.h), as in every specialised solver */
#define HB_LOOP_PREFIX rt_
#define HB_LOOP_CTX hb_solver
#define HB_LOOP_STATE_AT(c, t, y, f) state_inside((c), (t), (y), (f))
#define HB_LOOP_DENSE_DEGREE(c) dense_degree(c)
#define HB_LOOP_STEP(c, tau_stop) step_any((c), (tau_stop))
#define HB_LOOP_STEP_END(c) step_end(c)
#define HB_LOOP_AFTER_STEP(c) outputs_in_step(c)
#define HB_LOOP_ACCEPTED(c) ((c)->steps)
#include "hb_loop_inline.h"

/* The located extrema, when they are recorded. */
static int record_event(void *ctx, hb_event_kind kind, double t, double R) {
  hb_solver *s = ctx;
  if (!(s->record & HB_RECORD_EVENTS)) {
    return 0;
  }
  if (grow((void **)&s->events, &s->cap_events, s->n_events, sizeof *s->events) != 0) {
    return -1;
  }
  s->events[s->n_events++] = (hb_event){kind, t, R};
  return 0;
}

/* Summary fields that depend on the last state. */
static void finish(hb_solver *s) {
#ifdef HB_HAVE_RK
  if (s->path == PATH_RK) {
    s->steps = hb_rk_nsteps(s->rk);
    s->rejected = hb_rk_nrejected(s->rk);
  }
#endif
  hb_summary *u = &s->ev.sum;
  if (s->th_explicit && u->status == HB_STATUS_MAX_STEPS) {
    /* the field's conduction is stiff (eigenvalues ~ chi N^4/x^2): an explicit method's
     * steps shrink to its time scale (a random thermal scene with rk8pd spent 5000 steps on
     * its first 6 ns) */
    const size_t k = strlen(u->message);
    snprintf(u->message + k, sizeof u->message - k,
             "; the thermal field is stiff: an explicit method (\"%s\") steps at its "
             "conduction time scale, use solve.method = \"cvode_tight\" (the default)",
             s->cfg->method);
  }
  hb_ev_finish(&s->ev, s->cfg, s->steps, s->rejected, s->rhs.nrhs);
}

/* Initial state, t = 0 outputs; s->stopped on failure. */
static void begin(hb_solver *s) {
  const hb_config *cfg = s->cfg;
  hb_rhs_ctx *c = &s->rhs;
  hb_summary *u = &s->ev.sum;
  s->ev.R0 = c->R0;
  s->ev.U = c->U;
  s->ev.tscale = c->tscale;
  s->ev.sink = record_event;
  s->ev.sink_ctx = s;
  hb_ev_begin(&s->ev, cfg);
  s->n_series = s->n_events = s->n_profiles = 0;
  s->next_out = s->next_prof = 0;
  s->steps = s->rejected = 0;
  s->started = 1;
  s->stopped = 0;
  c->nrhs = 0;
  c->last_fail = HB_RHS_OK;
  s->tau_end = cfg->t_end / c->tscale;
  s->hmin_user = cfg->h_min / c->tscale;
  s->h = cfg->h_init > 0.0 ? cfg->h_init / c->tscale : 1e-4 * fmin(s->tau_end, 1.0);
  int rc0;
  if (s->th != NULL) {
    s->th_b[0] = s->ev.ya[0];
    s->th_b[1] = s->ev.ya[1];
    hb_thermal_initial(s->th, cfg, s->th_b);
    memcpy(s->th_a, s->th_b, s->th->dim * sizeof *s->th_a);
    s->tq_th = NAN;
    s->th_cn = 0;
    s->mass0 = hb_thermal_mass(s->th, s->th_b);
    rc0 = hb_rhs_thermal(0.0, s->th_b, s->th_w, c);
    memcpy(s->ev.fa, s->th_w, sizeof s->ev.fa);
  } else {
    rc0 = hb_rhs(0.0, s->ev.ya, s->ev.fa, c);
  }
  if (rc0 != 0) {
    u->status = hb_ev_fail_status(c->last_fail);
    snprintf(u->message, sizeof u->message, "the initial state is invalid: %s",
             hb_ev_fail_reason(c->last_fail));
    s->stopped = 1;
    return;
  }
  s->ev.tb = s->ev.ta;
  memcpy(s->ev.yb, s->ev.ya, sizeof s->ev.ya);
  memcpy(s->ev.fb, s->ev.fa, sizeof s->ev.fa);
  if (s->path == PATH_GSL || s->path == PATH_GSL_EVOLVE || s->path == PATH_THERMAL) {
    gsl_odeiv2_driver_reset(s->drv);
  }
  if (s->held_y != NULL) {
    s->held_p = s->th_b[2];
    s->held_ok = 0;
  }
  if (s->path == PATH_CVODE || s->path == PATH_ROS) {
    /* h_init = 0: the stepper's own estimate of the first step; the Rosenbrock stepper skips
     * df/dt for a constant p_inf without a host's */
    char msg[200] = "";
    const double *y0 = s->th_b;
    if (s->held_y != NULL) {
      held_reduce(s, s->th_b, s->held_z);
      y0 = s->held_z;
    }
    const double h0 = cfg->h_init > 0.0 ? cfg->h_init / c->tscale : 0.0;
    int rc;
#ifdef HB_HAVE_CVODE
    if (s->cv != NULL) {
      rc = hb_cvode_init(s->cv, 0.0, y0, cfg->rtol, cfg->atol, h0, s->hmin_user, msg, sizeof msg);
    } else
#endif
    {
      hb_ros_set_autonomous(s->ros, cfg->forcing == HB_FORCING_CONSTANT && s->forcing.fn == NULL);
      rc = hb_ros_init(s->ros, 0.0, y0, cfg->rtol, cfg->atol, h0, s->hmin_user, msg, sizeof msg);
    }
    if (rc != 0) {
      u->status = HB_STATUS_STEPPER_FAILURE;
      snprintf(u->message, sizeof u->message, "%s", msg);
      s->stopped = 1;
      return;
    }
  }
#ifdef HB_HAVE_RK
  if (s->path == PATH_RK) {
    /* a minimum step so that a stalling run ends (the GSL path uses a few ulps of t) */
    double hmin = fmax(s->hmin_user, 4.0 * DBL_EPSILON * s->tau_end);
    hb_rk_control rc = {cfg->rtol, cfg->atol, cfg->h_init / c->tscale, hmin, 0.0, cfg->max_steps};
    int st = hb_rk_init(s->rk, rk_rhs, c, 0.0, s->ev.ya, &rc);
    if (st != HB_RK_OK) {
      u->status = HB_STATUS_STEPPER_FAILURE;
      snprintf(u->message, sizeof u->message, "%s", hb_rk_strerror(st));
      s->stopped = 1;
      return;
    }
  }
#endif
  const int rec = outputs_in_step(s);
  if (rec != 0) {
    if (rec != -3) { /* -3: the wall boils at t = 0, status and message set */
      u->status = HB_STATUS_STEPPER_FAILURE;
      snprintf(u->message, sizeof u->message, "out of memory while recording");
    }
    s->stopped = 1;
  }
}

/* Accepted steps until tau_target (<= tau_end) or a failure. */
static void advance_to(hb_solver *s, double tau_target) {
  if (!s->stopped && rt_advance(s, tau_target, s->cfg->max_steps) != 0) {
    s->stopped = 1;
  }
}

/* GSL's error handler is process-wide state: the library never sets it (switching it off and on
 * around a call races with other threads' solves); every GSL return code is checked here, and the
 * host switches the handler off once (hyperbubble.h). */
hb_status hb_solver_run(hb_solver *s) {
  begin(s);
  advance_to(s, s->tau_end);
  finish(s);
  return s->ev.sum.status;
}

hb_status hb_solver_start(hb_solver *s) {
  begin(s);
  finish(s);
  return s->ev.sum.status;
}

hb_status hb_solver_advance(hb_solver *s, double t) {
  if (!s->started) {
    begin(s);
  }
  double tau = fmin(t / s->rhs.tscale, s->tau_end);
  if (t >= s->cfg->t_end) {
    tau = s->tau_end;
  }
  advance_to(s, tau);
  finish(s);
  return s->ev.sum.status;
}

void hb_solver_state(const hb_solver *s, double *t, double *R, double *Rdot) {
  *t = s->ev.ta * s->rhs.tscale;
  *R = s->ev.ya[0] * s->rhs.R0;
  *Rdot = s->ev.ya[1] * s->rhs.U;
}

void hb_solver_set_forcing(hb_solver *s, hb_pinf_fn fn, void *ctx) {
  s->forcing.fn = fn;
  s->forcing.fn_ctx = ctx;
}

void hb_solver_set_wall_(hb_solver *s, hb_cs_wall_fn wall, void *params) {
  s->rhs.wall = wall;
  s->rhs.wall_params = params;
}

const hb_summary *hb_solver_summary(const hb_solver *s) {
  return &s->ev.sum;
}
size_t hb_solver_series_length(const hb_solver *s) {
  return s->n_series;
}
const hb_sample *hb_solver_series(const hb_solver *s) {
  return s->series;
}
size_t hb_solver_event_count(const hb_solver *s) {
  return s->n_events;
}
const hb_event *hb_solver_events(const hb_solver *s) {
  return s->events;
}
size_t hb_solver_profile_count(const hb_solver *s) {
  return s->n_profiles;
}
const hb_profile *hb_solver_profiles(const hb_solver *s) {
  return s->profiles;
}

/* the context's scene config pointer is needed by hb_output.c */
const hb_config *hb_solver_config_(const hb_solver *s);
const hb_config *hb_solver_config_(const hb_solver *s) {
  return s->cfg;
}
const hb_scene *hb_solver_scene_(const hb_solver *s);
const hb_scene *hb_solver_scene_(const hb_solver *s) {
  return s->scene;
}
