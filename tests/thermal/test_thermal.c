/*
 * test_thermal.c — heat transfer in the gas (docs/thermal.md) against the numbers its limits,
 * its conservation law, its discretisation and a peer code fix.
 *
 * The base scene: an air bubble of R0 = 10 um in water, released at rest from R(0) = 1.5 R0
 * (Rayleigh-Plesset, Newtonian, no surface tension), 10 us; its gas is filled isothermally, so
 * p_B(0) = p_G0 (R0/R(0))^3 with p_G0 = p0.  The Peclet number Pe = R0 U / D with
 * D = K (gamma - 1) T_inf/(gamma p0) the gas's thermal diffusivity at rest: 4.4 with air's K.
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

#define NT 201                                           /* sample times, every 50 ns */
static const double K_AIR = 5.28e-5 * 298.15 + 1.165e-2; /* K(T_inf), W/(m K) */

static const char *BASE = "schema = 1\n"
                          "[medium]\nmodel = \"newtonian\"\ndensity = 1000.0\n"
                          "sound_speed = 1500.0\nviscosity = 1.0e-3\nsurface_tension = 0.0\n"
                          "[bubble]\nradius = 10.0e-6\ninitial_radius = 15.0e-6\n"
                          "initial_velocity = 0.0\npolytropic_exponent = 1.4\n"
                          "[forcing]\ntype = \"constant\"\nambient_pressure = 101325.0\n"
                          "[solve]\nequation = \"rayleigh_plesset\"\nt_end = 10.0e-6\n"
                          "rtol = 1e-10\natol = 1e-12\n";

static hb_scene *scene(const char *extra, const char *const *sets) {
  char text[4096], err[1024];
  snprintf(text, sizeof text, "%s%s", BASE, extra);
  hb_scene *s = NULL;
  if (hb_scene_load_string(text, "thermal-test", &s, err, sizeof err) != 0) {
    print_error("scene: %s\n", err);
    return NULL;
  }
  for (size_t i = 0; sets != NULL && sets[i] != NULL; i++) {
    if (hb_scene_set(s, sets[i], err, sizeof err) != 0) {
      print_error("scene: %s\n", err);
      hb_scene_free(s);
      return NULL;
    }
  }
  return s;
}

/* R/R0 at the NT sample times; the summary into *u if u != NULL.  0 or -1. */
static int solve(hb_scene *s, double *R, hb_summary *u) {
  hb_solver *v = NULL;
  char err[512];
  double t[NT];
  const hb_config *c = hb_scene_config(s);
  for (int i = 0; i < NT; i++) {
    t[i] = c->t_end * i / (NT - 1);
  }
  if (s == NULL || hb_solver_alloc(s, HB_RECORD_SERIES, &v, err, sizeof err) != 0 ||
      hb_solver_set_output_times(v, t, NT, err, sizeof err) != 0) {
    hb_solver_free(v);
    return -1;
  }
  hb_status st = hb_solver_run(v);
  const hb_sample *p = hb_solver_series(v);
  int ok = st == HB_STATUS_OK && hb_solver_series_length(v) == NT;
  for (int i = 0; ok && i < NT; i++) {
    R[i] = p[i].R / c->radius;
  }
  if (u != NULL) {
    *u = *hb_solver_summary(v);
  }
  hb_solver_free(v);
  return ok ? 0 : -1;
}

static double maxdiff(const double *a, const double *b, int n) {
  double d = 0.0;
  for (int i = 0; i < n; i++) {
    d = fmax(d, fabs(a[i] - b[i]));
  }
  return d;
}

/* The thermal scene with K = f K_air (constant: A = 0), N points. */
static int thermal_run(double f, int N, double *R, hb_summary *u) {
  char extra[256];
  snprintf(extra, sizeof extra,
           "[thermal]\ngas = \"heat_transfer\"\nconductivity_a = 0.0\nconductivity_b = %.17g\n"
           "bubble_points = %d\n",
           f * K_AIR, N);
  hb_scene *s = scene(extra, NULL);
  int rc = s != NULL ? solve(s, R, u) : -1;
  hb_scene_free(s);
  return rc;
}

