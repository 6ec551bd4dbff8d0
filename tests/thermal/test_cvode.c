/*
 * test_cvode.c — solve.method = "cvode" (SUNDIALS CVODE, hb_cvode.c) on a thermal scene against
 * a tight reference, its located extrema, its step limit and its refusals.
 *
 * The scene: examples/imrv2_bubtherm.toml (laser cavitation in a gel, heat transfer in the gas,
 * three collapses in 120 us) at thermal.bubble_points = 25, the grid of the speed benchmark
 * (docs/thermal_performance.md).  The reference: GSL's msbdf at rtol = atol = 1e-12 on the same
 * grid, whose own error in R/R_max is below 1e-6 (msbdf at 1e-10 differs from it by 4.6e-7), so
 * the differences below are CVODE's time-integration error.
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

#define NT 201 /* sample times, every 0.6 us */
#define NEV 32

typedef struct {
  double R[NT]; /* R/R_max at the sample times */
  hb_summary u;
  hb_event ev[NEV];
  size_t nev;
  hb_status st;
} run_out;

/* the scene with sets (NULL-terminated), solved with the series at NT times and the events */
static int run(const char *const *sets, run_out *o) {
  char err[1024], path[1024];
  snprintf(path, sizeof path, "%s/examples/imrv2_bubtherm.toml", HB_SOURCE_DIR);
  hb_scene *s = NULL;
  if (hb_scene_load(path, &s, err, sizeof err) != 0) {
    print_error("%s\n", err);
    return -1;
  }
  for (size_t i = 0; sets[i] != NULL; i++) {
    if (hb_scene_set(s, sets[i], err, sizeof err) != 0) {
      print_error("%s\n", err);
      hb_scene_free(s);
      return -1;
    }
  }
  const hb_config *c = hb_scene_config(s);
  double t[NT];
  for (int i = 0; i < NT; i++) {
    t[i] = c->t_end * i / (NT - 1);
  }
  hb_solver *v = NULL;
  if (hb_solver_alloc(s, HB_RECORD_SERIES | HB_RECORD_EVENTS, &v, err, sizeof err) != 0 ||
      hb_solver_set_output_times(v, t, NT, err, sizeof err) != 0) {
    print_error("%s\n", err);
    hb_solver_free(v);
    hb_scene_free(s);
    return -1;
  }
  o->st = hb_solver_run(v);
  o->u = *hb_solver_summary(v);
  const size_t n = hb_solver_series_length(v);
  const hb_sample *p = hb_solver_series(v);
  for (size_t i = 0; i < NT; i++) {
    o->R[i] = i < n ? p[i].R / 225e-6 : NAN;
  }
  o->nev = hb_solver_event_count(v) < NEV ? hb_solver_event_count(v) : NEV;
  if (o->nev > 0) { /* no events: hb_solver_events may be NULL, not for memcpy */
    memcpy(o->ev, hb_solver_events(v), o->nev * sizeof *o->ev);
  }
  int rc = n == NT || o->st != HB_STATUS_OK ? 0 : -1;
  for (size_t i = 0; rc == 0 && i < n; i++) {
    rc = p[i].t == t[i] ? 0 : -1; /* the times asked for, exactly */
  }
  hb_solver_free(v);
  hb_scene_free(s);
  return rc;
}

static double maxdiff(const double *a, const double *b) {
  double d = 0.0;
  for (int i = 0; i < NT; i++) {
    d = fmax(d, fabs(a[i] - b[i]));
  }
  return d;
}

static run_out REF, CV8, CV10;

