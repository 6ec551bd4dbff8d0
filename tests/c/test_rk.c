/* test_rk.c — the embedded Runge–Kutta steppers of src/rk/ against mathematics.
 *
 * Every number asserted here is fixed by theory: order conditions of each tableau (in double,
 * on the emitted coefficients; tableaux.py checks them exactly), observed orders of convergence
 * of the propagated, embedded and dense solutions on problems with exact solutions, tolerance
 * proportionality, and the failure modes (recoverable RHS failure, NaN, max_steps, h_min, a
 * stiff problem that must stop rather than hang).
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "hb_rk.h"
#include "hb_rk_method.h"

static const char *const method_names[] = {"dopri5", "tsit5", "vern65", "dop853"};
#define NMETHODS 4

/* ------------------------------------------------------------------------------ problems */
typedef struct {
  const char *name;
  size_t dim;
  double t0, t1;
  hb_rk_rhs f;
  void (*exact)(double t, double *y);
  double floor; /* errors below this are round-off dominated for fixed-step runs */
} problem;

/* y' = -y + sin t, y(0) = 1: y = 1.5 e^-t + (sin t - cos t)/2 */
static int f_lin(double t, const double *y, double *dy, void *p) {
  (void)p;
  dy[0] = -y[0] + sin(t);
  return 0;
}
static void x_lin(double t, double *y) {
  y[0] = 1.5 * exp(-t) + 0.5 * (sin(t) - cos(t));
}

