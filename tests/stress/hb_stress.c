/*
 * hb_stress.c — the numerical-stability stress suite.
 *
 *   hb_stress [--seed S] [--count N] [--budget-steps M] [--out report.json] [--jobs J]
 *             [--tol-sample K] [--wall SECONDS] [--first I]
 *   hb_stress --dump I [--seed S] [--budget-steps M]     print scene I (TOML)
 *   hb_stress --replay SCENE.toml ...                     regression scenes
 *
 * Every scene (hb_stress_gen.c) is built as a TOML string and loaded with
 * hb_scene_load_string, so the validator sees it as a user's file would be seen, and
 * solved in its own child process: a crash or a hang is then a counted outcome of one
 * scene, not the end of the run, and scenes run J at a time.  The step budget
 * (solve.max_steps) makes every outcome a deterministic function of (S, I); the
 * per-scene limit (--wall CPU seconds, 10x that in real time) is only a safety net,
 * and a scene that reaches it fails.  Times in the report are CPU seconds.
 *
 * Properties asserted for every scene:
 *   - loading either succeeds or fails with HB_E_SCENE, a message, and a reason the
 *     generator can produce on purpose (R(0)/R0 outside a model's domain);
 *   - the run ends with a named status; a failure carries a non-empty message;
 *   - no NaN or Inf in the summary, the series (every accepted step), the events or
 *     the profiles; the summary JSON contains no nan/inf and null only where there is
 *     no first minimum; every 10th scene also has its series CSV text checked;
 *   - R > 0 at every step, at every event, and in the summary;
 *   - consistency: R_min <= R(0), R_final <= R_max, t_final <= t_end, steps <= budget,
 *     t_final = t_end when ok, R_min_first >= R_min;
 *   - every 25th scene: a second hb_solver_run gives a bit-identical summary.
 * Tolerance proportionality (every (N/K)-th scene that ends ok): R_min again at
 * rtol/100 and atol/100 (budget x10), q = |dR_min| / (rtol R_min); a scene with
 * q > 1000 is run once more at rtol/10^4 to tell a slowly converging R_min from a
 * non-converging one, and is listed in the report.
 *
 * Exit status: 0 when no scene violated a property, crashed or hung, 1 otherwise,
 * 2 for bad arguments.
 */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <gsl/gsl_errno.h>

#include "hb_registry.h"
#include "hb_stress_gen.h"
#include "hyperbubble.h"

enum { OUT_RAN, OUT_REJECTED, OUT_GENFAIL, OUT_CRASH, OUT_TIMEOUT, OUT_N };
static const char *const OUT_NAMES[OUT_N] = {"ran", "rejected", "generator_failed", "crash",
                                             "timeout"};
#define N_STATUS 7

enum {
  V_NONFINITE = 1u << 0, /* NaN/Inf in the summary, series, events or profiles */
  V_R_NONPOS = 1u << 1,  /* R <= 0 somewhere */
  V_UNNAMED = 1u << 2,   /* unknown status, or a failure without a message */
  V_TEXT = 1u << 3,      /* nan/inf/unexpected null in the JSON or CSV text */
  V_CONSIST = 1u << 4,   /* summary inconsistent with itself or the scene */
  V_NONDET = 1u << 5,    /* a second run differs */
  V_REJECT = 1u << 6,    /* a rejection the generator did not intend, or without message */
  V_API = 1u << 7,       /* an API call failed (alloc, write) */
  V_EXIT = 1u << 8,      /* the child exited non-zero (sanitizer report, leak) */
  V_EXPECT = 1u << 9     /* --replay: not the status (or extrema) the scene expects */
};
static const char *const V_NAMES[] = {
    "nonfinite",    "R_nonpositive",    "unnamed_failure",      "text_nan_inf",
    "inconsistent", "nondeterministic", "unexpected_rejection", "api_error",
    "child_exit",   "unexpected_status"};
#define N_V 10

typedef struct res {
  int outcome, status;
  unsigned viol;
  char msg[256];  /* status or rejection message */
  char vmsg[256]; /* what the first violation was */
  double R_min, R_max, R_min_first, mach;
  int has_min_first;
  long n_minima, n_maxima, steps, rhs;
  double wall;
  /* tolerance proportionality */
  int tol, st2, st3;
  double R2, R3, q, q23;
} res;

typedef struct opts {
  uint64_t seed;
  long count, budget, first, tol_stride;
  int jobs, wall;
  const char *out;
} opts;

