/*
 * GENERATED FILE - DO NOT EDIT. Pointwise partial derivatives of the thermal gas model.
 * Generator: hyperbubble derive scene_thermal_jac 0.1.0 (python3 -m derive.scene_thermal_jac), sympy 1.11.1
 * Equations: docs/thermal.md (T1)-(T3), (T5), as src/lib/hb_thermal.c (dry gas, cold-liquid wall)
 * Regenerate: python3 -m derive.scene_thermal_jac   (check: python3 -m derive.scene_thermal_jac --check)
 */
/* clang-format off */
#ifndef HB_THERMAL_JAC_PT_H
#define HB_THERMAL_JAC_PT_H

#include <math.h>

/* x = R/R0 > 0, v = Rdot/U, p = p_B/p0 > 0, s = phi'(1), phi at the node (1 + 2 ka phi > 0),
 * fp = phi'(y), lap = phi'' + 2 phi'/y (3 phi'' at the centre), y the node, g = gamma,
 * chi = K(T_inf) T_inf/(R0 U p0), K/K(T_inf) = ka theta + kb (derive/scene_thermal_jac.py) */

/* dp/dtau (T1) and its partials: out[0] the value; 1: d/dx, 2: d/dv, 3: d/dp, 4: d/ds */
static inline void hb_thermal_pt_wall(double x, double v, double p, double s, double g, double chi, double out[5]) {
  const double t0 = g*p;
  const double t1 = -t0*v;
  const double t2 = (1.0/x);
  const double t3 = chi*(g - 1.0);
  const double t4 = s*t2*t3;
  const double t5 = 3.0*t2;
  const double t6 = 3.0/(x*x);
  out[0] = t5*(t1 + t4);
  out[1] = -t6*(t1 + 2.0*t4); /* d/dx */
  out[2] = -t0*t5; /* d/dv */
  out[3] = -g*t5*v; /* d/dp */
  out[4] = t3*t6; /* d/ds */
}

/* dphi_j/dtau (T3) at a node and its partials: out[0] the value; 1: d/dx, 2: d/dv, 3: d/dp, 4: d/dphi, 5: d/dfp, 6: d/dlap, 7: d/ds */
static inline void hb_thermal_pt_node(double x, double v, double p, double phi, double fp, double lap, double s, double y,
                                      double g, double chi, double ka, double kb, double out[8]) {
  const double t0 = (1.0/x);
  const double t1 = g - 1.0;
  const double t2 = chi*t0;
  const double t3 = t1*t2;
  const double t4 = fp*t3;
  const double t5 = g*p*v;
  const double t6 = s*t3;
  const double t7 = (1.0/g);
  const double t8 = (1.0/p);
  const double t9 = t7*t8;
  const double t10 = t9*(t4 - y*(-t5 + t6));
  const double t11 = fp*(-t10 + v*y);
  const double t12 = -3.0*t5;
  const double t13 = lap*t2;
  const double t14 = t12 + t13 + 3.0*t6;
  const double t15 = 2.0*phi;
  const double t16 = sqrt(ka*t15 + 1.0);
  const double t17 = (1.0/(t16 + 1.0));
  const double t18 = t15*t17 + 1.0;
  const double t19 = ka*t18;
  const double t20 = t1*t18*(kb + t19);
  const double t21 = t20*t9;
  const double t22 = t11 + t14*t21;
  const double t23 = (1.0/(x*x));
  const double t24 = 3.0*t20;
  const double t25 = t1*t9;
  const double t26 = chi*t23;
  out[0] = t0*t22;
  out[1] = t23*(chi*fp*t0*t1*t7*t8*(fp - s*y) - t11 - t21*(t12 + 2.0*t13 + 6.0*t6)); /* d/dx */
  out[2] = -t0*t24; /* d/dv */
  out[3] = -t0*t8*(t22 + t24*v); /* d/dp */
  out[4] = -2.0*t0*t14*t17*t25*(kb + 2.0*t19)*(ka*phi*t17/t16 - 1.0); /* d/dphi */
  out[5] = t0*(-t10 - t4*t9 + v*y); /* d/dfp */
  out[6] = t21*t26; /* d/dlap */
  out[7] = t25*t26*(fp*y + t24); /* d/ds */
}

#endif /* HB_THERMAL_JAC_PT_H */