static int setup(void **state) {
  (void)state;
  const char *ref[] = {"thermal.bubble_points=25", "solve.method=msbdf", "solve.rtol=1e-12",
                       "solve.atol=1e-12", NULL};
  const char *c8[] = {"thermal.bubble_points=25", "solve.method=cvode", "solve.rtol=1e-8",
                      "solve.atol=1e-8", NULL};
  const char *c10[] = {"thermal.bubble_points=25", "solve.method=cvode", "solve.rtol=1e-10",
                       "solve.atol=1e-10", NULL};
  if (run(ref, &REF) != 0 || run(c8, &CV8) != 0 || run(c10, &CV10) != 0) {
    return -1;
  }
  return REF.st == HB_STATUS_OK && CV8.st == HB_STATUS_OK && CV10.st == HB_STATUS_OK ? 0 : -1;
}

/* R(t) against the reference.  A BDF method's global error on this collapse is a few hundred
 * times its tolerance (the rebound times carry the error of the collapse; msbdf alike):
 * measured 4.1e-6 at 1e-8 and 9.4e-8 at 1e-10 with the gas amount held (1.3e-5 and 3e-7 when
 * CVODE stepped p, whose drift moved the rebounds).  Bounds 1e-4 and 3e-6 fail for a wrong
 * state inside a step (the interpolant taken off the step: 1e-2 and more) or a lost step; and
 * the error must fall with the tolerance (tenfold at least, measured 40x). */
static void test_against_reference(void **state) {
  (void)state;
  const double e8 = maxdiff(CV8.R, REF.R), e10 = maxdiff(CV10.R, REF.R);
  print_message("cvode max |dR|/R_max: %.3e at 1e-8 (%ld steps), %.3e at 1e-10 (%ld steps)\n", e8,
                CV8.u.steps, e10, CV10.u.steps);
  assert_true(e8 < 1e-4);
  assert_true(e10 < 3e-6);
  assert_true(e10 < 0.1 * e8);
}

/* The extrema CVODE's interpolant locates: as many, of the same kinds, at the reference's times
 * and radii.  Measured at 1e-8: R_min_first 1.4e-5 relative and t_min_first 8e-12 s, the later
 * extrema's times within 3e-9 s (the phase error the rebounds accumulate, 2e-5 of t_end, as R(t)
 * above), every radius within 3e-6 R_max.  Bounds: 1e-4, 1e-10 s, 1.2e-8 s (1e-4 of t_end) and
 * 3e-5 R_max, as the 1e-4 of R(t); a lost or spurious extremum fails the counts. */
static void test_extrema(void **state) {
  (void)state;
  assert_int_equal(CV8.u.n_minima, REF.u.n_minima);
  assert_int_equal(CV8.u.n_maxima, REF.u.n_maxima);
  assert_int_equal(CV8.nev, REF.nev);
  assert_true(REF.u.n_minima >= 3);
  const double rmin = fabs(CV8.u.R_min_first / REF.u.R_min_first - 1.0);
  const double dt1 = fabs(CV8.u.t_min_first - REF.u.t_min_first);
  double dt = 0.0, dr = 0.0;
  for (size_t i = 0; i < REF.nev; i++) {
    assert_int_equal(CV8.ev[i].kind, REF.ev[i].kind);
    dt = fmax(dt, fabs(CV8.ev[i].t - REF.ev[i].t));
    dr = fmax(dr, fabs(CV8.ev[i].R - REF.ev[i].R) / 225e-6);
  }
  print_message("R_min_first rel %.2e, t_min_first %.2e s; events |dt| <= %.2e s, |dR|/R_max "
                "<= %.2e\n",
                rmin, dt1, dt, dr);
  assert_true(rmin < 1e-4);
  assert_true(dt1 < 1e-10);
  assert_true(dt < 1.2e-8);
  assert_true(dr < 3e-5);
}

/* solve.method = "cvode_tight": CVODE's Newton iteration stopped at 0.1 of the error weights
 * (its default, "cvode") lets the iteration error into the error test: at rtol 1e-8 3 432
 * steps, 181 rejected; iterated to 0.003 of the weights with the Jacobian at most 10 steps old
 * (hb_cvode.c) 2 300 steps, 68 rejected, at 2.4e-5 of R_max from the reference (cvode 1.4e-5:
 * docs/thermal.md, "Cost", for the time at equal error).  Bounds: 2 800 steps (20% margin;
 * cvode's default test fails it), 4 rejected per hundred, the error bound of cvode (1e-4) and
 * the same extrema. */