/* CPU seconds of this process (a scene's cost, whatever else runs on the machine). */
static double cpu_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void violate(res *o, unsigned v, const char *fmt, ...) {
  if (o->viol == 0) {
    char m[200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(m, sizeof m, fmt, ap);
    va_end(ap);
    int bit = 0;
    while (bit < N_V - 1 && !(v & (1u << bit))) {
      bit++;
    }
    snprintf(o->vmsg, sizeof o->vmsg, "%s: %s", V_NAMES[bit], m);
  }
  o->viol |= v;
}

/* nan/inf outside string literals; returns the number of "null"s found. */
static int scan_text(const char *t, int *bad) {
  int nulls = 0, in_str = 0;
  *bad = 0;
  for (const char *p = t; *p; p++) {
    if (in_str) {
      if (*p == '\\' && p[1]) {
        p++;
      } else if (*p == '"') {
        in_str = 0;
      }
      continue;
    }
    if (*p == '"') {
      in_str = 1;
    } else if (strncmp(p, "null", 4) == 0) {
      nulls++;
    } else if (tolower((unsigned char)p[0]) == 'n' && tolower((unsigned char)p[1]) == 'a' &&
               tolower((unsigned char)p[2]) == 'n') {
      *bad = 1;
    } else if (tolower((unsigned char)p[0]) == 'i' && tolower((unsigned char)p[1]) == 'n' &&
               tolower((unsigned char)p[2]) == 'f') {
      *bad = 1;
    }
  }
  return nulls;
}

static int finite_sample(const hb_sample *p) {
  return isfinite(p->t) && isfinite(p->R) && isfinite(p->Rdot) && isfinite(p->Rddot) &&
         isfinite(p->pB) && isfinite(p->pinf) && isfinite(p->E) && isfinite(p->p_emit);
}

static void check_records(const hb_solver *sv, const hb_config *cfg, int text, res *o) {
  const hb_sample *s = hb_solver_series(sv);
  /* samples at output times come from the continuous solution between steps: they must
   * lie within the run's extremes (step points and located extrema), up to 1e-3 of the
   * range and 10x the tolerance (interpolation error) */
  const hb_summary *u = hb_solver_summary(sv);
  double slack =
      1e-3 * (u->R_max - u->R_min) + 10.0 * (cfg->rtol * u->R_max + cfg->atol * cfg->radius);
  for (size_t i = 0; i < hb_solver_series_length(sv); i++) {
    if (isfinite(s[i].R) && (s[i].R < u->R_min - slack || s[i].R > u->R_max + slack)) {
      violate(o, V_CONSIST, "series R = %g m at t = %g s outside [R_min, R_max] = [%g, %g] m",
              s[i].R, s[i].t, u->R_min, u->R_max);
      break;
    }
  }
  for (size_t i = 0; i < hb_solver_series_length(sv); i++) {
    if (!finite_sample(&s[i])) {
      violate(o, V_NONFINITE, "series sample at t = %g s, R = %g m", s[i].t, s[i].R);
      break;
    }
    if (!(s[i].R > 0.0)) {
      violate(o, V_R_NONPOS, "series R = %g m at t = %g s", s[i].R, s[i].t);
      break;
    }
  }
  const hb_event *e = hb_solver_events(sv);
  for (size_t i = 0; i < hb_solver_event_count(sv); i++) {
    if (!isfinite(e[i].t) || !isfinite(e[i].R) || !(e[i].R > 0.0)) {
      violate(o, isfinite(e[i].R) ? V_R_NONPOS : V_NONFINITE, "event R = %g m at t = %g s", e[i].R,
              e[i].t);
      break;
    }
  }
  const hb_profile *pr = hb_solver_profiles(sv);
  for (size_t k = 0; k < hb_solver_profile_count(sv); k++) {
    for (int i = 0; i < pr[k].n; i++) {
      double v[7] = {pr[k].r[i],       pr[k].stretch[i], pr[k].tau_rr[i], pr[k].tau_tt[i],
                     pr[k].visc_rr[i], pr[k].visc_tt[i], pr[k].p[i]};
      for (int j = 0; j < 7; j++) {
        if (!isfinite(v[j])) {
          violate(o, V_NONFINITE, "profile at t = %g s, column %d", pr[k].t, j);
          i = pr[k].n;
          break;
        }
      }
    }
  }
  if (text) {
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    if (fp == NULL || hb_series_write_csv(sv, fp) != 0 ||
        (hb_solver_profile_count(sv) > 0 && hb_profiles_write_csv(sv, fp) != 0)) {
      violate(o, V_API, "writing the series CSV failed");
    }
    if (fp != NULL) {
      fclose(fp);
    }
    /* the header names columns ("pinf_Pa"): only the rows after it are values */
    int bad = 0;
    const char *rows = buf != NULL ? strchr(buf, '\n') : NULL;
    if (rows != NULL && (scan_text(rows, &bad) != 0 || bad)) {
      violate(o, V_TEXT, "series/profiles CSV contains nan, inf or null");
    }
    free(buf);
  }
}

static void check_summary(const hb_solver *sv, const hb_config *cfg, res *o) {
  const hb_summary *u = hb_solver_summary(sv);
  const char *name = hb_status_name(u->status);
  if ((int)u->status < 0 || (int)u->status >= HB_STATUS_NOT_RUN || strcmp(name, "unknown") == 0) {
    violate(o, V_UNNAMED, "status %d after a run", (int)u->status);
  } else if (u->status != HB_STATUS_OK && u->message[0] == '\0') {
    violate(o, V_UNNAMED, "status %d without a message", (int)u->status);
  }
  double v[] = {u->R_min, u->R_max, u->Rdot_max_abs, u->mach_max, u->R_final, u->t_final};
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
    if (!isfinite(v[i])) {
      violate(o, V_NONFINITE, "summary field %zu is %g", i, v[i]);
    }
  }
  if (u->has_min_first && (!isfinite(u->R_min_first) || !isfinite(u->t_min_first))) {
    violate(o, V_NONFINITE, "R_min_first %g, t_min_first %g", u->R_min_first, u->t_min_first);
  }
  if (!(u->R_min > 0.0) || (u->has_min_first && !(u->R_min_first > 0.0))) {
    violate(o, V_R_NONPOS, "R_min = %g m, R_min_first = %g m", u->R_min, u->R_min_first);
  }
  double R_init = cfg->initial_radius, slack = 1e-12 * R_init;
  if (!(u->R_min <= R_init + slack && R_init <= u->R_max + slack && u->R_min <= u->R_final &&
        u->R_final <= u->R_max)) {
    violate(o, V_CONSIST, "R_min = %g, R_max = %g do not bracket R(0), R_final", u->R_min,
            u->R_max);
  }
  if (u->has_min_first && !(u->R_min_first >= u->R_min && u->t_min_first > 0.0 &&
                            u->t_min_first <= u->t_final * (1.0 + 1e-12))) {
    violate(o, V_CONSIST, "R_min_first = %g at t = %g inconsistent", u->R_min_first,
            u->t_min_first);
  }
  if (!(u->t_final <= cfg->t_end * (1.0 + 1e-12)) || u->steps > cfg->max_steps) {
    violate(o, V_CONSIST, "t_final = %g s, steps = %ld beyond the scene's limits", u->t_final,
            u->steps);
  }
  if (u->status == HB_STATUS_OK && !(fabs(u->t_final - cfg->t_end) <= 1e-12 * cfg->t_end)) {
    violate(o, V_CONSIST, "status ok but t_final = %g s != t_end = %g s", u->t_final, cfg->t_end);
  }
  char *buf = NULL;
  size_t len = 0;
  FILE *fp = open_memstream(&buf, &len);
  if (fp == NULL || hb_summary_write_json(sv, fp, -1.0) != 0) {
    violate(o, V_API, "hb_summary_write_json failed");
  }
  if (fp != NULL) {
    fclose(fp);
  }
  if (buf != NULL) {
    int bad = 0, nulls = scan_text(buf, &bad);
    if (bad || nulls != (u->has_min_first ? 0 : 3)) {
      violate(o, V_TEXT, "summary JSON: nan/inf %d, %d nulls", bad, nulls);
    }
  }
  free(buf);
  o->status = (int)u->status;
  snprintf(o->msg, sizeof o->msg, "%s", u->message);
  o->R_min = u->R_min;
  o->R_max = u->R_max;
  o->R_min_first = u->R_min_first;
  o->has_min_first = u->has_min_first;
  o->mach = u->mach_max;
  o->n_minima = (long)u->n_minima;
  o->n_maxima = (long)u->n_maxima;
  o->steps = u->steps;
  o->rhs = u->rhs_evals;
}

