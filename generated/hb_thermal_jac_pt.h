/*
 * GENERATED FILE - DO NOT EDIT. Pointwise partial derivatives of the thermal gas model.
 * Generator: hyperbubble derive scene_thermal_jac 0.1.0 (python3 -m derive.scene_thermal_jac), sympy 1.11.1
 * Equations: docs/thermal.md (T1)-(T3), (T5), (V1)-(V4), (M1)-(M3), as src/lib/hb_thermal.c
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

/* with vapour, cold wall: dp/dtau (V1) of the wall gradients s = phi'(1), sk = k'(1), k_w and f_0 = K_mix/K_gas there: out[0] the value, out[1 ..] its partials */
static inline void hb_thermal_pt_vwall(double x, double v, double p, double s, double sk, double kw, double f0, double g,
                                       double chi, double dl, double rv, double out[8]) {
  const double t0 = g*p;
  const double t1 = t0*v;
  const double t2 = (1.0/x);
  const double t3 = g - 1.0;
  const double t4 = chi*f0*t3;
  const double t5 = s*t4;
  const double t6 = t2*t5;
  const double t7 = kw - 1.0;
  const double t8 = (1.0/t7);
  const double t9 = rv - 1.0;
  const double t10 = (1.0/(kw*t9 + 1.0));
  const double t11 = dl*rv*sk*t10;
  const double t12 = t11*t8;
  const double t13 = t12*t2;
  const double t14 = t0*t13;
  const double t15 = 3.0*t2;
  const double t16 = 3.0/(x*x);
  const double t17 = t0*t16;
  out[0] = -t15*(t1 + t14 - t6); /* pd */
  out[1] = -t16*(-t1 - t14 + t2*(-t0*t11/t7 + t5) + t6); /* dpd/dx */
  out[2] = -t0*t15; /* dpd/dv */
  out[3] = -g*t15*(t13 + v); /* dpd/dp */
  out[4] = t16*t4; /* dpd/ds */
  out[5] = -dl*rv*t10*t17*t8; /* dpd/dsk */
  out[6] = t12*t17*(t10*t9 + t8); /* dpd/dkw */
  out[7] = chi*s*t16*t3; /* dpd/df0 */
}

