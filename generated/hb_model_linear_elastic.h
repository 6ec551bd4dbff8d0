/*
 * GENERATED FILE - DO NOT EDIT. Model 'linear_elastic'.
 * Generator: hyperbubble derive 0.1.0 (python3 -m derive), sympy 1.11.1
 * Spec:      derive/models/linear_elastic.toml
 * Spec hash: sha256 74978d08d2304c959aa357101a3979055bc4ebb7fbe99cb5f8fed97037414848
 * Law:       stress_difference = 2*eta*(lam - 1/lam**2)
 * E(L):      closed form
 * Verified:  max |E - E_mp|/max(|E_mp|, eta|L-1|) = 3.49e-16 (at L = 0.0227396575); max |dE/dL - g_mp|/max(|g_mp|, eta) = 2.28e-16 (at L = 0.00988495905)
 *            over 226 stretches in [1e-3, 1e3] within the domain, parameters at
 *            their defaults; float64 mirror of this code vs mpmath at 30+ digits.
 * Regenerate: cmake --build <build> --target regenerate
 */

#ifndef HB_MODEL_LINEAR_ELASTIC_H
#define HB_MODEL_LINEAR_ELASTIC_H

#include <math.h>

#include "hb_model.h"
#include "hb_model_support.h"

/* Generalized Hooke's law T_e = 2 eta E - P I with the linear strain tensor
 * Reference: Gaudron, Warnez & Johnsen (2015) eqs (A5)-(A8); Hoger & Johnson (1995) */

enum {
  HB_LINEAR_ELASTIC_SHEAR_MODULUS = 0,
  HB_LINEAR_ELASTIC_N_PARAMS = 1
};

/* linear shear modulus eta, Pa */
static inline double hb_linear_elastic_shear_modulus_(double L, const double *p) {
  (void)L;
  const double eta = p[0]; /* shear_modulus, Pa */
  const double r_ = eta;
  return r_;
}

static inline double hb_linear_elastic_shear_modulus(const double *p) {
  return hb_linear_elastic_shear_modulus_(1.0, p);
}

/* T_tt - T_rr at hoop stretch lam, Pa */
static inline double hb_linear_elastic_D(double lam, const double *p) {
  const double eta = p[0]; /* shear_modulus, Pa */
  const double r_ = 2.0*eta*(lam - 1.0/(lam*lam));
  return r_;
}

/* dE/dL = g(L) = 2 (T_tt - T_rr)/(L (L^3 - 1)), Pa */
static inline double hb_linear_elastic_g(double L, const double *p) {
  const double eta = p[0]; /* shear_modulus, Pa */
  const double r_ = 4.0*eta/(L*L*L);
  return r_;
}

/* d2E/dL2 = g'(L), Pa */
static inline double hb_linear_elastic_dg(double L, const double *p) {
  const double eta = p[0]; /* shear_modulus, Pa */
  const double r_ = -12.0*eta/(L*L*L*L);
  return r_;
}

/* elastic term E(L), Pa: closed form, factored (exact near L = 1) */
static inline double hb_linear_elastic_E(double L, const double *p) {
  const double eta = p[0]; /* shear_modulus, Pa */
  const double r_ = 2.0*eta*(L - 1.0)*(L + 1.0)/(L*L);
  return r_;
}

/* d(dE/dL)/d(shear_modulus, p[0]) */
static inline double hb_linear_elastic_g_dp0(double L, const double *p) {
  (void)p;
  const double r_ = 4.0/(L*L*L);
  return r_;
}

/* dE/d(shear_modulus, p[0]), closed form */
static inline double hb_linear_elastic_E_dp0(double L, const double *p) {
  (void)p;
  const double r_ = 2.0*(L - 1.0)*(L + 1.0)/(L*L);
  return r_;
}

/* Inside the valid interval: model exists and E, dE/dL are finite in double precision. */
static inline int hb_linear_elastic_ok(double L, const double *p) {
  const double E = hb_linear_elastic_E(L, p), g = hb_linear_elastic_g(L, p);
  return isfinite(E) && isfinite(g) && fabs(E) < 1e300 && fabs(g) < 1e300;
}

static inline void hb_linear_elastic_domain(const double *p, double *L_min, double *L_max) {
  *L_min = hb_domain_edge(hb_linear_elastic_ok, p, -1.0);
  *L_max = hb_domain_edge(hb_linear_elastic_ok, p, +1.0);
}

static inline void hb_linear_elastic_elastic(double L, const double *p, hb_elastic *out) {
  out->E = hb_linear_elastic_E(L, p);
  out->dE_dL = hb_linear_elastic_g(L, p);
}

static inline void hb_linear_elastic_elastic_dp(double L, const double *p, double *dE_dp, double *dg_dp) {
  dE_dp[0] = hb_linear_elastic_E_dp0(L, p);
  dg_dp[0] = hb_linear_elastic_g_dp0(L, p);
}

static inline void hb_linear_elastic_elastic_d2(double L, const double *p, hb_elastic *out) {
  out->E = hb_linear_elastic_E(L, p);
  out->dE_dL = hb_linear_elastic_g(L, p);
  out->d2E_dL2 = hb_linear_elastic_dg(L, p);
}

/* Deviatoric elastic stress at hoop stretch lam: tau_rr = -2D/3, tau_tt = D/3. */
static inline void hb_linear_elastic_stress(double lam, const double *p, double out[2]) {
  const double d = hb_linear_elastic_D(lam, p);
  out[0] = -2.0 * d / 3.0;
  out[1] = d / 3.0;
}

extern const hb_model hb_model_linear_elastic;

#endif /* HB_MODEL_LINEAR_ELASTIC_H */
