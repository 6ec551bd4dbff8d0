/*
 * GENERATED FILE - DO NOT EDIT. Model 'ogden'.
 * Generator: hyperbubble derive 0.1.0 (python3 -m derive), sympy 1.11.1
 * Spec:      derive/models/ogden.toml
 * Spec hash: sha256 cb97dec896e4eb8778a3fb3e9ec4ad143585362ce18b2ac8f1c2bb8614a23dd7
 * Law:       stretch_energy = 2*mu*(l1**alpha + l2**alpha + l3**alpha - 3)/alpha**2
 * E(L):      adaptive 20-point Gauss-Legendre in s = ln(lambda) (closed_form = false in the spec)
 * Verified:  max |E - E_mp|/max(|E_mp|, eta|L-1|) = 4.38e-15 (at L = 0.0065173396); max |dE/dL - g_mp|/max(|g_mp|, eta) = 4.43e-16 (at L = 1.1097525)
 *            over 226 stretches in [1e-3, 1e3] within the domain, parameters at
 *            their defaults; float64 mirror of this code vs mpmath at 30+ digits.
 * Regenerate: cmake --build <build> --target regenerate
 */

#ifndef HB_MODEL_OGDEN_H
#define HB_MODEL_OGDEN_H

#include <math.h>

#include "hb_model.h"
#include "hb_model_support.h"

/* One-term Ogden solid, W = 2 mu/alpha^2 (l1^alpha + l2^alpha + l3^alpha - 3)
 * Reference: Ogden (1972), Proc. R. Soc. Lond. A 326, 565 */

enum {
  HB_OGDEN_SHEAR_MODULUS = 0,
  HB_OGDEN_ALPHA = 1,
  HB_OGDEN_N_PARAMS = 2
};

/* Gauss-Legendre nodes on [0, 1] for the near-reference branch (derive/elastic.py) */
static const double hb_ogden_near_x[12] = {0.009219682876640375, 0.04794137181476257, 0.11504866290284765, 0.2063410228566913, 0.3160842505009099, 0.43738329574426554, 0.5626167042557345, 0.6839157494990901, 0.7936589771433087, 0.8849513370971523, 0.9520586281852375, 0.9907803171233597};
static const double hb_ogden_near_w[12] = {0.023587668193255914, 0.05346966299765921, 0.08003916427167311, 0.10158371336153296, 0.1167462682691774, 0.12457352290670139, 0.12457352290670139, 0.1167462682691774, 0.10158371336153296, 0.08003916427167311, 0.05346966299765921, 0.023587668193255914};

/* Gauss-Legendre nodes on [0, 1] for the quadrature of E */
static const double hb_ogden_quad_x[20] = {0.0034357004074525377, 0.018014036361043106, 0.04388278587433705, 0.0804415140888906, 0.1268340467699246, 0.1819731596367425, 0.24456649902458646, 0.3131469556422902, 0.38610707442917747, 0.46173673943325133, 0.5382632605667487, 0.6138929255708225, 0.6868530443577098, 0.7554335009754135, 0.8180268403632576, 0.8731659532300754, 0.9195584859111094, 0.956117214125663, 0.9819859636389568, 0.9965642995925474};
static const double hb_ogden_quad_w[20] = {0.008807003569576059, 0.02030071490019347, 0.031336024167054534, 0.04163837078835238, 0.05096505990862022, 0.059097265980759206, 0.06584431922458832, 0.07104805465919102, 0.07458649323630187, 0.07637669356536292, 0.07637669356536292, 0.07458649323630187, 0.07104805465919102, 0.06584431922458832, 0.059097265980759206, 0.05096505990862022, 0.04163837078835238, 0.031336024167054534, 0.02030071490019347, 0.008807003569576059};

/* linear shear modulus eta, Pa */
static inline double hb_ogden_shear_modulus_(double L, const double *p) {
  (void)L;
  const double mu = p[0]; /* shear_modulus, Pa */
  const double r_ = mu;
  return r_;
}

static inline double hb_ogden_shear_modulus(const double *p) {
  return hb_ogden_shear_modulus_(1.0, p);
}

/* T_tt - T_rr at hoop stretch lam, Pa */
static inline double hb_ogden_D(double lam, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double r_ = 2.0*pow(lam, -2.0*alpha)*mu*(pow(lam, 3.0*alpha) - 1.0)/alpha;
  return r_;
}

/* d(T_tt - T_rr)/dlam */
static inline double hb_ogden_dD(double lam, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double r_ = 2.0*mu*(3.0*pow(lam, alpha) - 2.0*pow(lam, -2.0*alpha)*(pow(lam, 3.0*alpha) - 1.0))/lam;
  return r_;
}

