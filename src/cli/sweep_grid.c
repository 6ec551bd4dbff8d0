/* hb_sweep.c — sweep grid, measures and CSV rows (hb_sweep.h).  Uses only the public API. */
#include "sweep_grid.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hb_events.h"

#define SWEEP_MAX_POINTS 100000000u

static void set_err(char *err, size_t errlen, const char *fmt, ...) {
  if (err == NULL || errlen == 0) {
    return;
  }
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err, errlen, fmt, ap);
  va_end(ap);
}

static char *dup_str(const char *s) {
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (d != NULL) {
    memcpy(d, s, n);
  }
  return d;
}

static const struct {
  const char *name;
  hb_measure_kind kind;
  const char *column;
  const char *unit;
} MEASURES[] = {
    {"amplitude", HB_M_AMPLITUDE, "amplitude", ""},
    {"R_max", HB_M_R_MAX, "R_max_over_R0", ""},
    {"R_min", HB_M_R_MIN, "R_min_over_R0", ""},
    {"Rdot_max_abs", HB_M_RDOT_MAX_ABS, "Rdot_max_abs_m_per_s", "m/s"},
    {"collapse_time", HB_M_COLLAPSE_TIME, "collapse_time_s", "s"},
    {"R_min_first", HB_M_R_MIN_FIRST, "R_min_first_m", "m"},
    {"t_min_first", HB_M_T_MIN_FIRST, "t_min_first_s", "s"},
    {"R_final", HB_M_R_FINAL, "R_final_m", "m"},
    {"t_final", HB_M_T_FINAL, "t_final_s", "s"},
    {"mach_max", HB_M_MACH_MAX, "mach_max", ""},
    {"steps", HB_M_STEPS, "steps", ""},
    {"rejected_steps", HB_M_REJECTED_STEPS, "rejected_steps", ""},
    {"rhs_evals", HB_M_RHS_EVALS, "rhs_evals", ""},
    {"n_minima", HB_M_N_MINIMA, "n_minima", ""},
    {"n_maxima", HB_M_N_MAXIMA, "n_maxima", ""},
    {"f_peak", HB_M_F_PEAK, "f_peak_Hz", "Hz"},
    {"f_natural", HB_M_F_NATURAL, "f_natural_Hz", "Hz"},
    {"omega2_natural", HB_M_OMEGA2_NATURAL, "omega2_natural_rad2_per_s2", "rad^2/s^2"},
    {"T_max", HB_M_T_MAX, "T_max_K", "K"},
    {"gas_mass_drift", HB_M_GAS_MASS_DRIFT, "gas_mass_drift", ""},
};
#define N_MEASURES (sizeof MEASURES / sizeof MEASURES[0])

const char *hb_measure_column(hb_measure_kind m) {
  for (size_t i = 0; i < N_MEASURES; i++) {
    if (MEASURES[i].kind == m) {
      return MEASURES[i].column;
    }
  }
  return "?";
}

const char *hb_measure_unit(hb_measure_kind m) {
  for (size_t i = 0; i < N_MEASURES; i++) {
    if (MEASURES[i].kind == m) {
      return MEASURES[i].unit;
    }
  }
  return "";
}

void sweep_init(sweep_grid *sw) {
  memset(sw, 0, sizeof *sw);
}

void sweep_free(sweep_grid *sw) {
  for (size_t i = 0; i < sw->nset; i++) {
    free(sw->sets[i]);
  }
  for (size_t a = 0; a < sw->naxes; a++) {
    for (size_t i = 0; i < sw->axes[a].n; i++) {
      free(sw->axes[a].text[i]);
    }
    free(sw->axes[a].text);
  }
  hb_scene_free(sw->base);
  memset(sw, 0, sizeof *sw);
}

