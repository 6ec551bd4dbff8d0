/*
 * GENERATED FILE - DO NOT EDIT. Model 'gent'.
 * Generator: hyperbubble derive 0.1.0 (python3 -m derive), sympy 1.11.1
 * Spec:      derive/models/gent.toml
 * Spec hash: sha256 539084229dccd9b5cf65324d4d49f27e33b4ba5ad61e8b316855dbe84fcd7ec1
 * Law:       strain_energy = -Jm*mu*log(1 - (I1 - 3)/Jm)/2
 * E(L):      adaptive 20-point Gauss-Legendre in s = ln(lambda) (closed_form = false in the spec)
 * Verified:  max |E - E_mp|/max(|E_mp|, eta|L-1|) = 3.58e-15 (at L = 0.54737782); max |dE/dL - g_mp|/max(|g_mp|, eta) = 1.28e-15 (at L = 2.49723459)
 *            over 226 stretches in [1e-3, 1e3] within the domain, parameters at
 *            their defaults; float64 mirror of this code vs mpmath at 30+ digits.
 * Regenerate: cmake --build <build> --target regenerate
 */

#ifndef HB_MODEL_GENT_H
#define HB_MODEL_GENT_H

#include <math.h>

#include "hb_model.h"
#include "hb_model_support.h"

/* Gent limiting-chain-extensibility solid, W = -(mu Jm/2) ln(1 - (I1 - 3)/Jm)
 * Reference: Gent (1996), Rubber Chem. Technol. 69, 59 */

enum {
  HB_GENT_SHEAR_MODULUS = 0,
  HB_GENT_LOCKING_INVARIANT = 1,
  HB_GENT_N_PARAMS = 2
};

/* Gauss-Legendre nodes on [0, 1] for the near-reference branch (derive/elastic.py) */
static const double hb_gent_near_x[12] = {0.009219682876640375, 0.04794137181476257, 0.11504866290284765, 0.2063410228566913, 0.3160842505009099, 0.43738329574426554, 0.5626167042557345, 0.6839157494990901, 0.7936589771433087, 0.8849513370971523, 0.9520586281852375, 0.9907803171233597};
static const double hb_gent_near_w[12] = {0.023587668193255914, 0.05346966299765921, 0.08003916427167311, 0.10158371336153296, 0.1167462682691774, 0.12457352290670139, 0.12457352290670139, 0.1167462682691774, 0.10158371336153296, 0.08003916427167311, 0.05346966299765921, 0.023587668193255914};

/* Gauss-Legendre nodes on [0, 1] for the quadrature of E */
static const double hb_gent_quad_x[20] = {0.0034357004074525377, 0.018014036361043106, 0.04388278587433705, 0.0804415140888906, 0.1268340467699246, 0.1819731596367425, 0.24456649902458646, 0.3131469556422902, 0.38610707442917747, 0.46173673943325133, 0.5382632605667487, 0.6138929255708225, 0.6868530443577098, 0.7554335009754135, 0.8180268403632576, 0.8731659532300754, 0.9195584859111094, 0.956117214125663, 0.9819859636389568, 0.9965642995925474};
static const double hb_gent_quad_w[20] = {0.008807003569576059, 0.02030071490019347, 0.031336024167054534, 0.04163837078835238, 0.05096505990862022, 0.059097265980759206, 0.06584431922458832, 0.07104805465919102, 0.07458649323630187, 0.07637669356536292, 0.07637669356536292, 0.07458649323630187, 0.07104805465919102, 0.06584431922458832, 0.059097265980759206, 0.05096505990862022, 0.04163837078835238, 0.031336024167054534, 0.02030071490019347, 0.008807003569576059};

/* linear shear modulus eta, Pa */
static inline double hb_gent_shear_modulus_(double L, const double *p) {
  (void)L;
  const double mu = p[0]; /* shear_modulus, Pa */
  const double r_ = mu;
  return r_;
}

static inline double hb_gent_shear_modulus(const double *p) {
  return hb_gent_shear_modulus_(1.0, p);
}

/* T_tt - T_rr at hoop stretch lam, Pa */
static inline double hb_gent_D(double lam, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double Jm = p[1]; /* locking_invariant, 1 */
  const double t0 = (lam*lam*lam*lam);
  const double r_ = -Jm*mu*((lam*lam*lam*lam*lam*lam) - 1.0)/(-Jm*t0 + t0*(2.0*(lam*lam) - 3.0) + 1.0);
  return r_;
}

/* dE/dL = g(L) = 2 (T_tt - T_rr)/(L (L^3 - 1)), Pa */
static inline double hb_gent_g(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double Jm = p[1]; /* locking_invariant, 1 */
  const double r_ = 2.0*mu*((L*L*L) + 1.0)/((L*L*L*L*L)*(1.0 - (2.0*(L*L) - 3.0 + (1.0/(L*L*L*L)))/Jm));
  return r_;
}