static void test_tight(void **state) {
  (void)state;
  const char *sets[] = {"thermal.bubble_points=25", "solve.method=cvode_tight", "solve.rtol=1e-8",
                        "solve.atol=1e-8", NULL};
  run_out o;
  assert_int_equal(run(sets, &o), 0);
  assert_int_equal(o.st, HB_STATUS_OK);
  const double e = maxdiff(o.R, REF.R);
  print_message("cvode_tight at 1e-8: %ld steps, %ld rejected (cvode %ld, %ld), max "
                "|dR|/R_max %.3e\n",
                o.u.steps, o.u.rejected_steps, CV8.u.steps, CV8.u.rejected_steps, e);
  assert_true(o.u.steps < 2800);
  assert_true(o.u.rejected_steps < 0.04 * o.u.steps);
  assert_true(e < 1e-4);
  assert_int_equal(o.u.n_minima, REF.u.n_minima);
  assert_int_equal(o.u.n_maxima, REF.u.n_maxima);
  assert_int_equal(o.nev, REF.nev);
  assert_true(fabs(o.u.R_min_first / REF.u.R_min_first - 1.0) < 1e-4);
}

/* The gas amount (thermal.conserve_gas, the default): CVODE steps the state without p (msbdf:
 * p's rate 0, its value ignored), and p is the value that holds the discrete amount
 * (hb_thermal_p_of_mass, hb_solver.c), so the amount at every accepted state is m(0) to
 * rounding whatever the tolerance, in each of the four configurations (the shipped examples:
 * dry gas on the cold-liquid wall, with conduction in the medium, with vapour, with both).
 * Measured 2e-16 to 7e-16 at rtol 1e-6 (with p as CVODE's state: 2.4e-3 on imrv2_bubtherm,
 * 2e-5 at the shipped 1e-8).  Bound 1e-13 (~500 ulps: the amount is a sum over N <= 40 nodes
 * recomputed at each state) and 1e-10, the bar, far above it. */
static void test_gas_held(void **state) {
  (void)state;
  const char *const scenes[] = {"imrv2_bubtherm", "imrv2_medtherm", "imrv2_masstrans",
                                "imrv2_masstrans_medtherm"};
  const char *const methods[] = {"solve.method=cvode_tight", "solve.method=cvode",
                                 "solve.method=msbdf"};
  for (int i = 0; i < 4; i++) {
    for (int k = 0; k < 3; k++) {
      char err[1024], path[1024];
      snprintf(path, sizeof path, "%s/examples/%s.toml", HB_SOURCE_DIR, scenes[i]);
      hb_scene *s = NULL;
      assert_int_equal(hb_scene_load(path, &s, err, sizeof err), 0);
      assert_int_equal(hb_scene_set(s, methods[k], err, sizeof err), 0);
      assert_int_equal(hb_scene_set(s, "solve.rtol=1e-6", err, sizeof err), 0);
      assert_int_equal(hb_scene_set(s, "solve.atol=1e-6", err, sizeof err), 0);
      hb_solver *v = NULL;
      assert_int_equal(hb_solver_alloc(s, 0, &v, err, sizeof err), 0);
      hb_status st = hb_solver_run(v);
      const hb_summary *u = hb_solver_summary(v);
      print_message("%-26s %-26s rtol 1e-6: gas_mass_drift %.1e, %ld steps\n", scenes[i],
                    methods[k], u->gas_mass_drift, u->steps);
      assert_int_equal(st, HB_STATUS_OK);
      assert_true(u->gas_mass_drift < 1e-13);
      hb_solver_free(v);
      hb_scene_free(s);
    }
  }
}