int sweep_add_set(sweep_grid *sw, const char *assignment, char *err, size_t errlen) {
  if (sw->nset == SWEEP_MAX_SETS) {
    set_err(err, errlen, "at most %d --set options", SWEEP_MAX_SETS);
    return HB_E_ARG;
  }
  sw->sets[sw->nset] = dup_str(assignment);
  if (sw->sets[sw->nset] == NULL) {
    return HB_E_NOMEM;
  }
  sw->nset++;
  return HB_OK;
}

static int parse_double(const char *s, double *out) {
  char *end;
  double v = strtod(s, &end);
  if (end == s || *end != '\0' || !isfinite(v)) {
    return -1;
  }
  *out = v;
  return 0;
}

/* A CSV field needs no quoting if it has no comma, quote, space or control character. */
static int plain_field(const char *s) {
  for (const char *p = s; *p; p++) {
    if (*p == ',' || *p == '"' || isspace((unsigned char)*p) || iscntrl((unsigned char)*p)) {
      return 0;
    }
  }
  return s[0] != '\0';
}

int sweep_add_axis(sweep_grid *sw, const char *spec, char *err, size_t errlen) {
  if (sw->naxes == SWEEP_MAX_AXES) {
    set_err(err, errlen, "at most %d --vary options", SWEEP_MAX_AXES);
    return HB_E_ARG;
  }
  const char *eq = strchr(spec, '=');
  if (eq == NULL || eq == spec || (size_t)(eq - spec) >= sizeof sw->axes[0].key) {
    set_err(err, errlen, "--vary %s: expected KEY=START:STOP:N[:log|:lin] or KEY=v1,v2,...", spec);
    return HB_E_ARG;
  }
  sweep_axis *ax = &sw->axes[sw->naxes];
  memset(ax, 0, sizeof *ax);
  memcpy(ax->key, spec, (size_t)(eq - spec));
  ax->key[eq - spec] = '\0';
  for (size_t a = 0; a < sw->naxes; a++) {
    if (strcmp(sw->axes[a].key, ax->key) == 0) {
      set_err(err, errlen, "--vary %s: key varied twice", ax->key);
      return HB_E_ARG;
    }
  }
  char *body = dup_str(eq + 1);
  if (body == NULL) {
    return HB_E_NOMEM;
  }
  int rc = HB_OK;
  if (strchr(body, ':') != NULL) {
    /* START:STOP:N[:log|:lin] */
    char *f[5] = {0};
    size_t nf = 0;
    for (char *tok = body; tok != NULL && nf < 5;) {
      f[nf++] = tok;
      char *c = strchr(tok, ':');
      if (c != NULL) {
        *c = '\0';
        tok = c + 1;
      } else {
        tok = NULL;
      }
    }
    double a = 0, b = 0;
    char *end;
    long n = (nf >= 3) ? strtol(f[2], &end, 10) : 0;
    ax->scale = SWEEP_LIN;
    if (nf == 4 && strcmp(f[3], "log") == 0) {
      ax->scale = SWEEP_LOG;
    } else if (nf == 4 && strcmp(f[3], "lin") != 0) {
      nf = 0;
    }
    if ((nf != 3 && nf != 4) || parse_double(f[0], &a) != 0 || parse_double(f[1], &b) != 0 ||
        *end != '\0' || n < 1 || n > 10000000L) {
      set_err(err, errlen, "--vary %s: expected KEY=START:STOP:N[:log|:lin] with N >= 1", spec);
      rc = HB_E_ARG;
    } else if (ax->scale == SWEEP_LOG && (a <= 0 || b <= 0)) {
      set_err(err, errlen, "--vary %s: a log grid needs START > 0 and STOP > 0", spec);
      rc = HB_E_ARG;
    } else {
      ax->n = (size_t)n;
      ax->text = calloc(ax->n, sizeof *ax->text);
      if (ax->text == NULL) {
        rc = HB_E_NOMEM;
      }
      for (size_t i = 0; rc == HB_OK && i < ax->n; i++) {
        double v;
        if (i == 0) {
          v = a;
        } else if (i + 1 == ax->n) {
          v = b; /* the end points exactly as written */
        } else if (ax->scale == SWEEP_LOG) {
          double la = log10(a), lb = log10(b);
          v = pow(10.0, la + (lb - la) * (double)i / (double)(ax->n - 1));
        } else {
          v = a + (b - a) * (double)i / (double)(ax->n - 1);
        }
        char buf[64];
        snprintf(buf, sizeof buf, "%.17g", v);
        ax->text[i] = dup_str(buf);
        if (ax->text[i] == NULL) {
          rc = HB_E_NOMEM;
        }
      }
    }
  } else {
    /* v1,v2,...: numbers or bare words, used as written */
    ax->scale = SWEEP_LIST;
    size_t n = 1;
    for (const char *p = body; *p; p++) {
      n += *p == ',';
    }
    ax->text = calloc(n, sizeof *ax->text);
    if (ax->text == NULL) {
      rc = HB_E_NOMEM;
    }
    char *tok = body;
    for (size_t i = 0; rc == HB_OK && i < n; i++) {
      char *c = strchr(tok, ',');
      if (c != NULL) {
        *c = '\0';
      }
      if (!plain_field(tok)) {
        set_err(err, errlen, "--vary %s: empty value or one with a space, comma or quote", spec);
        rc = HB_E_ARG;
        break;
      }
      ax->text[i] = dup_str(tok);
      if (ax->text[i] == NULL) {
        rc = HB_E_NOMEM;
        break;
      }
      ax->n = i + 1;
      tok = c != NULL ? c + 1 : tok;
    }
  }
  free(body);
  sw->naxes++; /* so that sweep_free releases what was allocated */
  if (rc != HB_OK) {
    return rc;
  }
  return HB_OK;
}

