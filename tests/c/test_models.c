/* test_models.c — the compiled, generated models against independent oracles:
 *   - mpmath reference tables (generated/reference/<model>.csv, 30+ digits) for every model;
 *   - the paper's closed forms (2.18), corrected (A4), (A8), (A10), typed in here by hand;
 *   - Table 1's asymptotes, the small-strain limit and the stress-free reference.
 * Accuracy bound (issue #2): |E − E_ref| <= 1e-13 · max(|E_ref|, η|L − 1|), and the same for
 * dE/dL with scale max(|g_ref|, η), plus the conditioning floor 4κu (κ = |L f'/f|, u = 2^-53)
 * that no double evaluation can beat (only steep laws near their domain ends reach it). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "hb_registry.h"

/* cmocka 1.1.5 (Debian 12) has only a float comparison: a double one, with the values shown. */
#define assert_double_equal(a, b, eps) assert_close_((a), (b), (eps), #a, __FILE__, __LINE__)
static void assert_close_(double a, double b, double eps, const char *what, const char *file,
                          int line) {
  if (!(fabs(a - b) <= eps)) {
    print_error("%s = %.17g, expected %.17g within %g\n", what, a, b, eps);
    _fail(file, line);
  }
}

#define BOUND 1e-13
#define U_ROUND 1.1102230246251565e-16

typedef struct row {
  double L, E, g, dg;
} row;

static size_t load_reference(const char *model, row *rows, size_t cap, double *eta) {
  char path[1024];
  snprintf(path, sizeof path, "%s/generated/reference/%s.csv", HB_SOURCE_DIR, model);
  FILE *fp = fopen(path, "r");
  assert_non_null(fp);
  char line[512];
  size_t n = 0;
  *eta = 0.0;
  while (fgets(line, sizeof line, fp) != NULL) {
    if (strncmp(line, "# eta=", 6) == 0) {
      *eta = strtod(line + 6, NULL);
      continue;
    }
    if (line[0] == '#' || line[0] == 'L') {
      continue;
    }
    assert_true(n < cap);
    char *s = line;
    rows[n].L = strtod(s, &s);
    rows[n].E = strtod(s + 1, &s);
    rows[n].g = strtod(s + 1, &s);
    rows[n].dg = strtod(s + 1, &s);
    n++;
  }
  fclose(fp);
  return n;
}

static double rel_err(double got, double ref, double scale, double kappa) {
  double allow = 1.0 + 4.0 * kappa * U_ROUND * fabs(ref) / (scale * BOUND);
  return fabs(got - ref) / scale / allow;
}

/* Every registered shipped model against its mpmath table. */
static void test_against_mpmath(void **state) {
  (void)state;
  static row rows[1024];
  for (size_t i = 0; hb_registry_shipped[i] != NULL; i++) {
    const hb_model *m = hb_registry_shipped[i];
    double eta, p[HB_MODEL_MAX_PARAMS];
    size_t n = load_reference(m->name, rows, 1024, &eta);
    assert_true(n >= 200);
    hb_model_default_params(m, p);
    assert_double_equal(m->shear_modulus(p), eta, 1e-9 * eta);
    double worst_E = 0, worst_g = 0, worst_dg = 0;
    int near_one = 0;
    for (size_t k = 0; k < n; k++) {
      const row *r = &rows[k];
      hb_elastic e;
      m->elastic_d2(r->L, p, &e);
      double sE = fmax(fmax(fabs(r->E), eta * fabs(r->L - 1.0)), 1e-300);
      double sg = fmax(fmax(fabs(r->g), eta), 1e-300);
      double sdg = fmax(fmax(fabs(r->dg), eta), 1e-300);
      double kE = r->E != 0.0 ? fabs(r->L * r->g / r->E) : 1.0;
      double kg = r->g != 0.0 ? fabs(r->L * r->dg / r->g) : 1.0;
      worst_E = fmax(worst_E, rel_err(e.E, r->E, sE, kE));
      worst_g = fmax(worst_g, rel_err(e.dE_dL, r->g, sg, kg));
      worst_dg = fmax(worst_dg, fabs(e.d2E_dL2 - r->dg) / sdg);
      near_one += fabs(r->L - 1.0) <= 1e-8;
    }
    print_message(
        "%-14s %zu stretches: E %.2e  dE/dL %.2e  d2E/dL2 %.2e (relative to bound scale)\n",
        m->name, n, worst_E, worst_g, worst_dg);
    assert_true(near_one >= 2);
    assert_true(worst_E <= BOUND);
    assert_true(worst_g <= BOUND);
    /* d2E/dL2 is for Jacobians only: a looser, still tight, bound */
    assert_true(worst_dg <= 1e-11);
  }
}