/* harmonic oscillator q' = p, p' = -q, (q, p)(0) = (1, 0): (cos t, -sin t) */
static int f_osc(double t, const double *y, double *dy, void *p) {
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

/* y' = y^2, y(0) = 1: y = 1/(1 - t).  Used on [0, 0.5]: on [0, 0.9] the error expansion in
 * h/(1 - t) is not asymptotic before round-off (dopri5's error changes sign between N = 128 and
 * 256, confirmed in 40-digit arithmetic), so no order can be read off there. */
static int f_sq(double t, const double *y, double *dy, void *p) {
  (void)t;
  (void)p;
  dy[0] = y[0] * y[0];
  return 0;
}
static void x_sq(double t, double *y) {
  y[0] = 1.0 / (1.0 - t);
}

/* logistic y' = y (1 - y), y(0) = 0.1: y = 1 / (1 + 9 e^-t) */
static int f_logi(double t, const double *y, double *dy, void *p) {
  (void)t;
  (void)p;
  dy[0] = y[0] * (1.0 - y[0]);
  return 0;
}
static void x_logi(double t, double *y) {
  y[0] = 1.0 / (1.0 + 9.0 * exp(-t));
}

/* Kepler, eccentricity 0.3, period 2 pi; exact by Newton on Kepler's equation. */
static const double kep_e = 0.3;
static int f_kep(double t, const double *y, double *dy, void *p) {
  (void)t;
  (void)p;
  const double r2 = y[0] * y[0] + y[1] * y[1];
  const double r3 = r2 * sqrt(r2);
  dy[0] = y[2];
  dy[1] = y[3];
  dy[2] = -y[0] / r3;
  dy[3] = -y[1] / r3;
  return 0;
}
static void x_kep(double t, double *y) {
  const double e = kep_e;
  double E = t;
  for (int i = 0; i < 50; ++i)
    E -= (E - e * sin(E) - t) / (1.0 - e * cos(E));
  const double b = sqrt(1.0 - e * e), den = 1.0 - e * cos(E);
  y[0] = cos(E) - e;
  y[1] = b * sin(E);
  y[2] = -sin(E) / den;
  y[3] = b * cos(E) / den;
}

static const problem problems[] = {
    {"y'=-y+sin t", 1, 0.0, 4.0, f_lin, x_lin, 1e-14},
    {"oscillator", 2, 0.0, 6.0, f_osc, x_osc, 1e-14},
    {"logistic", 1, 0.0, 8.0, f_logi, x_logi, 1e-14},
    {"kepler e=0.3", 4, 0.0, 6.283185307179586, f_kep, x_kep, 1e-14},
};
#define NPROBLEMS 4

static double max_err(const problem *pb, double t, const double *y) {
  double ex[8], e = 0.0;
  pb->exact(t, ex);
  for (size_t i = 0; i < pb->dim; ++i)
    e = fmax(e, fabs(y[i] - ex[i]));
  return e;
}

/* --------------------------------------------------------------------- order conditions */
/* Plane trees built by the Butcher product t = u o v (v grafted as last child of u's root):
 * every rooted tree appears at least once, which is all a check needs. */
#define MAXT 2100 /* Catalan numbers summed to order 9 */
typedef struct {
  int order;
  double gamma;
  double phi[HB_RK_MAX_STAGES];
} tree;

static int build_trees(const hb_rk_method *m, int pmax, tree *T) {
  const int s = m->stages_dense;
  int nt = 0;
  int start[10], end[10];
  T[nt].order = 1;
  T[nt].gamma = 1.0;
  for (int i = 0; i < s; ++i)
    T[nt].phi[i] = 1.0;
  nt++;
  start[1] = 0;
  end[1] = 1;
  for (int n = 2; n <= pmax; ++n) {
    start[n] = nt;
    for (int k = 1; k < n; ++k)
      for (int u = start[k]; u < end[k]; ++u)
        for (int v = start[n - k]; v < end[n - k]; ++v) {
          assert_true(nt < MAXT);
          tree *t = &T[nt++];
          t->order = n;
          t->gamma = T[u].gamma * T[v].gamma * n / k;
          for (int i = 0; i < s; ++i) {
            double av = 0.0;
            for (int j = 0; j < i; ++j)
              av += m->a[i * s + j] * T[v].phi[j];
            t->phi[i] = T[u].phi[i] * av;
          }
        }
    end[n] = nt;
  }
  return nt;
}

/* max over trees of |sum w_i Phi_i - 1/gamma| / (eps-scaled size of the terms) */
static double worst_condition(const tree *T, int nt, int p, const double *w, int nw) {
  double worst = 0.0;
  for (int k = 0; k < nt; ++k) {
    if (T[k].order > p)
      continue;
    double sum = 0.0, mag = 0.0;
    for (int i = 0; i < nw; ++i) {
      sum += w[i] * T[k].phi[i];
      mag += fabs(w[i] * T[k].phi[i]);
    }
    const double r = fabs(sum - 1.0 / T[k].gamma) / (mag + 1.0 / T[k].gamma);
    worst = fmax(worst, r);
  }
  return worst;
}

static void test_order_conditions(void **state) {
  (void)state;
  static tree T[MAXT];
  for (int mi = 0; mi < NMETHODS; ++mi) {
    const hb_rk_method *m = hb_rk_method_find(method_names[mi]);
    assert_non_null(m);
    assert_string_equal(hb_rk_method_name(m), method_names[mi]);
    const int s = m->stages, sd = m->stages_dense;
    /* row sums c_i = sum_j a_ij, FSAL row = b, b_s = 0 */
    for (int i = 0; i < sd; ++i) {
      double sum = 0.0, mag = 0.0;
      for (int j = 0; j < i; ++j) {
        sum += m->a[i * sd + j];
        mag += fabs(m->a[i * sd + j]);
      }
      assert_true(fabs(sum - m->c[i]) <= 1e-15 * (1.0 + mag));
      for (int j = i; j < sd; ++j)
        assert_true(m->a[i * sd + j] == 0.0);
    }
    assert_true(m->c[s - 1] == 1.0 && m->b[s - 1] == 0.0);
    for (int j = 0; j < s - 1; ++j)
      assert_true(m->a[(s - 1) * sd + j] == m->b[j]);
    for (int j = 0; j < s; ++j)
      assert_true(fabs(m->e[j] - (m->b[j] - m->bhat[j])) <= 1e-15 * (1.0 + fabs(m->b[j])));
    const int nt = build_trees(m, m->order + 1, T);
    double wb = worst_condition(T, nt, m->order, m->b, s);
    double wh = worst_condition(T, nt, m->order_emb, m->bhat, s);
    print_message("%-7s %d trees: b order %d worst %.1e, bhat order %d worst %.1e\n", m->name, nt,
                  m->order, wb, m->order_emb, wh);
    assert_true(wb <= 1e-12); /* double coefficients, |a_ij| up to ~200; exact: tableaux.py */
    assert_true(wh <= 1e-12);
    /* and not higher: some condition of order p+1 fails */
    double hi = 0.0;
    for (int k = 0; k < nt; ++k)
      if (T[k].order == m->order + 1) {
        double sum = 0.0;
        for (int i = 0; i < s; ++i)
          sum += m->b[i] * T[k].phi[i];
        hi = fmax(hi, fabs(sum - 1.0 / T[k].gamma));
      }
    assert_true(hi > 1e-8);
    /* dense output: sum_i b_i(theta) Phi_i(t) = theta^|t| / gamma(t) for |t| <= order_dense */
    const double thetas[] = {0.2, 0.5, 0.77, 1.0};
    for (int q = 0; q < 4; ++q) {
      const double th = thetas[q];
      double bt[HB_RK_MAX_STAGES];
      for (int i = 0; i < sd; ++i) {
        double p = 0.0;
        for (int k = m->dense_degree - 1; k >= 0; --k)
          p = p * th + m->dense[i * m->dense_degree + k];
        bt[i] = p * th;
      }
      double worst = 0.0;
      for (int k = 0; k < nt; ++k) {
        if (T[k].order > m->order_dense)
          continue;
        double sum = 0.0, mag = 0.0;
        for (int i = 0; i < sd; ++i) {
          sum += bt[i] * T[k].phi[i];
          mag += fabs(bt[i] * T[k].phi[i]);
        }
        const double ex = pow(th, T[k].order) / T[k].gamma;
        worst = fmax(worst, fabs(sum - ex) / (mag + ex));
      }
      assert_true(worst <= 1e-12);
      if (th == 1.0)
        for (int i = 0; i < s; ++i)
          assert_true(fabs(bt[i] - m->b[i]) <= 1e-10 * (1.0 + fabs(m->b[i])));
    }
  }
}

/* ------------------------------------------------------- fixed-step convergence helpers */
/* Fixed steps through the library: tolerances so loose that every step is accepted, and
 * h_init = h_max = h, so the production code path is what is measured. */
static double lib_fixed(const hb_rk_method *m, const problem *pb, int N) {
  const double h = (pb->t1 - pb->t0) / N;
  hb_rk *r = hb_rk_alloc(m, pb->dim);
  assert_non_null(r);
  double y0[8];
  pb->exact(pb->t0, y0);
  hb_rk_control ctl = {1e30, 1e30, h, 0.0, h, 0};
  assert_int_equal(hb_rk_init(r, pb->f, NULL, pb->t0, y0, &ctl), HB_RK_OK);
  int k = 0;
  double e = 0.0; /* max over the step points: no accidental zero of the error at t1 */
  while (hb_rk_t(r) < pb->t1) {
    assert_int_equal(hb_rk_step(r, pb->t1), HB_RK_OK);
    k++;
    e = fmax(e, max_err(pb, hb_rk_t(r), hb_rk_y(r)));
  }
  assert_int_equal(k, N);
  assert_int_equal(hb_rk_nrejected(r), 0);
  hb_rk_free(r);
  return e;
}

/* Independent fixed-step RK with arbitrary weights w (b or bhat, both summing to 1) straight
 * from the tableau, in long double.  Like the library it forms stage sums as c_i k_1 +
 * sum_j a_ij (k_j - k_1): with the plain sum_j a_ij k_j the double-rounded coefficients of
 * vern65 violate the row sums by up to 3e-14, which on Kepler (N = 64) shifts the error by 0.3%
 * (checked against 40-digit arithmetic: 5.77986e-8; library 5.77980e-8; plain 5.7610e-8). */
static double raw_fixed(const hb_rk_method *m, const double *w, const problem *pb, int N) {
  const long double h = (long double)(pb->t1 - pb->t0) / N;
  const int s = m->stages, sd = m->stages_dense;
  const size_t n = pb->dim;
  long double y[8], k[HB_RK_MAX_STAGES][8];
  double yd[8], tmp[8], kd[8], e = 0.0;
  pb->exact(pb->t0, yd);
  for (size_t d = 0; d < n; ++d)
    y[d] = yd[d];
  for (int step = 0; step < N; ++step) {
    const long double t = pb->t0 + step * h;
    for (int i = 0; i < s; ++i) {
      for (size_t d = 0; d < n; ++d) {
        long double acc = i > 0 ? (long double)m->c[i] * k[0][d] : 0.0L;
        for (int j = 1; j < i; ++j)
          acc += m->a[i * sd + j] * (k[j][d] - k[0][d]);
        tmp[d] = (double)(y[d] + h * acc);
      }
      pb->f((double)(t + m->c[i] * h), tmp, kd, NULL);
      for (size_t d = 0; d < n; ++d)
        k[i][d] = kd[d];
    }
    for (size_t d = 0; d < n; ++d) {
      long double acc = k[0][d];
      for (int j = 1; j < s; ++j)
        acc += w[j] * (k[j][d] - k[0][d]);
      y[d] += h * acc;
      yd[d] = (double)y[d];
    }
    e = fmax(e, max_err(pb, step + 1 == N ? pb->t1 : (double)(pb->t0 + (step + 1) * h), yd));
  }
  return e;
}

/* Observed order log2(E(N)/E(2N)) over N = 2, 4, ..., 2^14: the finest pair still in the
 * asymptotic range (E(N) <= 1e-3) before the error first drops below the problem's round-off
 * floor. */
typedef double (*errfn)(const hb_rk_method *, const double *, const problem *, int);

static double err_lib(const hb_rk_method *m, const double *w, const problem *pb, int N) {
  (void)w;
  return lib_fixed(m, pb, N);
}

static double observed_order(const hb_rk_method *m, const double *w, const problem *pb, errfn fn,
                             double floor, double *e_out) {
  double E[16];
  int n = 0;
  for (int N = 8; n < 14; N *= 2)
    E[n++] = fn(m, w, pb, N);
  double p = NAN;
  *e_out = NAN;
  if (getenv("HB_RK_TEST_VERBOSE")) {
    for (int k = 0; k < n; ++k)
      print_message(" %d:%.2e", 8 << k, E[k]);
    print_message("\n");
  }
  for (int k = 0; k + 1 < n; ++k) {
    if (E[k] > 1e-3)
      continue;
    if (E[k + 1] < floor + 3.0 * (8 << (k + 1)) * 2.220446049250313e-16) /* + N eps growth */
      break;
    p = log2(E[k] / E[k + 1]);
    *e_out = E[k + 1];
  }
  return p;
}

static void check_orders(const char *what, int which) {
  int bad = 0;
  for (int mi = 0; mi < NMETHODS; ++mi) {
    const hb_rk_method *m = hb_rk_method_find(method_names[mi]);
    for (int pi = 0; pi < NPROBLEMS; ++pi) {
      const problem *pb = &problems[pi];
      double e, p;
      int expect;
      if (which == 0) {
        expect = m->order;
        p = observed_order(m, NULL, pb, err_lib, pb->floor, &e);
      } else if (which == 2) {
        expect = m->order;
        p = observed_order(m, m->b, pb, raw_fixed, 3e-14, &e); /* long double */
      } else {
        expect = m->order_emb;
        p = observed_order(m, m->bhat, pb, raw_fixed, 3e-14, &e); /* long double */
      }
      print_message("%-7s %-9s %-13s observed order %.2f (theory %d, finest error %.1e)\n", m->name,
                    what, pb->name, p, expect, e);
      /* vern65's order-7 error coefficients are all <= 1.0e-6 (tableaux.py prints the largest),
       * so its h^6 regime lies below ~1e-13, where round-off amplified by sum|b_j| ~ 150
       * dominates in double: above round-off it converges like order 6.7-7.2.  Accept up to
       * p + 1.3 for it; the lower bound, which is what a wrong coefficient would break, stays.
       * dop853 (largest order-9 coefficient 2.7e-5) is pre-asymptotic on the logistic problem
       * down to round-off (8.4): +0.5 for it. */
      const double up = which == 1                       ? 0.3
                        : strcmp(m->name, "vern65") == 0 ? 1.3
                        : strcmp(m->name, "dop853") == 0 ? 0.5
                                                         : 0.3;
      bad += !(p >= expect - 0.3 && p <= expect + up);
    }
  }
  assert_int_equal(bad, 0);
}

static void test_convergence_main(void **state) {
  (void)state;
  check_orders("main", 0);
}

static void test_convergence_main_long_double(void **state) {
  (void)state;
  check_orders("main(ld)", 2);
}

static void test_convergence_embedded(void **state) {
  (void)state;
  check_orders("embedded", 1);
}

/* The library's fixed-step solution equals the independent implementation (same tableau). */
static void test_library_matches_raw(void **state) {
  (void)state;
  for (int mi = 0; mi < NMETHODS; ++mi) {
    const hb_rk_method *m = hb_rk_method_find(method_names[mi]);
    const double a = lib_fixed(m, &problems[3], 64), b = raw_fixed(m, m->b, &problems[3], 64);
    print_message("%-7s kepler N=64: library %.6e, independent %.6e\n", m->name, a, b);
    assert_true(fabs(a - b) <= 1e-12 + 1e-7 * a);
  }
}

/* -------------------------------------------------------------------------- dense output */
/* One step of size h from exact data on Kepler; the interpolant's error at interior points is
 * a local error O(h^(q+1)), q = order_dense. */
static double dense_err(const hb_rk_method *m, const problem *pb, double h) {
  hb_rk *r = hb_rk_alloc(m, pb->dim);
  double y0[8], y[8];
  const double t0 = 0.3;
  pb->exact(t0, y0);
  hb_rk_control ctl = {1e30, 1e30, h, 0.0, h, 0};
  assert_int_equal(hb_rk_init(r, pb->f, NULL, t0, y0, &ctl), HB_RK_OK);
  assert_int_equal(hb_rk_step(r, t0 + 10.0), HB_RK_OK);
  assert_true(hb_rk_t(r) == t0 + h);
  double e = 0.0;
  for (int k = 1; k < 10; ++k) {
    const double t = t0 + h * k / 10.0;
    assert_int_equal(hb_rk_dense(r, t, y), HB_RK_OK);
    e = fmax(e, max_err(pb, t, y));
  }
  /* exact at both ends of the step */
  assert_int_equal(hb_rk_dense(r, hb_rk_t(r), y), HB_RK_OK);
  assert_memory_equal(y, hb_rk_y(r), pb->dim * sizeof(double));
  assert_int_equal(hb_rk_dense(r, t0, y), HB_RK_OK);
  assert_memory_equal(y, y0, pb->dim * sizeof(double));
  assert_int_equal(hb_rk_dense(r, t0 + 1.5 * h, y), HB_RK_E_INVALID);
  hb_rk_free(r);
  return e;
}

static void test_dense_order(void **state) {
  (void)state;
  static const problem sq = {"y'=y^2", 1, 0.0, 0.9, f_sq, x_sq, 1e-12};
  const problem *pbs[] = {&problems[3], &sq};
  int bad = 0;
  for (int mi = 0; mi < NMETHODS; ++mi) {
    const hb_rk_method *m = hb_rk_method_find(method_names[mi]);
    for (int pi = 0; pi < 2; ++pi) {
      const problem *pb = pbs[pi];
      const int expect = m->order_dense + 1;
      /* h = 0.4 / 2^k; finest pair with e(h) <= 1e-4 and e(h/2) >= 1e-14 (one step: no
       * accumulated round-off) */
      double E[12], p = NAN, efin = NAN;
      for (int k = 0; k < 12; ++k)
        E[k] = dense_err(m, pb, 0.4 / (1 << k));
      for (int k = 0; k + 1 < 12; ++k)
        if (E[k] <= 1e-4 && E[k + 1] >= 1e-14) {
          p = log2(E[k] / E[k + 1]);
          efin = E[k + 1];
        }
      if (getenv("HB_RK_TEST_VERBOSE")) {
        for (int k = 0; k < 12; ++k)
          print_message(" %.2e", E[k]);
        print_message("\n");
      }
      print_message("%-7s dense  %-13s observed local order %.2f (theory %d+1, error %.1e)\n",
                    m->name, pb->name, p, m->order_dense, efin);
      /* the interpolants of vern65 and dop853 are pre-asymptotic down to ~1e-14 (observed
       * 6.9-7.9 and 8.0-8.4; vern65 on Kepler: 8.2, 7.7, 7.9, 7.8 for the pairs from h = 0.4
       * to 0.025, errors 6e-5 .. 2e-14, i.e. its h^7 coefficient is small there; the last
       * pair read 7.3 when its 2.7e-14 still carried ~1e-14 of round-off): accept up to +1
       * above q+1, never below q+1-0.3 */
      bad += !(p >= expect - 0.3 && p <= expect + 1.0);
    }
  }
  assert_int_equal(bad, 0);
}

/* ------------------------------------------------------------------------ adaptive mode */
static double adaptive_err(const hb_rk_method *m, const problem *pb, double tol, long *nrhs) {
  hb_rk *r = hb_rk_alloc(m, pb->dim);
  double y0[8];
  pb->exact(pb->t0, y0);
  hb_rk_control ctl = {tol, tol, 0.0, 0.0, 0.0, 1000000};
  assert_int_equal(hb_rk_init(r, pb->f, NULL, pb->t0, y0, &ctl), HB_RK_OK);
  double e = 0.0;
  const double t1 = pb->t1;
  while (hb_rk_t(r) < t1) {
    assert_int_equal(hb_rk_step(r, t1), HB_RK_OK);
    e = fmax(e, max_err(pb, hb_rk_t(r), hb_rk_y(r)));
  }
  assert_true(hb_rk_t(r) == t1);
  *nrhs = hb_rk_nrhs(r);
  hb_rk_free(r);
  return e;
}

static void test_tolerance_proportionality(void **state) {
  (void)state;
  for (int mi = 0; mi < NMETHODS; ++mi) {
    const hb_rk_method *m = hb_rk_method_find(method_names[mi]);
    double prev = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double tol = pow(10.0, -5.0 - 2.0 * k);
      long nrhs;
      const double e = adaptive_err(m, &problems[3], tol, &nrhs);
      print_message("%-7s kepler rtol=atol=%.0e: max error %.2e, %ld RHS\n", m->name, tol, e, nrhs);
      assert_true(e < 3000.0 * tol); /* global error within a small multiple of tol */
      if (k > 0)
        assert_true(e < prev / 10.0); /* 100x tighter tolerance: at least 10x smaller error */
      prev = e;
    }
  }
}

