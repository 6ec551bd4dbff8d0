/*
 * GENERATED FILE - DO NOT EDIT. Model 'yeoh'.
 * Generator: hyperbubble derive 0.1.0 (python3 -m derive), sympy 1.11.1
 * Spec:      derive/models/yeoh.toml
 * Spec hash: sha256 65d55fc05b1e0e7b9d5f1c271ae500e70a39f917b6b5562c27362b0e2b3493ef
 * Law:       strain_energy = c1*(I1 - 3) + c2*(I1 - 3)**2 + c3*(I1 - 3)**3
 * E(L):      closed form
 * Verified:  max |E - E_mp|/max(|E_mp|, eta|L-1|) = 1.08e-15 (at L = 1.1001); max |dE/dL - g_mp|/max(|g_mp|, eta) = 8.82e-16 (at L = 0.00988495905)
 *            over 226 stretches in [1e-3, 1e3] within the domain, parameters at
 *            their defaults; float64 mirror of this code vs mpmath at 30+ digits.
 * Regenerate: cmake --build <build> --target regenerate
 */

#ifndef HB_MODEL_YEOH_H
#define HB_MODEL_YEOH_H

#include <math.h>

#include "hb_model.h"
#include "hb_model_support.h"

/* Three-term Yeoh solid, W = c1 (I1 - 3) + c2 (I1 - 3)^2 + c3 (I1 - 3)^3
 * Reference: Yeoh (1993), Rubber Chem. Technol. 66, 754 */

enum {
  HB_YEOH_C1 = 0,
  HB_YEOH_C2 = 1,
  HB_YEOH_C3 = 2,
  HB_YEOH_N_PARAMS = 3
};

/* Gauss-Legendre nodes on [0, 1] for the near-reference branch (derive/elastic.py) */
static const double hb_yeoh_near_x[12] = {0.009219682876640375, 0.04794137181476257, 0.11504866290284765, 0.2063410228566913, 0.3160842505009099, 0.43738329574426554, 0.5626167042557345, 0.6839157494990901, 0.7936589771433087, 0.8849513370971523, 0.9520586281852375, 0.9907803171233597};
static const double hb_yeoh_near_w[12] = {0.023587668193255914, 0.05346966299765921, 0.08003916427167311, 0.10158371336153296, 0.1167462682691774, 0.12457352290670139, 0.12457352290670139, 0.1167462682691774, 0.10158371336153296, 0.08003916427167311, 0.05346966299765921, 0.023587668193255914};

/* linear shear modulus eta, Pa */
static inline double hb_yeoh_shear_modulus_(double L, const double *p) {
  (void)L;
  const double c1 = p[0]; /* c1, Pa */
  const double r_ = 2.0*c1;
  return r_;
}

static inline double hb_yeoh_shear_modulus(const double *p) {
  return hb_yeoh_shear_modulus_(1.0, p);
}

/* T_tt - T_rr at hoop stretch lam, Pa */
static inline double hb_yeoh_D(double lam, const double *p) {
  const double c1 = p[0]; /* c1, Pa */
  const double c2 = p[1]; /* c2, Pa */
  const double c3 = p[2]; /* c3, Pa */
  const double t0 = (lam*lam*lam*lam);
  const double t1 = (1.0/t0);
  const double t2 = (lam*lam);
  const double t3 = 2.0*c2;
  const double t4 = (lam*lam*lam*lam*lam*lam);
  const double t5 = ((-3.0*t0 + 2.0*t4 + 1.0)*(-3.0*t0 + 2.0*t4 + 1.0));
  const double r_ = -2.0*c1*t1 + 2.0*c1*t2 + 8.0*c2*t0 + 12.0*c2*t1 - 12.0*c2*t2 + 6.0*c3*t5/t4 - 6.0*c3*t5/(lam*lam*lam*lam*lam*lam*lam*lam*lam*lam*lam*lam) - 2.0*t3/t2 - 2.0*t3/(lam*lam*lam*lam*lam*lam*lam*lam);
  return r_;
}

/* dE/dL = g(L) = 2 (T_tt - T_rr)/(L (L^3 - 1)), Pa */
static inline double hb_yeoh_g(double L, const double *p) {
  const double c1 = p[0]; /* c1, Pa */
  const double c2 = p[1]; /* c2, Pa */
  const double c3 = p[2]; /* c3, Pa */
  const double t0 = 2.0*(L*L) - 3.0 + (1.0/(L*L*L*L));
  const double r_ = 4.0*((L*L*L) + 1.0)*(c1 + 2.0*c2*t0 + 3.0*c3*(t0*t0))/(L*L*L*L*L);
  return r_;
}

