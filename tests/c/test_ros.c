/* test_ros.c — the Rosenbrock stepper (src/rk/hb_ros_inline.h, Shampine & Reichelt's ode23s
 * triple): observed orders of the propagated solution (2) and of the continuous extension
 * (local error h^3), and the property it exists for: stiff problems in a number of steps set
 * by the solution, not by the stiffness (Prothero-Robinson, van der Pol mu = 1000). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "hb_rk.h"

/* y' = -y + sin t, y(0) = 0 (non-autonomous: exercises the df/dt term):
 * y = (sin t - cos t + e^-t) / 2;  and the oscillator y0' = y1, y1' = -y0. */
static inline int f_lin(double t, const double *y, double *dy, void *p) {
  (void)p;
  dy[0] = -y[0] + sin(t);
  dy[1] = -y[1] + sin(t);
  return 0;
}
static void x_lin(double t, double *y) {
  y[0] = y[1] = 0.5 * (sin(t) - cos(t) + exp(-t));
}
static inline int f_osc(double t, const double *y, double *dy, void *p) {
  (void)t;
  (void)p;
  dy[0] = y[1];
  dy[1] = -y[0];
  return 0;
}
static void x_osc(double t, double *y) {
  y[0] = cos(t);
  y[1] = -sin(t);
}
/* Prothero-Robinson, lambda = -1e6: y' = lambda (y - sin t) + cos t, y = sin t */
static inline int f_pr(double t, const double *y, double *dy, void *p) {
  (void)p;
  dy[0] = -1e6 * (y[0] - sin(t)) + cos(t);
  dy[1] = -1e6 * (y[1] - sin(2.0 * t)) + 2.0 * cos(2.0 * t);
  return 0;
}
static inline int f_vdp(double t, const double *y, double *dy, void *p) {
  (void)t;
  (void)p;
  const double mu = 1000.0;
  dy[0] = y[1];
  dy[1] = mu * (1.0 - y[0] * y[0]) * y[1] - y[0];
  return 0;
}

#define HB_RK_PREFIX lin_
#define HB_RK_DIM 2
#define HB_RK_RHS(t, y, dy, p) f_lin(t, y, dy, p)
#include "hb_ros_inline.h"
#define HB_RK_PREFIX osc_
#define HB_RK_DIM 2
#define HB_RK_RHS(t, y, dy, p) f_osc(t, y, dy, p)
#include "hb_ros_inline.h"
#define HB_RK_PREFIX pr_
#define HB_RK_DIM 2
#define HB_RK_RHS(t, y, dy, p) f_pr(t, y, dy, p)
#include "hb_ros_inline.h"
#define HB_RK_PREFIX vdp_
#define HB_RK_DIM 2
#define HB_RK_RHS(t, y, dy, p) f_vdp(t, y, dy, p)
#include "hb_ros_inline.h"

/* Fixed steps of size h on [0, 1] (tolerances so loose that every step is accepted, h_max = h);
 * global error at t = 1.  A macro: one body for every instantiation. */
