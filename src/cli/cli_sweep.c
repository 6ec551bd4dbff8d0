/* cli_sweep.c — `hyperbubble sweep SCENE.toml --vary ... --measure ... -o map.csv`.
 *
 * Points run in parallel with OpenMP (one scene and one solver per point, nothing shared but
 * the read-only sweep); completed rows are appended to a journal (OUT.partial) with an fsync
 * per batch, so that --resume after Ctrl-C or SIGKILL recomputes only the missing points and
 * writes the same bytes as an uninterrupted run.  Built with HB_SWEEP_MPI (hyperbubble-mpi),
 * the points are also dealt out over MPI ranks and rank 0 writes the merged CSV. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif
#ifdef HB_SWEEP_MPI
#include <mpi.h>
#endif

#include "cli.h"
#include "cli_output.h"
#include "cli_sweep_kernel.h"
#include "sweep_grid.h"

#ifndef HB_SWEEP_PLOT_SCRIPT_BUILD
#define HB_SWEEP_PLOT_SCRIPT_BUILD ""
#endif
#ifndef HB_SWEEP_PLOT_SCRIPT_INSTALL
#define HB_SWEEP_PLOT_SCRIPT_INSTALL ""
#endif
#ifndef HB_PLOT_PYTHON
#define HB_PLOT_PYTHON ""
#endif

/* Journal format 2: each row is followed by a tab and an FNV-1a 64 checksum of the sweep's
 * fingerprint and the row (journal_check).  That detects accidental corruption (a torn or
 * bit-flipped write, a file edited by hand, a row pasted from another sweep) but not a forger,
 * who can recompute it: the journal is the user's own file, like the scene.  Format 1 had no
 * checksums; such a journal is recomputed, with a note. */
#define JOURNAL_MAGIC "# hyperbubble sweep journal 2 "
#define JOURNAL_MAGIC_V1 "# hyperbubble sweep journal 1 "

static volatile sig_atomic_t g_interrupted = 0; /* the CLI's own process state */

static void on_signal(int sig) {
  (void)sig;
  g_interrupted = 1;
}

