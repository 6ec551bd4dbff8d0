/*
 * hb_lu.h — the dense LU with partial pivoting that the implicit thermal steppers factor their
 * matrices with (CVODE's Newton matrix in hb_cvode.c, the Rosenbrock stage matrix in hb_ros.c),
 * and the column operations their triangular solves are built of.  Column-major, in place;
 * the reciprocals of U's diagonal kept, so that the back substitutions multiply.
 */
#ifndef HB_LU_H
#define HB_LU_H

#include <stddef.h>

/* P A = L U in place (a: n x n, column-major): at step k the first largest |a_ik|, i >= k, is
 * the pivot (row k with piv[k]), the column below it is scaled to L's and the trailing columns
 * are updated as axpys on contiguous columns; rdiag[k] = 1/u_kk.  0, or k + 1 where the pivot
 * of step k is zero or not finite (the matrix is singular there: the callers shrink the step). */
int hb_lu_factor(size_t n, double *a, size_t *piv, double *rdiag);

/* x[i] -= s c[i], i < m: the column operation of the factorisation and the solves (restrict:
 * the column and x never overlap, so the compiler needs no overlap test per column) */
static inline void hb_lu_col_sub(size_t m, double s, const double *restrict c, double *restrict x) {
  for (size_t i = 0; i < m; i++) {
    x[i] -= c[i] * s;
  }
}

/* x[i] = x[i] - c0[i] s0 - c1[i] s1 - c2[i] s2 - c3[i] s3, i < m: four columns of a solve at
 * once, each x[i] still reduced by one column after the other in the same order (the same value
 * to the bit as four hb_lu_col_sub), but loaded and stored once: a column's stores and the next
 * column's loads of the same x, one element apart, had cost a store-forwarding stall per
 * column (a fifth of a CVODE run). */
static inline void hb_lu_col_sub4(size_t m, double s0, double s1, double s2, double s3,
                                  const double *restrict c0, const double *restrict c1,
                                  const double *restrict c2, const double *restrict c3,
                                  double *restrict x) {
  for (size_t i = 0; i < m; i++) {
    x[i] = x[i] - c0[i] * s0 - c1[i] * s1 - c2[i] * s2 - c3[i] * s3;
  }
}

#endif
