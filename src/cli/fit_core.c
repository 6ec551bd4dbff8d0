/* fit_core.c — keys, residuals, finite-difference Jacobian, Levenberg-Marquardt, statistics
 * (fit_core.h, docs/fitting.md). */
#define _POSIX_C_SOURCE 200809L
#include "fit_core.h"
#include "hb_json.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

/* the residual of every frame at a point where the solve failed, in units of w_i: far above
 * any fitted residual, so that the trust-region step is rejected and the region shrinks */
#define FIT_FAIL_RESIDUAL 1e6
/* the tolerances of every solve: the finite-difference Jacobian divides the solve's error by
 * the step 1e-5, so the solve must be far more accurate than the fit needs */
#define FIT_RTOL 1e-12
#define FIT_ATOL 1e-14
#define FIT_FD_STEP 1e-5 /* in ln(theta), or relative in theta for a linear key */
/* a key whose fitted position in its box (u - a)/(b - a) is this close to 0 or 1 is at a bound */
#define FIT_AT_BOUND 1e-6
/* condition number of the column-scaled Jacobian above which a combination is reported as not
 * identifiable: the estimates are then correlated beyond |rho| = 1 - 2e-6 */
#define FIT_COND_LIMIT 1e3
/* the continuation's timing uncertainties, in frame intervals, before the plain fit */
#define FIT_STAGES 1.0, 0.25

/* ------------------------------------------------------------------ keys */

typedef struct scalar_key {
  const char *key, *unit;
  double lo, hi; /* documented range (docs/scene-format.md) */
  size_t off;    /* offset of the value in hb_config */
} scalar_key;

#define CFG(f) offsetof(hb_config, f)
static const scalar_key SCALARS[] = {
    {"medium.density", "kg/m^3", 0.0, INFINITY, CFG(density)},
    {"medium.sound_speed", "m/s", 0.0, INFINITY, CFG(sound_speed)},
    {"medium.viscosity", "Pa s", 0.0, INFINITY, CFG(viscosity)},
    {"medium.surface_tension", "N/m", 0.0, INFINITY, CFG(surface_tension)},
    {"bubble.radius", "m", 0.0, INFINITY, CFG(radius)},
    {"bubble.initial_radius", "m", 0.0, INFINITY, CFG(initial_radius)},
    {"bubble.initial_velocity", "m/s", -INFINITY, INFINITY, CFG(initial_velocity)},
    {"bubble.polytropic_exponent", "1", 1.0, INFINITY, CFG(polytropic_exponent)},
    {"bubble.vapour_pressure", "Pa", 0.0, INFINITY, CFG(vapour_pressure)},
    {"bubble.gas_pressure", "Pa", 0.0, INFINITY, CFG(gas_pressure)},
    {"forcing.ambient_pressure", "Pa", 0.0, INFINITY, CFG(ambient_pressure)},
    {"forcing.amplitude", "Pa", -INFINITY, INFINITY, CFG(amplitude)},
    {"forcing.frequency", "Hz", 0.0, INFINITY, CFG(frequency)},
    {"forcing.phase", "rad", -INFINITY, INFINITY, CFG(phase)},
    {"forcing.delay", "s", -INFINITY, INFINITY, CFG(delay)},
    {"forcing.width", "s", 0.0, INFINITY, CFG(width)},
};
#undef CFG

/* scene keys that exist but hold no number, or no physical quantity */
static const char *const NOT_NUMERIC[] = {
    "schema",         "medium.model",          "forcing.type",
    "forcing.file",   "forcing.interpolation", "forcing.sign",
    "solve.equation", "solve.method",          "bubble.equilibrium_radius"};

static int parse_num(const char *s, const char *end, double *x) {
  char buf[64];
  size_t n = (size_t)(end - s);
  if (n == 0 || n >= sizeof buf) {
    return -1;
  }
  memcpy(buf, s, n);
  buf[n] = '\0';
  char *e;
  *x = strtod(buf, &e);
  return *e == '\0' && isfinite(*x) ? 0 : -1;
}

/* what the key is: its unit, documented range and value in the scene.  0, or 2 + message */
static int resolve_key(const fit_data *d, const hb_scene *scene, const char *key, fit_key *k,
                       double *value, double *dlo, double *dhi, char *err, size_t errlen) {
  const hb_config *cfg = hb_scene_config(scene);
  snprintf(k->key, sizeof k->key, "%s", key);
  if (strcmp(key, "data.time_shift") == 0) {
    k->shift = 1;
    snprintf(k->unit, sizeof k->unit, "s");
    *value = 0.0;
    /* a tenth of the record either way; a shift that puts a frame before t = 0 is a failed
     * trial point (fit_residuals) */
    double span = d->t[d->n - 1] - d->t[0];
    *dlo = -0.1 * span;
    *dhi = 0.1 * span;
    return 0;
  }
  const char *mp = "medium.parameters.";
  if (strncmp(key, mp, strlen(mp)) == 0) {
    const hb_model *m = cfg->model;
    for (int i = 0; i < m->n_params; i++) {
      if (strcmp(key + strlen(mp), m->params[i].name) == 0) {
        snprintf(k->unit, sizeof k->unit, "%s", m->params[i].unit);
        *value = cfg->params[i];
        *dlo = m->params[i].min_value;
        *dhi = m->params[i].max_value;
        return 0;
      }
    }
    char names[512] = "";
    for (int i = 0; i < m->n_params; i++) {
      size_t l = strlen(names);
      snprintf(names + l, sizeof names - l, "%s%s", i ? ", " : "", m->params[i].name);
    }
    snprintf(err, errlen, "--free %s: unknown key: model '%s' has the parameters: %s", key, m->name,
             m->n_params ? names : "(none)");
    return 2;
  }
  for (size_t i = 0; i < sizeof SCALARS / sizeof SCALARS[0]; i++) {
    if (strcmp(key, SCALARS[i].key) == 0) {
      snprintf(k->unit, sizeof k->unit, "%s", SCALARS[i].unit);
      memcpy(value, (const char *)cfg + SCALARS[i].off, sizeof *value);
      *dlo = SCALARS[i].lo;
      *dhi = SCALARS[i].hi;
      return 0;
    }
  }
  for (size_t i = 0; i < sizeof NOT_NUMERIC / sizeof NOT_NUMERIC[0]; i++) {
    if (strcmp(key, NOT_NUMERIC[i]) == 0) {
      snprintf(err, errlen,
               "--free %s: not a numeric key that can be fitted (a fitted key is a number: "
               "medium.viscosity, medium.parameters.NAME, bubble.radius, data.time_shift, ...)",
               key);
      return 2;
    }
  }
  if (strncmp(key, "solve.", 6) == 0 || strncmp(key, "output.", 7) == 0 ||
      strncmp(key, "profiles.", 9) == 0) {
    snprintf(err, errlen, "--free %s: a numerical setting, not a physical key that can be fitted",
             key);
    return 2;
  }
  snprintf(err, errlen,
           "--free %s: unknown key (expected medium.parameters.NAME, medium.*, bubble.*, "
           "forcing.* numbers or data.time_shift)",
           key);
  return 2;
}

int fit_scene_key(const hb_scene *scene, const char *opt, const char *key, double *value,
                  char *unit, size_t unitlen, char *err, size_t errlen) {
  fit_key k;
  double dlo, dhi;
  char msg[768];
  if (strcmp(key, "data.time_shift") == 0) {
    snprintf(err, errlen, "%s %s: not a scene key (it belongs to fitted frames)", opt, key);
    return 2;
  }
  memset(&k, 0, sizeof k);
  if (resolve_key(NULL, scene, key, &k, value, &dlo, &dhi, msg, sizeof msg) != 0) {
    /* resolve_key words its messages for --free */
    const char *rest = strncmp(msg, "--free ", 7) == 0 ? msg + 7 : msg;
    snprintf(err, errlen, "%s %s", opt, rest);
    return 2;
  }
  snprintf(unit, unitlen, "%s", k.unit);
  return 0;
}