/* (a) Small Peclet number: the isothermal polytropic solve (k = 1, the same p_B(0)).  The
 * deviation is first order in 1/Pe (measured: 9.2e-3, 9.4e-4, 9.4e-5 in R/R0 at
 * K = 1e2, 1e3, 1e4 K_air): at 1e3 and 1e4 it must be below 2e-3 and 2e-4 and fall tenfold. */
static void test_small_peclet_isothermal(void **state) {
  (void)state;
  double iso[NT], r3[NT], r4[NT];
  const char *sets[] = {"bubble.polytropic_exponent=1", NULL};
  hb_scene *s = scene("", sets);
  assert_int_equal(solve(s, iso, NULL), 0);
  hb_scene_free(s);
  assert_int_equal(thermal_run(1e3, 12, r3, NULL), 0);
  assert_int_equal(thermal_run(1e4, 12, r4, NULL), 0);
  double d3 = maxdiff(r3, iso, NT), d4 = maxdiff(r4, iso, NT);
  print_message("Pe = 4.4e-3: max |dR/R0| = %.3e; Pe = 4.4e-4: %.3e (ratio %.2f)\n", d3, d4,
                d3 / d4);
  assert_true(d3 < 2e-3 && d4 < 2e-4);
  assert_true(d3 / d4 > 8.0 && d3 / d4 < 12.0);
}

/* (a) Large Peclet number: the adiabatic polytropic solve (k = gamma = 1.4) holding the same
 * p_B(0): p_G0 = p0 (R(0)/R0)^(3 gamma - 3).  The heat lost through the thin layer at the cold
 * wall goes as Pe^(-1/2) (measured 3.9e-2, 1.5e-2, 5.4e-3 at K = 1e-3, 1e-4, 1e-5 K_air; the
 * last resolved at N = 24 to 7e-4, 13%): below 2e-2 at 1e-4 and 7e-3 at 1e-5, falling by 2 to 4.
 */
static void test_large_peclet_adiabatic(void **state) {
  (void)state;
  double ad[NT], r4[NT], r5[NT], r5b[NT];
  char pg[64];
  snprintf(pg, sizeof pg, "bubble.gas_pressure=%.17g", 101325.0 * pow(1.5, 3.0 * 1.4 - 3.0));
  const char *sets[] = {pg, NULL};
  hb_scene *s = scene("", sets);
  assert_int_equal(solve(s, ad, NULL), 0);
  hb_scene_free(s);
  assert_int_equal(thermal_run(1e-4, 24, r4, NULL), 0);
  assert_int_equal(thermal_run(1e-5, 24, r5, NULL), 0);
  assert_int_equal(thermal_run(1e-5, 32, r5b, NULL), 0);
  double d4 = maxdiff(r4, ad, NT), d5 = maxdiff(r5, ad, NT), dn = maxdiff(r5, r5b, NT);
  print_message("Pe = 4.4e4: max |dR/R0| = %.3e; Pe = 4.4e5: %.3e (ratio %.2f; N 24 vs 32: "
                "%.1e)\n",
                d4, d5, d4 / d5, dn);
  assert_true(d4 < 2e-2 && d5 < 7e-3);
  assert_true(d4 / d5 > 2.0 && d4 / d5 < 4.0);
  assert_true(dn < 0.2 * d5);
}

/* (b) The gas amount p R^3 int y^2/T dy is conserved by (T1)-(T3); their collocation
 * conserves it to the discretisation's error, the spatial part of the drift, which falls
 * spectrally with N: with thermal.conserve_gas = false and rk8pd at rtol 1e-14, whose own error
 * is below it, measured 6.05e-11, 1.02e-12, 1.5e-13 at N = 16, 20, 24 (a factor 59 from 16 to
 * 20; asserted 10: an algebraic order q would give (20/16)^q, 10 needs q > 10).  With the
 * correction (the default, hb_thermal_mass.c) the semi-discrete system holds it exactly: rk8pd
 * at N = 16 then drifts by 5.4e-14 (asserted < 1e-12 and < 1 % of the uncorrected drift), the
 * rounding and rk8pd's own error.  The BDF methods' time integration drifts by ~10^3 rtol, so
 * the 1e-10 holds at rtol 1e-14 for the default method (measured 7.6e-12 with
 * cvode_tight at N = 24; msbdf is the default of a build without SUNDIALS). */