/* The paper's closed forms, evaluated in long double away from L = 1 (where the printed forms
 * cancel) and compared with the generated code. */
static long double nh_paper(long double L, long double eta) { /* (2.18) */
  return eta / 2 * (5 - 4 / L - 1 / (L * L * L * L));
}
static long double mr_corrected(long double L, long double e1, long double e2) { /* (A4) fixed */
  return e1 / 2 * (5 - 4 / L - 1 / (L * L * L * L)) + e2 * (2 * L - 1 / (L * L) - 1);
}
static long double mr_printed(long double L, long double e1, long double e2) { /* (A4) as printed */
  return e1 / 2 * (5 - 4 / L - 1 / (L * L * L * L)) - e2 * (2 * L - 1 / (L * L) - 1);
}
static long double le_paper(long double L, long double eta) { /* (A8) */
  return 2 * eta * (1 - 1 / (L * L));
}
static long double yc_paper(long double L, long double eta) { /* (A10) */
  return 4 * eta / 3 * (1 - 1 / (L * L * L));
}

static double model_E(const char *name, double L, const double *p) {
  const hb_model *m = hb_model_find(name);
  assert_non_null(m);
  hb_elastic e;
  m->elastic(L, p, &e);
  return e.E;
}

static void test_paper_closed_forms(void **state) {
  (void)state;
  const double eta = 1e5, mr[2] = {7e4, 3e4};
  int n = 0;
  for (int k = 0; k <= 240; k++) {
    double L = pow(10.0, -3.0 + 6.0 * k / 240.0);
    if (fabs(L - 1.0) < 1e-2) {
      continue;
    }
    double scale = fmax(fabs((double)nh_paper(L, eta)), eta * fabs(L - 1));
    assert_true(fabs(model_E("neo_hookean", L, &eta) - (double)nh_paper(L, eta)) <= 1e-13 * scale);
    scale = fmax(fabs((double)le_paper(L, eta)), eta * fabs(L - 1));
    assert_true(fabs(model_E("linear_elastic", L, &eta) - (double)le_paper(L, eta)) <=
                1e-13 * scale);
    scale = fmax(fabs((double)yc_paper(L, eta)), eta * fabs(L - 1));
    assert_true(fabs(model_E("yang_church", L, &eta) - (double)yc_paper(L, eta)) <= 1e-13 * scale);
    double ref = (double)mr_corrected(L, mr[0], mr[1]);
    scale = fmax(fabs(ref), eta * fabs(L - 1));
    assert_true(fabs(model_E("mooney_rivlin", L, mr) - ref) <= 1e-13 * scale);
    n++;
  }
  assert_true(n >= 200);
}

