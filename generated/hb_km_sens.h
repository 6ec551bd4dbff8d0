/*
 * GENERATED FILE - DO NOT EDIT. Partial derivatives of the bubble-wall equation.
 * Generator: hyperbubble derive scene_sens 0.1.0 (python3 -m derive.scene_sens), sympy 1.11.1
 * Equation:  derive/scene_rhs.py km_lhs_rhs (RP 2.17 / KM 2.19-2.20 with errata), as src/lib/hb_equations.c
 * Regenerate: python3 -m derive.scene_sens   (check: python3 -m derive.scene_sens --check)
 */
/* clang-format off */
#ifndef HB_KM_SENS_H
#define HB_KM_SENS_H

#include <math.h>

/* out[HB_KS_F] = Rddot_h = rhs/lhs; out[HB_KS_<q>] = its partial derivative with respect to q */
enum {
  HB_KS_F = 0,
  HB_KS_X = 1,
  HB_KS_V = 2,
  HB_KS_IC = 3,
  HB_KS_MU = 4,
  HB_KS_S = 5,
  HB_KS_PV = 6,
  HB_KS_PG = 7,
  HB_KS_K3 = 8,
  HB_KS_E = 9,
  HB_KS_DE = 10,
  HB_KS_PINF = 11,
  HB_KS_DPINF = 12,
  HB_KS_N = 13
};

/* Groups, in the order of g[]: ic = U/c, mu = mu/(rho U R0), S = S/(p0 R0), pv = p_v/p0,
 * pG = p_G0/p0, k3 = 3k.  E, dE: E(x)/p0 and (dE/dL)(x)/p0; pinf, dpinf: p_inf/p0 and its
 * tau-derivative.  x > 0 inside the model's domain (the caller checks, as hb_rhs does). */
static inline void hb_km_sens(double x, double v, const double g[6], double E, double dE,
                              double pinf, double dpinf, double out[HB_KS_N]) {
  const double ic = g[0];
  const double mu = g[1];
  const double S = g[2];
  const double pv = g[3];
  const double pG = g[4];
  const double k3 = g[5];
  const double t0 = 4.0*mu;
  const double t1 = ic*v;
  const double t2 = t1 - 1.0;
  const double t3 = (v*v);
  const double t4 = t1 - 3.0;
  const double t5 = t1 + 1.0;
  const double t6 = pow(x, -k3);
  const double t7 = pG*t6;
  const double t8 = (1.0/x);
  const double t9 = 2.0*t8;
  const double t10 = t8*v;
  const double t11 = S*t9 + t0*t10;
  const double t12 = E + pinf - pv + t11 - t7;
  const double t13 = (1.0/(x*x));
  const double t14 = 2.0*S*t13;
  const double t15 = k3*t7;
  const double t16 = dE*v + dpinf - t0*t13*t3 + t10*t15 - t14*v;
  const double t17 = ic*t16;
  const double t18 = -t15;
  const double t19 = 4.0*t8;
  const double t20 = 8.0*mu;
  const double t21 = ic*x;
  const double t22 = -t21;
  const double t23 = log(x);
  const double t24 = -t5;
  const double lhs = ic*t0 - t2*x;
  const double F = (-t12*t5 - t17*x + (1.0/2.0)*t3*t4) / lhs;
  out[HB_KS_F] = F;
  out[HB_KS_X] = ((-t1*t8*(S*t19 - (k3*k3)*t7 + t10*t20 + t18) - t17 + t5*t8*(t11 + t18)) - F * (-t2)) / lhs;
  out[HB_KS_V] = ((-ic*t12 + (1.0/2.0)*ic*t3 - t0*t5*t8 + t21*(-dE + t13*t20*v + t14 - t15*t8) + t4*v) - F * (t22)) / lhs;
  out[HB_KS_IC] = ((-t12*v - t16*x + (1.0/2.0)*(v*v*v)) - F * (t0 - v*x)) / lhs;
  out[HB_KS_MU] = ((-t19*v) - F * (4.0*ic)) / lhs;
  out[HB_KS_S] = (-t9) / lhs;
  out[HB_KS_PV] = (t5) / lhs;
  out[HB_KS_PG] = (t6*(-k3*t1 + t5)) / lhs;
  out[HB_KS_K3] = (t7*(t1*(k3*t23 - 1.0) - t23*t5)) / lhs;
  out[HB_KS_E] = (t24) / lhs;
  out[HB_KS_DE] = (-t1*x) / lhs;
  out[HB_KS_PINF] = (t24) / lhs;
  out[HB_KS_DPINF] = (t22) / lhs;
}

#endif /* HB_KM_SENS_H */
