/*
 * test_energy.c — the first law for the gas of a thermal scene over a violent collapse
 * (docs/thermal.md, "Energy"): the internal energy of the homobaric ideal gas, U = p_B V/(γ − 1),
 * changes by the work done on it, the heat conducted through the wall and, with mass transfer,
 * the enthalpy the evaporating vapour carries in,
 *
 *   U(t) − U(0) = −∫ p_B dV + ∫ 4πR² K_mix ∂T/∂r|_R dt + ∫ c_p,v T_w ṁ_v dt,
 *   ṁ_v = 4πR² ρ_w D ∂k/∂r|_R / (1 − k_w)  (the vapour entering, (V1)'s wall term).
 *
 * Dimensionless (unit (4π/3) p0 R0³, time R0/U; hb_thermal.h): U = p x³/(γ − 1),
 * dW/dτ = 3 p x² v, dQ/dτ = 3 χ x f_w φ'(1), dH/dτ = 3 x γ/(γ − 1) p (r_v/m_w) δ k'(1)/(1 − k_w).
 *
 * The test takes U from the state, and integrates W, Q and H as three extra components beside
 * the scene's own right-hand side (hb_rhs_thermal), each computed here from the state itself:
 * the wall temperature and vapour fraction from hb_thermal_wall / hb_thermal_wall_vapour, the
 * wall gradients from the grid's derivative matrix applied to the nodes.  A factor or term of
 * (T1)/(V1) that is not the first law (say IMRv2's T∞/T_w in the vapour term, peer README
 * defect 8, a 4 % change of H here) shows up as an O(H/W) residual; what remains is the time
 * integration (GSL rk8pd at rtol = atol = 1e-12 on all components: 1e-12 relative per unit
 * step count, a few 1e-10 over the run).  Asserted: the residual within 1e-8 of the gross
 * energy exchanged, ∫|p dV| (the bar), for the dry gas on the cold wall, with
 * conduction in the medium, with vapour, and with both, over the first collapse and rebound of
 * a laser-cavitation bubble (R_max/R_eq = 6, T at the centre above 5000 K at the sampled times).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "hb_internal.h"
#include "hb_thermal.h"
#include "hyperbubble.h"

static const char *SCENE =
    "schema = 1\n"
    "[medium]\nmodel = \"neo_hookean\"\ndensity = 1064.0\nsound_speed = 1484.0\n"
    "viscosity = 0.1\nsurface_tension = 0.07\n[medium.parameters]\nshear_modulus = 2.5e3\n"
    "[bubble]\nradius = 37.5e-6\ninitial_radius = 225.0e-6\ninitial_velocity = "
    "0.0\npolytropic_exponent = 1.4\n"
    "[forcing]\ntype = \"constant\"\nambient_pressure = 101325.0\n"
    "[thermal]\ngas = \"heat_transfer\"\nbubble_points = 12\n%s"
    "[solve]\nequation = \"%s\"\nt_end = 40.0e-6\n";

static const char *MEDIUM = "medium_conduction = true\nmedium_conductivity = 0.55\n"
                            "medium_points = 12\n";
static const char *VAPOUR = "mass_transfer = true\nsaturation_a = 1.17e11\nsaturation_b = 5200.0\n"
                            "vapour_diffusivity = 24.2e-6\nvapour_molar_mass = 18.01528e-3\n"
                            "gas_molar_mass = 28.966e-3\nvapour_conductivity_a = 3.30e-5\n"
                            "vapour_conductivity_b = 1.742e-2\nlatent_heat = 2264.76e3\n";

typedef struct {
  hb_rhs_ctx *c;
  hb_thermal *th;
  size_t n; /* the scene's state; the three integrals follow */
} energy_ctx;

/* the rates of W, Q and H at the state y (docs above) */
static int rates(const hb_thermal *th, const double *y, double *w, double *q, double *h) {
  const int N = th->n;
  const double x = y[0], v = y[1], p = y[2], g = th->gamma;
  const double tw = hb_thermal_wall(th, y), kw = th->mt ? hb_thermal_wall_vapour(th, y) : 0.0;
  if (!isfinite(tw) || !isfinite(kw)) {
    return GSL_EBADFUNC;
  }
  const double phiw = 0.5 * th->ka * (tw * tw - 1.0) + th->kb * (tw - 1.0); /* (T5) */
  double dphi = th->d1[0] * phiw, dk = th->d1[0] * kw;                      /* row 0: the wall */
  for (int j = 1; j < N; j++) {
    dphi += th->d1[j] * y[2 + j];
    dk += th->mt ? th->d1[j] * y[th->koff + j - 1] : 0.0;
  }
  const double Kg = th->ka * tw + th->kb, Kv = th->kva * tw + th->kvb;
  const double fw = th->mt ? (kw * Kv + (1.0 - kw) * Kg) / Kg : 1.0;
  const double mw = 1.0 + kw * (th->rv - 1.0);
  *w = 3.0 * p * x * x * v;
  *q = 3.0 * th->chi * x * fw * dphi;
  *h = th->mt ? 3.0 * x * g / (g - 1.0) * p * (th->rv / mw) * th->delta * dk / (1.0 - kw) : 0.0;
  return GSL_SUCCESS;
}

static int rhs(double tau, const double y[], double dydt[], void *vctx) {
  energy_ctx *e = vctx;
  if (hb_rhs_thermal(tau, y, dydt, e->c) != 0) {
    return GSL_EBADFUNC;
  }
  return rates(e->th, y, dydt + e->n, dydt + e->n + 1, dydt + e->n + 2);
}

/* The residual of the balance over [0, t_end], relative to ∫|p dV|, and the peak centre
 * temperature (K) in *tmax; *hrel = |H|/∫|p dV| (how much the vapour term weighs). */