static void sweep_help(FILE *fp) {
  fprintf(
      fp,
      "usage: hyperbubble sweep SCENE.toml --vary KEY=SPEC [--vary ...] --measure M [...]\n"
      "                         -o map.csv [--set K=V ...] [--resume] [--plot map.png] [-j N]\n\n"
      "Solves the scene at every point of a grid and writes one CSV row per point.\n"
      "  --vary KEY=START:STOP:N[:lin|:log]   N values (end points included; lin by default)\n"
      "  --vary KEY=v1,v2,...                 explicit values (numbers or bare words)\n"
      "      KEY is any scene key as for `run --set`, e.g. forcing.frequency or\n"
      "      medium.parameters.shear_modulus.  The last --vary varies fastest.\n"
      "  --measure M   amplitude (mean (R_max,i - R0)/R0 over the maxima in the latter half\n"
      "                of the run, Gaudron et al. 2015 §3.2), R_max, R_min (as R/R0),\n"
      "                Rdot_max_abs (m/s), collapse_time (s), or a summary key: R_min_first,\n"
      "                t_min_first, R_final, t_final, mach_max, steps, rejected_steps,\n"
      "                rhs_evals, n_minima, n_maxima; or, without solving, f_peak (Hz,\n"
      "                (3.5)), f_natural (Hz), omega2_natural (rad^2/s^2, > 0 iff stable);\n"
      "                thermal scenes also T_max (K, peak centre temperature), gas_mass_drift\n"
      "  -o FILE       the CSV: index, the varied keys, the measures, status, message\n"
      "  --set K=V     a fixed override applied before the varied keys\n"
      "  --resume      continue an interrupted sweep from FILE.partial (same arguments; a\n"
      "                row that fails its checksum or the grid is recomputed)\n"
      "  --plot PNG    heat map (2 axes) or curve (1 axis) of the first measure, written to\n"
      "                exactly PNG in the format of its extension (.png .pdf .svg .eps .ps)\n"
      "                (needs Python 3 with matplotlib: apt-get install python3-matplotlib)\n"
      "  -j N          threads (default: OpenMP's default, usually the core count)\n"
      "  --kernel K    auto (default): compile the scene once with the varied keys left free\n"
      "                (`hyperbubble compile --free`, cached) and solve the points with it,\n"
      "                else the generic runtime; compiled: fail if it cannot; generic: never\n"
      "  --lanes L     auto (default): with a compiled kernel, solve 8 (AVX-512F) or 4 (AVX2)\n"
      "                points at a time in SIMD lanes where the CPU, the forcing (constant,\n"
      "                step, harmonic) and the measures (all from the solve) allow, else one\n"
      "                at a time; 4 or 8: that width or fail; off: one at a time.  Lanes and\n"
      "                one at a time agree to the tolerance, each is the same for any -j\n"
      "  --quiet       no progress line\n"
      "Exit status: 0 every point ok, 1 some points failed (their rows say why),\n"
      "2 bad arguments or I/O error, 130 interrupted (resume with --resume).\n");
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---------------------------------------------------------------- journal */

typedef struct journal {
  int fd;
  char *pending; /* rows not yet written */
  size_t plen, pcap;
  size_t prows;
  double last_flush, last_sync;
  char fp[17]; /* the sweep's fingerprint: enters every row's checksum */
} journal;

/* Checksum of a journal row (its text without the newline) of the sweep `fp`. */
static void journal_check(const char *fp, const char *row, size_t len, char out[17]) {
  uint64_t h = 14695981039346656037ull;
  for (const char *p = fp; *p; p++) {
    h = (h ^ (unsigned char)*p) * 1099511628211ull;
  }
  h = (h ^ 0xff) * 1099511628211ull;
  for (size_t i = 0; i < len; i++) {
    h = (h ^ (unsigned char)row[i]) * 1099511628211ull;
  }
  snprintf(out, 17, "%016llx", (unsigned long long)h);
}

static int write_all(int fd, const char *s, size_t n) {
  while (n > 0) {
    ssize_t w = write(fd, s, n);
    if (w < 0) {
      if (errno == EINTR) {
        continue;
      }
      return -1;
    }
    s += w;
    n -= (size_t)w;
  }
  return 0;
}

static int journal_flush(journal *j) {
  if (j->fd < 0 || j->plen == 0) {
    return 0;
  }
  int rc = write_all(j->fd, j->pending, j->plen);
  /* Written rows survive the process (a crash, kill -9, Ctrl-C): they are in the kernel's
   * cache.  fsync only guards against the machine going down, and costs a disk round trip
   * inside the rows' critical section (measured: 0.46 s of a 1.0 s 900-point sweep with one
   * per 256 rows), so it runs at most every 10 s: a power cut loses at most the last 10 s of
   * rows, which --resume recomputes. */
  const double t = now_s();
  if (rc == 0 && t - j->last_sync > 10.0) {
    rc = fsync(j->fd);
    j->last_sync = t;
  }
  j->plen = 0;
  j->prows = 0;
  j->last_flush = t;
  return rc;
}

static int journal_add(journal *j, const char *row) {
  size_t n = strlen(row); /* '\n'-terminated: stored as ROW\tCHECKSUM\n */
  if (n == 0 || row[n - 1] != '\n') {
    return -1;
  }
  if (j->plen + n + 18 > j->pcap) {
    size_t cap = j->pcap == 0 ? 65536 : j->pcap;
    while (cap < j->plen + n + 18) {
      cap *= 2;
    }
    char *p = realloc(j->pending, cap);
    if (p == NULL) {
      return -1;
    }
    j->pending = p;
    j->pcap = cap;
  }
  memcpy(j->pending + j->plen, row, n - 1);
  j->plen += n - 1;
  j->pending[j->plen++] = '\t';
  journal_check(j->fp, row, n - 1, j->pending + j->plen);
  j->plen += 16;
  j->pending[j->plen++] = '\n';
  j->prows++;
  /* one write per batch: at most every 0.5 s, or per 256 rows */
  if (j->prows >= 256 || now_s() - j->last_flush > 0.5) {
    return journal_flush(j);
  }
  return 0;
}

static char *read_file(const char *path, size_t *len) {
  FILE *fp = fopen(path, "rb");
  if (fp == NULL) {
    return NULL;
  }
  size_t cap = 65536, n = 0;
  char *s = malloc(cap);
  while (s != NULL) {
    size_t r = fread(s + n, 1, cap - n - 1, fp);
    n += r;
    if (n + 1 < cap) {
      break;
    }
    char *t = realloc(s, cap * 2);
    if (t == NULL) {
      free(s);
      s = NULL;
      break;
    }
    s = t;
    cap *= 2;
  }
  fclose(fp);
  if (s != NULL) {
    s[n] = '\0';
    *len = n;
  }
  return s;
}

/* 1 if a journal line (without its newline) is a row of this sweep: its checksum matches, its
 * index is on the grid, it starts with exactly the axis values the grid gives that index and
 * has the right number of fields.  *idx is its index. */
static int journal_row_ok(const sweep_grid *sw, const char *fp, const char *line, size_t ll,
                          size_t expect_fields, size_t *idx) {
  const char *tab = NULL;
  for (size_t k = ll; k-- > 0;) {
    if (line[k] == '\t') {
      tab = line + k;
      break;
    }
  }
  if (tab == NULL || (size_t)(line + ll - tab) != 17) {
    return 0;
  }
  size_t rl = (size_t)(tab - line);
  char sum[17];
  journal_check(fp, line, rl, sum);
  if (memcmp(sum, tab + 1, 16) != 0) {
    return 0;
  }
  *idx = sweep_row_index(line, rl);
  if (*idx == (size_t)-1 || *idx >= sw->npoints) {
    return 0;
  }
  /* the axis values are a function of the index: compare the text the grid writes */
  size_t coords[SWEEP_MAX_AXES];
  sweep_coords(sw, *idx, coords);
  char head[32];
  size_t off = (size_t)snprintf(head, sizeof head, "%zu,", *idx);
  if (off > rl || memcmp(line, head, off) != 0) {
    return 0;
  }
  for (size_t a = 0; a < sw->naxes; a++) {
    const char *v = sw->axes[a].text[coords[a]];
    size_t vl = strlen(v);
    if (off + vl + 1 > rl || memcmp(line + off, v, vl) != 0 || line[off + vl] != ',') {
      return 0;
    }
    off += vl + 1;
  }
  /* a complete row has the right number of fields outside the quoted message */
  size_t commas = 0;
  int inq = 0;
  for (size_t k = 0; k < rl; k++) {
    if (line[k] == '"') {
      inq = !inq;
    } else if (line[k] == ',' && !inq) {
      commas++;
    }
  }
  return !inq && commas + 1 == expect_fields;
}

/* Read the rows of a journal into rows[] ('\n'-terminated, without their checksums); returns
 * the byte length of its valid prefix (a torn last line is dropped), 0 for a journal of format
 * 1 (*old = 1: every point is recomputed), or -1 if it belongs to another sweep.  A row that
 * fails journal_row_ok, and every row of an index that has two different rows, is not loaded
 * (recomputed) and counted in *ncorrupt. */
static long journal_load(const char *path, const char *magic_line, const sweep_grid *sw,
                         const char *fp, size_t expect_fields, char **rows, size_t *nloaded,
                         size_t *ncorrupt, int *old) {
  size_t len = 0;
  char *s = read_file(path, &len);
  *nloaded = 0;
  *ncorrupt = 0;
  *old = 0;
  if (s == NULL) {
    return 0;
  }
  size_t ml = strlen(magic_line);
  if (len >= strlen(JOURNAL_MAGIC_V1) &&
      memcmp(s, JOURNAL_MAGIC_V1, strlen(JOURNAL_MAGIC_V1)) == 0) {
    free(s);
    *old = 1;
    return 0;
  }
  if (len < ml || memcmp(s, magic_line, ml) != 0) {
    free(s);
    return len == 0 ? 0 : -1;
  }
  unsigned char *dup = calloc(sw->npoints, 1); /* an index with two different rows */
  if (dup == NULL) {
    free(s);
    return -1;
  }
  size_t pos = ml;
  while (pos < len) {
    char *nl = memchr(s + pos, '\n', len - pos);
    if (nl == NULL) {
      break; /* torn by the kill */
    }
    size_t ll = (size_t)(nl - (s + pos));
    size_t idx = 0;
    if (!journal_row_ok(sw, fp, s + pos, ll, expect_fields, &idx) || dup[idx]) {
      (*ncorrupt)++;
      pos += ll + 1;
      continue;
    }
    size_t rl = ll - 17;
    if (rows[idx] != NULL) {
      if (strlen(rows[idx]) != rl + 1 || memcmp(rows[idx], s + pos, rl) != 0) {
        dup[idx] = 1; /* which one is right is unknown: recompute the point */
        free(rows[idx]);
        rows[idx] = NULL;
        (*nloaded)--;
        *ncorrupt += 2;
      }
    } else {
      rows[idx] = malloc(rl + 2);
      if (rows[idx] != NULL) {
        memcpy(rows[idx], s + pos, rl);
        rows[idx][rl] = '\n';
        rows[idx][rl + 1] = '\0';
        (*nloaded)++;
      }
    }
    pos += ll + 1;
  }
  free(dup);
  free(s);
  return (long)pos;
}

/* ---------------------------------------------------------------- plot */

static const char *plot_script(void) {
  const char *env = getenv("HB_SWEEP_PLOT_SCRIPT");
  if (env != NULL && env[0] != '\0') {
    return env;
  }
  if (access(HB_SWEEP_PLOT_SCRIPT_BUILD, R_OK) == 0) {
    return HB_SWEEP_PLOT_SCRIPT_BUILD;
  }
  return HB_SWEEP_PLOT_SCRIPT_INSTALL;
}

/* Unit of a varied key for the axis label: a model parameter's unit from the registry, else a
 * small table of the scene keys (docs/scene-format.md). */
static const char *key_unit(const sweep_grid *sw, const char *key) {
  static const struct {
    const char *key, *unit;
  } T[] = {{"forcing.frequency", "Hz"},
           {"forcing.amplitude", "Pa"},
           {"forcing.ambient_pressure", "Pa"},
           {"forcing.phase", "rad"},
           {"forcing.delay", "s"},
           {"forcing.width", "s"},
           {"bubble.radius", "m"},
           {"bubble.initial_radius", "m"},
           {"bubble.initial_velocity", "m/s"},
           {"bubble.vapour_pressure", "Pa"},
           {"bubble.gas_pressure", "Pa"},
           {"bubble.equilibrium_radius", "m"},
           {"medium.density", "kg/m^3"},
           {"medium.sound_speed", "m/s"},
           {"medium.viscosity", "Pa s"},
           {"medium.surface_tension", "N/m"},
           {"solve.t_end", "s"}};
  for (size_t i = 0; i < sizeof T / sizeof T[0]; i++) {
    if (strcmp(T[i].key, key) == 0) {
      return T[i].unit;
    }
  }
  const char *pfx = "medium.parameters.";
  if (strncmp(key, pfx, strlen(pfx)) == 0) {
    hb_scene *sc = NULL;
    if (hb_scene_load(sw->scene_path, &sc, NULL, 0) == 0) {
      const hb_model *m = hb_scene_config(sc)->model;
      static char unit[64];
      unit[0] = '\0';
      for (int p = 0; m != NULL && p < m->n_params; p++) {
        if (strcmp(m->params[p].name, key + strlen(pfx)) == 0) {
          snprintf(unit, sizeof unit, "%s", m->params[p].unit);
        }
      }
      hb_scene_free(sc);
      return unit;
    }
  }
  return "";
}

static int plot(const sweep_grid *sw, const char *csv, const char *png) {
  const char *py = getenv("HB_PLOT_PYTHON");
  if (py == NULL || py[0] == '\0') {
    py = HB_PLOT_PYTHON;
  }
  if (py[0] == '\0') {
    fprintf(stderr, "hyperbubble sweep: --plot needs Python 3 with matplotlib; install it with\n"
                    "  apt-get install python3-matplotlib\n"
                    "and reconfigure (or set HB_PLOT_PYTHON=/path/to/python3)\n");
    return 2;
  }
  const char *script = plot_script();
  hb_out o;
  const char *dot = strrchr(png, '.'); /* hb_cli_check_plot_path: there is one */
  if (hb_out_reserve(&o, png, dot != NULL ? dot : ".png") != 0) {
    return 2;
  }
  /* axes as KEY|SCALE|UNIT; the measure as COLUMN|UNIT */
  char axes[SWEEP_MAX_AXES][256];
  char measure[128];
  char *args[8 + SWEEP_MAX_AXES];
  int na = 0;
  args[na++] = (char *)py;
  args[na++] = (char *)script;
  args[na++] = (char *)csv;
  args[na++] = o.tmp;
  snprintf(measure, sizeof measure, "%s|%s", hb_measure_column(sw->measures[0]),
           hb_measure_unit(sw->measures[0]));
  args[na++] = measure;
  for (size_t a = 0; a < sw->naxes && a < 2; a++) {
    const char *sc = sw->axes[a].scale == SWEEP_LOG    ? "log"
                     : sw->axes[a].scale == SWEEP_LIST ? "list"
                                                       : "lin";
    snprintf(axes[a], sizeof axes[a], "%s|%s|%s", sw->axes[a].key, sc,
             key_unit(sw, sw->axes[a].key));
    args[na++] = axes[a];
  }
  args[na] = NULL;
  return hb_out_plot(&o, "hyperbubble sweep", args);
}

/* ---------------------------------------------------------------- run */

static void progress(size_t done, size_t total, double t0, size_t done0) {
  double el = now_s() - t0;
  double rate = el > 0 ? (double)(done - done0) / el : 0.0;
  double eta = rate > 0 ? (double)(total - done) / rate : 0.0;
  fprintf(stderr, "\r  %zu/%zu points  %.1f points/s  ETA %.0f s   ", done, total, rate, eta);
}

/* The lane path's host side (hb_kernel_next_fn, hb_kernel_done_fn): the points of todo[] are
 * handed out one by one from a shared counter (as schedule(dynamic, 1)), each thread's kernel
 * call keeps its lanes full, and each row is journaled as its point ends. */
typedef struct lane_point {
  hb_amplitude acc; /* first: the kernel's event ctx is the point (hb_amplitude_add) */
  size_t index;
  hb_scene *scene;
} lane_point;

typedef struct lane_host {
  const sweep_grid *sw;
  const size_t *todo;
  size_t ntodo, *next, *done, done_before, total, fails;
  char **rows;
  journal *j;
  int *io_err, show;
  double t0, *last;
} lane_host;

static void lane_record(lane_host *h, size_t index, char *row, int ok) {
  h->fails += !ok;
#ifdef _OPENMP
#pragma omp critical(sweep_journal)
#endif
  {
    h->rows[index] = row;
    if (row == NULL || journal_add(h->j, row) != 0) {
      *h->io_err = 1;
    }
    (*h->done)++;
    if (h->show && (now_s() - *h->last > 0.25 || *h->done == h->total)) {
      *h->last = now_s();
      progress(*h->done, h->total, h->t0, h->done_before);
    }
  }
}

static const hb_scene *lane_next(void *host, void **token) {
  lane_host *h = host;
  for (;;) {
    size_t k;
    int stop;
#ifdef _OPENMP
#pragma omp atomic capture
#endif
    k = (*h->next)++;
#ifdef _OPENMP
#pragma omp atomic read
#endif
    stop = *h->io_err;
    if (k >= h->ntodo || g_interrupted || stop) {
      return NULL;
    }
    const size_t index = h->todo[k];
    lane_point *p = malloc(sizeof *p);
    if (p != NULL && sweep_point_scene(h->sw, index, &p->scene) == HB_OK) {
      p->index = index;
      hb_amplitude_init(&p->acc, hb_scene_config(p->scene));
      *token = p;
      return p->scene;
    }
    free(p); /* a scene error (or no memory): sweep_point reports it in the row */
    int ok = 0;
    char *row = sweep_point(h->sw, index, &ok);
    lane_record(h, index, row, ok);
  }
}

static void lane_done(void *host, void *token, int code, const hb_summary *sum) {
  lane_host *h = host;
  lane_point *p = token;
  int ok = 0;
  char *row = code == HB_KERNEL_SOLVED
                  ? sweep_point_solved(h->sw, p->index, p->scene, sum, &p->acc, &ok)
                  : sweep_point(h->sw, p->index, &ok); /* not for lanes: the scalar kernel */
  hb_scene_free(p->scene);
  lane_record(h, p->index, row, ok);
  free(p);
}

static int compute_lanes(const sweep_grid *sw, const size_t *todo, size_t ntodo, char **rows,
                         journal *j, int show, size_t done_before, size_t total, size_t *nfail) {
  size_t next = 0, done = done_before, fails = 0;
  int io_err = 0;
  double last = 0.0;
  const double t0 = now_s();
#ifdef _OPENMP
#pragma omp parallel reduction(+ : fails)
#endif
  {
    lane_host h = {sw, todo, ntodo, &next,   &done, done_before, total,
                   0,  rows, j,     &io_err, show,  t0,          &last};
    sw->lanes(sw->lane_width, lane_next, lane_done, hb_amplitude_add, &h);
    fails += h.fails;
  }
  if (journal_flush(j) != 0) {
    io_err = 1;
  }
  if (show) {
    fprintf(stderr, "\n");
  }
  *nfail = fails;
  return io_err ? 2 : 0;
}

/* Solve the points of todo[0..ntodo) into rows[], journaling each; returns 0, or 2 on a
 * journal write error. */
static int compute(const sweep_grid *sw, const size_t *todo, size_t ntodo, char **rows, journal *j,
                   int show, size_t done_before, size_t total, size_t *nfail) {
  if (sw->lane_width > 0) {
    return compute_lanes(sw, todo, ntodo, rows, j, show, done_before, total, nfail);
  }
  double t0 = now_s();
  size_t done = done_before;
  double last = 0.0;
  int io_err = 0;
  size_t fails = 0;
  long long n = (long long)ntodo;
#ifdef _OPENMP
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : fails)
#endif
  for (long long k = 0; k < n; k++) {
    int stop;
#ifdef _OPENMP
#pragma omp atomic read
#endif
    stop = io_err;
    if (g_interrupted || stop) {
      continue; /* stop taking points; those done are in the journal */
    }
    int ok = 0;
    char *row = sweep_point(sw, todo[k], &ok);
    fails += !ok;
#ifdef _OPENMP
#pragma omp critical(sweep_journal)
#endif
    {
      rows[todo[k]] = row;
      if (row == NULL || journal_add(j, row) != 0) {
#ifdef _OPENMP
#pragma omp atomic write
#endif
        io_err = 1;
      }
      done++;
      if (show && (now_s() - last > 0.25 || done == total)) {
        last = now_s();
        progress(done, total, t0, done_before);
      }
    }
  }
  if (journal_flush(j) != 0) {
    io_err = 1;
  }
  if (show) {
    fprintf(stderr, "\n");
  }
  *nfail = fails;
  return io_err ? 2 : 0;
}

