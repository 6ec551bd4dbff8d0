/*
 * GENERATED FILE - DO NOT EDIT. Model 'arruda_boyce'.
 * Generator: hyperbubble derive 0.1.0 (python3 -m derive), sympy 1.11.1
 * Spec:      derive/models/arruda_boyce.toml
 * Spec hash: sha256 4fb6758b6bf1fc93c75f23792c17fb8763a232c684bd85b0691dba2e1b7c5c8e
 * Law:       strain_energy = mu*(I1/2 - 3/2 + (I1**2 - 9)/(20*lm**2) + (11*I1**3 - 297)/(1050*lm**4) + (19*I1**4 - 1539)/(7000*lm**6) + (519*I1**5 - 126117)/(673750*lm**8))
 * E(L):      closed form
 * Verified:  max |E - E_mp|/max(|E_mp|, eta|L-1|) = 1.59e-15 (at L = 0.8999); max |dE/dL - g_mp|/max(|g_mp|, eta) = 2.13e-15 (at L = 0.00988495905)
 *            over 226 stretches in [1e-3, 1e3] within the domain, parameters at
 *            their defaults; float64 mirror of this code vs mpmath at 30+ digits.
 * Regenerate: cmake --build <build> --target regenerate
 */

#ifndef HB_MODEL_ARRUDA_BOYCE_H
#define HB_MODEL_ARRUDA_BOYCE_H

#include <math.h>

#include "hb_model.h"
#include "hb_model_support.h"

/* Arruda-Boyce eight-chain solid, standard five-term series in I1
 * Reference: Arruda & Boyce (1993), J. Mech. Phys. Solids 41, 389 */

enum {
  HB_ARRUDA_BOYCE_SHEAR_MODULUS = 0,
  HB_ARRUDA_BOYCE_LOCKING_STRETCH = 1,
  HB_ARRUDA_BOYCE_N_PARAMS = 2
};

/* Gauss-Legendre nodes on [0, 1] for the near-reference branch (derive/elastic.py) */
static const double hb_arruda_boyce_near_x[12] = {0.009219682876640375, 0.04794137181476257, 0.11504866290284765, 0.2063410228566913, 0.3160842505009099, 0.43738329574426554, 0.5626167042557345, 0.6839157494990901, 0.7936589771433087, 0.8849513370971523, 0.9520586281852375, 0.9907803171233597};
static const double hb_arruda_boyce_near_w[12] = {0.023587668193255914, 0.05346966299765921, 0.08003916427167311, 0.10158371336153296, 0.1167462682691774, 0.12457352290670139, 0.12457352290670139, 0.1167462682691774, 0.10158371336153296, 0.08003916427167311, 0.05346966299765921, 0.023587668193255914};

/* linear shear modulus eta, Pa */
static inline double hb_arruda_boyce_shear_modulus_(double L, const double *p) {
  (void)L;
  const double mu = p[0]; /* shear_modulus, Pa */
  const double lm = p[1]; /* locking_stretch, 1 */
  const double r_ = mu*(1.0 + (3.0/5.0)/(lm*lm) + (99.0/175.0)/(lm*lm*lm*lm) + (513.0/875.0)/(lm*lm*lm*lm*lm*lm) + (42039.0/67375.0)/(lm*lm*lm*lm*lm*lm*lm*lm));
  return r_;
}

static inline double hb_arruda_boyce_shear_modulus(const double *p) {
  return hb_arruda_boyce_shear_modulus_(1.0, p);
}

/* T_tt - T_rr at hoop stretch lam, Pa */
static inline double hb_arruda_boyce_D(double lam, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double lm = p[1]; /* locking_stretch, 1 */
  const double t0 = (lm*lm*lm*lm*lm*lm*lm*lm);
  const double t1 = (lam*lam*lam*lam*lam*lam);
  const double t2 = 2.0*t1 + 1.0;
  const double r_ = (1.0/67375.0)*mu*(t1 - 1.0)*(67375.0*(lam*lam*lam*lam*lam*lam*lam*lam*lam*lam*lam*lam*lam*lam*lam*lam)*t0 + 13475.0*(lam*lam*lam*lam*lam*lam*lam*lam*lam*lam*lam*lam)*(lm*lm*lm*lm*lm*lm)*t2 + 4235.0*(lam*lam*lam*lam*lam*lam*lam*lam)*(lm*lm*lm*lm)*(t2*t2) + 1463.0*(lam*lam*lam*lam)*(lm*lm)*(t2*t2*t2) + 519.0*(t2*t2*t2*t2))/(pow(lam, 20.0)*t0);
  return r_;
}

