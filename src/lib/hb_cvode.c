/*
 * hb_cvode.c — SUNDIALS CVODE as a one-step stepper (hb_cvode.h).
 *
 * CVODE's variable-order BDF (orders 1-5) with its Newton iteration on a dense matrix:
 * M = I - gamma J with the caller's Jacobian (hb_thermal_jacobian, O(N^2)) or CVODE's
 * difference quotients (n evaluations of f).  CVODE keeps M and its LU factors over many
 * steps (it refreshes them when gamma changes by 30% or every 20 steps, or on a convergence
 * failure), which is where it gains over GSL's msbdf on the thermal field.  Its error control
 * is the weighted RMS norm with w_i = 1/(rtol |y_i| + atol), the same tolerances as the
 * other methods' D_i = atol + rtol |y_i|.
 *
 * The linear solves: CVODE forms M in its dense SUNMatrix; the LU factors (partial pivoting,
 * in place, column by column as LAPACK's dgetf2) and the solves are this file's, behind
 * SUNDIALS' interface for a custom direct solver: Debian's libsundials 6.4.1 is built without
 * optimisation, and its dense GETRF/GETRS took 40% of a thermal run, GSL's LU (row-major, so
 * a copy of M, and serial dot products in its triangular solves) still 20%
 * (docs/thermal_performance.md); the column operations here vectorise.
 */
#include "hb_cvode.h"
#include "hb_lu.h"
#include "hb_vec.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

/* tight (solve.method = "cvode_tight"): CVODE's Newton iteration stops at a correction of
 * 0.1 of the error weights by default (CVodeSetNonlinConvCoef), so the iteration error enters
 * the local error estimate (the accumulated correction) and trial steps fail more: on
 * imrv2_bubtherm (N = 25, rtol 1e-8) 3 432 steps, 181 rejected.  Iterating to 0.003 of the
 * weights, with the generated Jacobian at most 10 steps old (CVODE's default: 51; a difference
 * Jacobian costs n evaluations of f and keeps the default), takes 2 300 steps, 68 rejected:
 * ~40% less time at the same error, but 1.3-2.3x the error at the same tolerance
 * (docs/thermal.md, "Cost"). */
#define HB_CVODE_TIGHT_NLS_COEF 0.003
#define HB_CVODE_TIGHT_JAC_EVERY 10L

struct hb_cvode {
  size_t n;
  hb_cvode_rhs f;
  hb_cvode_jac jac;
  void *ctx;
  SUNContext sun;
  void *mem;
  N_Vector y, dky;
  SUNMatrix A;
  SUNLinearSolver ls;
  int initialised;
  double *rowmajor; /* the caller's Jacobian before its transposition (n x n) */
  size_t *piv;      /* the LU's row interchanges: row k with piv[k] at step k (hb_lu.h) */
  /* 1/u_kk: the back substitution multiplies (a division's latency on its critical path) */
  sunrealtype *rdiag;
  char msg[200]; /* CVODE's last error message */
};

static int rhs_cb(sunrealtype t, N_Vector y, N_Vector ydot, void *data) {
  const hb_cvode *cv = data;
  const int st = cv->f(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), cv->ctx);
  return st == 0 ? 0 : (st > 0 ? st : 1); /* positive: recoverable, CVODE shrinks the step */
}

/* CVODE's vector and matrix arithmetic, compiled here: Debian's libsundials 6.4.1 is built
 * without optimisation, and its N_VLinearSum alone (~25 calls a step: the predictor's Pascal
 * triangle, the Newton residuals, the corrections) took 21% of a thermal run
 * (docs/thermal_performance.md).  Each op computes, element by element, exactly what the serial
 * implementation (nvector_serial.c, sunmatrix_dense.c) computes, so a run is unchanged to the
 * bit; the reductions keep its order of summation. */

