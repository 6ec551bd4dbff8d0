/*
 * test_medium.c — heat conduction in the medium (docs/thermal.md (M1)-(M4)): the cold-liquid
 * limit, the gas amount, convergence in thermal.medium_points, the wall temperature.
 *
 * The base scene: an air bubble of R0 = 10 um in water, released at rest from R(0) = 2.5 R0
 * (Rayleigh-Plesset, Newtonian, no surface tension), 10 us: a collapse to T_max ~ 2500 K.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hyperbubble.h"

#define NT 201 /* sample times, every 50 ns */

static const char *BASE = "schema = 1\n"
                          "[medium]\nmodel = \"newtonian\"\ndensity = 1000.0\n"
                          "sound_speed = 1500.0\nviscosity = 1.0e-3\nsurface_tension = 0.0\n"
                          "[bubble]\nradius = 10.0e-6\ninitial_radius = %.17g\n"
                          "initial_velocity = 0.0\npolytropic_exponent = 1.4\n"
                          "[forcing]\ntype = \"constant\"\nambient_pressure = 101325.0\n"
                          "[solve]\nequation = \"rayleigh_plesset\"\nt_end = 10.0e-6\n"
                          "rtol = %.17g\natol = %.17g\n"
                          "[thermal]\ngas = \"heat_transfer\"\nbubble_points = %d\n";

/* R/R0 and T_wall/T_inf at the NT sample times, the summary into *u.  0 or -1. */
/* R_init < 20 um: the mild release of the conservation check, at rtol 1e-14 and N = 24, where
 * the drift of (T4) is the time integration's (thermal.test_thermal's gas amount) */
static int solve(double R_init, const char *extra, double *R, double *Tw, hb_summary *u) {
  char text[4096], err[1024], base[2048];
  const int mild = R_init < 20e-6;
  snprintf(base, sizeof base, BASE, R_init, mild ? 1e-14 : 1e-10, mild ? 1e-16 : 1e-14,
           mild ? 24 : 16);
  snprintf(text, sizeof text, "%s%s", base, extra);
  hb_scene *s = NULL;
  hb_solver *v = NULL;
  if (hb_scene_load_string(text, "medium-test", &s, err, sizeof err) != 0) {
    print_error("scene: %s\n", err);
    return -1;
  }
  double t[NT];
  const hb_config *c = hb_scene_config(s);
  for (int i = 0; i < NT; i++) {
    t[i] = c->t_end * i / (NT - 1);
  }
  int ok = hb_solver_alloc(s, HB_RECORD_SERIES, &v, err, sizeof err) == 0 &&
           hb_solver_set_output_times(v, t, NT, err, sizeof err) == 0 &&
           hb_solver_run(v) == HB_STATUS_OK && hb_solver_series_length(v) == NT;
  for (int i = 0; ok && i < NT; i++) {
    R[i] = hb_solver_series(v)[i].R / c->radius;
    Tw[i] = hb_solver_series(v)[i].T_wall / c->ambient_temperature;
  }
  if (ok) {
    *u = *hb_solver_summary(v);
  }
  hb_solver_free(v);
  hb_scene_free(s);
  return ok ? 0 : -1;
}

static double maxdiff(const double *a, const double *b) {
  double d = 0.0;
  for (int i = 0; i < NT; i++) {
    d = fmax(d, fabs(a[i] - b[i]));
  }
  return d;
}

static int medium_run(double R_init, double K, double D, int M, double L, double *R, double *Tw,
                      hb_summary *u) {
  char extra[512];
  snprintf(extra, sizeof extra,
           "medium_conduction = true\nmedium_conductivity = %.17g\nmedium_diffusivity = %.17g\n"
           "medium_points = %d\nmedium_length = %.17g\n",
           K, D, M, L);
  return solve(R_init, extra, R, Tw, u);
}

/* (a) A medium that conducts far better than water holds the wall at T_inf: the cold-liquid
 * wall.  The wall's rise is set by K_gas/K_m and the deviation falls with it. */
static void test_cold_liquid_limit(void **state) {
  (void)state;
  double cold[NT], Tc[NT], r1[NT], t1[NT], r2[NT], t2[NT];
  hb_summary u;
  assert_int_equal(solve(25e-6, "", cold, Tc, &u), 0);
  assert_int_equal(medium_run(25e-6, 0.55e2, 1.3e-7, 16, 0.05, r1, t1, &u), 0);
  assert_int_equal(medium_run(25e-6, 0.55e4, 1.3e-7, 16, 0.05, r2, t2, &u), 0);
  double d1 = maxdiff(r1, cold), d2 = maxdiff(r2, cold), w1 = 0.0, w2 = 0.0;
  for (int i = 0; i < NT; i++) {
    w1 = fmax(w1, t1[i] - 1.0), w2 = fmax(w2, t2[i] - 1.0);
  }
  print_message("K_m = 100, 10^4 K_water: max |dR|/R0 %.2e, %.2e; wall rise %.2e, %.2e\n", d1, d2,
                w1, w2);
  assert_true(d2 < 1e-4 && d1 / d2 > 5.0);
  assert_true(w2 < 1e-3 && w1 / w2 > 5.0);
}

/* (b) The gas amount (T4) is conserved with the wall temperature free: the wall value enters
 * the quadrature of (T4) and the flux of (T1), both through the same solved wall. */
static void test_gas_amount(void **state) {
  (void)state;
  double R[NT], Tw[NT];
  hb_summary u;
  assert_int_equal(medium_run(15e-6, 0.55, 1.3e-7, 16, 0.05, R, Tw, &u), 0);
  double wmax = 0.0;
  for (int i = 0; i < NT; i++) {
    wmax = fmax(wmax, Tw[i]);
  }
  print_message("water: T_max %.0f K, wall up to %.4f T_inf, gas drift %.2e\n", u.T_max, wmax,
                u.gas_mass_drift);
  assert_true(u.gas_mass_drift < 1e-10);
  assert_true(Tw[0] == 1.0 && wmax > 1.0 + 1e-4 && wmax < 1.2);
  assert_true(u.T_max > 400.0);
}

/* (c) Convergence in thermal.medium_points (Chebyshev in xi): R(t) against M = 48. */
static void test_medium_convergence(void **state) {
  (void)state;
  static const int Ms[] = {6, 8, 12, 16, 24, 32};
  double ref[NT], Tw[NT], R[NT], e[6];
  hb_summary u;
  assert_int_equal(medium_run(25e-6, 0.55, 1.3e-7, 48, 0.05, ref, Tw, &u), 0);
  for (int k = 0; k < 6; k++) {
    assert_int_equal(medium_run(25e-6, 0.55, 1.3e-7, Ms[k], 0.05, R, Tw, &u), 0);
    e[k] = maxdiff(R, ref);
    print_message("M = %d: max |dR|/R0 against M = 48: %.2e\n", Ms[k], e[k]);
  }
  /* spectral: doubling M gains > 30x (measured 90x, 85x, 24x; order q would give 2^q), down
   * to the time integration's ~5e-6 at M = 24 and 32 */
  assert_true(e[2] < e[0] / 30.0 && e[3] < e[1] / 30.0 && e[4] < e[2] / 10.0);
  assert_true(e[4] < 1e-5 && e[5] < 1e-5);
}

int main(void) {
  gsl_set_error_handler_off();
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_cold_liquid_limit),
      cmocka_unit_test(test_gas_amount),
      cmocka_unit_test(test_medium_convergence),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