/* dE/dL = g(L) = 2 (T_tt - T_rr)/(L (L^3 - 1)), Pa */
static inline double hb_arruda_boyce_g(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double lm = p[1]; /* locking_stretch, 1 */
  const double t0 = 2.0*(L*L) + (1.0/(L*L*L*L));
  const double r_ = (2.0/67375.0)*mu*((L*L*L) + 1.0)*(67375.0 + 13475.0*t0/(lm*lm) + 4235.0*(t0*t0)/(lm*lm*lm*lm) + 1463.0*(t0*t0*t0)/(lm*lm*lm*lm*lm*lm) + 519.0*(t0*t0*t0*t0)/(lm*lm*lm*lm*lm*lm*lm*lm))/(L*L*L*L*L);
  return r_;
}

/* d2E/dL2 = g'(L), Pa */
static inline double hb_arruda_boyce_dg(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double lm = p[1]; /* locking_stretch, 1 */
  const double t0 = pow(L, 22.0);
  const double t1 = (lm*lm*lm*lm*lm*lm*lm*lm);
  const double t2 = (L*L*L*L*L*L*L*L*L*L*L*L);
  const double t3 = (L*L*L*L*L*L*L*L*L*L*L*L*L*L*L);
  const double t4 = pow(L, 18.0);
  const double t5 = (lm*lm);
  const double t6 = (lm*lm*lm*lm);
  const double t7 = (lm*lm*lm*lm*lm*lm);
  const double t8 = 80850.0*t7;
  const double t9 = (L*L*L*L*L*L*L*L*L*L*L*L*L*L*L*L);
  const double t10 = pow(L, 19.0);
  const double r_ = -2.0/67375.0*mu*(-49824.0*pow(L, 27.0) - 46816.0*pow(L, 25.0)*t5 - 24912.0*pow(L, 24.0) - 33880.0*pow(L, 23.0)*t6 + 16940.0*pow(L, 20.0)*t6 + 67760.0*pow(L, 17.0)*t6 + 118580.0*(L*L*L*L*L*L*L*L*L*L*L*L*L*L)*t6 + 70224.0*(L*L*L*L*L*L*L*L*L*L*L*L*L)*t5 + 42350.0*(L*L*L*L*L*L*L*L*L*L*L)*t6 + 96558.0*(L*L*L*L*L*L*L*L*L*L)*t5 + 49824.0*(L*L*L*L*L*L*L*L*L) + 55055.0*(L*L*L*L*L*L*L*L)*t6 + 20482.0*(L*L*L*L*L*L*L)*t5 + 62280.0*(L*L*L*L*L*L) + 24871.0*(L*L*L*L)*t5 + 9342.0*(L*L*L) - 11704.0*t0*t5 + 134750.0*t1*t10 + 336875.0*t1*t9 + 35112.0*t10*t5 + 121275.0*t2*t7 + 112104.0*t2 + t3*t8 + 74736.0*t3 + t4*t8 + 49824.0*t4 + 87780.0*t5*t9 + 10899.0)/(t0*t1);
  return r_;
}

