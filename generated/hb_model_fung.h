/*
 * GENERATED FILE - DO NOT EDIT. Model 'fung'.
 * Generator: hyperbubble derive 0.1.0 (python3 -m derive), sympy 1.11.1
 * Spec:      derive/models/fung.toml
 * Spec hash: sha256 980ba24522d118a22a50f2e003ce6e511e6785a1bde4543d92b7c54780cdacb4
 * Law:       strain_energy = mu*(exp(alpha*(I1 - 3)) - 1)/(2*alpha)
 * E(L):      adaptive 20-point Gauss-Legendre in s = ln(lambda) (closed_form = false in the spec)
 * Verified:  max |E - E_mp|/max(|E_mp|, eta|L-1|) = 7.20e-14 (at L = 20.9888889); max |dE/dL - g_mp|/max(|g_mp|, eta) = 1.21e-14 (at L = 17.1485264)
 *            over 226 stretches in [1e-3, 1e3] within the domain, parameters at
 *            their defaults; float64 mirror of this code vs mpmath at 30+ digits.
 * Regenerate: cmake --build <build> --target regenerate
 */

#ifndef HB_MODEL_FUNG_H
#define HB_MODEL_FUNG_H

#include <math.h>

#include "hb_model.h"
#include "hb_model_support.h"

/* Fung exponential solid, W = mu/(2 alpha) (exp(alpha (I1 - 3)) - 1)
 * Reference: Fung (1993), Biomechanics: Mechanical Properties of Living Tissues */

enum {
  HB_FUNG_SHEAR_MODULUS = 0,
  HB_FUNG_ALPHA = 1,
  HB_FUNG_N_PARAMS = 2
};

/* Gauss-Legendre nodes on [0, 1] for the near-reference branch (derive/elastic.py) */
static const double hb_fung_near_x[12] = {0.009219682876640375, 0.04794137181476257, 0.11504866290284765, 0.2063410228566913, 0.3160842505009099, 0.43738329574426554, 0.5626167042557345, 0.6839157494990901, 0.7936589771433087, 0.8849513370971523, 0.9520586281852375, 0.9907803171233597};
static const double hb_fung_near_w[12] = {0.023587668193255914, 0.05346966299765921, 0.08003916427167311, 0.10158371336153296, 0.1167462682691774, 0.12457352290670139, 0.12457352290670139, 0.1167462682691774, 0.10158371336153296, 0.08003916427167311, 0.05346966299765921, 0.023587668193255914};

/* Gauss-Legendre nodes on [0, 1] for the quadrature of E */
static const double hb_fung_quad_x[20] = {0.0034357004074525377, 0.018014036361043106, 0.04388278587433705, 0.0804415140888906, 0.1268340467699246, 0.1819731596367425, 0.24456649902458646, 0.3131469556422902, 0.38610707442917747, 0.46173673943325133, 0.5382632605667487, 0.6138929255708225, 0.6868530443577098, 0.7554335009754135, 0.8180268403632576, 0.8731659532300754, 0.9195584859111094, 0.956117214125663, 0.9819859636389568, 0.9965642995925474};
static const double hb_fung_quad_w[20] = {0.008807003569576059, 0.02030071490019347, 0.031336024167054534, 0.04163837078835238, 0.05096505990862022, 0.059097265980759206, 0.06584431922458832, 0.07104805465919102, 0.07458649323630187, 0.07637669356536292, 0.07637669356536292, 0.07458649323630187, 0.07104805465919102, 0.06584431922458832, 0.059097265980759206, 0.05096505990862022, 0.04163837078835238, 0.031336024167054534, 0.02030071490019347, 0.008807003569576059};

/* linear shear modulus eta, Pa */
static inline double hb_fung_shear_modulus_(double L, const double *p) {
  (void)L;
  const double mu = p[0]; /* shear_modulus, Pa */
  const double r_ = mu;
  return r_;
}

static inline double hb_fung_shear_modulus(const double *p) {
  return hb_fung_shear_modulus_(1.0, p);
}

/* T_tt - T_rr at hoop stretch lam, Pa */
static inline double hb_fung_D(double lam, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double t0 = (lam*lam*lam*lam);
  const double t1 = (1.0/t0);
  const double r_ = mu*t1*((lam*lam*lam*lam*lam*lam) - 1.0)*exp(alpha*t1*(t0*(2.0*(lam*lam) - 3.0) + 1.0));
  return r_;
}

/* dE/dL = g(L) = 2 (T_tt - T_rr)/(L (L^3 - 1)), Pa */
static inline double hb_fung_g(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double r_ = 2.0*mu*((L*L*L) + 1.0)*exp(alpha*(2.0*(L*L) - 3.0 + (1.0/(L*L*L*L))))/(L*L*L*L*L);
  return r_;
}