static double drift_of(int n, const char *method, int conserve) {
  char extra[160], m[64];
  snprintf(extra, sizeof extra,
           "[thermal]\ngas = \"heat_transfer\"\nbubble_points = %d\nconserve_gas = %s\n", n,
           conserve ? "true" : "false");
  snprintf(m, sizeof m, "solve.method=%s", method != NULL ? method : "");
  const char *sets[] = {"solve.rtol=1e-14", "solve.atol=1e-16", method != NULL ? m : NULL, NULL};
  hb_scene *s = scene(extra, sets);
  assert_non_null(s);
  double R[NT];
  hb_summary u;
  assert_int_equal(solve(s, R, &u), 0);
  hb_scene_free(s);
  assert_true(u.T_max > 298.15 && u.T_max < 1000.0);
  return u.gas_mass_drift;
}

static void test_gas_mass_conserved(void **state) {
  (void)state;
  const double d24 = drift_of(24, NULL, 1);
  const double s16 = drift_of(16, "rk8pd", 0), s20 = drift_of(20, "rk8pd", 0);
  const double c16 = drift_of(16, "rk8pd", 1);
  print_message("gas amount drift %.2e at N = 24 (default method); spatial, rk8pd: %.2e, %.2e "
                "at N = 16, 20; conserved, N = 16: %.2e\n",
                d24, s16, s20, c16);
  assert_true(d24 < 1e-10);
  assert_true(s20 < 0.1 * s16);
  assert_true(c16 < 1e-12 && c16 < 0.01 * s16);
}

/* (c) Spectral convergence in thermal.bubble_points: a collapse from R(0) = 2.5 R0 (T_max
 * 2450 K), R(t) against N = 48.  Measured 9.3e-2, 1.35e-2, 1.35e-3 at N = 8, 16, 24: a
 * factor 7 to 10 for every 8 more points, geometric.  A method of order q would gain only
 * (16/24)^q from 16 to 24 (0.44 for q = 2, 0.2 for q = 4): asserted, a factor 5 each. */
static void test_spectral_convergence(void **state) {
  (void)state;
  static const int Ns[] = {8, 16, 24, 48};
  double R[4][NT], e[3];
  for (int k = 0; k < 4; k++) {
    char extra[128];
    snprintf(extra, sizeof extra, "[thermal]\ngas = \"heat_transfer\"\nbubble_points = %d\n",
             Ns[k]);
    const char *sets[] = {"bubble.initial_radius=25e-6", NULL};
    hb_scene *s = scene(extra, sets);
    assert_int_equal(solve(s, R[k], NULL), 0);
    hb_scene_free(s);
  }
  for (int k = 0; k < 3; k++) {
    e[k] = maxdiff(R[k], R[3], NT);
    print_message("N = %d: max |R - R_48|/R0 = %.3e\n", Ns[k], e[k]);
  }
  assert_true(e[1] < 0.2 * e[0]);
  assert_true(e[2] < 0.2 * e[1]);
  assert_true(e[2] < 2e-3);
}

/* Keller-Miksis, a harmonic drive, a neo-Hookean medium, events: a thermal scene runs with
 * every part of the runtime, and its gas heats when compressed. */
static void test_composes(void **state) {
  (void)state;
  const char *text =
      "schema = 1\n[medium]\nmodel = \"neo_hookean\"\ndensity = 1000.0\nsound_speed = 1500.0\n"
      "viscosity = 1.0e-3\nsurface_tension = 0.07\n[medium.parameters]\nshear_modulus = 1e4\n"
      "[bubble]\nradius = 5.0e-6\npolytropic_exponent = 1.4\n"
      "[forcing]\ntype = \"harmonic\"\nambient_pressure = 101325.0\namplitude = 1.5e5\n"
      "frequency = 2e5\n[thermal]\ngas = \"heat_transfer\"\nbubble_points = 12\n"
      "[solve]\nequation = \"keller_miksis\"\ncycles = 3\n";
  hb_scene *s = NULL;
  char err[512];
  assert_int_equal(hb_scene_load_string(text, "km", &s, err, sizeof err), 0);
  hb_solver *v = NULL;
  assert_int_equal(hb_solver_alloc(s, HB_RECORD_SERIES | HB_RECORD_EVENTS, &v, err, sizeof err), 0);
  assert_int_equal(hb_solver_run(v), HB_STATUS_OK);
  const hb_summary *u = hb_solver_summary(v);
  print_message("KM harmonic: %zu minima, T_max %.1f K, drift %.1e\n", u->n_minima, u->T_max,
                u->gas_mass_drift);
  assert_true(u->n_minima >= 3 && hb_solver_event_count(v) == u->n_minima + u->n_maxima);
  assert_true(u->T_max > 400.0);
  const hb_sample *p = hb_solver_series(v);
  assert_true(p[0].T_wall == 298.15 && p[0].T_centre == 298.15);
  hb_solver_free(v);
  hb_scene_free(s);
}

