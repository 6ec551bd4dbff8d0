/*
 * test_physics.c — the solver against numbers physics fixes.
 * Gaudron, Warnez & Johnsen (2015) equation numbers in brackets.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <gsl/gsl_sf_gamma.h>
#include <gsl/gsl_errno.h>

#include "hb_internal.h"
#include "hb_registry.h"
#include "test_runtime_util.h"

/* 1. Rayleigh (1917): an empty cavity (no gas, vapour, viscosity, surface
 * tension, elasticity; incompressible) collapses to R = 0 at
 * t_c = R0 sqrt(3 rho/(2 dp)) B(5/6, 1/2)/3 = 0.914681... R0 sqrt(rho/dp).
 * The run cannot pass the singularity: it must stop with a named status at
 * t_c, not hang and not accept R <= 0. */
static void test_rayleigh_collapse_time(void **state) {
  (void)state;
  const char *sets[] = {"medium.viscosity=0",
                        "medium.surface_tension=0",
                        "medium.sound_speed=\"inf\"",
                        "bubble.vapour_pressure=0",
                        "bubble.gas_pressure=0",
                        "forcing.amplitude=9.9e6",
                        "solve.equation=rayleigh_plesset",
                        "solve.t_end=2e-7",
                        NULL};
  hb_scene *s = tu_scene("newtonian", -1.0, sets);
  assert_non_null(s);
  hb_solver *v = tu_run(s, 0);
  assert_non_null(v);
  const hb_summary *u = hb_solver_summary(v);
  double dp = 1.0e7, R0 = 10.0e-6, rho = 1000.0;
  double factor = sqrt(1.5) * gsl_sf_beta(5.0 / 6.0, 0.5) / 3.0;
  assert_true(fabs(factor - 0.914681) < 5e-7);
  double tc = factor * R0 * sqrt(rho / dp);
  print_message("Rayleigh: status %s, t_final/t_c - 1 = %.3e, R_final/R0 = %.3e\n",
                hb_status_name(u->status), u->t_final / tc - 1.0, u->R_final / R0);
  assert_int_not_equal(u->status, HB_STATUS_OK);
  assert_true(u->status == HB_STATUS_STEP_SIZE_UNDERFLOW || u->status == HB_STATUS_NONFINITE);
  assert_true(strlen(u->message) > 0);
  assert_true(u->R_final > 0.0 && u->R_final < 1e-3 * R0);
  assert_true(fabs(u->t_final / tc - 1.0) < 1e-9);
  hb_solver_free(v);
  hb_scene_free(s);
}

/* 2. Energy integral (3.8): inviscid, incompressible, isothermal neo-Hookean
 * Rayleigh–Plesset flow from rest at R0 after a step dp.  (3.8) was re-derived
 * (multiply (2.17) by 2 R^2 Rdot and integrate) and holds as printed. */
static void test_energy_integral(void **state) {
  (void)state;
  const char *sets[] = {"medium.viscosity=0",
                        "medium.sound_speed=\"inf\"",
                        "bubble.polytropic_exponent=1",
                        "solve.equation=rayleigh_plesset",
                        "solve.rtol=1e-12",
                        "solve.atol=1e-14",
                        NULL};
  const double eta = 1.0e5;
  hb_scene *s = tu_scene("neo_hookean", eta, sets);
  assert_non_null(s);
  hb_solver *v = tu_run(s, HB_RECORD_SERIES);
  assert_non_null(v);
  assert_int_equal(hb_solver_summary(v)->status, HB_STATUS_OK);
  const hb_config *c = hb_scene_config(s);
  const double rho = c->density, R0 = c->radius, S = c->surface_tension, pv = c->vapour_pressure;
  const double p0 = c->ambient_pressure, dp = c->amplitude, pG = c->gas_pressure;
  const hb_sample *p = hb_solver_series(v);
  size_t n = hb_solver_series_length(v);
  assert_true(n > 100);
  double vmax2 = 0.0, worst = 0.0;
  for (size_t i = 0; i < n; i++) {
    vmax2 = fmax(vmax2, p[i].Rdot * p[i].Rdot);
  }
  for (size_t i = 0; i < n; i++) {
    double q = R0 / p[i].R, q3 = q * q * q;
    double rhs = 2.0 * (pv - p0 - dp) / (3.0 * rho) * (1.0 - q3) +
                 2.0 * pG / rho * q3 * log(p[i].R / R0) - 2.0 * S / (rho * p[i].R) * (1.0 - q * q) +
                 eta / (3.0 * rho) * (-5.0 + 6.0 * q + 2.0 * q3 - 3.0 * q3 * q); /* (3.8) */
    worst = fmax(worst, fabs(p[i].Rdot * p[i].Rdot - rhs) / vmax2);
  }
  print_message("energy (3.8): max |Rdot^2 - (3.8)| / max Rdot^2 = %.3e over %zu samples\n", worst,
                n);
  assert_true(worst < 1e-8);
  hb_solver_free(v);
  hb_scene_free(s);
}