/* with vapour: dphi_j/dtau and dk_j/dtau (V4) at a node, of pd = dp/dtau, fp = phi', lap, kp = k', lapk (as lap) and fa = (K_mix/K_gas)': out[0] dphi, out[1 .. 11] its partials, out[12] dk, out[13 .. 23] its partials (in the order x, v, p, pd, phi, k, fp, lap, kp, lapk, fa) */
static inline void hb_thermal_pt_vnode(double x, double v, double p, double pd, double phi, double k, double fp,
                                       double lap, double kp, double lapk, double fa, double y, double g,
                                       double chi, double ka, double kb, double kva, double kvb,
                                       double dl, double rv, double out[24]) {
  const double t0 = 2.0*phi;
  const double t1 = sqrt(ka*t0 + 1.0);
  const double t2 = (1.0/(t1 + 1.0));
  const double t3 = t0*t2 + 1.0;
  const double t4 = ka*t3 + kb;
  const double t5 = (1.0/(x*x));
  const double t6 = dl*t5;
  const double t7 = (1.0/t4);
  const double t8 = fp*t7;
  const double t9 = rv - 1.0;
  const double t10 = k*t9 + 1.0;
  const double t11 = (1.0/t10);
  const double t12 = kp*t11*t9;
  const double t13 = t12*t8;
  const double t14 = (1.0/g);
  const double t15 = (1.0/p);
  const double t16 = t14*t15;
  const double t17 = kva*t3;
  const double t18 = k*(kvb + t17);
  const double t19 = k - 1.0;
  const double t20 = t18 - t19*t4;
  const double t21 = t20*t7;
  const double t22 = chi*t5;
  const double t23 = t22*(fa*fp + lap*t21);
  const double t24 = pd + t23;
  const double t25 = g - 1.0;
  const double t26 = t25*t3;
  const double t27 = t24*t26;
  const double t28 = t16*t27;
  const double t29 = v*y;
  const double t30 = (1.0/x);
  const double t31 = dl*t30;
  const double t32 = 3.0*t12;
  const double t33 = pd*y;
  const double t34 = t33*x;
  const double t35 = fp*t30;
  const double t36 = chi*t21*t25*t35;
  const double t37 = -t34 + 3.0*t36;
  const double t38 = t16*t37;
  const double t39 = -3.0*t29 + t31*t32 + t38;
  const double t40 = (1.0/3.0)*t39;
  const double t41 = t40*t7;
  const double t42 = -t35*t41;
  const double t43 = 2.0*t6;
  const double t44 = t16*t26;
  const double t45 = t32*t6;
  const double t46 = -t19;
  const double t47 = t18 + t4*t46;
  const double t48 = 3.0*t22;
  const double t49 = (1.0/3.0)*t16*(t25*t47*t48*t8 + t33) + (1.0/3.0)*t45;
  const double t50 = t30*t4;
  const double t51 = t30*y;
  const double t52 = (1.0/3.0)*t8;
  const double t53 = t14/(p*p);
  const double t54 = t16*t4;
  const double t55 = t30*t39;
  const double t56 = ka*phi*t2/t1 - 1.0;
  const double t57 = ka*t56;
  const double t58 = (1.0/(t4*t4));
  const double t59 = t16*t25;
  const double t60 = -t56;
  const double t61 = -k*kva - ka*t46 + ka*t47*t7;
  const double t62 = t60*t61;
  const double t63 = dl*kp*(t9*t9)/(t10*t10);
  const double t64 = -kvb - t17 + t4;
  const double t65 = chi*t44;
  const double t66 = chi*t59;
  const double t67 = t64*t66*t8;
  const double t68 = t20*t66;
  const double t69 = (1.0/t3);
  const double t70 = t69*t8;
  const double t71 = kp*(t12 + t70) - lapk;
  const double t72 = kp*t40;
  const double t73 = dl*t69;
  const double t74 = kp*t5;
  const double t75 = 2.0*t12;
  out[0] = t4*(t13*t6 + t28 + t42); /* fphi */
  out[1] = -t50*(t13*t43 + 2.0*t23*t44 + t42 - t49*t8); /* dfphi/dx */
  out[2] = fp*t51; /* dfphi/dv */
  out[3] = t4*t53*(-t27 + t30*t37*t52); /* dfphi/dp */
  out[4] = t54*(t26 + t52*y); /* dfphi/dpd */
  out[5] = (2.0/3.0)*t2*(t4*(3.0*chi*(fp*fp)*t14*t15*t25*t5*t58*t60*t61 + 3.0*dl*fp*ka*kp*t11*t5*t56*t58*t9 - fp*t55*t57*t58 - lap*t44*t48*t62*t7 - 3.0*t24*t56*t59) - t57*(3.0*t28 + t45*t8 - t55*t8)); /* dfphi/dphi */
  out[6] = -t5*(fp*t63 - fp*(t63 + t67) + lap*t64*t65); /* dfphi/dk */
  out[7] = t50*(fa*t30*t65 + t12*t31*t7 - t35*t58*t68 - t41); /* dfphi/dfp */
  out[8] = t20*t22*t44; /* dfphi/dlap */
  out[9] = 0.0; /* dfphi/dkp */
  out[10] = 0.0; /* dfphi/dlapk */
  out[11] = fp*t22*t26*t54; /* dfphi/dfa */
  out[12] = -t30*(t31*t71 + t72); /* fk */
  out[13] = t30*(kp*t49 + t30*t72 + t43*t71); /* dfk/dx */
  out[14] = kp*t51; /* dfk/dv */
  out[15] = kp*t30*t53*(-1.0/3.0*t34 + t36); /* dfk/dp */
  out[16] = (1.0/3.0)*kp*t16*y; /* dfk/dpd */
  out[17] = 2.0*t2*t74*t8*(t62*t66 + t73*(ka*t60*t7 - t56*t69)); /* dfk/dphi */
  out[18] = t74*(2.0*t63 + t67); /* dfk/dk */
  out[19] = -t7*t74*(t68 + t73); /* dfk/dfp */
  out[20] = 0.0; /* dfk/dlap */
  out[21] = -t30*(-t29 + t31*t75 + t31*(t70 + t75) + (1.0/3.0)*t38); /* dfk/dkp */
  out[22] = t6; /* dfk/dlapk */
  out[23] = 0.0; /* dfk/dfa */
}

