/*
 * test_reference.c — the project's own high-accuracy references.
 *
 * Scenes: examples/rayleigh_collapse_neo_hookean.toml (§4.1, KM, k = 1.4, 100 bar
 * step, eta = 100 kPa) and examples/harmonic_282kHz_neo_hookean.toml (§4.3, KM,
 * k = 1, 1 MPa at 282 kHz, 10 cycles).  The reference digits below are those on
 * which three different GSL steppers (rk8pd, rkck, rkf45: orders 8, 5, 4) agree
 * at rtol = 1e-13, atol = 1e-16 — the spread is below 5e-13 relative for every
 * quantity, so 12 significant digits are verified.  The first test re-checks
 * that agreement; the second checks that the default settings (no method or
 * tolerance in the scene) reproduce them to 1e-8 relative.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <gsl/gsl_errno.h>

#include "test_runtime_util.h"

typedef struct reference {
  const char *scene;
  double R_min_first, t_min_first, R_min, R_max, Rdot_max_abs, R_final;
} reference;

static const reference REFS[] = {
    {"rayleigh_collapse_neo_hookean", 1.22759866144600e-06, 9.70627472885500e-08,
     1.22759866144600e-06, 1.0e-05, 554.839765411400, 4.43012647977500e-06},
    {"harmonic_282kHz_neo_hookean", 4.39432634571200e-07, 3.51620606200000e-06,
     4.32278798510300e-07, 4.88609244644400e-05, 2969.08162404000, 2.70536341173000e-05},
};

static hb_scene *load_example(const char *name, const char *const *sets) {
  char path[1024], err[1024];
  snprintf(path, sizeof path, "%s/examples/%s.toml", HB_SOURCE_DIR, name);
  hb_scene *s = NULL;
  if (hb_scene_load(path, &s, err, sizeof err) != 0) {
    fprintf(stderr, "%s\n", err);
    return NULL;
  }
  for (size_t i = 0; sets != NULL && sets[i] != NULL; i++) {
    if (hb_scene_set(s, sets[i], err, sizeof err) != 0) {
      fprintf(stderr, "%s\n", err);
      hb_scene_free(s);
      return NULL;
    }
  }
  return s;
}

static double compare(const reference *r, const hb_summary *u) {
  double e = tu_rel(u->R_min_first, r->R_min_first);
  e = fmax(e, tu_rel(u->t_min_first, r->t_min_first));
  e = fmax(e, tu_rel(u->R_min, r->R_min));
  e = fmax(e, tu_rel(u->R_max, r->R_max));
  e = fmax(e, tu_rel(u->Rdot_max_abs, r->Rdot_max_abs));
  e = fmax(e, tu_rel(u->R_final, r->R_final));
  return e;
}

static void test_reference_digits(void **state) {
  (void)state;
  const char *methods[] = {"rk8pd", "rkck", "rkf45"};
  for (size_t k = 0; k < sizeof REFS / sizeof REFS[0]; k++) {
    for (size_t m = 0; m < 3; m++) {
      char meth[64];
      snprintf(meth, sizeof meth, "solve.method=%s", methods[m]);
      const char *sets[] = {meth, "solve.rtol=1e-13", "solve.atol=1e-16", NULL};
      hb_scene *s = load_example(REFS[k].scene, sets);
      assert_non_null(s);
      hb_solver *v = tu_run(s, 0);
      const hb_summary *u = hb_solver_summary(v);
      assert_int_equal(u->status, HB_STATUS_OK);
      double e = compare(&REFS[k], u);
      print_message("%s %s rtol 1e-13: max rel. deviation from reference %.2e\n", REFS[k].scene,
                    methods[m], e);
      assert_true(e < 2e-12);
      hb_solver_free(v);
      hb_scene_free(s);
    }
  }
}

static void test_defaults_reproduce_reference(void **state) {
  (void)state;
  for (size_t k = 0; k < sizeof REFS / sizeof REFS[0]; k++) {
    hb_scene *s = load_example(REFS[k].scene, NULL);
    assert_non_null(s);
    const hb_config *c = hb_scene_config(s);
    assert_string_equal(c->method, "rk8pd"); /* the scenes give no method or tolerance */
    hb_solver *v = tu_run(s, 0);
    const hb_summary *u = hb_solver_summary(v);
    assert_int_equal(u->status, HB_STATUS_OK);
    double e = tu_rel(u->R_min, REFS[k].R_min), all = compare(&REFS[k], u);
    print_message("%s defaults (%s, rtol %g, atol %g): R_min rel. error %.2e, all %.2e, %ld rhs\n",
                  REFS[k].scene, c->method, c->rtol, c->atol, e, all, u->rhs_evals);
    assert_true(e < 1e-8);
    assert_true(all < 1e-8);
    hb_solver_free(v);
    hb_scene_free(s);
  }
}

/* Every stepper (GSL and, when built, src/rk) solves the §4.1 scene at the
 * default tolerances to 1e-6 of the reference, with its minimum located. */
static void test_every_method(void **state) {
  (void)state;
  const char *methods[] = {"rk2",    "rk4",   "rkf45", "rkck",   "rk8pd", "rk1imp", "rk2imp",
                           "rk4imp", "bsimp", "msbdf", "dopri5", "tsit5", "vern65", "dop853"};
  for (size_t m = 0; m < sizeof methods / sizeof methods[0]; m++) {
    char set[64], err[512];
    snprintf(set, sizeof set, "solve.method=%s", methods[m]);
    hb_scene *s = load_example(REFS[0].scene, NULL);
    assert_non_null(s);
    if (hb_scene_set(s, set, err, sizeof err) != 0) {
      print_message("%s: not in this build (%s)\n", methods[m], err);
      assert_true(m >= 10); /* only the src/rk methods are optional */
      hb_scene_free(s);
      continue;
    }
    double limit = 1e-6;
    if (strcmp(methods[m], "rk1imp") == 0) {
      /* implicit Euler (order 1): 3e6 RHS at rtol 1e-10; looser and cheaper here */
      assert_int_equal(hb_scene_set(s, "solve.rtol=1e-7", err, sizeof err), 0);
      limit = 1e-3;
    }
    hb_solver *v = tu_run(s, 0);
    const hb_summary *u = hb_solver_summary(v);
    double e = tu_rel(u->R_min_first, REFS[0].R_min_first);
    print_message("%-7s status %s, R_min_first rel. error %.2e, %ld steps, %ld rhs\n", methods[m],
                  hb_status_name(u->status), e, u->steps, u->rhs_evals);
    assert_int_equal(u->status, HB_STATUS_OK);
    assert_true(u->has_min_first && e < limit);
    hb_solver_free(v);
    hb_scene_free(s);
  }
}

int main(void) {
  gsl_set_error_handler_off(); /* the library leaves GSL's handler to its host */
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_reference_digits),
      cmocka_unit_test(test_defaults_reproduce_reference),
      cmocka_unit_test(test_every_method),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
