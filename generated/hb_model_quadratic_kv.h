/*
 * GENERATED FILE - DO NOT EDIT. Model 'quadratic_kv'.
 * Generator: hyperbubble derive 0.1.0 (python3 -m derive), sympy 1.11.1
 * Spec:      derive/models/quadratic_kv.toml
 * Spec hash: sha256 284303a779dbff3c81f6d917a2b91bf4e15eda3f83048131b6d1666597ffaef5
 * Law:       strain_energy = mu*(I1 + alpha*(I1 - 3)**2/2 - 3)/2
 * E(L):      closed form
 * Verified:  max |E - E_mp|/max(|E_mp|, eta|L-1|) = 5.25e-16 (at L = 0.00608022426); max |dE/dL - g_mp|/max(|g_mp|, eta) = 6.40e-16 (at L = 0.00988495905)
 *            over 226 stretches in [1e-3, 1e3] within the domain, parameters at
 *            their defaults; float64 mirror of this code vs mpmath at 30+ digits.
 * Regenerate: cmake --build <build> --target regenerate
 */

#ifndef HB_MODEL_QUADRATIC_KV_H
#define HB_MODEL_QUADRATIC_KV_H

#include <math.h>

#include "hb_model.h"
#include "hb_model_support.h"

/* Quadratic-law Kelvin-Voigt, W = mu/2 [(I1 - 3) + alpha/2 (I1 - 3)^2]
 * Reference: Yang, Cramer & Franck (2020), J. Mech. Phys. Solids 137, 103872 */

enum {
  HB_QUADRATIC_KV_SHEAR_MODULUS = 0,
  HB_QUADRATIC_KV_ALPHA = 1,
  HB_QUADRATIC_KV_N_PARAMS = 2
};

/* linear shear modulus eta, Pa */
static inline double hb_quadratic_kv_shear_modulus_(double L, const double *p) {
  (void)L;
  const double mu = p[0]; /* shear_modulus, Pa */
  const double r_ = mu;
  return r_;
}

static inline double hb_quadratic_kv_shear_modulus(const double *p) {
  return hb_quadratic_kv_shear_modulus_(1.0, p);
}

/* T_tt - T_rr at hoop stretch lam, Pa */
static inline double hb_quadratic_kv_D(double lam, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double t0 = (lam*lam*lam*lam);
  const double r_ = mu*((lam*lam*lam*lam*lam*lam) - 1.0)*(alpha*(t0*(2.0*(lam*lam) - 3.0) + 1.0) + t0)/(lam*lam*lam*lam*lam*lam*lam*lam);
  return r_;
}

/* dE/dL = g(L) = 2 (T_tt - T_rr)/(L (L^3 - 1)), Pa */
static inline double hb_quadratic_kv_g(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double r_ = 2.0*mu*((L*L*L) + 1.0)*(alpha*(2.0*(L*L) - 3.0 + (1.0/(L*L*L*L))) + 1.0)/(L*L*L*L*L);
  return r_;
}

/* d2E/dL2 = g'(L), Pa */
static inline double hb_quadratic_kv_dg(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double t0 = (L*L*L*L);
  const double t1 = (L*L*L*L*L*L*L);
  const double t2 = 6.0*alpha;
  const double r_ = -2.0*mu*((L*L*L*L*L*L)*t2 + (L*L*L)*t2 - 15.0*alpha*t0 + 9.0*alpha + 5.0*t0 - t1*t2 + 2.0*t1)/(L*L*L*L*L*L*L*L*L*L);
  return r_;
}

/* elastic term E(L), Pa: closed form, factored (exact near L = 1) */
static inline double hb_quadratic_kv_E(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double t0 = (L*L*L*L*L*L*L*L);
  const double t1 = 5.0*alpha;
  const double t2 = (L*L*L*L);
  const double t3 = (L*L*L*L*L);
  const double t4 = (L*L*L*L*L*L);
  const double t5 = (L*L*L*L*L*L*L);
  const double t6 = 17.0*alpha;
  const double r_ = (1.0/20.0)*mu*(L - 1.0)*(13.0*(L*L*L)*alpha + (L*L)*t1 + L*t1 + 80.0*alpha*t0 + 23.0*alpha*t4 - 97.0*alpha*t5 + t1 - t2*t6 + 10.0*t2 - t3*t6 + 10.0*t3 + 10.0*t4 + 50.0*t5)/t0;
  return r_;
}

