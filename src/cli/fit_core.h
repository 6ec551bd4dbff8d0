/* fit_core.h — least-squares fit of scene keys to a measured radius history (docs/fitting.md).
 *
 * The residual of frame i is r_i = (R_model(t_i - shift) - R_i)/w_i, w_i = sigma_i when the
 * frames carry sigma_m, else one common scale (sigma is then estimated from the residuals).
 * R_model comes from the dense output of one solve per parameter point (output.times = the
 * shifted frame times, HB_RECORD_SERIES), on a fresh scene loaded from the file with the free
 * keys set by hb_scene_set: an evaluation shares nothing with another.
 *
 * Each free key has a fitted coordinate u = ln(theta) (positive keys) or u = theta, bounded to
 * [a, b] = [u(LO), u(HI)] by u = a + (b - a)/(1 + exp(-z)); GSL's Levenberg-Marquardt (trust
 * region, gsl_multifit_nlinear) works on the unbounded z.  Nothing here prints.
 */
#ifndef FIT_CORE_H
#define FIT_CORE_H

#include <stddef.h>

#include "fit_data.h"
#include "hyperbubble.h"

#define FIT_MAX_KEYS 16
#define FIT_MAX_SETS 64

typedef struct fit_key {
  char key[128];       /* scene key, or "data.time_shift" */
  char unit[16];       /* SI unit for the report */
  int log;             /* fitted in u = ln(theta) */
  int shift;           /* data.time_shift (not a scene key) */
  double init, lo, hi; /* SI */
  double a, b;         /* the bounds in u */
} fit_key;

typedef struct fit_problem {
  const char *scene_path;
  char **sets; /* --set overrides applied before the free keys */
  int nset;
  /* a model to switch to after the --set overrides, with these parameters (hb_scene_set_model;
   * the free keys are set after it), or NULL: the scene's; set after fit_problem_init
   * (fit_models.c) */
  const char *model;
  double model_params[HB_MODEL_MAX_PARAMS];
  const fit_data *data;
  int sigma_known; /* the frames carry sigma_m */
  double wscale;   /* the common weight when sigma is estimated, m */
  size_t nkeys;
  fit_key keys[FIT_MAX_KEYS];
  double fixed_shift; /* data.time_shift when it is not free */
  /* continuation (fit_run): a timing uncertainty sigma_t (s) that down-weights the frames where
   * R changes fast, against the noise floor (m) of the frames; 0 in the final stage */
  double sigma_t, noise_floor;
  size_t n_stages;
  double stages[8];   /* sigma_t of the stages before the final one, s */
  char method[16];    /* an src/rk stepper with dense output */
  double rtol, atol;  /* of every solve */
  double scene_t_end; /* solve.t_end of the scene, s */
  /* counters: a problem is used by one thread */
  long rhs_evals, solves, failed_solves;
  long sens_rhs_evals; /* of them, augmented (sensitivity) RHS evaluations */
  int jac_analytic;    /* the Jacobian from hb_sensitivities (else central differences) */
  char last_fail[320]; /* why the last failed evaluation failed */
} fit_problem;

/* Set up *p for the scene file and frames: method, tolerances, t_end.  0, or 2 + message. */
int fit_problem_init(fit_problem *p, const char *scene_path, char **sets, int nset,
                     const fit_data *data, char *err, size_t errlen);

/* Add one `--free KEY[=INIT[:LO:HI]]`.  Checks the key (known, numeric, not repeated), INIT,
 * LO < INIT < HI, LO > 0 for a log-space key.  0, or 2 + message naming the key. */
int fit_add_key(fit_problem *p, const hb_scene *scene, const char *arg, char *err, size_t errlen);

/* After the keys: more frames than keys, every frame inside [0, t_end] at the initial shift,
 * and one evaluation at INIT that succeeds.  0, or 2 + message. */
int fit_check(fit_problem *p, char *err, size_t errlen);

/* Residuals at u (n values).  0, or 1 when the solve failed (p->last_fail says why). */
int fit_residuals(fit_problem *p, const double *u, double *r);

/* The model at u on n equally spaced model times from 0 to the last frame: camera times t (s)
 * and R (m), for the plot.  0, or 1 when the solve failed (p->last_fail). */
int fit_curve(fit_problem *p, const double *u, size_t n, double *t, double *R);

/* FIT_JAC_AUTO: analytic when every free key has a forward sensitivity, else fd */
typedef enum fit_jacobian_kind { FIT_JAC_FD, FIT_JAC_ANALYTIC, FIT_JAC_AUTO } fit_jacobian_kind;

typedef struct fit_result {
  char status[32]; /* "ok", "all_starts_failed", "no_convergence" (docs/fitting.md) */
  char message[512];
  int iterations; /* of the best start */
  int iterations_total;
  int starts, starts_failed, best_start;
  double wall_s;
  size_t n, k;
  double u[FIT_MAX_KEYS], value[FIT_MAX_KEYS];
  int at_bound[FIT_MAX_KEYS]; /* -1 lower, +1 upper, 0 inside */
  int has_se[FIT_MAX_KEYS];
  double se_u[FIT_MAX_KEYS]; /* standard error of u (of ln theta for log keys) */
  double stderr_[FIT_MAX_KEYS], ci_lo[FIT_MAX_KEYS], ci_hi[FIT_MAX_KEYS]; /* SI */
  double corr[FIT_MAX_KEYS][FIT_MAX_KEYS];
  double chi2, rss; /* chi2 = sum r^2 (weighted); rss = sum (R_model - R)^2, m^2 */
  long dof;
  double reduced_chi2; /* NAN when sigma was estimated */
  double sigma_est;    /* m; NAN when sigma was given */
  double aic, aicc, bic;
  /* identifiability: the singular values of the column-scaled Jacobian of the keys inside
   * their bounds; the weakest direction in u */
  double cond;
  double weakest[FIT_MAX_KEYS];
  int identifiable;
  char ident_message[768];
} fit_result;

/* Fit from INIT and from starts - 1 further points of a space-filling design of the box
 * (a Halton sequence with a fixed random shift: deterministic), keep the lowest chi2, then
 * the statistics at it.  0 with *res filled (res->status may name a failure), or 2 + message
 * for what cannot be done (--jacobian analytic for a key without a forward sensitivity). */
int fit_run(fit_problem *p, int starts, fit_jacobian_kind jac, fit_result *res, char *err,
            size_t errlen);

#endif