static int write_csv(const char *path, const char *header, char **rows, size_t n) {
  hb_out o; /* a temporary renamed over a regular file; a FIFO or device written in place */
  if (hb_out_open(&o, path) != 0) {
    return 2;
  }
  fputs(header, o.fp);
  for (size_t i = 0; i < n; i++) {
    fputs(rows[i], o.fp);
  }
  return hb_out_close(&o);
}

/* Before any work: the plot's extension, and no output (the CSV, its journal, the plot) that
 * is the scene, the table it reads (after the --set overrides) or another output. */
static int check_outputs(const sweep_grid *sw, const char *out, const char *png,
                         const char *kernel_mode, int nranks, int rank) {
  if (png != NULL && hb_cli_check_plot_path("sweep", png) != 0) {
    return 2;
  }
  char jpath[4300];
  if (nranks > 1) {
    snprintf(jpath, sizeof jpath, "%s.partial.%d", out, rank);
  } else {
    snprintf(jpath, sizeof jpath, "%s.partial", out);
  }
  hb_scene *sc = NULL;
  if (hb_scene_load(sw->scene_path, &sc, NULL, 0) != 0) {
    sc = NULL;
  }
  for (size_t i = 0; sc != NULL && i < sw->nset; i++) {
    if (hb_scene_set(sc, sw->sets[i], NULL, 0) != 0) {
      break; /* sweep_finish reported it */
    }
  }
  const int thermal = sc != NULL && hb_scene_config(sc)->thermal;
  for (size_t m = 0; sc != NULL && m < sw->nmeasures; m++) {
    if (!thermal && (sw->measures[m] == HB_M_T_MAX || sw->measures[m] == HB_M_GAS_MASS_DRIFT)) {
      fprintf(stderr,
              "hyperbubble sweep: %s: --measure %s needs a thermal scene ([thermal] gas = "
              "\"heat_transfer\", docs/thermal.md)\n",
              sw->scene_path, sw->measures[m] == HB_M_T_MAX ? "T_max" : "gas_mass_drift");
      hb_scene_free(sc);
      return 2;
    }
  }
  if (thermal && kernel_mode != NULL && strcmp(kernel_mode, "compiled") == 0) {
    fprintf(stderr,
            "hyperbubble sweep: %s: --kernel compiled: key 'thermal.gas': \"heat_transfer\" has "
            "no compiled kernel yet (docs/thermal.md); use --kernel auto or generic\n",
            sw->scene_path);
    hb_scene_free(sc);
    return 2;
  }
  const hb_cli_file outs[] = {{out, "-o"}, {jpath, "the journal"}, {png, "--plot"}};
  int rc = hb_cli_check_scene_outputs("sweep", sw->scene_path, sc, outs, 3);
  hb_scene_free(sc);
  return rc;
}