/* Mass transfer (docs/thermal.md (V1)-(V6)): the non-condensable gas amount (V6) is conserved
 * to 1e-10 at rtol 1e-14 (measured 3.9e-11; 9e-11 at rtol 1e-13 with cvode_tight, 6.9e-10 at rtol
 * 1e-12 for N = 16 ... 32, the time integration's floor), the fill is p_B(0) = p_g +
 * p_v,sat(T_inf), and vapour damps the rebound: the first minimum is deeper without it. */
static void test_vapour(void **state) {
  (void)state;
  static const char *vap = "[thermal]\ngas = \"heat_transfer\"\nbubble_points = 16\n"
                           "mass_transfer = true\nsaturation_a = 1.17e11\nsaturation_b = 5200.0\n";
  const char *fine[] = {"solve.rtol=1e-14", "solve.atol=1e-16", NULL};
  double R[NT], Rd[NT];
  hb_summary u, ud;
  hb_scene *s = scene(vap, fine);
  assert_non_null(s);
  assert_int_equal(solve(s, R, &u), 0);
  hb_scene_free(s);
  assert_int_equal(thermal_run(1.0, 16, Rd, &ud), 0); /* dry, K constant: only a sanity pair */
  print_message("vapour: non-condensable gas drift %.2e, T_max %.1f K (dry %.1f K)\n",
                u.gas_mass_drift, u.T_max, ud.T_max);
  assert_true(u.gas_mass_drift < 1e-10);
  assert_true(u.T_max > 300.0 && u.T_max < ud.T_max);
  /* and with conduction in the medium and latent heat at the wall (M3'): measured 3.8e-11 */
  {
    char both[1024];
    snprintf(both, sizeof both, "%smedium_conduction = true\nlatent_heat = 2264.76e3\n", vap);
    hb_summary um;
    hb_scene *sm = scene(both, fine);
    assert_non_null(sm);
    assert_int_equal(solve(sm, R, &um), 0);
    hb_scene_free(sm);
    print_message("vapour + medium: gas drift %.2e\n", um.gas_mass_drift);
    assert_true(um.gas_mass_drift < 1e-10);
  }
  /* the fill: p_B(0) = p0 (R0/R(0))^3 + p_sat(T_inf) (the gas at R0 in equilibrium with the
   * saturated vapour: p_g0 = p0 - p_sat) */
  s = scene(vap, NULL);
  hb_solver *v = NULL;
  char err[512];
  assert_int_equal(hb_solver_alloc(s, HB_RECORD_SERIES, &v, err, sizeof err), 0);
  assert_int_equal(hb_solver_run(v), HB_STATUS_OK);
  const double ps = 1.17e11 * exp(-5200.0 / 298.15);
  const double want = (101325.0 - ps) / (1.5 * 1.5 * 1.5) + ps;
  assert_true(fabs(hb_solver_series(v)[0].pB / want - 1.0) < 1e-14);
  /* the wall vapour fraction of the series: saturation, k = 1/(1 + (R_v/R_g) p_g/p_v) */
  const double kv0 = 1.0 / (1.0 + 28.966 / 18.01528 * (want - ps) / ps);
  assert_true(fabs(hb_solver_series(v)[0].wall_vapour / kv0 - 1.0) < 1e-13);
  assert_true(hb_solver_series(v)[1].wall_vapour > 0.0);
  hb_solver_free(v);
  hb_scene_free(s);
}