/* 3. Small-amplitude ring-down (Rayleigh–Plesset, incompressible, k = 1): the
 * period between located maxima gives the damped frequency of (3.4),
 * omega_d = sqrt(omega_n^2 - (2 nu/R0^2)^2), which differs from the natural
 * frequency of (3.5) (nu = 0) by 6e-5 here and from the peak frequency by
 * 1.3e-4.  The paper quotes f_n = 282 kHz (eta = 0) and 425 kHz (100 kPa). */
static void ringdown(const char *model, double eta, double f_paper) {
  const char *sets[] = {"medium.sound_speed=\"inf\"",
                        "bubble.polytropic_exponent=1",
                        "bubble.initial_radius=10.001e-6",
                        "solve.equation=rayleigh_plesset",
                        "solve.t_end=4e-5",
                        "solve.rtol=1e-12",
                        "solve.atol=1e-16",
                        NULL};
  char text[1024], err[512], params[96] = "";
  if (eta >= 0) {
    snprintf(params, sizeof params, "[medium.parameters]\nshear_modulus = %.17g\n", eta);
  }
  snprintf(text, sizeof text,
           "schema = 1\n[medium]\nmodel = \"%s\"\ndensity = 1000.0\nsound_speed = 1500.0\n"
           "viscosity = 1.0e-3\nsurface_tension = 0.05\n%s[bubble]\nradius = 10.0e-6\n"
           "polytropic_exponent = 1.4\nvapour_pressure = 2300.0\n[forcing]\ntype = \"constant\"\n"
           "ambient_pressure = 1.0e5\n[solve]\nt_end = 1e-6\n",
           model, params);
  hb_scene *s = NULL;
  assert_int_equal(hb_scene_load_string(text, "ringdown", &s, err, sizeof err), 0);
  for (int i = 0; sets[i] != NULL; i++) {
    assert_int_equal(hb_scene_set(s, sets[i], err, sizeof err), 0);
  }
  hb_solver *v = tu_run(s, HB_RECORD_EVENTS);
  assert_non_null(v);
  assert_int_equal(hb_solver_summary(v)->status, HB_STATUS_OK);
  const hb_event *e = hb_solver_events(v);
  size_t n = hb_solver_event_count(v), nmax = 0;
  double t_first = 0, t_last = 0;
  for (size_t i = 0; i < n; i++) {
    if (e[i].kind == HB_EVENT_MAX) {
      if (nmax == 0) {
        t_first = e[i].t;
      }
      t_last = e[i].t;
      nmax++;
    }
  }
  assert_true(nmax > 8);
  double f = (double)(nmax - 1) / (t_last - t_first);
  hb_analysis a;
  assert_int_equal(hb_analyze(s, &a, err, sizeof err), 0);
  print_message("ring-down %s: f = %.6f kHz; (3.4) damped %.6f, (3.5) natural %.6f, peak %.6f kHz "
                "(paper %.1f)\n",
                model, f / 1e3, a.f_damped / 1e3, a.f_natural / 1e3, a.f_peak / 1e3, f_paper / 1e3);
  assert_true(tu_rel(f, a.f_damped) < 1e-6); /* natural and peak are 4e-5 away */
  assert_true(tu_rel(f, f_paper) < 5e-3);
  hb_solver_free(v);
  hb_scene_free(s);
}

