/*
 * test_stress.c — thermal scenes drawn at random across the ranges a user reaches for
 * (docs/thermal.md, docs/robustness.md): R0 1 µm – 1 mm, R(0)/R0 0.3 – 8 (collapses to
 * T_max ~ 10^5 K and growth), viscosity 1e-4 – 1 Pa s, surface tension 0 – 0.1 N/m,
 * neo-Hookean or Newtonian, Rayleigh–Plesset or Keller–Miksis, constant, step or harmonic
 * forcing, the gas conductivity scaled by 1e-3 – 1e3, 3 – 48 bubble points, conduction in the
 * medium and mass transfer on or off, the gas amount held or not, every method the library
 * steps a thermal scene with, rtol 1e-10 – 1e-4, and a step budget.
 *
 * Each run must end with a status (ok, or a named failure: max_steps, step_size_underflow,
 * nonfinite, left_model_domain, stepper_failure, wall_boiling), within the step budget, with a
 * message where it is not ok; an ok run's summary must be finite (R_final, R_min, T_max > T_inf
 * or the bubble never compressed, gas_mass_drift); and where the gas amount is held, its drift
 * is rounding, whatever the method and tolerance: p follows from the amount (hb_solver.c,
 * held_expand / held_fix), so the amount at every recorded state is m(0) to a few ulps of its
 * sum over the nodes; below 1e-13 (when the methods stepped p it was their error, adding up
 * over the steps for the BDF methods: a ringing bubble at large Peclet number, 19 279
 * cvode_tight steps at rtol 2.1e-10, drifted by 5.2e-6; the plain scheme's drift on a coarse
 * grid is the grid's, 1e-2 to 2).  The draw is a
 * fixed sequence (seed below), so a failure is reproducible from the printed scene.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "hyperbubble.h"

#define NSCENES 60
#define MAX_STEPS 5000

typedef struct {
  uint64_t s;
} rng;

/* splitmix64 */
static uint64_t next(rng *r) {
  uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
static double uni(rng *r, double a, double b) {
  return a + (b - a) * (double)(next(r) >> 11) * 0x1.0p-53;
}
static double logu(rng *r, double a, double b) {
  return exp(uni(r, log(a), log(b)));
}
static int chance(rng *r, double p) {
  return uni(r, 0.0, 1.0) < p;
}

static const char *const METHODS[] = {"default", "cvode", "cvode_tight", "msbdf",  "rk4imp",
                                      "bsimp",   "rk8pd", "rodas4",      "rodas5p"};

/* Scene i as TOML; *held: the gas amount held; *rtol: the tolerance drawn */
static void draw(rng *r, char *t, size_t n, int *held, double *rtol) {
  const double R0 = logu(r, 1e-6, 1e-3), ratio = chance(r, 0.3) ? 1.0 : logu(r, 0.3, 8.0);
  const double mu = logu(r, 1e-4, 1.0), S = chance(r, 0.3) ? 0.0 : uni(r, 0.0, 0.1);
  const int nh = chance(r, 0.5), km = chance(r, 0.5), ft = (int)(next(r) % 3);
  const int N = 3 + (int)(next(r) % 46), medium = chance(r, 0.3), vapour = chance(r, 0.3);
  const int fd2 = chance(r, 0.1);
  *held = !fd2 && chance(r, 0.8);
  const double kscale = logu(r, 1e-3, 1e3);
  *rtol = logu(r, 1e-10, 1e-4);
  const char *method = METHODS[next(r) % (sizeof METHODS / sizeof METHODS[0])];
  const double tstar = R0 * sqrt(1000.0 / 101325.0) * fmax(ratio, 1.0);
  size_t k = (size_t)snprintf(t, n,
                              "schema = 1\n[medium]\nmodel = \"%s\"\ndensity = 1000.0\n"
                              "sound_speed = 1500.0\nviscosity = %.17g\nsurface_tension = %.17g\n",
                              nh ? "neo_hookean" : "newtonian", mu, S);
  if (nh) {
    k += (size_t)snprintf(t + k, n - k, "[medium.parameters]\nshear_modulus = %.17g\n",
                          logu(r, 1e2, 1e5));
  }
  k += (size_t)snprintf(t + k, n - k,
                        "[bubble]\nradius = %.17g\ninitial_radius = %.17g\n"
                        "polytropic_exponent = 1.4\n[forcing]\nambient_pressure = 101325.0\n",
                        R0, ratio * R0);
  double t_end = logu(r, 2.0, 30.0) * tstar;
  if (ft == 0) {
    k += (size_t)snprintf(t + k, n - k, "type = \"constant\"\n");
  } else if (ft == 1) {
    const double A = chance(r, 0.5) ? -uni(r, 0.0, 0.9) * 101325.0 : logu(r, 1e3, 1e7);
    k += (size_t)snprintf(t + k, n - k, "type = \"step\"\namplitude = %.17g\n", A);
  } else {
    const double f = logu(r, 1e4, 3e6);
    k += (size_t)snprintf(t + k, n - k,
                          "type = \"harmonic\"\namplitude = %.17g\nfrequency = %.17g\n",
                          logu(r, 1e3, 3e6), f);
    t_end = uni(r, 0.5, 3.0) / f;
  }
  k += (size_t)snprintf(t + k, n - k,
                        "[thermal]\ngas = \"heat_transfer\"\nbubble_points = %d\n"
                        "conductivity_a = %.17g\nconductivity_b = %.17g\n%s%s",
                        N, 5.28e-5 * kscale, 1.165e-2 * kscale, fd2 ? "grid = \"fd2\"\n" : "",
                        *held ? "" : (fd2 ? "" : "conserve_gas = false\n"));
  if (medium) {
    k += (size_t)snprintf(t + k, n - k, "medium_conduction = true\nmedium_points = %d\n",
                          4 + (int)(next(r) % 29));
  }
  if (vapour) {
    k += (size_t)snprintf(t + k, n - k,
                          "mass_transfer = true\nsaturation_a = 1.17e11\nsaturation_b = 5200.0\n");
  }
  k += (size_t)snprintf(t + k, n - k,
                        "[solve]\nequation = \"%s\"\nt_end = %.17g\nrtol = %.17g\natol = %.17g\n"
                        "max_steps = %d\n",
                        km ? "keller_miksis" : "rayleigh_plesset", t_end, *rtol, *rtol, MAX_STEPS);
  if (strcmp(method, "default") != 0) {
    snprintf(t + k, n - k, "method = \"%s\"\n", method);
  }
}

static void test_random_scenes(void **state) {
  (void)state;
  rng r = {20261218u};
  int counts[16] = {0}, held_ok = 0;
  double worst = 0.0; /* the largest drift with the gas held */
  for (int i = 0; i < NSCENES; i++) {
    char text[4096], err[1024], name[32];
    int held;
    double rtol;
    draw(&r, text, sizeof text, &held, &rtol);
    snprintf(name, sizeof name, "stress-%d", i);
    hb_scene *s = NULL;
    hb_solver *v = NULL;
    int rc = hb_scene_load_string(text, name, &s, err, sizeof err);
    char *cv = strstr(text, "method = \"cvode");
    if (rc != 0 && strstr(err, "needs SUNDIALS CVODE") != NULL && cv != NULL) {
      *cv = '\0'; /* a build without CVODE: the scene with the build's default method */
      rc = hb_scene_load_string(text, name, &s, err, sizeof err);
    }
    if (rc != 0) {
      fail_msg("scene %d refused: %s\n%s", i, err, text);
    }
    assert_int_equal(hb_solver_alloc(s, 0, &v, err, sizeof err), 0);
    const hb_status st = hb_solver_run(v);
    const hb_summary *u = hb_solver_summary(v);
    assert_true(st >= 0 && (int)st < 16);
    counts[st]++;
    if (u->steps > MAX_STEPS + 1) {
      fail_msg("scene %d: %ld steps past the budget\n%s", i, u->steps, text);
    }
    if (st != HB_STATUS_OK) {
      print_message("scene %d (N = %d): %s: %s\n", i, atoi(strstr(text, "bubble_points = ") + 16),
                    hb_status_name(st), u->message);
      if (getenv("HB_STRESS_SHOW") != NULL) {
        print_message("%s\n", text);
      }
      if (st == HB_STATUS_MAX_STEPS && strstr(text, "\"rk8pd\"") != NULL &&
          strstr(u->message, "the thermal field is stiff") == NULL) {
        fail_msg("scene %d: max_steps with rk8pd without the hint: %s", i, u->message);
      }
      if (st == HB_STATUS_NONFINITE && strstr(u->message, "non-finite") == NULL &&
          strstr(u->message, "left its domain") == NULL) {
        fail_msg("scene %d: nonfinite without a reason: %s", i, u->message);
      }
      if (u->message[0] == '\0') {
        fail_msg("scene %d: status %d without a message\n%s", i, (int)st, text);
      }
    } else {
      if (!isfinite(u->R_final) || !isfinite(u->R_min) || !isfinite(u->T_max) ||
          !isfinite(u->gas_mass_drift) || !(u->R_final > 0.0)) {
        fail_msg("scene %d: a non-finite summary\n%s", i, text);
      }
      if (held) {
        held_ok++;
        worst = fmax(worst, u->gas_mass_drift);
        if (!(u->gas_mass_drift < 1e-13)) {
          fail_msg("scene %d: gas drift %.3g at rtol %.3g with the gas held\n%s", i,
                   u->gas_mass_drift, rtol, text);
        }
      }
    }
    hb_solver_free(v);
    hb_scene_free(s);
  }
  print_message("%d scenes: ok %d, max_steps %d, step_size_underflow %d, nonfinite %d, "
                "left_model_domain %d, stepper_failure %d, wall_boiling %d; held and ok %d, "
                "worst drift %.3g\n",
                NSCENES, counts[HB_STATUS_OK], counts[HB_STATUS_MAX_STEPS],
                counts[HB_STATUS_STEP_SIZE_UNDERFLOW], counts[HB_STATUS_NONFINITE],
                counts[HB_STATUS_LEFT_MODEL_DOMAIN], counts[HB_STATUS_STEPPER_FAILURE],
                counts[HB_STATUS_WALL_BOILING], held_ok, worst);
  assert_true(counts[HB_STATUS_OK] > NSCENES / 2); /* the box is mostly solvable */
}

int main(void) {
  gsl_set_error_handler_off();
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_random_scenes)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
