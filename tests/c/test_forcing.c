/*
 * test_forcing.c — p_inf(t) of each forcing type against its formula (the forcing
 * table of docs/scene-format.md), and the analytic dp_inf/dt against a central difference.  Also:
 * no stepper steps over the forcing (stress scene 9754): a short pulse in a long run, and a
 * harmonic drive, are seen by every method at a loose tolerance.
 */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_errno.h>

#include "test_runtime_util.h"

static hb_scene *forcing_scene(const char *block) {
  char text[2048], err[512];
  snprintf(text, sizeof text,
           "schema = 1\n[medium]\nmodel = \"newtonian\"\ndensity = 1000.0\nsound_speed = 1500.0\n"
           "[bubble]\nradius = 10.0e-6\npolytropic_exponent = 1.0\n[forcing]\n%s\n"
           "[solve]\nt_end = 2e-5\n",
           block);
  hb_scene *s = NULL;
  if (hb_scene_load_string(text, "forcing", &s, err, sizeof err) != 0) {
    fprintf(stderr, "%s\n", err);
  }
  return s;
}

static void check_derivative(const hb_scene *s, double t0, double t1) {
  for (int i = 0; i <= 200; i++) {
    double t = t0 + (t1 - t0) * i / 200.0, h = 1e-12, pa, pb, p, dp, d;
    hb_scene_forcing(s, t, &p, &dp);
    hb_scene_forcing(s, t + h, &pa, &d);
    hb_scene_forcing(s, t - h, &pb, &d);
    double fd = (pa - pb) / (2 * h);
    double scale = fmax(fabs(dp), 1e5 * 1e5); /* amplitude x frequency */
    assert_true(fabs(fd - dp) <= 1e-5 * scale);
  }
}

static void test_step(void **state) {
  (void)state;
  hb_scene *s = forcing_scene("type = \"step\"\nambient_pressure = 1e5\namplitude = 1e7");
  double p, dp;
  hb_scene_forcing(s, 0.0, &p, &dp); /* applied at 0+: t = 0 of the run sees it */
  assert_true(p == 1e5 + 1e7 && dp == 0.0);
  hb_scene_forcing(s, 1e-6, &p, &dp);
  assert_true(p == 1e5 + 1e7 && dp == 0.0);
  hb_scene_free(s);
}

static void test_harmonic(void **state) {
  (void)state;
  hb_scene *s = forcing_scene("type = \"harmonic\"\nambient_pressure = 1e5\namplitude = 1e6\n"
                              "frequency = 282e3\nphase = 0.3\nsign = -1");
  double p, dp, t = 1.234e-6, w = 2 * M_PI * 282e3;
  hb_scene_forcing(s, t, &p, &dp);
  assert_true(tu_rel(p, 1e5 + 1e6 * sin(w * t + 0.3)) < 1e-14);
  check_derivative(s, 0.0, 1e-5);
  hb_scene_free(s);
}

static void test_gaussian(void **state) {
  (void)state;
  hb_scene *s = forcing_scene("type = \"gaussian\"\nambient_pressure = 1e5\namplitude = -5e6\n"
                              "delay = 3e-6\nwidth = 1e-6");
  double p, dp;
  hb_scene_forcing(s, 4e-6, &p, &dp);
  assert_true(tu_rel(p, 1e5 - 5e6 * exp(-1.0)) < 1e-14);
  check_derivative(s, 0.0, 8e-6);
  hb_scene_free(s);
}

static void test_histotripsy(void **state) {
  (void)state;
  hb_scene *s = forcing_scene("type = \"histotripsy\"\nambient_pressure = 1e5\namplitude = 2.4e7\n"
                              "frequency = 1e6\ndelay = 1e-6\npower = 3.7");
  double p, dp;
  hb_scene_forcing(s, 1e-6, &p, &dp); /* the peak of the tensile pulse */
  assert_true(tu_rel(p, 1e5 - 2.4e7) < 1e-14 && fabs(dp) < 1e-3);
  hb_scene_forcing(s, 0.4e-6, &p, &dp); /* outside |t - t0| <= 1/(2f) */
  assert_true(p == 1e5 && dp == 0.0);
  double u = 0.2e-6, b = 0.5 * (1 + cos(2 * M_PI * 1e6 * u));
  hb_scene_forcing(s, 1e-6 + u, &p, &dp);
  assert_true(tu_rel(p, 1e5 - 2.4e7 * pow(b, 3.7)) < 1e-13);
  check_derivative(s, 0.0, 2e-6);
  hb_scene_free(s);
}