#define FIXED_ERR(PFX, EXACT, h, out)                                                              \
  do {                                                                                             \
    PFX##state s;                                                                                  \
    double y0[2], ye[2];                                                                           \
    EXACT(0.0, y0);                                                                                \
    hb_rk_control ctl = {1e30, 1e30, (h), 0.0, (h), 0};                                            \
    assert_int_equal(PFX##init(&s, NULL, 0.0, y0, &ctl), HB_RK_OK);                                \
    while (s.t < 1.0)                                                                              \
      assert_int_equal(PFX##step(&s, 1.0), HB_RK_OK);                                              \
    EXACT(1.0, ye);                                                                                \
    (out) = fmax(fabs(PFX##y(&s)[0] - ye[0]), fabs(PFX##y(&s)[1] - ye[1]));                        \
  } while (0)

static void test_order(void **state) {
  (void)state;
  double e[2][6];
  for (int k = 0; k < 6; ++k) {
    const double h = 0.1 / (1 << k);
    FIXED_ERR(lin_, x_lin, h, e[0][k]);
    FIXED_ERR(osc_, x_osc, h, e[1][k]);
  }
  const char *names[2] = {"y'=-y+sin t", "oscillator"};
  for (int p = 0; p < 2; ++p) {
    const double q = log2(e[p][4] / e[p][5]);
    print_message("ros23  main  %-12s observed order %.2f (theory 2, finest error %.1e)\n",
                  names[p], q, e[p][5]);
    assert_true(q > 1.8 && q < 2.3);
  }
}

/* One step of size h from exact data; interior error of the continuous extension is a local
 * error O(h^3). */
static double dense_err(double h) {
  osc_state s;
  double y0[2], y[2], ye[2];
  x_osc(0.3, y0);
  hb_rk_control ctl = {1e30, 1e30, h, 0.0, h, 0};
  assert_int_equal(osc_init(&s, NULL, 0.3, y0, &ctl), HB_RK_OK);
  assert_int_equal(osc_step(&s, 10.0), HB_RK_OK);
  double e = 0.0;
  for (int k = 1; k < 10; ++k) {
    const double t = 0.3 + h * k / 10.0;
    assert_int_equal(osc_dense(&s, t, y), HB_RK_OK);
    x_osc(t, ye);
    e = fmax(e, fmax(fabs(y[0] - ye[0]), fabs(y[1] - ye[1])));
  }
  assert_int_equal(osc_dense(&s, s.t, y), HB_RK_OK);
  assert_memory_equal(y, osc_y(&s), sizeof y);
  assert_int_equal(osc_dense(&s, 0.3, y), HB_RK_OK);
  assert_memory_equal(y, y0, sizeof y);
  assert_int_equal(osc_dense(&s, 0.3 + 1.5 * h, y), HB_RK_E_INVALID);
  return e;
}

static void test_dense_order(void **state) {
  (void)state;
  const double e1 = dense_err(0.02), e2 = dense_err(0.01);
  const double q = log2(e1 / e2);
  print_message("ros23  dense oscillator   observed local order %.2f (theory 2+1, error %.1e)\n", q,
                e2);
  assert_true(q > 2.7 && q < 3.4);
}

/* Stiff (lambda = -1e6) on [0, 10]: an explicit pair needs ~|lambda| 10 / 3 = 3e6 steps; the
 * L-stable method's step count is set by sin t alone. */
static void test_prothero_robinson(void **state) {
  (void)state;
  pr_state s;
  const double y0[2] = {0.0, 0.0};
  hb_rk_control ctl = {1e-6, 1e-9, 0.0, 0.0, 0.0, 100000};
  assert_int_equal(pr_init(&s, NULL, 0.0, y0, &ctl), HB_RK_OK);
  double emax = 0.0;
  while (s.t < 10.0) {
    assert_int_equal(pr_step(&s, 10.0), HB_RK_OK);
    emax = fmax(emax, fmax(fabs(pr_y(&s)[0] - sin(s.t)), fabs(pr_y(&s)[1] - sin(2.0 * s.t))));
  }
  print_message("ros23  Prothero-Robinson lambda=-1e6: %ld steps, %ld rejected, %ld RHS, max "
                "error %.1e\n",
                s.nsteps, s.nrejected, s.nrhs, emax);
  assert_true(s.nsteps < 20000); /* measured: 13171 (order 2 at rtol 1e-6) */
  assert_true(emax < 1e-5);
}

/* Van der Pol mu = 1000 over one relaxation period (~(3 - 2 ln 2) mu = 1614): the explicit
 * pairs of test_rk.c stop at max_steps = 20000 before t = 45. */
static void test_van_der_pol_stiff(void **state) {
  (void)state;
  vdp_state s;
  const double y0[2] = {2.0, 0.0};
  hb_rk_control ctl = {1e-6, 1e-6, 0.0, 0.0, 0.0, 20000};
  assert_int_equal(vdp_init(&s, NULL, 0.0, y0, &ctl), HB_RK_OK);
  int rc = HB_RK_OK;
  while (s.t < 2000.0 && rc == HB_RK_OK)
    rc = vdp_step(&s, 2000.0);
  print_message("ros23  van der Pol mu=1000 to t = 2000: %ld steps, %ld rejected, y0 = %.6f\n",
                s.nsteps, s.nrejected, vdp_y(&s)[0]);
  assert_int_equal(rc, HB_RK_OK);
  assert_true(s.nsteps < 20000);
  assert_true(fabs(vdp_y(&s)[0]) > 0.5 && fabs(vdp_y(&s)[0]) < 2.1);
}

/* Adaptive: the error follows the tolerance (oscillator, 10 periods) like tol^(p/(p+1)) =
 * tol^(2/3), i.e. ~21.5x per factor 100 (measured: 22x, 21x). */
static void test_adaptive(void **state) {
  (void)state;
  double prev = HUGE_VAL;
  for (int k = 0; k < 3; ++k) {
    const double tol = pow(10.0, -4.0 - 2.0 * k);
    osc_state s;
    double y0[2], ye[2];
    x_osc(0.0, y0);
    hb_rk_control ctl = {tol, tol, 0.0, 0.0, 0.0, 1000000};
    assert_int_equal(osc_init(&s, NULL, 0.0, y0, &ctl), HB_RK_OK);
    const double T = 20.0 * 3.14159265358979323846;
    while (s.t < T)
      assert_int_equal(osc_step(&s, T), HB_RK_OK);
    x_osc(T, ye);
    const double e = fmax(fabs(osc_y(&s)[0] - ye[0]), fabs(osc_y(&s)[1] - ye[1]));
    print_message("ros23  adaptive oscillator tol %.0e: error %.1e, %ld steps, %ld RHS\n", tol, e,
                  s.nsteps, s.nrhs);
    assert_true(e < 1e5 * tol && (k == 0 || (prev / e > 10.0 && prev / e < 50.0)));
    assert_int_equal(s.nrhs, 1 + 5 * (s.nsteps + s.nrejected) - 3 * s.nrejected);
    prev = e;
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_order),
      cmocka_unit_test(test_dense_order),
      cmocka_unit_test(test_prothero_robinson),
      cmocka_unit_test(test_van_der_pol_stiff),
      cmocka_unit_test(test_adaptive),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