static int count_failed(char **rows, size_t n, size_t nmeasures, size_t naxes) {
  /* status is the field after index, axes and measures */
  size_t nf = 0;
  for (size_t i = 0; i < n; i++) {
    const char *p = rows[i];
    for (size_t c = 0; c < 1 + naxes + nmeasures && p != NULL; c++) {
      p = strchr(p, ',');
      p = p != NULL ? p + 1 : NULL;
    }
    if (p == NULL || strncmp(p, "ok,", 3) != 0) {
      nf++;
    }
  }
  return (int)nf;
}

/* What one sweep invocation holds between its stages (hb_cli_sweep). */
typedef struct sweep_cli {
  sweep_grid sw;
  const char *out, *png, *kernel_mode, *lanes_mode;
  int resume, quiet, rank, nranks;
  long threads;
  void *kernel_handle;
  char *header;
  char **rows; /* rows[i]: the CSV text of point i, or NULL while it is to be computed */
  size_t *todo;
  size_t expect_fields;
  /* journal: OUT.partial, or OUT.partial.RANK under MPI (resume with the same -np) */
  journal j;
  char jpath[4300], magic[128], fp[17];
  size_t nloaded, ncorrupt;
  long valid;
  int created;
} sweep_cli;

/* Stage 1: the command line.  0: go on; 1: --help was printed; 2: err holds the reason. */
static int sweep_parse_args(sweep_cli *c, int argc, char **argv, char *err, size_t errlen) {
  int rc = 0;
  for (int i = 1; i < argc && rc == 0; i++) {
    const char *a = argv[i];
    int more = i + 1 < argc;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      if (c->rank == 0) {
        sweep_help(stdout);
      }
      return 1;
    } else if (strcmp(a, "--vary") == 0 && more) {
      rc = sweep_add_axis(&c->sw, argv[++i], err, errlen);
    } else if (strcmp(a, "--measure") == 0 && more) {
      rc = sweep_add_measure(&c->sw, argv[++i], err, errlen);
    } else if (strcmp(a, "--set") == 0 && more) {
      rc = sweep_add_set(&c->sw, argv[++i], err, errlen);
    } else if (strcmp(a, "-o") == 0 && more) {
      c->out = argv[++i];
    } else if (strcmp(a, "--plot") == 0 && more) {
      c->png = argv[++i];
    } else if (strcmp(a, "--resume") == 0) {
      c->resume = 1;
    } else if (strcmp(a, "--quiet") == 0) {
      c->quiet = 1;
    } else if (strcmp(a, "--kernel") == 0 && more) {
      c->kernel_mode = argv[++i];
      if (strcmp(c->kernel_mode, "auto") != 0 && strcmp(c->kernel_mode, "compiled") != 0 &&
          strcmp(c->kernel_mode, "generic") != 0) {
        snprintf(err, errlen, "--kernel %s: expected auto, compiled or generic", c->kernel_mode);
        rc = 2;
      }
    } else if (strcmp(a, "--lanes") == 0 && more) {
      c->lanes_mode = argv[++i];
      if (strcmp(c->lanes_mode, "auto") != 0 && strcmp(c->lanes_mode, "off") != 0 &&
          strcmp(c->lanes_mode, "4") != 0 && strcmp(c->lanes_mode, "8") != 0) {
        snprintf(err, errlen, "--lanes %s: expected auto, off, 4 or 8", c->lanes_mode);
        rc = 2;
      }
    } else if (strcmp(a, "-j") == 0 && more) {
      char *end;
      c->threads = strtol(argv[++i], &end, 10);
      if (*end != '\0' || c->threads < 1 || c->threads > 4096) {
        snprintf(err, errlen, "-j needs a positive integer");
        rc = 2;
      }
    } else if (a[0] == '-' && a[1] != '\0') {
      snprintf(err, errlen, "unknown option or missing value: %s", a);
      rc = 2;
    } else if (c->sw.scene_path[0] == '\0' && strlen(a) < sizeof c->sw.scene_path) {
      snprintf(c->sw.scene_path, sizeof c->sw.scene_path, "%s", a);
    } else {
      snprintf(err, errlen, "more than one scene: %s", a);
      rc = 2;
    }
  }
  if (rc == 0 && c->out == NULL) {
    snprintf(err, errlen, "-o FILE.csv is required");
    rc = 2;
  }
  if (rc == 0) {
    rc = sweep_finish(&c->sw, err, errlen);
  }
  return rc != 0 ? 2 : 0;
}