/* conduction in the medium (M1): dpsi/dtau at a node s = r/R of a = psi_s and b = psi_ss: out[0] the value, out[1 ..] d/dx, d/dv, d/da, d/db */
static inline void hb_thermal_pt_medium(double x, double v, double a, double b, double s, double chim, double qv, double out[5]) {
  const double t0 = (1.0/x);
  const double t1 = s - 1.0/(s*s);
  const double t2 = a*t1;
  const double t3 = t2*v;
  const double t4 = qv*t0/(s*s*s*s*s*s);
  const double t5 = t4*(v*v);
  const double t6 = 2.0/s;
  const double t7 = chim*t0;
  const double t8 = t7*(a*t6 + b);
  const double t9 = (1.0/(x*x));
  out[0] = t0*(t3 + t5 + t8); /* psi */
  out[1] = -t9*(t3 + 2.0*t5 + 2.0*t8); /* dpsi/dx */
  out[2] = t0*(t2 + 2.0*t4*v); /* dpsi/dv */
  out[3] = t0*(t1*v + t6*t7); /* dpsi/da */
  out[4] = chim*t9; /* dpsi/db */
}

/* the wall with conduction in the medium (M3): e = theta_w - 1 of G = D1_0 . phi and H = E1_0 . psi over the inner nodes: out[0] e, out[1] de/dG, out[2] de/dH */
static inline void hb_thermal_pt_mwall(double G, double H, double d00, double e00, double ka, double km, double out[3]) {
  const double t0 = G - H*km;
  const double t1 = d00*ka*t0;
  const double t2 = d00 - e00*km;
  const double t3 = sqrt(-2.0*t1 + (t2*t2));
  const double t4 = (1.0/(t2 + t3));
  const double t5 = 2.0*t4;
  const double t6 = t5*(t1*t4/t3 + 1.0);
  out[0] = -t0*t5; /* e */
  out[1] = -t6; /* de/dG */
  out[2] = km*t6; /* de/dH */
}

/* with vapour and conduction in the medium: the wall balance (M3') R(e) of G = D1_0 . phi, H = E1_0 . psi, Gk = D1_0 . k over the inner nodes and p: out[0] R, out[1 ..] dR/de, dR/dG, dR/dH, dR/dGk, dR/dp; then phi_w, k_w and f_0 = K_mix/K_gas at the wall, each followed by its d/de and d/dp (out[6 .. 14]) */
static inline void hb_thermal_pt_vmwall(double e, double p, double G, double H, double Gk, double d00, double e00,
                                        double ka, double kb, double kva, double kvb, double km,
                                        double lam, double rv, double psa, double psb, double out[15]) {
  const double t0 = e + 1.0;
  const double t1 = ka*t0 + kb;
  const double t2 = (1.0/t1);
  const double t3 = kva*t0;
  const double t4 = kvb + t3;
  const double t5 = (1.0/psa);
  const double t6 = (1.0/t0);
  const double t7 = exp(psb*t6);
  const double t8 = t5*t7;
  const double t9 = p*t8;
  const double t10 = rv*(t9 - 1.0) + 1.0;
  const double t11 = (1.0/t10);
  const double t12 = 1.0 - t11;
  const double t13 = t1*t12 + t11*t4;
  const double t14 = t13*t2;
  const double t15 = e*ka;
  const double t16 = 2.0*G + d00*e*(t15 + 2.0);
  const double t17 = (1.0/2.0)*t16;
  const double t18 = Gk + d00*t11;
  const double t19 = (1.0/t12);
  const double t20 = rv - 1.0;
  const double t21 = t11*t20 + 1.0;
  const double t22 = (1.0/t21);
  const double t23 = lam*t22;
  const double t24 = t19*t23*t6;
  const double t25 = p*t24;
  const double t26 = t15 + 1.0;
  const double t27 = (1.0/(t0*t0));
  const double t28 = (p*p);
  const double t29 = (1.0/(t0*t0*t0));
  const double t30 = (1.0/(t10*t10));
  const double t31 = rv*t30;
  const double t32 = t31*t8;
  const double t33 = psb*t28*t29*t32;
  const double t34 = (1.0/(t12*t12));
  const double t35 = (1.0/(t21*t21));
  const double t36 = t31*t9;
  const double t37 = psb*t27*t36;
  const double t38 = ka*t12 + kva*t11 - t1*t37 + t37*t4;
  const double t39 = t17*t2;
  const double t40 = t32*(-kvb + t1 - t3);
  out[0] = km*(H + e*e00) - t14*t17 - t18*t25; /* R */
  out[1] = -d00*t14*t26 - d00*t19*t23*t33 + e00*km + (1.0/2.0)*ka*t13*t16/(t1*t1) + lam*p*t18*t19*t22*t27 + lam*psb*rv*t18*t19*t20*t28*t29*t30*t35*t5*t7 - t18*t23*t33*t34 - t38*t39; /* dR/de */
  out[2] = -t14; /* dR/dG */
  out[3] = km; /* dR/dH */
  out[4] = -t25; /* dR/dGk */
  out[5] = d00*lam*p*rv*t19*t22*t30*t5*t6*t7 + lam*p*rv*t18*t22*t30*t34*t5*t6*t7 - lam*t18*t19*t20*t35*t36*t6 - t18*t24 - t39*t40; /* dR/dp */
  out[6] = e*((1.0/2.0)*t15 + 1.0); /* phiw */
  out[7] = t26; /* dphiw/de */
  out[8] = 0.0; /* dphiw/dp */
  out[9] = t11; /* kw */
  out[10] = t37; /* dkw/de */
  out[11] = -t32; /* dkw/dp */
  out[12] = t14; /* f0 */
  out[13] = t2*(-ka*t14 + t38); /* df0/de */
  out[14] = t2*t40; /* df0/dp */
}