/* y' = -1/(2y), y(0) = 1: y = sqrt(1 - t) reaches its square-root singularity at t = 1; the RHS
 * refuses y <= 0 (recoverable).  No accepted step may have y <= 0, and the integration must
 * end with an error rather than step through. */
static int f_sqrt(double t, const double *y, double *dy, void *p) {
  (void)t;
  (void)p;
  if (!(y[0] > 0.0))
    return 1;
  dy[0] = -0.5 / y[0];
  return 0;
}

static void test_recoverable_never_accepted(void **state) {
  (void)state;
  for (int mi = 0; mi < NMETHODS; ++mi) {
    const hb_rk_method *m = hb_rk_method_find(method_names[mi]);
    hb_rk *r = hb_rk_alloc(m, 1);
    const double y0 = 1.0;
    hb_rk_control ctl = {1e-8, 1e-10, 0.0, 0.0, 0.0, 100000};
    assert_int_equal(hb_rk_init(r, f_sqrt, NULL, 0.0, &y0, &ctl), HB_RK_OK);
    int rc;
    while ((rc = hb_rk_step(r, 2.0)) == HB_RK_OK) {
      assert_true(hb_rk_y(r)[0] > 0.0);
    }
    print_message("%-7s sqrt singularity: stopped at t = 1 - %.1e, y = %.1e: %s\n", m->name,
                  1.0 - hb_rk_t(r), hb_rk_y(r)[0], hb_rk_strerror(rc));
    assert_true(rc == HB_RK_E_NONFINITE || rc == HB_RK_E_STEP_UNDERFLOW ||
                rc == HB_RK_E_REJECTIONS);
    assert_true(hb_rk_y(r)[0] > 0.0 && fabs(hb_rk_t(r) - 1.0) < 1e-3);
    hb_rk_free(r);
  }
}

