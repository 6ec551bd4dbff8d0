/* test_loop.c — the step loop and event layer (src/lib/hb_loop_inline.h), written once:
 *   - the runtime (hb_solver.c: hb_rk, RHS through a pointer) and the specialised solvers'
 *     instantiation (hb_compile_loop.h: stepper inlined), with the same RHS plugged in, give
 *     bit-identical summaries and events, for every src/rk method, on bundled scenes;
 *   - a step in which Rdot has three roots (its ends show one sign change, and Rddot has one
 *     sign at both ends) yields all three extrema: roots isolated on the dense polynomial;
 *   - hb_poly_roots01 / hb_poly_fit on known polynomials. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "hb_compile.h"
#include "hb_events.h"

/* ---------------------------------------------------------- the compiled loop, generic RHS */

typedef struct {
  hb_cs_params F; /* first: the loop passes &F */
  hb_rhs_ctx c;
} generic_params;

static int generic_rhs(double t, const double *y, double *dy, hb_cs_params *F) {
  generic_params *g = (generic_params *)F;
  int rc = hb_rhs(t, y, dy, &g->c);
  if (rc != 0) {
    F->last_fail = g->c.last_fail;
  }
  return rc;
}

#define HBS_RHS(t, y, dy, p) generic_rhs((t), (y), (dy), (p))
#define HBS_M dopri5
#include "hb_compile_loop.h"
#define HBS_M tsit5
#include "hb_compile_loop.h"
#define HBS_M vern65
#include "hb_compile_loop.h"
#define HBS_M dop853
#include "hb_compile_loop.h"

typedef struct {
  hb_event ev[4096];
  size_t n;
} event_list;

static void collect(void *ctx, hb_event_kind kind, double t, double R) {
  event_list *l = ctx;
  if (l->n < 4096) {
    l->ev[l->n++] = (hb_event){kind, t, R};
  }
}

static void compare_scene(const char *file) {
  static const char *const methods[] = {"dopri5", "tsit5", "vern65", "dop853"};
  void (*const runs[])(hbs_run *) = {hbs_dopri5_run, hbs_tsit5_run, hbs_vern65_run, hbs_dop853_run};
  char path[1024], err[1024], set[64];
  snprintf(path, sizeof path, "%s/examples/%s", HB_SOURCE_DIR, file);
  for (int m = 0; m < 4; m++) {
    hb_scene *scene = NULL;
    assert_int_equal(hb_scene_load(path, &scene, err, sizeof err), 0);
    snprintf(set, sizeof set, "solve.method=%s", methods[m]);
    assert_int_equal(hb_scene_set(scene, set, err, sizeof err), 0);
    /* the runtime */
    hb_solver *s = NULL;
    assert_int_equal(hb_solver_alloc(scene, HB_RECORD_EVENTS, &s, err, sizeof err), 0);
    hb_solver_run(s);
    const hb_summary *rs = hb_solver_summary(s);
    /* the specialised solvers' loop with the runtime's RHS */
    const hb_config *cfg = hb_scene_config(scene);
    hb_forcing forcing;
    assert_int_equal(hb_forcing_init(&forcing, cfg, scene->tab_interp), 0);
    generic_params g;
    hb_cs_params_fill(&g.F, cfg, &forcing);
    hb_rhs_setup(&g.c, cfg, &forcing);
    static event_list el;
    el.n = 0;
    hbs_run u;
    memset(&u, 0, sizeof u);
    u.cfg = cfg;
    u.F = &g.F;
    u.ev.R0 = cfg->radius;
    u.ev.U = hb_scene_velocity_scale(scene);
    u.ev.tscale = hb_scene_time_scale(scene);
    u.on_event = collect;
    u.ev_ctx = &el;
    runs[m](&u);
    printf("%s %s: %zu maxima, %zu minima, %ld steps, %ld RHS\n", file, methods[m], rs->n_maxima,
           rs->n_minima, rs->steps, rs->rhs_evals);
    assert_int_equal(rs->status, HB_STATUS_OK);
    assert_true(rs->n_maxima + rs->n_minima > 0);
    assert_memory_equal(rs, &u.ev.sum, sizeof *rs);
    assert_int_equal(hb_solver_event_count(s), el.n);
    const hb_event *re = hb_solver_events(s);
    for (size_t i = 0; i < el.n; i++) { /* field by field: hb_event has padding */
      assert_int_equal(re[i].kind, el.ev[i].kind);
      assert_memory_equal(&re[i].t, &el.ev[i].t, sizeof(double));
      assert_memory_equal(&re[i].R, &el.ev[i].R, sizeof(double));
    }
    hb_forcing_free(&forcing);
    hb_solver_free(s);
    hb_scene_free(scene);
  }
}

static void test_identity_collapse(void **state) {
  (void)state;
  compare_scene("rayleigh_collapse_neo_hookean.toml");
}

static void test_identity_harmonic(void **state) {
  (void)state;
  compare_scene("harmonic_282kHz_neo_hookean.toml");
}

static void test_identity_histotripsy(void **state) {
  (void)state;
  compare_scene("histotripsy_neo_hookean.toml");
}

/* ---------------------------------------------------------- three roots of Rdot in one step */