HB_VEC_CLONES static void nv_linearsum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y,
                                       N_Vector z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype *xd = NV_DATA_S(x), *yd = NV_DATA_S(y);
  sunrealtype *zd = NV_DATA_S(z);
  /* the serial special cases (axpy, sums and differences with a or b = +-1) all equal
   * a x + b y exactly; only a = b and a = -b (a != +-1) scale a sum or difference */
  if (a == 1.0 && (b == 1.0 || b == -1.0)) {
    /* x + y, x - y: the predictor's Pascal triangle (q(q + 1)/2 sums a step), its undoing
     * after a failed step, the Newton updates; 1 x and -1 y are exact */
    if (b == 1.0) {
      for (sunindextype i = 0; i < n; i++) {
        zd[i] = xd[i] + yd[i];
      }
    } else {
      for (sunindextype i = 0; i < n; i++) {
        zd[i] = xd[i] - yd[i];
      }
    }
  } else if (a == b && a != 1.0 && a != -1.0) {
    for (sunindextype i = 0; i < n; i++) {
      zd[i] = a * (xd[i] + yd[i]);
    }
  } else if (a == -b && a != 1.0 && a != -1.0) {
    for (sunindextype i = 0; i < n; i++) {
      zd[i] = a * (xd[i] - yd[i]);
    }
  } else {
    for (sunindextype i = 0; i < n; i++) {
      zd[i] = a * xd[i] + b * yd[i];
    }
  }
}

HB_VEC_CLONES static void nv_const(sunrealtype c, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(z);
  sunrealtype *zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; i++) {
    zd[i] = c;
  }
}

HB_VEC_CLONES static void nv_scale(sunrealtype c, N_Vector x, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype *xd = NV_DATA_S(x);
  sunrealtype *zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; i++) {
    zd[i] = c * xd[i]; /* = x, -x for c = 1, -1, as the serial copy and negation */
  }
}

static void nv_abs(N_Vector x, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype *xd = NV_DATA_S(x);
  sunrealtype *zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; i++) {
    zd[i] = fabs(xd[i]);
  }
}

static void nv_inv(N_Vector x, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype *xd = NV_DATA_S(x);
  sunrealtype *zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; i++) {
    zd[i] = 1.0 / xd[i];
  }
}

static void nv_addconst(N_Vector x, sunrealtype b, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype *xd = NV_DATA_S(x);
  sunrealtype *zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; i++) {
    zd[i] = xd[i] + b;
  }
}

static void nv_prod(N_Vector x, N_Vector y, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype *xd = NV_DATA_S(x), *yd = NV_DATA_S(y);
  sunrealtype *zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; i++) {
    zd[i] = xd[i] * yd[i];
  }
}