static double balance(const char *extra, const char *equation, double *tmax, double *hrel,
                      double *drift) {
  char text[4096], err[512];
  snprintf(text, sizeof text, SCENE, extra, equation);
  hb_scene *sc = NULL;
  if (hb_scene_load_string(text, "energy-test", &sc, err, sizeof err) != 0) {
    fail_msg("%s", err);
  }
  const hb_config *cfg = hb_scene_config(sc);
  hb_forcing f;
  assert_int_equal(hb_forcing_init(&f, cfg, 0), 0);
  hb_rhs_ctx c;
  hb_rhs_setup(&c, cfg, &f);
  hb_thermal *th = NULL;
  assert_int_equal(hb_thermal_alloc(cfg, c.R0, c.U, c.p0, &th), 0);
  c.th = th;
  energy_ctx e = {&c, th, th->dim};
  const size_t dim = th->dim + 3;
  double y[HB_THERMAL_MAX_DIM + 3] = {0};
  y[0] = cfg->initial_radius / c.R0;
  y[1] = cfg->initial_velocity / c.U;
  hb_thermal_initial(th, cfg, y);
  const double g = th->gamma, u0 = y[2] * pow(y[0], 3) / (g - 1.0);
  const double m0 = hb_thermal_mass(th, y);
  *drift = 0.0;

  gsl_odeiv2_system sys = {rhs, NULL, dim, &e};
  gsl_odeiv2_driver *d =
      gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, 1e-12, 1e-12);
  assert_non_null(d);
  gsl_odeiv2_driver_set_nmax(d, 0);
  const double tau_end = cfg->t_end * c.U / c.R0;
  double tau = 0.0, gross = 0.0, wprev = 0.0;
  *tmax = 0.0;
  /* 4000 sub-intervals: the gross work ∫|p dV| from the signed W at their ends (W is
   * monotone between extrema of R; 4000 intervals resolve the three here) */
  for (int i = 1; i <= 4000; i++) {
    const double ti = tau_end * i / 4000.0;
    assert_int_equal(gsl_odeiv2_driver_apply(d, &tau, ti, y), GSL_SUCCESS);
    gross += fabs(y[th->dim] - wprev);
    wprev = y[th->dim];
    *tmax = fmax(*tmax, hb_thermal_centre(th, y) * cfg->ambient_temperature);
    *drift = fmax(*drift, fabs(hb_thermal_mass(th, y) / m0 - 1.0));
  }
  const double u1 = y[2] * pow(y[0], 3) / (g - 1.0);
  const double W = y[th->dim], Q = y[th->dim + 1], H = y[th->dim + 2];
  const double res = (u1 - u0) - (-W + Q + H);
  printf("  %-40s %-17s dU %+.6e  -W %+.6e  Q %+.6e  H %+.6e  |res|/gross %.2e  T_max %.0f K  "
         "gas drift %.1e\n",
         strstr(extra, "conserve_gas") ? "dry, cold wall, not conserved"
         : strstr(extra, "mass") && strstr(extra, "medium_conduction") ? "vapour + medium"
         : strstr(extra, "mass")                                       ? "vapour, cold wall"
         : strstr(extra, "medium_conduction")                          ? "dry, medium conduction"
                                                                       : "dry, cold wall",
         equation, u1 - u0, -W, Q, H, fabs(res) / gross, *tmax, *drift);
  *hrel = fabs(H) / gross;
  gsl_odeiv2_driver_free(d);
  hb_thermal_free(th);
  hb_forcing_free(&f);
  hb_scene_free(sc);
  return fabs(res) / gross;
}

/* The gas amount over the same collapse (docs/thermal.md, "The gas amount"): with
 * thermal.conserve_gas (the default) the semi-discrete system holds it exactly, so what is
 * left is rk8pd's error at rtol 1e-12 (measured 1e-14 to 2.4e-13; asserted 1e-10, the issue's
 * bar); without it, N = 12 loses ~10 % of the gas at the collapse (the cold wall layer is
 * not resolved), which the last case checks the test can see. */
static void test_dry(void **state) {
  (void)state;
  double tmax, hrel, drift;
  assert_true(balance("", "rayleigh_plesset", &tmax, &hrel, &drift) < 1e-8);
  assert_true(tmax > 5e3); /* a violent collapse */
  assert_true(drift < 1e-10);
  assert_true(balance("", "keller_miksis", &tmax, &hrel, &drift) < 1e-8);
  assert_true(drift < 1e-10);
  assert_true(balance("conserve_gas = false\n", "rayleigh_plesset", &tmax, &hrel, &drift) < 1e-8);
  assert_true(drift > 1e-3);
}

static void test_medium(void **state) {
  (void)state;
  double tmax, hrel, drift;
  assert_true(balance(MEDIUM, "rayleigh_plesset", &tmax, &hrel, &drift) < 1e-8);
  assert_true(tmax > 5e3);
  assert_true(drift < 1e-10);
}

static void test_vapour(void **state) {
  (void)state;
  double tmax, hrel, drift;
  assert_true(balance(VAPOUR, "rayleigh_plesset", &tmax, &hrel, &drift) < 1e-8);
  assert_true(hrel > 1e-4); /* the vapour term weighs: a wrong factor in it would show */
  assert_true(drift < 1e-10);
  char both[1024];
  snprintf(both, sizeof both, "%s%s", VAPOUR, MEDIUM);
  assert_true(balance(both, "keller_miksis", &tmax, &hrel, &drift) < 1e-8);
  assert_true(hrel > 1e-4);
  assert_true(drift < 1e-10);
}

int main(void) {
  gsl_set_error_handler_off();
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_dry),
      cmocka_unit_test(test_medium),
      cmocka_unit_test(test_vapour),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
