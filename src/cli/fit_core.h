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
 * region, gsl_multifit_nlinear) works on the unbounded z.  Nothing here prints, except
 * fit_write_estimate_json to the stream it is given.
 */
#ifndef FIT_CORE_H
#define FIT_CORE_H

#include <stddef.h>
#include <stdio.h>

#include "fit_data.h"
#include "hyperbubble.h"

#define FIT_MAX_KEYS 32
#define FIT_MAX_SETS 64
#define FIT_MAX_EXPERIMENTS 16

typedef struct fit_key {
  char key[128];       /* scene key, or "data.time_shift" */
  char unit[16];       /* SI unit for the report */
  int log;             /* fitted in u = ln(theta) */
  int shift;           /* data.time_shift (not a scene key) */
  double init, lo, hi; /* SI */
  double a, b;         /* the bounds in u */
  /* several experiments (fit_add_experiment): a bubble.* key or the time shift is fitted per
   * experiment, one copy each: exp = its experiment (0-based), label = "KEY[e+1]"; a material
   * key is shared, exp = -1.  With one experiment every key has exp = -1 and label = key. */
  int exp;
  char label[144]; /* the name in the report */
} fit_key;

/* One experiment: its frames and the scene that gives its fixed values. */
typedef struct fit_experiment {
  const char *scene_path; /* the main scene, or its own (--data FILE:SCENE) */
  const char *data_path;  /* for messages; NULL with one experiment (fit_data names its file) */
  const fit_data *data;
  size_t off;         /* its first row in the residual vector */
  double noise_floor; /* m, of its frames (the continuation's stages) */
  double frame_dt;    /* its median frame interval, s */
  double scene_t_end; /* solve.t_end of its scene, s */
} fit_experiment;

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
  /* a start whose final stage ends at the iteration limit counts as converged (its chi2 bounds
   * the minimum from above; res->message says so): set by fit_models.c, 0 for a single fit */
  int accept_iteration_limit;
  char last_fail[320]; /* why the last failed evaluation failed */
  /* the experiments: exp[0] is the one of fit_problem_init (the fields above describe it),
   * further ones come from fit_add_experiment; their frames are concatenated into one residual
   * vector of n_points rows */
  size_t nexp;
  fit_experiment exp[FIT_MAX_EXPERIMENTS];
  size_t n_points;
  char model_name[64]; /* medium.model of the main scene: the material is shared */
} fit_problem;

/* Set up *p for the scene file and frames: method, tolerances, t_end.  0, or 2 + message. */
int fit_problem_init(fit_problem *p, const char *scene_path, char **sets, int nset,
                     const fit_data *data, char *err, size_t errlen);

/* One more experiment on the same material, after fit_problem_init and before fit_add_key:
 * its frames and the scene of its fixed values (the --set overrides apply to it too).  Refused
 * (2 + message naming the file): a scene that does not load, a medium.model other than the main
 * scene's, frames with sigma_m where the others have none or the other way round (one common
 * sigma is estimated over every experiment), more than FIT_MAX_EXPERIMENTS. */
int fit_add_experiment(fit_problem *p, const char *scene_path, const char *data_path,
                       const fit_data *data, char *err, size_t errlen);

/* Add one `--free KEY[=INIT[:LO:HI]]`.  Checks the key (known, numeric, not repeated), INIT,
 * LO < INIT < HI, LO > 0 for a log-space key.  0, or 2 + message naming the key.  With several
 * experiments a bubble.* key or data.time_shift becomes one key per experiment (INIT from each
 * experiment's scene unless given; the same LO:HI). */
int fit_add_key(fit_problem *p, const hb_scene *scene, const char *arg, char *err, size_t errlen);

/* After the keys: more frames than keys, every frame inside [0, t_end] at the initial shift,
 * and one evaluation at INIT that succeeds.  0, or 2 + message. */
int fit_check(fit_problem *p, char *err, size_t errlen);

/* Residuals at u (n values).  0, or 1 when the solve failed (p->last_fail says why). */
int fit_residuals(fit_problem *p, const double *u, double *r);

/* The model at u on n equally spaced model times from 0 to the last frame: camera times t (s)
 * and R (m), for the plot.  0, or 1 when the solve failed (p->last_fail). */
int fit_curve(fit_problem *p, const double *u, size_t n, double *t, double *R);
/* the same for experiment e */
int fit_curve_exp(fit_problem *p, size_t e, const double *u, size_t n, double *t, double *R);

/* The value and unit of a numeric scene key (as --free accepts it, data.time_shift aside) in a
 * scene: 0, or 2 + a message "OPT KEY: ..." (unknown, not numeric). */
int fit_scene_key(const hb_scene *scene, const char *opt, const char *key, double *value,
                  char *unit, size_t unitlen, char *err, size_t errlen);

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
  /* per experiment: sum of r^2 over its frames (weighted: chi2 with sigma given), and the sum
   * of (R_model - R)^2, m^2 */
  double exp_chi2[FIT_MAX_EXPERIMENTS], exp_rss[FIT_MAX_EXPERIMENTS];
} fit_result;

/* Fit from INIT and from starts - 1 further points of a space-filling design of the box
 * (a Halton sequence with a fixed random shift: deterministic), keep the lowest chi2, then
 * the statistics at it.  0 with *res filled (res->status may name a failure), or 2 + message
 * for what cannot be done (--jacobian analytic for a key without a forward sensitivity). */
int fit_run(fit_problem *p, int starts, fit_jacobian_kind jac, fit_result *res, char *err,
            size_t errlen);

/* Key j's estimate as the report's JSON object {"value", "stderr", "ci95", "unit", "scale",
 * "init", "bounds", "at_bound"} (non-finite numbers as null), for fit.json and --models. */
void fit_write_estimate_json(FILE *fp, const fit_key *k, const fit_result *r, size_t j);

#endif