static sunrealtype nv_wsqrsum(N_Vector x, N_Vector w) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype *xd = NV_DATA_S(x), *wd = NV_DATA_S(w);
  sunrealtype sum = 0.0;
  for (sunindextype i = 0; i < n; i++) {
    const sunrealtype p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

static sunrealtype nv_wrmsnorm(N_Vector x, N_Vector w) {
  const sunrealtype s = nv_wsqrsum(x, w) / (sunrealtype)NV_LENGTH_S(x);
  return s <= 0.0 ? 0.0 : sqrt(s); /* SUNRsqrt */
}

/* The fused operations, which CVODE calls once a step (N_VScaleAddMulti: the step's
 * correction into its q + 1 history vectors; N_VScaleVectorArray: their rescaling after a change
 * of step; N_VLinearCombination: the interpolant, CVodeGetDky).  Without them SUNDIALS falls back
 * to one N_VLinearSum or N_VScale per vector, each a library call and a dispatch: these compute
 * vector after vector exactly what that fallback computes (sundials_nvector.c), so even an
 * aliased argument gives the same result. */
HB_VEC_CLONES static int nv_scaleaddmulti(int nvec, sunrealtype *a, N_Vector x, N_Vector *Y,
                                          N_Vector *Z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype *xd = NV_DATA_S(x);
  for (int k = 0; k < nvec; k++) { /* Z_k = a_k x + Y_k, as nv_linearsum(a_k, x, 1, Y_k, Z_k) */
    const sunrealtype *yd = NV_DATA_S(Y[k]);
    sunrealtype *zd = NV_DATA_S(Z[k]);
    const sunrealtype ak = a[k];
    for (sunindextype i = 0; i < n; i++) {
      zd[i] = ak * xd[i] + yd[i];
    }
  }
  return 0;
}

HB_VEC_CLONES static int nv_linearcombination(int nvec, sunrealtype *c, N_Vector *X, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(z);
  sunrealtype *zd = NV_DATA_S(z);
  const sunrealtype *xd = NV_DATA_S(X[0]);
  const sunrealtype c0 = c[0];
  for (sunindextype i = 0; i < n; i++) { /* z = c_0 X_0, as nv_scale */
    zd[i] = c0 * xd[i];
  }
  for (int k = 1; k < nvec; k++) { /* z = c_k X_k + z, as nv_linearsum(c_k, X_k, 1, z, z) */
    const sunrealtype *kd = NV_DATA_S(X[k]);
    const sunrealtype ck = c[k];
    for (sunindextype i = 0; i < n; i++) {
      zd[i] = ck * kd[i] + zd[i];
    }
  }
  return 0;
}

static int nv_scalevectorarray(int nvec, sunrealtype *c, N_Vector *X, N_Vector *Z) {
  for (int k = 0; k < nvec; k++) {
    nv_scale(c[k], X[k], Z[k]);
  }
  return 0;
}

static void fast_vector_ops(N_Vector v) {
  v->ops->nvlinearsum = nv_linearsum;
  v->ops->nvconst = nv_const;
  v->ops->nvscale = nv_scale;
  v->ops->nvabs = nv_abs;
  v->ops->nvinv = nv_inv;
  v->ops->nvaddconst = nv_addconst;
  v->ops->nvprod = nv_prod;
  v->ops->nvwrmsnorm = nv_wrmsnorm;
  v->ops->nvwsqrsumlocal = nv_wsqrsum;
  v->ops->nvscaleaddmulti = nv_scaleaddmulti;
  v->ops->nvlinearcombination = nv_linearcombination;
  v->ops->nvscalevectorarray = nv_scalevectorarray;
}

static void fast_matrix_ops(SUNMatrix A);

static SUNMatrix sm_clone(SUNMatrix A) { /* CVODE's saved Jacobian: with these ops too */
  SUNMatrix B = SUNDenseMatrix(SM_ROWS_D(A), SM_COLUMNS_D(A), A->sunctx);
  if (B != NULL) {
    fast_matrix_ops(B);
  }
  return B;
}

static int sm_zero(SUNMatrix A) {
  memset(SM_DATA_D(A), 0, (size_t)SM_LDATA_D(A) * sizeof(sunrealtype));
  return SUNMAT_SUCCESS;
}

static int sm_copy(SUNMatrix A, SUNMatrix B) {
  if (SM_LDATA_D(A) != SM_LDATA_D(B)) {
    return SUNMAT_ILL_INPUT;
  }
  memcpy(SM_DATA_D(B), SM_DATA_D(A), (size_t)SM_LDATA_D(A) * sizeof(sunrealtype));
  return SUNMAT_SUCCESS;
}

static int sm_scaleaddi(sunrealtype c, SUNMatrix A) { /* A = c A + I */
  const sunindextype m = SM_ROWS_D(A), n = SM_COLUMNS_D(A);
  for (sunindextype j = 0; j < n; j++) {
    sunrealtype *col = SM_COLUMN_D(A, j);
    for (sunindextype i = 0; i < m; i++) {
      col[i] *= c;
    }
    if (j < m) {
      col[j] += 1.0;
    }
  }
  return SUNMAT_SUCCESS;
}

static void fast_matrix_ops(SUNMatrix A) {
  A->ops->clone = sm_clone;
  A->ops->zero = sm_zero;
  A->ops->copy = sm_copy;
  A->ops->scaleaddi = sm_scaleaddi;
}

/* The caller's row-major dfdy into SUNDIALS' column-major dense matrix. */
static int jac_cb(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *data, N_Vector t1,
                  N_Vector t2, N_Vector t3) {
  (void)t1;
  (void)t2;
  (void)t3;
  hb_cvode *cv = data;
  const size_t n = cv->n;
  const int st =
      cv->jac(t, N_VGetArrayPointer(y), N_VGetArrayPointer(fy), cv->rowmajor, NULL, cv->ctx);
  if (st != 0) {
    return st > 0 ? st : 1;
  }
  for (size_t j = 0; j < n; j++) {
    sunrealtype *col = SUNDenseMatrix_Column(J, (sunindextype)j);
    for (size_t i = 0; i < n; i++) {
      col[i] = cv->rowmajor[i * n + j];
    }
  }
  return 0;
}

/* CVODE's message for rc, or the name of its return flag (allocated by CVODE). */
static void say_error(const hb_cvode *cv, int rc, char *err, size_t errlen) {
  if (err == NULL || errlen == 0) {
    return;
  }
  if (cv->msg[0] != '\0') {
    snprintf(err, errlen, "%s", cv->msg);
    return;
  }
  char *name = CVodeGetReturnFlagName(rc);
  snprintf(err, errlen, "CVODE: %s", name != NULL ? name : "error");
  free(name);
}

/* CVODE prints its errors to stderr by default: keep the last one for the run's message. */
static void err_cb(int code, const char *module, const char *function, char *msg, void *data) {
  hb_cvode *cv = data;
  (void)module;
  snprintf(cv->msg, sizeof cv->msg, "CVODE %s (%d): %s", function, code, msg);
  const size_t n = strlen(cv->msg);
  if (n > 0 && cv->msg[n - 1] == '.') {
    cv->msg[n - 1] = '\0'; /* the caller goes on with " at t = ..." */
  }
}

/* The direct solver: LU of M with partial pivoting. */
static SUNLinearSolver_Type ls_type(SUNLinearSolver S) {
  (void)S;
  return SUNLINEARSOLVER_DIRECT;
}

/* P M = L U in place in A (CVODE forms A anew before each setup, as for SUNDIALS' own dense
 * solver): hb_lu_factor on its column-major data.  A zero or non-finite pivot: recoverable,
 * CVODE shrinks the step and refactors. */
HB_VEC_CLONES static int ls_setup(SUNLinearSolver S, SUNMatrix A) {
  hb_cvode *cv = S->content;
  return hb_lu_factor(cv->n, SM_DATA_D(A), cv->piv, cv->rdiag);
}

/* x = M^-1 b with the factors of ls_setup: the interchanges, L (unit) forwards, U backwards,
 * each column once. */
HB_VEC_CLONES static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b,
                                  sunrealtype tol) {
  (void)tol;
  hb_cvode *cv = S->content;
  const sunindextype n = (sunindextype)cv->n;
  sunrealtype **a = SM_COLS_D(A), *xd = NV_DATA_S(x);
  if (x != b) {
    memcpy(xd, NV_DATA_S(b), (size_t)n * sizeof *xd);
  }
  for (sunindextype k = 0; k < n; k++) {
    const sunindextype l = (sunindextype)cv->piv[k];
    if (l != k) {
      const sunrealtype t = xd[l];
      xd[l] = xd[k];
      xd[k] = t;
    }
  }
  /* L forwards, columns k .. k+3 at a time: their own rows first, in column order */
  const sunrealtype *rd = cv->rdiag;
  sunindextype k = 0;
  for (; k + 4 <= n - 1; k += 4) {
    const sunrealtype *c0 = a[k], *c1 = a[k + 1], *c2 = a[k + 2], *c3 = a[k + 3];
    xd[k + 1] -= c0[k + 1] * xd[k];
    xd[k + 2] -= c0[k + 2] * xd[k];
    xd[k + 2] -= c1[k + 2] * xd[k + 1];
    xd[k + 3] -= c0[k + 3] * xd[k];
    xd[k + 3] -= c1[k + 3] * xd[k + 1];
    xd[k + 3] -= c2[k + 3] * xd[k + 2];
    hb_lu_col_sub4(n - k - 4, xd[k], xd[k + 1], xd[k + 2], xd[k + 3], c0 + k + 4, c1 + k + 4,
                   c2 + k + 4, c3 + k + 4, xd + k + 4);
  }
  for (; k < n - 1; k++) {
    hb_lu_col_sub(n - k - 1, xd[k], a[k] + k + 1, xd + k + 1);
  }
  /* U backwards, columns k .. k-3 at a time, each x_k scaled by 1/u_kk when it is complete */
  k = n - 1;
  for (; k >= 4; k -= 4) {
    const sunrealtype *c0 = a[k], *c1 = a[k - 1], *c2 = a[k - 2], *c3 = a[k - 3];
    xd[k] *= rd[k];
    xd[k - 1] -= c0[k - 1] * xd[k];
    xd[k - 1] *= rd[k - 1];
    xd[k - 2] -= c0[k - 2] * xd[k];
    xd[k - 2] -= c1[k - 2] * xd[k - 1];
    xd[k - 2] *= rd[k - 2];
    xd[k - 3] -= c0[k - 3] * xd[k];
    xd[k - 3] -= c1[k - 3] * xd[k - 1];
    xd[k - 3] -= c2[k - 3] * xd[k - 2];
    xd[k - 3] *= rd[k - 3];
    hb_lu_col_sub4(k - 3, xd[k], xd[k - 1], xd[k - 2], xd[k - 3], c0, c1, c2, c3, xd);
  }
  for (; k > 0; k--) {
    xd[k] *= rd[k];
    hb_lu_col_sub(k, xd[k], a[k], xd);
  }
  xd[0] *= rd[0];
  return 0;
}

