/*
 * test_thermal_jac.c — the Jacobian of a thermal scene (src/lib/hb_thermal_jac.c) against
 * central differences of hb_rhs_thermal, on the Chebyshev and the fd2 grid, Rayleigh-Plesset
 * and Keller-Miksis (with a harmonic drive, so the tau column matters), at a state away from
 * rest: a compressed hot bubble moving inwards with a non-trivial temperature field.
 *
 * Tolerance: central differences with step h ~ eps^(1/3) |y| have truncation error
 * O(h^2 |f'''|) and rounding O(eps |f|/h), about 1e-10 relative to the row's scale here
 * (the rows reach |J| ~ N^4 chi from D2); a wrong term of the chain rule is O(1) relative.
 * Asserted: |J - J_fd| <= 1e-8 (max |row| + 1) in the rows from derive/scene_thermal_jac.py,
 * 1e-7 in the row of v (its tau column is a forward difference, O(sqrt(eps))).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hb_internal.h"
#include "hb_thermal.h"
#include "hb_thermal_jac.h"
#include "hyperbubble.h"

static const char *SCENE =
    "schema = 1\n"
    "[medium]\nmodel = \"neo_hookean\"\ndensity = 1064.0\nsound_speed = 1484.0\n"
    "viscosity = 0.1\nsurface_tension = 0.07\n[medium.parameters]\nshear_modulus = 2.5e3\n"
    "[bubble]\nradius = 37.5e-6\ninitial_radius = 225.0e-6\ninitial_velocity = 0.0\n"
    "polytropic_exponent = 1.4\n"
    "[forcing]\ntype = \"harmonic\"\nambient_pressure = 101325.0\namplitude = 5e4\n"
    "frequency = 1e5\n"
    "[thermal]\ngas = \"heat_transfer\"\nbubble_points = %d\n%s"
    "[solve]\nequation = \"%s\"\nt_end = 120.0e-6\n";

/* mass transfer (docs/thermal.md (V1)-(V6)), the example's water-vapour constants */
static const char *VAPOUR = "mass_transfer = true\nsaturation_a = 1.17e11\nsaturation_b = 5200.0\n"
                            "vapour_diffusivity = 24.2e-6\nvapour_molar_mass = 18.01528e-3\n"
                            "gas_molar_mass = 28.966e-3\nvapour_conductivity_a = 3.30e-5\n"
                            "vapour_conductivity_b = 1.742e-2\n";

/* the largest deviation over the rows but 1, and over row 1 (v: generated too, but its tau
 * column, the forcing's, is forward differences with step sqrt(eps): O(1e-8)) in *dv */
/* conduction in the medium, water */
static const char *MEDIUM = "medium_conduction = true\nmedium_conductivity = 0.55\n"
                            "medium_points = 10\n";

/* vapour: 0 dry, 1 and 2 with vapour (2: near saturation), 3 dry with conduction in the medium,
 * 4 vapour and the medium (near saturation, warm medium) */