/* d(dE/dL)/d(shear_modulus, p[0]) */
static inline double hb_quadratic_kv_g_dp0(double L, const double *p) {
  const double alpha = p[1]; /* alpha, 1 */
  const double r_ = 2.0*((L*L*L) + 1.0)*(alpha*(2.0*(L*L) - 3.0 + (1.0/(L*L*L*L))) + 1.0)/(L*L*L*L*L);
  return r_;
}

/* dE/d(shear_modulus, p[0]), closed form */
static inline double hb_quadratic_kv_E_dp0(double L, const double *p) {
  const double alpha = p[1]; /* alpha, 1 */
  const double t0 = (L*L*L*L*L*L*L*L);
  const double t1 = 5.0*alpha;
  const double t2 = (L*L*L*L);
  const double t3 = (L*L*L*L*L);
  const double t4 = (L*L*L*L*L*L);
  const double t5 = (L*L*L*L*L*L*L);
  const double t6 = 17.0*alpha;
  const double r_ = (1.0/20.0)*(L - 1.0)*(13.0*(L*L*L)*alpha + (L*L)*t1 + L*t1 + 80.0*alpha*t0 + 23.0*alpha*t4 - 97.0*alpha*t5 + t1 - t2*t6 + 10.0*t2 - t3*t6 + 10.0*t3 + 10.0*t4 + 50.0*t5)/t0;
  return r_;
}

/* d(dE/dL)/d(alpha, p[1]) */
static inline double hb_quadratic_kv_g_dp1(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double r_ = 2.0*mu*((L*L*L) + 1.0)*(2.0*(L*L) - 3.0 + (1.0/(L*L*L*L)))/(L*L*L*L*L);
  return r_;
}

/* dE/d(alpha, p[1]), closed form */
static inline double hb_quadratic_kv_E_dp1(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double t0 = (L*L*L*L*L*L*L*L);
  const double r_ = (1.0/20.0)*mu*(L - 1.0)*(-97.0*(L*L*L*L*L*L*L) + 23.0*(L*L*L*L*L*L) - 17.0*(L*L*L*L*L) - 17.0*(L*L*L*L) + 13.0*(L*L*L) + 5.0*(L*L) + 5.0*L + 80.0*t0 + 5.0)/t0;
  return r_;
}

/* Inside the valid interval: model exists and E, dE/dL are finite in double precision. */
static inline int hb_quadratic_kv_ok(double L, const double *p) {
  const double E = hb_quadratic_kv_E(L, p), g = hb_quadratic_kv_g(L, p);
  return isfinite(E) && isfinite(g) && fabs(E) < 1e300 && fabs(g) < 1e300;
}

static inline void hb_quadratic_kv_domain(const double *p, double *L_min, double *L_max) {
  *L_min = hb_domain_edge(hb_quadratic_kv_ok, p, -1.0);
  *L_max = hb_domain_edge(hb_quadratic_kv_ok, p, +1.0);
}

static inline void hb_quadratic_kv_elastic(double L, const double *p, hb_elastic *out) {
  out->E = hb_quadratic_kv_E(L, p);
  out->dE_dL = hb_quadratic_kv_g(L, p);
}

static inline void hb_quadratic_kv_elastic_dp(double L, const double *p, double *dE_dp, double *dg_dp) {
  dE_dp[0] = hb_quadratic_kv_E_dp0(L, p);
  dg_dp[0] = hb_quadratic_kv_g_dp0(L, p);
  dE_dp[1] = hb_quadratic_kv_E_dp1(L, p);
  dg_dp[1] = hb_quadratic_kv_g_dp1(L, p);
}

static inline void hb_quadratic_kv_elastic_d2(double L, const double *p, hb_elastic *out) {
  out->E = hb_quadratic_kv_E(L, p);
  out->dE_dL = hb_quadratic_kv_g(L, p);
  out->d2E_dL2 = hb_quadratic_kv_dg(L, p);
}

/* Deviatoric elastic stress at hoop stretch lam: tau_rr = -2D/3, tau_tt = D/3. */
static inline void hb_quadratic_kv_stress(double lam, const double *p, double out[2]) {
  const double d = hb_quadratic_kv_D(lam, p);
  out[0] = -2.0 * d / 3.0;
  out[1] = d / 3.0;
}

extern const hb_model hb_model_quadratic_kv;

#endif /* HB_MODEL_QUADRATIC_KV_H */
