/*
 * compiled_main.c — main() and the options of every specialised solver (`hyperbubble
 * compile`); the generated translation unit only holds its RHS and the instantiated loop and
 * calls hb_compiled_main with them (hb_compiled.h, hb_compile_driver.h).
 *
 *   NAME [SCENE.toml] [--set K=V ...] [--summary FILE] [--repeat N] [--method M]
 *        [--check-rhs N] [--time-rhs N] [--map K1=lo:hi:n --map K2=lo:hi:n
 *        [--map-out FILE.csv] [--threads T] [--probe P]]
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "hb_compile.h"
#include "hb_compiled.h"
#include "hb_events.h"

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void usage(FILE *fp, const char *argv0, const hb_compiled_solver *S) {
  fprintf(fp,
          "usage: %s [SCENE.toml] [--set K=V ...] [--summary FILE] [--repeat N] [--method M]\n"
          "          [--check-rhs N] [--time-rhs N] [--map K1=lo:hi:n --map K2=lo:hi:n\n"
          "          [--map-out FILE.csv] [--threads T]]\n"
          "Specialised solver for %s (model %s, %s, forcing %s; free: ",
          argv0, S->scene_path, S->model_name, S->equation, S->forcing);
  for (int i = 0; S->free_keys[i] != NULL; i++) {
    fprintf(fp, "%s%s", i ? ", " : "", S->free_keys[i]);
  }
  fprintf(fp, "%s).\nMethods:", S->free_keys[0] ? "" : "none");
  for (int i = 0; S->methods[i] != NULL; i++)
    fprintf(fp, " %s", S->methods[i]);
  fprintf(fp,
          " (default %s).\nOutput: the summary JSON of `hyperbubble run`.  --check-rhs N compares\n"
          "this RHS (a thermal scene: its wall equation) with the runtime's at N random states\n"
          "(worst error in ulps of the largest term; exit 1 above 16).\n",
          S->default_method);
}

/* A thermal scene's wall equation (S->wall) against the runtime's km_wall at n random states:
 * x log-uniform in the model's domain within [0.05, 20], v in [-20, 20], p_B log-uniform in
 * [1e-3, 1e3], dp_B/dtau in [-1e4, 1e4], tau in [0, tau_end]; Rddot's error in ulps of the
 * largest term (as hb_cs_compare_rhs).  *n_same counts the bit-identical ones. */
static double compare_wall(const hb_compiled_solver *S, const hb_config *cfg, hb_forcing *forcing,
                           hb_cs_params *F, int n, int *n_ok, int *n_same) {
  hb_rhs_ctx c;
  hb_rhs_setup(&c, cfg, forcing);
  const double lo = log(fmax(c.L_min * 1.0001, 0.05)), hi = log(fmin(c.L_max / 1.0001, 20.0));
  const double tau_end = cfg->t_end / c.tscale;
  unsigned long long seed = 12345u;
  double worst = 0.0;
  *n_ok = *n_same = 0;
  for (int i = 0; i < n; i++) {
    const double x = exp(lo + (hi - lo) * hb_cs_uniform(&seed));
    const double v = 40.0 * hb_cs_uniform(&seed) - 20.0;
    const double pB = exp(log(1e-3) + log(1e6) * hb_cs_uniform(&seed));
    const double dpB = 2e4 * hb_cs_uniform(&seed) - 1e4;
    const double tau = tau_end * hb_cs_uniform(&seed);
    double lg, ls, scale;
    const double rg = hb_rhs_wall(&c, tau, x, v, pB, dpB, &lg, &scale);
    const double rs = S->wall(tau, x, v, pB, dpB, &ls, F);
    if (!isfinite(rg / lg) || !(lg > 0.0))
      continue;
    (*n_ok)++;
    const double dg = rg / lg, ds = rs / ls;
    *n_same += memcmp(&dg, &ds, sizeof dg) == 0 && memcmp(&lg, &ls, sizeof lg) == 0;
    const double ulp = scale / lg * 0x1.0p-52;
    const double e = fabs(ds - dg) / (ulp > 0.0 ? ulp : 0x1.0p-1074);
    worst = isfinite(ds) && e <= worst ? worst : isfinite(ds) ? e : HUGE_VAL;
  }
  return worst;
}