/* y' = y, but the RHS returns NaN once y > 2: must give HB_RK_E_NONFINITE, state finite. */
static int f_nan(double t, const double *y, double *dy, void *p) {
  (void)t;
  (void)p;
  dy[0] = y[0] > 2.0 ? NAN : y[0];
  return 0;
}

static void test_nan_gives_nonfinite(void **state) {
  (void)state;
  for (int mi = 0; mi < NMETHODS; ++mi) {
    const hb_rk_method *m = hb_rk_method_find(method_names[mi]);
    hb_rk *r = hb_rk_alloc(m, 1);
    const double y0 = 1.0;
    hb_rk_control ctl = {1e-6, 1e-8, 0.0, 0.0, 0.0, 100000};
    assert_int_equal(hb_rk_init(r, f_nan, NULL, 0.0, &y0, &ctl), HB_RK_OK);
    int rc;
    while ((rc = hb_rk_step(r, 5.0)) == HB_RK_OK) {
      assert_true(isfinite(hb_rk_y(r)[0]) && isfinite(hb_rk_dydt(r)[0]));
      assert_true(hb_rk_y(r)[0] <= 2.0);
    }
    assert_int_equal(rc, HB_RK_E_NONFINITE);
    assert_true(isfinite(hb_rk_y(r)[0]));
    assert_true(fabs(hb_rk_t(r) - log(2.0)) < 1e-3);
    hb_rk_free(r);
  }
}