/* d2E/dL2 = g'(L), Pa */
static inline double hb_fung_dg(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double t0 = (L*L*L);
  const double t1 = (1.0/t0);
  const double t2 = (L*L);
  const double t3 = t0 + 1.0;
  const double r_ = 2.0*mu*t1*(4.0*alpha*t3*(L - 1.0/(L*L*L*L*L))/t2 - 5.0*t1*t3 + 3.0)*exp(alpha*(2.0*t2 - 3.0 + (1.0/(L*L*L*L))));
  return r_;
}

/* E(L) = int_1^L g, Pa: adaptive Gauss-Legendre in s = ln(lambda) (no closed form). */
static inline double hb_fung_E(double L, const double *p) {
  return hb_quad_log(hb_fung_g, L, p, 20, hb_fung_quad_x, hb_fung_quad_w, 0.5, 1e-10, 24);
}

/* d(dE/dL)/d(shear_modulus, p[0]) */
static inline double hb_fung_g_dp0(double L, const double *p) {
  const double alpha = p[1]; /* alpha, 1 */
  const double r_ = 2.0*((L*L*L) + 1.0)*exp(alpha*(2.0*(L*L) - 3.0 + (1.0/(L*L*L*L))))/(L*L*L*L*L);
  return r_;
}

/* dE/d(shear_modulus, p[0]) = int_1^L dg/dp, as E (the derivative under the integral); near L = 1,
 * where dg/dp cancels to rounding and the adaptive test could not be met, one fixed panel. */
static inline double hb_fung_E_dp0(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    return (L - 1.0) * hb_gl_sum(hb_fung_g_dp0, 1.0, L - 1.0, p, 12, hb_fung_near_x, hb_fung_near_w);
  }
  return hb_quad_log(hb_fung_g_dp0, L, p, 20, hb_fung_quad_x, hb_fung_quad_w, 0.5, 1e-10, 24);
}

/* d(dE/dL)/d(alpha, p[1]) */
static inline double hb_fung_g_dp1(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double t0 = 2.0*(L*L) - 3.0 + (1.0/(L*L*L*L));
  const double r_ = 2.0*mu*t0*((L*L*L) + 1.0)*exp(alpha*t0)/(L*L*L*L*L);
  return r_;
}

/* dE/d(alpha, p[1]) = int_1^L dg/dp, as E (the derivative under the integral); near L = 1,
 * where dg/dp cancels to rounding and the adaptive test could not be met, one fixed panel. */
static inline double hb_fung_E_dp1(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    return (L - 1.0) * hb_gl_sum(hb_fung_g_dp1, 1.0, L - 1.0, p, 12, hb_fung_near_x, hb_fung_near_w);
  }
  return hb_quad_log(hb_fung_g_dp1, L, p, 20, hb_fung_quad_x, hb_fung_quad_w, 0.5, 1e-10, 24);
}

/* Inside the valid interval: model exists and E, dE/dL are finite in double precision. */
static inline int hb_fung_ok(double L, const double *p) {
  const double E = hb_fung_E(L, p), g = hb_fung_g(L, p);
  return isfinite(E) && isfinite(g) && fabs(E) < 1e300 && fabs(g) < 1e300;
}

static inline void hb_fung_domain(const double *p, double *L_min, double *L_max) {
  *L_min = hb_domain_edge(hb_fung_ok, p, -1.0);
  *L_max = hb_domain_edge(hb_fung_ok, p, +1.0);
}

static inline void hb_fung_elastic(double L, const double *p, hb_elastic *out) {
  out->E = hb_fung_E(L, p);
  out->dE_dL = hb_fung_g(L, p);
}

static inline void hb_fung_elastic_dp(double L, const double *p, double *dE_dp, double *dg_dp) {
  dE_dp[0] = hb_fung_E_dp0(L, p);
  dg_dp[0] = hb_fung_g_dp0(L, p);
  dE_dp[1] = hb_fung_E_dp1(L, p);
  dg_dp[1] = hb_fung_g_dp1(L, p);
}

static inline void hb_fung_elastic_d2(double L, const double *p, hb_elastic *out) {
  out->E = hb_fung_E(L, p);
  out->dE_dL = hb_fung_g(L, p);
  out->d2E_dL2 = hb_fung_dg(L, p);
}

/* Deviatoric elastic stress at hoop stretch lam: tau_rr = -2D/3, tau_tt = D/3. */
static inline void hb_fung_stress(double lam, const double *p, double out[2]) {
  const double d = hb_fung_D(lam, p);
  out[0] = -2.0 * d / 3.0;
  out[1] = d / 3.0;
}

extern const hb_model hb_model_fung;

#endif /* HB_MODEL_FUNG_H */
