/* test_rk_inline.c — the header-only template (hb_rk_inline.h) instantiated as a specialised
 * solver would be (fixed dimension, RHS inlined, tableau fixed at compile time) gives
 * bit-identical results to the library (function pointer, run-time dimension and tableau). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "hb_rk.h"

/* Heap calls made by this program and the static libraries it links are counted: the test
 * binary is linked with -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc (tests/c/rk.cmake), so
 * every such call lands here first.  cmocka is a shared library and is not counted. */
void *__real_malloc(size_t n);
void *__real_calloc(size_t k, size_t n);
void *__real_realloc(void *p, size_t n);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t k, size_t n);
void *__wrap_realloc(void *p, size_t n);

static long heap_calls; /* test-only counter; the template must leave it unchanged */

void *__wrap_malloc(size_t n) {
  heap_calls++;
  return __real_malloc(n);
}
void *__wrap_calloc(size_t k, size_t n) {
  heap_calls++;
  return __real_calloc(k, n);
}
void *__wrap_realloc(void *p, size_t n) {
  heap_calls++;
  return __real_realloc(p, n);
}

/* Van der Pol, mu = 5 (non-stiff enough for explicit methods, with sharp turns that make the
 * controller reject steps, so that the rejection path is compared too). */
typedef struct {
  double mu;
} vdp_params;

static inline int vdp_rhs(double t, const double *y, double *dy, void *p) {
  (void)t;
  const double mu = ((const vdp_params *)p)->mu;
  dy[0] = y[1];
  dy[1] = mu * (1.0 - y[0] * y[0]) * y[1] - y[0];
  return 0;
}

static int vdp_rhs_ptr(double t, const double *y, double *dy, void *p) {
  return vdp_rhs(t, y, dy, p);
}

#define HB_RK_PREFIX dp5_
#define HB_RK_DIM 2
#define HB_RK_METHOD (&hb_rk_method_dopri5)
#define HB_RK_RHS(t, y, dy, p) vdp_rhs(t, y, dy, p)
#include "hb_rk_inline.h"

#define HB_RK_PREFIX ts5_
#define HB_RK_DIM 2
#define HB_RK_METHOD (&hb_rk_method_tsit5)
#define HB_RK_RHS(t, y, dy, p) vdp_rhs(t, y, dy, p)
#include "hb_rk_inline.h"

#define HB_RK_PREFIX v65_
#define HB_RK_DIM 2
#define HB_RK_METHOD (&hb_rk_method_vern65)
#define HB_RK_RHS(t, y, dy, p) vdp_rhs(t, y, dy, p)
#include "hb_rk_inline.h"

#define HB_RK_PREFIX d853_
#define HB_RK_DIM 2
#define HB_RK_METHOD (&hb_rk_method_dop853)
#define HB_RK_RHS(t, y, dy, p) vdp_rhs(t, y, dy, p)
#include "hb_rk_inline.h"