static void test_max_steps_and_h_min(void **state) {
  (void)state;
  for (int mi = 0; mi < NMETHODS; ++mi) {
    const hb_rk_method *m = hb_rk_method_find(method_names[mi]);
    hb_rk *r = hb_rk_alloc(m, 4);
    double y0[4];
    x_kep(0.0, y0);
    hb_rk_control ctl = {1e-10, 1e-10, 0.0, 0.0, 0.0, 10};
    assert_int_equal(hb_rk_init(r, f_kep, NULL, 0.0, y0, &ctl), HB_RK_OK);
    int rc, k = 0;
    while ((rc = hb_rk_step(r, 100.0)) == HB_RK_OK)
      k++;
    assert_int_equal(rc, HB_RK_E_MAX_STEPS);
    assert_int_equal(k, 10);
    assert_int_equal(hb_rk_nsteps(r), 10);
    /* h_min larger than what tolerance 1e-12 needs: step underflow, state unchanged */
    hb_rk_control c2 = {1e-12, 1e-12, 0.5, 0.5, 0.0, 0};
    assert_int_equal(hb_rk_init(r, f_kep, NULL, 0.0, y0, &c2), HB_RK_OK);
    rc = hb_rk_step(r, 100.0);
    assert_int_equal(rc, HB_RK_E_STEP_UNDERFLOW);
    assert_true(hb_rk_t(r) == 0.0);
    assert_memory_equal(hb_rk_y(r), y0, sizeof y0);
    assert_int_equal(hb_rk_nsteps(r), 0);
    /* invalid arguments */
    hb_rk_control bad = {-1.0, 1e-6, 0.0, 0.0, 0.0, 0};
    assert_int_equal(hb_rk_init(r, f_kep, NULL, 0.0, y0, &bad), HB_RK_E_INVALID);
    assert_int_equal(hb_rk_step(r, 1.0), HB_RK_E_NOT_READY);
    hb_rk_free(r);
  }
  assert_null(hb_rk_method_find("rk4"));
  assert_null(hb_rk_alloc(hb_rk_method_find("dopri5"), 0));
  assert_string_equal(hb_rk_strerror(HB_RK_E_NONFINITE),
                      "too many rejected steps: right-hand side failed or produced non-finite "
                      "values");
}