static void test_ringdown_newtonian(void **state) {
  (void)state;
  ringdown("newtonian", -1.0, 281.6e3);
}

static void test_ringdown_neo_hookean(void **state) {
  (void)state;
  ringdown("neo_hookean", 1.0e5, 425.0e3);
}

/* 4. A bubble at equilibrium stays there: every registered model (default
 * parameters) x both equations, p_G0 = p0 - p_v + 2S/R0, constant p0.  The
 * right-hand side vanishes at R0 to rounding (|Rddot| t*^2/R0 < 1e-13), and the
 * run stays at R0 within the error tolerance (an explicit stepper lets rounding
 * grow up to the tolerance once its steps are long: rtol = 1e-10 here). */
static void test_equilibrium_every_model(void **state) {
  (void)state;
  for (size_t i = 0; i < hb_model_count(); i++) {
    const hb_model *m = hb_model_at(i);
    for (int eq = 0; eq < 2; eq++) {
      char text[1024], err[512];
      snprintf(text, sizeof text,
               "schema = 1\n[medium]\nmodel = \"%s\"\ndensity = 1000.0\nsound_speed = 1500.0\n"
               "viscosity = 1.0e-3\nsurface_tension = 0.05\n[bubble]\nradius = 10.0e-6\n"
               "polytropic_exponent = 1.4\nvapour_pressure = 2300.0\n[forcing]\n"
               "type = \"constant\"\nambient_pressure = 1.0e5\n[solve]\nequation = \"%s\"\n"
               "t_end = 2e-5\n",
               m->name, eq ? "keller_miksis" : "rayleigh_plesset");
      hb_scene *s = NULL;
      int rc = hb_scene_load_string(text, "equilibrium", &s, err, sizeof err);
      if (rc != 0) {
        print_error("%s\n", err);
      }
      assert_int_equal(rc, 0);
      hb_forcing f;
      hb_rhs_ctx c;
      assert_int_equal(hb_forcing_init(&f, hb_scene_config(s), 0), 0);
      hb_rhs_setup(&c, hb_scene_config(s), &f);
      double y0[2] = {1.0, 0.0}, dy[2];
      assert_int_equal(hb_rhs(0.0, y0, dy, &c), 0);
      assert_true(fabs(dy[1]) < 1e-13);
      hb_forcing_free(&f);
      hb_solver *v = tu_run(s, 0);
      const hb_summary *u = hb_solver_summary(v);
      double dev = fmax(fabs(u->R_max - 10e-6), fabs(u->R_min - 10e-6)) / 10e-6;
      if (u->status != HB_STATUS_OK || dev > 1e-10) {
        print_error("%s/%d: status %s, max |R/R0 - 1| = %.3e\n", m->name, eq,
                    hb_status_name(u->status), dev);
      }
      assert_int_equal(u->status, HB_STATUS_OK);
      assert_true(dev <= 1e-10);
      assert_true(u->Rdot_max_abs < 1e-8);
      hb_solver_free(v);
      hb_scene_free(s);
    }
  }
}

/* 5. Long after a step the bubble rests at the static equilibrium (4.1),
 * generalised to any model: p_G0 (R0/R)^(3k) + p_v - (p0 + dp) - 2S/R - E = 0.
 * A large viscosity makes the ring-down short. */