/* the wall equation with the thermal gas's p_B (km_wall of src/lib/hb_equations.c): out[0] Rddot = dv/dtau, out[1 ..] d/dx, d/dv, d/dpB, d/ddpB, d/dE, d/ddE (E, dE: E(x)/p0 and dE/dL/p0) */
static inline void hb_thermal_pt_km(double x, double v, double pB, double dpB, double E, double dE, double pinf,
                                    double dpinf, double ic, double mu, double S, double out[7]) {
  const double t0 = 4.0*mu;
  const double t1 = ic*v;
  const double t2 = t1 - 1.0;
  const double t3 = (1.0/(ic*t0 - t2*x));
  const double t4 = (v*v);
  const double t5 = t1 - 3.0;
  const double t6 = t4*t5;
  const double t7 = t1 + 1.0;
  const double t8 = (1.0/x);
  const double t9 = 2.0*S;
  const double t10 = t0*t8;
  const double t11 = E - pB + pinf + t10*v + t8*t9;
  const double t12 = t11*t7;
  const double t13 = (1.0/(x*x));
  const double t14 = t13*t9;
  const double t15 = ic*(-dE*v + dpB - dpinf + t0*t13*t4 + t14*v);
  const double t16 = t15*x;
  const double t17 = mu*v;
  const double t18 = t13*(S + 2.0*t17);
  const double t19 = t3*(-2.0*t12 + 2.0*t16 + t6);
  const double t20 = (1.0/2.0)*ic;
  const double t21 = ic*x;
  const double t22 = t3*t7;
  out[0] = t3*(-t12 + t16 + (1.0/2.0)*t6); /* F */
  out[1] = t3*(-4.0*t1*t18 + t15 + 2.0*t18*t7 + (1.0/2.0)*t19*t2); /* dF/dx */
  out[2] = t3*(-ic*t11 - t10*t7 + t19*t20*x + t20*t4 + t21*(-dE + 8.0*t13*t17 + t14) + t5*v); /* dF/dv */
  out[3] = t22; /* dF/dpB */
  out[4] = t21*t3; /* dF/ddpB */
  out[5] = -t22; /* dF/dE */
  out[6] = -t1*t3*x; /* dF/ddE */
}

/* f = K_mix/K_gas at a node of (phi, k): out[0] f, out[1] df/dphi, out[2] df/dk */
static inline void hb_thermal_pt_mix(double phi, double k, double ka, double kb, double kva, double kvb, double out[3]) {
  const double t0 = 2.0*phi;
  const double t1 = sqrt(ka*t0 + 1.0);
  const double t2 = (1.0/(t1 + 1.0));
  const double t3 = t0*t2 + 1.0;
  const double t4 = ka*t3 + kb;
  const double t5 = (1.0/t4);
  const double t6 = kva*t3;
  const double t7 = k - 1.0;
  const double t8 = t5*(k*(kvb + t6) - t4*t7);
  out[0] = t8; /* f */
  out[1] = 2.0*t2*t5*(ka*phi*t2/t1 - 1.0)*(-k*kva + ka*t7 + ka*t8); /* df/dphi */
  out[2] = -t5*(-kvb + t4 - t6); /* df/dk */
}

#endif /* HB_THERMAL_JAC_PT_H */