int sweep_add_measure(sweep_grid *sw, const char *name, char *err, size_t errlen) {
  if (sw->nmeasures == SWEEP_MAX_MEASURES) {
    set_err(err, errlen, "at most %d --measure options", SWEEP_MAX_MEASURES);
    return HB_E_ARG;
  }
  for (size_t i = 0; i < N_MEASURES; i++) {
    if (strcmp(name, MEASURES[i].name) == 0) {
      for (size_t j = 0; j < sw->nmeasures; j++) {
        if (sw->measures[j] == MEASURES[i].kind) {
          set_err(err, errlen, "--measure %s given twice", name);
          return HB_E_ARG;
        }
      }
      sw->measures[sw->nmeasures++] = MEASURES[i].kind;
      if (MEASURES[i].kind == HB_M_AMPLITUDE) {
        sw->record |= HB_RECORD_EVENTS;
      }
      if (MEASURES[i].kind >= HB_M_F_PEAK && MEASURES[i].kind <= HB_M_OMEGA2_NATURAL) {
        sw->analyze = 1;
      } else {
        sw->solve = 1;
      }
      return HB_OK;
    }
  }
  char list[512] = "";
  for (size_t i = 0; i < N_MEASURES; i++) {
    strncat(list, MEASURES[i].name, sizeof list - strlen(list) - 2);
    strncat(list, i + 1 < N_MEASURES ? " " : "", sizeof list - strlen(list) - 1);
  }
  set_err(err, errlen, "--measure %s: unknown measure (one of: %s)", name, list);
  return HB_E_ARG;
}

/* A scene with the base overrides applied. */
static int base_scene(const sweep_grid *sw, hb_scene **out, char *err, size_t errlen) {
  int rc = hb_scene_load(sw->scene_path, out, err, errlen);
  for (size_t i = 0; rc == HB_OK && i < sw->nset; i++) {
    rc = hb_scene_set(*out, sw->sets[i], err, errlen);
  }
  if (rc != HB_OK && *out != NULL) {
    hb_scene_free(*out);
    *out = NULL;
  }
  return rc;
}