/* ------------------------------------------------- the forcing is not stepped over */

static const char *const METHODS[] = {"rk2",    "rk4",    "rkf45",  "rkck",  "rk8pd",
                                      "rk1imp", "rk2imp", "rk4imp", "bsimp", "msbdf",
                                      "dopri5", "tsit5",  "vern65", "dop853"};

/* Stress scene 9754 (seed 20261213) with its forcing replaced by `block`: a small, very
 * viscous neo-Hookean bubble (R0 = 0.868 um) whose response to a 24 kPa disturbance is
 * quasi-static, so that the error control alone lets a step cross a 13 ns pulse. */
static hb_scene *pulse_scene(const char *block, const char *method, double rtol, double atol) {
  char text[4096], err[1024];
  snprintf(text, sizeof text,
           "schema = 1\n[medium]\nmodel = \"neo_hookean\"\ndensity = 1000\n"
           "viscosity = 0.64954627993180669\nsurface_tension = 0.0016765490215144578\n"
           "sound_speed = \"inf\"\n[medium.parameters]\nshear_modulus = 550263.06675701146\n"
           "[bubble]\nradius = 8.6761140587329058e-07\npolytropic_exponent = 1\n"
           "vapour_pressure = 0\n[forcing]\nambient_pressure = 112133.64940670997\n%s\n"
           "[solve]\nequation = \"rayleigh_plesset\"\nt_end = 9.4746973698476331e-07\n"
           "rtol = %.17g\natol = %.17g\nmethod = \"%s\"\nmax_steps = 100000\n",
           block, rtol, atol, method);
  hb_scene *s = NULL;
  if (hb_scene_load_string(text, "pulse", &s, err, sizeof err) != 0) {
    fprintf(stderr, "pulse_scene: %s\n", err);
  }
  return s;
}

typedef struct pulse_result {
  int ran; /* 0: the method is not in this build */
  double dip, rise;
  int n_min, n_max;
  long steps;
} pulse_result;

/* chunks > 0: the run is made of `chunks` hb_solver_advance calls of equal length, which
 * no step crosses (the reference, independent of the solver's own step limit). */
static pulse_result pulse_run(const char *block, const char *method, double rtol, double atol,
                              int chunks) {
  pulse_result r = {0, 0.0, 0.0, 0, 0, 0};
  hb_scene *s = pulse_scene(block, method, rtol, atol);
  assert_non_null(s);
  const double R0 = hb_scene_config(s)->radius;
  hb_solver *v = NULL;
  char err[512];
  if (hb_solver_alloc(s, 0, &v, err, sizeof err) != 0) {
    hb_scene_free(s);
    return r; /* src/rk not built */
  }
  if (chunks > 0) {
    const double t_end = hb_scene_config(s)->t_end;
    for (int k = 1; k <= chunks; k++) {
      hb_solver_advance(v, k == chunks ? t_end : t_end * k / chunks);
    }
  } else {
    hb_solver_run(v);
  }
  assert_int_equal(hb_solver_summary(v)->status, HB_STATUS_OK);
  const hb_summary *u = hb_solver_summary(v);
  r.ran = 1;
  r.dip = 1.0 - u->R_min / R0;
  r.rise = u->R_max / R0 - 1.0;
  r.n_min = u->n_minima;
  r.n_max = u->n_maxima;
  r.steps = u->steps;
  hb_solver_free(v);
  hb_scene_free(s);
  return r;
}

/* Every method at scene 9754's loose tolerance (rtol 1.3e-7) sees the pulse: the largest
 * excursion of R within 2 % of a tight reference (rk8pd, rtol 1e-10, in 2000 chunks).  Before the
 * step limit, rk2, rkck, rk1imp, rk2imp, msbdf and dopri5 stepped over the Gaussian (R_min = R0
 * exactly), and 12 of the 14 (all but bsimp and dop853) over the histotripsy pulse and the
 * table's. */