/* y' = y with a fatal RHS failure (< 0) beyond t = 0.5: HB_RK_E_RHS_FATAL, state unchanged. */
static int f_fatal(double t, const double *y, double *dy, void *p) {
  (void)p;
  if (t > 0.5)
    return -1;
  dy[0] = y[0];
  return 0;
}

static void test_rhs_fatal(void **state) {
  (void)state;
  for (int mi = 0; mi < NMETHODS; ++mi) {
    const hb_rk_method *m = hb_rk_method_find(method_names[mi]);
    hb_rk *r = hb_rk_alloc(m, 1);
    const double y0 = 1.0;
    hb_rk_control ctl = {1e-8, 1e-8, 0.0, 0.0, 0.0, 0};
    assert_int_equal(hb_rk_init(r, f_fatal, NULL, 0.0, &y0, &ctl), HB_RK_OK);
    int rc;
    double t = 0.0, y = 1.0;
    while ((rc = hb_rk_step(r, 2.0)) == HB_RK_OK) {
      t = hb_rk_t(r);
      y = hb_rk_y(r)[0];
    }
    assert_int_equal(rc, HB_RK_E_RHS_FATAL);
    assert_true(hb_rk_t(r) == t && hb_rk_y(r)[0] == y && t <= 0.5);
    assert_true(fabs(y - exp(t)) < 1e-6);
    /* the dense output of the last accepted step still works after the failure */
    if (t > 0.0) {
      double yd;
      assert_int_equal(hb_rk_dense(r, 0.5 * (hb_rk_t_prev(r) + t), &yd), HB_RK_OK);
      assert_true(fabs(yd - exp(0.5 * (hb_rk_t_prev(r) + t))) < 1e-6);
    }
    hb_rk_free(r);
  }
}