int sweep_finish(sweep_grid *sw, char *err, size_t errlen) {
  if (sw->scene_path[0] == '\0') {
    set_err(err, errlen, "no scene file");
    return HB_E_ARG;
  }
  if (sw->naxes == 0) {
    set_err(err, errlen, "give at least one --vary KEY=...");
    return HB_E_ARG;
  }
  if (sw->nmeasures == 0) {
    set_err(err, errlen, "give at least one --measure");
    return HB_E_ARG;
  }
  size_t n = 1;
  for (size_t a = 0; a < sw->naxes; a++) {
    if (sw->axes[a].n == 0 || n > SWEEP_MAX_POINTS / sw->axes[a].n) {
      set_err(err, errlen, "the grid has more than %u points", SWEEP_MAX_POINTS);
      return HB_E_ARG;
    }
    n *= sw->axes[a].n;
  }
  sw->npoints = n;
  hb_scene *scene = NULL;
  int rc = base_scene(sw, &scene, err, errlen);
  if (rc != HB_OK) {
    return rc;
  }
  snprintf(sw->scene_sha256, sizeof sw->scene_sha256, "%s", hb_scene_sha256(scene));
  hb_scene_free(sw->base);
  sw->base = NULL;
  rc = hb_scene_clone(scene, &sw->base, err, errlen);
  if (rc != HB_OK) {
    hb_scene_free(scene);
    return rc;
  }
  /* every varied key must be settable on the base scene (catches a misspelt key up front; a
   * value out of range is reported per point instead) */
  int model_varies = 0;
  for (size_t a = 0; a < sw->naxes; a++) {
    model_varies |= strcmp(sw->axes[a].key, "medium.model") == 0;
  }
  for (size_t a = 0; rc == HB_OK && a < sw->naxes; a++) {
    char buf[512];
    char e2[512];
    snprintf(buf, sizeof buf, "%s=%s", sw->axes[a].key, sw->axes[a].text[0]);
    /* a parameter the model lacks is a misspelling too, unless the model itself varies */
    if (hb_scene_set(scene, buf, e2, sizeof e2) != HB_OK &&
        (strstr(e2, "unknown key") != NULL ||
         (!model_varies && strstr(e2, "has no parameter") != NULL))) {
      set_err(err, errlen, "--vary %s: %s", sw->axes[a].key, e2);
      rc = HB_E_ARG;
    }
  }
  hb_scene_free(scene);
  return rc;
}

void sweep_coords(const sweep_grid *sw, size_t index, size_t coords[SWEEP_MAX_AXES]) {
  for (size_t a = sw->naxes; a-- > 0;) {
    coords[a] = index % sw->axes[a].n;
    index /= sw->axes[a].n;
  }
}

/* ------------------------------------------------------------ strings */

typedef struct sbuf {
  char *s;
  size_t len, cap;
  int oom;
} sbuf;

static void sb_add(sbuf *b, const char *fmt, ...) {
  if (b->oom) {
    return;
  }
  for (;;) {
    va_list ap;
    va_start(ap, fmt);
    int n =
        vsnprintf(b->s != NULL ? b->s + b->len : NULL, b->s != NULL ? b->cap - b->len : 0, fmt, ap);
    va_end(ap);
    if (n < 0) {
      b->oom = 1;
      return;
    }
    if (b->s != NULL && b->len + (size_t)n < b->cap) {
      b->len += (size_t)n;
      return;
    }
    size_t cap = b->cap == 0 ? 256 : b->cap;
    while (cap <= b->len + (size_t)n) {
      cap *= 2;
    }
    char *s = realloc(b->s, cap);
    if (s == NULL) {
      b->oom = 1;
      return;
    }
    b->s = s;
    b->cap = cap;
  }
}

static char *sb_take(sbuf *b) {
  if (b->oom) {
    free(b->s);
    return NULL;
  }
  return b->s;
}

/* A quoted CSV field: newlines become spaces, quotes are doubled. */
static void sb_quoted(sbuf *b, const char *s) {
  sb_add(b, "\"");
  for (const char *p = s; *p; p++) {
    if (*p == '"') {
      sb_add(b, "\"\"");
    } else if (*p == '\n' || *p == '\r' || *p == '\t') {
      sb_add(b, " ");
    } else {
      sb_add(b, "%c", *p);
    }
  }
  sb_add(b, "\"");
}

