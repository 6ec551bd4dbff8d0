/*
 * test_peer.c — IMRv2's published trajectories (../shared/peer-references/imrv2, set-ups in
 * its README): the polytropic control ref_km_nhkv.csv (examples/laser_cavitation_gel.toml to
 * 120 us) and gas heat transfer with a cold wall, ref_bubtherm.csv
 * (examples/imrv2_bubtherm.toml), on our Chebyshev grid converged and on IMRv2's own
 * second-order grid, and with conduction in the medium, ref_medtherm.csv
 * (examples/imrv2_medtherm.toml).  R/R_max at 300 times; docs/thermal.md discusses the numbers.
 * Skipped (77) where the references are not checked out.
 */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hyperbubble.h"

#define NREF 300

static int read_col(const char *name, double *v) {
  char path[4096];
  snprintf(path, sizeof path, "%s/%s", HB_PEER_DIR, name);
  FILE *fp = fopen(path, "r");
  if (fp == NULL) {
    return -1;
  }
  int n = 0;
  while (n < NREF && fscanf(fp, "%lf", &v[n]) == 1) {
    n++;
  }
  fclose(fp);
  return n == NREF ? 0 : -2;
}

/* R/R_max (R_max = 225 um) at the reference times; 0 or -1. */
static int run(const char *scene, const char *const *sets, const double *t, double *R,
               hb_summary *u) {
  char path[4096], err[1024];
  snprintf(path, sizeof path, "%s/examples/%s", HB_SOURCE_DIR, scene);
  hb_scene *s = NULL;
  hb_solver *v = NULL;
  int rc = hb_scene_load(path, &s, err, sizeof err);
  for (size_t i = 0; rc == 0 && sets != NULL && sets[i] != NULL; i++) {
    rc = hb_scene_set(s, sets[i], err, sizeof err);
  }
  if (rc == 0) {
    rc = hb_solver_alloc(s, HB_RECORD_SERIES, &v, err, sizeof err);
  }
  if (rc == 0) {
    rc = hb_solver_set_output_times(v, t, NREF, err, sizeof err);
  }
  if (rc != 0) {
    fprintf(stderr, "%s: %s\n", scene, err);
  } else if (hb_solver_run(v) != HB_STATUS_OK || hb_solver_series_length(v) != NREF) {
    rc = -1;
  } else {
    for (int i = 0; i < NREF; i++) {
      R[i] = hb_solver_series(v)[i].R / 225e-6;
    }
    *u = *hb_solver_summary(v);
  }
  hb_solver_free(v);
  hb_scene_free(s);
  return rc == 0 ? 0 : -1;
}

