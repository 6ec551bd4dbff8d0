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
#include "hyperbubble.h"

#define MAX_SETS 64

static void run_help(FILE *fp) {
  fprintf(fp,
          "usage: hyperbubble run SCENE.toml [-o series.csv] [--summary summary.json]\n"
          "                       [--set section.key=value ...] [--profiles profiles.csv]\n"
          "                       [--plot run.png] [--repeat N]\n\n"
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

int hb_cli_run(int argc, char **argv) {
  const char *scene_path = NULL, *series = NULL, *summary = NULL, *png = NULL, *profiles = NULL;
  const char *events = NULL;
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
  if (series != NULL && write_file(series, solver, hb_series_write_csv) != 0) {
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
    if (sp == NULL || out == 2) {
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
  hb_scene_free(scene);
  return out;
}
