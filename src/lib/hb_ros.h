/*
 * hb_ros.h — an embedded Rosenbrock (linearly implicit Runge-Kutta) stepper with dense output,
 * one step at a time, for hb_solver.c (solve.method = "rodas5p", thermal scenes;
 * docs/thermal.md, "Cost").  The same shape as hb_cvode.h: the solver's own loop
 * (hb_loop_inline.h) takes one accepted step with hb_ros_step and evaluates the step's
 * interpolant with hb_ros_dense for its output times and located events.
 *
 * A Rosenbrock method solves no nonlinear system: each step takes one Jacobian J = df/dy (and
 * df/dt), one LU of I/(h gamma) - J and, per stage, one right-hand side and one pair of
 * triangular solves.  It needs the exact Jacobian of the right-hand side it integrates (an
 * approximate one costs order, not only convergence as in a Newton iteration).
 */
#ifndef HB_ROS_H
#define HB_ROS_H

#include <stddef.h>

typedef struct hb_ros hb_ros;

/* The tableaux (hb_ros.c): RODAS5P (Steinebach 2023: order 5, 8 stages, embedded order 4,
 * interpolant of degree 4) and RODAS4 (Hairer & Wanner 1996: order 4, 6 stages, embedded 3,
 * degree 3). */
typedef enum { HB_ROS_RODAS5P, HB_ROS_RODAS4 } hb_ros_method;

/* f(t, y, dydt, ctx) and jac(t, y, fy, dfdy row-major n x n, dfdt, ctx) with fy = f(t, y):
 * 0, or nonzero where the state is refused (the trial step is then rejected and retried
 * shorter). */
typedef int (*hb_ros_rhs)(double t, const double y[], double dydt[], void *ctx);
typedef int (*hb_ros_jac)(double t, const double y[], const double fy[], double *dfdy,
                          double dfdt[], void *ctx);

/* n unknowns.  NULL on no memory. */
hb_ros *hb_ros_alloc(size_t n, hb_ros_method m, hb_ros_rhs f, hb_ros_jac jac, void *ctx);
void hb_ros_free(hb_ros *r);

/* on: f does not depend on t, so df/dt is neither asked of jac nor used (default off). */
void hb_ros_set_autonomous(hb_ros *r, int on);

/* (Re)start at t0 from y0 with scalar tolerances (the weighted RMS norm of the embedded error
 * with weights 1/(atol + rtol max(|y0_i|, |y1_i|))); h0 = 0: the first step is estimated;
 * hmin: the smallest step.  0, or -1 (message in err). */
int hb_ros_init(hb_ros *r, double t0, const double *y0, double rtol, double atol, double h0,
                double hmin, char *err, size_t errlen);

/* One accepted step, not past tau_stop: *t and y (n) at its end.  0, or -1 with a message (the
 * step fell below the minimum: error test failures or states refused). */
int hb_ros_step(hb_ros *r, double tau_stop, double *t, double *y, char *err, size_t errlen);

/* One step of exactly h from the present state, no error control (the order tests): 0, or -1
 * (a state refused, a singular matrix).  *t, y: the new state. */
int hb_ros_step_fixed(hb_ros *r, double h, double *t, double *y);

/* y (n) at t inside the last step, from the method's interpolant: 0, or -1 (no step yet). */
int hb_ros_dense(hb_ros *r, double t, double *y);

/* The degree of the interpolant; the trial steps rejected so far; the accepted ones. */
int hb_ros_degree(const hb_ros *r);
long hb_ros_rejected(const hb_ros *r);
long hb_ros_steps(const hb_ros *r);

#endif
