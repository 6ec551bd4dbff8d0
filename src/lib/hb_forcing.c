/*
 * hb_forcing.c — far-field pressure p_inf(t) and its derivative (the forcing
 * types of docs/scene-format.md).  Gaudron et al. (2015): step = §4.1 (Rayleigh collapse),
 * harmonic = §4.3 / (3.1).  dp_inf/dt is analytic for every closed form; the
 * table uses a C1 GSL interpolant so that it exists there too.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_interp.h>

#include "hb_file.h"
#include "hb_internal.h"

#define HB_TABLE_MAX_BYTES ((size_t)256 << 20) /* 256 MiB: millions of rows */

int hb_forcing_init(hb_forcing *f, const hb_config *cfg, int interp_kind) {
  f->cfg = cfg;
  f->interp = NULL;
  f->acc = NULL;
  f->fn = NULL;
  f->fn_ctx = NULL;
  f->flat_lo = f->flat_hi = 0;
  if (cfg->forcing != HB_FORCING_TABLE) {
    return 0;
  }
  const gsl_interp_type *T = interp_kind == 1   ? gsl_interp_akima
                             : interp_kind == 2 ? gsl_interp_cspline
                                                : gsl_interp_steffen;
  f->interp = gsl_interp_alloc(T, cfg->table_length);
  f->acc = gsl_interp_accel_alloc();
  if (f->interp == NULL || f->acc == NULL ||
      gsl_interp_init(f->interp, cfg->table_t, cfg->table_p, cfg->table_length) != 0) {
    hb_forcing_free(f);
    return HB_E_NOMEM;
  }
  return 0;
}

void hb_forcing_free(hb_forcing *f) {
  if (f->interp != NULL) {
    gsl_interp_free(f->interp);
  }
  if (f->acc != NULL) {
    gsl_interp_accel_free(f->acc);
  }
  f->interp = NULL;
  f->acc = NULL;
}

void hb_forcing_eval(hb_forcing *f, double t, double *p, double *dpdt) {
  if (f->fn != NULL) {
    f->fn(t, p, dpdt, f->fn_ctx);
    return;
  }
  const hb_config *c = f->cfg;
  const double p0 = c->ambient_pressure, A = c->amplitude;
  switch (c->forcing) {
  case HB_FORCING_CONSTANT:
    *p = p0;
    *dpdt = 0.0;
    return;
  case HB_FORCING_STEP:
    /* §4.1: p0 + A from t = 0+; the delta in dp/dt at t = 0 is not integrated */
    *p = p0 + A;
    *dpdt = 0.0;
    return;
  case HB_FORCING_HARMONIC: {
    /* p0 - sign A sin(2 pi f t + phi), cf. (3.1) */
    double w = 2.0 * M_PI * c->frequency, arg = w * t + c->phase;
    *p = p0 - c->sign * A * sin(arg);
    *dpdt = -c->sign * A * w * cos(arg);
    return;
  }
  case HB_FORCING_GAUSSIAN: {
    double x = (t - c->delay) / c->width, g = exp(-x * x);
    *p = p0 + A * g;
    *dpdt = A * g * (-2.0 * x / c->width);
    return;
  }
  case HB_FORCING_HISTOTRIPSY: {
    /* p0 - A ((1 + cos(2 pi f (t - t0)))/2)^n for |t - t0| <= 1/(2f) */
    double u = t - c->delay, w = 2.0 * M_PI * c->frequency;
    if (fabs(u) > 0.5 / c->frequency) {
      *p = p0;
      *dpdt = 0.0;
      return;
    }
    double b = 0.5 * (1.0 + cos(w * u)), n = c->power;
    *p = p0 - A * pow(b, n);
    /* d/dt b^n = n b^(n-1) (-w sin(w u)/2); n >= 1 keeps it finite at b = 0 */
    *dpdt = (b > 0.0 || n == 1.0) ? A * n * pow(b, n - 1.0) * 0.5 * w * sin(w * u) : 0.0;
    return;
  }
  case HB_FORCING_TABLE: {
    double tt = fmin(fmax(t, c->table_t[0]), c->table_t[c->table_length - 1]);
    *p = gsl_interp_eval(f->interp, c->table_t, c->table_p, tt, f->acc);
    *dpdt = gsl_interp_eval_deriv(f->interp, c->table_t, c->table_p, tt, f->acc);
    return;
  }
  }
  *p = p0;
  *dpdt = 0.0;
}