static void test_equilibrium_after_step(void **state) {
  (void)state;
  const char *names[] = {"neo_hookean", "newtonian", "linear_elastic", "yang_church"};
  for (size_t i = 0; i < 4; i++) {
    for (int eq = 0; eq < 2; eq++) {
      const char *sets[] = {"medium.viscosity=0.05", "forcing.amplitude=1e6", "solve.t_end=4e-5",
                            eq ? "solve.equation=keller_miksis" : "solve.equation=rayleigh_plesset",
                            NULL};
      hb_scene *s = tu_scene(names[i], strcmp(names[i], "newtonian") ? 1e5 : -1.0, sets);
      assert_non_null(s);
      hb_solver *v = tu_run(s, 0);
      const hb_summary *u = hb_solver_summary(v);
      hb_analysis a;
      char err[256];
      assert_int_equal(hb_analyze(s, &a, err, sizeof err), 0);
      assert_true(a.has_equilibrium_after);
      print_message("(4.1) %s/%s: R_final = %.12e, R_eq = %.12e\n", names[i], eq ? "KM" : "RP",
                    u->R_final, a.R_eq_after);
      assert_int_equal(u->status, HB_STATUS_OK);
      assert_true(tu_rel(u->R_final, a.R_eq_after) < 1e-8);
      hb_solver_free(v);
      hb_scene_free(s);
    }
  }
}

/* KM with c = inf is Rayleigh–Plesset (2.19) -> (2.17). */
static void test_km_incompressible_is_rp(void **state) {
  (void)state;
  const char *km[] = {"medium.sound_speed=\"inf\"", "solve.equation=keller_miksis", NULL};
  const char *rp[] = {"medium.sound_speed=\"inf\"", "solve.equation=rayleigh_plesset", NULL};
  hb_scene *a = tu_scene("neo_hookean", 1e5, km), *b = tu_scene("neo_hookean", 1e5, rp);
  hb_solver *va = tu_run(a, 0), *vb = tu_run(b, 0);
  const hb_summary *ua = hb_solver_summary(va), *ub = hb_solver_summary(vb);
  assert_int_equal(ua->status, HB_STATUS_OK);
  assert_true(tu_rel(ua->R_min_first, ub->R_min_first) < 1e-14);
  assert_true(tu_rel(ua->R_final, ub->R_final) < 1e-14);
  assert_int_equal(ua->steps, ub->steps);
  hb_solver_free(va);
  hb_solver_free(vb);
  hb_scene_free(a);
  hb_scene_free(b);
}

/* 6. Convergence: the error against a tight reference falls by >= 10x per two
 * decades of rtol from 1e-4 to 1e-11 and never grows (errors below 1e-13 count
 * as converged).  Error = max relative error of R_min_first, t_min_first, R(t_end). */
static void test_convergence(void **state) {
  (void)state;
  const char *ref_sets[] = {"solve.rtol=1e-13", "solve.atol=1e-15", NULL};
  hb_scene *rs = tu_scene("neo_hookean", 1e5, ref_sets);
  hb_solver *rv = tu_run(rs, 0);
  const hb_summary ref = *hb_solver_summary(rv);
  assert_int_equal(ref.status, HB_STATUS_OK);
  double err[8];
  for (int i = 0; i < 8; i++) {
    double tol = pow(10.0, -4 - i);
    char r[64], a[64];
    snprintf(r, sizeof r, "solve.rtol=%g", tol);
    snprintf(a, sizeof a, "solve.atol=%g", tol * 1e-2);
    const char *sets[] = {r, a, NULL};
    hb_scene *s = tu_scene("neo_hookean", 1e5, sets);
    hb_solver *v = tu_run(s, 0);
    const hb_summary *u = hb_solver_summary(v);
    assert_int_equal(u->status, HB_STATUS_OK);
    err[i] =
        fmax(fmax(tu_rel(u->R_min_first, ref.R_min_first), tu_rel(u->t_min_first, ref.t_min_first)),
             tu_rel(u->R_final, ref.R_final));
    err[i] = fmax(err[i], 1e-13);
    print_message("rtol %.0e: error %.3e (%ld rhs)\n", tol, err[i], u->rhs_evals);
    hb_solver_free(v);
    hb_scene_free(s);
  }
  for (int i = 0; i + 1 < 8; i++) {
    assert_true(err[i + 1] <= err[i]);
  }
  for (int i = 0; i + 2 < 8; i++) {
    assert_true(err[i + 2] <= fmax(err[i] / 10.0, 1e-13));
  }
  hb_solver_free(rv);
  hb_scene_free(rs);
}