/* d2(T_tt - T_rr)/dlam2 */
static inline double hb_ogden_d2D(double lam, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double t0 = 3.0*pow(lam, alpha);
  const double t1 = pow(lam, -2.0*alpha);
  const double t2 = pow(lam, 3.0*alpha) - 1.0;
  const double r_ = 2.0*mu*(-alpha*t0 + 4.0*alpha*t1*t2 - t0 + 2.0*t1*t2)/(lam*lam);
  return r_;
}

/* 2 (T_tt - T_rr)/(L (L^3 - 1)); 0/0 at L = 1 */
static inline double hb_ogden_g_direct(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double r_ = 4.0*pow(L, -2.0*alpha)*mu*(pow(L, 3.0*alpha) - 1.0)/(L*alpha*((L*L*L) - 1.0));
  return r_;
}

/* derivative of g_direct */
static inline double hb_ogden_dg_direct(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double t0 = (1.0/((L*L*L) - 1.0));
  const double t1 = (1.0/(L*L));
  const double t2 = pow(L, -2.0*alpha)*(pow(L, 3.0*alpha) - 1.0);
  const double t3 = t1*t2;
  const double t4 = (1.0/alpha);
  const double r_ = 4.0*mu*t0*(-3.0*L*t0*t2*t4 + 3.0*pow(L, alpha)*t1 - t3*t4 - 2.0*t3);
  return r_;
}

/* dE/dL = g(L).  Near L = 1: D/(L-1) = int_0^1 D'(1 + t h) dt, no cancellation. */
static inline double hb_ogden_g(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    const double q = hb_gl_sum(hb_ogden_dD, 1.0, L - 1.0, p, 12, hb_ogden_near_x, hb_ogden_near_w);
    return 2.0 * q / (L * (L * L + L + 1.0));
  }
  return hb_ogden_g_direct(L, p);
}

/* d2E/dL2 = g'(L); near L = 1 from q = int_0^1 D'(1+th) dt and q' = int_0^1 t D''(1+th) dt. */
static inline double hb_ogden_dg(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    const double h = L - 1.0;
    double q = 0.0, qp = 0.0;
    for (int i = 0; i < 12; i++) {
      const double x = 1.0 + hb_ogden_near_x[i] * h;
      q += hb_ogden_near_w[i] * hb_ogden_dD(x, p);
      qp += hb_ogden_near_w[i] * hb_ogden_near_x[i] * hb_ogden_d2D(x, p);
    }
    const double c = L * (L * L + L + 1.0), dc = 3.0 * L * L + 2.0 * L + 1.0;
    return 2.0 * qp / c - 2.0 * q * dc / (c * c);
  }
  return hb_ogden_dg_direct(L, p);
}

/* E(L) = int_1^L g, Pa: adaptive Gauss-Legendre in s = ln(lambda) (no closed form). */
static inline double hb_ogden_E(double L, const double *p) {
  return hb_quad_log(hb_ogden_g, L, p, 20, hb_ogden_quad_x, hb_ogden_quad_w, 0.5, 1e-10, 24);
}

/* d2(T_tt - T_rr)/dlam d(shear_modulus, p[0]) */
static inline double hb_ogden_dD_dp0(double lam, const double *p) {
  const double alpha = p[1]; /* alpha, 1 */
  const double r_ = 2.0*(3.0*pow(lam, alpha) - 2.0*pow(lam, -2.0*alpha)*(pow(lam, 3.0*alpha) - 1.0))/lam;
  return r_;
}

/* d g_direct/d(shear_modulus, p[0]); 0/0 at L = 1 */
static inline double hb_ogden_g_direct_dp0(double L, const double *p) {
  const double alpha = p[1]; /* alpha, 1 */
  const double r_ = 4.0*pow(L, -2.0*alpha)*(pow(L, 3.0*alpha) - 1.0)/(L*alpha*((L*L*L) - 1.0));
  return r_;
}

/* d g/d(shear_modulus, p[0]): near L = 1 from int_0^1 dD'/dp (1 + t h) dt, as g. */
static inline double hb_ogden_g_dp0(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    const double q = hb_gl_sum(hb_ogden_dD_dp0, 1.0, L - 1.0, p, 12, hb_ogden_near_x, hb_ogden_near_w);
    return 2.0 * q / (L * (L * L + L + 1.0));
  }
  return hb_ogden_g_direct_dp0(L, p);
}

