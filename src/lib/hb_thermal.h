/*
 * hb_thermal.h — heat transfer in the bubble's gas (docs/thermal.md): the uniform-pressure
 * ("homobaric") model of Prosperetti, Crum & Commander (1988), J. Acoust. Soc. Am. 83, 502,
 * with a conductivity K(T) = A T + B and the cold-liquid wall T(R, t) = T_inf, discretised by
 * Chebyshev collocation in y = r/R on the even functions of [-1, 1].
 *
 * Dimensionless as hb_equations.c: x = R/R0, v = Rdot/U, tau = t U/R0, p = p_B/p0,
 * theta = T/T_inf, and the Kirchhoff variable phi = int_{T_inf}^T K dT'/(K(T_inf) T_inf)
 * (hb_thermal.c (T5)).  State of a thermal scene: y = (x, v, p, phi_1 .. phi_{N-1}), the wall
 * node phi_0 = 0 (T = T_inf) fixed; N = thermal.bubble_points, node j at y_j = cos(pi j/(2(N-1))),
 * so j = 0 is the wall and j = N-1 the centre.
 *
 * With thermal.medium_conduction the wall temperature is free (docs/thermal.md (M1)-(M4)):
 * the medium's psi = T_m/T_inf - 1 on M = thermal.medium_points nodes in xi (node 0 the wall,
 * node M-1 at r = infinity, psi = 0), r/R = 1 + L (2/(1 + xi) - 1), and the state gains
 * psi_1 .. psi_{M-2} after phi: y = (x, v, p, phi_1 .. phi_{N-1}, psi_1 .. psi_{M-2}).  The
 * wall value (phi_0 = phi(theta_w), psi_0 = theta_w - 1) is solved from the flux condition at
 * every call, so a scene without medium conduction keeps the layout above unchanged.
 */
#ifndef HB_THERMAL_H
#define HB_THERMAL_H

#include <math.h>
#include <stddef.h>

#include "hyperbubble.h"

/* thermal.bubble_points at most, and the longest state */
#define HB_THERMAL_MAX_POINTS 256
#define HB_THERMAL_MAX_DIM (2 * HB_THERMAL_MAX_POINTS + 2)

typedef struct hb_thermal {
  int n;            /* N collocation nodes, wall and centre included */
  size_t dim;       /* length of the whole state, N + 2 */
  double gamma;     /* ratio of specific heats */
  double chi;       /* K(T_inf) T_inf/(R0 U p0): the inverse of a Peclet number */
  double ka, kb;    /* K/K(T_inf) = ka theta + kb, ka + kb = 1 */
  double *y;        /* N nodes in [0, 1] */
  double *d1;       /* N x N: d/dy on even functions (row-major) */
  double *d2;       /* N x N: d^2/dy^2 on even functions */
  double *w;        /* N weights: int_0^1 y^2 f dy = sum w_j f_j (Clenshaw-Curtis, folded) */
  double *tp, *tpp; /* work: phi', phi'' at the nodes */
  /* d1, d2 transposed (column k of d1 at d1t + k N): the right-hand side's products as sums
   * of columns, which vectorise in the same order of summation */
  double *d1t, *d2t;
  double *y2; /* 2/y_j at the nodes (0 at the centre) */
  double *tn; /* work: theta at the nodes */
  /* medium conduction (m = 0: the cold-liquid wall, T(R) = T_inf) */
  int m;       /* M medium nodes, wall and r = infinity included */
  double km;   /* K_m/K(T_inf): the flux ratio at the wall (M3) */
  double chim; /* D_m/(R0 U) */
  double qv;   /* 12 mu U D_m/(R0 K_m T_inf): viscous heating (M1) */
  double *s;   /* M nodes r/R (node M-1: infinity, stored as 0 and never used) */
  double *e1;  /* M x M: d/ds, s = r/R (the map folded in) */
  double *e2;  /* M x M: d^2/ds^2 */
  /* e1, e2 transposed, and work: psi_s, psi_ss at the nodes (2 M) */
  double *e1t, *e2t, *ma;
  /* mass transfer (mt = 0: a dry gas); state (x, v, p, phi_1 .. phi_{N-1}, k_1 .. k_{N-1}),
   * the wall's k_0 at saturation from p (docs/thermal.md (V1)-(V6)) */
  int mt;
  int koff;         /* k_1 at y[koff] */
  double lam;       /* L p0 D/(R_g T_inf K(T_inf) T_inf): latent heat at the wall (M3') */
  double delta;     /* D/(R0 U) */
  double rv;        /* R_v/R_g = M_g/M_v */
  double psa, psb;  /* p_sat/p0 = psa exp(-psb/theta) */
  double kva, kvb;  /* K_v/K(T_inf) = kva theta + kvb */
  double *f, *fp;   /* work: K_mix/K_gas and its y-derivative */
  double *cp, *cpp; /* work: k', k'' */
  /* thermal.conserve_gas: the fields' rates carry the correction that holds the gas amount
   * (T4)/(V6) of the discrete state constant (hb_thermal_mass.c, docs/thermal.md) */
  int conserve;
} hb_thermal;

/* theta = T/T_inf from the Kirchhoff variable phi (T5), ka = A T_inf/K(T_inf), in the form
 * without cancellation */