/* Stage 2: the journal file, opened and locked (not yet read).  Returns the exit status so far. */
static int sweep_open_journal(sweep_cli *c) {
  const char *out = c->out;
  int rank = c->rank, nranks = c->nranks, status = 0;
  if (nranks > 1) {
    snprintf(c->jpath, sizeof c->jpath, "%s.partial.%d", out, rank);
  } else {
    snprintf(c->jpath, sizeof c->jpath, "%s.partial", out);
  }
  struct stat stbuf;
  /* a journal written with another rank count (OUT.partial under MPI, OUT.partial.0 without,
   * OUT.partial.NRANKS with fewer ranks) is not this run's: refuse rather than redo its points
   * and leave it behind */
  char other[4300];
  snprintf(other, sizeof other, nranks > 1 ? "%s.partial" : "%s.partial.0", out);
  int foreign = stat(other, &stbuf) == 0;
  if (!foreign && nranks > 1) {
    snprintf(other, sizeof other, "%s.partial.%d", out, nranks);
    foreign = stat(other, &stbuf) == 0;
  }
  c->created = stat(c->jpath, &stbuf) != 0;
  if (foreign) {
    if (rank == 0) {
      fprintf(stderr,
              "hyperbubble sweep: %s is the journal of this output with another number of MPI "
              "ranks (its first line says np=N): resume with mpirun -np N, or remove it\n",
              other);
    }
    status = 2;
  } else if (!c->resume && !c->created) {
    fprintf(stderr,
            "hyperbubble sweep: %s exists (an interrupted sweep): rerun with --resume, or "
            "remove it to start over\n",
            c->jpath);
    status = 2;
  } else {
    /* one writer per journal: a second sweep on the same output (or a rank of a killed
     * mpirun that is still running) holds the lock until it exits */
    struct flock lk;
    memset(&lk, 0, sizeof lk);
    lk.l_type = F_WRLCK;
    lk.l_whence = SEEK_SET;
    c->j.fd = open(c->jpath, O_RDWR | O_CREAT, 0644);
    if (c->j.fd < 0) {
      fprintf(stderr, "hyperbubble sweep: cannot write %s: %s\n", c->jpath, strerror(errno));
      status = 2;
    } else if (fcntl(c->j.fd, F_SETLK, &lk) != 0) {
      fprintf(stderr, "hyperbubble sweep: %s is in use by another running sweep\n", c->jpath);
      status = 2;
    }
  }
  return status;
}