static int ls_free(SUNLinearSolver S) {
  SUNLinSolFreeEmpty(S);
  return 0;
}

static SUNLinearSolver ls_new(hb_cvode *cv) {
  SUNLinearSolver S = SUNLinSolNewEmpty(cv->sun);
  if (S == NULL) {
    return NULL;
  }
  S->content = cv;
  S->ops->gettype = ls_type;
  S->ops->setup = ls_setup;
  S->ops->solve = ls_solve;
  S->ops->free = ls_free;
  return S;
}

void hb_cvode_free(hb_cvode *cv) {
  if (cv == NULL) {
    return;
  }
  if (cv->mem != NULL) {
    CVodeFree(&cv->mem);
  }
  if (cv->ls != NULL) {
    SUNLinSolFree(cv->ls);
  }
  if (cv->A != NULL) {
    SUNMatDestroy(cv->A);
  }
  if (cv->y != NULL) {
    N_VDestroy(cv->y);
  }
  if (cv->dky != NULL) {
    N_VDestroy(cv->dky);
  }
  if (cv->sun != NULL) {
    SUNContext_Free(&cv->sun);
  }
  free(cv->rowmajor);
  free(cv->piv);
  free(cv->rdiag);
  free(cv);
}

hb_cvode *hb_cvode_alloc(size_t n, hb_cvode_rhs f, hb_cvode_jac jac, void *ctx, int tight) {
  hb_cvode *cv = calloc(1, sizeof *cv);
  if (cv == NULL) {
    return NULL;
  }
  cv->n = n;
  cv->f = f;
  cv->jac = jac;
  cv->ctx = ctx;
  if (SUNContext_Create(NULL, &cv->sun) != 0) {
    free(cv);
    return NULL;
  }
  cv->y = N_VNew_Serial((sunindextype)n, cv->sun);
  cv->dky = N_VNew_Serial((sunindextype)n, cv->sun);
  cv->A = SUNDenseMatrix((sunindextype)n, (sunindextype)n, cv->sun);
  cv->mem = CVodeCreate(CV_BDF, cv->sun);
  cv->piv = malloc(n * sizeof *cv->piv);
  cv->rdiag = malloc(n * sizeof *cv->rdiag);
  if (jac != NULL) {
    cv->rowmajor = malloc(n * n * sizeof *cv->rowmajor);
  }
  if (cv->y == NULL || cv->dky == NULL || cv->A == NULL || cv->mem == NULL || cv->piv == NULL ||
      cv->rdiag == NULL || (jac != NULL && cv->rowmajor == NULL)) {
    hb_cvode_free(cv);
    return NULL;
  }
  fast_vector_ops(cv->y); /* before CVodeInit, which clones its vectors from y */
  fast_vector_ops(cv->dky);
  fast_matrix_ops(cv->A); /* before CVodeSetLinearSolver, which clones the saved Jacobian */
  N_VConst(1.0, cv->y);
  cv->ls = ls_new(cv);
  if (cv->ls == NULL || CVodeInit(cv->mem, rhs_cb, 0.0, cv->y) != CV_SUCCESS ||
      CVodeSetUserData(cv->mem, cv) != CV_SUCCESS ||
      CVodeSetErrHandlerFn(cv->mem, err_cb, cv) != CV_SUCCESS ||
      CVodeSetLinearSolver(cv->mem, cv->ls, cv->A) != CV_SUCCESS ||
      (jac != NULL && CVodeSetJacFn(cv->mem, jac_cb) != CV_SUCCESS) ||
      (tight && CVodeSetNonlinConvCoef(cv->mem, HB_CVODE_TIGHT_NLS_COEF) != CV_SUCCESS) ||
      (tight && jac != NULL &&
       CVodeSetJacEvalFrequency(cv->mem, HB_CVODE_TIGHT_JAC_EVERY) != CV_SUCCESS)) {
    hb_cvode_free(cv);
    return NULL;
  }
  return cv;
}