/* Fractions of the forcing's time scale that bound a step (docs/robustness.md).  A Gaussian
 * exp(-((t - t0)/w)^2) is resolved by steps of w/4 within |t - t0| <= 6 w (beyond, it is
 * below 3e-16 of its amplitude); the histotripsy pulse, whose core is a Gaussian of width
 * w_n = 1/(pi f sqrt(n)), by w_n/4 within its support |t - t0| <= 1/(2f); a harmonic drive
 * by 1/8 of its period; a table, where it varies, by its rows: no step crosses a row, so
 * every interval between two rows holds a step, and no step straddles a jump of the C1
 * interpolant's second derivative (which costs the steppers their order). */
#define HB_GAUSSIAN_WINDOW 6.0
#define HB_PULSE_STEP_FRACTION 0.25
#define HB_HARMONIC_STEP_FRACTION 0.125

/* a step from t may go at most `cap` into the window [a, b], and `cap` within it.  With
 * `edge` (a pulse of compact support, p = p0 exactly before a), a step from before a ends at a:
 * a step across a may have every stage before a (the implicit midpoint rule of rk2imp and its
 * two half steps, from a long step at rest), so that its error estimate is exactly 0 and it ends
 * at rest inside the pulse.  Within rounding of a the step is in the window already (else the
 * step to a would be empty).  The Gaussian's window edge is no feature (3e-16 of A). */
static double window_step_end(double t, double a, double b, double cap, int edge) {
  if (t >= b) {
    return INFINITY;
  }
  if (edge && a - t > 1e-9 * (b - a)) {
    return a;
  }
  return fmax(t, a) + cap;
}

/* Table interval [t_j, t_j+1] is flat: rows j-1 .. j+2 have one p.  Then the Steffen and
 * Akima interpolants are constant on it (their slopes at t_j and t_j+1 are 0); a natural
 * cubic spline is nearly so, with a wiggle that decays by 0.27 per row from the nearest
 * change, which the error control resolves: it is no feature narrower than a row. */
static int table_flat(const double *p, size_t n, size_t j) {
  size_t lo = j > 0 ? j - 1 : 0, hi = j + 2 < n ? j + 2 : n - 1;
  for (size_t k = lo; k < hi; k++) {
    if (p[k + 1] != p[k]) {
      return 0;
    }
  }
  return 1;
}

static double table_step_end(hb_forcing *f, double t) {
  const double *tt = f->cfg->table_t, *p = f->cfg->table_p;
  size_t n = f->cfg->table_length;
  if (n < 2 || t >= tt[n - 1]) {
    return INFINITY;
  }
  if (tt[0] - t > 1e-9 * (tt[1] - tt[0])) {
    return tt[0]; /* before the first row */
  }
  size_t i = gsl_interp_bsearch(tt, t, 0, n - 1); /* tt[i] <= t < tt[i+1] */
  if (tt[i + 1] - t <= 1e-9 * (tt[i + 1] - tt[i])) {
    if (i + 2 >= n) {
      return INFINITY; /* on the last row, within rounding */
    }
    i++; /* on row i+1, within rounding: the next interval */
  }
  if (!(i >= f->flat_lo && i < f->flat_hi) && table_flat(p, n, i)) {
    size_t k = i + 1;
    while (k + 1 < n && table_flat(p, n, k)) {
      k++;
    }
    f->flat_lo = i;
    f->flat_hi = k;
  }
  if (i >= f->flat_lo && i < f->flat_hi) {
    return f->flat_hi + 1 < n ? tt[f->flat_hi] : INFINITY; /* to the end of the flat rows */
  }
  return tt[i + 1];
}

double hb_forcing_step_end(hb_forcing *f, double t) {
  const hb_config *c = f->cfg;
  if (f->fn != NULL) {
    return INFINITY; /* the host's hb_solver_advance calls set the steps' ends */
  }
  switch (c->forcing) {
  case HB_FORCING_HARMONIC:
    return t + HB_HARMONIC_STEP_FRACTION / c->frequency;
  case HB_FORCING_GAUSSIAN: {
    double w = c->width;
    return window_step_end(t, c->delay - HB_GAUSSIAN_WINDOW * w, c->delay + HB_GAUSSIAN_WINDOW * w,
                           HB_PULSE_STEP_FRACTION * w, 0);
  }
  case HB_FORCING_HISTOTRIPSY: {
    double half = 0.5 / c->frequency, wn = 1.0 / (M_PI * c->frequency * sqrt(c->power));
    return window_step_end(t, c->delay - half, c->delay + half, HB_PULSE_STEP_FRACTION * wn, 1);
  }
  case HB_FORCING_TABLE:
    return table_step_end(f, t);
  case HB_FORCING_CONSTANT:
  case HB_FORCING_STEP:
    break;
  }
  return INFINITY;
}