/* Runs the library and one inline instantiation side by side and compares every bit. */
#define COMPARE(PFX, NAME)                                                                         \
  do {                                                                                             \
    vdp_params prm = {5.0};                                                                        \
    const double y0[2] = {2.0, 0.0};                                                               \
    const hb_rk_control ctl = {1e-8, 1e-10, 0.0, 0.0, 0.0, 100000};                                \
    hb_rk *r = hb_rk_alloc(hb_rk_method_find(NAME), 2);                                            \
    assert_non_null(r);                                                                            \
    PFX##state s;                                                                                  \
    assert_int_equal(hb_rk_init(r, vdp_rhs_ptr, &prm, 0.0, y0, &ctl), HB_RK_OK);                   \
    assert_int_equal(PFX##init(&s, &prm, 0.0, y0, &ctl), HB_RK_OK);                                \
    long steps = 0;                                                                                \
    for (;;) {                                                                                     \
      const int a = hb_rk_step(r, 20.0), b = PFX##step(&s, 20.0);                                  \
      assert_int_equal(a, b);                                                                      \
      if (a != HB_RK_OK)                                                                           \
        break;                                                                                     \
      steps++;                                                                                     \
      assert_memory_equal(&s.t, &(double){hb_rk_t(r)}, sizeof(double));                            \
      assert_memory_equal(PFX##y(&s), hb_rk_y(r), 2 * sizeof(double));                             \
      assert_memory_equal(PFX##dydt(&s), hb_rk_dydt(r), 2 * sizeof(double));                       \
      double ya[2], yb[2];                                                                         \
      const double tm = 0.5 * (hb_rk_t_prev(r) + hb_rk_t(r));                                      \
      assert_int_equal(hb_rk_dense(r, tm, ya), HB_RK_OK);                                          \
      assert_int_equal(PFX##dense(&s, tm, yb), HB_RK_OK);                                          \
      assert_memory_equal(ya, yb, sizeof ya);                                                      \
      if (hb_rk_t(r) == 20.0)                                                                      \
        break;                                                                                     \
    }                                                                                              \
    assert_true(hb_rk_t(r) == 20.0);                                                               \
    assert_int_equal(hb_rk_nsteps(r), s.nsteps);                                                   \
    assert_int_equal(hb_rk_nrejected(r), s.nrejected);                                             \
    assert_int_equal(hb_rk_nrhs(r), s.nrhs);                                                       \
    print_message("%-7s inline == library over %ld steps (%ld rejected, %ld RHS)\n", NAME, steps,  \
                  s.nrejected, s.nrhs);                                                            \
    assert_true(s.nrejected > 0);                                                                  \
    hb_rk_free(r);                                                                                 \
  } while (0)

static void test_inline_dopri5(void **state) {
  (void)state;
  COMPARE(dp5_, "dopri5");
}

static void test_inline_tsit5(void **state) {
  (void)state;
  COMPARE(ts5_, "tsit5");
}

static void test_inline_vern65(void **state) {
  (void)state;
  COMPARE(v65_, "vern65");
}

static void test_inline_dop853(void **state) {
  (void)state;
  COMPARE(d853_, "dop853");
}

/* The fixed-size state holds everything: no allocation, and it can live on the stack. */
static void test_inline_no_heap(void **state) {
  (void)state;
  assert_true(sizeof(dp5_state) < 4096);
  dp5_state s;
  vdp_params prm = {1.0};
  const double y0[2] = {2.0, 0.0};
  const hb_rk_control ctl = {1e-6, 1e-8, 0.0, 0.0, 0.0, 10};
  const long before = heap_calls;
  assert_int_equal(dp5_init(&s, &prm, 0.0, y0, &ctl), HB_RK_OK);
  int rc, k = 0;
  while ((rc = dp5_step(&s, 100.0)) == HB_RK_OK)
    k++;
  double yd[2];
  assert_int_equal(dp5_dense(&s, 0.5 * (s.t_prev + s.t), yd), HB_RK_OK);
  assert_int_equal(heap_calls - before, 0);
  assert_int_equal(rc, HB_RK_E_MAX_STEPS);
  assert_int_equal(k, 10);
}

/* The counter is live: the library stepper allocates its workspace, and that is seen.  Without
 * this, a broken --wrap (or a compiler that bypasses it) would make no_heap pass vacuously. */
static void test_heap_counter_sees_allocation(void **state) {
  (void)state;
  const long before = heap_calls;
  hb_rk *r = hb_rk_alloc(hb_rk_method_find("dopri5"), 2);
  assert_non_null(r);
  assert_true(heap_calls - before > 0);
  hb_rk_free(r);
  void *volatile p = malloc(16); /* and a direct call from this file */
  assert_true(heap_calls - before > 1);
  free(p);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_inline_dopri5),  cmocka_unit_test(test_inline_tsit5),
      cmocka_unit_test(test_inline_vern65),  cmocka_unit_test(test_inline_dop853),
      cmocka_unit_test(test_inline_no_heap), cmocka_unit_test(test_heap_counter_sees_allocation),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