/* The Rosenbrock methods (hb_ros.c, on the held state) against the same reference at rtol 1e-6:
 * one-step methods whose error tracks the tolerance (measured max |dR|/R_max 1.0e-6 for rodas4,
 * 1.1e-5 for rodas5p, against cvode_tight's 5.2e-4 at that tolerance).  Bounds 1e-4 (10x and
 * 100x margins: a wrong interpolant or a lost step is 1e-2), the reference's extrema, R_min_first
 * within 1e-4, and the gas amount held to rounding. */
static void test_rodas(void **state) {
  (void)state;
  const char *const methods[] = {"solve.method=rodas4", "solve.method=rodas5p"};
  for (int k = 0; k < 2; k++) {
    const char *sets[] = {"thermal.bubble_points=25", methods[k], "solve.rtol=1e-6",
                          "solve.atol=1e-6", NULL};
    run_out o;
    assert_int_equal(run(sets, &o), 0);
    assert_int_equal(o.st, HB_STATUS_OK);
    const double e = maxdiff(o.R, REF.R);
    print_message("%s at 1e-6: %ld steps, %ld rejected, max |dR|/R_max %.3e, drift %.1e\n",
                  methods[k], o.u.steps, o.u.rejected_steps, e, o.u.gas_mass_drift);
    assert_true(e < 1e-4);
    assert_int_equal(o.u.n_minima, REF.u.n_minima);
    assert_int_equal(o.u.n_maxima, REF.u.n_maxima);
    assert_int_equal(o.nev, REF.nev);
    assert_true(fabs(o.u.R_min_first / REF.u.R_min_first - 1.0) < 1e-4);
    assert_true(o.u.gas_mass_drift < 1e-13);
  }
}

/* solve.max_steps bounds CVODE's accepted steps as every method's, with the named status. */
static void test_max_steps(void **state) {
  (void)state;
  const char *sets[] = {"thermal.bubble_points=25", "solve.method=cvode", "solve.max_steps=150",
                        NULL};
  run_out o;
  assert_int_equal(run(sets, &o), 0);
  assert_int_equal(o.st, HB_STATUS_MAX_STEPS);
  assert_int_equal(o.u.steps, 150);
  assert_true(o.u.t_final > 0.0 && o.u.t_final < 120e-6);
  assert_non_null(strstr(o.u.message, "solve.max_steps = 150"));
}

/* cvode and cvode_tight on a polytropic scene: refused, the key named (the CLI's file and
 * line: thermal.cli_refusals). */
static void test_refusal(void **state) {
  (void)state;
  const char *const names[] = {"cvode", "cvode_tight"};
  for (int i = 0; i < 2; i++) {
    char text[512], err[1024] = "";
    snprintf(text, sizeof text,
             "schema = 1\n[medium]\nmodel = \"newtonian\"\ndensity = 1000.0\n"
             "sound_speed = 1500.0\nviscosity = 1.0e-3\n[bubble]\nradius = "
             "10.0e-6\npolytropic_exponent = 1.4\n"
             "[forcing]\ntype = \"constant\"\nambient_pressure = 101325.0\n"
             "[solve]\nt_end = 1.0e-6\nmethod = \"%s\"\n",
             names[i]);
    hb_scene *s = NULL;
    assert_int_equal(hb_scene_load_string(text, "poly.toml", &s, err, sizeof err), HB_E_SCENE);
    print_message("%s\n", err);
    assert_null(s);
    assert_non_null(strstr(err, "poly.toml:15:"));
    assert_non_null(strstr(err, "key 'solve.method'"));
    assert_non_null(strstr(err, names[i]));
    assert_non_null(strstr(err, "for thermal scenes"));
  }
}

int main(void) {
  gsl_set_error_handler_off();
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_against_reference),
      cmocka_unit_test(test_extrema),
      cmocka_unit_test(test_tight),
      cmocka_unit_test(test_gas_held),
      cmocka_unit_test(test_rodas),
      cmocka_unit_test(test_max_steps),
      cmocka_unit_test(test_refusal),
  };
  return cmocka_run_group_tests(tests, setup, NULL);
}