void hb_scene_forcing(const hb_scene *scene, double t, double *p, double *dpdt) {
  hb_forcing f;
  if (hb_forcing_init(&f, &scene->cfg, scene->tab_interp) != 0) {
    *p = NAN;
    *dpdt = NAN;
    return;
  }
  hb_forcing_eval(&f, t, p, dpdt);
  hb_forcing_free(&f);
}

/* Two columns "t,p" (s, Pa); '#' comments and one header line are allowed. */
int hb_table_read_csv(const char *path, size_t min_rows, double **tout, double **pout, size_t *n,
                      char *err, size_t errlen) {
  *tout = *pout = NULL;
  *n = 0;
  int refused = 0;
  FILE *fp = hb_file_open_capped(path, HB_TABLE_MAX_BYTES, "waveform table", &refused, err, errlen);
  if (fp == NULL) {
    int e = errno;
    if (!refused) {
      snprintf(err, errlen, "cannot open waveform %s: %s", path, strerror(e));
    }
    return -1;
  }
  size_t cap = 256, rows = 0;
  double *t = malloc(cap * sizeof *t), *p = malloc(cap * sizeof *p);
  char line[512];
  long lineno = 0;
  int header_seen = 0, rc = -1;
  if (t == NULL || p == NULL) {
    snprintf(err, errlen, "out of memory reading %s", path);
    goto done;
  }
  while (fgets(line, sizeof line, fp) != NULL) {
    lineno++;
    if (strchr(line, '\n') == NULL && !feof(fp)) {
      snprintf(err, errlen, "%s:%ld: line too long", path, lineno);
      goto done;
    }
    char *q = line;
    while (*q == ' ' || *q == '\t') {
      q++;
    }
    if (*q == '#' || *q == '\n' || *q == '\r' || *q == '\0') {
      continue;
    }
    char *end1, *end2;
    errno = 0;
    double a = strtod(q, &end1);
    if (end1 == q) {
      if (rows == 0 && !header_seen) {
        header_seen = 1; /* a header such as "t_s,p_Pa" */
        continue;
      }
      snprintf(err, errlen, "%s:%ld: expected two numbers t,p", path, lineno);
      goto done;
    }
    while (*end1 == ' ' || *end1 == '\t') {
      end1++;
    }
    if (*end1 != ',') {
      snprintf(err, errlen, "%s:%ld: expected a comma after the time", path, lineno);
      goto done;
    }
    double b = strtod(end1 + 1, &end2);
    if (end2 == end1 + 1) {
      snprintf(err, errlen, "%s:%ld: expected a pressure after the comma", path, lineno);
      goto done;
    }
    while (*end2 == ' ' || *end2 == '\t' || *end2 == '\r' || *end2 == '\n') {
      end2++;
    }
    if (*end2 != '\0') {
      snprintf(err, errlen, "%s:%ld: unexpected text after the second column", path, lineno);
      goto done;
    }
    if (!isfinite(a) || !isfinite(b)) {
      snprintf(err, errlen, "%s:%ld: non-finite value", path, lineno);
      goto done;
    }
    if (rows > 0 && !(a > t[rows - 1])) {
      snprintf(err, errlen, "%s:%ld: times must increase strictly (%g after %g)", path, lineno, a,
               t[rows - 1]);
      goto done;
    }
    if (rows == cap) {
      if (cap > (size_t)1 << 26) {
        snprintf(err, errlen, "%s: more than %zu rows", path, cap);
        goto done;
      }
      cap *= 2;
      double *t2 = realloc(t, cap * sizeof *t);
      if (t2 == NULL) {
        snprintf(err, errlen, "out of memory reading %s", path);
        goto done;
      }
      t = t2;
      double *p2 = realloc(p, cap * sizeof *p);
      if (p2 == NULL) {
        snprintf(err, errlen, "out of memory reading %s", path);
        goto done;
      }
      p = p2;
    }
    t[rows] = a;
    p[rows] = b;
    rows++;
  }
  if (rows < min_rows) {
    snprintf(err, errlen, "%s: %zu rows, the interpolant needs at least %zu", path, rows, min_rows);
    goto done;
  }
  rc = 0;
done:
  fclose(fp);
  if (rc != 0) {
    free(t);
    free(p);
    return rc;
  }
  *tout = t;
  *pout = p;
  *n = rows;
  return 0;
}
