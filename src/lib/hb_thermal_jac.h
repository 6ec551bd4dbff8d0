/*
 * hb_thermal_jac.h — the Jacobian of a thermal scene's right-hand side (hb_rhs_thermal) for
 * the implicit steppers of PATH_THERMAL (docs/thermal.md, "Jacobian").
 *
 * Every row is assembled from the pointwise partial derivatives that derive/scene_thermal_jac.py
 * generates (generated/hb_thermal_jac_pt.h, O(N^2) work): the fields (phi, k with vapour, psi
 * with the medium), p, and v from the one symbolic wall equation (derive/scene_rhs.py
 * km_wall_lhs_rhs); only the tau column of the row of v (the forcing) is a forward difference.
 * 2 evaluations of the right-hand side instead of dim + 1.
 */
#ifndef HB_THERMAL_JAC_H
#define HB_THERMAL_JAC_H

#include "hb_thermal.h"

/* 1 where hb_thermal_jacobian holds for this grid's model: a cold-liquid wall, dry (x, v, p,
 * phi_1 .. phi_{N-1}; dim = N + 2) or with vapour (and k_1 .. k_{N-1}; dim = 2N + 1), conduction
 * in the medium, dry (x, v, p, phi, psi_1 .. psi_{M-2}; dim = N + M) or with vapour (then k;
 * dim = 2N + M - 1): every layout hb_thermal_alloc makes (0 otherwise: finite differences). */
int hb_thermal_jac_covers(const hb_thermal *th);

/* gsl_odeiv2_system.jacobian for hb_rhs_thermal (ctx: hb_rhs_ctx with th set): dfdy
 * row-major dim x dim, dfdt.  0, or hb_rhs_thermal's code where the state is refused. */
int hb_thermal_jacobian(double tau, const double y[], double *dfdy, double dfdt[], void *ctx);
/* The same with fy = hb_rhs_thermal(tau, y) where the caller has it (CVODE passes it; NULL:
 * evaluated here) and dfdt NULL where the tau column is not wanted (CVODE does not use it):
 * then no right-hand side is evaluated, against two (dfdy identical to the bit). */
int hb_thermal_jacobian_fy(double tau, const double y[], const double *fy, double *dfdy,
                           double dfdt[], void *ctx);

/* CVODE's Newton matrix: hb_thermal_jacobian_fy without the gas amount's correction
 * (thermal.conserve_gas, hb_thermal_mass.c), i.e. the uncorrected system's Jacobian, an
 * approximation of the corrected one that CVODE's modified Newton iteration converges with.
 * Measured on imrv2_bubtherm, N = 25, cvode_tight (bench/thermal_bench.py, one run): at
 * max |dR|/R_max <= 1e-4 4.03 ms against 4.32 ms with the correction's part (whose dense
 * g grad c^T, from one more right-hand side and eight gradients of m, is 7 % of a run), and
 * at <= 1e-6 8.9 ms against 13.1 ms (1 867 steps against 1 893 at rtol 3.2e-8).  The
 * correction's part without its Hessian terms, g (-J^T grad m/B)^T, is worse than none (3 825
 * right-hand sides against 2 935): grad A = H_m F + J^T grad m nearly cancels, A being the
 * collocation's error, so the Newton matrix takes both parts or neither. */
int hb_thermal_newton_fy(double tau, const double y[], const double *fy, double *dfdy,
                         double dfdt[], void *ctx);

#endif