/* dE/d(shear_modulus, p[0]) = int_1^L dg/dp, as E (the derivative under the integral); near L = 1,
 * where dg/dp cancels to rounding and the adaptive test could not be met, one fixed panel. */
static inline double hb_ogden_E_dp0(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    return (L - 1.0) * hb_gl_sum(hb_ogden_g_dp0, 1.0, L - 1.0, p, 12, hb_ogden_near_x, hb_ogden_near_w);
  }
  return hb_quad_log(hb_ogden_g_dp0, L, p, 20, hb_ogden_quad_x, hb_ogden_quad_w, 0.5, 1e-10, 24);
}

/* d2(T_tt - T_rr)/dlam d(alpha, p[1]) */
static inline double hb_ogden_dD_dp1(double lam, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double r_ = 2.0*mu*(-3.0*pow(lam, alpha) + 4.0*pow(lam, -2.0*alpha)*(pow(lam, 3.0*alpha) - 1.0))*log(lam)/lam;
  return r_;
}

/* d g_direct/d(alpha, p[1]); 0/0 at L = 1 */
static inline double hb_ogden_g_direct_dp1(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double alpha = p[1]; /* alpha, 1 */
  const double t0 = (1.0/alpha);
  const double t1 = log(L);
  const double t2 = pow(L, -2.0*alpha)*(pow(L, 3.0*alpha) - 1.0);
  const double r_ = 4.0*mu*t0*(3.0*pow(L, alpha)*t1 - t0*t2 - 2.0*t1*t2)/(L*((L*L*L) - 1.0));
  return r_;
}

/* d g/d(alpha, p[1]): near L = 1 from int_0^1 dD'/dp (1 + t h) dt, as g. */
static inline double hb_ogden_g_dp1(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    const double q = hb_gl_sum(hb_ogden_dD_dp1, 1.0, L - 1.0, p, 12, hb_ogden_near_x, hb_ogden_near_w);
    return 2.0 * q / (L * (L * L + L + 1.0));
  }
  return hb_ogden_g_direct_dp1(L, p);
}

/* dE/d(alpha, p[1]) = int_1^L dg/dp, as E (the derivative under the integral); near L = 1,
 * where dg/dp cancels to rounding and the adaptive test could not be met, one fixed panel. */
static inline double hb_ogden_E_dp1(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    return (L - 1.0) * hb_gl_sum(hb_ogden_g_dp1, 1.0, L - 1.0, p, 12, hb_ogden_near_x, hb_ogden_near_w);
  }
  return hb_quad_log(hb_ogden_g_dp1, L, p, 20, hb_ogden_quad_x, hb_ogden_quad_w, 0.5, 1e-10, 24);
}

/* Inside the valid interval: model exists and E, dE/dL are finite in double precision. */
static inline int hb_ogden_ok(double L, const double *p) {
  const double E = hb_ogden_E(L, p), g = hb_ogden_g(L, p);
  return isfinite(E) && isfinite(g) && fabs(E) < 1e300 && fabs(g) < 1e300;
}

static inline void hb_ogden_domain(const double *p, double *L_min, double *L_max) {
  *L_min = hb_domain_edge(hb_ogden_ok, p, -1.0);
  *L_max = hb_domain_edge(hb_ogden_ok, p, +1.0);
}

static inline void hb_ogden_elastic(double L, const double *p, hb_elastic *out) {
  out->E = hb_ogden_E(L, p);
  out->dE_dL = hb_ogden_g(L, p);
}

static inline void hb_ogden_elastic_dp(double L, const double *p, double *dE_dp, double *dg_dp) {
  dE_dp[0] = hb_ogden_E_dp0(L, p);
  dg_dp[0] = hb_ogden_g_dp0(L, p);
  dE_dp[1] = hb_ogden_E_dp1(L, p);
  dg_dp[1] = hb_ogden_g_dp1(L, p);
}

static inline void hb_ogden_elastic_d2(double L, const double *p, hb_elastic *out) {
  out->E = hb_ogden_E(L, p);
  out->dE_dL = hb_ogden_g(L, p);
  out->d2E_dL2 = hb_ogden_dg(L, p);
}

/* Deviatoric elastic stress at hoop stretch lam: tau_rr = -2D/3, tau_tt = D/3. */
static inline void hb_ogden_stress(double lam, const double *p, double out[2]) {
  const double d = hb_ogden_D(lam, p);
  out[0] = -2.0 * d / 3.0;
  out[1] = d / 3.0;
}

extern const hb_model hb_model_ogden;

#endif /* HB_MODEL_OGDEN_H */