char *sweep_header(const sweep_grid *sw) {
  sbuf b = {0};
  sb_add(&b, "index");
  for (size_t a = 0; a < sw->naxes; a++) {
    sb_add(&b, ",%s", sw->axes[a].key);
  }
  for (size_t m = 0; m < sw->nmeasures; m++) {
    sb_add(&b, ",%s", hb_measure_column(sw->measures[m]));
  }
  sb_add(&b, ",status,message\n");
  return sb_take(&b);
}

static uint64_t fnv1a(uint64_t h, const char *s) {
  for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
    h ^= *p;
    h *= 1099511628211ull;
  }
  h ^= 0xff; /* separator */
  h *= 1099511628211ull;
  return h;
}

void sweep_fingerprint(const sweep_grid *sw, char out[17]) {
  uint64_t h = 14695981039346656037ull;
  h = fnv1a(h, hb_version());
  h = fnv1a(h, sw->scene_sha256);
  for (size_t i = 0; i < sw->nset; i++) {
    h = fnv1a(h, sw->sets[i]);
  }
  for (size_t a = 0; a < sw->naxes; a++) {
    h = fnv1a(h, sw->axes[a].key);
    for (size_t i = 0; i < sw->axes[a].n; i++) {
      h = fnv1a(h, sw->axes[a].text[i]);
    }
  }
  for (size_t m = 0; m < sw->nmeasures; m++) {
    h = fnv1a(h, hb_measure_column(sw->measures[m]));
  }
  if (sw->kernel != NULL) {
    h = fnv1a(h, sw->kernel_id);
  }
  snprintf(out, 17, "%016llx", (unsigned long long)h);
}

size_t sweep_row_index(const char *row, size_t len) {
  size_t i = 0, v = 0;
  while (i < len && i < 12 && isdigit((unsigned char)row[i])) {
    v = v * 10 + (size_t)(row[i] - '0');
    i++;
  }
  if (i == 0 || i >= len || row[i] != ',') {
    return (size_t)-1;
  }
  return v;
}

/* ------------------------------------------------------------ a point */

/* §3.2: the mean of (R_max,i - R_eq)/R_eq over the located maxima in the latter half of the
 * run (R_eq = R0), accumulated event by event (from the solver's list or a kernel's calls). */
static void add_note(char *note, size_t notelen, const char *text) {
  size_t n = strlen(note);
  if (n + 1 < notelen) {
    snprintf(note + n, notelen - n, "%s%s", n ? "; " : "", text);
  }
}

static void analysis_measure(hb_measure_kind m, const hb_analysis *an, double *v, int *have,
                             char *note, size_t notelen) {
  *have = 1;
  if (m == HB_M_F_PEAK) {
    *v = an->f_peak;
    if (!(an->f_peak > 0)) {
      *have = 0;
      snprintf(note, notelen, "f_peak: (3.5) has no real root (omega_p^2 <= 0)");
    }
  } else if (m == HB_M_F_NATURAL) {
    *v = an->f_natural;
    if (!(an->f_natural > 0)) {
      *have = 0;
      snprintf(note, notelen, "f_natural: omega_n^2 <= 0 (no stable equilibrium)");
    }
  } else {
    *v = an->omega2_at_R0;
  }
}