/* Van der Pol at mu = 1000 is stiff: an explicit method is stability-limited to tiny steps.
 * It must stop with HB_RK_E_MAX_STEPS, quickly, not hang or accept garbage. */
static int f_vdp(double t, const double *y, double *dy, void *p) {
  (void)t;
  const double mu = *(const double *)p;
  dy[0] = y[1];
  dy[1] = mu * (1.0 - y[0] * y[0]) * y[1] - y[0];
  return 0;
}

static void test_van_der_pol_stiff(void **state) {
  (void)state;
  double mu = 1000.0;
  for (int mi = 0; mi < NMETHODS; ++mi) {
    const hb_rk_method *m = hb_rk_method_find(method_names[mi]);
    hb_rk *r = hb_rk_alloc(m, 2);
    const double y0[2] = {2.0, 0.0};
    hb_rk_control ctl = {1e-6, 1e-6, 0.0, 0.0, 0.0, 20000};
    assert_int_equal(hb_rk_init(r, f_vdp, &mu, 0.0, y0, &ctl), HB_RK_OK);
    int rc;
    while ((rc = hb_rk_step(r, 3000.0)) == HB_RK_OK)
      assert_true(isfinite(hb_rk_y(r)[0]) && fabs(hb_rk_y(r)[0]) < 3.0);
    print_message("%-7s van der Pol mu=1000: %s at t = %.3g after %ld steps, %ld rejected\n",
                  m->name, hb_rk_strerror(rc), hb_rk_t(r), hb_rk_nsteps(r), hb_rk_nrejected(r));
    assert_int_equal(rc, HB_RK_E_MAX_STEPS);
    assert_int_equal(hb_rk_nsteps(r), 20000);
    assert_true(hb_rk_t(r) < 3000.0);
    hb_rk_free(r);
  }
}

/* A stiff linear oscillator forced from rest: y'' + (1e4 + 1) y' + 1e4 y = A (t - 3)^2 for
 * t > 3, 0 before; eigenvalues -1 and -1e4, so explicit steps longer than x* 1e-4 are
 * unstable.  During the rest f = 0 and the steps grow to h_max = 0.5, 800 times past the
 * boundary; where the forcing begins, such a step passed the error test (the perturbation it
 * amplified was still below atol at its end) while its continuous extension was 6e4
 * tolerances off (stress scene 17653).  The exact solution is y = alpha tau^2 +
 * beta tau + gamma + C1 e^-tau + C2 e^(-1e4 tau).  Asserted: the dense output at 7 points
 * of every step is within 1 tolerance unit of it (a stable run reaches ~1e-2), and the
 * stiffness rule costs few steps. */
typedef struct {
  double k, c, t0, A;
} forced_rest;

static int f_forced_rest(double t, const double *y, double *dy, void *vp) {
  const forced_rest *p = vp;
  const double tau = t - p->t0;
  dy[0] = y[1];
  dy[1] = -p->k * y[0] - p->c * y[1] + (tau > 0.0 ? p->A * tau * tau : 0.0);
  return 0;
}