/* elastic term E(L), Pa: closed form (cancels near L = 1) */
static inline double hb_arruda_boyce_E_closed(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double lm = p[1]; /* locking_stretch, 1 */
  const double t0 = (L*L*L*L);
  const double t1 = (1.0/t0);
  const double t2 = (1.0/L);
  const double t3 = (1.0/(lm*lm*lm*lm*lm*lm*lm*lm));
  const double t4 = (1.0/(lm*lm*lm*lm*lm*lm));
  const double t5 = (1.0/(lm*lm*lm*lm));
  const double t6 = (1.0/(lm*lm));
  const double t7 = (1.0/(L*L*L*L*L*L*L*L));
  const double t8 = (L*L*L*L*L*L*L);
  const double t9 = (L*L*L*L*L);
  const double t10 = (1.0/t9);
  const double t11 = (L*L*L);
  const double t12 = (L*L);
  const double t13 = (1.0/t12);
  const double r_ = mu*((33216.0/67375.0)*L*t3 + (4.0/5.0)*L*t6 + (4152.0/67375.0)*t0*t3 - 114.0/875.0*t1*t4 - 1.0/2.0*t1 - 24912.0/336875.0*t10*t3 - 2.0/25.0*t10*t6 + (88.0/525.0)*t11*t5 + (152.0/875.0)*t12*t4 - 16608.0/67375.0*t13*t3 - 2.0/5.0*t13*t6 - 456.0/875.0*t2*t4 - 2.0*t2 - 3114.0/67375.0*t3*t7 + (16608.0/471625.0)*t3*t8 - 177698853.0/881938750.0*t3 + (304.0/4375.0)*t4*t9 + (304209.0/637000.0)*t4 - 228.0/6125.0*t4/t8 + (88.0/175.0)*t5*log(L) + (341.0/3150.0)*t5 - 1.0/20.0*t6*t7 - 27.0/100.0*t6 + 5.0/2.0 - 88.0/525.0*t5/t11 - 44.0/525.0*t5/(L*L*L*L*L*L) - 22.0/1575.0*t5/(L*L*L*L*L*L*L*L*L) - 114.0/4375.0*t4/(L*L*L*L*L*L*L*L*L*L) - 8304.0/741125.0*t3/(L*L*L*L*L*L*L*L*L*L*L) - 11.0/1050.0*t5/(L*L*L*L*L*L*L*L*L*L*L*L) - 38.0/11375.0*t4/(L*L*L*L*L*L*L*L*L*L*L*L*L) - 4152.0/471625.0*t3/(L*L*L*L*L*L*L*L*L*L*L*L*L*L) - 19.0/7000.0*t4/(L*L*L*L*L*L*L*L*L*L*L*L*L*L*L*L) - 1038.0/1145375.0*t3/pow(L, 17.0) - 519.0/673750.0*t3/pow(L, 20.0));
  return r_;
}

/* E(L), Pa.  Near L = 1: E = h int_0^1 g(1 + t h) dt (Gauss-Legendre), closed form elsewhere. */
static inline double hb_arruda_boyce_E(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    return (L - 1.0) * hb_gl_sum(hb_arruda_boyce_g, 1.0, L - 1.0, p, 12, hb_arruda_boyce_near_x, hb_arruda_boyce_near_w);
  }
  return hb_arruda_boyce_E_closed(L, p);
}

/* d(dE/dL)/d(shear_modulus, p[0]) */
static inline double hb_arruda_boyce_g_dp0(double L, const double *p) {
  const double lm = p[1]; /* locking_stretch, 1 */
  const double t0 = 2.0*(L*L) + (1.0/(L*L*L*L));
  const double r_ = (2.0/67375.0)*((L*L*L) + 1.0)*(67375.0 + 13475.0*t0/(lm*lm) + 4235.0*(t0*t0)/(lm*lm*lm*lm) + 1463.0*(t0*t0*t0)/(lm*lm*lm*lm*lm*lm) + 519.0*(t0*t0*t0*t0)/(lm*lm*lm*lm*lm*lm*lm*lm))/(L*L*L*L*L);
  return r_;
}