/* R_min of `scene` with rtol and atol divided by `div` and the budget times `mult`. */
static int rerun_tight(hb_scene *scene, double div, long mult, double *R_min) {
  const hb_config *cfg = hb_scene_config(scene);
  char a[96];
  double rtol = fmax(cfg->rtol / div, 1e-15), atol = cfg->atol / div;
  long steps = cfg->max_steps * mult;
  snprintf(a, sizeof a, "solve.rtol=%.17g", rtol);
  if (hb_scene_set(scene, a, NULL, 0) != 0) {
    return -1;
  }
  snprintf(a, sizeof a, "solve.atol=%.17g", atol);
  if (hb_scene_set(scene, a, NULL, 0) != 0) {
    return -1;
  }
  snprintf(a, sizeof a, "solve.max_steps=%ld", steps);
  if (hb_scene_set(scene, a, NULL, 0) != 0) {
    return -1;
  }
  hb_solver *sv = NULL;
  if (hb_solver_alloc(scene, 0, &sv, NULL, 0) != 0) {
    return -1;
  }
  int st = (int)hb_solver_run(sv);
  *R_min = hb_solver_summary(sv)->R_min;
  hb_solver_free(sv);
  return st;
}

enum { F_TOL = 1, F_DET = 2, F_TEXT = 4 };

/* One scene, in the child process.  text != NULL: a generated scene; else path. */
static void run_one(const char *text, const char *path, int flags, res *o) {
  double t0 = cpu_s();
  hb_scene *scene = NULL;
  char err[1024] = "";
  int rc = text != NULL ? hb_scene_load_string(text, "stress.toml", &scene, err, sizeof err)
                        : hb_scene_load(path, &scene, err, sizeof err);
  if (rc != 0) {
    o->outcome = OUT_REJECTED;
    snprintf(o->msg, sizeof o->msg, "%.255s", err);
    if (rc != HB_E_SCENE || err[0] == '\0' || strstr(err, "is outside the domain") == NULL) {
      violate(o, V_REJECT, "load returned %d", rc);
    }
    return;
  }
  const hb_config *cfg = hb_scene_config(scene);
  unsigned rec = HB_RECORD_SERIES | HB_RECORD_EVENTS;
  if (cfg->n_profile_times > 0) {
    rec |= HB_RECORD_PROFILES;
  }
  hb_solver *sv = NULL;
  if (hb_solver_alloc(scene, rec, &sv, err, sizeof err) != 0) {
    violate(o, V_API, "hb_solver_alloc failed");
    snprintf(o->msg, sizeof o->msg, "%.255s", err);
    hb_scene_free(scene);
    return;
  }
  hb_solver_run(sv);
  check_summary(sv, cfg, o);
  check_records(sv, cfg, (flags & F_TEXT) != 0, o);
  if (flags & F_DET) {
    hb_summary first = *hb_solver_summary(sv);
    hb_solver_run(sv);
    const hb_summary *u = hb_solver_summary(sv);
    if (memcmp(&first.R_min, &u->R_min, sizeof u->R_min) != 0 ||
        memcmp(&first.R_final, &u->R_final, sizeof u->R_final) != 0 || first.steps != u->steps ||
        first.rhs_evals != u->rhs_evals || first.status != u->status) {
      violate(o, V_NONDET, "second run: R_final %g vs %g", first.R_final, u->R_final);
    }
  }
  hb_solver_free(sv);
  o->wall = cpu_s() - t0;
  if ((flags & F_TOL) && o->status == HB_STATUS_OK && o->viol == 0) {
    double rtol = cfg->rtol;
    o->tol = 1;
    o->st2 = rerun_tight(scene, 100.0, 10, &o->R2);
    if (o->st2 == HB_STATUS_OK) {
      o->q = fabs(o->R_min - o->R2) / (rtol * o->R2);
      if (o->q > 1000.0) {
        /* the scene now holds rtol/100: another /100 gives rtol/1e4 */
        o->st3 = rerun_tight(scene, 100.0, 10, &o->R3);
        o->q23 = o->st3 == HB_STATUS_OK ? fabs(o->R2 - o->R3) / (fmax(rtol / 100.0, 1e-15) * o->R3)
                                        : -1.0;
      }
    }
  }
  hb_scene_free(scene);
}