/* the scene of experiment e with the --set overrides, for the defaults of its keys */
static hb_scene *exp_scene(const fit_problem *p, size_t e, char *err, size_t errlen) {
  hb_scene *s = NULL;
  int rc = hb_scene_load(p->exp[e].scene_path, &s, err, errlen);
  for (int i = 0; rc == 0 && i < p->nset; i++) {
    rc = hb_scene_set(s, p->sets[i], err, errlen);
  }
  if (rc != 0) {
    hb_scene_free(s);
    return NULL;
  }
  return s;
}

static int add_one_key(fit_problem *p, const hb_scene *scene, const char *key, const char *eq,
                       const fit_data *d, int exp, char *err, size_t errlen);

int fit_add_key(fit_problem *p, const hb_scene *scene, const char *arg, char *err, size_t errlen) {
  const char *eq = strchr(arg, '=');
  size_t kl = eq != NULL ? (size_t)(eq - arg) : strlen(arg);
  char key[128];
  if (kl == 0 || kl >= sizeof key) {
    snprintf(err, errlen, "--free %s: expected KEY[=INIT[:LO:HI]]", arg);
    return 2;
  }
  memcpy(key, arg, kl);
  key[kl] = '\0';
  if (p->nkeys == FIT_MAX_KEYS) {
    snprintf(err, errlen, "--free %s: at most %d free keys", key, FIT_MAX_KEYS);
    return 2;
  }
  for (size_t i = 0; i < p->nkeys; i++) {
    if (strcmp(p->keys[i].key, key) == 0) {
      snprintf(err, errlen, "--free %s: the key is given twice", key);
      return 2;
    }
  }
  /* several experiments: the bubble and the camera clock are each experiment's own, the
   * material is shared */
  int per_exp =
      p->nexp > 1 && (strncmp(key, "bubble.", 7) == 0 || strcmp(key, "data.time_shift") == 0);
  if (!per_exp) {
    return add_one_key(p, scene, key, eq, p->data, -1, err, errlen);
  }
  if (p->nkeys + p->nexp > FIT_MAX_KEYS) {
    snprintf(err, errlen, "--free %s: one copy per experiment makes more than %d free keys in all",
             key, FIT_MAX_KEYS);
    return 2;
  }
  int rc = 0;
  for (size_t e = 0; rc == 0 && e < p->nexp; e++) {
    hb_scene *own = NULL;
    if (strcmp(p->exp[e].scene_path, p->scene_path) != 0) {
      char msg[512];
      own = exp_scene(p, e, msg, sizeof msg);
      if (own == NULL) {
        snprintf(err, errlen, "--free %s: %s", key, msg);
        return 2;
      }
    }
    rc = add_one_key(p, own != NULL ? own : scene, key, eq, p->exp[e].data, (int)e, err, errlen);
    hb_scene_free(own);
  }
  return rc;
}

/* one fitted key: for every experiment (exp = -1) or experiment exp's own copy */
static int add_one_key(fit_problem *p, const hb_scene *scene, const char *key, const char *eq,
                       const fit_data *d, int exp, char *err, size_t errlen) {
  fit_key k;
  memset(&k, 0, sizeof k);
  double value, dlo, dhi;
  int rc = resolve_key(d, scene, key, &k, &value, &dlo, &dhi, err, errlen);
  if (rc != 0) {
    return rc;
  }
  k.exp = exp;
  if (exp < 0) {
    snprintf(k.label, sizeof k.label, "%s", key);
  } else {
    snprintf(k.label, sizeof k.label, "%s[%d]", key, exp + 1);
  }
  double init = value, lo = NAN, hi = NAN;
  if (eq != NULL) {
    const char *s = eq + 1;
    const char *c1 = strchr(s, ':');
    const char *c2 = c1 != NULL ? strchr(c1 + 1, ':') : NULL;
    if (parse_num(s, c1 != NULL ? c1 : s + strlen(s), &init) != 0 ||
        (c1 != NULL &&
         (c2 == NULL || strchr(c2 + 1, ':') != NULL || parse_num(c1 + 1, c2, &lo) != 0 ||
          parse_num(c2 + 1, c2 + 1 + strlen(c2 + 1), &hi) != 0))) {
      snprintf(err, errlen,
               "--free %s: expected KEY=INIT or KEY=INIT:LO:HI with finite numbers, got '%s'",
               k.label, eq + 1);
      return 2;
    }
  }
  /* positive quantities in log space: the documented range starts at or above 0 */
  k.log = !k.shift && dlo >= 0.0 && init > 0.0;
  int given = !isnan(lo);
  if (!given) {
    lo = dlo;
    hi = dhi;
    if (k.log && !(lo > 0.0)) {
      lo = init * 1e-6; /* a range from 0 has no log-space bound: six decades below INIT */
    }
    if (k.log && !isfinite(hi)) {
      hi = init * 1e6;
    }
    if (!isfinite(lo) || !isfinite(hi)) {
      snprintf(err, errlen,
               "--free %s: the key's range [%g, %g] is not bounded: give "
               "--free %s=INIT:LO:HI",
               k.label, dlo, dhi, key);
      return 2;
    }
  }
  if (!(lo < hi)) {
    snprintf(err, errlen, "--free %s: expected LO < HI, got LO = %.17g, HI = %.17g", k.label, lo,
             hi);
    return 2;
  }
  if (given && !k.shift && (lo < dlo || hi > dhi)) { /* a shift has defaults, no range */
    snprintf(err, errlen, "--free %s: LO:HI = %.17g:%.17g leaves the key's range [%g, %g]", k.label,
             lo, hi, dlo, dhi);
    return 2;
  }
  if (k.log && !(lo > 0.0)) {
    snprintf(err, errlen, "--free %s: fitted in log space, so LO must be > 0, got %.17g", k.label,
             lo);
    return 2;
  }
  if (!(init > lo && init < hi)) {
    snprintf(err, errlen,
             "--free %s: INIT = %.17g must lie strictly inside LO:HI = %.17g:%.17g (the bound "
             "transform cannot start on a bound)",
             k.label, init, lo, hi);
    return 2;
  }
  k.init = init;
  k.lo = lo;
  k.hi = hi;
  k.a = k.log ? log(lo) : lo;
  k.b = k.log ? log(hi) : hi;
  p->keys[p->nkeys++] = k;
  return 0;
}