/* Radial profiles (§2): at the wall the total radial stress balances the gas,
 * T_rr(R) = -p + tau_rr + visc_rr = -p_B + 2S/R (boundary condition below
 * (2.13)); the hoop stretch is R/R0 at the wall (2.15) and tends to 1 far away;
 * the elastic stress is trace-free. */
static void test_profiles_boundary_condition(void **state) {
  (void)state;
  const char *sets[] = {"profiles.times=[0.0, 5e-8, 9.7e-8, 2e-7]", "profiles.r_max=50",
                        "solve.equation=rayleigh_plesset", NULL};
  hb_scene *s = tu_scene("neo_hookean", 1e5, sets);
  assert_non_null(s);
  hb_solver *v = tu_run(s, HB_RECORD_PROFILES | HB_RECORD_SERIES);
  assert_int_equal(hb_solver_summary(v)->status, HB_STATUS_OK);
  assert_int_equal(hb_solver_profile_count(v), 4);
  const hb_config *c = hb_scene_config(s);
  for (size_t k = 0; k < 4; k++) {
    const hb_profile *p = &hb_solver_profiles(v)[k];
    double pB = c->vapour_pressure + c->gas_pressure * pow(c->radius / p->R, 3.0 * 1.4);
    double Trr = -p->p[0] + p->tau_rr[0] + p->visc_rr[0];
    double scale = fmax(fabs(pB), fabs(p->p[0]));
    assert_true(fabs(Trr - (-pB + 2.0 * c->surface_tension / p->R)) < 1e-9 * scale);
    assert_true(tu_rel(p->stretch[0], p->R / c->radius) < 1e-12);
    assert_true(fabs(p->stretch[p->n - 1] - 1.0) < 1e-3);
    for (int i = 0; i < p->n; i++) {
      assert_true(fabs(p->tau_rr[i] + 2.0 * p->tau_tt[i]) <= 1e-9 * fabs(p->tau_rr[i]) + 1e-9);
    }
  }
  hb_solver_free(v);
  hb_scene_free(s);
}

/* A trajectory that leaves the model's domain ends with left_model_domain,
 * never with an accepted state outside it.  Test scaffolding: a model with no
 * elasticity whose domain is (0.5, 2), put into a valid scene. */
static void bounded_domain(const double *p, double *lo, double *hi) {
  (void)p;
  *lo = 0.5;
  *hi = 2.0;
}
static void no_elastic(double L, const double *p, hb_elastic *o) {
  (void)L;
  (void)p;
  o->E = o->dE_dL = o->d2E_dL2 = 0.0;
}
static void no_stress(double lam, const double *p, double out[2]) {
  (void)lam;
  (void)p;
  out[0] = out[1] = 0.0;
}
static double no_eta(const double *p) {
  (void)p;
  return 0.0;
}

static void test_left_model_domain(void **state) {
  (void)state;
  static const hb_model bounded = {HB_MODEL_ABI_VERSION,
                                   "bounded",
                                   "test",
                                   "",
                                   "none",
                                   "closed_form",
                                   "",
                                   "",
                                   0.0,
                                   0,
                                   NULL,
                                   no_eta,
                                   bounded_domain,
                                   no_elastic,
                                   no_elastic,
                                   no_stress,
                                   NULL};
  hb_scene *s = tu_scene("newtonian", -1.0, NULL); /* a 100 bar collapse reaches R < R0/2 */
  assert_non_null(s);
  s->cfg.model = &bounded;
  hb_solver *v = tu_run(s, 0);
  const hb_summary *u = hb_solver_summary(v);
  print_message("bounded model: status %s (%s), R_min/R0 = %.6f\n", hb_status_name(u->status),
                u->message, u->R_min / 10e-6);
  assert_int_equal(u->status, HB_STATUS_LEFT_MODEL_DOMAIN);
  assert_true(u->R_min / 10e-6 > 0.5 && u->R_min / 10e-6 < 0.5 + 1e-6);
  assert_true(strlen(u->message) > 0);
  hb_solver_free(v);
  hb_scene_free(s);
}

