/*
 * GENERATED FILE - DO NOT EDIT. Model 'mooney_rivlin'.
 * Generator: hyperbubble derive 0.1.0 (python3 -m derive), sympy 1.11.1
 * Spec:      derive/models/mooney_rivlin.toml
 * Spec hash: sha256 dcef95a249004f7db2b71374586aebe93839d9cafd51afb6a1d4de8145168cd2
 * Law:       strain_energy = eta1*(I1 - 3)/2 + eta2*(I2 - 3)/2
 * E(L):      closed form
 * Verified:  max |E - E_mp|/max(|E_mp|, eta|L-1|) = 4.20e-16 (at L = 0.00348910121); max |dE/dL - g_mp|/max(|g_mp|, eta) = 3.04e-16 (at L = 1.0001)
 *            over 226 stretches in [1e-3, 1e3] within the domain, parameters at
 *            their defaults; float64 mirror of this code vs mpmath at 30+ digits.
 * Regenerate: cmake --build <build> --target regenerate
 */

#ifndef HB_MODEL_MOONEY_RIVLIN_H
#define HB_MODEL_MOONEY_RIVLIN_H

#include <math.h>

#include "hb_model.h"
#include "hb_model_support.h"

/* Mooney-Rivlin solid, W = eta1/2 (I1 - 3) + eta2/2 (I2 - 3), eta = eta1 + eta2
 * Reference: Gaudron, Warnez & Johnsen (2015) eq. (A1), (A4) corrected (docs/errata.md); Mooney (1940), Rivlin (1948) */

enum {
  HB_MOONEY_RIVLIN_SHEAR_MODULUS_1 = 0,
  HB_MOONEY_RIVLIN_SHEAR_MODULUS_2 = 1,
  HB_MOONEY_RIVLIN_N_PARAMS = 2
};

/* linear shear modulus eta, Pa */
static inline double hb_mooney_rivlin_shear_modulus_(double L, const double *p) {
  (void)L;
  const double eta1 = p[0]; /* shear_modulus_1, Pa */
  const double eta2 = p[1]; /* shear_modulus_2, Pa */
  const double r_ = eta1 + eta2;
  return r_;
}

static inline double hb_mooney_rivlin_shear_modulus(const double *p) {
  return hb_mooney_rivlin_shear_modulus_(1.0, p);
}

/* T_tt - T_rr at hoop stretch lam, Pa */
static inline double hb_mooney_rivlin_D(double lam, const double *p) {
  const double eta1 = p[0]; /* shear_modulus_1, Pa */
  const double eta2 = p[1]; /* shear_modulus_2, Pa */
  const double r_ = (eta1*(lam*lam*lam*lam*lam*lam) - eta1 + eta2*(lam*lam*lam*lam*lam*lam*lam*lam) - eta2*(lam*lam))/(lam*lam*lam*lam);
  return r_;
}

/* dE/dL = g(L) = 2 (T_tt - T_rr)/(L (L^3 - 1)), Pa */
static inline double hb_mooney_rivlin_g(double L, const double *p) {
  const double eta1 = p[0]; /* shear_modulus_1, Pa */
  const double eta2 = p[1]; /* shear_modulus_2, Pa */
  const double r_ = 2.0*((L*L*L) + 1.0)*((L*L)*eta2 + eta1)/(L*L*L*L*L);
  return r_;
}

/* d2E/dL2 = g'(L), Pa */
static inline double hb_mooney_rivlin_dg(double L, const double *p) {
  const double eta1 = p[0]; /* shear_modulus_1, Pa */
  const double eta2 = p[1]; /* shear_modulus_2, Pa */
  const double r_ = -2.0*(2.0*(L*L*L)*eta1 + 3.0*(L*L)*eta2 + 5.0*eta1)/(L*L*L*L*L*L);
  return r_;
}