/* Stage 3b: the kernel's lane path (--lanes): points in SIMD lanes, 4 (AVX2) or 8 (AVX-512F)
 * at a time, where the kernel has one (a lane RHS: constant, step or harmonic forcing), the
 * CPU has the instructions and every measure comes from the solve.  The lane width enters the
 * journal's fingerprint with the kernel's identity: lanes and scalar agree to the tolerance,
 * not bit for bit, and a resumed journal is finished by the path that began it. */
static int sweep_choose_lanes(sweep_cli *c, int status, int loaded) {
  sweep_grid *sw = &c->sw;
  sw->lane_width = 0;
  if (status != 0 || strcmp(c->lanes_mode, "off") == 0) {
    return status;
  }
  const int want = strcmp(c->lanes_mode, "auto") == 0 ? 0 : atoi(c->lanes_mode);
  const char *why = NULL;
  if (!loaded || sw->kernel == NULL) {
    why = "no compiled kernel";
  } else if (sw->lanes == NULL) {
    why = "the kernel has no lane path (forcing not constant, step or harmonic)";
  } else if (sw->analyze) {
    why = "a measure needs no solve (f_peak, f_natural, omega2_natural)";
  } else if ((sw->lane_width = sw->lanes(want, NULL, NULL, NULL, NULL)) == 0) {
    why = want == 8 ? "no 8-wide lanes: this CPU has no AVX-512F"
                    : "no 4-wide lanes: this CPU has no AVX2";
  }
  if (why != NULL && want != 0) {
    if (c->rank == 0) {
      fprintf(stderr, "hyperbubble sweep: --lanes %s: no lane path: %s\n", c->lanes_mode, why);
    }
    struct stat jst; /* leave no journal this run began for nothing */
    if (c->created && c->j.fd >= 0 && fstat(c->j.fd, &jst) == 0 && jst.st_size == 0) {
      remove(c->jpath);
    }
    return 2;
  }
  if (sw->lane_width > 0) {
    size_t n = strlen(sw->kernel_id);
    snprintf(sw->kernel_id + n, sizeof sw->kernel_id - n, "; lanes");
    if (c->rank == 0 && !c->quiet) {
      fprintf(stderr, "hyperbubble sweep: %d points at a time in SIMD lanes\n", sw->lane_width);
    }
  }
  return status;
}

/* Stage 3: the compiled kernel, built by rank 0 (into the cache), then loaded by every rank; all
 * ranks use it or none does, so that the CSV is the serial one.  Returns the exit status. */