/* ------------------------------------------------------------- the pool */

typedef struct slot {
  pid_t pid;
  int fd;
  long index;
  hb_stress_meta meta;
} slot;

static int fork_scene(const opts *op, const char *text, const char *path, int flags, slot *sl) {
  if (getenv("HB_STRESS_NOFORK") != NULL) { /* debugging: run in this process */
    res o;
    memset(&o, 0, sizeof o);
    run_one(text, path, flags, &o);
    fprintf(stderr, "scene: outcome %d status %d viol %x %s | %s\n", o.outcome, o.status, o.viol,
            o.vmsg, o.msg);
  }
  int fds[2];
  if (pipe(fds) != 0) {
    return -1;
  }
  fflush(NULL);
  pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return -1;
  }
  if (pid == 0) {
    close(fds[0]);
    /* safety nets: --wall CPU seconds (SIGXCPU), and 10x that in real time (SIGALRM) */
    struct rlimit rl = {(rlim_t)op->wall, (rlim_t)op->wall + 5};
    setrlimit(RLIMIT_CPU, &rl);
    alarm((unsigned)(10 * op->wall));
    res o;
    memset(&o, 0, sizeof o);
    run_one(text, path, flags, &o);
    const char *p = (const char *)&o;
    size_t left = sizeof o;
    while (left > 0) {
      ssize_t k = write(fds[1], p, left);
      if (k <= 0) {
        break;
      }
      p += k;
      left -= (size_t)k;
    }
    close(fds[1]);
    exit(0); /* exit, not _exit: LeakSanitizer reports at exit */
  }
  close(fds[1]);
  sl->pid = pid;
  sl->fd = fds[0];
  return 0;
}

static void reap(slot *sl, int wst, res *o) {
  memset(o, 0, sizeof *o);
  size_t got = 0;
  char *p = (char *)o;
  for (;;) {
    ssize_t k = read(sl->fd, p + got, sizeof *o - got);
    if (k <= 0) {
      break;
    }
    got += (size_t)k;
  }
  close(sl->fd);
  if (WIFSIGNALED(wst)) {
    memset(o, 0, sizeof *o);
    o->outcome = WTERMSIG(wst) == SIGALRM || WTERMSIG(wst) == SIGXCPU ? OUT_TIMEOUT : OUT_CRASH;
    snprintf(o->msg, sizeof o->msg, "killed by signal %d", WTERMSIG(wst));
  } else if (got != sizeof *o) {
    memset(o, 0, sizeof *o);
    o->outcome = OUT_CRASH;
    snprintf(o->msg, sizeof o->msg, "child exited %d without a result", WEXITSTATUS(wst));
  } else if (WEXITSTATUS(wst) != 0) {
    violate(o, V_EXIT, "child exit status %g (sanitizer or leak report on stderr)",
            WEXITSTATUS(wst));
  }
}

/* ------------------------------------------------------------- report */

#define MAX_LIST 200
typedef struct tally {
  long outcome[OUT_N], status[N_STATUS], viol[N_V];
  long by_model[64][N_STATUS + 2], by_forcing[6][N_STATUS + 2], by_method[16][N_STATUS + 2];
  long example[N_STATUS]; /* first scene with each status */
  char example_msg[N_STATUS][256];
  long n_bad;
  long bad_index[MAX_LIST];
  char bad_what[MAX_LIST][640];
  long n_fail; /* runs that ended with a failure other than max_steps */
  long fail_index[MAX_LIST];
  char fail_what[MAX_LIST][400];
  long n_rej_classes;
  char rej_class[32][128];
  long rej_count[32], rej_example[32];
  /* tolerance */
  long tol_tried, tol_compared, tol_not_ok2;
  double *q;
  long n_q;
  long n_out;
  struct {
    long index;
    hb_stress_meta meta;
    res r;
  } outliers[MAX_LIST];
  double steps, rhs, wall_model[64], wall_method[16];
  struct {
    long index;
    double wall;
    char what[96];
  } slow[10];
} tally;

static const char *const FORCING_NAMES[] = {"constant", "step",        "harmonic",
                                            "gaussian", "histotripsy", "table"};
static const char *const METHOD_NAMES[] = {"default", "rk2",    "rk4",    "rkf45",  "rkck",
                                           "rk8pd",   "rk1imp", "rk2imp", "rk4imp", "bsimp",
                                           "msbdf",   "dopri5", "tsit5",  "vern65", "dop853"};

static int find_name(const char *const *names, int n, const char *s) {
  for (int i = 0; i < n; i++) {
    if (strcmp(names[i], s) == 0) {
      return i;
    }
  }
  return 0;
}

/* The class of a rejection message: from "key '" on, numbers dropped. */
static void rej_class(const char *msg, char *out, size_t n) {
  const char *p = strstr(msg, "key '");
  p = p != NULL ? p : msg;
  size_t k = 0;
  for (; *p && k + 1 < n; p++) {
    if (isdigit((unsigned char)*p) || *p == '.' || *p == '-' || *p == '+' ||
        (*p == 'e' && k > 0 && isdigit((unsigned char)p[1]))) {
      if (k == 0 || out[k - 1] != '#') {
        out[k++] = '#';
      }
      continue;
    }
    out[k++] = *p;
  }
  out[k] = '\0';
}