/* (3.10): the neo-Hookean isothermal collapse radius through the Wright omega
 * function W(e^z) agrees with the computed minimum of inviscid, incompressible
 * RP flow, the better the deeper the collapse (it is an R << R0 asymptote).
 * For eta = 0 it is R0 exp(-C/A); the printed exp(A/C) would exceed R0. */
static void test_collapse_radius_3_10(void **state) {
  (void)state;
  const double amp[2] = {1e8, 1e9}, tol[2] = {1e-7, 1e-9};
  for (int i = 0; i < 2; i++) {
    char a[64];
    snprintf(a, sizeof a, "forcing.amplitude=%g", amp[i]);
    const char *sets[] = {"bubble.polytropic_exponent=1",
                          "solve.equation=rayleigh_plesset",
                          "medium.viscosity=0",
                          "medium.sound_speed=inf",
                          a,
                          NULL};
    hb_scene *s = tu_scene("neo_hookean", 1e5, sets);
    assert_non_null(s);
    hb_solver *v = tu_run(s, 0);
    const hb_summary *u = hb_solver_summary(v);
    hb_analysis an;
    char err[256];
    assert_int_equal(hb_analyze(s, &an, err, sizeof err), 0);
    assert_int_equal(u->status, HB_STATUS_OK);
    assert_true(an.has_collapse_estimate);
    print_message("(3.10) dp = %g Pa: R_min = %.12e, estimate %.12e (rel %.2e)\n", amp[i],
                  u->R_min_first, an.R_min_estimate, tu_rel(an.R_min_estimate, u->R_min_first));
    assert_true(tu_rel(an.R_min_estimate, u->R_min_first) < tol[i]);
    hb_solver_free(v);
    hb_scene_free(s);
  }
}

/* The dimensionless RHS satisfies (2.19)–(2.20) (with the erratum fixes) in SI
 * units at random states: with Rddot from hb_rhs, the residual
 *   (1 - Rdot/c) R Rddot + 3/2 (1 - Rdot/3c) Rdot^2
 *   - (1 + Rdot/c)(p_a - p_inf)/rho - R/(rho c) d(p_a - p_inf)/dt
 * vanishes, where d p_a/dt contains Rddot itself through -4 mu Rddot/R. */
static void test_rhs_satisfies_km(void **state) {
  (void)state;
  char text[1024], err[256];
  snprintf(text, sizeof text,
           "schema = 1\n[medium]\nmodel = \"neo_hookean\"\ndensity = 998.0\nsound_speed = 1480.0\n"
           "viscosity = 1.0e-3\nsurface_tension = 0.07\n[medium.parameters]\nshear_modulus = 3e5\n"
           "[bubble]\nradius = 7.0e-6\npolytropic_exponent = 1.3\nvapour_pressure = 2300.0\n"
           "[forcing]\ntype = \"harmonic\"\nambient_pressure = 1.0e5\namplitude = 5e5\n"
           "frequency = 1e5\nphase = 0.4\n[solve]\nt_end = 1e-5\n");
  hb_scene *s = NULL;
  assert_int_equal(hb_scene_load_string(text, "km", &s, err, sizeof err), 0);
  const hb_config *c = hb_scene_config(s);
  hb_forcing f;
  hb_rhs_ctx x;
  assert_int_equal(hb_forcing_init(&f, c, 0), 0);
  hb_rhs_setup(&x, c, &f);
  const double rho = c->density, cs = c->sound_speed, mu = c->viscosity, S = c->surface_tension;
  const double R0 = c->radius, k = c->polytropic_exponent, eta = c->params[0];
  unsigned seed = 12345u;
  for (int i = 0; i < 1000; i++) {
    seed = seed * 1103515245u + 12345u;
    double L = 0.2 + 2.8 * (double)(seed >> 8) / 16777216.0;
    seed = seed * 1103515245u + 12345u;
    double V = -300.0 + 600.0 * (double)(seed >> 8) / 16777216.0;
    seed = seed * 1103515245u + 12345u;
    double t = 1e-5 * (double)(seed >> 8) / 16777216.0;
    double y[2] = {L, V / x.U}, dy[2];
    assert_int_equal(hb_rhs(t / x.tscale, y, dy, &x), 0);
    double R = L * R0, A = dy[1] * x.U * x.U / R0;
    double pinf, dpinf;
    hb_scene_forcing(s, t, &pinf, &dpinf);
    double E = 0.5 * eta * (5 - 4 / L - pow(L, -4)), dE = 2 * eta * (pow(L, -2) + pow(L, -5));
    double pB = c->vapour_pressure + c->gas_pressure * pow(R0 / R, 3 * k); /* (2.13) */
    double dpB = -3 * k * c->gas_pressure * pow(R0 / R, 3 * k) * V / R;
    double pa = pB - 2 * S / R - 4 * mu * V / R - E; /* (2.20) */
    double dpa = dpB + 2 * S * V / (R * R) - 4 * mu * (A / R - V * V / (R * R)) - dE * V / R0;
    double lhs = (1 - V / cs) * R * A + 1.5 * (1 - V / (3 * cs)) * V * V;
    double rhs = (1 + V / cs) * (pa - pinf) / rho + R / (rho * cs) * (dpa - dpinf); /* (2.19) */
    double scale = fabs(R * A) + V * V + fabs(pa - pinf) / rho + fabs(R * dpa / (rho * cs));
    assert_true(fabs(lhs - rhs) <= 1e-12 * scale);
  }
  hb_forcing_free(&f);
  hb_scene_free(s);
}