/* dE/d(shear_modulus, p[0]), closed form (cancels near L = 1) */
static inline double hb_arruda_boyce_E_closed_dp0(double L, const double *p) {
  const double lm = p[1]; /* locking_stretch, 1 */
  const double t0 = (L*L*L*L);
  const double t1 = (1.0/t0);
  const double t2 = (1.0/L);
  const double t3 = (1.0/(lm*lm*lm*lm*lm*lm*lm*lm));
  const double t4 = (1.0/(lm*lm*lm*lm*lm*lm));
  const double t5 = (1.0/(lm*lm*lm*lm));
  const double t6 = (1.0/(lm*lm));
  const double t7 = (1.0/(L*L*L*L*L*L*L*L));
  const double t8 = (L*L*L*L*L*L*L);
  const double t9 = (L*L*L*L*L);
  const double t10 = (1.0/t9);
  const double t11 = (L*L*L);
  const double t12 = (L*L);
  const double t13 = (1.0/t12);
  const double r_ = (33216.0/67375.0)*L*t3 + (4.0/5.0)*L*t6 + (4152.0/67375.0)*t0*t3 - 114.0/875.0*t1*t4 - 1.0/2.0*t1 - 24912.0/336875.0*t10*t3 - 2.0/25.0*t10*t6 + (88.0/525.0)*t11*t5 + (152.0/875.0)*t12*t4 - 16608.0/67375.0*t13*t3 - 2.0/5.0*t13*t6 - 456.0/875.0*t2*t4 - 2.0*t2 - 3114.0/67375.0*t3*t7 + (16608.0/471625.0)*t3*t8 - 177698853.0/881938750.0*t3 + (304.0/4375.0)*t4*t9 + (304209.0/637000.0)*t4 - 228.0/6125.0*t4/t8 + (88.0/175.0)*t5*log(L) + (341.0/3150.0)*t5 - 1.0/20.0*t6*t7 - 27.0/100.0*t6 + 5.0/2.0 - 88.0/525.0*t5/t11 - 44.0/525.0*t5/(L*L*L*L*L*L) - 22.0/1575.0*t5/(L*L*L*L*L*L*L*L*L) - 114.0/4375.0*t4/(L*L*L*L*L*L*L*L*L*L) - 8304.0/741125.0*t3/(L*L*L*L*L*L*L*L*L*L*L) - 11.0/1050.0*t5/(L*L*L*L*L*L*L*L*L*L*L*L) - 38.0/11375.0*t4/(L*L*L*L*L*L*L*L*L*L*L*L*L) - 4152.0/471625.0*t3/(L*L*L*L*L*L*L*L*L*L*L*L*L*L) - 19.0/7000.0*t4/(L*L*L*L*L*L*L*L*L*L*L*L*L*L*L*L) - 1038.0/1145375.0*t3/pow(L, 17.0) - 519.0/673750.0*t3/pow(L, 20.0);
  return r_;
}

/* dE/d(shear_modulus, p[0]).  Near L = 1: h int_0^1 dg/dp (1 + t h) dt, as E. */
static inline double hb_arruda_boyce_E_dp0(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    return (L - 1.0) * hb_gl_sum(hb_arruda_boyce_g_dp0, 1.0, L - 1.0, p, 12, hb_arruda_boyce_near_x, hb_arruda_boyce_near_w);
  }
  return hb_arruda_boyce_E_closed_dp0(L, p);
}

/* d(dE/dL)/d(locking_stretch, p[1]) */
static inline double hb_arruda_boyce_g_dp1(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double lm = p[1]; /* locking_stretch, 1 */
  const double t0 = 2.0*(L*L) + (1.0/(L*L*L*L));
  const double r_ = -4.0/67375.0*mu*t0*((L*L*L) + 1.0)*(13475.0 + 8470.0*t0/(lm*lm) + 4389.0*(t0*t0)/(lm*lm*lm*lm) + 2076.0*(t0*t0*t0)/(lm*lm*lm*lm*lm*lm))/((L*L*L*L*L)*(lm*lm*lm));
  return r_;
}

