/*
 * test_forcing.c — p_inf(t) of each forcing type against its formula (issue 3's
 * table), and the analytic dp_inf/dt against a central difference.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <gsl/gsl_math.h>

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

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_step),
      cmocka_unit_test(test_harmonic),
      cmocka_unit_test(test_gaussian),
      cmocka_unit_test(test_histotripsy),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
