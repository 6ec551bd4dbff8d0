/* fit_data.c — the frames CSV of `hyperbubble fit` (fit_data.h). */
#define _POSIX_C_SOURCE 200809L
#include "fit_data.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* a frames file is a few thousand rows; this bounds what a wrong path (a video) costs */
#define FIT_DATA_MAX_BYTES (64L << 20)
#define FIT_DATA_MAX_COLS 3

enum { COL_T, COL_R, COL_SIGMA, COL_N };
static const char *const COL_NAMES[COL_N] = {"t_s", "R_m", "sigma_m"};

static void trim(char **s, char **e) {
  while (*s < *e && (**s == ' ' || **s == '\t')) {
    (*s)++;
  }
  while (*e > *s && ((*e)[-1] == ' ' || (*e)[-1] == '\t' || (*e)[-1] == '\r' || (*e)[-1] == '\n')) {
    (*e)--;
  }
}

static int push(fit_data *d, size_t *cap, double t, double R, double s, long line, int has_s) {
  if (d->n == *cap) {
    size_t nc = *cap ? 2 * *cap : 256;
    double *nt = realloc(d->t, nc * sizeof *nt);
    if (nt != NULL) {
      d->t = nt;
    }
    double *nr = realloc(d->R, nc * sizeof *nr);
    if (nr != NULL) {
      d->R = nr;
    }
    long *nl = realloc(d->line, nc * sizeof *nl);
    if (nl != NULL) {
      d->line = nl;
    }
    double *ns = has_s ? realloc(d->sigma, nc * sizeof *ns) : d->sigma;
    if (ns != NULL) {
      d->sigma = ns;
    }
    if (nt == NULL || nr == NULL || nl == NULL || (has_s && ns == NULL)) {
      return -1;
    }
    *cap = nc;
  }
  d->t[d->n] = t;
  d->R[d->n] = R;
  d->line[d->n] = line;
  if (has_s) {
    d->sigma[d->n] = s;
  }
  d->n++;
  return 0;
}

/* the header: which column holds which quantity (col[] = -1 if absent) */
static int parse_header(const char *path, long ln, char *text, int col[COL_N], int *ncols,
                        char *err, size_t errlen) {
  for (int c = 0; c < COL_N; c++) {
    col[c] = -1;
  }
  *ncols = 0;
  char *p = text;
  for (;;) {
    char *comma = strchr(p, ',');
    char *s = p, *e = comma != NULL ? comma : p + strlen(p);
    trim(&s, &e);
    int which = -1;
    for (int c = 0; c < COL_N; c++) {
      if ((size_t)(e - s) == strlen(COL_NAMES[c]) &&
          strncmp(s, COL_NAMES[c], (size_t)(e - s)) == 0) {
        which = c;
      }
    }
    long at = (long)(s - text) + 1;
    if (which < 0) {
      snprintf(err, errlen,
               "%s:%ld:%ld: header: unknown column '%.*s' (expected t_s, R_m and optionally "
               "sigma_m)",
               path, ln, at, (int)(e - s), s);
      return 2;
    }
    if (col[which] >= 0) {
      snprintf(err, errlen, "%s:%ld:%ld: header: column '%s' appears twice", path, ln, at,
               COL_NAMES[which]);
      return 2;
    }
    col[which] = (*ncols)++;
    if (comma == NULL) {
      break;
    }
    p = comma + 1;
  }
  if (col[COL_T] < 0 || col[COL_R] < 0) {
    snprintf(err, errlen,
             "%s:%ld:1: header: column '%s' is missing (expected t_s, R_m and "
             "optionally sigma_m)",
             path, ln, col[COL_T] < 0 ? "t_s" : "R_m");
    return 2;
  }
  return 0;
}

/* one row: every field a finite number in its column's range */
static int parse_row(const char *path, long ln, char *text, const int col[COL_N], int ncols,
                     double v[COL_N], char *err, size_t errlen) {
  char *p = text;
  for (int k = 0; k < ncols; k++) {
    char *comma = strchr(p, ',');
    if (comma == NULL && k + 1 < ncols) {
      snprintf(err, errlen, "%s:%ld:%ld: expected %d comma-separated fields, found %d", path, ln,
               (long)strlen(text) + 1, ncols, k + 1);
      return 2;
    }
    if (comma != NULL && k + 1 == ncols) {
      snprintf(err, errlen, "%s:%ld:%ld: expected %d comma-separated fields, found more", path, ln,
               (long)(comma - text) + 1, ncols);
      return 2;
    }
    char *s = p, *e = comma != NULL ? comma : p + strlen(p);
    trim(&s, &e);
    int c = 0;
    while (col[c] != k) {
      c++;
    }
    long at = (long)(s - text) + 1;
    char save = *e;
    *e = '\0';
    char *end;
    errno = 0;
    double x = strtod(s, &end);
    int ok = s != e && *end == '\0' && isfinite(x);
    *e = save;
    const char *want = c == COL_T   ? "a finite time in s"
                       : c == COL_R ? "a positive finite radius in m"
                                    : "a positive finite standard deviation in m";
    if (!ok || (c != COL_T && !(x > 0.0))) {
      snprintf(err, errlen, "%s:%ld:%ld: column '%s': expected %s, got '%.*s'", path, ln, at,
               COL_NAMES[c], want, (int)(e - s), s);
      return 2;
    }
    v[c] = x;
    p = comma != NULL ? comma + 1 : e;
  }
  return 0;
}