/* d2E/dL2 = g'(L), Pa */
static inline double hb_yeoh_dg(double L, const double *p) {
  const double c1 = p[0]; /* c1, Pa */
  const double c2 = p[1]; /* c2, Pa */
  const double c3 = p[2]; /* c3, Pa */
  const double t0 = (L*L*L*L);
  const double t1 = (L*L*L*L*L*L*L);
  const double t2 = 12.0*c2;
  const double t3 = 108.0*c3;
  const double t4 = (L*L*L*L*L*L*L*L);
  const double t5 = (L*L*L*L*L*L*L*L*L*L);
  const double t6 = (L*L*L*L*L*L*L*L*L*L*L);
  const double r_ = -4.0*(-24.0*(L*L*L*L*L*L*L*L*L*L*L*L*L*L*L)*c3 + 12.0*(L*L*L*L*L*L*L*L*L*L*L*L)*c3 + 48.0*(L*L*L*L*L*L*L*L*L)*c3 + 84.0*(L*L*L*L*L*L)*c3 + 30.0*(L*L*L)*c3 + 5.0*c1*t4 + 2.0*c1*t6 + 18.0*c2*t0 - 30.0*c2*t4 - 162.0*c3*t0 + 135.0*c3*t4 + 54.0*c3*t6 + 39.0*c3 + t1*t2 - t1*t3 + t2*t5 - t2*t6 - t3*t5)/(L*L*L*L*L*L*L*L*L*L*L*L*L*L);
  return r_;
}

/* elastic term E(L), Pa: closed form (cancels near L = 1) */
static inline double hb_yeoh_E_closed(double L, const double *p) {
  const double c1 = p[0]; /* c1, Pa */
  const double c2 = p[1]; /* c2, Pa */
  const double c3 = p[2]; /* c3, Pa */
  const double t0 = (1.0/(L*L*L*L*L*L*L*L));
  const double t1 = (1.0/(L*L*L*L));
  const double t2 = (1.0/(L*L*L*L*L));
  const double t3 = (L*L*L);
  const double t4 = (1.0/(L*L));
  const double t5 = (1.0/L);
  const double r_ = 16.0*L*c2 - 144.0*L*c3 - c1*t1 - 4.0*c1*t5 + 5.0*c1 - c2*t0 + 6.0*c2*t1 - 8.0/5.0*c2*t2 - 8.0*c2*t4 + 24.0*c2*t5 - 177.0/5.0*c2 + 9.0*c3*t0 - 27.0*c3*t1 + (72.0/5.0)*c3*t2 + 16.0*c3*t3 + 72.0*c3*t4 - 108.0*c3*t5 + 48.0*c3*log(L) + (2909.0/15.0)*c3 - 16.0*c3/t3 - 8.0*c3/(L*L*L*L*L*L) - 4.0/3.0*c3/(L*L*L*L*L*L*L*L*L) - c3/(L*L*L*L*L*L*L*L*L*L*L*L);
  return r_;
}

/* E(L), Pa.  Near L = 1: E = h int_0^1 g(1 + t h) dt (Gauss-Legendre), closed form elsewhere. */
static inline double hb_yeoh_E(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    return (L - 1.0) * hb_gl_sum(hb_yeoh_g, 1.0, L - 1.0, p, 12, hb_yeoh_near_x, hb_yeoh_near_w);
  }
  return hb_yeoh_E_closed(L, p);
}

/* d(dE/dL)/d(c1, p[0]) */
static inline double hb_yeoh_g_dp0(double L, const double *p) {
  (void)p;
  const double r_ = 4.0*((L*L*L) + 1.0)/(L*L*L*L*L);
  return r_;
}

/* dE/d(c1, p[0]), closed form (cancels near L = 1) */
static inline double hb_yeoh_E_closed_dp0(double L, const double *p) {
  (void)p;
  const double r_ = 5.0 - 4.0/L - 1.0/(L*L*L*L);
  return r_;
}

/* dE/d(c1, p[0]).  Near L = 1: h int_0^1 dg/dp (1 + t h) dt, as E. */
static inline double hb_yeoh_E_dp0(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    return (L - 1.0) * hb_gl_sum(hb_yeoh_g_dp0, 1.0, L - 1.0, p, 12, hb_yeoh_near_x, hb_yeoh_near_w);
  }
  return hb_yeoh_E_closed_dp0(L, p);
}

/* d(dE/dL)/d(c2, p[1]) */
static inline double hb_yeoh_g_dp1(double L, const double *p) {
  (void)p;
  const double r_ = 8.0*((L*L*L) + 1.0)*(2.0*(L*L) - 3.0 + (1.0/(L*L*L*L)))/(L*L*L*L*L);
  return r_;
}