/* The measures of a solved point; returns its status name. */
static const char *solved_point(const sweep_grid *sw, const hb_summary *sm, const hb_config *c,
                                const hb_amplitude *acc, const hb_analysis *an, char *err,
                                size_t errlen, char *note, size_t notelen, double *values,
                                int *have, int *ok) {
  snprintf(err, errlen, "%s", sm->status == HB_STATUS_OK ? "" : sm->message);
  if (sm->status != HB_STATUS_OK) {
    return hb_status_name(sm->status);
  }
  *ok = 1;
  for (size_t m = 0; m < sw->nmeasures; m++) {
    double v = 0.0;
    int h = 1;
    switch (sw->measures[m]) {
    case HB_M_AMPLITUDE:
      h = hb_amplitude_value(acc, &v);
      if (!h) {
        add_note(note, notelen, "amplitude: no maximum in the latter half of the run");
      }
      break;
    case HB_M_R_MAX:
      v = sm->R_max / c->radius;
      break;
    case HB_M_R_MIN:
      v = sm->R_min / c->radius;
      break;
    case HB_M_RDOT_MAX_ABS:
      v = sm->Rdot_max_abs;
      break;
    case HB_M_COLLAPSE_TIME:
    case HB_M_T_MIN_FIRST:
      h = sm->has_min_first;
      v = sm->t_min_first;
      break;
    case HB_M_R_MIN_FIRST:
      h = sm->has_min_first;
      v = sm->R_min_first;
      break;
    case HB_M_R_FINAL:
      v = sm->R_final;
      break;
    case HB_M_T_FINAL:
      v = sm->t_final;
      break;
    case HB_M_MACH_MAX:
      v = sm->mach_max;
      break;
    case HB_M_STEPS:
      v = (double)sm->steps;
      break;
    case HB_M_REJECTED_STEPS:
      v = (double)sm->rejected_steps;
      break;
    case HB_M_RHS_EVALS:
      v = (double)sm->rhs_evals;
      break;
    case HB_M_N_MINIMA:
      v = (double)sm->n_minima;
      break;
    case HB_M_N_MAXIMA:
      v = (double)sm->n_maxima;
      break;
    case HB_M_T_MAX:
      v = sm->T_max;
      break;
    case HB_M_GAS_MASS_DRIFT:
      v = sm->gas_mass_drift;
      break;
    case HB_M_F_PEAK:
    case HB_M_F_NATURAL:
    case HB_M_OMEGA2_NATURAL: {
      char n2[256] = "";
      analysis_measure(sw->measures[m], an, &v, &h, n2, sizeof n2);
      if (n2[0]) {
        add_note(note, notelen, n2);
      }
      break;
    }
    }
    have[m] = h && isfinite(v);
    values[m] = v;
  }
  return "ok";
}

static char *point_row(const sweep_grid *sw, size_t index, const size_t *coords, const char *status,
                       const double *values, const int *have, const char *err, const char *note);

int sweep_point_scene(const sweep_grid *sw, size_t index, hb_scene **out) {
  size_t coords[SWEEP_MAX_AXES];
  sweep_coords(sw, index, coords);
  char err[512];
  *out = NULL;
  int rc = sw->base != NULL ? hb_scene_clone(sw->base, out, err, sizeof err)
                            : base_scene(sw, out, err, sizeof err);
  for (size_t a = 0; rc == HB_OK && a < sw->naxes; a++) {
    char buf[512];
    snprintf(buf, sizeof buf, "%s=%s", sw->axes[a].key, sw->axes[a].text[coords[a]]);
    rc = hb_scene_set(*out, buf, err, sizeof err);
  }
  if (rc != HB_OK) {
    hb_scene_free(*out);
    *out = NULL;
  }
  return rc;
}

char *sweep_point_solved(const sweep_grid *sw, size_t index, const hb_scene *scene,
                         const hb_summary *sm, const hb_amplitude *acc, int *ok) {
  size_t coords[SWEEP_MAX_AXES];
  sweep_coords(sw, index, coords);
  char err[512] = "", note[512] = "";
  double values[SWEEP_MAX_MEASURES];
  int have[SWEEP_MAX_MEASURES] = {0};
  hb_analysis an;
  memset(&an, 0, sizeof an);
  *ok = 0;
  const char *status = solved_point(sw, sm, hb_scene_config(scene), acc, &an, err, sizeof err, note,
                                    sizeof note, values, have, ok);
  return point_row(sw, index, coords, status, values, have, err, note);
}