static void check_pulse_seen(const char *block, int compression, double expect) {
  pulse_result ref = pulse_run(block, "rk8pd", 1e-10, 1e-12, 2000);
  double want = compression ? ref.dip : ref.rise;
  int bad = 0;
  if (!(tu_rel(want, expect) < 1e-3)) { /* the reference itself */
    fail_msg("reference excursion %.6e, expected %.6e", want, expect);
  }
  for (size_t i = 0; i < sizeof METHODS / sizeof METHODS[0]; i++) {
    pulse_result r =
        pulse_run(block, METHODS[i], 1.3200328636653829e-07, 2.5999303879292373e-09, 0);
    if (!r.ran) {
      continue;
    }
    double got = compression ? r.dip : r.rise;
    if (!(tu_rel(got, want) < 0.02)) {
      print_error("%s: excursion %.6e, reference %.6e (%ld steps)\n", METHODS[i], got, want,
                  r.steps);
      bad++;
    }
  }
  assert_int_equal(bad, 0);
}

static void test_gaussian_pulse_not_stepped_over(void **state) {
  (void)state;
  check_pulse_seen("type = \"gaussian\"\namplitude = 24435.757032442623\n"
                   "delay = 4.3017017420064462e-07\nwidth = 1.2990684690439583e-08",
                   1, 2.1065e-4);
}

static void test_histotripsy_pulse_not_stepped_over(void **state) {
  (void)state;
  check_pulse_seen("type = \"histotripsy\"\namplitude = 24435.757032442623\n"
                   "delay = 4.3017017420064462e-07\nfrequency = 2e7\npower = 1",
                   0, 2.299e-4);
}

static void test_table_pulse_not_stepped_over(void **state) {
  (void)state;
  /* p0 with a 20 ns triangle of +24 kPa at 430 ns: 7 rows over 1 us */
  char path[] = "/tmp/hb_test_pulse_XXXXXX";
  int fd = mkstemp(path);
  assert_true(fd >= 0);
  FILE *fp = fdopen(fd, "w");
  assert_non_null(fp);
  fprintf(fp, "t,p\n0,112133.64940670997\n4.0e-7,112133.64940670997\n"
              "4.2e-7,112133.64940670997\n4.3e-7,136569.4\n4.4e-7,112133.64940670997\n"
              "4.6e-7,112133.64940670997\n1e-6,112133.64940670997\n");
  fclose(fp);
  char block[512];
  snprintf(block, sizeof block, "type = \"table\"\nfile = \"%s\"", path);
  check_pulse_seen(block, 1, 9.3174e-5);
  remove(path);
}

/* A 10 MHz drive over 9.5 cycles: every method finds the 9 minima and 9 maxima (bsimp found
 * 4 and 4 in 16 steps, each longer than a period). */
static void test_harmonic_not_stepped_over(void **state) {
  (void)state;
  const char *block = "type = \"harmonic\"\namplitude = 24435.757032442623\nfrequency = 1e7";
  pulse_result ref = pulse_run(block, "rk8pd", 1e-10, 1e-12, 2000);
  assert_int_equal(ref.n_min, 9);
  assert_int_equal(ref.n_max, 9);
  int bad = 0;
  for (size_t i = 0; i < sizeof METHODS / sizeof METHODS[0]; i++) {
    pulse_result r =
        pulse_run(block, METHODS[i], 1.3200328636653829e-07, 2.5999303879292373e-09, 0);
    if (r.ran && (r.n_min != ref.n_min || r.n_max != ref.n_max ||
                  !(tu_rel(r.rise, ref.rise) < 0.02) || !(tu_rel(r.dip, ref.dip) < 0.02))) {
      print_error("%s: %d minima, %d maxima, excursions %.6e %.6e; reference %d, %d, %.6e "
                  "%.6e (%ld steps)\n",
                  METHODS[i], r.n_min, r.n_max, r.dip, r.rise, ref.n_min, ref.n_max, ref.dip,
                  ref.rise, r.steps);
      bad++;
    }
  }
  assert_int_equal(bad, 0);
}

int main(void) {
  gsl_set_error_handler_off(); /* the library leaves GSL's handler to its host */
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_step),
      cmocka_unit_test(test_harmonic),
      cmocka_unit_test(test_gaussian),
      cmocka_unit_test(test_histotripsy),
      cmocka_unit_test(test_gaussian_pulse_not_stepped_over),
      cmocka_unit_test(test_histotripsy_pulse_not_stepped_over),
      cmocka_unit_test(test_table_pulse_not_stepped_over),
      cmocka_unit_test(test_harmonic_not_stepped_over),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