/* The timing loops' states (--time-rhs): 1024 rows of x in [0.5, 2], v in [-2, 2], with `wall`
 * p_B in [0.1, 10] and dp_B/dtau in [-10, 10], and tau in [0, tau(t_end)] in column 4, drawn
 * in that order; the runtime's context into *c.  NULL where out of memory. */
static double (*timing_states(hb_rhs_ctx *c, const hb_config *cfg, hb_forcing *forcing,
                              int wall))[5] {
  double(*ys)[5] = malloc(1024 * sizeof *ys);
  if (ys == NULL) {
    return NULL;
  }
  unsigned long long seed = 99u;
  hb_rhs_setup(c, cfg, forcing);
  const double tau_end = cfg->t_end / c->tscale;
  for (int i = 0; i < 1024; i++) {
    ys[i][0] = 0.5 + 1.5 * hb_cs_uniform(&seed);
    ys[i][1] = 4.0 * hb_cs_uniform(&seed) - 2.0;
    if (wall) {
      ys[i][2] = 0.1 + 9.9 * hb_cs_uniform(&seed);
      ys[i][3] = 20.0 * hb_cs_uniform(&seed) - 10.0;
    }
    ys[i][4] = tau_end * hb_cs_uniform(&seed);
  }
  return ys;
}

/* --time-rhs N: ns per evaluation of the generic (hb_rhs, through a pointer) and of this
 * specialised RHS, over 1024 states along x in [0.5, 2], v in [-2, 2] (min of 5 passes). */
static int time_rhs(const hb_compiled_solver *S, const hb_config *cfg, hb_forcing *forcing,
                    hb_cs_params *F, long n) {
  hb_rhs_ctx c;
  double(*ys)[5] = timing_states(&c, cfg, forcing, 0);
  if (ys == NULL) {
    return 2;
  }
  int (*volatile generic)(double, const double *, double *, void *) = hb_rhs;
  int (*volatile special)(double, const double *, double *, void *) = S->rhs;
  double best_g = HUGE_VAL, best_s = HUGE_VAL, sink = 0.0;
  for (int pass = 0; pass < 5; pass++) {
    double dy[2];
    double t0 = now_s();
    for (long k = 0; k < n; k++) {
      generic(ys[k & 1023][4], ys[k & 1023], dy, &c);
      sink += dy[1];
    }
    double t1 = now_s();
    for (long k = 0; k < n; k++) {
      special(ys[k & 1023][4], ys[k & 1023], dy, F);
      sink += dy[1];
    }
    double t2 = now_s();
    best_g = fmin(best_g, (t1 - t0) / (double)n * 1e9);
    best_s = fmin(best_s, (t2 - t1) / (double)n * 1e9);
  }
  printf("{\"evaluations\": %ld, \"ns_generic\": %.4g, \"ns_specialised\": %.4g, \"sink\": %.3g}\n",
         n, best_g, best_s, sink);
  free(ys);
  return 0;
}

/* --time-rhs N of a thermal scene: ns per evaluation of the runtime's wall equation (km_wall,
 * through hb_rhs_wall) and of this specialised one, as time_rhs (p_B in [0.1, 10], dp_B/dtau in
 * [-10, 10]).  The field's right-hand side around them is the library's either way. */