/* One step [0, 1] of a synthetic solution: Rdot = v(t) = -(t - 0.2)(t - 0.5)(t - 0.8), so R
 * has a maximum at 0.2, a minimum at 0.5 and a maximum at 0.8, while the ends show
 * Rdot(0) > 0 > Rdot(1) (one sign change) and Rddot(0), Rddot(1) < 0 (no turn of Rdot). */
typedef struct {
  hb_ev ev;
  long steps;
  int dense_degree;
} synth;

static double synth_v(double t) {
  return -(t - 0.2) * (t - 0.5) * (t - 0.8);
}
static double synth_x(double t) { /* 1 + int_0^t v */
  return 1.0 - (t * t * t * t / 4.0 - 0.5 * t * t * t + 0.33 * t * t - 0.08 * t);
}
static double synth_a(double t) {
  return -(3.0 * t * t - 3.0 * t + 0.66);
}

static int synth_state(synth *c, double t, double y[2], double f[2]) {
  (void)c;
  y[0] = synth_x(t);
  y[1] = synth_v(t);
  if (f != NULL) {
    f[0] = y[1];
    f[1] = synth_a(t);
  }
  return 0;
}

static int synth_step(synth *c, double tau_stop) {
  c->ev.tb = tau_stop;
  synth_state(c, tau_stop, c->ev.yb, c->ev.fb);
  return 0;
}

#define HB_LOOP_PREFIX synth_
#define HB_LOOP_CTX synth
#define HB_LOOP_STATE_AT(c, t, y, f) synth_state((c), (t), (y), (f))
#define HB_LOOP_DENSE_DEGREE(c) ((c)->dense_degree)
#define HB_LOOP_STEP(c, tau_stop) synth_step((c), (tau_stop))
#define HB_LOOP_STEP_END(c) INFINITY
#define HB_LOOP_AFTER_STEP(c) 0
#define HB_LOOP_ACCEPTED(c) ((c)->steps)
#include "hb_loop_inline.h"

static void three_roots(int dense_degree) {
  synth c;
  memset(&c, 0, sizeof c);
  c.dense_degree = dense_degree;
  c.ev.R0 = c.ev.U = c.ev.tscale = 1.0;
  c.ev.rtol = 1e-9;
  c.ev.atol = 1e-12;
  c.ev.sum.R_min = c.ev.sum.R_max = 1.0;
  c.ev.ta = 0.0;
  synth_state(&c, 0.0, c.ev.ya, c.ev.fa);
  c.ev.x_ref = c.ev.ya[0];
  assert_int_equal(synth_advance(&c, 1.0, 10), 0); /* one step: [0, 1] */
  assert_int_equal(c.steps, 1);
  /* the last maximum is resolved: R falls by more than the tolerance after it */
  assert_int_equal(c.ev.sum.n_maxima + c.ev.has_pending, 2);
  assert_int_equal(c.ev.sum.n_minima, 1);
  assert_true(c.ev.has_pending ? fabs(c.ev.pend_t - 0.8) < 1e-9 : 1);
  assert_true(fabs(c.ev.sum.R_max - synth_x(0.2)) < 1e-12 ||
              fabs(c.ev.sum.R_max - synth_x(0.8)) < 1e-12);
}

static void test_three_roots_dense(void **state) {
  (void)state;
  three_roots(4); /* x is a quartic: the dense output of a 4th-degree extension */
}

static void test_three_roots_hermite(void **state) {
  (void)state;
  three_roots(0); /* re-step path: the Hermite cubic of the ends (here exact) */
}

/* ---------------------------------------------------------- polynomial roots */

static void test_poly_roots(void **state) {
  (void)state;
  /* (x - 0.1)(x - 0.35)(x - 0.9) from 4 samples */
  double xs[4] = {0.0, 0.25, 0.75, 1.0}, v[4], c[4], r[4];
  for (int k = 0; k < 4; k++) {
    v[k] = (xs[k] - 0.1) * (xs[k] - 0.35) * (xs[k] - 0.9);
  }
  hb_poly_fit(xs, v, 4, c);
  assert_true(fabs(c[3] - 1.0) < 1e-12);
  assert_int_equal(hb_poly_roots01(c, 3, r), 3);
  assert_true(fabs(r[0] - 0.1) < 1e-12 && fabs(r[1] - 0.35) < 1e-12 && fabs(r[2] - 0.9) < 1e-12);
  /* a double root (touches 0) and a root outside (0, 1) are not reported */
  const double d[3] = {0.25, -1.0, 1.0}; /* (x - 0.5)^2 */
  assert_int_equal(hb_poly_roots01(d, 2, r), 0);
  const double e[2] = {-2.0, 1.0}; /* x - 2 */
  assert_int_equal(hb_poly_roots01(e, 1, r), 0);
  const double q[3] = {0.08, -0.6, 1.0}; /* (x - 0.2)(x - 0.4) */
  assert_int_equal(hb_quad_roots01(q, r), 2);
  assert_true(fabs(r[0] - 0.2) < 1e-15 && fabs(r[1] - 0.4) < 1e-15);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_poly_roots),          cmocka_unit_test(test_three_roots_dense),
      cmocka_unit_test(test_three_roots_hermite), cmocka_unit_test(test_identity_collapse),
      cmocka_unit_test(test_identity_harmonic),   cmocka_unit_test(test_identity_histotripsy),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
