/*
 * hb_thermal_jac.h — the Jacobian of a thermal scene's right-hand side (hb_rhs_thermal) for
 * the implicit GSL steppers of PATH_THERMAL (docs/thermal.md, "Jacobian").
 *
 * The rows of x, p and the field phi are differentiated by hand from (T1)-(T3) of
 * hb_thermal.c (O(N^2) work); the row of v (Rayleigh-Plesset or Keller-Miksis with the
 * elastic, viscous and forcing terms) by finite differences of hb_rhs_thermal in the four
 * directions it depends on: x, v, p and, through dp/dtau alone, the wall gradient phi'(1),
 * plus one in tau.  6 evaluations of the right-hand side instead of N + 3.
 */
#ifndef HB_THERMAL_JAC_H
#define HB_THERMAL_JAC_H

#include "hb_thermal.h"

/* 1 where hb_thermal_jacobian holds for this grid's model: the part-1 state (x, v, p,
 * phi_1 .. phi_{N-1}) of a cold-liquid wall, dim = N + 2.  A thermal model with more state
 * (conduction in the medium, vapour) must use the finite-difference Jacobian. */
int hb_thermal_jac_covers(const hb_thermal *th);

/* gsl_odeiv2_system.jacobian for hb_rhs_thermal (ctx: hb_rhs_ctx with th set): dfdy
 * row-major dim x dim, dfdt.  0, or hb_rhs_thermal's code where the state is refused. */
int hb_thermal_jacobian(double tau, const double y[], double *dfdy, double dfdt[], void *ctx);

#endif