static int sweep_open_kernel(sweep_cli *c, int status) {
  int rank = c->rank, nranks = c->nranks;
  if (strcmp(c->kernel_mode, "generic") == 0 || !(status == 0 || nranks > 1)) {
    return sweep_choose_lanes(c, status, 0);
  }
  char why[4200] = "";
  int loaded = 0;
  int krc = 0;
  if (rank == 0) {
    krc = sweep_kernel_open(&c->sw, &c->kernel_handle, why, sizeof why);
    loaded = krc == 0;
  }
  if (krc > 128) { /* Ctrl-C while compiling: stop, leaving no journal this run began */
    struct stat jst;
    if (c->j.fd >= 0 && fstat(c->j.fd, &jst) == 0 && jst.st_size == 0) {
      remove(c->jpath);
    }
    fprintf(stderr, "hyperbubble sweep: %s\n", why);
    status = 130; /* as for a signal during the points (docs/design.md, "signals") */
  }
#ifdef HB_SWEEP_MPI
  MPI_Bcast(&loaded, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (rank != 0 && loaded) {
    loaded = sweep_kernel_open(&c->sw, &c->kernel_handle, why, sizeof why) == 0;
  }
  int all = loaded;
  MPI_Allreduce(&loaded, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (loaded && !all) {
    sweep_kernel_close(&c->sw, c->kernel_handle);
    c->kernel_handle = NULL;
    snprintf(why, sizeof why, "another rank could not load the kernel");
  }
  loaded = all;
#endif
  if (krc > 128) {
    /* reported above */
  } else if (rank == 0 && !loaded && strcmp(c->kernel_mode, "compiled") == 0) {
    fprintf(stderr, "hyperbubble sweep: --kernel compiled: no compiled kernel: %s\n", why);
  } else if (rank == 0 && !c->quiet) {
    if (loaded) {
      fprintf(stderr, "hyperbubble sweep: compiled kernel for %s (%s)\n", c->sw.kernel_id, why);
    } else {
      fprintf(stderr, "hyperbubble sweep: generic runtime (%s)\n", why);
    }
  }
  if (!loaded && strcmp(c->kernel_mode, "compiled") == 0 && krc <= 128) {
    status = 2;
  }
  return sweep_choose_lanes(c, status, loaded);
}

/* Stage 4: with --resume, the journal's rows that pass the checks go into rows[]; the journal
 * is then (re)started with its first line.  Returns the exit status. */
static int sweep_load_journal(sweep_cli *c, int status) {
  const char *jpath = c->jpath;
  sweep_fingerprint(&c->sw, c->fp);
  memcpy(c->j.fp, c->fp, sizeof c->j.fp);
  snprintf(c->magic, sizeof c->magic, "%s%s np=%d\n", JOURNAL_MAGIC, c->fp, c->nranks);
  if (status == 0 && c->resume) {
    int old = 0;
    c->valid = journal_load(jpath, c->magic, &c->sw, c->fp, c->expect_fields, c->rows, &c->nloaded,
                            &c->ncorrupt, &old);
    if (old) {
      fprintf(stderr,
              "hyperbubble sweep: %s was written by an older hyperbubble (no row checksums): "
              "its points are recomputed\n",
              jpath);
    } else if (c->ncorrupt > 0) {
      fprintf(stderr,
              "hyperbubble sweep: %zu row%s of %s failed the check (checksum, grid values or a "
              "duplicate index): recomputed\n",
              c->ncorrupt, c->ncorrupt == 1 ? "" : "s", jpath);
    }
    if (c->valid < 0) {
      fprintf(stderr,
              "hyperbubble sweep: %s belongs to a different sweep (scene, --set, --vary, "
              "--measure, version or solver differ: a compiled kernel vs the generic runtime, "
              "see --kernel); remove it to start over\n",
              jpath);
      status = 2;
    }
  }
  if (status == 0 && c->ncorrupt > 0) {
    c->valid = 0; /* rewrite the journal with the rows that passed */
  }
  if (status == 0 && (ftruncate(c->j.fd, c->valid) != 0 || lseek(c->j.fd, 0, SEEK_END) < 0 ||
                      (c->valid == 0 && (write_all(c->j.fd, c->magic, strlen(c->magic)) != 0 ||
                                         fsync(c->j.fd) != 0)))) {
    fprintf(stderr, "hyperbubble sweep: cannot write %s: %s\n", jpath, strerror(errno));
    status = 2;
  }
  for (size_t i = 0; status == 0 && c->ncorrupt > 0 && i < c->sw.npoints; i++) {
    if (c->rows[i] != NULL && journal_add(&c->j, c->rows[i]) != 0) {
      status = 2;
    }
  }
  if (status == 0 && c->ncorrupt > 0 && journal_flush(&c->j) != 0) {
    fprintf(stderr, "hyperbubble sweep: cannot write %s: %s\n", jpath, strerror(errno));
    status = 2;
  }
#ifdef HB_SWEEP_MPI
  /* all ranks agree before any computes: a rank refused (another sweep's journal, one in use)
   * stops all, and a journal that this run created for nothing is removed */
  int start_bad = status != 0, start_bad_all = 0;
  MPI_Allreduce(&start_bad, &start_bad_all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (start_bad_all && status == 0) {
    status = 2;
    if (c->created && c->valid == 0) {
      close(c->j.fd);
      c->j.fd = -1;
      remove(jpath);
    }
  }
#endif
  return status;
}

/* Stage 5: this rank's points that are still to do, solved and journaled.  Returns the exit
 * status (130 when interrupted). */
static int sweep_compute(sweep_cli *c, int status) {
  size_t ntodo = 0, mine = 0;
  for (size_t i = 0; i < c->sw.npoints; i++) {
    if ((int)(i % (size_t)c->nranks) == c->rank) {
      mine++;
      if (c->rows[i] == NULL) {
        c->todo[ntodo++] = i;
      }
    }
  }
  size_t nfail = 0;
  if (status == 0) {
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    int show = !c->quiet && c->rank == 0 && isatty(STDERR_FILENO);
    unsigned long long counts[2] = {c->nloaded, mine}, total[2] = {c->nloaded, mine};
#ifdef HB_SWEEP_MPI
    MPI_Reduce(counts, total, 2, MPI_UNSIGNED_LONG_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
#endif
    (void)counts;
    if (c->resume && c->rank == 0 && !c->quiet) {
      fprintf(stderr, "hyperbubble sweep: resuming: %llu of %llu points from %s%s\n", total[0],
              total[1], c->nranks > 1 ? c->out : c->jpath, c->nranks > 1 ? ".partial.*" : "");
    }
    status = compute(&c->sw, c->todo, ntodo, c->rows, &c->j, show, mine - ntodo, mine, &nfail);
    if (status != 0) {
      fprintf(stderr, "hyperbubble sweep: cannot write %s: %s\n", c->jpath, strerror(errno));
    }
  }
  (void)nfail;
  if (c->j.fd >= 0) {
    close(c->j.fd);
    c->j.fd = -1;
  }
  if (status == 0 && g_interrupted) {
    fprintf(stderr,
            "hyperbubble sweep: interrupted; the completed points are in %s; rerun with "
            "--resume to finish\n",
            c->jpath);
    status = 130;
  }
  return status;
}

#ifdef HB_SWEEP_MPI
/* Stage 6 (MPI): every rank sends its rows to rank 0 (all-or-nothing: a failed rank stops all).
 * Returns the exit status. */
static int sweep_gather(sweep_cli *c, int status) {
  int rank = c->rank, nranks = c->nranks;
  char **rows = c->rows;
  int any_bad = status != 0, bad_all = 0;
  MPI_Allreduce(&any_bad, &bad_all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (bad_all && status == 0) {
    status = 2;
  }
  if (!bad_all && nranks > 1) {
    size_t blen = 0;
    for (size_t i = (size_t)rank; i < c->sw.npoints; i += (size_t)nranks) {
      blen += strlen(rows[i]);
    }
    char *buf = malloc(blen + 1);
    size_t off = 0;
    for (size_t i = (size_t)rank; buf != NULL && i < c->sw.npoints; i += (size_t)nranks) {
      size_t l = strlen(rows[i]);
      memcpy(buf + off, rows[i], l);
      off += l;
    }
    long long mylen = buf != NULL ? (long long)blen : -1;
    long long *lens = rank == 0 ? malloc((size_t)nranks * sizeof *lens) : NULL;
    MPI_Gather(&mylen, 1, MPI_LONG_LONG, lens, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    if (rank == 0) {
      for (int r = 1; r < nranks; r++) {
        if (lens[r] < 0) {
          status = 2;
          continue;
        }
        char *rb = malloc((size_t)lens[r] + 1);
        MPI_Recv(rb, (int)lens[r], MPI_CHAR, r, 7, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        rb[lens[r]] = '\0';
        for (char *p = rb; *p;) {
          char *nl = strchr(p, '\n');
          size_t ll = (size_t)(nl - p) + 1;
          size_t idx = sweep_row_index(p, ll);
          if (idx < c->sw.npoints && rows[idx] == NULL) {
            rows[idx] = malloc(ll + 1);
            memcpy(rows[idx], p, ll);
            rows[idx][ll] = '\0';
          }
          p = nl + 1;
        }
        free(rb);
      }
      free(lens);
    } else if (buf != NULL) {
      MPI_Send(buf, (int)blen, MPI_CHAR, 0, 7, MPI_COMM_WORLD);
    }
    free(buf);
  }
  return status;
}
#endif

/* Stage 7: rank 0 writes the CSV (and the plot); the journal goes once the CSV is complete.
 * Returns the exit status: 1 if any point failed. */
static int sweep_write(sweep_cli *c, int status) {
  int rank = c->rank;
  char **rows = c->rows;
  const sweep_grid *sw = &c->sw;
  if (status == 0 && rank == 0) {
    for (size_t i = 0; i < sw->npoints; i++) {
      if (rows[i] == NULL) {
        fprintf(stderr, "hyperbubble sweep: internal error: point %zu missing\n", i);
        status = 2;
        break;
      }
    }
    if (status == 0) {
      status = write_csv(c->out, c->header, rows, sw->npoints);
    }
    if (status == 0) {
      int failed = count_failed(rows, sw->npoints, sw->nmeasures, sw->naxes);
      if (failed > 0) {
        fprintf(stderr, "hyperbubble sweep: %d of %zu points failed (see their status)\n", failed,
                sw->npoints);
      }
      if (c->png != NULL && sw->naxes <= 2 && plot(sw, c->out, c->png) != 0) {
        status = 2;
      } else if (c->png != NULL && sw->naxes > 2) {
        fprintf(stderr, "hyperbubble sweep: --plot draws 1 or 2 varied keys, not %zu\n", sw->naxes);
        status = 2;
      }
      if (status == 0 && failed > 0) {
        status = 1;
      }
    }
  }
#ifdef HB_SWEEP_MPI
  int wrote = status == 0 || status == 1;
  MPI_Bcast(&wrote, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (wrote) {
    remove(c->jpath); /* the CSV is complete: the journal is no longer needed */
  }
  MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
#else
  if (status == 0 || status == 1) {
    remove(c->jpath);
  }
#endif
  return status;
}

int hb_cli_sweep(int argc, char **argv) {
  int rank = 0, nranks = 1;
#ifdef HB_SWEEP_MPI
  int mpi_inited = 0;
  MPI_Initialized(&mpi_inited);
  if (!mpi_inited) {
    MPI_Init(&argc, &argv);
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
#define HB_EXIT(code)                                                                              \
  do {                                                                                             \
    MPI_Finalize();                                                                                \
    return (code);                                                                                 \
  } while (0)
#else
#define HB_EXIT(code) return (code)
#endif
  sweep_cli c;
  memset(&c, 0, sizeof c);
  sweep_init(&c.sw);
  c.kernel_mode = "auto";
  c.lanes_mode = "auto";
  c.rank = rank;
  c.nranks = nranks;
  c.j.fd = -1;
  char err[1024];
  int rc = sweep_parse_args(&c, argc, argv, err, sizeof err);
  if (rc == 1) {
    sweep_free(&c.sw);
    HB_EXIT(0);
  }
  if (rc == 0 && check_outputs(&c.sw, c.out, c.png, c.kernel_mode, nranks, rank) != 0) {
    sweep_free(&c.sw);
    HB_EXIT(2);
  }
  if (rc != 0) {
    if (rank == 0) {
      fprintf(stderr, "hyperbubble sweep: %s\n", err);
      if (argc <= 1) {
        sweep_help(stderr);
      }
    }
    sweep_free(&c.sw);
    HB_EXIT(2);
  }
#ifdef _OPENMP
  if (c.threads > 0) {
    omp_set_num_threads((int)c.threads);
  }
#endif

  c.header = sweep_header(&c.sw);
  c.rows = calloc(c.sw.npoints, sizeof *c.rows);
  c.todo = malloc(c.sw.npoints * sizeof *c.todo);
  if (c.header == NULL || c.rows == NULL || c.todo == NULL) {
    fprintf(stderr, "hyperbubble sweep: out of memory for %zu points\n", c.sw.npoints);
    free(c.header);
    free(c.rows);
    free(c.todo);
    sweep_free(&c.sw);
    HB_EXIT(2);
  }
  c.expect_fields = 1 + c.sw.naxes + c.sw.nmeasures + 2;
  c.j.last_flush = c.j.last_sync = now_s();

  int status = sweep_open_journal(&c);
  status = sweep_open_kernel(&c, status);
  status = sweep_load_journal(&c, status);
  status = sweep_compute(&c, status);
  free(c.j.pending);
#ifdef HB_SWEEP_MPI
  status = sweep_gather(&c, status);
#endif
  status = sweep_write(&c, status);

  for (size_t i = 0; i < c.sw.npoints; i++) {
    free(c.rows[i]);
  }
  free(c.rows);
  free(c.todo);
  free(c.header);
  sweep_kernel_close(&c.sw, c.kernel_handle);
  sweep_free(&c.sw);
  HB_EXIT(status);
}