/* dE/d(locking_stretch, p[1]), closed form (cancels near L = 1) */
static inline double hb_arruda_boyce_E_closed_dp1(double L, const double *p) {
  const double mu = p[0]; /* shear_modulus, Pa */
  const double lm = p[1]; /* locking_stretch, 1 */
  const double t0 = (1.0/(L*L*L*L*L*L*L*L));
  const double t1 = (L*L*L*L*L);
  const double t2 = (1.0/t1);
  const double t3 = (L*L);
  const double t4 = (1.0/t3);
  const double t5 = (1.0/(lm*lm*lm*lm*lm*lm));
  const double t6 = (1.0/(lm*lm*lm*lm));
  const double t7 = (1.0/(lm*lm));
  const double t8 = (L*L*L*L*L*L*L);
  const double t9 = (L*L*L*L);
  const double t10 = (L*L*L);
  const double t11 = 138368630400.0*t7;
  const double r_ = (1.0/206373667500.0)*mu*(-813940807680.0*L*t5 - 330197868000.0*L + 76306950720.0*t0*t5 + 20637366750.0*t0 - 86040130176.0*t1*t6 - t10*t11 + 122091121152.0*t2*t5 + 33019786800.0*t2 - 215100325440.0*t3*t6 + 406970403840.0*t4*t5 + 165098934000.0*t4 - 58138629120.0*t5*t8 - 101742600960.0*t5*t9 + 332652252816.0*t5 - 591341227785.0*t6 + 161325244080.0*t6/t9 + 46092926880.0*t6/t8 - 415105891200.0*t7*log(L) - 89363073800.0*t7 + 111441780450.0 + t11/t10 + 645300976320.0*t6/L + 69184315200.0*t7/(L*L*L*L*L*L) + 11530719200.0*t7/(L*L*L*L*L*L*L*L*L) + 32265048816.0*t6/(L*L*L*L*L*L*L*L*L*L) + 18498654720.0*t5/(L*L*L*L*L*L*L*L*L*L*L) + 8648039400.0*t7/(L*L*L*L*L*L*L*L*L*L*L*L) + 4136544720.0*t6/(L*L*L*L*L*L*L*L*L*L*L*L*L) + 14534657280.0*t5/(L*L*L*L*L*L*L*L*L*L*L*L*L*L) + 3360942585.0*t6/(L*L*L*L*L*L*L*L*L*L*L*L*L*L*L*L) + 1496214720.0*t5/pow(L, 17.0) + 1271782512.0*t5/pow(L, 20.0))/(lm*lm*lm);
  return r_;
}

/* dE/d(locking_stretch, p[1]).  Near L = 1: h int_0^1 dg/dp (1 + t h) dt, as E. */
static inline double hb_arruda_boyce_E_dp1(double L, const double *p) {
  if (fabs(L - 1.0) < 0.1) {
    return (L - 1.0) * hb_gl_sum(hb_arruda_boyce_g_dp1, 1.0, L - 1.0, p, 12, hb_arruda_boyce_near_x, hb_arruda_boyce_near_w);
  }
  return hb_arruda_boyce_E_closed_dp1(L, p);
}

/* Inside the valid interval: model exists and E, dE/dL are finite in double precision. */
static inline int hb_arruda_boyce_ok(double L, const double *p) {
  const double E = hb_arruda_boyce_E(L, p), g = hb_arruda_boyce_g(L, p);
  return isfinite(E) && isfinite(g) && fabs(E) < 1e300 && fabs(g) < 1e300;
}

static inline void hb_arruda_boyce_domain(const double *p, double *L_min, double *L_max) {
  *L_min = hb_domain_edge(hb_arruda_boyce_ok, p, -1.0);
  *L_max = hb_domain_edge(hb_arruda_boyce_ok, p, +1.0);
}

static inline void hb_arruda_boyce_elastic(double L, const double *p, hb_elastic *out) {
  out->E = hb_arruda_boyce_E(L, p);
  out->dE_dL = hb_arruda_boyce_g(L, p);
}

static inline void hb_arruda_boyce_elastic_dp(double L, const double *p, double *dE_dp, double *dg_dp) {
  dE_dp[0] = hb_arruda_boyce_E_dp0(L, p);
  dg_dp[0] = hb_arruda_boyce_g_dp0(L, p);
  dE_dp[1] = hb_arruda_boyce_E_dp1(L, p);
  dg_dp[1] = hb_arruda_boyce_g_dp1(L, p);
}

static inline void hb_arruda_boyce_elastic_d2(double L, const double *p, hb_elastic *out) {
  out->E = hb_arruda_boyce_E(L, p);
  out->dE_dL = hb_arruda_boyce_g(L, p);
  out->d2E_dL2 = hb_arruda_boyce_dg(L, p);
}

/* Deviatoric elastic stress at hoop stretch lam: tau_rr = -2D/3, tau_tt = D/3. */
static inline void hb_arruda_boyce_stress(double lam, const double *p, double out[2]) {
  const double d = hb_arruda_boyce_D(lam, p);
  out[0] = -2.0 * d / 3.0;
  out[1] = d / 3.0;
}

extern const hb_model hb_model_arruda_boyce;

#endif /* HB_MODEL_ARRUDA_BOYCE_H */