static int time_wall(const hb_compiled_solver *S, const hb_config *cfg, hb_forcing *forcing,
                     hb_cs_params *F, long n) {
  hb_rhs_ctx c;
  double(*ys)[5] = timing_states(&c, cfg, forcing, 1);
  if (ys == NULL) {
    return 2;
  }
  double (*volatile generic)(const hb_rhs_ctx *, double, double, double, double, double, double *,
                             double *) = hb_rhs_wall;
  hb_cs_wall_fn volatile special = S->wall;
  double best_g = HUGE_VAL, best_s = HUGE_VAL, sink = 0.0;
  for (int pass = 0; pass < 5; pass++) {
    double lhs;
    double t0 = now_s();
    for (long k = 0; k < n; k++) {
      const double *y = ys[k & 1023];
      sink += generic(&c, y[4], y[0], y[1], y[2], y[3], &lhs, NULL) / lhs;
    }
    double t1 = now_s();
    for (long k = 0; k < n; k++) {
      const double *y = ys[k & 1023];
      sink += special(y[4], y[0], y[1], y[2], y[3], &lhs, F) / lhs;
    }
    double t2 = now_s();
    best_g = fmin(best_g, (t1 - t0) / (double)n * 1e9);
    best_s = fmin(best_s, (t2 - t1) / (double)n * 1e9);
  }
  printf("{\"evaluations\": %ld, \"ns_generic\": %.4g, \"ns_specialised\": %.4g, \"sink\": %.3g, "
         "\"equation\": \"wall\"}\n",
         n, best_g, best_s, sink);
  free(ys);
  return 0;
}

/* --map: a log-spaced grid over two free keys, on --threads threads, with the amplitude of
 * `--measure amplitude` (hb_amplitude, hb_events.h: the mean of (R_max,i - R0)/R0 over the
 * maxima of the latter half of the run).  With --probe P > 0 (the default) every step's
 * Rdot is root-isolated on its dense output, unscreened (hb_ev.isolate_all). */
typedef struct {
  const hb_compiled_solver *S;
  const char *path;
  char *const *sets;
  int nset;
  char key[2][256];
  double lo[2], hi[2];
  int n[2];
  const char *method;
  double *amp;
  int *status;
  int thread, nthreads;
  int isolate_all;
} map_job;

static double axis_value(const map_job *J, int k, int i) {
  const double f = J->n[k] > 1 ? (double)i / (J->n[k] - 1) : 0.0;
  return J->lo[k] * pow(J->hi[k] / J->lo[k], f);
}

static void *map_worker(void *vp) {
  map_job *J = vp;
  char err[1024], buf[320];
  hb_scene *scene = NULL;
  const int total = J->n[0] * J->n[1];
  int bad_base = hb_scene_load(J->path, &scene, err, sizeof err) != 0;
  for (int i = 0; !bad_base && i < J->nset; i++) {
    bad_base = hb_scene_set(scene, J->sets[i], err, sizeof err) != 0;
  }
  for (int idx = J->thread; idx < total; idx += J->nthreads) {
    const int ij[2] = {idx / J->n[1], idx % J->n[1]};
    int bad = bad_base;
    for (int k = 0; k < 2 && !bad; k++) {
      snprintf(buf, sizeof buf, "%s=%.17g", J->key[k], axis_value(J, k, ij[k]));
      bad = hb_scene_set(scene, buf, err, sizeof err) != 0;
    }
    hb_summary sum;
    hb_amplitude acc;
    if (!bad) {
      hb_amplitude_init(&acc, hb_scene_config(scene));
      bad = J->S->solve(scene, J->method, 1, NULL, hb_amplitude_add, &acc, J->isolate_all, &sum,
                        err, sizeof err) != HB_KERNEL_SOLVED;
    }
    if (bad) {
      J->status[idx] = -1;
      J->amp[idx] = NAN;
      continue;
    }
    hb_amplitude_value(&acc, &J->amp[idx]);
    J->status[idx] = (int)sum.status;
  }
  hb_scene_free(scene);
  return NULL;
}