/* d2E/dL2 = g'(L), Pa */
static inline double hb_gent_dg(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double Jm = p[1]; /* locking_invariant, 1 */
  const double t0 = (L*L*L*L);
  const double t1 = (L*L*L*L*L*L);
  const double t2 = Jm*t0;
  const double t3 = (L*L*L*L*L*L*L);
  const double t4 = 2.0*Jm;
  const double r_ = -mu*t4*(-8.0*(L*L*L*L*L*L*L*L*L) + 2.0*(L*L*L) + 15.0*t0 - 14.0*t1 + 5.0*t2 + t3*t4 + 6.0*t3 - 1.0)/((L*L)*((3.0*t0 - 2.0*t1 + t2 - 1.0)*(3.0*t0 - 2.0*t1 + t2 - 1.0)));
  return r_;
}

/* E(L) = int_1^L g, Pa: adaptive Gauss-Legendre in s = ln(lambda) (no closed form). */
static inline double hb_gent_E(double L, const double *p) {
  return hb_quad_log(hb_gent_g, L, p, 20, hb_gent_quad_x, hb_gent_quad_w, 0.5, 1e-10, 24);
}

/* d(dE/dL)/d(shear_modulus, p[0]) */
static inline double hb_gent_g_dp0(double L, const double *p) {
  const double Jm = p[1]; /* locking_invariant, 1 */
  const double r_ = 2.0*((L*L*L) + 1.0)/((L*L*L*L*L)*(1.0 - (2.0*(L*L) - 3.0 + (1.0/(L*L*L*L)))/Jm));
  return r_;
}

/* dE/d(shear_modulus, p[0]) = int_1^L dg/dp, as E (the derivative under the integral); near L = 1,
 * where dg/dp cancels to rounding and the adaptive test could not be met, one fixed panel. */
static inline double hb_gent_E_dp0(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    return (L - 1.0) * hb_gl_sum(hb_gent_g_dp0, 1.0, L - 1.0, p, 12, hb_gent_near_x, hb_gent_near_w);
  }
  return hb_quad_log(hb_gent_g_dp0, L, p, 20, hb_gent_quad_x, hb_gent_quad_w, 0.5, 1e-10, 24);
}

/* d(dE/dL)/d(locking_invariant, p[1]) */
static inline double hb_gent_g_dp1(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double Jm = p[1]; /* locking_invariant, 1 */
  const double t0 = 2.0*(L*L) - 3.0 + (1.0/(L*L*L*L));
  const double r_ = -2.0*mu*t0*((L*L*L) + 1.0)/((Jm*Jm)*(L*L*L*L*L)*((1.0 - t0/Jm)*(1.0 - t0/Jm)));
  return r_;
}

/* dE/d(locking_invariant, p[1]) = int_1^L dg/dp, as E (the derivative under the integral); near L = 1,
 * where dg/dp cancels to rounding and the adaptive test could not be met, one fixed panel. */
static inline double hb_gent_E_dp1(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    return (L - 1.0) * hb_gl_sum(hb_gent_g_dp1, 1.0, L - 1.0, p, 12, hb_gent_near_x, hb_gent_near_w);
  }
  return hb_quad_log(hb_gent_g_dp1, L, p, 20, hb_gent_quad_x, hb_gent_quad_w, 0.5, 1e-10, 24);
}

/* domain margin, > 0 where the model exists: I1 - 3 < Jm */
static inline double hb_gent_margin(double L, const double *p) {
  const double Jm = p[1]; /* locking_invariant, 1 */
  const double r_ = Jm - 2.0*(L*L) + 3.0 - 1.0/(L*L*L*L);
  return r_;
}

/* Inside the valid interval: model exists and E, dE/dL are finite in double precision. */
static inline int hb_gent_ok(double L, const double *p) {
  if (!(hb_gent_margin(L, p) > 0.0)) {
    return 0;
  }
  const double E = hb_gent_E(L, p), g = hb_gent_g(L, p);
  return isfinite(E) && isfinite(g) && fabs(E) < 1e300 && fabs(g) < 1e300;
}

static inline void hb_gent_domain(const double *p, double *L_min, double *L_max) {
  *L_min = hb_domain_edge(hb_gent_ok, p, -1.0);
  *L_max = hb_domain_edge(hb_gent_ok, p, +1.0);
}

static inline void hb_gent_elastic(double L, const double *p, hb_elastic *out) {
  out->E = hb_gent_E(L, p);
  out->dE_dL = hb_gent_g(L, p);
}

static inline void hb_gent_elastic_dp(double L, const double *p, double *dE_dp, double *dg_dp) {
  dE_dp[0] = hb_gent_E_dp0(L, p);
  dg_dp[0] = hb_gent_g_dp0(L, p);
  dE_dp[1] = hb_gent_E_dp1(L, p);
  dg_dp[1] = hb_gent_g_dp1(L, p);
}

static inline void hb_gent_elastic_d2(double L, const double *p, hb_elastic *out) {
  out->E = hb_gent_E(L, p);
  out->dE_dL = hb_gent_g(L, p);
  out->d2E_dL2 = hb_gent_dg(L, p);
}

/* Deviatoric elastic stress at hoop stretch lam: tau_rr = -2D/3, tau_tt = D/3. */
static inline void hb_gent_stress(double lam, const double *p, double out[2]) {
  const double d = hb_gent_D(lam, p);
  out[0] = -2.0 * d / 3.0;
  out[1] = d / 3.0;
}

extern const hb_model hb_model_gent;

#endif /* HB_MODEL_GENT_H */
