/*
 * hb_sweep.h — parameter sweeps over scene keys (`hyperbubble sweep`, docs/design.md "Sweeps").
 *
 * A sweep is a grid (the Cartesian product of one axis per varied key, the last axis varying
 * fastest), a list of measures, and a base scene (a file plus --set overrides).  Each point is
 * solved from a fresh copy of the scene, so a point depends only on its own values: the CSV is
 * the same whatever the thread count, the MPI rank count, or the order in which points ran.
 *
 * Nothing here prints or exits; functions return 0 or an hb_error with a message.  The objects
 * are read-only once built, so any number of threads may call sweep_point on one sweep.
 */
#ifndef SWEEP_GRID_H
#define SWEEP_GRID_H

#include <stddef.h>

#include "hb_events.h"
#include "hb_kernel.h"
#include "hyperbubble.h"

#define SWEEP_MAX_AXES 8
#define SWEEP_MAX_MEASURES 16
#define SWEEP_MAX_SETS 64

typedef enum sweep_scale { SWEEP_LIN, SWEEP_LOG, SWEEP_LIST } sweep_scale;

typedef struct sweep_axis {
  char key[128];     /* scene key, as for hb_scene_set ("forcing.frequency") */
  sweep_scale scale; /* lin/log grid or an explicit list */
  size_t n;          /* values on this axis */
  char **text;       /* value as written into "key=value" and into the CSV (%.17g) */
} sweep_axis;

typedef enum hb_measure_kind {
  HB_M_AMPLITUDE,     /* mean (R_max,i - R0)/R0 over maxima with t >= t_end/2 (§3.2) */
  HB_M_R_MAX,         /* R_max/R0 */
  HB_M_R_MIN,         /* R_min/R0 */
  HB_M_RDOT_MAX_ABS,  /* m/s */
  HB_M_COLLAPSE_TIME, /* s: first located minimum */
  HB_M_R_MIN_FIRST,   /* m */
  HB_M_T_MIN_FIRST,   /* s */
  HB_M_R_FINAL,       /* m */
  HB_M_T_FINAL,       /* s */
  HB_M_MACH_MAX,
  HB_M_STEPS,
  HB_M_REJECTED_STEPS,
  HB_M_RHS_EVALS,
  HB_M_N_MINIMA,
  HB_M_N_MAXIMA,
  /* closed-form analysis of the point's scene (hb_analyze), no solve needed: */
  HB_M_F_PEAK,         /* Hz: peak frequency (3.5); empty where (3.5) has no real root */
  HB_M_F_NATURAL,      /* Hz: (3.5) with nu = 0 */
  HB_M_OMEGA2_NATURAL, /* rad^2/s^2: omega_n^2 at R0, > 0 iff the equilibrium is stable */
  HB_M_T_MAX,          /* K: peak centre temperature (thermal scenes) */
  HB_M_GAS_MASS_DRIFT  /* max |m(t)/m(0) - 1| of the non-condensable gas (thermal scenes) */
} hb_measure_kind;

typedef struct sweep_grid {
  char scene_path[4096];
  size_t nset;
  char *sets[SWEEP_MAX_SETS]; /* base overrides, applied before the varied keys */
  size_t naxes;
  sweep_axis axes[SWEEP_MAX_AXES];
  size_t nmeasures;
  hb_measure_kind measures[SWEEP_MAX_MEASURES];
  size_t npoints;
  unsigned record; /* HB_RECORD_* the measures need */
  int solve;       /* some measure needs a solver run */
  int analyze;     /* some measure needs hb_analyze */
  char scene_sha256[65];
  /* The scene file with the --set overrides, parsed once by sweep_finish; each point starts
   * from a copy (hb_scene_clone), which only reads it. */
  hb_scene *base;
  /* A compiled kernel (hb_kernel.h) that solves the points, or NULL for the generic runtime.
   * Set by the CLI (cli_sweep_kernel.c) after sweep_finish; kernel_id (what it was compiled
   * for, and its cache key) enters the fingerprint, so a journal is resumed by the same
   * solver.  A point the kernel refuses (HB_KERNEL_MISMATCH) is solved by the runtime, and its
   * row says so. */
  hb_kernel_solve_fn kernel;
  char kernel_id[1200];
  /* The kernel's lane path (hb_kernel_lanes) and the width the sweep runs it at (0: the scalar
   * path); set by the CLI (--lanes), only for sweeps whose measures all come from a solve. */
  hb_kernel_lanes_fn lanes;
  int lane_width;
} sweep_grid;

/* Column name of a measure in the CSV (units in the name, as in the series CSV). */
const char *hb_measure_column(hb_measure_kind m);
/* Unit of a measure for plot labels ("" when dimensionless). */
const char *hb_measure_unit(hb_measure_kind m);

/* Build a sweep; sweep_free releases it (safe on a zeroed or partly built one). */
void sweep_init(sweep_grid *sw);
int sweep_add_set(sweep_grid *sw, const char *assignment, char *err, size_t errlen);
/* "KEY=START:STOP:N[:log|:lin]" or "KEY=v1,v2,..." */
int sweep_add_axis(sweep_grid *sw, const char *spec, char *err, size_t errlen);
/* amplitude, R_max, R_min, Rdot_max_abs, collapse_time, a summary key, or f_peak, f_natural,
 * omega2_natural (hb_analyze) */
int sweep_add_measure(sweep_grid *sw, const char *name, char *err, size_t errlen);
/* Checks the sweep (at least one axis and measure, point count) and loads the base scene once
 * to report errors in the file or the --set overrides before anything runs. */
int sweep_finish(sweep_grid *sw, char *err, size_t errlen);
void sweep_free(sweep_grid *sw);

/* Value index on each axis of point `index` (last axis fastest). */
void sweep_coords(const sweep_grid *sw, size_t index, size_t coords[SWEEP_MAX_AXES]);

/* The CSV header line, '\n'-terminated, into a new string (NULL: no memory). */
char *sweep_header(const sweep_grid *sw);

/* A 64-bit fingerprint (hex) of everything that determines the rows: the scene file's bytes,
 * overrides, axes, measures and library version.  A journal from another sweep is refused. */
void sweep_fingerprint(const sweep_grid *sw, char out[17]);

/* Solve point `index` and return its CSV row ('\n'-terminated, a new string; NULL: no
 * memory).  A point that fails keeps its status and message in the row; *ok is set to 1 when
 * the status is "ok". */
char *sweep_point(const sweep_grid *sw, size_t index, int *ok);

/* The lane path's parts of sweep_point: the point's scene (0, or an hb_error: the point is
 * then for sweep_point, which reports it), and the row of a point the kernel solved (sm, and
 * the amplitude accumulated from its events; needs sw->analyze == 0). */
int sweep_point_scene(const sweep_grid *sw, size_t index, hb_scene **out);
char *sweep_point_solved(const sweep_grid *sw, size_t index, const hb_scene *scene,
                         const hb_summary *sm, const hb_amplitude *acc, int *ok);

/* Index at the start of a row ("12,..."), or (size_t)-1 if the text does not start so. */
size_t sweep_row_index(const char *row, size_t len);

#endif