static int parse_axis(const char *spec, map_job *J, int k) {
  const char *eq = strchr(spec, '=');
  if (eq == NULL || (size_t)(eq - spec) >= sizeof J->key[0]) {
    return -1;
  }
  memcpy(J->key[k], spec, (size_t)(eq - spec));
  J->key[k][eq - spec] = '\0';
  return sscanf(eq + 1, "%lf:%lf:%d", &J->lo[k], &J->hi[k], &J->n[k]) == 3 && J->n[k] > 0 &&
                 J->lo[k] > 0 && J->hi[k] > 0
             ? 0
             : -1;
}

/* Close an output (fp may be stdout, which is only flushed): 0, or 2 with "cannot write PATH:
 * reason" on stderr, as the hyperbubble CLI reports it. */
static int close_out(FILE *fp, const char *argv0, const char *path) {
  errno = 0;
  int bad = fflush(fp) != 0;
  int err = errno;
  bad |= ferror(fp) != 0;
  if (fp != stdout) {
    errno = 0;
    if (fclose(fp) != 0 && !bad) {
      bad = 1;
      err = errno;
    }
  }
  if (bad) {
    fprintf(stderr, "%s: cannot write %s: %s\n", argv0, path, strerror(err ? err : EIO));
    return 2;
  }
  return 0;
}

static int run_map(const hb_compiled_solver *S, const char *path, char **sets, int nset,
                   const char *axes[2], const char *out, int nthreads, const char *method,
                   int probe) {
  map_job base;
  memset(&base, 0, sizeof base);
  if (parse_axis(axes[0], &base, 0) != 0 || parse_axis(axes[1], &base, 1) != 0) {
    fprintf(stderr, "--map KEY=lo:hi:n (twice)\n");
    return 2;
  }
  base.S = S;
  base.path = path;
  base.sets = sets;
  base.nset = nset;
  base.method = method;
  base.isolate_all = probe > 0;
  const int total = base.n[0] * base.n[1];
  base.amp = calloc((size_t)total, sizeof(double));
  base.status = calloc((size_t)total, sizeof(int));
  map_job *jobs = calloc(64, sizeof *jobs);
  pthread_t th[64];
  if (base.amp == NULL || base.status == NULL || jobs == NULL) {
    free(base.amp);
    free(base.status);
    free(jobs);
    fprintf(stderr, "hbs: out of memory\n");
    return 2;
  }
  if (nthreads < 1 || nthreads > 64) {
    nthreads = 1;
  }
  const double t0 = now_s();
  int started = 0;
  for (int t = 0; t < nthreads; t++) {
    jobs[t] = base;
    jobs[t].thread = t;
    jobs[t].nthreads = nthreads;
    if (pthread_create(&th[t], NULL, map_worker, &jobs[t]) != 0) {
      break;
    }
    started++;
  }
  for (int t = 0; t < started; t++) {
    pthread_join(th[t], NULL);
  }
  if (started < nthreads) { /* the rest of the grid on this thread */
    for (int t = started; t < nthreads; t++) {
      map_worker(&jobs[t]);
    }
  }
  const double wall = now_s() - t0;
  int nbad = 0, wrc = 0;
  FILE *fp = out ? fopen(out, "w") : NULL;
  if (out != NULL && fp == NULL) {
    fprintf(stderr, "hbs: cannot write %s: %s\n", out, strerror(errno));
    wrc = 2;
  }
  if (fp) {
    fprintf(fp, "%s,%s,amplitude,status\n", base.key[0], base.key[1]);
  }
  for (int idx = 0; idx < total; idx++) {
    const int i = idx / base.n[1], j = idx % base.n[1];
    nbad += base.status[idx] != 0;
    if (fp) {
      fprintf(fp, "%.17g,%.17g,%.17g,%d\n", axis_value(&base, 0, i), axis_value(&base, 1, j),
              base.amp[idx], base.status[idx]);
    }
  }
  if (fp && close_out(fp, "hbs", out) != 0) {
    wrc = 2;
  }
  printf(
      "{\"points\": %d, \"failed\": %d, \"threads\": %d, \"wall_s\": %.6g, \"method\": \"%s\"}\n",
      total, nbad, nthreads, wall, method);
  free(base.amp);
  free(base.status);
  free(jobs);
  return wrc ? wrc : nbad ? 1 : 0;
}