/* A host that advances the bubble in its own time steps, with p_inf from a
 * callback (here the same step as the scene's), gets the same trajectory as one
 * hb_solver_run, to the solver tolerance. */
static void host_step(double t, double *p, double *dpdt, void *ctx) {
  (void)t;
  *p = *(const double *)ctx;
  *dpdt = 0.0;
}

static void test_host_driven_advance(void **state) {
  (void)state;
  hb_scene *s = tu_scene("neo_hookean", 1e5, NULL);
  hb_solver *whole = tu_run(s, 0), *v = NULL;
  char err[256];
  assert_int_equal(hb_solver_alloc(s, 0, &v, err, sizeof err), 0);
  double pinf = 1e5 + 1e7;
  hb_solver_set_forcing(v, host_step, &pinf);
  assert_int_equal(hb_solver_start(v), HB_STATUS_OK);
  for (int k = 1; k <= 300; k++) { /* 1 ns host steps to t_end = 300 ns */
    assert_int_equal(hb_solver_advance(v, k * 1e-9), HB_STATUS_OK);
    double t, R, V;
    hb_solver_state(v, &t, &R, &V);
    assert_true(fabs(t - k * 1e-9) < 1e-20);
  }
  const hb_summary *a = hb_solver_summary(whole), *b = hb_solver_summary(v);
  print_message("host-driven: R_min_first rel. diff %.2e, R_final %.2e (%ld vs %ld steps)\n",
                tu_rel(b->R_min_first, a->R_min_first), tu_rel(b->R_final, a->R_final), b->steps,
                a->steps);
  assert_true(tu_rel(b->R_min_first, a->R_min_first) < 1e-9);
  assert_true(tu_rel(b->R_final, a->R_final) < 1e-8);
  assert_true(fabs(b->t_final - 3e-7) < 1e-20);
  hb_solver_free(v);
  hb_solver_free(whole);
  hb_scene_free(s);
}

int main(void) {
  gsl_set_error_handler_off(); /* the library leaves GSL's handler to its host */
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_rayleigh_collapse_time),
      cmocka_unit_test(test_energy_integral),
      cmocka_unit_test(test_ringdown_newtonian),
      cmocka_unit_test(test_ringdown_neo_hookean),
      cmocka_unit_test(test_equilibrium_every_model),
      cmocka_unit_test(test_equilibrium_after_step),
      cmocka_unit_test(test_km_incompressible_is_rp),
      cmocka_unit_test(test_convergence),
      cmocka_unit_test(test_profiles_boundary_condition),
      cmocka_unit_test(test_left_model_domain),
      cmocka_unit_test(test_collapse_radius_3_10),
      cmocka_unit_test(test_rhs_satisfies_km),
      cmocka_unit_test(test_host_driven_advance),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