/* ------------------------------------------------------------------ problem */

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *x, size_t n) {
  qsort(x, n, sizeof *x, cmp_double);
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

/* the continuation's stages (one_start): sigma_t in multiples of the median frame interval;
 * the noise floor of frames without sigma_m from the median absolute second difference
 * (for white noise of sd s, R_{i-1} - 2 R_i + R_{i+1} has sd s sqrt(6); 1.4826 MAD = sd) */
static void exp_stages(fit_experiment *ex, double wscale) {
  const fit_data *d = ex->data;
  ex->noise_floor = 0.0;
  ex->frame_dt = 0.0;
  if (d->n < 3) {
    return;
  }
  double *x = malloc(d->n * sizeof *x);
  if (x == NULL) {
    return;
  }
  for (size_t i = 0; i + 1 < d->n; i++) {
    x[i] = d->t[i + 1] - d->t[i];
  }
  ex->frame_dt = median(x, d->n - 1);
  for (size_t i = 0; i + 2 < d->n; i++) {
    x[i] = fabs(d->R[i] - 2.0 * d->R[i + 1] + d->R[i + 2]);
  }
  ex->noise_floor = 1.4826 * median(x, d->n - 2) / sqrt(6.0);
  free(x);
  if (!(ex->noise_floor > 0.0)) {
    ex->noise_floor = 1e-3 * wscale; /* noise-free frames: a thousandth of the radius */
  }
}

static void set_stages(fit_problem *p) {
  fit_experiment *ex = &p->exp[0];
  exp_stages(ex, p->wscale);
  p->n_stages = 0;
  p->noise_floor = ex->noise_floor;
  if (!(ex->frame_dt > 0.0)) {
    return;
  }
  static const double mult[] = {FIT_STAGES};
  for (size_t i = 0; i < sizeof mult / sizeof mult[0]; i++) {
    p->stages[p->n_stages++] = mult[i] * ex->frame_dt;
  }
}

int fit_problem_init(fit_problem *p, const char *scene_path, char **sets, int nset,
                     const fit_data *data, char *err, size_t errlen) {
  memset(p, 0, sizeof *p);
  p->scene_path = scene_path;
  p->sets = sets;
  p->nset = nset;
  p->data = data;
  p->nexp = 1;
  p->exp[0].scene_path = scene_path;
  p->exp[0].data = data;
  p->n_points = data->n;
  p->sigma_known = data->sigma != NULL;
  double rmax = 0.0;
  for (size_t i = 0; i < data->n; i++) {
    rmax = fmax(rmax, data->R[i]);
  }
  p->wscale = rmax; /* any constant: the estimated-sigma statistics do not depend on it */
  set_stages(p);
  p->rtol = FIT_RTOL;
  p->atol = FIT_ATOL;
  hb_scene *s = NULL;
  int rc = hb_scene_load(scene_path, &s, err, errlen);
  for (int i = 0; rc == 0 && i < nset; i++) {
    rc = hb_scene_set(s, sets[i], err, errlen);
  }
  if (rc != 0) {
    hb_scene_free(s);
    return 2;
  }
  const hb_config *cfg = hb_scene_config(s);
  /* the fit reads R at the frame times from dense output: a src/rk pair has it (the GSL
   * steppers would re-step to each frame) */
  const char *dense[] = {"dopri5", "tsit5", "vern65", "dop853"};
  snprintf(p->method, sizeof p->method, "dop853");
  for (size_t i = 0; i < 4; i++) {
    if (cfg->method != NULL && strcmp(cfg->method, dense[i]) == 0) {
      snprintf(p->method, sizeof p->method, "%s", dense[i]);
    }
  }
  if (cfg->thermal && cfg->method != NULL) {
    /* a thermal scene steps its whole state with its GSL method (docs/thermal.md), re-stepped
     * to each frame; hb_sensitivities refuses it, so --jacobian auto takes differences */
    snprintf(p->method, sizeof p->method, "%s", cfg->method);
  }
  p->scene_t_end = cfg->t_end;
  p->exp[0].scene_t_end = cfg->t_end;
  snprintf(p->model_name, sizeof p->model_name, "%s", cfg->model->name);
  if (cfg->n_profile_times > 0 || cfg->emitted_pressure_distance > 0.0) {
    /* harmless, but the fit never writes them */
  }
  hb_scene_free(s);
  return 0;
}

int fit_add_experiment(fit_problem *p, const char *scene_path, const char *data_path,
                       const fit_data *data, char *err, size_t errlen) {
  if (p->nkeys > 0) {
    snprintf(err, errlen, "fit_add_experiment: the experiments come before the free keys");
    return 2;
  }
  if (p->nexp == FIT_MAX_EXPERIMENTS) {
    snprintf(err, errlen, "--data %s: at most %d experiments", data_path, FIT_MAX_EXPERIMENTS);
    return 2;
  }
  if ((data->sigma != NULL) != p->sigma_known) {
    snprintf(err, errlen,
             "--data %s: %s a sigma_m column and the first experiment's frames %s: either every "
             "experiment gives sigma_m or none does (then one common sigma is estimated)",
             data_path, data->sigma != NULL ? "has" : "has no", p->sigma_known ? "have" : "do not");
    return 2;
  }
  fit_experiment *ex = &p->exp[p->nexp];
  memset(ex, 0, sizeof *ex);
  ex->scene_path = scene_path;
  ex->data_path = data_path;
  ex->data = data;
  char msg[768];
  hb_scene *s = exp_scene(p, p->nexp, msg, sizeof msg);
  if (s == NULL) {
    snprintf(err, errlen, "--data %s: its scene: %s", data_path, msg);
    return 2;
  }
  const hb_config *cfg = hb_scene_config(s);
  int same = strcmp(cfg->model->name, p->model_name) == 0;
  if (!same) {
    snprintf(err, errlen,
             "--data %s: %s: key 'medium.model': expected \"%s\" as in the main scene %s (the "
             "experiments share the material), got \"%s\"",
             data_path, scene_path, p->model_name, p->scene_path, cfg->model->name);
  }
  ex->scene_t_end = cfg->t_end;
  hb_scene_free(s);
  if (!same) {
    return 2;
  }
  double rmax = p->wscale;
  for (size_t i = 0; i < data->n; i++) {
    rmax = fmax(rmax, data->R[i]);
  }
  p->wscale = rmax; /* one common weight: sigma is estimated in common */
  exp_stages(ex, p->wscale);
  ex->off = p->n_points;
  p->n_points += data->n;
  p->nexp++;
  return 0;
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double key_value(const fit_key *k, double u) {
  return k->log ? exp(u) : u;
}

/* the key enters experiment e: shared, or its own copy */
static int key_in(const fit_key *k, size_t e) {
  return k->exp < 0 || (size_t)k->exp == e;
}

static double shift_of(const fit_problem *p, size_t e, const double *u) {
  for (size_t j = 0; j < p->nkeys; j++) {
    if (p->keys[j].shift && key_in(&p->keys[j], e)) {
      return u[j];
    }
  }
  return p->fixed_shift;
}

/* the scene of one evaluation: loaded afresh, the free keys and the solve's settings set.
 * NULL with p->last_fail set when a value is refused by the scene's validation */
static hb_scene *eval_scene(fit_problem *p, size_t e, const double *u, const double *tm, size_t n) {
  char err[512];
  hb_scene *s = NULL;
  if (hb_scene_load(p->exp[e].scene_path, &s, err, sizeof err) != 0) {
    snprintf(p->last_fail, sizeof p->last_fail, "%.300s", err);
    return NULL;
  }
  char buf[256];
  int rc = 0;
  for (int i = 0; rc == 0 && i < p->nset; i++) {
    rc = hb_scene_set(s, p->sets[i], err, sizeof err);
  }
  if (rc == 0 && p->model != NULL) {
    rc = hb_scene_set_model(s, p->model, p->model_params, err, sizeof err);
  }
  for (size_t j = 0; rc == 0 && j < p->nkeys; j++) {
    if (!p->keys[j].shift && key_in(&p->keys[j], e)) {
      snprintf(buf, sizeof buf, "%s=%.17g", p->keys[j].key, key_value(&p->keys[j], u[j]));
      rc = hb_scene_set(s, buf, err, sizeof err);
    }
  }
  snprintf(buf, sizeof buf, "solve.method=\"%s\"", p->method);
  if (rc == 0) {
    rc = hb_scene_set(s, buf, err, sizeof err);
  }
  snprintf(buf, sizeof buf, "solve.rtol=%.17g", p->rtol);
  if (rc == 0) {
    rc = hb_scene_set(s, buf, err, sizeof err);
  }
  snprintf(buf, sizeof buf, "solve.atol=%.17g", p->atol);
  if (rc == 0) {
    rc = hb_scene_set(s, buf, err, sizeof err);
  }
  /* output.times = tm (the frames in model time); the run ends at the last one (output.times
   * must lie inside [0, t_end] whenever it is set, hence the order) */
  size_t cap = 32 + 26 * n;
  char *times = rc == 0 ? malloc(cap) : NULL;
  if (rc == 0 && times == NULL) {
    snprintf(err, sizeof err, "out of memory");
    rc = 1;
  }
  if (rc == 0) {
    size_t at = (size_t)snprintf(times, cap, "output.times=[");
    for (size_t i = 0; i < n; i++) {
      at += (size_t)snprintf(times + at, cap - at, "%s%.17g", i ? "," : "", tm[i]);
    }
    snprintf(times + at, cap - at, "]");
    double t_last = tm[n - 1];
    snprintf(buf, sizeof buf, "solve.t_end=%.17g", t_last);
    if (t_last > p->exp[e].scene_t_end) {
      rc = hb_scene_set(s, buf, err, sizeof err);
      if (rc == 0) {
        rc = hb_scene_set(s, times, err, sizeof err);
      }
    } else {
      rc = hb_scene_set(s, times, err, sizeof err);
      if (rc == 0) {
        rc = hb_scene_set(s, buf, err, sizeof err);
      }
    }
  }
  free(times);
  if (rc != 0) {
    snprintf(p->last_fail, sizeof p->last_fail, "%.300s", err);
    hb_scene_free(s);
    return NULL;
  }
  return s;
}

/* R (and Rdot) of the model at u at the model times tm[0..n-1] (increasing, >= 0): one solve.
 * 0, or 1 with p->last_fail set */
static int solve_at(fit_problem *p, size_t e, const double *u, const double *tm, size_t n,
                    double *R, double *Rdot) {
  p->solves++;
  hb_scene *s = eval_scene(p, e, u, tm, n);
  if (s == NULL) {
    p->failed_solves++;
    return 1;
  }
  hb_solver *sol = NULL;
  char err[512];
  int out = 1;
  if (hb_solver_alloc(s, HB_RECORD_SERIES, &sol, err, sizeof err) != 0) {
    snprintf(p->last_fail, sizeof p->last_fail, "%.300s", err);
  } else {
    hb_status st = hb_solver_run(sol);
    const hb_summary *sum = hb_solver_summary(sol);
    p->rhs_evals += sum->rhs_evals;
    if (st != HB_STATUS_OK) {
      snprintf(p->last_fail, sizeof p->last_fail, "the solve ended with status %s: %s",
               hb_status_name(st), sum->message);
    } else if (hb_solver_series_length(sol) != n) {
      snprintf(p->last_fail, sizeof p->last_fail, "the solve gave %zu of the %zu frame times",
               hb_solver_series_length(sol), n);
    } else {
      const hb_sample *ser = hb_solver_series(sol);
      out = 0;
      for (size_t i = 0; i < n; i++) {
        R[i] = ser[i].R;
        Rdot[i] = ser[i].Rdot;
        if (!isfinite(R[i]) || !isfinite(Rdot[i])) {
          out = 1;
          snprintf(p->last_fail, sizeof p->last_fail, "a non-finite radius at t = %.9g s", tm[i]);
        }
      }
    }
  }
  hb_solver_free(sol);
  hb_scene_free(s);
  if (out != 0) {
    p->failed_solves++;
  }
  return out;
}

/* the weight of frame i of experiment e: sigma_i or the common scale, widened in a
 * continuation stage by the timing uncertainty (fit_run's stages): the effective variance
 * sigma_i^2 + (Rdot sigma_t)^2, in units of the noise floor; each experiment's sigma_t is the
 * stage's multiple of its own frame interval */
static double weight(const fit_problem *p, size_t e, size_t i, double Rdot) {
  const fit_experiment *ex = &p->exp[e];
  const fit_data *d = ex->data;
  double w = p->sigma_known ? d->sigma[i] : p->wscale;
  if (p->sigma_t > 0.0) {
    double st = e == 0 ? p->sigma_t : p->sigma_t * ex->frame_dt / p->exp[0].frame_dt;
    double q = Rdot * st / (p->sigma_known ? d->sigma[i] : ex->noise_floor);
    w *= sqrt(1.0 + q * q);
  }
  return w;
}

/* the residuals of experiment e's frames (its n values).  0, or 1 (p->last_fail) */
static int residuals_exp(fit_problem *p, size_t e, const double *u, double *r) {
  const fit_data *d = p->exp[e].data;
  const size_t n = d->n;
  double shift = shift_of(p, e, u);
  if (d->t[0] - shift < 0.0) {
    snprintf(p->last_fail, sizeof p->last_fail,
             "%s%sdata.time_shift = %.9g s puts the frame at t = %.9g s (line %ld) before the "
             "model's t = 0",
             p->exp[e].data_path != NULL ? p->exp[e].data_path : "",
             p->exp[e].data_path != NULL ? ": " : "", shift, d->t[0], d->line[0]);
    p->solves++;
    p->failed_solves++;
    return 1;
  }
  double *buf = calloc(3 * n, sizeof *buf);
  if (buf == NULL) {
    snprintf(p->last_fail, sizeof p->last_fail, "out of memory");
    return 1;
  }
  double *tm = buf, *R = buf + n, *Rdot = buf + 2 * n;
  for (size_t i = 0; i < n; i++) {
    tm[i] = d->t[i] - shift;
  }
  int out = solve_at(p, e, u, tm, n, R, Rdot);
  for (size_t i = 0; out == 0 && i < n; i++) {
    r[i] = (R[i] - d->R[i]) / weight(p, e, i, Rdot[i]);
  }
  free(buf);
  return out;
}

int fit_residuals(fit_problem *p, const double *u, double *r) {
  for (size_t e = 0; e < p->nexp; e++) {
    if (residuals_exp(p, e, u, r + p->exp[e].off) != 0) {
      return 1;
    }
  }
  return 0;
}

int fit_curve_exp(fit_problem *p, size_t e, const double *u, size_t n, double *t, double *R) {
  const fit_data *d = p->exp[e].data;
  double shift = shift_of(p, e, u);
  double t_end = d->t[d->n - 1] - shift;
  double *tm = calloc(2 * n, sizeof *tm);
  if (tm == NULL || n < 2 || !(t_end > 0.0)) {
    free(tm);
    snprintf(p->last_fail, sizeof p->last_fail, "no curve to draw");
    return 1;
  }
  for (size_t i = 0; i < n; i++) {
    tm[i] = t_end * (double)i / (double)(n - 1);
  }
  int rc = solve_at(p, e, u, tm, n, R, tm + n);
  for (size_t i = 0; i < n; i++) {
    t[i] = tm[i] + shift;
  }
  free(tm);
  return rc;
}

int fit_curve(fit_problem *p, const double *u, size_t n, double *t, double *R) {
  return fit_curve_exp(p, 0, u, n, t, R);
}

int fit_check(fit_problem *p, char *err, size_t errlen) {
  if (p->nkeys == 0) {
    snprintf(err, errlen, "nothing to fit: give at least one --free KEY");
    return 2;
  }
  const size_t np = p->n_points;
  if (np <= p->nkeys) {
    snprintf(err, errlen,
             "%zu frame%s (in the window%s) for %zu free key%s%s: a fit needs more frames than "
             "free keys",
             np, np == 1 ? "" : "s", p->nexp > 1 ? ", over every experiment" : "", p->nkeys,
             p->nkeys == 1 ? "" : "s", p->nexp > 1 ? " (per-experiment copies included)" : "");
    return 2;
  }
  double u[FIT_MAX_KEYS];
  for (size_t j = 0; j < p->nkeys; j++) {
    const fit_key *k = &p->keys[j];
    u[j] = k->log ? log(k->init) : k->init;
  }
  for (size_t e = 0; e < p->nexp; e++) {
    const fit_data *d = p->exp[e].data;
    const char *dp = p->exp[e].data_path;
    double shift = shift_of(p, e, u);
    for (size_t i = 0; i < d->n; i++) {
      double tm = d->t[i] - shift;
      if (tm < 0.0) {
        snprintf(err, errlen,
                 "%s%sframe at t_s = %.17g (line %ld) is at model time %.17g s, before t = 0 "
                 "(shift %g s): outside the simulated interval",
                 dp != NULL ? dp : "", dp != NULL ? ": " : "", d->t[i], d->line[i], tm, shift);
        return 2;
      }
      if (tm > p->exp[e].scene_t_end) {
        snprintf(err, errlen,
                 "%s%sframe at t_s = %.17g (line %ld) is at model time %.17g s, after the "
                 "scene's solve.t_end = %.17g s: outside the simulated interval",
                 dp != NULL ? dp : "", dp != NULL ? ": " : "", d->t[i], d->line[i], tm,
                 p->exp[e].scene_t_end);
        return 2;
      }
    }
  }
  double *r = malloc(np * sizeof *r);
  if (r == NULL) {
    snprintf(err, errlen, "out of memory");
    return 2;
  }
  int rc = fit_residuals(p, u, r);
  free(r);
  if (rc != 0) {
    snprintf(err, errlen, "the model cannot be evaluated at the initial values: %s", p->last_fail);
    return 2;
  }
  return 0;
}

/* ------------------------------------------------------------------ transform */

static double logistic(double z) {
  return z >= 0.0 ? 1.0 / (1.0 + exp(-z)) : exp(z) / (1.0 + exp(z));
}

static void z_to_u(const fit_problem *p, const gsl_vector *z, double *u, double *dudz) {
  for (size_t j = 0; j < p->nkeys; j++) {
    const fit_key *k = &p->keys[j];
    double s = logistic(gsl_vector_get(z, j));
    u[j] = k->a + (k->b - k->a) * s;
    if (dudz != NULL) {
      dudz[j] = (k->b - k->a) * s * (1.0 - s);
    }
  }
}

static double u_to_z(const fit_key *k, double u) {
  double s = (u - k->a) / (k->b - k->a);
  s = fmin(fmax(s, 1e-15), 1.0 - 1e-15);
  return log(s / (1.0 - s));
}

/* ------------------------------------------------------------------ Jacobian */

static double fd_step(const fit_key *k, double u) {
  /* a linear key near 0 (a time shift) steps on the scale of its box, not of its value */
  return k->log ? FIT_FD_STEP : FIT_FD_STEP * fmax(fabs(u), 0.5 * (k->b - k->a));
}

/* dr/du by central differences in u (one-sided where one side fails).  J is n x k (row-major,
 * ldj = k).  A key moves only the experiments it enters: the rows of the others are 0 and
 * their solves are not repeated.  0, or 1 when a column could not be formed (p->last_fail). */
static int fd_jacobian(fit_problem *p, const double *u, double *J, double *rp, double *rm) {
  const size_t k = p->nkeys;
  double uu[FIT_MAX_KEYS];
  memcpy(uu, u, k * sizeof *u);
  for (size_t j = 0; j < k; j++) {
    double h = fd_step(&p->keys[j], u[j]);
    for (size_t e = 0; e < p->nexp; e++) {
      const size_t n = p->exp[e].data->n, off = p->exp[e].off;
      double *Je = J + off * k;
      if (!key_in(&p->keys[j], e)) {
        for (size_t i = 0; i < n; i++) {
          Je[i * k + j] = 0.0;
        }
        continue;
      }
      uu[j] = u[j] + h;
      int okp = residuals_exp(p, e, uu, rp) == 0;
      uu[j] = u[j] - h;
      int okm = residuals_exp(p, e, uu, rm) == 0;
      uu[j] = u[j];
      if (okp && okm) {
        for (size_t i = 0; i < n; i++) {
          Je[i * k + j] = (rp[i] - rm[i]) / (2.0 * h);
        }
        continue;
      }
      if (!okp && !okm) {
        return 1;
      }
      /* one side only: first order against the centre (computed into the other buffer) */
      double *side = okp ? rp : rm, *centre = okp ? rm : rp;
      double sgn = okp ? 1.0 : -1.0;
      if (residuals_exp(p, e, u, centre) != 0) {
        return 1;
      }
      for (size_t i = 0; i < n; i++) {
        Je[i * k + j] = sgn * (side[i] - centre[i]) / h;
      }
    }
  }
  return 0;
}

/* dr/du from the forward sensitivities (hb_sensitivities): one augmented solve per experiment,
 * with the keys that enter it.  The weights of a continuation stage (sigma_t > 0) depend on
 * Rdot; their derivative is left out (a Gauss-Newton approximation of the early stages only:
 * the final stage has sigma_t = 0 and its Jacobian is exact).  dR/dshift = -Rdot at the frame.
 * 0, or 1 (p->last_fail). */
static int analytic_jacobian_exp(fit_problem *p, size_t e, const double *u, double *J) {
  const fit_data *d = p->exp[e].data;
  const size_t n = d->n, k = p->nkeys;
  const double shift = shift_of(p, e, u);
  double *buf = calloc(3 * n + n * k, sizeof *buf);
  if (buf == NULL) {
    snprintf(p->last_fail, sizeof p->last_fail, "out of memory");
    return 1;
  }
  double *tm = buf, *R = buf + n, *Rdot = buf + 2 * n, *dR = buf + 3 * n;
  for (size_t i = 0; i < n; i++) {
    tm[i] = d->t[i] - shift;
  }
  const char *keys[FIT_MAX_KEYS];
  size_t col[FIT_MAX_KEYS], nk = 0;
  for (size_t j = 0; j < k; j++) {
    if (!p->keys[j].shift && key_in(&p->keys[j], e)) {
      col[nk] = j;
      keys[nk++] = p->keys[j].key;
    }
  }
  p->solves++;
  int out = 1;
  hb_scene *s = tm[0] >= 0.0 ? eval_scene(p, e, u, tm, n) : NULL;
  if (s != NULL) {
    char err[512];
    long nrhs = 0;
    int rc = hb_sensitivities(s, keys, nk, tm, n, R, Rdot, dR, &nrhs, err, sizeof err);
    p->rhs_evals += nrhs;
    p->sens_rhs_evals += nrhs;
    if (rc != 0) {
      snprintf(p->last_fail, sizeof p->last_fail, "the sensitivity solve failed: %.280s", err);
    } else {
      out = 0;
    }
    hb_scene_free(s);
  } else if (tm[0] < 0.0) {
    snprintf(p->last_fail, sizeof p->last_fail, "data.time_shift puts a frame before t = 0");
  }
  for (size_t i = 0; out == 0 && i < n; i++) {
    double w = weight(p, e, i, Rdot[i]);
    for (size_t j = 0; j < k; j++) {
      J[i * k + j] = 0.0;
    }
    for (size_t m = 0; m < nk; m++) {
      const fit_key *fk = &p->keys[col[m]];
      J[i * k + col[m]] = dR[i * nk + m] * (fk->log ? key_value(fk, u[col[m]]) : 1.0) / w;
    }
    for (size_t j = 0; j < k; j++) {
      if (p->keys[j].shift && key_in(&p->keys[j], e)) {
        J[i * k + j] = -Rdot[i] * (p->keys[j].log ? exp(u[j]) : 1.0) / w;
      }
    }
    if (!isfinite(R[i])) {
      out = 1;
      snprintf(p->last_fail, sizeof p->last_fail, "a non-finite radius at t = %.9g s", tm[i]);
    }
  }
  if (out != 0) {
    p->failed_solves++;
  }
  free(buf);
  return out;
}

static int analytic_jacobian(fit_problem *p, const double *u, double *J) {
  for (size_t e = 0; e < p->nexp; e++) {
    if (analytic_jacobian_exp(p, e, u, J + p->exp[e].off * p->nkeys) != 0) {
      return 1;
    }
  }
  return 0;
}

/* Every free key has a forward sensitivity and the method is one of src/rk, in every
 * experiment's scene: 0, or 2 + message (hb_sensitivities with no times only checks). */
static int analytic_supported(fit_problem *p, char *err, size_t errlen) {
  for (size_t e = 0; e < p->nexp; e++) {
    double u[FIT_MAX_KEYS], t = p->exp[e].scene_t_end;
    const char *keys[FIT_MAX_KEYS];
    size_t nk = 0;
    for (size_t j = 0; j < p->nkeys; j++) {
      u[j] = p->keys[j].log ? log(p->keys[j].init) : p->keys[j].init;
      if (!p->keys[j].shift && key_in(&p->keys[j], e)) {
        keys[nk++] = p->keys[j].key;
      }
    }
    hb_scene *s = eval_scene(p, e, u, &t, 1);
    if (s == NULL) {
      snprintf(err, errlen, "--jacobian analytic: %.400s", p->last_fail);
      return 2;
    }
    char msg[512];
    double R, Rdot, dR[FIT_MAX_KEYS];
    int rc = hb_sensitivities(s, keys, nk, &t, 0, &R, &Rdot, dR, NULL, msg, sizeof msg);
    hb_scene_free(s);
    if (rc == 2) {
      snprintf(err, errlen, "%.300s: --jacobian analytic: %.400s",
               p->exp[e].scene_path != NULL ? p->exp[e].scene_path : p->scene_path, msg);
      return 2;
    }
  }
  return 0;
}

static int jacobian(fit_problem *p, const double *u, double *J, double *rp, double *rm) {
  return p->jac_analytic ? analytic_jacobian(p, u, J) : fd_jacobian(p, u, J, rp, rm);
}

/* ------------------------------------------------------------------ GSL callbacks */

typedef struct gsl_ctx {
  fit_problem *p;
  double *J, *rp, *rm; /* work: n x k, n, n */
} gsl_ctx;

static int cb_f(const gsl_vector *z, void *params, gsl_vector *f) {
  gsl_ctx *c = params;
  double u[FIT_MAX_KEYS];
  z_to_u(c->p, z, u, NULL);
  double *r = f->data;
  if (f->stride != 1) {
    return GSL_EINVAL;
  }
  if (fit_residuals(c->p, u, r) != 0) {
    /* a failed trial point: a large finite residual rejects the step and shrinks the trust
     * region, where an error return would end the fit */
    for (size_t i = 0; i < f->size; i++) {
      r[i] = FIT_FAIL_RESIDUAL;
    }
  }
  return GSL_SUCCESS;
}

static int cb_df(const gsl_vector *z, void *params, gsl_matrix *Jz) {
  gsl_ctx *c = params;
  const size_t n = c->p->n_points, k = c->p->nkeys;
  double u[FIT_MAX_KEYS], dudz[FIT_MAX_KEYS];
  z_to_u(c->p, z, u, dudz);
  if (jacobian(c->p, u, c->J, c->rp, c->rm) != 0) {
    return GSL_EBADFUNC;
  }
  for (size_t i = 0; i < n; i++) {
    for (size_t j = 0; j < k; j++) {
      gsl_matrix_set(Jz, i, j, c->J[i * k + j] * dudz[j]);
    }
  }
  return GSL_SUCCESS;
}

/* ------------------------------------------------------------------ design */

/* splitmix64: the fixed-seed shift of the Halton design */
static uint64_t splitmix(uint64_t *s) {
  uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

static double radical_inverse(unsigned long i, unsigned base) {
  double f = 1.0, r = 0.0;
  if (base < 2) {
    return 0.0;
  }
  while (i > 0) {
    f /= base;
    r += f * (double)(i % base);
    i /= base;
  }
  return r;
}

/* point s >= 1 of the design in the box of u: Halton in the first primes, shifted modulo 1 by
 * a fixed random vector (Cranley-Patterson), kept off the bounds */
static void design_point(const fit_problem *p, int s, double *u) {
  static const unsigned primes[FIT_MAX_KEYS] = {2,  3,  5,  7,   11,  13,  17,  19,  23,  29, 31,
                                                37, 41, 43, 47,  53,  59,  61,  67,  71,  73, 79,
                                                83, 89, 97, 101, 103, 107, 109, 113, 127, 131};
  uint64_t seed = 20151u;
  for (size_t j = 0; j < p->nkeys; j++) {
    double shift = (double)(splitmix(&seed) >> 11) * 0x1.0p-53;
    double x = radical_inverse((unsigned long)s, primes[j]) + shift;
    x -= floor(x);
    x = 0.02 + 0.96 * x;
    u[j] = p->keys[j].a + (p->keys[j].b - p->keys[j].a) * x;
  }
}

/* ------------------------------------------------------------------ statistics */

static void statistics(fit_problem *p, const double *u, const double *r, const double *J,
                       fit_result *res) {
  const size_t n = p->n_points, k = p->nkeys;
  double chi2 = 0.0;
  for (size_t i = 0; i < n; i++) {
    chi2 += r[i] * r[i];
  }
  res->n = n;
  res->k = k;
  res->dof = (long)n - (long)k;
  for (size_t e = 0; e < p->nexp; e++) {
    double c = 0.0, q = 0.0;
    const fit_data *d = p->exp[e].data;
    for (size_t i = 0; i < d->n; i++) {
      double ri = r[p->exp[e].off + i], w = p->sigma_known ? d->sigma[i] : p->wscale;
      c += ri * ri;
      q += ri * w * ri * w;
    }
    res->exp_chi2[e] = c;
    res->exp_rss[e] = q;
  }
  double kk = (double)k, nn = (double)n;
  double s2 = 1.0;
  if (p->sigma_known) {
    res->chi2 = chi2;
    res->rss = NAN;
    res->reduced_chi2 = chi2 / (double)res->dof;
    res->sigma_est = NAN;
    res->aic = chi2 + 2.0 * kk;
    res->aicc = n > k + 1 ? res->aic + 2.0 * kk * (kk + 1.0) / (nn - kk - 1.0) : NAN;
    res->bic = chi2 + kk * log(nn);
  } else {
    double rss = chi2 * p->wscale * p->wscale;
    s2 = chi2 / (double)res->dof; /* in units of wscale^2 */
    res->rss = rss;
    res->sigma_est = sqrt(s2) * p->wscale;
    res->chi2 = chi2 / s2; /* = dof by construction */
    res->reduced_chi2 = NAN;
    double q = kk + 1.0; /* sigma is a fitted parameter too */
    double base = nn * log(rss / nn);
    res->aic = base + 2.0 * q;
    res->aicc = n > k + 2 ? res->aic + 2.0 * q * (q + 1.0) / (nn - q - 1.0) : NAN;
    res->bic = base + q * log(nn);
  }
  /* the keys that enter the covariance: inside their bounds, with a non-zero column */
  size_t idx[FIT_MAX_KEYS], m = 0;
  double dn[FIT_MAX_KEYS];
  for (size_t j = 0; j < k; j++) {
    const fit_key *key = &p->keys[j];
    double pos = (u[j] - key->a) / (key->b - key->a);
    res->at_bound[j] = pos < FIT_AT_BOUND ? -1 : pos > 1.0 - FIT_AT_BOUND ? 1 : 0;
    res->has_se[j] = 0;
    double c = 0.0;
    for (size_t i = 0; i < n; i++) {
      c += J[i * k + j] * J[i * k + j];
    }
    dn[j] = sqrt(c);
    if (res->at_bound[j] == 0 && dn[j] > 0.0) {
      idx[m++] = j;
    }
  }
  for (size_t a = 0; a < k; a++) {
    for (size_t b = 0; b < k; b++) {
      res->corr[a][b] = NAN;
    }
  }
  res->cond = NAN;
  res->identifiable = 1;
  res->ident_message[0] = '\0';
  memset(res->weakest, 0, sizeof res->weakest);
  for (size_t j = 0; j < k; j++) {
    if (res->at_bound[j] == 0 && !(dn[j] > 0.0)) {
      res->identifiable = 0;
      size_t l = strlen(res->ident_message);
      snprintf(res->ident_message + l, sizeof res->ident_message - l,
               "%s%s does not change R at any frame: it is not identifiable from these data",
               l ? "; " : "", p->keys[j].label);
    }
  }
  if (m > 0) {
    gsl_matrix *A = gsl_matrix_alloc(n, m);
    gsl_matrix *V = gsl_matrix_alloc(m, m);
    gsl_vector *S = gsl_vector_alloc(m);
    gsl_vector *w = gsl_vector_alloc(m);
    if (A != NULL && V != NULL && S != NULL && w != NULL) {
      for (size_t i = 0; i < n; i++) {
        for (size_t a = 0; a < m; a++) {
          gsl_matrix_set(A, i, a, J[i * k + idx[a]] / dn[idx[a]]);
        }
      }
      gsl_linalg_SV_decomp(A, V, S, w);
      double smax = gsl_vector_get(S, 0), smin = gsl_vector_get(S, m - 1);
      res->cond = smin > 0.0 ? smax / smin : INFINITY;
      /* covariance of u: s^2 (J^T J)^-1 = s^2 D^-1 V S^-2 V^T D^-1 */
      double C[FIT_MAX_KEYS][FIT_MAX_KEYS];
      for (size_t a = 0; a < m; a++) {
        for (size_t b = 0; b < m; b++) {
          double c = 0.0;
          for (size_t l = 0; l < m; l++) {
            double sl = gsl_vector_get(S, l);
            c += gsl_matrix_get(V, a, l) * gsl_matrix_get(V, b, l) / (sl * sl);
          }
          C[a][b] = s2 * c / (dn[idx[a]] * dn[idx[b]]);
        }
      }
      for (size_t a = 0; a < m; a++) {
        size_t j = idx[a];
        res->has_se[j] = smin > 0.0;
        res->se_u[j] = sqrt(C[a][a]);
        for (size_t b = 0; b < m; b++) {
          res->corr[j][idx[b]] = C[a][b] / sqrt(C[a][a] * C[b][b]);
        }
      }
      /* the weakest direction, in u (ln theta for log keys), largest component 1 */
      double big = 0.0;
      for (size_t a = 0; a < m; a++) {
        double v = gsl_matrix_get(V, a, m - 1) / dn[idx[a]];
        res->weakest[idx[a]] = v;
        big = fabs(v) > fabs(big) ? v : big;
      }
      for (size_t a = 0; a < m; a++) {
        res->weakest[idx[a]] /= big;
      }
      if (m > 1 && !(res->cond <= FIT_COND_LIMIT)) {
        res->identifiable = 0;
        size_t l = strlen(res->ident_message);
        l += (size_t)snprintf(res->ident_message + l, sizeof res->ident_message - l,
                              "%snot identifiable: the data do not fix the combination",
                              l ? "; " : "");
        for (size_t a = 0; a < m && l < sizeof res->ident_message; a++) {
          const fit_key *key = &p->keys[idx[a]];
          double v = res->weakest[idx[a]];
          if (fabs(v) < 1e-3) {
            continue;
          }
          l += (size_t)snprintf(res->ident_message + l, sizeof res->ident_message - l,
                                " %s %.3g %s%s%s", v < 0 ? "-" : "+", fabs(v),
                                key->log ? "ln(" : "", key->label, key->log ? ")" : "");
        }
        if (l < sizeof res->ident_message) {
          snprintf(res->ident_message + l, sizeof res->ident_message - l,
                   " (condition number %.3g of the scaled Jacobian): the error bars along it are "
                   "not meaningful; fix one of these keys or add data",
                   res->cond);
        }
      }
    }
    gsl_matrix_free(A);
    gsl_matrix_free(V);
    gsl_vector_free(S);
    gsl_vector_free(w);
  }
  for (size_t j = 0; j < k; j++) {
    const fit_key *key = &p->keys[j];
    res->u[j] = u[j];
    res->value[j] = key_value(key, u[j]);
    if (!res->has_se[j]) {
      res->stderr_[j] = res->ci_lo[j] = res->ci_hi[j] = NAN;
      continue;
    }
    double se = res->se_u[j];
    if (key->log) {
      /* ln theta is the fitted coordinate: the interval is symmetric in it */
      res->stderr_[j] = res->value[j] * se;
      res->ci_lo[j] = res->value[j] * exp(-1.96 * se);
      res->ci_hi[j] = res->value[j] * exp(1.96 * se);
    } else {
      res->stderr_[j] = se;
      res->ci_lo[j] = u[j] - 1.96 * se;
      res->ci_hi[j] = u[j] + 1.96 * se;
    }
  }
}

/* ------------------------------------------------------------------ driver */

typedef struct start_out {
  int ok, iterations;
  double chi2;
  double u[FIT_MAX_KEYS];
  int gsl_status;
  int at_limit; /* the final stage stopped at its iteration limit (p->accept_iteration_limit) */
  char message[400];
} start_out;

static void one_start(fit_problem *p, gsl_ctx *c, const double *u0, start_out *o) {
  const size_t n = p->n_points, k = p->nkeys;
  memset(o, 0, sizeof *o);
  gsl_vector *z = gsl_vector_alloc(k);
  double *r0 = malloc(n * sizeof *r0);
  if (z == NULL || r0 == NULL) {
    snprintf(o->message, sizeof o->message, "out of memory");
    gsl_vector_free(z);
    free(r0);
    return;
  }
  if (fit_residuals(p, u0, r0) != 0) {
    snprintf(o->message, sizeof o->message, "the start point cannot be solved: %.280s",
             p->last_fail);
    gsl_vector_free(z);
    free(r0);
    return;
  }
  free(r0);
  for (size_t j = 0; j < k; j++) {
    gsl_vector_set(z, j, u_to_z(&p->keys[j], u0[j]));
  }
  gsl_multifit_nlinear_parameters par = gsl_multifit_nlinear_default_parameters();
  par.trs = gsl_multifit_nlinear_trs_lm;
  par.scale = gsl_multifit_nlinear_scale_more;
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = cb_f;
  fdf.df = cb_df;
  fdf.fvv = NULL;
  fdf.n = n;
  fdf.p = k;
  fdf.params = c;
  gsl_multifit_nlinear_workspace *w =
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &par, n, k);
  if (w == NULL) {
    snprintf(o->message, sizeof o->message, "out of memory");
    gsl_vector_free(z);
    return;
  }
  int info = 0, st = GSL_SUCCESS;
  /* continuation in the timing uncertainty: the frames where R changes fast (the collapses)
   * enter first with a small weight, so that the first stages see the smooth landscape of the
   * slow phases and the last (sigma_t = 0, the plain residual) starts in the right basin */
  for (size_t stage = 0; stage < p->n_stages + 1 && st == GSL_SUCCESS; stage++) {
    p->sigma_t = stage < p->n_stages ? p->stages[stage] : 0.0;
    if (stage > 0) {
      gsl_vector_memcpy(z, gsl_multifit_nlinear_position(w));
    }
    st = gsl_multifit_nlinear_init(z, &fdf, w);
    if (st == GSL_SUCCESS) {
      st = gsl_multifit_nlinear_driver(200, 1e-10, 1e-12, 1e-14, NULL, NULL, &info, w);
      if (stage < p->n_stages && (st == GSL_ENOPROG || st == GSL_EMAXITER)) {
        st = GSL_SUCCESS; /* a stage only prepares the next start */
      }
    }
    o->iterations += (int)gsl_multifit_nlinear_niter(w);
  }
  p->sigma_t = 0.0;
  o->gsl_status = st;
  gsl_vector *f = gsl_multifit_nlinear_residual(w);
  double chi2 = 0.0;
  gsl_blas_ddot(f, f, &chi2);
  o->chi2 = chi2;
  z_to_u(p, gsl_multifit_nlinear_position(w), o->u, NULL);
  /* a stop for lack of progress is the optimum to the solves' resolution when the last point
   * is a solved one (the driver returns the best accepted point) */
  o->ok = (st == GSL_SUCCESS || st == GSL_ENOPROG) &&
          chi2 < 0.5 * FIT_FAIL_RESIDUAL * FIT_FAIL_RESIDUAL * (double)n;
  if (st == GSL_EBADFUNC) {
    snprintf(o->message, sizeof o->message, "the Jacobian could not be formed: %.280s",
             p->last_fail);
  } else if (st == GSL_EMAXITER && p->accept_iteration_limit &&
             chi2 < 0.5 * FIT_FAIL_RESIDUAL * FIT_FAIL_RESIDUAL * (double)n) {
    /* a flat valley that the trust region creeps along: the last point is solved and its chi2
     * bounds the minimum from above, which is what a comparison of models needs */
    o->ok = 1;
    o->at_limit = 1;
  } else if (st == GSL_EMAXITER) {
    snprintf(o->message, sizeof o->message, "no convergence in 200 iterations");
    o->ok = 0;
  } else if (!o->ok) {
    snprintf(o->message, sizeof o->message, "%s", gsl_strerror(st));
  }
  gsl_multifit_nlinear_free(w);
  gsl_vector_free(z);
}

int fit_run(fit_problem *p, int starts, fit_jacobian_kind jac, fit_result *res, char *err,
            size_t errlen) {
  memset(res, 0, sizeof *res);
  p->jac_analytic = jac != FIT_JAC_FD;
  if (p->jac_analytic && analytic_supported(p, err, errlen) != 0) {
    if (jac == FIT_JAC_ANALYTIC) {
      return 2;
    }
    p->jac_analytic = 0;
    err[0] = '\0';
  }
  const size_t n = p->n_points, k = p->nkeys;
  double t0 = now_s();
  gsl_ctx c = {p, malloc(n * k * sizeof(double)), malloc(n * sizeof(double)),
               malloc(n * sizeof(double))};
  double *r = malloc(n * sizeof *r);
  if (c.J == NULL || c.rp == NULL || c.rm == NULL || r == NULL) {
    free(c.J);
    free(c.rp);
    free(c.rm);
    free(r);
    snprintf(err, errlen, "out of memory");
    return 2;
  }
  start_out best;
  memset(&best, 0, sizeof best);
  best.chi2 = INFINITY;
  char first_fail[320] = "";
  for (int s = 0; s < starts; s++) {
    double u0[FIT_MAX_KEYS];
    if (s == 0) {
      for (size_t j = 0; j < k; j++) {
        u0[j] = p->keys[j].log ? log(p->keys[j].init) : p->keys[j].init;
      }
    } else {
      design_point(p, s, u0);
    }
    start_out o;
    one_start(p, &c, u0, &o);
    res->iterations_total += o.iterations;
    if (!o.ok) {
      res->starts_failed++;
      if (first_fail[0] == '\0') {
        snprintf(first_fail, sizeof first_fail, "start %d: %.290s", s, o.message);
      }
      continue;
    }
    if (o.chi2 < best.chi2) {
      best = o;
      res->best_start = s;
    }
  }
  res->starts = starts;
  int rc = 0;
  if (!isfinite(best.chi2)) {
    snprintf(res->status, sizeof res->status, "all_starts_failed");
    snprintf(res->message, sizeof res->message, "no start converged; %s", first_fail);
    res->n = n;
    res->k = k;
  } else {
    res->iterations = best.iterations;
    snprintf(res->status, sizeof res->status, "ok");
    if (best.at_limit) {
      snprintf(res->message, sizeof res->message,
               "the best start stopped at the iteration limit of its final stage (200), still "
               "creeping along a flat valley: its chi2 is an upper bound of the minimum");
    }
    /* the statistics at the optimum, from a Jacobian in u formed there */
    if (fit_residuals(p, best.u, r) != 0 || jacobian(p, best.u, c.J, c.rp, c.rm) != 0) {
      snprintf(res->status, sizeof res->status, "no_convergence");
      snprintf(res->message, sizeof res->message,
               "the optimum could not be re-solved for its Jacobian: %s", p->last_fail);
    } else {
      statistics(p, best.u, r, c.J, res);
    }
  }
  free(c.J);
  free(c.rp);
  free(c.rm);
  free(r);
  res->wall_s = now_s() - t0;
  return rc;
}

static void estimate_num(FILE *fp, double x) {
  if (isfinite(x)) {
    fprintf(fp, "%.17g", x);
  } else {
    fputs("null", fp);
  }
}

void fit_write_estimate_json(FILE *fp, const fit_key *k, const fit_result *r, size_t j) {
  fputs("{\"value\": ", fp);
  estimate_num(fp, r->value[j]);
  fputs(", \"stderr\": ", fp);
  estimate_num(fp, r->stderr_[j]); /* NAN (null) without a standard error */
  fputs(", \"ci95\": ", fp);
  if (r->has_se[j]) {
    fputc('[', fp);
    estimate_num(fp, r->ci_lo[j]);
    fputs(", ", fp);
    estimate_num(fp, r->ci_hi[j]);
    fputc(']', fp);
  } else {
    fputs("null", fp);
  }
  fputs(", \"unit\": ", fp);
  hb_json_write_string(fp, k->unit);
  fprintf(fp, ", \"scale\": \"%s\", \"init\": ", k->log ? "log" : "linear");
  estimate_num(fp, k->init);
  fputs(", \"bounds\": [", fp);
  estimate_num(fp, k->lo);
  fputs(", ", fp);
  estimate_num(fp, k->hi);
  fprintf(fp, "], \"at_bound\": %s}",
          r->at_bound[j] < 0   ? "\"lower\""
          : r->at_bound[j] > 0 ? "\"upper\""
                               : "null");
}
