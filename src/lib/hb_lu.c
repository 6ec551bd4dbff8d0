/*
 * hb_lu.c — hb_lu.h's factorisation.  Hand-written: Debian's libsundials dense GETRF is built
 * without optimisation (40 % of a thermal run) and GSL's LU works on a row-major copy
 * (docs/thermal_performance.md); these column operations vectorise.
 */
#include "hb_lu.h"

#include <math.h>

#include "hb_vec.h"

HB_VEC_CLONES int hb_lu_factor(size_t n, double *a, size_t *piv, double *rdiag) {
  for (size_t k = 0; k < n; k++) {
    double *ck = a + k * n;
    size_t l = k; /* the first largest |a_ik|, its value kept (not reloaded through l) */
    double amax = fabs(ck[k]);
    for (size_t i = k + 1; i < n; i++) {
      const double ai = fabs(ck[i]);
      if (ai > amax) {
        amax = ai;
        l = i;
      }
    }
    piv[k] = l;
    if (ck[l] == 0.0 || !isfinite(ck[l])) {
      return (int)k + 1;
    }
    if (l != k) {
      for (size_t j = 0; j < n; j++) {
        double *cj = a + j * n;
        const double t = cj[l];
        cj[l] = cj[k];
        cj[k] = t;
      }
    }
    const double r = 1.0 / ck[k];
    rdiag[k] = r;
    for (size_t i = k + 1; i < n; i++) {
      ck[i] *= r;
    }
    for (size_t j = k + 1; j < n; j++) {
      double *cj = a + j * n;
      const double akj = cj[k];
      if (akj != 0.0) {
        hb_lu_col_sub(n - k - 1, akj, ck + k + 1, cj + k + 1);
      }
    }
  }
  return 0;
}