/* Erratum (docs/errata.md): printed (A4) gives E ≈ 4(η1 − η2)ε, not 4ηε. */
static void test_mooney_rivlin_erratum(void **state) {
  (void)state;
  const double p[2] = {7e4, 3e4}, eta = 1e5, eps = 1e-6;
  double generated = model_E("mooney_rivlin", 1 + eps, p) / (4 * eta * eps);
  double printed = (double)(mr_printed(1 + eps, p[0], p[1]) / (4 * eta * eps));
  assert_double_equal(generated, 1.0, 1e-5);
  assert_double_equal(printed, (p[0] - p[1]) / eta, 1e-5); /* 0.4: fails the small-strain check */
  assert_true(fabs(printed - 1.0) > 0.5);
  /* and with η2 = 0 both reduce to neo-Hookean */
  const double q[2] = {1e5, 0.0};
  assert_double_equal(model_E("mooney_rivlin", 0.3, q), (double)nh_paper(0.3L, 1e5L), 1e-9);
}

/* Table 1: dimensionless force (R/R0)^2 E/η and its asymptotes. */
static void test_table1_asymptotes(void **state) {
  (void)state;
  const double eta = 1e5;
  for (int side = 0; side < 2; side++) {
    double L = side == 0 ? 1e-5 : 1e5;
    double f_nh = L * L * model_E("neo_hookean", L, &eta) / eta;
    double f_yc = L * L * model_E("yang_church", L, &eta) / eta;
    double f_le = L * L * model_E("linear_elastic", L, &eta) / eta;
    if (side == 0) { /* R << R0 */
      assert_double_equal(f_nh / (-0.5 / (L * L)), 1.0, 1e-3);
      assert_double_equal(f_yc / (-4.0 / 3.0 / L), 1.0, 1e-3);
      assert_double_equal(f_le / -2.0, 1.0, 1e-3);
    } else { /* R >> R0 */
      assert_double_equal(f_nh / (2.5 * L * L), 1.0, 1e-3);
      assert_double_equal(f_yc / (4.0 / 3.0 * L * L), 1.0, 1e-3);
      assert_double_equal(f_le / (2.0 * L * L), 1.0, 1e-3);
    }
  }
}

/* Every model: E(1) = 0, dE/dL(1) = 4η, stress-free and trace-free stress, 1 inside domain. */
static void test_reference_state(void **state) {
  (void)state;
  for (size_t i = 0; i < hb_model_count(); i++) {
    const hb_model *m = hb_model_at(i);
    double p[HB_MODEL_MAX_PARAMS], lo, hi, tau[2];
    hb_model_default_params(m, p);
    assert_int_equal(m->abi_version, HB_MODEL_ABI_VERSION);
    m->domain(p, &lo, &hi);
    assert_true(lo < 1.0 && hi > 1.0);
    hb_elastic e;
    m->elastic_d2(1.0, p, &e);
    assert_true(e.E == 0.0);
    double eta = m->shear_modulus(p);
    assert_true(fabs(e.dE_dL - 4.0 * eta) <= 1e-14 * fmax(eta, 1e-300) || eta == 0.0);
    m->stress(1.0, p, tau);
    assert_true(tau[0] == 0.0 && tau[1] == 0.0);
    m->stress(1.7, p, tau);
    assert_true(fabs(tau[0] + 2.0 * tau[1]) <= 1e-15 * fabs(tau[0]));
  }
}

/* Gent exists only for I1 − 3 < Jm: the domain ends where I1(L) − 3 = Jm. */
static void test_gent_domain(void **state) {
  (void)state;
  const hb_model *m = hb_model_find("gent");
  assert_non_null(m);
  double p[2] = {1e5, 2.0}, lo, hi;
  m->domain(p, &lo, &hi);
  double I1lo = pow(lo, -4) + 2 * lo * lo, I1hi = pow(hi, -4) + 2 * hi * hi;
  assert_double_equal(I1lo - 3.0, p[1], 1e-9);
  assert_double_equal(I1hi - 3.0, p[1], 1e-9);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_against_mpmath),        cmocka_unit_test(test_paper_closed_forms),
      cmocka_unit_test(test_mooney_rivlin_erratum), cmocka_unit_test(test_table1_asymptotes),
      cmocka_unit_test(test_reference_state),       cmocka_unit_test(test_gent_domain),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