/* Bad input: named key, a clear reason. */
static void test_bad_input(void **state) {
  (void)state;
  static const struct {
    const char *extra, *want;
  } cases[] = {
      {"[thermal]\ngas = \"heat_transfer\"\nambient_temperature = -3.0\n",
       "key 'thermal.ambient_temperature': must be finite and > 0"},
      {"[thermal]\ngas = \"heat_transfer\"\nconductivity_b = -0.01\n",
       "key 'thermal.conductivity_b': must be finite and >= 0"},
      {"[thermal]\ngas = \"heat_transfer\"\nconductivity_a = -1e-5\n",
       "key 'thermal.conductivity_a': must be finite and >= 0"},
      {"[thermal]\ngas = \"heat_transfer\"\nbubble_points = 2\n",
       "key 'thermal.bubble_points': must be in [3, 256]"},
      {"[thermal]\ngas = \"heat_transfer\"\ngamma = 1.0\n", "key 'thermal.gamma': must be > 1"},
      {"[thermal]\ngas = \"polytropic\"\nconductivity_b = 0.02\n",
       "key 'thermal.conductivity_b': thermal.gas = \"polytropic\" uses"},
      {"[thermal]\ngas = \"ideal\"\n", "key 'thermal.gas': unknown gas \"ideal\""},
      {"[thermal]\ngas = \"heat_transfer\"\ngrid = \"fd4\"\n",
       "key 'thermal.grid': unknown grid \"fd4\""},
      {"[thermal]\ngas = \"heat_transfer\"\ngrid = \"fd2\"\nconserve_gas = true\n",
       "key 'thermal.conserve_gas': is not available on grid = \"fd2\""},
      {"[thermal]\ngas = \"heat_transfer\"\nconserve_gas = 1\n",
       "key 'thermal.conserve_gas': must be a boolean"},
      {"[thermal]\ngas = \"polytropic\"\nconserve_gas = false\n",
       "key 'thermal.conserve_gas': thermal.gas = \"polytropic\" uses"},
      {"[thermal]\nbubble_points = 8\n", "missing required key 'thermal.gas'"},
      {"[thermal]\ngas = \"heat_transfer\"\nmass_transfer = true\n",
       "key 'thermal.mass_transfer': needs the saturation law"},
      {"[thermal]\ngas = \"heat_transfer\"\nmass_transfer = true\nsaturation_a = 1.17e11\n",
       "key 'thermal.mass_transfer': needs the saturation law"},
      {"[thermal]\ngas = \"heat_transfer\"\nsaturation_a = 1.17e11\n",
       "key 'thermal.saturation_a': is a property of the vapour: set thermal.mass_transfer = true"},
      {"[thermal]\ngas = \"heat_transfer\"\nmass_transfer = true\nsaturation_a = 1.17e11\n"
       "saturation_b = 5200.0\nvapour_diffusivity = -1e-5\n",
       "key 'thermal.vapour_diffusivity': must be finite and > 0"},
      {"[thermal]\ngas = \"heat_transfer\"\nmass_transfer = true\nsaturation_a = 1.17e11\n"
       "saturation_b = 5200.0\nvapour_conductivity_b = -0.01\n",
       "key 'thermal.vapour_conductivity_b': must be finite and >= 0"},
      {"[thermal]\ngas = \"heat_transfer\"\nmass_transfer = true\nsaturation_a = 1.17e11\n"
       "saturation_b = 5200.0\nlatent_heat = -1.0\n",
       "key 'thermal.latent_heat': must be finite and >= 0"},
      {"[thermal]\ngas = \"heat_transfer\"\nlatent_heat = 2.26e6\n",
       "key 'thermal.latent_heat': is a property of the vapour: set thermal.mass_transfer = true"},
      {"[thermal]\ngas = \"polytropic\"\nmass_transfer = true\n",
       "key 'thermal.mass_transfer': thermal.gas = \"polytropic\" uses"},
      {"[thermal]\ngas = \"heat_transfer\"\n[thermal.medium_conduction]\nconductivity = 0.6\n",
       "key 'thermal.medium_conduction.conductivity': unknown key"},
      {"[thermal]\ngas = \"heat_transfer\"\nmedium_points = 25\n",
       "key 'thermal.medium_points': is a property of the medium's heat equation: set "
       "thermal.medium_conduction = true"},
      {"[thermal]\ngas = \"heat_transfer\"\nmedium_conduction = false\nmedium_conductivity = 0.6\n",
       "key 'thermal.medium_conductivity': is a property of the medium's heat equation"},
      {"[thermal]\ngas = \"heat_transfer\"\nmedium_conduction = 1\n",
       "key 'thermal.medium_conduction': must be a boolean"},
      {"[thermal]\ngas = \"heat_transfer\"\nmedium_conduction = true\nmedium_conductivity = -0.5\n",
       "key 'thermal.medium_conductivity': must be finite and > 0"},
      {"[thermal]\ngas = \"heat_transfer\"\nmedium_conduction = true\nmedium_diffusivity = -1e-7\n",
       "key 'thermal.medium_diffusivity': must be finite and > 0"},
      {"[thermal]\ngas = \"heat_transfer\"\nmedium_conduction = true\nmedium_points = 3\n",
       "key 'thermal.medium_points': must be in [4, 256]"},
      {"[thermal]\ngas = \"heat_transfer\"\nmedium_conduction = true\nmedium_length = 0.0\n",
       "key 'thermal.medium_length': must be finite and > 0"},
      {"[thermal]\ngas = \"polytropic\"\nmedium_conduction = true\n",
       "key 'thermal.medium_conduction': thermal.gas = \"polytropic\" uses"},
      {"[thermal]\ngas = \"heat_transfer\"\n[solve]\nmethod = \"dop853\"\n", NULL},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    char text[4096], err[1024] = "";
    hb_scene *s = NULL;
    if (cases[i].want == NULL) {
      /* [solve] twice is a TOML error: the method goes in by override instead */
      snprintf(text, sizeof text, "%s[thermal]\ngas = \"heat_transfer\"\n", BASE);
      assert_int_equal(hb_scene_load_string(text, "bad", &s, err, sizeof err), 0);
      assert_int_equal(hb_scene_set(s, "solve.method=dop853", err, sizeof err), HB_E_SCENE);
      assert_non_null(strstr(err, "not supported for thermal scenes yet"));
      hb_scene_free(s);
      continue;
    }
    snprintf(text, sizeof text, "%s%s", BASE, cases[i].extra);
    assert_int_equal(hb_scene_load_string(text, "bad", &s, err, sizeof err), HB_E_SCENE);
    if (strstr(err, cases[i].want) == NULL) {
      print_error("case %zu: got \"%s\", want \"%s\"\n", i, err, cases[i].want);
    }
    assert_non_null(strstr(err, cases[i].want));
  }
  /* vapour: not in a dry thermal gas */
  {
    char text[4096], err[1024] = "";
    hb_scene *s = NULL;
    snprintf(text, sizeof text, "%s[thermal]\ngas = \"heat_transfer\"\n", BASE);
    assert_int_equal(hb_scene_load_string(text, "bad", &s, err, sizeof err), 0);
    assert_int_equal(hb_scene_set(s, "bubble.vapour_pressure=2300", err, sizeof err), HB_E_SCENE);
    assert_non_null(strstr(err, "bubble.vapour_pressure: not implemented yet"));
    hb_scene_free(s);
    /* and with mass transfer the vapour is a field */
    snprintf(text, sizeof text,
             "%s[thermal]\ngas = \"heat_transfer\"\nmass_transfer = true\n"
             "saturation_a = 1.17e11\nsaturation_b = 5200.0\n",
             BASE);
    assert_int_equal(hb_scene_load_string(text, "bad", &s, err, sizeof err), 0);
    assert_int_equal(hb_scene_set(s, "bubble.vapour_pressure=2300", err, sizeof err), HB_E_SCENE);
    assert_non_null(strstr(err, "bubble.vapour_pressure: must be 0 with thermal.mass_transfer"));
    hb_scene_free(s);
  }
}

int main(void) {
  gsl_set_error_handler_off();
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_small_peclet_isothermal),
      cmocka_unit_test(test_large_peclet_adiabatic),
      cmocka_unit_test(test_gas_mass_conserved),
      cmocka_unit_test(test_spectral_convergence),
      cmocka_unit_test(test_composes),
      cmocka_unit_test(test_vapour),
      cmocka_unit_test(test_bad_input),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