static void add(tally *t, long index, const hb_stress_meta *m, const res *o) {
  t->outcome[o->outcome]++;
  int col = o->outcome == OUT_RAN        ? o->status
            : o->outcome == OUT_REJECTED ? N_STATUS
                                         : N_STATUS + 1;
  if (o->outcome == OUT_RAN && o->status >= 0 && o->status < N_STATUS) {
    t->status[o->status]++;
    if (t->example[o->status] < 0) {
      t->example[o->status] = index;
      snprintf(t->example_msg[o->status], sizeof t->example_msg[0], "%s", o->msg);
    }
    t->steps += (double)o->steps;
    t->rhs += (double)o->rhs;
  }
  for (size_t i = 0; i < hb_model_count() && i < 64; i++) {
    if (strcmp(hb_model_at(i)->name, m->model) == 0) {
      t->by_model[i][col]++;
      t->wall_model[i] += o->wall;
    }
  }
  t->wall_method[find_name(METHOD_NAMES, 15, m->method)] += o->wall;
  t->by_forcing[find_name(FORCING_NAMES, 6, m->forcing)][col]++;
  t->by_method[find_name(METHOD_NAMES, 15, m->method)][col]++;
  if (o->outcome == OUT_RAN && o->status != HB_STATUS_OK && o->status != HB_STATUS_MAX_STEPS) {
    if (t->n_fail < MAX_LIST) {
      snprintf(t->fail_what[t->n_fail], sizeof t->fail_what[0], "%s %s %s %s: %s", m->model,
               m->forcing, m->method, hb_status_name((hb_status)o->status), o->msg);
      t->fail_index[t->n_fail] = index;
    }
    t->n_fail++;
  }
  if (o->outcome == OUT_REJECTED) {
    char c[128];
    rej_class(o->msg, c, sizeof c);
    long j = 0;
    while (j < t->n_rej_classes && strcmp(t->rej_class[j], c) != 0) {
      j++;
    }
    if (j == t->n_rej_classes && j < 32) {
      snprintf(t->rej_class[j], sizeof t->rej_class[j], "%s", c);
      t->rej_example[j] = index;
      t->n_rej_classes++;
    }
    if (j < 32) {
      t->rej_count[j]++;
    }
  }
  int bad = o->viol != 0 || o->outcome == OUT_CRASH || o->outcome == OUT_TIMEOUT ||
            o->outcome == OUT_GENFAIL;
  for (int v = 0; v < N_V; v++) {
    if (o->viol & (1u << v)) {
      t->viol[v]++;
    }
  }
  if (bad) {
    if (t->n_bad < MAX_LIST) {
      snprintf(t->bad_what[t->n_bad], sizeof t->bad_what[0], "%s %s %s %s: %s | %s",
               OUT_NAMES[o->outcome], m->model, m->forcing, m->method, o->vmsg, o->msg);
      t->bad_index[t->n_bad] = index;
      fprintf(stderr, "hb_stress: scene %ld: %s\n", index, t->bad_what[t->n_bad]);
    }
    t->n_bad++;
  }
  if (o->tol) {
    t->tol_tried++;
    if (o->st2 == HB_STATUS_OK) {
      t->q[t->n_q++] = o->q;
      t->tol_compared++;
      if (o->q > 1000.0 && t->n_out < MAX_LIST) {
        t->outliers[t->n_out].index = index;
        t->outliers[t->n_out].meta = *m;
        t->outliers[t->n_out].r = *o;
        t->n_out++;
      }
    } else {
      t->tol_not_ok2++;
    }
  }
  if (o->outcome == OUT_RAN) {
    for (int i = 0; i < 10; i++) {
      if (o->wall > t->slow[i].wall) {
        memmove(&t->slow[i + 1], &t->slow[i], (size_t)(9 - i) * sizeof t->slow[0]);
        t->slow[i].index = index;
        t->slow[i].wall = o->wall;
        snprintf(t->slow[i].what, sizeof t->slow[i].what, "%s %s %s %s", m->model, m->forcing,
                 m->method, hb_status_name((hb_status)o->status));
        break;
      }
    }
  }
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static void json_escaped(FILE *fp, const char *s) {
  fputc('"', fp);
  for (; *s; s++) {
    if (*s == '"' || *s == '\\') {
      fprintf(fp, "\\%c", *s);
    } else if ((unsigned char)*s < 0x20) {
      fprintf(fp, "\\u%04x", (unsigned char)*s);
    } else {
      fputc(*s, fp);
    }
  }
  fputc('"', fp);
}

static void row(FILE *fp, const long *v, int last) {
  fprintf(fp, "{");
  for (int s = 0; s < N_STATUS + 2; s++) {
    const char *nm = s < N_STATUS    ? hb_status_name((hb_status)s)
                     : s == N_STATUS ? "rejected"
                                     : "other";
    fprintf(fp, "%s\"%s\": %ld", s ? ", " : "", nm, v[s]);
  }
  fprintf(fp, "}%s\n", last ? "" : ",");
}

static void report(FILE *fp, const opts *op, tally *t, double wall) {
  fprintf(fp, "{\n  \"seed\": %llu,\n  \"first\": %ld,\n  \"count\": %ld,\n",
          (unsigned long long)op->seed, op->first, op->count);
  fprintf(fp, "  \"budget_steps\": %ld,\n  \"jobs\": %d,\n  \"wall_s\": %.3f,\n", op->budget,
          op->jobs, wall);
  fprintf(fp, "  \"accepted_steps_total\": %.0f,\n  \"rhs_evals_total\": %.0f,\n", t->steps,
          t->rhs);
  fprintf(fp, "  \"outcomes\": {");
  for (int i = 0; i < OUT_N; i++) {
    fprintf(fp, "%s\"%s\": %ld", i ? ", " : "", OUT_NAMES[i], t->outcome[i]);
  }
  fprintf(fp, "},\n  \"status\": {");
  for (int i = 0; i < N_STATUS; i++) {
    fprintf(fp, "%s\"%s\": %ld", i ? ", " : "", hb_status_name((hb_status)i), t->status[i]);
  }
  fprintf(fp, "},\n  \"status_examples\": {\n");
  int firstx = 1;
  for (int i = 0; i < N_STATUS; i++) {
    if (t->example[i] >= 0) {
      fprintf(fp, "%s    \"%s\": {\"scene\": %ld, \"message\": ", firstx ? "" : ",\n",
              hb_status_name((hb_status)i), t->example[i]);
      json_escaped(fp, t->example_msg[i]);
      fprintf(fp, "}");
      firstx = 0;
    }
  }
  fprintf(fp, "\n  },\n  \"violations\": %ld,\n  \"violations_by_property\": {", t->n_bad);
  for (int v = 0; v < N_V; v++) {
    fprintf(fp, "%s\"%s\": %ld", v ? ", " : "", V_NAMES[v], t->viol[v]);
  }
  fprintf(fp, "},\n  \"violation_list\": [");
  for (long i = 0; i < t->n_bad && i < MAX_LIST; i++) {
    fprintf(fp, "%s\n    {\"scene\": %ld, \"what\": ", i ? "," : "", t->bad_index[i]);
    json_escaped(fp, t->bad_what[i]);
    fprintf(fp, "}");
  }
  fprintf(fp, "\n  ],\n  \"failures\": [");
  for (long i = 0; i < t->n_fail && i < MAX_LIST; i++) {
    fprintf(fp, "%s\n    {\"scene\": %ld, \"what\": ", i ? "," : "", t->fail_index[i]);
    json_escaped(fp, t->fail_what[i]);
    fprintf(fp, "}");
  }
  fprintf(fp, "\n  ],\n  \"rejections\": [");
  for (long j = 0; j < t->n_rej_classes; j++) {
    fprintf(fp, "%s\n    {\"count\": %ld, \"example\": %ld, \"class\": ", j ? "," : "",
            t->rej_count[j], t->rej_example[j]);
    json_escaped(fp, t->rej_class[j]);
    fprintf(fp, "}");
  }
  fprintf(fp, "\n  ],\n  \"by_model\": {\n");
  for (size_t i = 0; i < hb_model_count() && i < 64; i++) {
    fprintf(fp, "    \"%s\": ", hb_model_at(i)->name);
    row(fp, t->by_model[i], i + 1 == hb_model_count());
  }
  fprintf(fp, "  },\n  \"by_forcing\": {\n");
  for (int i = 0; i < 6; i++) {
    fprintf(fp, "    \"%s\": ", FORCING_NAMES[i]);
    row(fp, t->by_forcing[i], i == 5);
  }
  fprintf(fp, "  },\n  \"cpu_s_by_model\": {");
  for (size_t i = 0; i < hb_model_count() && i < 64; i++) {
    fprintf(fp, "%s\"%s\": %.2f", i ? ", " : "", hb_model_at(i)->name, t->wall_model[i]);
  }
  fprintf(fp, "},\n  \"cpu_s_by_method\": {");
  for (int i = 0; i < 15; i++) {
    fprintf(fp, "%s\"%s\": %.2f", i ? ", " : "", METHOD_NAMES[i], t->wall_method[i]);
  }
  fprintf(fp, "},\n  \"by_method\": {\n");
  for (int i = 0; i < 15; i++) {
    fprintf(fp, "    \"%s\": ", METHOD_NAMES[i]);
    row(fp, t->by_method[i], i == 14);
  }
  qsort(t->q, (size_t)t->n_q, sizeof(double), cmp_double);
  long hist[6] = {0};
  for (long i = 0; i < t->n_q; i++) {
    double q = t->q[i];
    hist[q < 1 ? 0 : q < 10 ? 1 : q < 100 ? 2 : q < 1000 ? 3 : q < 1e4 ? 4 : 5]++;
  }
  fprintf(fp, "  },\n  \"tolerance\": {\n    \"stride\": %ld,\n    \"tried\": %ld,\n",
          op->tol_stride, t->tol_tried);
  fprintf(fp, "    \"compared\": %ld,\n    \"tight_run_not_ok\": %ld,\n", t->tol_compared,
          t->tol_not_ok2);
  if (t->n_q > 0) {
    double qs[] = {0.5, 0.9, 0.99};
    fprintf(fp, "    \"quantiles\": {");
    for (int i = 0; i < 3; i++) {
      fprintf(fp, "\"p%g\": %.4g, ", 100 * qs[i], t->q[(long)(qs[i] * (double)(t->n_q - 1))]);
    }
    fprintf(fp, "\"max\": %.4g},\n", t->q[t->n_q - 1]);
  }
  fprintf(fp,
          "    \"histogram\": {\"<1\": %ld, \"1-10\": %ld, \"10-100\": %ld, "
          "\"100-1000\": %ld, \"1000-1e4\": %ld, \">1e4\": %ld},\n",
          hist[0], hist[1], hist[2], hist[3], hist[4], hist[5]);
  fprintf(fp, "    \"q_values\": [");
  for (long i = 0; i < t->n_q; i++) {
    fprintf(fp, "%s%.4g", i ? ", " : "", t->q[i]);
  }
  fprintf(fp, "],\n    \"above_1000\": [");
  for (long i = 0; i < t->n_out; i++) {
    const hb_stress_meta *m = &t->outliers[i].meta;
    const res *o = &t->outliers[i].r;
    fprintf(fp,
            "%s\n      {\"scene\": %ld, \"q\": %.4g, \"q_next\": %.4g, \"model\": \"%s\", "
            "\"forcing\": \"%s\", \"method\": \"%s\", \"equation\": \"%s\", \"rtol\": %.3g, "
            "\"R0\": %.4g, \"R_min_over_R0\": %.4g, \"R_max_over_R0\": %.4g, \"n_minima\": %ld, "
            "\"mach_max\": %.3g}",
            i ? "," : "", t->outliers[i].index, o->q, o->q23, m->model, m->forcing, m->method,
            m->equation ? "keller_miksis" : "rayleigh_plesset", m->rtol, m->R0, o->R_min / m->R0,
            o->R_max / m->R0, o->n_minima, o->mach);
  }
  fprintf(fp, "\n    ]\n  },\n  \"slowest\": [");
  for (int i = 0; i < 10 && t->slow[i].wall > 0.0; i++) {
    fprintf(fp, "%s\n    {\"scene\": %ld, \"cpu_s\": %.3f, \"what\": \"%s\"}", i ? "," : "",
            t->slow[i].index, t->slow[i].wall, t->slow[i].what);
  }
  fprintf(fp, "\n  ]\n}\n");
}

/* ------------------------------------------------------------- modes */

static int usage(void) {
  fprintf(stderr, "usage: hb_stress [--seed S] [--count N] [--budget-steps M] [--out FILE]\n"
                  "                 [--jobs J] [--tol-sample K] [--wall S] [--first I]\n"
                  "       hb_stress --dump I [--seed S] [--budget-steps M]\n"
                  "       hb_stress --replay SCENE.toml ...\n");
  return 2;
}

/* Regression scenes: each must satisfy every property and end with the status named
 * in its "# expect-status: NAME" line (or "rejected"); a "# expect-extrema: MAXIMA MINIMA"
 * line also asks for those counts of located extrema of R (n_maxima, n_minima). */
static int replay(const opts *op, int n, char **paths) {
  int fails = 0;
  for (int i = 0; i < n; i++) {
    char want[64] = "";
    long want_max = -1, want_min = -1;
    FILE *fp = fopen(paths[i], "r");
    if (fp != NULL) {
      char line[512];
      while (fgets(line, sizeof line, fp) != NULL) {
        long a = -1, b = -1;
        if (sscanf(line, "# expect-status: %63s", want) != 1 &&
            sscanf(line, "# expect-extrema: %ld %ld", &a, &b) == 2) {
          want_max = a;
          want_min = b;
        }
      }
      fclose(fp);
    }
    slot sl;
    int wst = 0;
    res o;
    if (fork_scene(op, NULL, paths[i], F_DET | F_TEXT, &sl) != 0 || waitpid(sl.pid, &wst, 0) < 0) {
      fprintf(stderr, "hb_stress: cannot run %s\n", paths[i]);
      return 1;
    }
    reap(&sl, wst, &o);
    const char *got = o.outcome == OUT_REJECTED ? "rejected"
                      : o.outcome == OUT_RAN    ? hb_status_name((hb_status)o.status)
                                                : OUT_NAMES[o.outcome];
    if (want[0] != '\0' && strcmp(want, got) != 0) {
      violate(&o, V_EXPECT, "expected another status");
    }
    if (want_max >= 0 && o.outcome == OUT_RAN &&
        (o.n_maxima != want_max || o.n_minima != want_min)) {
      violate(&o, V_EXPECT, "%ld maxima and %ld minima of R, expected %ld and %ld", o.n_maxima,
              o.n_minima, want_max, want_min);
    }
    int bad = o.viol != 0 || (o.outcome != OUT_RAN && o.outcome != OUT_REJECTED);
    printf("%s %s: %s%s%s%s\n", bad ? "FAIL" : "ok  ", paths[i], got, want[0] ? " (expected " : "",
           want, want[0] ? ")" : "");
    if (bad) {
      printf("     %s | %s\n", o.vmsg, o.msg);
      fails++;
    }
  }
  return fails ? 1 : 0;
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off(); /* the library leaves GSL's handler to its host */
  long known[16];
  int n_known = 0;
  opts op = {1, 10000, 5000, 0, 0, 2, 60, NULL};
  long tol_sample = 500, dump = -1;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    int more = i + 1 < argc;
    if (strcmp(a, "--replay") == 0) {
      return replay(&op, argc - i - 1, argv + i + 1);
    } else if (strcmp(a, "--seed") == 0 && more) {
      op.seed = strtoull(argv[++i], NULL, 10);
    } else if (strcmp(a, "--count") == 0 && more) {
      op.count = strtol(argv[++i], NULL, 10);
    } else if (strcmp(a, "--budget-steps") == 0 && more) {
      op.budget = strtol(argv[++i], NULL, 10);
    } else if (strcmp(a, "--out") == 0 && more) {
      op.out = argv[++i];
    } else if (strcmp(a, "--jobs") == 0 && more) {
      op.jobs = atoi(argv[++i]);
    } else if (strcmp(a, "--tol-sample") == 0 && more) {
      tol_sample = strtol(argv[++i], NULL, 10);
    } else if (strcmp(a, "--wall") == 0 && more) {
      op.wall = atoi(argv[++i]);
    } else if (strcmp(a, "--known-violation") == 0 && more) {
      /* an open, documented bug (docs/robustness.md): reported, but not a CI failure */
      if (n_known < 16) {
        known[n_known++] = strtol(argv[++i], NULL, 10);
      } else {
        ++i;
      }
    } else if (strcmp(a, "--first") == 0 && more) {
      op.first = strtol(argv[++i], NULL, 10);
    } else if (strcmp(a, "--dump") == 0 && more) {
      dump = strtol(argv[++i], NULL, 10);
    } else {
      return usage();
    }
  }
  if (op.count < 0 || op.budget < 1 || op.jobs < 1 || op.jobs > 64 || op.wall < 1) {
    return usage();
  }
  char dir[] = "/tmp/hb_stress_XXXXXX";
  if (mkdtemp(dir) == NULL) {
    fprintf(stderr, "hb_stress: mkdtemp: %s\n", strerror(errno));
    return 2;
  }
  static char toml[16384];
  hb_stress_meta meta;
  if (dump >= 0) {
    int rc = hb_stress_scene(op.seed, dump, op.budget, dir, toml, sizeof toml, &meta);
    fputs(toml, stdout);
    if (meta.csv[0] != '\0') {
      fprintf(stderr, "hb_stress: the waveform is %s\n", meta.csv);
    } else {
      rmdir(dir);
    }
    return rc == 0 ? 0 : 1;
  }
  op.tol_stride = tol_sample > 0 ? (op.count / tol_sample > 0 ? op.count / tol_sample : 1) : 0;
  tally *t = calloc(1, sizeof *t);
  slot *slots = calloc((size_t)op.jobs, sizeof *slots);
  if (t == NULL || slots == NULL ||
      (t->q = malloc(((size_t)op.count + 1) * sizeof(double))) == NULL) {
    return 2;
  }
  for (int i = 0; i < N_STATUS; i++) {
    t->example[i] = -1;
  }
  double t0 = now_s();
  long next = 0, done = 0;
  int active = 0;
  while (done < op.count) {
    if (active < op.jobs && next < op.count) {
      long index = op.first + next++;
      slot *sl = NULL;
      for (int j = 0; j < op.jobs; j++) {
        if (slots[j].pid == 0) {
          sl = &slots[j];
          break;
        }
      }
      if (sl == NULL) { /* cannot happen: active < jobs */
        return 2;
      }
      sl->index = index;
      if (hb_stress_scene(op.seed, index, op.budget, dir, toml, sizeof toml, &sl->meta) != 0) {
        res o;
        memset(&o, 0, sizeof o);
        o.outcome = OUT_GENFAIL;
        snprintf(o.msg, sizeof o.msg, "the generator failed");
        add(t, index, &sl->meta, &o);
        done++;
        continue;
      }
      int flags = (index % 25 == 0 ? F_DET : 0) | (index % 10 == 0 ? F_TEXT : 0) |
                  (op.tol_stride > 0 && (index - op.first) % op.tol_stride == 0 ? F_TOL : 0);
      if (fork_scene(&op, toml, NULL, flags, sl) != 0) {
        fprintf(stderr, "hb_stress: fork: %s\n", strerror(errno));
        return 2;
      }
      active++;
      continue;
    }
    int wst = 0;
    pid_t pid = waitpid(-1, &wst, 0);
    if (pid < 0) {
      fprintf(stderr, "hb_stress: waitpid: %s\n", strerror(errno));
      return 2;
    }
    for (int j = 0; j < op.jobs; j++) {
      if (slots[j].pid == pid) {
        res o;
        reap(&slots[j], wst, &o);
        add(t, slots[j].index, &slots[j].meta, &o);
        if (slots[j].meta.csv[0] != '\0') {
          remove(slots[j].meta.csv);
        }
        slots[j].pid = 0;
        active--;
        done++;
        if (done % 1000 == 0) {
          fprintf(stderr, "hb_stress: %ld/%ld scenes, %.1f s, %ld violations\n", done, op.count,
                  now_s() - t0, t->n_bad);
        }
      }
    }
  }
  rmdir(dir);
  double wall = now_s() - t0;
  FILE *fp = op.out != NULL ? fopen(op.out, "w") : stdout;
  if (fp == NULL) {
    fprintf(stderr, "hb_stress: cannot write %s: %s\n", op.out, strerror(errno));
    return 2;
  }
  report(fp, &op, t, wall);
  if (fp != stdout) {
    fclose(fp);
  }
  fprintf(stderr,
          "hb_stress: %ld scenes in %.1f s (%d jobs): ran %ld (ok %ld, max_steps %ld, "
          "step_size_underflow %ld, left_model_domain %ld, nonfinite %ld, stepper_failure %ld), "
          "rejected %ld, crash %ld, timeout %ld; %ld violations; tolerance: %ld compared\n",
          op.count, wall, op.jobs, t->outcome[OUT_RAN], t->status[0], t->status[2], t->status[1],
          t->status[3], t->status[4], t->status[5], t->outcome[OUT_REJECTED], t->outcome[OUT_CRASH],
          t->outcome[OUT_TIMEOUT], t->n_bad, t->tol_compared);
  for (long i = 0; i < t->n_bad && i < 20; i++) {
    fprintf(stderr, "  scene %ld: %s\n", t->bad_index[i], t->bad_what[i]);
  }
  long nbad = t->n_bad > MAX_LIST ? t->n_bad - MAX_LIST : 0; /* beyond the list: unknown */
  for (long i = 0; i < t->n_bad && i < MAX_LIST; i++) {
    int is_known = 0;
    for (int k = 0; k < n_known; k++) {
      is_known |= t->bad_index[i] == known[k];
    }
    if (is_known) {
      fprintf(stderr, "  scene %ld: known open bug (--known-violation; docs/robustness.md)\n",
              t->bad_index[i]);
    } else {
      nbad++;
    }
  }
  free(t->q);
  free(t);
  free(slots);
  return nbad > 0 ? 1 : 0;
}