static int known_method(const hb_compiled_solver *S, const char *m) {
  for (int i = 0; S->methods[i] != NULL; i++) {
    if (strcmp(S->methods[i], m) == 0) {
      return 1;
    }
  }
  return 0;
}

/* --check-rhs / --time-rhs / one solve of the loaded scene; the exit status */
static int run_scene(const hb_compiled_solver *S, const char *argv0, hb_scene *scene,
                     const char *method, const char *summary, long repeat, long check,
                     long time_n) {
  char err[1024];
  const hb_config *cfg = hb_scene_config(scene);
  if (check > 0 || time_n > 0) {
    hb_forcing *forcing = NULL;
    if (hb_cs_forcing_open(scene, &forcing) != 0) {
      fprintf(stderr, "%s: the forcing could not be set up\n", argv0);
      return 2;
    }
    hb_cs_params F;
    hb_cs_params_fill(&F, cfg, forcing);
    int rc = S->check_scene(cfg, F.g, err, sizeof err);
    if (rc != 0) {
      fprintf(stderr, "%s: %s\n", argv0, err);
    } else if (S->wall != NULL && time_n > 0) {
      rc = time_wall(S, cfg, forcing, &F, time_n);
    } else if (time_n > 0) {
      rc = time_rhs(S, cfg, forcing, &F, time_n);
    } else if (S->wall != NULL) {
      int n_ok = 0, n_same = 0;
      double worst = compare_wall(S, cfg, forcing, &F, (int)check, &n_ok, &n_same);
      printf("{\"states\": %ld, \"accepted\": %d, \"bit_identical\": %d, \"worst_ulps\": %.3g, "
             "\"equation\": \"wall\"}\n",
             check, n_ok, n_same, worst);
      rc = (worst <= 16.0 && n_ok > 0) ? 0 : 1;
    } else {
      int n_ok = 0, n_mis = 0;
      double worst = hb_cs_compare_rhs(cfg, forcing, S->rhs, &F, (int)check, 12345u, &n_ok, &n_mis);
      printf("{\"states\": %ld, \"accepted\": %d, \"mismatched\": %d, \"worst_ulps\": %.3g}\n",
             check, n_ok, n_mis, worst);
      rc = (worst <= 16.0 && n_mis == 0 && n_ok > 0) ? 0 : 1;
    }
    hb_cs_forcing_close(forcing);
    return rc;
  }
  hb_summary sum;
  double best = -1.0;
  int krc = S->solve(scene, method, repeat, &best, NULL, NULL, 0, &sum, err, sizeof err);
  if (krc != HB_KERNEL_SOLVED) {
    fprintf(stderr, "%s: %s\n", argv0, err);
    return 2;
  }
  int rc = 0;
  FILE *fp = summary != NULL ? fopen(summary, "w") : stdout;
  if (fp == NULL) {
    fprintf(stderr, "%s: cannot write %s: %s\n", argv0, summary, strerror(errno));
    rc = 2;
  } else {
    hb_summary_write_json_data(fp, scene, &sum, method, 1, repeat > 1 ? best : -1.0);
    if (fp != stdout && close_out(fp, argv0, summary) != 0) {
      rc = 2;
    }
  }
  if (rc == 0 && sum.status != HB_STATUS_OK) {
    fprintf(stderr, "%s: run ended with status %s: %s\n", argv0, hb_status_name(sum.status),
            sum.message);
    rc = 1;
  }
  return rc;
}

