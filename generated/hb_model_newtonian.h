/*
 * GENERATED FILE - DO NOT EDIT. Model 'newtonian'.
 * Generator: hyperbubble derive 0.1.0 (python3 -m derive), sympy 1.11.1
 * Spec:      derive/models/newtonian.toml
 * Spec hash: sha256 26d8d2c76d18b28e17b9dd3159d17c6e65adbc6ed595247deb90dea8cab311cb
 * Law:       strain_energy = 0
 * E(L):      closed form
 * Verified:  max |E - E_mp|/max(|E_mp|, eta|L-1|) = 0.00e+00 (at L = 1); max |dE/dL - g_mp|/max(|g_mp|, eta) = 0.00e+00 (at L = 1)
 *            over 226 stretches in [1e-3, 1e3] within the domain, parameters at
 *            their defaults; float64 mirror of this code vs mpmath at 30+ digits.
 * Regenerate: cmake --build <build> --target regenerate
 */

#ifndef HB_MODEL_NEWTONIAN_H
#define HB_MODEL_NEWTONIAN_H

#include <math.h>

#include "hb_model.h"
#include "hb_model_support.h"

/* No elasticity: a Newtonian liquid (E = 0)
 * Reference: Gaudron, Warnez & Johnsen (2015), eta = 0 in eq. (2.17) */

enum {
  HB_NEWTONIAN_N_PARAMS = 0
};

/* linear shear modulus eta, Pa */
static inline double hb_newtonian_shear_modulus_(double L, const double *p) {
  (void)p;
  (void)L;
  const double r_ = 0.0;
  return r_;
}

static inline double hb_newtonian_shear_modulus(const double *p) {
  return hb_newtonian_shear_modulus_(1.0, p);
}

/* T_tt - T_rr at hoop stretch lam, Pa */
static inline double hb_newtonian_D(double lam, const double *p) {
  (void)p;
  (void)lam;
  const double r_ = 0.0;
  return r_;
}

/* dE/dL = g(L) = 2 (T_tt - T_rr)/(L (L^3 - 1)), Pa */
static inline double hb_newtonian_g(double L, const double *p) {
  (void)p;
  (void)L;
  const double r_ = 0.0;
  return r_;
}

/* d2E/dL2 = g'(L), Pa */
static inline double hb_newtonian_dg(double L, const double *p) {
  (void)p;
  (void)L;
  const double r_ = 0.0;
  return r_;
}

/* elastic term E(L), Pa: closed form, factored (exact near L = 1) */
static inline double hb_newtonian_E(double L, const double *p) {
  (void)p;
  (void)L;
  const double r_ = 0.0;
  return r_;
}


/* Inside the valid interval: model exists and E, dE/dL are finite in double precision. */
static inline int hb_newtonian_ok(double L, const double *p) {
  const double E = hb_newtonian_E(L, p), g = hb_newtonian_g(L, p);
  return isfinite(E) && isfinite(g) && fabs(E) < 1e300 && fabs(g) < 1e300;
}

static inline void hb_newtonian_domain(const double *p, double *L_min, double *L_max) {
  *L_min = hb_domain_edge(hb_newtonian_ok, p, -1.0);
  *L_max = hb_domain_edge(hb_newtonian_ok, p, +1.0);
}

static inline void hb_newtonian_elastic(double L, const double *p, hb_elastic *out) {
  out->E = hb_newtonian_E(L, p);
  out->dE_dL = hb_newtonian_g(L, p);
}

static inline void hb_newtonian_elastic_dp(double L, const double *p, double *dE_dp, double *dg_dp) {
  (void)L;
  (void)p;
  (void)dE_dp;
  (void)dg_dp;
}

static inline void hb_newtonian_elastic_d2(double L, const double *p, hb_elastic *out) {
  out->E = hb_newtonian_E(L, p);
  out->dE_dL = hb_newtonian_g(L, p);
  out->d2E_dL2 = hb_newtonian_dg(L, p);
}

/* Deviatoric elastic stress at hoop stretch lam: tau_rr = -2D/3, tau_tt = D/3. */
static inline void hb_newtonian_stress(double lam, const double *p, double out[2]) {
  const double d = hb_newtonian_D(lam, p);
  out[0] = -2.0 * d / 3.0;
  out[1] = d / 3.0;
}

extern const hb_model hb_model_newtonian;

#endif /* HB_MODEL_NEWTONIAN_H */