int fit_data_read(const char *path, fit_data *d, char *err, size_t errlen) {
  memset(d, 0, sizeof *d);
  FILE *fp = fopen(path, "r");
  if (fp == NULL) {
    snprintf(err, errlen, "%s: cannot open the frames file: %s", path, strerror(errno));
    return 2;
  }
  char *buf = NULL;
  size_t bcap = 0, cap = 0;
  long ln = 0, total = 0;
  int col[COL_N], ncols = 0, have_header = 0, rc = 0;
  ssize_t len;
  while ((len = getline(&buf, &bcap, fp)) >= 0) {
    ln++;
    total += (long)len;
    if (total > FIT_DATA_MAX_BYTES) {
      snprintf(err, errlen, "%s: larger than %ld MiB: not a frames file", path,
               FIT_DATA_MAX_BYTES >> 20);
      rc = 2;
      break;
    }
    if ((size_t)len != strlen(buf)) {
      snprintf(err, errlen, "%s:%ld: contains a NUL byte: not a text file", path, ln);
      rc = 2;
      break;
    }
    char *s = buf, *e = buf + len;
    trim(&s, &e);
    *e = '\0';
    if (*s == '\0' || *s == '#') {
      continue;
    }
    if (!have_header) {
      rc = parse_header(path, ln, buf, col, &ncols, err, errlen);
      if (rc != 0) {
        break;
      }
      have_header = 1;
      continue;
    }
    double v[COL_N] = {0.0, 0.0, 0.0};
    rc = parse_row(path, ln, buf, col, ncols, v, err, errlen);
    if (rc != 0) {
      break;
    }
    if (d->n > 0 && !(v[COL_T] > d->t[d->n - 1])) {
      snprintf(err, errlen,
               "%s:%ld:1: column 't_s': times must increase strictly, but %.17g follows %.17g "
               "(line %ld)%s",
               path, ln, v[COL_T], d->t[d->n - 1], d->line[d->n - 1],
               v[COL_T] == d->t[d->n - 1] ? ": a duplicate frame" : "");
      rc = 2;
      break;
    }
    if (push(d, &cap, v[COL_T], v[COL_R], v[COL_SIGMA], ln, col[COL_SIGMA] >= 0) != 0) {
      snprintf(err, errlen, "%s: out of memory", path);
      rc = 2;
      break;
    }
  }
  if (rc == 0 && ferror(fp)) {
    snprintf(err, errlen, "%s: read error: %s", path, strerror(errno));
    rc = 2;
  }
  if (rc == 0 && !have_header) {
    snprintf(err, errlen, "%s: no header line (expected t_s,R_m[,sigma_m])", path);
    rc = 2;
  }
  if (rc == 0 && d->n == 0) {
    snprintf(err, errlen, "%s: no frames after the header", path);
    rc = 2;
  }
  free(buf);
  fclose(fp);
  if (rc != 0) {
    fit_data_free(d);
  }
  return rc;
}

int fit_data_window(fit_data *d, double t0, double t1, const char *text, char *err, size_t errlen) {
  if (!(t0 < t1)) {
    snprintf(err, errlen, "--window %s: expected t0:t1 with t0 < t1 (s)", text);
    return 2;
  }
  size_t m = 0;
  for (size_t i = 0; i < d->n; i++) {
    if (d->t[i] >= t0 && d->t[i] <= t1) {
      d->t[m] = d->t[i];
      d->R[m] = d->R[i];
      d->line[m] = d->line[i];
      if (d->sigma != NULL) {
        d->sigma[m] = d->sigma[i];
      }
      m++;
    }
  }
  if (m == 0) {
    snprintf(err, errlen,
             "--window %s: no frame lies inside the window (the frames span %.6g s "
             "to %.6g s)",
             text, d->t[0], d->t[d->n - 1]);
    return 2;
  }
  d->n = m;
  return 0;
}

void fit_data_free(fit_data *d) {
  free(d->t);
  free(d->R);
  free(d->sigma);
  free(d->line);
  memset(d, 0, sizeof *d);
}