static double x_forced_rest(const forced_rest *p, double t) {
  const double tau = t - p->t0, lam2 = p->k; /* roots -1 and -k (c = k + 1) */
  if (tau <= 0.0)
    return 0.0;
  const double al = p->A / p->k, be = -2.0 * p->c * al / p->k, ga = -(2.0 * al + p->c * be) / p->k;
  const double c2 = (be + ga) / (lam2 - 1.0), c1 = -ga - c2;
  return al * tau * tau + be * tau + ga + c1 * exp(-tau) + c2 * exp(-lam2 * tau);
}

static void test_stiff_rest_dense(void **state) {
  (void)state;
  const forced_rest p = {1e4, 1e4 + 1.0, 3.0, 1e-6};
  const double rtol = 1e-10, atol = 1e-12;
  for (int mi = 0; mi < NMETHODS; ++mi) {
    const hb_rk_method *m = hb_rk_method_find(method_names[mi]);
    hb_rk *r = hb_rk_alloc(m, 2);
    const double y0[2] = {0.0, 0.0};
    hb_rk_control ctl = {rtol, atol, 0.0, 0.0, 0.5, 100000};
    assert_int_equal(hb_rk_init(r, f_forced_rest, (void *)&p, 0.0, y0, &ctl), HB_RK_OK);
    double worst = 0.0;
    while (hb_rk_t(r) < 4.0) {
      assert_int_equal(hb_rk_step(r, 4.0), HB_RK_OK);
      const double ta = hb_rk_t_prev(r), tb = hb_rk_t(r);
      for (int q = 1; q < 8; ++q) {
        const double tq = ta + (tb - ta) * q / 8.0, ex = x_forced_rest(&p, tq);
        double y[2];
        assert_int_equal(hb_rk_dense(r, tq, y), HB_RK_OK);
        worst = fmax(worst, fabs(y[0] - ex) / (atol + rtol * fabs(ex)));
      }
    }
    print_message("%-7s forced from rest, stiff: %ld steps, %ld rejected, dense error %.2g tol\n",
                  m->name, hb_rk_nsteps(r), hb_rk_nrejected(r), worst);
    assert_true(worst <= 1.0);
    /* a stable run needs (4 - 3) 1e4 / x* steps for the stiff second: 1.3 times that */
    assert_true(hb_rk_nsteps(r) + hb_rk_nrejected(r) < 1.3 * 1e4 / m->stab_real + 200);
    hb_rk_free(r);
  }
}

/* RHS evaluations per accepted step: s - 1 (FSAL), plus the lazy dense stages once per step. */
static void test_rhs_count(void **state) {
  (void)state;
  const int expect[NMETHODS] = {6, 6, 8, 12};
  for (int mi = 0; mi < NMETHODS; ++mi) {
    const hb_rk_method *m = hb_rk_method_find(method_names[mi]);
    assert_int_equal(hb_rk_method_stages(m), expect[mi]);
    hb_rk *r = hb_rk_alloc(m, 4);
    double y0[4], y[4];
    x_kep(0.0, y0);
    hb_rk_control ctl = {1e30, 1e30, 0.01, 0.0, 0.01, 0};
    assert_int_equal(hb_rk_init(r, f_kep, NULL, 0.0, y0, &ctl), HB_RK_OK);
    const long n0 = hb_rk_nrhs(r);
    assert_int_equal(n0, 1); /* h_init given: only f(t0, y0) */
    for (int k = 0; k < 5; ++k)
      assert_int_equal(hb_rk_step(r, 1.0), HB_RK_OK);
    assert_int_equal(hb_rk_nrhs(r) - n0, 5 * expect[mi]);
    const long extra = m->stages_dense - m->stages;
    assert_int_equal(hb_rk_dense(r, hb_rk_t(r) - 0.003, y), HB_RK_OK);
    assert_int_equal(hb_rk_dense(r, hb_rk_t(r) - 0.006, y), HB_RK_OK);
    assert_int_equal(hb_rk_nrhs(r) - n0, 5 * expect[mi] + extra);
    hb_rk_free(r);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_order_conditions),
      cmocka_unit_test(test_convergence_main),
      cmocka_unit_test(test_convergence_main_long_double),
      cmocka_unit_test(test_convergence_embedded),
      cmocka_unit_test(test_library_matches_raw),
      cmocka_unit_test(test_dense_order),
      cmocka_unit_test(test_tolerance_proportionality),
      cmocka_unit_test(test_recoverable_never_accepted),
      cmocka_unit_test(test_nan_gives_nonfinite),
      cmocka_unit_test(test_max_steps_and_h_min),
      cmocka_unit_test(test_rhs_fatal),
      cmocka_unit_test(test_van_der_pol_stiff),
      cmocka_unit_test(test_stiff_rest_dense),
      cmocka_unit_test(test_rhs_count),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