/* elastic term E(L), Pa: closed form, factored (exact near L = 1) */
static inline double hb_mooney_rivlin_E(double L, const double *p) {
  const double eta1 = p[0]; /* shear_modulus_1, Pa */
  const double eta2 = p[1]; /* shear_modulus_2, Pa */
  const double t0 = (L*L*L*L);
  const double t1 = (L*L);
  const double t2 = 2.0*eta2;
  const double t3 = (L*L*L);
  const double r_ = (1.0/2.0)*(L - 1.0)*(L*eta1 + eta1*t1 + 5.0*eta1*t3 + eta1 + 4.0*eta2*t0 + t1*t2 + t2*t3)/t0;
  return r_;
}

/* d(dE/dL)/d(shear_modulus_1, p[0]) */
static inline double hb_mooney_rivlin_g_dp0(double L, const double *p) {
  (void)p;
  const double r_ = 2.0*((L*L*L) + 1.0)/(L*L*L*L*L);
  return r_;
}

/* dE/d(shear_modulus_1, p[0]), closed form */
static inline double hb_mooney_rivlin_E_dp0(double L, const double *p) {
  (void)p;
  const double r_ = (1.0/2.0)*(L - 1.0)*(5.0*(L*L*L) + (L*L) + L + 1.0)/(L*L*L*L);
  return r_;
}

/* d(dE/dL)/d(shear_modulus_2, p[1]) */
static inline double hb_mooney_rivlin_g_dp1(double L, const double *p) {
  (void)p;
  const double t0 = (L*L*L);
  const double r_ = 2.0*(t0 + 1.0)/t0;
  return r_;
}

/* dE/d(shear_modulus_2, p[1]), closed form */
static inline double hb_mooney_rivlin_E_dp1(double L, const double *p) {
  (void)p;
  const double t0 = (L*L);
  const double r_ = (L - 1.0)*(L + 2.0*t0 + 1.0)/t0;
  return r_;
}

/* Inside the valid interval: model exists and E, dE/dL are finite in double precision. */
static inline int hb_mooney_rivlin_ok(double L, const double *p) {
  const double E = hb_mooney_rivlin_E(L, p), g = hb_mooney_rivlin_g(L, p);
  return isfinite(E) && isfinite(g) && fabs(E) < 1e300 && fabs(g) < 1e300;
}

static inline void hb_mooney_rivlin_domain(const double *p, double *L_min, double *L_max) {
  *L_min = hb_domain_edge(hb_mooney_rivlin_ok, p, -1.0);
  *L_max = hb_domain_edge(hb_mooney_rivlin_ok, p, +1.0);
}

static inline void hb_mooney_rivlin_elastic(double L, const double *p, hb_elastic *out) {
  out->E = hb_mooney_rivlin_E(L, p);
  out->dE_dL = hb_mooney_rivlin_g(L, p);
}

static inline void hb_mooney_rivlin_elastic_dp(double L, const double *p, double *dE_dp, double *dg_dp) {
  dE_dp[0] = hb_mooney_rivlin_E_dp0(L, p);
  dg_dp[0] = hb_mooney_rivlin_g_dp0(L, p);
  dE_dp[1] = hb_mooney_rivlin_E_dp1(L, p);
  dg_dp[1] = hb_mooney_rivlin_g_dp1(L, p);
}

static inline void hb_mooney_rivlin_elastic_d2(double L, const double *p, hb_elastic *out) {
  out->E = hb_mooney_rivlin_E(L, p);
  out->dE_dL = hb_mooney_rivlin_g(L, p);
  out->d2E_dL2 = hb_mooney_rivlin_dg(L, p);
}

/* Deviatoric elastic stress at hoop stretch lam: tau_rr = -2D/3, tau_tt = D/3. */
static inline void hb_mooney_rivlin_stress(double lam, const double *p, double out[2]) {
  const double d = hb_mooney_rivlin_D(lam, p);
  out[0] = -2.0 * d / 3.0;
  out[1] = d / 3.0;
}

extern const hb_model hb_model_mooney_rivlin;

#endif /* HB_MODEL_MOONEY_RIVLIN_H */