int hb_cvode_init(hb_cvode *cv, double t0, const double *y0, double rtol, double atol, double h0,
                  double hmin, char *err, size_t errlen) {
  cv->msg[0] = '\0';
  memcpy(N_VGetArrayPointer(cv->y), y0, cv->n * sizeof *y0);
  int rc = CVodeReInit(cv->mem, t0, cv->y);
  rc = rc != CV_SUCCESS ? rc : CVodeSStolerances(cv->mem, rtol, atol);
  rc = rc != CV_SUCCESS ? rc : CVodeSetInitStep(cv->mem, h0);
  rc = rc != CV_SUCCESS ? rc : CVodeSetMinStep(cv->mem, hmin);
  if (rc != CV_SUCCESS) {
    say_error(cv, rc, err, errlen);
    return -1;
  }
  return 0;
}

int hb_cvode_step(hb_cvode *cv, double tau_stop, double *t, double *y, char *err, size_t errlen) {
  cv->msg[0] = '\0';
  /* the stop time is cleared each time CVODE reaches it: set it for every step */
  int rc = CVodeSetStopTime(cv->mem, tau_stop);
  sunrealtype tret = *t;
  if (rc == CV_SUCCESS) {
    rc = CVode(cv->mem, tau_stop, cv->y, &tret, CV_ONE_STEP);
  }
  if (rc < 0) {
    say_error(cv, rc, err, errlen);
    return -1;
  }
  *t = tret;
  memcpy(y, N_VGetArrayPointer(cv->y), cv->n * sizeof *y);
  return 0;
}

int hb_cvode_dense(hb_cvode *cv, double t, double *y) {
  if (CVodeGetDky(cv->mem, t, 0, cv->dky) != CV_SUCCESS) {
    return -1;
  }
  memcpy(y, N_VGetArrayPointer(cv->dky), cv->n * sizeof *y);
  return 0;
}

int hb_cvode_order(const hb_cvode *cv) {
  int q = 0;
  return CVodeGetLastOrder(cv->mem, &q) == CV_SUCCESS ? q : 0;
}

long hb_cvode_rejected(const hb_cvode *cv) {
  long ne = 0, nc = 0;
  CVodeGetNumErrTestFails(cv->mem, &ne);
  CVodeGetNumNonlinSolvConvFails(cv->mem, &nc);
  return ne + nc;
}