static double check(const char *equation, const char *grid, int vapour, double *dv) {
  char text[4096], err[512];
  char both[1024];
  snprintf(both, sizeof both, "%s%s", VAPOUR,
           "medium_conduction = true\nmedium_conductivity = 0.55\nmedium_points = 8\n");
  const char *extra = vapour == 4 ? both : vapour == 3 ? MEDIUM : vapour ? VAPOUR : "";
  snprintf(text, sizeof text, SCENE,
           vapour == 4                  ? 8
           : vapour == 1 || vapour == 2 ? 10
                                        : 12,
           extra, equation);
  hb_scene *sc = NULL;
  assert_int_equal(hb_scene_load_string(text, "jac-test", &sc, err, sizeof err), 0);
  if (grid != NULL) {
    assert_int_equal(hb_scene_set(sc, grid, err, sizeof err), 0);
  }
  const hb_config *cfg = hb_scene_config(sc);
  hb_forcing f;
  assert_int_equal(hb_forcing_init(&f, cfg, 0), 0);
  hb_rhs_ctx c;
  hb_rhs_setup(&c, cfg, &f);
  hb_thermal *th = NULL;
  assert_int_equal(hb_thermal_alloc(cfg, c.R0, c.U, c.p0, &th), 0);
  c.th = th;
  assert_true(hb_thermal_jac_covers(th));
  const size_t n = th->dim;
  const int N = th->n;
  double y[HB_THERMAL_MAX_DIM], J[HB_THERMAL_MAX_DIM * 24], Jt[HB_THERMAL_MAX_DIM];
  double fp[HB_THERMAL_MAX_DIM], fm[HB_THERMAL_MAX_DIM], yy[HB_THERMAL_MAX_DIM];
  assert_true(n <= 24);
  for (int k = 1; vapour && k < N; k++) { /* vapour-rich core, k_w(p) at the wall */
    const double r = th->y[k];
    y[th->koff + k - 1] = 0.05 + 0.3 * (1.0 - r * r);
  }
  y[0] = 0.4, y[1] = -0.8, y[2] = 30.0;
  for (int k = 1; k < N; k++) { /* hot core, cold wall: phi = 3 (1 - y^2) + (1 - y^4) */
    const double r = th->y[k];
    y[2 + k] = 3.0 * (1.0 - r * r) + (1.0 - r * r * r * r);
  }
  for (int i = 1; vapour >= 3 && i < th->m - 1; i++) { /* warm medium near the wall (with
                                                        * vapour 1.5 K: p_v,sat(T_w) < p_B) */
    y[2 + N - 1 + i] = (vapour == 4 ? 0.005 : 0.8) * (1.0 + cos(M_PI * i / (th->m - 1))) / 2.0;
  }
  if (vapour == 2 ||
      vapour == 4) { /* expanded, cool, p_B near p_v,sat: k_w = 0.55, dk_w/dp_B of order 1e1 */
    y[0] = 3.0, y[1] = 0.5, y[2] = 0.05;
    for (int k = 1; k < N; k++) {
      const double r = th->y[k];
      y[2 + k] = -0.02 * (1.0 - r * r);
      y[th->koff + k - 1] = 0.55 + 0.2 * (1.0 - r * r);
    }
  }
  const double tau = 0.37;
  assert_int_equal(hb_thermal_jacobian(tau, y, J, Jt, &c), 0);
  double worst = 0.0;
  *dv = 0.0;
  for (size_t i = 0; i < n; i++) {
    double scale = 1.0, dev = 0.0;
    for (size_t j = 0; j <= n; j++) { /* j = n: the tau column */
      const double base = j < n ? y[j] : tau;
      const double h = cbrt(DBL_EPSILON) * fmax(fabs(base), 1e-2);
      memcpy(yy, y, n * sizeof *yy);
      if (j < n) {
        yy[j] = base + h;
      }
      assert_int_equal(hb_rhs_thermal(j < n ? tau : tau + h, yy, fp, &c), 0);
      if (j < n) {
        yy[j] = base - h;
      }
      assert_int_equal(hb_rhs_thermal(j < n ? tau : tau - h, yy, fm, &c), 0);
      const double fd = (fp[i] - fm[i]) / (2.0 * h), an = j < n ? J[i * n + j] : Jt[i];
      scale = fmax(scale, fabs(fd));
      dev = fmax(dev, fabs(an - fd));
    }
    if (i == 1) {
      *dv = dev / scale;
    } else {
      worst = fmax(worst, dev / scale);
    }
  }
  print_message("%s %s%s: max |J - J_fd| / row scale = %.2e (row of v: %.2e)\n", equation,
                grid != NULL ? grid : "chebyshev",
                vapour == 4   ? ", vapour and medium conduction"
                : vapour == 3 ? ", medium conduction"
                : vapour == 2 ? ", vapour near saturation"
                : vapour      ? ", vapour"
                              : "",
                worst, *dv);
  hb_thermal_free(th);
  hb_forcing_free(&f);
  hb_scene_free(sc);
  return worst;
}

static void test_jacobian(void **state) {
  (void)state;
  double dv;
  assert_true(check("rayleigh_plesset", NULL, 0, &dv) < 1e-8);
  assert_true(dv < 1e-7);
  assert_true(check("keller_miksis", NULL, 0, &dv) < 1e-8);
  assert_true(dv < 1e-7);
  assert_true(check("keller_miksis", "thermal.grid=\"fd2\"", 0, &dv) < 1e-8);
  assert_true(dv < 1e-7);
  /* with vapour on the cold wall: both fields, k_w(p) */
  assert_true(check("rayleigh_plesset", NULL, 1, &dv) < 1e-8);
  assert_true(dv < 1e-7);
  assert_true(check("keller_miksis", NULL, 1, &dv) < 1e-8);
  assert_true(dv < 1e-7);
  assert_true(check("keller_miksis", "thermal.grid=\"fd2\"", 1, &dv) < 1e-8);
  assert_true(dv < 1e-7);
  /* dry with conduction in the medium: the wall temperature of (M3) in every row */
  assert_true(check("rayleigh_plesset", NULL, 3, &dv) < 1e-8);
  assert_true(dv < 1e-7);
  assert_true(check("keller_miksis", "thermal.grid=\"fd2\"", 3, &dv) < 1e-8);
  assert_true(dv < 1e-7);
  /* vapour and the medium: the wall of (M3') by its implicit derivative */
  assert_true(check("keller_miksis", NULL, 4, &dv) < 1e-8);
  assert_true(dv < 1e-7);
  assert_true(check("keller_miksis", NULL, 2, &dv) < 1e-8); /* where k_w(p) weighs */
  assert_true(dv < 1e-7);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_jacobian)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