char *sweep_point(const sweep_grid *sw, size_t index, int *ok) {
  size_t coords[SWEEP_MAX_AXES];
  sweep_coords(sw, index, coords);
  char err[512] = "";
  const char *status = "ok";
  char note[512] = "";
  double values[SWEEP_MAX_MEASURES];
  int have[SWEEP_MAX_MEASURES] = {0};
  *ok = 0;

  hb_scene *scene = NULL;
  hb_solver *solver = NULL;
  hb_analysis an;
  memset(&an, 0, sizeof an);
  /* a copy of the parsed base scene: the same values as loading the file and applying the
   * --set overrides again (without the parse: ~40 us a point), and nothing of another point */
  int rc = sw->base != NULL ? hb_scene_clone(sw->base, &scene, err, sizeof err)
                            : base_scene(sw, &scene, err, sizeof err);
  for (size_t a = 0; rc == HB_OK && a < sw->naxes; a++) {
    char buf[512];
    snprintf(buf, sizeof buf, "%s=%s", sw->axes[a].key, sw->axes[a].text[coords[a]]);
    rc = hb_scene_set(scene, buf, err, sizeof err);
  }
  if (rc != HB_OK) {
    status = rc == HB_E_NOMEM ? "no_memory" : "scene_error";
  } else if (sw->analyze && hb_analyze(scene, &an, err, sizeof err) != HB_OK) {
    status = "analysis_error";
  } else if (!sw->solve) {
    *ok = 1;
    for (size_t m = 0; m < sw->nmeasures; m++) {
      analysis_measure(sw->measures[m], &an, &values[m], &have[m], note, sizeof note);
    }
  } else {
    const hb_config *c = hb_scene_config(scene);
    hb_amplitude acc;
    hb_amplitude_init(&acc, c);
    hb_summary ksum;
    const hb_summary *sm = NULL;
    int krc = -1;
    if (sw->kernel != NULL) {
      char kerr[512] = "";
      krc = sw->kernel(scene, hb_amplitude_add, &acc, &ksum, kerr, sizeof kerr);
      if (krc == HB_KERNEL_SOLVED) {
        sm = &ksum;
      } else {
        snprintf(note, sizeof note,
                 "solved by the generic runtime: the compiled kernel refused "
                 "this point (%.400s)",
                 kerr);
        acc.sum = 0.0;
        acc.n = 0;
      }
    }
    if (sm == NULL && hb_solver_alloc(scene, sw->record, &solver, err, sizeof err) != HB_OK) {
      status = "solver_error";
    } else {
      if (sm == NULL) {
        hb_solver_run(solver);
        sm = hb_solver_summary(solver);
        const hb_event *e = hb_solver_events(solver);
        for (size_t i = 0, ne = hb_solver_event_count(solver); i < ne; i++) {
          hb_amplitude_add(&acc, e[i].kind, e[i].t, e[i].R);
        }
      }
      status =
          solved_point(sw, sm, c, &acc, &an, err, sizeof err, note, sizeof note, values, have, ok);
    }
  }
  hb_solver_free(solver);
  hb_scene_free(scene);
  return point_row(sw, index, coords, status, values, have, err, note);
}

/* The CSV row of a point from its status, measures, error and note. */
static char *point_row(const sweep_grid *sw, size_t index, const size_t *coords, const char *status,
                       const double *values, const int *have, const char *err, const char *note) {
  sbuf b = {0};
  sb_add(&b, "%zu", index);
  for (size_t a = 0; a < sw->naxes; a++) {
    sb_add(&b, ",%s", sw->axes[a].text[coords[a]]);
  }
  for (size_t m = 0; m < sw->nmeasures; m++) {
    if (have[m]) {
      sb_add(&b, ",%.17g", values[m]);
    } else {
      sb_add(&b, ","); /* never NaN: an empty field */
    }
  }
  sb_add(&b, ",%s,", status);
  char msg[1100];
  snprintf(msg, sizeof msg, "%s%s%s", err, (err[0] && note[0]) ? "; " : "", note);
  sb_quoted(&b, msg);
  sb_add(&b, "\n");
  return sb_take(&b);
}