static inline double hb_thermal_theta(double ka, double phi) {
  return 1.0 + 2.0 * phi / (1.0 + sqrt(1.0 + 2.0 * ka * phi));
}

/* For a thermal scene (cfg->thermal): the grid and constants, with R0 (m), U (m/s) and p0
 * (Pa) of hb_rhs_setup.  0, or HB_E_NOMEM. */
int hb_thermal_alloc(const hb_config *cfg, double R0, double U, double p0, hb_thermal **out);
void hb_thermal_free(hb_thermal *th);

/* Initial state after (x, v) (already in y[0], y[1]): the isothermal fill, p(0) =
 * p_G0 (R0/R(0))^3 / p0 (p_G0 at T_inf), T = T_inf (phi = 0) throughout. */
void hb_thermal_initial(const hb_thermal *th, const hb_config *cfg, double *y);

/* With mass transfer, an accepted step whose wall non-condensable gas fraction 1 - k_w is
 * below this ends the run (status wall_boiling): p_B has come down to p_v,sat(T_w), the
 * vapour flux term of (V1) carries 1/(1 - k_w) (1e6 here), and the saturated-wall model, with
 * no accommodation coefficient to limit evaporation, only crawls on (a run with it went on at
 * 1 - k_w = 3e-8 for 10^6 steps of 1e-17 s; docs/thermal.md, "Mass transfer"). */
#define HB_THERMAL_BOILING_MARGIN 1e-6
/* At the state y (x = y[0], v = y[1]): dp/dtau in *dp and d phi_j/dtau in dydt[3 ..]
 * (PCC 1988 (2.21)-(2.23), docs/thermal.md (T1)-(T3)).  0, -1 where p or theta is not
 * positive and finite, or -2 where the wall boils (p_B <= p_v,sat(T_w)). */
int hb_thermal_rhs(hb_thermal *th, const double *y, double *dp, double *dydt);

/* theta = T/T_inf at the centre (node N-1), and the gas amount p x^3 int_0^1 y^2/theta dy
 * (T4). */
/* dp/dtau alone, as hb_thermal_rhs computes it (the same value to the bit), with the same
 * return codes for the state (p, theta and the wall), without forming the fields' derivatives:
 * O(N) for a dry gas (with mass transfer it is hb_thermal_rhs). */
int hb_thermal_dp(hb_thermal *th, const double *y, double *dp);
double hb_thermal_centre(const hb_thermal *th, const double *y);
/* the vapour mass fraction at the wall (0 for a dry gas) */
double hb_thermal_wall_vapour(const hb_thermal *th, const double *y);
/* theta = T/T_inf at the wall: 1 on the cold-liquid wall, else from the flux condition (M3) */
double hb_thermal_wall(const hb_thermal *th, const double *y);
double hb_thermal_mass(const hb_thermal *th, const double *y);

/* The wall's e = theta_w - 1 and vapour fraction k_w (0 and 0 on a dry cold-liquid wall):
 * 0, -1 where the state is refused, -2 where the wall boils (hb_thermal_rhs's codes). */
int hb_thermal_wall_state(const hb_thermal *th, const double *y, double *e, double *kw);

/* hb_thermal_mass.c.  The gas amount m(y) of (T4)/(V6) and its gradient dm/dy (dim entries;
 * the wall's e and k_w as hb_thermal_wall_state gives them): m, or NAN where the wall is
 * refused. */
double hb_thermal_mass_grad(const hb_thermal *th, const double *y, double e, double kw, double *gm);
/* p (y[2]) such that m(y) = m0, the rest of y given; y[2] on entry: a first guess (used with
 * vapour, where m is not linear in p).  The time integration's state without p
 * (thermal.conserve_gas with CVODE, hb_solver.c) holds the gas amount to rounding through it.
 * 0, or -1 where no positive p is found (the wall refused). */
int hb_thermal_p_of_mass(const hb_thermal *th, double m0, double *y);
/* hb_thermal_rhs's last step where th->conserve: with the uncorrected rates (dp, dydt[3 ..])
 * at y and theta at its inner nodes in th->tn[1 ..] (as the right-hand side leaves them), add c g_j
 * to d phi_j/dtau (j >= 1, g_j = K~_j: the same change of theta at every inner node), c such that
 * dm/dtau = grad m . f = 0 (docs/thermal.md, "The gas amount").  0, or -1 where c is not finite. */
int hb_thermal_conserve(const hb_thermal *th, const double *y, double e, double kw, double dp,
                        double *dydt);
/* The fields' rates without that correction (hb_thermal_rhs otherwise) */
int hb_thermal_rhs_raw(hb_thermal *th, const double *y, double *dp, double *dydt);
/* The correction's part of the Jacobian, added to dfdy (row-major dim x dim, holding the
 * uncorrected system's): d(c g)/dy = g grad c + c dg/dy, grad c from grad A = H_m f + J^T grad m
 * and grad B = H_m g + (dg/dy)^T grad m (c = -A/B), the two Hessian-vector products H_m f,
 * H_m g of the gas amount by central differences of hb_thermal_mass_grad along f and g.  0, or
 * the right-hand side's code. */
int hb_thermal_conserve_jac(hb_thermal *th, const double *y, double *dfdy);

#endif
