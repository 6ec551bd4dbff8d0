/* cli_run.c — `hyperbubble run SCENE.toml [options]`. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "cli_output.h"
#include "fit_core.h"
#include "hyperbubble.h"

#define MAX_SETS 64
#define MAX_SENS 16 /* hb_sensitivities' limit */

static void run_help(FILE *fp) {
  fprintf(fp,
          "usage: hyperbubble run SCENE.toml [-o series.csv] [--summary summary.json]\n"
          "                       [--set section.key=value ...] [--profiles profiles.csv]\n"
          "                       [--plot run.png] [--repeat N] [--sensitivities KEY,...]\n\n"
          "Solves the scene (docs/scene-format.md) and writes the summary as JSON to\n"
          "stdout, or to --summary FILE.  Options:\n"
          "  -o FILE           time series CSV (t_s,R_m,Rdot_m_per_s,...): at output.times\n"
          "                    or output.interval if the scene has them, else at every step\n"
          "  --summary FILE    summary JSON to FILE instead of stdout\n"
          "  --set K=V         override a scene key, e.g. --set forcing.amplitude=5e6\n"
          "  --profiles FILE   radial stress/strain profiles at profiles.times (CSV)\n"
          "  --plot FILE.png   R/R0 and Rdot/U against t/t* with the located extrema, written\n"
          "                    to exactly FILE; its extension picks the format: .png .pdf .svg\n"
          "                    .eps .ps (needs Python 3 with matplotlib:\n"
          "                    apt-get install python3-matplotlib)\n"
          "  --repeat N        solve N times in this process; adds time_per_solve_s (minimum)\n"
          "  --sensitivities KEY,...  (with -o) adds to the series, at its times, the exact\n"
          "                    derivative of R by each key from the forward sensitivity\n"
          "                    equations (docs/fitting.md, \"Experimental design\"): a column\n"
          "                    dR_dln_KEY (m, per ln theta) where the scene's value is > 0,\n"
          "                    else dR_d_KEY (m per the key's SI unit).  Keys: model\n"
          "                    parameters, medium.viscosity, bubble.radius, ... (those with a\n"
          "                    forward sensitivity); solved with the scene's src/rk method, or\n"
          "                    dop853 in place of an explicit GSL one, at its rtol and atol\n"
          "No output may be the scene or the table it reads; each file is replaced only once it\n"
          "is completely written (docs/scene-format.md, \"Output files\").\n"
          "Exit status: 0 ok, 1 the run ended with a failure status (summary still written),\n"
          "2 bad arguments, invalid scene or a file that could not be written.\n");
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int write_file(const char *path, const hb_solver *s, int (*fn)(const hb_solver *, FILE *)) {
  hb_out o;
  if (hb_out_open(&o, path) != 0) {
    return 2;
  }
  fn(s, o.fp); /* a failed write sets the stream's error flag, which hb_out_close reports */
  return hb_out_close(&o);
}

static int write_summary(const char *path, const hb_solver *s, double best) {
  hb_out o;
  if (hb_out_open(&o, path) != 0) {
    return 2;
  }
  hb_summary_write_json(s, o.fp, best);
  return hb_out_close(&o);
}

static int write_events(const hb_solver *s, FILE *fp) {
  fprintf(fp, "t_s,R_m,kind\n");
  const hb_event *e = hb_solver_events(s);
  for (size_t i = 0; i < hb_solver_event_count(s); i++) {
    fprintf(fp, "%.17g,%.17g,%s\n", e[i].t, e[i].R, e[i].kind == HB_EVENT_MIN ? "min" : "max");
  }
  return ferror(fp) ? 1 : 0;
}

static const char *plot_script(void) {
  const char *env = getenv("HB_PLOT_SCRIPT");
  if (env != NULL && env[0] != '\0') {
    return env;
  }
  if (access(HB_PLOT_SCRIPT_BUILD, R_OK) == 0) {
    return HB_PLOT_SCRIPT_BUILD;
  }
  return HB_PLOT_SCRIPT_INSTALL;
}

/* the plot script's inputs, in a private folder: nothing is written beside the plot */
static int plot_inputs(char *dir, size_t n, char *events, size_t ne, char *series, size_t ns) {
  const char *t = getenv("TMPDIR");
  snprintf(dir, n, "%s/hyperbubble-plot.XXXXXX", t != NULL && *t ? t : "/tmp");
  if (mkdtemp(dir) == NULL) {
    fprintf(stderr, "hyperbubble: cannot create a temporary folder %s: %s\n", dir, strerror(errno));
    return 2;
  }
  snprintf(events, ne, "%s/events.csv", dir);
  snprintf(series, ns, "%s/series.csv", dir);
  return 0;
}

static int plot(const hb_scene *scene, const hb_solver *s, const char *series_path,
                const char *events, const char *png) {
  const char *py = getenv("HB_PLOT_PYTHON");
  if (py == NULL || py[0] == '\0') {
    py = HB_PLOT_PYTHON;
  }
  if (py[0] == '\0') {
    fprintf(stderr, "hyperbubble: --plot needs Python 3 with matplotlib; install it with\n"
                    "  apt-get install python3-matplotlib\n"
                    "and reconfigure (or set HB_PLOT_PYTHON=/path/to/python3)\n");
    return 2;
  }
  if (write_file(events, s, write_events) != 0) {
    return 2;
  }
  hb_out o;
  const char *dot = strrchr(png, '.'); /* hb_cli_check_plot_path: there is one */
  if (hb_out_reserve(&o, png, dot != NULL ? dot : ".png") != 0) {
    return 2;
  }
  char ts[64], r0[64], u[64];
  snprintf(ts, sizeof ts, "%.17g", hb_scene_time_scale(scene));
  snprintf(r0, sizeof r0, "%.17g", hb_scene_config(scene)->radius);
  snprintf(u, sizeof u, "%.17g", hb_scene_velocity_scale(scene));
  const char *script = plot_script();
  char *args[] = {(char *)py,
                  (char *)script,
                  (char *)series_path,
                  (char *)events,
                  o.tmp,
                  ts,
                  r0,
                  u,
                  (char *)hb_scene_name(scene),
                  NULL};
  return hb_out_plot(&o, "hyperbubble", args);
}

/* --sensitivities KEY,...: the keys, each a numeric scene key with a forward sensitivity and
 * given once, and whether its column is per ln theta (the scene's value > 0).  0, or 2 with a
 * message naming the key. */
typedef struct sens_req {
  size_t n;
  char key[MAX_SENS][128];
  int ln[MAX_SENS];
  double value[MAX_SENS];
} sens_req;

static int parse_sensitivities(const char *list, const hb_scene *scene, sens_req *q) {
  memset(q, 0, sizeof *q);
  const char *s = list;
  for (;;) {
    const char *c = strchr(s, ',');
    size_t l = c != NULL ? (size_t)(c - s) : strlen(s);
    if (l == 0 || l >= sizeof q->key[0]) {
      fprintf(stderr,
              "hyperbubble run: --sensitivities %s: expected KEY,KEY,... (scene keys separated "
              "by commas, none empty)\n",
              list);
      return 2;
    }
    if (q->n == MAX_SENS) {
      fprintf(stderr, "hyperbubble run: --sensitivities: at most %d keys\n", MAX_SENS);
      return 2;
    }
    char *k = q->key[q->n];
    memcpy(k, s, l);
    k[l] = '\0';
    for (size_t i = 0; i < q->n; i++) {
      if (strcmp(q->key[i], k) == 0) {
        fprintf(stderr, "hyperbubble run: --sensitivities %s: the key is given twice\n", k);
        return 2;
      }
    }
    char unit[16], err[768];
    if (fit_scene_key(scene, "--sensitivities", k, &q->value[q->n], unit, sizeof unit, err,
                      sizeof err) != 0) {
      fprintf(stderr, "hyperbubble run: %s\n", err);
      return 2;
    }
    q->ln[q->n] = q->value[q->n] > 0.0;
    q->n++;
    if (c == NULL) {
      return 0;
    }
    s = c + 1;
  }
}

/* The scene of the sensitivity solve: the run's scene again (file and --set), on a src/rk pair
 * with dense output: the scene's own, or dop853 in place of an explicit GSL stepper (an
 * implicit one is left for hb_sensitivities to refuse: it would need second derivatives). */
static hb_scene *sens_scene(const char *path, int nset, char **sets) {
  hb_scene *s = NULL;
  if (hb_cli_load_scene(path, nset, sets, &s) != 0) {
    return NULL;
  }
  const char *m = hb_scene_config(s)->method;
  static const char *const explicit_gsl[] = {"rk2", "rk4", "rkf45", "rkck", "rk8pd"};
  for (size_t i = 0; m != NULL && i < sizeof explicit_gsl / sizeof explicit_gsl[0]; i++) {
    if (strcmp(m, explicit_gsl[i]) == 0) {
      char err[256];
      if (hb_scene_set(s, "solve.method=\"dop853\"", err, sizeof err) != 0) {
        fprintf(stderr, "hyperbubble run: --sensitivities: %s\n", err);
        hb_scene_free(s);
        return NULL;
      }
      break;
    }
  }
  return s;
}

/* hb_sensitivities' words for a key it cannot do, without the advice meant for `fit` */
static void sens_refusal(const char *msg) {
  const char *tail = strstr(msg, "; use --jacobian fd");
  int l = tail != NULL ? (int)(tail - msg) : (int)strlen(msg);
  fprintf(stderr, "hyperbubble run: --sensitivities: %.*s\n", l, msg);
}

/* Every key has a forward sensitivity in this scene (hb_sensitivities with no times only
 * checks).  0, or 2 with a message. */
static int check_sensitivities(const hb_scene *ss, const sens_req *q) {
  const char *keys[MAX_SENS];
  for (size_t k = 0; k < q->n; k++) {
    keys[k] = q->key[k];
  }
  char err[768];
  double R, Rdot, dR[MAX_SENS], t = 0.0;
  if (hb_sensitivities(ss, keys, q->n, &t, 0, &R, &Rdot, dR, NULL, err, sizeof err) != 0) {
    sens_refusal(err);
    return 2;
  }
  return 0;
}

/* The series CSV with the dR/dtheta columns at its times: the series as hb_series_write_csv
 * writes it, each line extended.  0; 1 when the sensitivity solve failed (nothing written);
 * 2 for a file that could not be written. */
static int write_series_sens(const char *path, const hb_solver *sol, const hb_scene *ss,
                             const sens_req *q) {
  const size_t n = hb_solver_series_length(sol), nk = q->n;
  const hb_sample *ser = hb_solver_series(sol);
  double *buf = malloc((3 * n + n * nk + 1) * sizeof *buf);
  char *text = NULL;
  size_t tlen = 0;
  FILE *mem = buf != NULL ? open_memstream(&text, &tlen) : NULL;
  if (mem == NULL) {
    free(buf);
    fprintf(stderr, "hyperbubble run: out of memory\n");
    return 2;
  }
  double *t = buf, *R = buf + n, *Rdot = buf + 2 * n, *dR = buf + 3 * n;
  for (size_t i = 0; i < n; i++) {
    t[i] = ser[i].t;
  }
  const char *keys[MAX_SENS];
  for (size_t k = 0; k < nk; k++) {
    keys[k] = q->key[k];
  }
  char err[768];
  int rc = hb_sensitivities(ss, keys, nk, t, n, R, Rdot, dR, NULL, err, sizeof err);
  hb_series_write_csv(sol, mem);
  fclose(mem);
  if (rc != 0) {
    fprintf(stderr, "hyperbubble run: --sensitivities: the sensitivity solve failed: %s%s\n", err,
            rc == 1 ? "; the series is not written" : "");
    free(text);
    free(buf);
    return rc == 1 ? 1 : 2;
  }
  hb_out o;
  rc = hb_out_open(&o, path);
  if (rc == 0) {
    size_t row = 0;
    for (char *line = text; line < text + tlen && *line != '\0';) {
      char *nl = strchr(line, '\n');
      size_t l = nl != NULL ? (size_t)(nl - line) : strlen(line);
      fwrite(line, 1, l, o.fp);
      for (size_t k = 0; k < nk; k++) {
        if (row == 0) {
          fprintf(o.fp, ",%s%s", q->ln[k] ? "dR_dln_" : "dR_d_", q->key[k]);
        } else if (row <= n) {
          double d = dR[(row - 1) * nk + k] * (q->ln[k] ? q->value[k] : 1.0);
          fprintf(o.fp, ",%.17g", d);
        }
      }
      fputc('\n', o.fp);
      row++;
      line += l + (nl != NULL);
    }
    rc = hb_out_close(&o);
  }
  free(text);
  free(buf);
  return rc != 0 ? 2 : 0;
}

int hb_cli_run(int argc, char **argv) {
  const char *scene_path = NULL, *series = NULL, *summary = NULL, *png = NULL, *profiles = NULL;
  const char *events = NULL, *sens = NULL;
  char *sets[MAX_SETS];
  int nset = 0;
  long repeat = 1;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    int more = i + 1 < argc;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      run_help(stdout);
      return 0;
    } else if (strcmp(a, "-o") == 0 && more) {
      series = argv[++i];
    } else if (strcmp(a, "--summary") == 0 && more) {
      summary = argv[++i];
    } else if (strcmp(a, "--plot") == 0 && more) {
      png = argv[++i];
    } else if (strcmp(a, "--events") == 0 && more) {
      events = argv[++i];
    } else if (strcmp(a, "--profiles") == 0 && more) {
      profiles = argv[++i];
    } else if (strcmp(a, "--sensitivities") == 0 && more) {
      sens = argv[++i];
    } else if (strcmp(a, "--set") == 0 && more) {
      if (nset == MAX_SETS) {
        fprintf(stderr, "hyperbubble run: at most %d --set options\n", MAX_SETS);
        return 2;
      }
      sets[nset++] = argv[++i];
    } else if (strcmp(a, "--repeat") == 0 && more) {
      char *end;
      repeat = strtol(argv[++i], &end, 10);
      if (*end != '\0' || repeat < 1 || repeat > 100000000L) {
        fprintf(stderr, "hyperbubble run: --repeat needs a positive integer\n");
        return 2;
      }
    } else if (a[0] == '-' && a[1] != '\0') {
      fprintf(stderr, "hyperbubble run: unknown option or missing value: %s\n", a);
      run_help(stderr);
      return 2;
    } else if (scene_path == NULL) {
      scene_path = a;
    } else {
      fprintf(stderr, "hyperbubble run: more than one scene: %s\n", a);
      return 2;
    }
  }
  if (scene_path == NULL) {
    run_help(stderr);
    return 2;
  }
  if (png != NULL && hb_cli_check_plot_path("run", png) != 0) {
    return 2;
  }
  hb_scene *scene = NULL;
  int rc = hb_cli_load_scene(scene_path, nset, sets, &scene);
  if (rc != 0) {
    return rc;
  }
  const hb_cli_file outs[] = {{series, "-o"},
                              {summary, "--summary"},
                              {events, "--events"},
                              {profiles, "--profiles"},
                              {png, "--plot"}};
  if (hb_cli_check_scene_outputs("run", scene_path, scene, outs, sizeof outs / sizeof outs[0]) !=
      0) {
    hb_scene_free(scene);
    return 2;
  }
  if (profiles != NULL && hb_scene_config(scene)->n_profile_times == 0) {
    fprintf(stderr, "hyperbubble run: --profiles needs profiles.times in the scene\n");
    hb_scene_free(scene);
    return 2;
  }
  sens_req sq;
  hb_scene *sscene = NULL;
  if (sens != NULL) {
    int bad = series == NULL;
    if (bad) {
      fprintf(stderr, "hyperbubble run: --sensitivities adds columns to the series: give -o "
                      "series.csv\n");
    }
    bad = bad || parse_sensitivities(sens, scene, &sq) != 0;
    bad = bad || (sscene = sens_scene(scene_path, nset, sets)) == NULL;
    bad = bad || check_sensitivities(sscene, &sq) != 0;
    if (bad) {
      hb_scene_free(sscene);
      hb_scene_free(scene);
      return 2;
    }
  }
  unsigned record = 0;
  if (series != NULL || png != NULL) {
    record |= HB_RECORD_SERIES;
  }
  if (png != NULL || events != NULL) {
    record |= HB_RECORD_EVENTS;
  }
  if (profiles != NULL) {
    record |= HB_RECORD_PROFILES;
  }
  hb_solver *solver = NULL;
  char err[512];
  if (hb_solver_alloc(scene, record, &solver, err, sizeof err) != 0) {
    fprintf(stderr, "hyperbubble: %s\n", err);
    hb_scene_free(scene);
    return 2;
  }
  double best = -1.0;
  hb_status st = HB_STATUS_NOT_RUN;
  for (long r = 0; r < repeat; r++) {
    double t0 = now_s();
    st = hb_solver_run(solver);
    double dt = now_s() - t0;
    if (best < 0.0 || dt < best) {
      best = dt;
    }
  }
  int out = st == HB_STATUS_OK ? 0 : 1;
  if (summary != NULL) {
    if (write_summary(summary, solver, repeat > 1 ? best : -1.0) != 0) {
      out = 2;
    }
  } else {
    hb_summary_write_json(solver, stdout, repeat > 1 ? best : -1.0);
  }
  if (st != HB_STATUS_OK) {
    fprintf(stderr, "hyperbubble: run ended with status %s: %s\n", hb_status_name(st),
            hb_solver_summary(solver)->message);
  }
  int series_ok = series != NULL;
  if (series != NULL && sscene != NULL) {
    int w = write_series_sens(series, solver, sscene, &sq);
    out = w > out ? w : out;
    series_ok = w == 0;
  } else if (series != NULL && write_file(series, solver, hb_series_write_csv) != 0) {
    out = 2;
  }
  if (events != NULL && write_file(events, solver, write_events) != 0) {
    out = 2;
  }
  if (profiles != NULL && write_file(profiles, solver, hb_profiles_write_csv) != 0) {
    out = 2;
  }
  char pdir[4096], pevents[4200], pseries[4200];
  if (png != NULL &&
      plot_inputs(pdir, sizeof pdir, pevents, sizeof pevents, pseries, sizeof pseries) != 0) {
    out = 2;
  } else if (png != NULL) {
    /* the plot reads the series from the -o file when that was written, else from its own */
    const char *sp = series;
    int ok = 1;
    if (sp == NULL || out == 2 || !series_ok) {
      ok = write_file(pseries, solver, hb_series_write_csv) == 0;
      sp = pseries;
    }
    if (!ok || plot(scene, solver, sp, pevents, png) != 0) {
      out = 2;
    }
    remove(pseries);
    remove(pevents);
    rmdir(pdir);
  }
  hb_solver_free(solver);
  hb_scene_free(sscene);
  hb_scene_free(scene);
  return out;
}
