/*
 * hb_cvode.h — SUNDIALS CVODE (BDF, Newton with a dense direct solver) as a one-step stepper
 * for hb_solver.c (solve.method = "cvode", thermal scenes; docs/thermal.md, "Time").
 *
 * The solver's own loop (hb_loop_inline.h) drives it: hb_cvode_step takes exactly one internal
 * CVODE step (CV_ONE_STEP) ending at most at tau_stop, and hb_cvode_dense evaluates CVODE's
 * interpolating polynomial (CVodeGetDky) on that step, for the output times, frame times and
 * the located events.  Built only where CMake found CVODE (HB_HAVE_CVODE); elsewhere
 * hb_scene.c refuses the method.
 */
#ifndef HB_CVODE_H
#define HB_CVODE_H

#include <stddef.h>

typedef struct hb_cvode hb_cvode;

/* f(t, y, dydt, ctx) and dfdy(t, y, fy, dfdy row-major n x n, dfdt, ctx), GSL's conventions
 * (fy = f(t, y), which CVODE has already evaluated; dfdt is passed as NULL: CVODE does not use
 * it): 0, or a positive code where the state is refused (CVODE then retries with a smaller
 * step). */
typedef int (*hb_cvode_rhs)(double t, const double y[], double dydt[], void *ctx);
typedef int (*hb_cvode_jac)(double t, const double y[], const double fy[], double *dfdy,
                            double dfdt[], void *ctx);

/* n unknowns; jac NULL: CVODE's difference-quotient Jacobian; tight: the Newton iteration to
 * 0.003 of the error weights (CVODE's default 0.1) and jac at most 10 steps old
 * ("cvode_tight", hb_cvode.c).  NULL on no memory. */
hb_cvode *hb_cvode_alloc(size_t n, hb_cvode_rhs f, hb_cvode_jac jac, void *ctx, int tight);
void hb_cvode_free(hb_cvode *cv);

/* (Re)start at t0 from y0 with scalar tolerances; h0 = 0: CVODE estimates the first step;
 * hmin: the smallest step.  0, or -1 (CVODE refused; message in err). */
int hb_cvode_init(hb_cvode *cv, double t0, const double *y0, double rtol, double atol, double h0,
                  double hmin, char *err, size_t errlen);

/* One internal step, not past tau_stop: *t and y (n) at its end.  0, or -1 with a message
 * (error-test or convergence failures at the minimum step, a refused state CVODE could not
 * step around). */
int hb_cvode_step(hb_cvode *cv, double tau_stop, double *t, double *y, char *err, size_t errlen);

/* y (n) at t inside the last step, from CVODE's interpolant: 0, or -1. */
int hb_cvode_dense(hb_cvode *cv, double t, double *y);

/* The order of the last step (the degree of its interpolant), and the trial steps CVODE
 * rejected so far (error-test and nonlinear-solver failures). */
int hb_cvode_order(const hb_cvode *cv);
long hb_cvode_rejected(const hb_cvode *cv);

#endif
