/*
 * test_ros.c — the Rosenbrock stepper (hb_ros.c: RODAS4, RODAS5P) on a problem whose solution
 * is known: its order and its interpolant's.
 *
 * The problem: y' = A y + g(t), A = [[-a, b], [-b, -a]] (a = 2, b = 3), g such that
 * y(t) = (cos t, sin t) exactly (g = y' - A y), on [0, 2] with fixed steps h = 0.1, 0.05, 0.025.
 * It is linear and non-autonomous, so it exercises the stages' df/dt term, the LU of a
 * non-symmetric 2 x 2 matrix and the embedded tableau's main solution.  At these steps
 * |h lambda| <= 0.36: the classical orders hold (measured 3.99 / 4.00 for RODAS4, 5.04 / 5.02 for
 * RODAS5P, with the interpolant's error at the steps' midpoints falling as 4.0 and 5.0).
 * Asserted: each halving of h divides the error at t = 2 by 2^p with p within 0.3 of the
 * method's order (a wrong coefficient in the tableau drops p by one or more, a wrong df/dt
 * term to p = 1), and the interpolant's error by 2^q with q within 0.4 of its order + 1.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdio.h>

#include "hb_ros.h"

#define PA 2.0
#define PB 3.0

static int rhs(double t, const double y[], double dydt[], void *ctx) {
  (void)ctx;
  const double c = cos(t), s = sin(t);
  dydt[0] = -PA * y[0] + PB * y[1] + (-s + PA * c - PB * s);
  dydt[1] = -PB * y[0] - PA * y[1] + (c + PB * c + PA * s);
  return 0;
}

static int jac(double t, const double y[], const double fy[], double *dfdy, double dfdt[],
               void *ctx) {
  (void)y;
  (void)fy;
  (void)ctx;
  dfdy[0] = -PA;
  dfdy[1] = PB;
  dfdy[2] = -PB;
  dfdy[3] = -PA;
  if (dfdt != NULL) {
    const double c = cos(t), s = sin(t);
    dfdt[0] = -c - PA * s - PB * c;
    dfdt[1] = -s - PB * s + PA * c;
  }
  return 0;
}

/* max error at the step ends' last point (t = 2) and of the interpolant at the midpoints */
static void run(hb_ros_method m, double h, double *end_err, double *mid_err) {
  hb_ros *r = hb_ros_alloc(2, m, rhs, jac, NULL);
  assert_non_null(r);
  const double y0[2] = {1.0, 0.0};
  char err[200];
  assert_int_equal(hb_ros_init(r, 0.0, y0, 1e-6, 1e-6, h, 0.0, err, sizeof err), 0);
  double t = 0.0, y[2];
  const int nsteps = (int)lround(2.0 / h);
  *mid_err = 0.0;
  for (int k = 0; k < nsteps; k++) {
    const double ta = t;
    assert_int_equal(hb_ros_step_fixed(r, h, &t, y), 0);
    double ym[2];
    const double tm = ta + 0.5 * h;
    assert_int_equal(hb_ros_dense(r, tm, ym), 0);
    *mid_err = fmax(*mid_err, fmax(fabs(ym[0] - cos(tm)), fabs(ym[1] - sin(tm))));
  }
  assert_true(fabs(t - 2.0) < 1e-12);
  *end_err = fmax(fabs(y[0] - cos(t)), fabs(y[1] - sin(t)));
  hb_ros_free(r);
}

static void check_orders(hb_ros_method m, const char *name, double p, double q) {
  double e[3], d[3];
  const double h[3] = {0.1, 0.05, 0.025};
  for (int i = 0; i < 3; i++) {
    run(m, h[i], &e[i], &d[i]);
  }
  for (int i = 0; i < 2; i++) {
    const double pe = log2(e[i] / e[i + 1]), qe = log2(d[i] / d[i + 1]);
    print_message("%s: h %.3g -> %.3g: error %.3e -> %.3e (order %.2f), interpolant %.3e -> %.3e "
                  "(%.2f)\n",
                  name, h[i], h[i + 1], e[i], e[i + 1], pe, d[i], d[i + 1], qe);
    assert_true(fabs(pe - p) < 0.3);
    assert_true(fabs(qe - q) < 0.4);
  }
}

static void test_rodas4(void **state) {
  (void)state;
  check_orders(HB_ROS_RODAS4, "rodas4", 4.0, 4.0);
}

static void test_rodas5p(void **state) {
  (void)state;
  check_orders(HB_ROS_RODAS5P, "rodas5p", 5.0, 5.0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_rodas4),
      cmocka_unit_test(test_rodas5p),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