int hb_compiled_main(int argc, char **argv, const hb_compiled_solver *S) {
  if (S == NULL || S->abi != HB_COMPILED_ABI) {
    fprintf(stderr, "%s: built against another libhyperbubble (compiled-solver ABI)\n", argv[0]);
    return 2;
  }
  gsl_set_error_handler_off();
  const char *scene_path = S->scene_path, *summary = NULL, *method = S->default_method;
  char *sets[64];
  int nset = 0;
  long repeat = 1, check = 0, time_n = 0;
  const char *axes[2] = {NULL, NULL}, *map_out = NULL;
  int nthreads = 1, probe = 7;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    const int more = i + 1 < argc;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      usage(stdout, argv[0], S);
      return 0;
    } else if (strcmp(a, "--set") == 0 && more && nset < 64) {
      sets[nset++] = argv[++i];
    } else if (strcmp(a, "--summary") == 0 && more) {
      summary = argv[++i];
    } else if (strcmp(a, "--method") == 0 && more) {
      method = argv[++i];
    } else if (strcmp(a, "--map") == 0 && more) {
      axes[axes[0] != NULL] = argv[++i];
    } else if (strcmp(a, "--map-out") == 0 && more) {
      map_out = argv[++i];
    } else if ((strcmp(a, "--repeat") == 0 || strcmp(a, "--check-rhs") == 0 ||
                strcmp(a, "--time-rhs") == 0 || strcmp(a, "--threads") == 0 ||
                strcmp(a, "--probe") == 0) &&
               more) {
      /* every integer option: digits only, in its range (atoi took "7x" as 7, "-1" and
       * "1e9" as nonsense) */
      const long lo = strcmp(a, "--probe") == 0 ? 0 : 1;
      const long hi = strcmp(a, "--threads") == 0 ? 1024
                      : strcmp(a, "--probe") == 0 ? 64
                                                  : 100000000L;
      char *end;
      errno = 0;
      long n = strtol(argv[++i], &end, 10);
      if (end == argv[i] || *end != '\0' || errno != 0 || n < lo || n > hi) {
        fprintf(stderr, "%s: %s needs an integer in [%ld, %ld], not '%s'\n", argv[0], a, lo, hi,
                argv[i]);
        return 2;
      }
      if (strcmp(a, "--repeat") == 0)
        repeat = n;
      else if (strcmp(a, "--check-rhs") == 0)
        check = n;
      else if (strcmp(a, "--time-rhs") == 0)
        time_n = n;
      else if (strcmp(a, "--threads") == 0)
        nthreads = (int)n;
      else
        probe = (int)n;
    } else if (a[0] == '-') {
      fprintf(stderr, "%s: unknown option or missing value: %s\n", argv[0], a);
      usage(stderr, argv[0], S);
      return 2;
    } else {
      scene_path = a;
    }
  }
  if (!known_method(S, method)) {
    fprintf(stderr, "%s: unknown method %s (", argv[0], method);
    for (int i = 0; S->methods[i] != NULL; i++)
      fprintf(stderr, "%s%s", i ? " " : "", S->methods[i]);
    fprintf(stderr, ")\n");
    return 2;
  }
  char err[1024];
  hb_scene *scene = NULL;
  if (hb_scene_load(scene_path, &scene, err, sizeof err) != 0) {
    fprintf(stderr, "%s: %s\n", argv[0], err);
    return 2;
  }
  for (int i = 0; i < nset; i++) {
    if (hb_scene_set(scene, sets[i], err, sizeof err) != 0) {
      fprintf(stderr, "%s: %s\n", argv[0], err);
      hb_scene_free(scene);
      return 2;
    }
  }
  int rc;
  if (axes[1] != NULL) {
    rc = run_map(S, scene_path, sets, nset, axes, map_out, nthreads, method, probe);
  } else {
    rc = run_scene(S, argv[0], scene, method, summary, repeat, check, time_n);
  }
  hb_scene_free(scene);
  if (close_out(stdout, argv[0], "standard output") != 0) {
    rc = 2;
  }
  return rc;
}
