/* test_sens.c — forward sensitivities (src/lib/hb_sens.c, generated/hb_km_sens.h).
 *
 * 1. hb_km_sens against hb_rhs (the runtime's km_rddot): F equal to rounding, and each partial
 *    derivative against a central difference of hb_rhs in x, v and each group.
 * 2. hb_sensitivities against central differences of the solution: both at rtol 1e-12, a
 *    relative step 1e-5 in ln(theta), agreement to 1e-6 of max_i |dR/dln theta| over the frames
 *    (the difference's own error: h^2 R'''/6 ~ 1e-10 and rtol/h ~ 1e-7), for every shipped
 *    model (all its parameters) and every key class hb_sensitivities supports, on the bundled
 *    laser-cavitation scene and on scenes that exercise each branch of p_G0 and Rdot(0).
 */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "hb_internal.h"
#include "hb_km_sens.h"
#include "hb_registry.h"

#define NT 40

static hb_scene *load_text(const char *text) {
  hb_scene *s = NULL;
  char err[1024];
  if (hb_scene_load_string(text, "sens-test", &s, err, sizeof err) != 0) {
    fprintf(stderr, "scene: %s\n", err);
    return NULL;
  }
  return s;
}

static void set(hb_scene *s, const char *fmt, ...) {
  char buf[4096], err[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (hb_scene_set(s, buf, err, sizeof err) != 0) {
    fprintf(stderr, "set %s: %s\n", buf, err);
    fail();
  }
}

/* a moderate collapse and rebound: R(0)/R0 = 2, Rdot(0) != 0, p_v != 0 (every group nonzero) */
static const char *BASE = "schema = 1\n[medium]\nmodel = \"%s\"\ndensity = 1000.0\n"
                          "sound_speed = 1500.0\nviscosity = 0.01\nsurface_tension = 0.07\n"
                          "[bubble]\nradius = 50.0e-6\ninitial_radius = 100.0e-6\n"
                          "initial_velocity = %s\npolytropic_exponent = 1.4\n"
                          "vapour_pressure = 2300.0\n%s"
                          "[forcing]\ntype = \"constant\"\nambient_pressure = 1.0e5\n"
                          "[solve]\nequation = \"%s\"\nt_end = 2.0e-5\nmethod = \"dop853\"\n";

static hb_scene *base_scene(const char *model, const char *v0, const char *extra, const char *eq) {
  char text[4096];
  snprintf(text, sizeof text, BASE, model, v0, extra, eq);
  return load_text(text);
}

static void times_of(const hb_scene *s, double *t) {
  const double te = hb_scene_config(s)->t_end;
  for (int i = 0; i < NT; i++)
    t[i] = te * (i + 1) / NT;
}

static int run_R(hb_scene *s, const double *t, double *R) {
  char buf[4096], err[1024];
  size_t at = (size_t)snprintf(buf, sizeof buf, "output.times=[");
  for (int i = 0; i < NT; i++)
    at += (size_t)snprintf(buf + at, sizeof buf - at, "%s%.17g", i ? "," : "", t[i]);
  snprintf(buf + at, sizeof buf - at, "]");
  if (hb_scene_set(s, buf, err, sizeof err) != 0) {
    fprintf(stderr, "%s\n", err);
    return 1;
  }
  hb_solver *sol = NULL;
  if (hb_solver_alloc(s, HB_RECORD_SERIES, &sol, err, sizeof err) != 0) {
    fprintf(stderr, "%s\n", err);
    return 1;
  }
  int rc = hb_solver_run(sol) == HB_STATUS_OK && hb_solver_series_length(sol) == NT ? 0 : 1;
  if (rc == 0) {
    const hb_sample *ser = hb_solver_series(sol);
    for (int i = 0; i < NT; i++)
      R[i] = ser[i].R;
  } else {
    fprintf(stderr, "solve: %s\n", hb_solver_summary(sol)->message);
  }
  hb_solver_free(sol);
  return rc;
}

static double key_value(const hb_scene *s, const char *key) {
  const hb_config *c = hb_scene_config(s);
  const char *pfx = "medium.parameters.";
  if (strncmp(key, pfx, strlen(pfx)) == 0) {
    for (int j = 0; j < c->model->n_params; j++)
      if (strcmp(c->model->params[j].name, key + strlen(pfx)) == 0)
        return c->params[j];
  }
  const char *const names[] = {
      "medium.viscosity",    "medium.surface_tension", "medium.sound_speed",
      "bubble.radius",       "bubble.initial_radius",  "bubble.initial_velocity",
      "bubble.gas_pressure", "bubble.vapour_pressure", "bubble.polytropic_exponent"};
  const double vals[] = {c->viscosity,    c->surface_tension, c->sound_speed,
                         c->radius,       c->initial_radius,  c->initial_velocity,
                         c->gas_pressure, c->vapour_pressure, c->polytropic_exponent};
  for (size_t i = 0; i < sizeof vals / sizeof vals[0]; i++)
    if (strcmp(names[i], key) == 0)
      return vals[i];
  return NAN;
}

/* The check of one scene (built by mk(arg), tolerances set here) and its keys. */
static double check_scene(hb_scene *(*mk)(const char *), const char *arg, const char *const *keys,
                          size_t nk, const double *key_values) {
  hb_scene *s = mk(arg);
  assert_non_null(s);
  set(s, "solve.rtol=1e-12");
  set(s, "solve.atol=1e-12");
  double t[NT], R[NT], Rd[NT], dR[NT * HB_SENS_MAX_KEYS];
  times_of(s, t);
  char err[1024];
  long nrhs = 0;
  int rc = hb_sensitivities(s, keys, nk, t, NT, R, Rd, dR, &nrhs, err, sizeof err);
  if (rc != 0)
    fprintf(stderr, "%s: %s\n", arg, err);
  assert_int_equal(rc, 0);
  double Rref[NT];
  assert_int_equal(run_R(s, t, Rref), 0);
  double worst = 0.0;
  for (int i = 0; i < NT; i++) /* the augmented solve's R is the ordinary solve's */
    assert_true(fabs(R[i] - Rref[i]) <= 1e-9 * Rref[i]);
  for (size_t k = 0; k < nk; k++) {
    const double th =
        key_values != NULL && !isnan(key_values[k]) ? key_values[k] : key_value(s, keys[k]);
    assert_true(th != 0.0 && isfinite(th));
    const double h = 1e-5;
    double Rp[NT], Rm[NT];
    hb_scene *sp = mk(arg), *sm = mk(arg);
    assert_non_null(sp);
    assert_non_null(sm);
    set(sp, "solve.rtol=1e-12");
    set(sp, "solve.atol=1e-12");
    set(sm, "solve.rtol=1e-12");
    set(sm, "solve.atol=1e-12");
    set(sp, "%s=%.17g", keys[k], th * exp(h));
    set(sm, "%s=%.17g", keys[k], th * exp(-h));
    assert_int_equal(run_R(sp, t, Rp), 0);
    assert_int_equal(run_R(sm, t, Rm), 0);
    hb_scene_free(sp);
    hb_scene_free(sm);
    double big = 0.0, diff = 0.0;
    for (int i = 0; i < NT; i++) {
      const double an = th * dR[i * nk + k], fd = (Rp[i] - Rm[i]) / (2.0 * h);
      big = fmax(big, fabs(an));
      diff = fmax(diff, fabs(an - fd));
    }
    const double rel = diff / big;
    printf("  %-16s %-28s max|dR/dln| = %.3e m, rel. difference %.2e\n", arg, keys[k], big, rel);
    assert_true(big > 0.0);
    assert_true(rel <= 1e-6);
    worst = fmax(worst, rel);
  }
  hb_scene_free(s);
  return worst;
}

static hb_scene *mk_base(const char *model) {
  hb_scene *s = base_scene(model, "-1.0", "", "keller_miksis");
  char err[1024];
  /* at its default J_m = 10 the Gent medium locks (R/R0 reaches the edge of its domain, 0.53)
   * in this collapse: a solve that cannot be completed, sensitivities or not */
  if (s != NULL && strcmp(model, "gent") == 0 &&
      hb_scene_set(s, "medium.parameters.locking_invariant=100.0", err, sizeof err) != 0) {
    hb_scene_free(s);
    return NULL;
  }
  return s;
}
static hb_scene *mk_pg(const char *model) {
  return base_scene(model, "-1.0", "gas_pressure = 1.2e5\n", "keller_miksis");
}
static hb_scene *mk_req(const char *model) {
  return base_scene(model, "-1.0", "equilibrium_radius = 45.0e-6\n", "rayleigh_plesset");
}
static hb_scene *mk_paper(const char *model) {
  return base_scene(model, "\"paper\"", "", "keller_miksis");
}
static hb_scene *mk_laser(const char *unused) {
  (void)unused;
  hb_scene *s = NULL;
  char err[1024];
  if (hb_scene_load(HB_SOURCE_DIR "/examples/laser_cavitation_gel.toml", &s, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    return NULL;
  }
  char e2[1024];
  if (hb_scene_set(s, "solve.method=\"dop853\"", e2, sizeof e2) != 0) {
    hb_scene_free(s);
    return NULL;
  }
  return s;
}

/* every shipped model: all its parameters, and the scene scalars */
static void every_model(void **state) {
  (void)state;
  for (size_t mi = 0; mi < hb_model_count(); mi++) {
    const hb_model *const *m = &(const hb_model *){hb_model_at(mi)};
    const char *keys[HB_SENS_MAX_KEYS];
    char names[HB_MODEL_MAX_PARAMS][160];
    size_t nk = 0;
    for (int j = 0; j < (*m)->n_params; j++) {
      snprintf(names[j], sizeof names[j], "medium.parameters.%s", (*m)->params[j].name);
      if ((*m)->params[j].default_value != 0.0)
        keys[nk++] = names[j];
    }
    keys[nk++] = "medium.viscosity";
    keys[nk++] = "bubble.initial_radius";
    keys[nk++] = "bubble.radius";
    check_scene(mk_base, (*m)->name, keys, nk, NULL);
  }
}

/* every scene scalar, with p_G0 from equilibrium at R0 (2.13)-(2.14) */
static void scalars_default_gas(void **state) {
  (void)state;
  const char *keys[] = {"medium.viscosity",       "medium.surface_tension",
                        "medium.sound_speed",     "bubble.radius",
                        "bubble.initial_radius",  "bubble.initial_velocity",
                        "bubble.vapour_pressure", "bubble.polytropic_exponent"};
  check_scene(mk_base, "neo_hookean", keys, sizeof keys / sizeof keys[0], NULL);
}

/* p_G0 given: the gas pressure itself, and S and R0 no longer move it */
static void scalars_given_gas(void **state) {
  (void)state;
  const char *keys[] = {"bubble.gas_pressure", "medium.surface_tension", "bubble.radius",
                        "bubble.vapour_pressure"};
  check_scene(mk_pg, "neo_hookean", keys, sizeof keys / sizeof keys[0], NULL);
}

/* p_G0 from R_eq (Rayleigh-Plesset): R_eq, k, S, p_v, R0 */
static void scalars_equilibrium_radius(void **state) {
  (void)state;
  const char *keys[] = {"bubble.equilibrium_radius", "bubble.polytropic_exponent",
                        "medium.surface_tension", "bubble.vapour_pressure", "bubble.radius"};
  const double vals[] = {45.0e-6, NAN, NAN, NAN, NAN};
  check_scene(mk_req, "mooney_rivlin", keys, sizeof keys / sizeof keys[0], vals);
}

/* Rdot(0) "paper" = (p_v - p0)/(rho c): through p_v and c */
static void scalars_paper_velocity(void **state) {
  (void)state;
  const char *keys[] = {"medium.sound_speed", "bubble.vapour_pressure"};
  check_scene(mk_paper, "neo_hookean", keys, sizeof keys / sizeof keys[0], NULL);
}

/* the bundled laser-cavitation example (R_max/R_eq = 6, three collapses) */
static void bundled_laser(void **state) {
  (void)state;
  const char *keys[] = {"medium.parameters.shear_modulus", "medium.viscosity", "bubble.radius",
                        "bubble.initial_radius", "medium.surface_tension"};
  check_scene(mk_laser, "laser", keys, sizeof keys / sizeof keys[0], NULL);
}

/* hb_km_sens against hb_rhs: F to rounding, partials against central differences of hb_rhs */
static void km_sens_vs_rhs(void **state) {
  (void)state;
  const char *models[] = {"neo_hookean", "fung", "gent"};
  const char *eqs[] = {"keller_miksis", "rayleigh_plesset"};
  for (size_t mi = 0; mi < 3; mi++) {
    for (size_t ei = 0; ei < 2; ei++) {
      hb_scene *s = base_scene(models[mi], "-1.0", "", eqs[ei]);
      assert_non_null(s);
      const hb_config *cfg = hb_scene_config(s);
      hb_forcing f;
      assert_int_equal(hb_forcing_init(&f, cfg, 0), 0);
      hb_rhs_ctx c;
      hb_rhs_setup(&c, cfg, &f);
      const double states[][2] = {{1.7, -0.3}, {0.6, 2.5}, {1.05, 0.01}, {2.5, -4.0}};
      for (size_t si = 0; si < 4; si++) {
        const double x = states[si][0], v = states[si][1];
        hb_elastic el;
        cfg->model->elastic_d2(x, cfg->params, &el);
        const double g[6] = {c.inv_c, c.mu_h, c.S_h, c.pv_h, c.pG_h, c.k3};
        double d[HB_KS_N], y[2] = {x, v}, dy[2];
        hb_km_sens(x, v, g, el.E / c.p0, el.dE_dL / c.p0, 1.0, 0.0, d);
        assert_int_equal(hb_rhs(0.0, y, dy, &c), 0);
        assert_true(fabs(d[HB_KS_F] - dy[1]) <= 1e-13 * fmax(1.0, fabs(dy[1])));
        /* x (with E(x)), v, and every group of the context */
        double *field[] = {NULL, NULL, &c.inv_c, &c.mu_h, &c.S_h, &c.pv_h, &c.pG_h, &c.k3};
        const double an[] = {d[HB_KS_X] + d[HB_KS_E] * el.dE_dL / c.p0 +
                                 d[HB_KS_DE] * el.d2E_dL2 / c.p0,
                             d[HB_KS_V],
                             d[HB_KS_IC],
                             d[HB_KS_MU],
                             d[HB_KS_S],
                             d[HB_KS_PV],
                             d[HB_KS_PG],
                             d[HB_KS_K3]};
        for (int q = 0; q < 8; q++) {
          if (q == 2 && c.inv_c == 0.0)
            continue; /* RP: ic is not a group of the equation */
          double *pv = q == 0 ? &y[0] : q == 1 ? &y[1] : field[q];
          const double keep = *pv, h = 1e-6 * fmax(fabs(keep), 1e-3);
          double fp[2], fm[2];
          *pv = keep + h;
          assert_int_equal(hb_rhs(0.0, y, fp, &c), 0);
          *pv = keep - h;
          assert_int_equal(hb_rhs(0.0, y, fm, &c), 0);
          *pv = keep;
          const double fd = (fp[1] - fm[1]) / (2.0 * h);
          if (!(fabs(fd - an[q]) <=
                1e-6 * fmax(fabs(an[q]), fabs(dy[1]) / fmax(fabs(keep), 1e-3)))) {
            fprintf(stderr, "%s %s state %zu partial %d: analytic %.12g fd %.12g\n", models[mi],
                    eqs[ei], si, q, an[q], fd);
            fail();
          }
        }
      }
      hb_forcing_free(&f);
      hb_scene_free(s);
    }
  }
}

/* every shipped model's elastic_dp (derive/emit.py: sympy's dE/dp_j and d(dE/dL)/dp_j) against
 * a Richardson central difference of its own E(L; p) and dE/dL(L; p) (h = 1e-5 relative, error
 * O(h^4)) over stretches from 0.05 to 8 (the range of a collapse and a laser bubble's R_max/R0)
 * inside the domain, near L = 1 included, at the
 * defaults and at 1.3 x the defaults: agreement to 1e-8 of the largest |derivative| on the
 * grid (the quadratures' own rtol is 1e-10) */
static void model_dp_vs_differences(void **state) {
  (void)state;
  for (size_t mi = 0; mi < hb_model_count(); mi++) {
    const hb_model *m = hb_model_at(mi);
    assert_non_null(m->elastic_dp);
    for (int variant = 0; variant < 2; variant++) {
      double p[HB_MODEL_MAX_PARAMS] = {0};
      hb_model_default_params(m, p);
      for (int j = 0; j < m->n_params; j++)
        p[j] *= variant ? 1.3 : 1.0;
      double Lmin = 0.0, Lmax = INFINITY;
      m->domain(p, &Lmin, &Lmax);
      const double lo = fmax(0.05, 1.05 * Lmin), hi = fmin(8.0, 0.95 * Lmax);
      double Ls[48];
      int nL = 0;
      for (int i = 0; i < 24; i++)
        Ls[nL++] = lo * pow(hi / lo, i / 23.0);
      const double near[] = {1.0 - 1e-2, 1.0 - 1e-5, 1.0 + 1e-7, 1.0 + 1e-3};
      for (int i = 0; i < 4; i++)
        Ls[nL++] = near[i];
      for (int j = 0; j < m->n_params; j++) {
        /* a parameter at 0 (a nested model's extra one) steps on the scale of its kind */
        const double unit = strcmp(m->params[j].unit, "Pa") == 0 ? m->shear_modulus(p) : 1.0;
        const double h = 1e-5 * (p[j] != 0.0 ? fabs(p[j]) : unit);
        double worstE = 0.0, worstG = 0.0, bigE = 0.0, bigG = 0.0;
        for (int i = 0; i < nL; i++) {
          const double L = Ls[i];
          double dE[HB_MODEL_MAX_PARAMS], dg[HB_MODEL_MAX_PARAMS], fE[4], fg[4];
          m->elastic_dp(L, p, dE, dg);
          const double steps[4] = {h, -h, 0.5 * h, -0.5 * h};
          for (int q = 0; q < 4; q++) {
            double pp[HB_MODEL_MAX_PARAMS];
            memcpy(pp, p, sizeof pp);
            pp[j] += steps[q];
            hb_elastic el;
            m->elastic(L, pp, &el);
            fE[q] = el.E;
            fg[q] = el.dE_dL;
          }
          const double fdE = (4.0 * (fE[2] - fE[3]) / h - (fE[0] - fE[1]) / (2.0 * h)) / 3.0;
          const double fdG = (4.0 * (fg[2] - fg[3]) / h - (fg[0] - fg[1]) / (2.0 * h)) / 3.0;
          bigE = fmax(bigE, fabs(fdE));
          bigG = fmax(bigG, fabs(fdG));
          /* less the difference's own rounding, ~3 eps |E|/h (E = eta1/L^4 dwarfs dE/deta2) */
          const double rE = 100.0 * DBL_EPSILON * fmax(fabs(fE[0]), fabs(fE[1])) / h;
          const double rG = 100.0 * DBL_EPSILON * fmax(fabs(fg[0]), fabs(fg[1])) / h;
          worstE = fmax(worstE, fabs(dE[j] - fdE) - rE);
          worstG = fmax(worstG, fabs(dg[j] - fdG) - rG);
        }
        fprintf(stderr, "  %-16s %-20s dE/dp rel. difference %.1e, d(dE/dL)/dp %.1e\n", m->name,
                m->params[j].name, worstE / bigE, worstG / bigG);
        assert_true(bigE > 0.0 && bigG > 0.0);
        assert_true(worstE <= 1e-8 * bigE);
        assert_true(worstG <= 1e-8 * bigG);
      }
    }
  }
}

/* what cannot be done is refused with a message naming the key or the method */
static void refusals(void **state) {
  (void)state;
  hb_scene *s = mk_base("neo_hookean");
  assert_non_null(s);
  double t = 1e-6, R, Rd, dR[2];
  char err[1024];
  const char *bad[] = {"medium.density"};
  assert_int_equal(hb_sensitivities(s, bad, 1, &t, 1, &R, &Rd, dR, NULL, err, sizeof err), 2);
  assert_non_null(strstr(err, "medium.density"));
  set(s, "solve.method=\"msbdf\"");
  const char *ok[] = {"medium.viscosity"};
  assert_int_equal(hb_sensitivities(s, ok, 1, &t, 1, &R, &Rd, dR, NULL, err, sizeof err), 2);
  assert_non_null(strstr(err, "solve.method"));
  hb_scene_free(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(model_dp_vs_differences),
      cmocka_unit_test(km_sens_vs_rhs),
      cmocka_unit_test(refusals),
      cmocka_unit_test(scalars_default_gas),
      cmocka_unit_test(scalars_given_gas),
      cmocka_unit_test(scalars_equilibrium_radius),
      cmocka_unit_test(scalars_paper_velocity),
      cmocka_unit_test(bundled_laser),
      cmocka_unit_test(every_model),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