static int cmp_dbl(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static void dev(const double *a, const double *b, double *max, double *med) {
  double d[NREF];
  for (int i = 0; i < NREF; i++) {
    d[i] = fabs(a[i] - b[i]);
  }
  qsort(d, NREF, sizeof d[0], cmp_dbl);
  *max = d[NREF - 1];
  *med = d[NREF / 2];
}

/* argv[1]: "gas" (the control and bubtherm), "medium" (medtherm), "vapour" (masstrans and
 * masstrans_medtherm), else all: three ctest entries, each under 30 s */
int main(int argc, char **argv) {
  gsl_set_error_handler_off();
  const int gas = argc < 2 || strcmp(argv[1], "gas") == 0;
  const int medium = argc < 2 || strcmp(argv[1], "medium") == 0;
  const int vapour = argc < 2 || strcmp(argv[1], "vapour") == 0;
  double t[NREF], km[NREF], bt[NREF], R[NREF], R64[NREF], mx, md;
  hb_summary u, u64;
  if (read_col("ref_t.csv", t) != 0 || read_col("ref_km_nhkv.csv", km) != 0 ||
      read_col("ref_bubtherm.csv", bt) != 0) {
    printf("no peer references under %s: skipped\n", HB_PEER_DIR);
    return 77;
  }
  t[NREF - 1] = fmin(t[NREF - 1], 120e-6);
  int fail = 0;
  if (gas) {
    /* polytropic control: the existing model; PyIMR's port matched to 8.6e-6 */
    const char *km_sets[] = {"solve.t_end=120e-6", NULL};
    if (run("laser_cavitation_gel.toml", km_sets, t, R, &u) != 0) {
      return 1;
    }
    dev(R, km, &mx, &md);
    printf("ref_km_nhkv: max |dR/R_max| = %.3e, median %.3e\n", mx, md);
    fail |= !(mx < 2e-5);

    /* heat transfer: ours at N = 32 and 64 (converged to < 5e-4: against N = 128 at rtol 1e-10
     * 2.3e-4 and 1.1e-4, docs/thermal.md), and against IMRv2 */
    const char *n64[] = {"thermal.bubble_points=64", NULL};
    if (run("imrv2_bubtherm.toml", NULL, t, R, &u) != 0 ||
        run("imrv2_bubtherm.toml", n64, t, R64, &u64) != 0) {
      return 1;
    }
    dev(R, R64, &mx, &md);
    printf("bubtherm: N = 32 against N = 64: max %.3e, median %.3e\n", mx, md);
    fail |= !(mx < 5e-4);
    dev(R64, bt, &mx, &md);
    printf("ref_bubtherm: max |dR/R_max| = %.3e, median %.3e (N = 64)\n", mx, md);
    fail |= !(mx < 5e-2 && md < 3e-3);
    /* the same model on IMRv2's own grid (thermal.grid = "fd2", 25 points): IMRv2 to the size of
     * its Kirchhoff-inverse defect (README defect 1: PyIMR's corrected model is 2.35e-4 off) */
    const char *fd2[] = {"thermal.grid=fd2", "thermal.bubble_points=25", NULL};
    double Rfd[NREF];
    hb_summary ufd;
    if (run("imrv2_bubtherm.toml", fd2, t, Rfd, &ufd) != 0) {
      return 1;
    }
    dev(Rfd, bt, &mx, &md);
    printf("ref_bubtherm against fd2, N = 25: max %.3e, median %.3e\n", mx, md);
    fail |= !(mx < 5e-4 && md < 2e-5);
    /* the gas amount: at rest at T_inf the bubble returns to R_eq = R_max/6; ours holds its gas
     * (drift 2.4e-5, the time integration's) and ends 3e-5 above R_eq (the gas still a little
     * warm), IMRv2's settles 1.2% lower (3.7% of the gas lost by its grid) */
    double ours = R64[NREF - 1] * 6.0 - 1.0, theirs = bt[NREF - 1] * 6.0 - 1.0;
    printf("R(120 us)/R_eq - 1: ours %.2e (N = 64, gas drift %.1e), IMRv2 %.2e\n", ours,
           u64.gas_mass_drift, theirs);
    fail |= !(fabs(ours) < 1e-4 && u64.gas_mass_drift < 1e-4 && theirs < -1e-2);
  }
  double Rm[NREF];
  hb_summary um;
  if (medium) {
    /* conduction in the medium (examples/imrv2_medtherm.toml): on IMRv2's grids (fd2, N = M = 25,
     * L = 2) to the size of its Kirchhoff-inverse defect (PyIMR's corrected model: 2.07e-4);
     * ours (N = 48, M = 24, L = 0.05: 3e-4 from N = 96, M = 32) differs by IMRv2's grid */
    double mt[NREF];
    if (read_col("ref_medtherm.csv", mt) != 0) {
      return 1;
    }
    const char *mfd2[] = {"thermal.grid=fd2", "thermal.bubble_points=25",
                          "thermal.medium_points=25", "thermal.medium_length=2", NULL};
    if (run("imrv2_medtherm.toml", mfd2, t, Rm, &um) != 0) {
      return 1;
    }
    dev(Rm, mt, &mx, &md);
    printf("ref_medtherm against fd2, N = M = 25: max %.3e, median %.3e\n", mx, md);
    fail |= !(mx < 5e-4 && md < 2e-5);
    const char *mconv[] = {"thermal.bubble_points=48", "thermal.medium_points=24", NULL};
    if (run("imrv2_medtherm.toml", mconv, t, Rm, &um) != 0) {
      return 1;
    }
    dev(Rm, mt, &mx, &md);
    printf("ref_medtherm: max |dR/R_max| = %.3e, median %.3e (N = 48, M = 24)\n", mx, md);
    fail |= !(mx < 5e-2 && md < 5e-3);
    /* the medium matters: IMRv2's own medtherm and bubtherm differ by 1.7e-2 */
    double Rb[NREF]; /* ours without the medium, N = 32 (5e-4 from converged) */
    hb_summary ub;
    if (run("imrv2_bubtherm.toml", NULL, t, Rb, &ub) != 0) {
      return 1;
    }
    dev(Rm, Rb, &mx, &md);
    printf("medtherm against bubtherm (ours): max %.3e\n", mx);
    fail |= !(mx > 5e-3);
  }
  if (!vapour) {
    return fail;
  }
  /* vapour, cold wall (examples/imrv2_masstrans.toml), docs/thermal.md: ours converged
   * (N = 48) and on IMRv2's grid (fd2, N = 25) */
  double mv[NREF];
  if (read_col("ref_masstrans.csv", mv) != 0) {
    return 1;
  }
  const char *v64[] = {"thermal.bubble_points=48", NULL};
  if (run("imrv2_masstrans.toml", v64, t, Rm, &um) != 0) {
    return 1;
  }
  dev(Rm, mv, &mx, &md);
  printf("ref_masstrans: max |dR/R_max| = %.3e, median %.3e (N = 48, gas drift %.1e)\n", mx, md,
         um.gas_mass_drift);
  fail |= !(mx < 8e-2 && md < 1e-2);
  /* at rest, at T_inf, with vapour at saturation: back to R_eq (the fill's equilibrium) */
  printf("masstrans R(120 us)/R_eq - 1: ours %.2e, IMRv2 %.2e\n", Rm[NREF - 1] * 6.0 - 1.0,
         mv[NREF - 1] * 6.0 - 1.0);
  fail |= !(fabs(Rm[NREF - 1] * 6.0 - 1.0) < 1e-3);
  const char *vfd2[] = {"thermal.grid=fd2", "thermal.bubble_points=25", NULL};
  if (run("imrv2_masstrans.toml", vfd2, t, Rm, &um) != 0) {
    return 1;
  }
  dev(Rm, mv, &mx, &md);
  printf("ref_masstrans against fd2, N = 25: max %.3e, median %.3e\n", mx, md);
  fail |= !(mx < 1e-2 && md < 4e-3);

  /* vapour and medium conduction, latent heat at the wall (examples/imrv2_masstrans_medtherm
   * .toml, N = 32, M = 24: 1.9e-4 from N = 48, M = 32).  IMRv2's grid is far from converged
   * here (ours on it, fd2 N = M = 25, L = 2, is 0.31 from ours converged); on it we differ
   * from IMRv2 by 3.4e-2, 4.9e-3 when we put in its T_inf/T_w factor (README defect 8) */
  double mm[NREF];
  if (read_col("ref_masstrans_medtherm.csv", mm) != 0) {
    return 1;
  }
  if (run("imrv2_masstrans_medtherm.toml", NULL, t, Rm, &um) != 0) {
    return 1;
  }
  dev(Rm, mm, &mx, &md);
  printf("ref_masstrans_medtherm: max |dR/R_max| = %.3e, median %.3e (N = 32, M = 24)\n", mx, md);
  printf("masstrans_medtherm R(120 us)/R_eq - 1: ours %.2e, IMRv2 %.2e\n", Rm[NREF - 1] * 6.0 - 1.0,
         mm[NREF - 1] * 6.0 - 1.0);
  fail |= !(mx < 0.4 && fabs(Rm[NREF - 1] * 6.0 - 1.0) < 1e-2);
  const char *mmfd2[] = {"thermal.grid=fd2", "thermal.bubble_points=25", "thermal.medium_points=25",
                         "thermal.medium_length=2", NULL};
  if (run("imrv2_masstrans_medtherm.toml", mmfd2, t, Rm, &um) != 0) {
    return 1;
  }
  dev(Rm, mm, &mx, &md);
  printf("ref_masstrans_medtherm against fd2, N = M = 25: max %.3e, median %.3e\n", mx, md);
  fail |= !(mx < 5e-2 && md < 1e-2);
  return fail;
}
