/*
 * test_support_models.c — test scaffolding only: a registry of four closed-form
 * models (Gaudron et al. 2015, table 1) for runtime unit tests built before or
 * without the generated models (hb_models).  When hb_models exists the tests
 * link the generated registry instead (tests/c/runtime.cmake).
 */
#include <math.h>
#include <stddef.h>

#include "hb_registry.h"

static const hb_param_info eta_param[] = {
    {"shear_modulus", "Pa", "linear shear modulus", 1.0e5, 0.0, 1.0e12}};

static double eta_of(const double *p) {
  return p[0];
}
static double zero_eta(const double *p) {
  (void)p;
  return 0.0;
}
static void dom_all(const double *p, double *lo, double *hi) {
  (void)p;
  *lo = 0.0;
  *hi = INFINITY;
}

static void nw_el(double L, const double *p, hb_elastic *o) {
  (void)L;
  (void)p;
  o->E = 0.0;
  o->dE_dL = 0.0;
}
static void nw_el2(double L, const double *p, hb_elastic *o) {
  nw_el(L, p, o);
  o->d2E_dL2 = 0.0;
}
static void nw_st(double lam, const double *p, double out[2]) {
  (void)lam;
  (void)p;
  out[0] = out[1] = 0.0;
}

/* (2.18): E = eta/2 (5 - 4/L - 1/L^4) */
static void nh_el(double L, const double *p, hb_elastic *o) {
  o->E = 0.5 * p[0] * (5.0 - 4.0 / L - pow(L, -4.0));
  o->dE_dL = 2.0 * p[0] * (pow(L, -2.0) + pow(L, -5.0));
}
static void nh_el2(double L, const double *p, hb_elastic *o) {
  nh_el(L, p, o);
  o->d2E_dL2 = -2.0 * p[0] * (2.0 * pow(L, -3.0) + 5.0 * pow(L, -6.0));
}
/* (2.10) */
static void nh_st(double lam, const double *p, double out[2]) {
  out[0] = 2.0 * p[0] / 3.0 * (pow(lam, -4.0) - lam * lam);
  out[1] = p[0] / 3.0 * (lam * lam - pow(lam, -4.0));
}
/* (A8): E = 2 eta (1 - 1/L^2) */
static void le_el(double L, const double *p, hb_elastic *o) {
  o->E = 2.0 * p[0] * (1.0 - 1.0 / (L * L));
  o->dE_dL = 4.0 * p[0] / (L * L * L);
}
static void le_el2(double L, const double *p, hb_elastic *o) {
  le_el(L, p, o);
  o->d2E_dL2 = -12.0 * p[0] / (L * L * L * L);
}
/* (A6) deviatoric part */
static void le_st(double lam, const double *p, double out[2]) {
  double a = 2.0 * p[0] * (pow(lam, -2.0) - 1.0), b = 2.0 * p[0] * (lam - 1.0);
  double m = (a + 2.0 * b) / 3.0;
  out[0] = a - m;
  out[1] = b - m;
}
/* table 1: E = 4 eta/3 (1 - 1/L^3) */
static void yc_el(double L, const double *p, hb_elastic *o) {
  o->E = 4.0 * p[0] / 3.0 * (1.0 - 1.0 / (L * L * L));
  o->dE_dL = 4.0 * p[0] / (L * L * L * L);
}
static void yc_el2(double L, const double *p, hb_elastic *o) {
  yc_el(L, p, o);
  o->d2E_dL2 = -16.0 * p[0] / pow(L, 5.0);
}
static void yc_st(double lam, const double *p, double out[2]) {
  /* linear small-strain stress in Eulerian strain (trace-free) */
  double e = 1.0 - pow(lam, -3.0);
  out[0] = -4.0 * p[0] / 3.0 * e;
  out[1] = 2.0 * p[0] / 3.0 * e;
}

#define MODEL(NAME, NP, PARAMS, ETA, EL, EL2, ST)                                                  \
  {                                                                                                \
    HB_MODEL_ABI_VERSION, NAME, "test scaffold", "Gaudron et al. (2015)", "stress_difference",     \
        "closed_form", "tests/c/test_support_models.c", "", 0.0, NP, PARAMS, ETA, dom_all, EL,     \
        EL2, ST, NULL                                                                              \
  }

static const hb_model m_nw = MODEL("newtonian", 0, NULL, zero_eta, nw_el, nw_el2, nw_st);
static const hb_model m_nh = MODEL("neo_hookean", 1, eta_param, eta_of, nh_el, nh_el2, nh_st);
static const hb_model m_le = MODEL("linear_elastic", 1, eta_param, eta_of, le_el, le_el2, le_st);
static const hb_model m_yc = MODEL("yang_church", 1, eta_param, eta_of, yc_el, yc_el2, yc_st);

const hb_model *const hb_registry_shipped[] = {&m_le, &m_nh, &m_nw, &m_yc, NULL};
const hb_model *const hb_registry_user[] = {NULL};