/* dE/d(c2, p[1]), closed form (cancels near L = 1) */
static inline double hb_yeoh_E_closed_dp1(double L, const double *p) {
  (void)p;
  const double r_ = 16.0*L - 177.0/5.0 + 24.0/L - 8.0/(L*L) + 6.0/(L*L*L*L) - (8.0/5.0)/(L*L*L*L*L) - 1.0/(L*L*L*L*L*L*L*L);
  return r_;
}

/* dE/d(c2, p[1]).  Near L = 1: h int_0^1 dg/dp (1 + t h) dt, as E. */
static inline double hb_yeoh_E_dp1(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    return (L - 1.0) * hb_gl_sum(hb_yeoh_g_dp1, 1.0, L - 1.0, p, 12, hb_yeoh_near_x, hb_yeoh_near_w);
  }
  return hb_yeoh_E_closed_dp1(L, p);
}

/* d(dE/dL)/d(c3, p[2]) */
static inline double hb_yeoh_g_dp2(double L, const double *p) {
  (void)p;
  const double r_ = 12.0*((L*L*L) + 1.0)*((2.0*(L*L) - 3.0 + (1.0/(L*L*L*L)))*(2.0*(L*L) - 3.0 + (1.0/(L*L*L*L))))/(L*L*L*L*L);
  return r_;
}

/* dE/d(c3, p[2]), closed form (cancels near L = 1) */
static inline double hb_yeoh_E_closed_dp2(double L, const double *p) {
  (void)p;
  const double t0 = (L*L*L);
  const double r_ = -144.0*L + 16.0*t0 + 48.0*log(L) + 2909.0/15.0 - 16.0/t0 - 108.0/L + 72.0/(L*L) - 27.0/(L*L*L*L) + (72.0/5.0)/(L*L*L*L*L) - 8.0/(L*L*L*L*L*L) + 9.0/(L*L*L*L*L*L*L*L) - (4.0/3.0)/(L*L*L*L*L*L*L*L*L) - 1.0/(L*L*L*L*L*L*L*L*L*L*L*L);
  return r_;
}

/* dE/d(c3, p[2]).  Near L = 1: h int_0^1 dg/dp (1 + t h) dt, as E. */
static inline double hb_yeoh_E_dp2(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    return (L - 1.0) * hb_gl_sum(hb_yeoh_g_dp2, 1.0, L - 1.0, p, 12, hb_yeoh_near_x, hb_yeoh_near_w);
  }
  return hb_yeoh_E_closed_dp2(L, p);
}

/* Inside the valid interval: model exists and E, dE/dL are finite in double precision. */
static inline int hb_yeoh_ok(double L, const double *p) {
  const double E = hb_yeoh_E(L, p), g = hb_yeoh_g(L, p);
  return isfinite(E) && isfinite(g) && fabs(E) < 1e300 && fabs(g) < 1e300;
}

static inline void hb_yeoh_domain(const double *p, double *L_min, double *L_max) {
  *L_min = hb_domain_edge(hb_yeoh_ok, p, -1.0);
  *L_max = hb_domain_edge(hb_yeoh_ok, p, +1.0);
}

static inline void hb_yeoh_elastic(double L, const double *p, hb_elastic *out) {
  out->E = hb_yeoh_E(L, p);
  out->dE_dL = hb_yeoh_g(L, p);
}

static inline void hb_yeoh_elastic_dp(double L, const double *p, double *dE_dp, double *dg_dp) {
  dE_dp[0] = hb_yeoh_E_dp0(L, p);
  dg_dp[0] = hb_yeoh_g_dp0(L, p);
  dE_dp[1] = hb_yeoh_E_dp1(L, p);
  dg_dp[1] = hb_yeoh_g_dp1(L, p);
  dE_dp[2] = hb_yeoh_E_dp2(L, p);
  dg_dp[2] = hb_yeoh_g_dp2(L, p);
}

static inline void hb_yeoh_elastic_d2(double L, const double *p, hb_elastic *out) {
  out->E = hb_yeoh_E(L, p);
  out->dE_dL = hb_yeoh_g(L, p);
  out->d2E_dL2 = hb_yeoh_dg(L, p);
}

/* Deviatoric elastic stress at hoop stretch lam: tau_rr = -2D/3, tau_tt = D/3. */
static inline void hb_yeoh_stress(double lam, const double *p, double out[2]) {
  const double d = hb_yeoh_D(lam, p);
  out[0] = -2.0 * d / 3.0;
  out[1] = d / 3.0;
}

extern const hb_model hb_model_yeoh;

#endif /* HB_MODEL_YEOH_H */
