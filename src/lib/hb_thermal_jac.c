/*
 * hb_thermal_jac.c — the Jacobian of hb_rhs_thermal (hb_thermal_jac.h, docs/thermal.md).
 *
 * With g = gamma, theta(phi) of (T5), K~ = ka theta + kb, the wall gradient
 * s = sum_k D1[0][k] phi_k and, at node j >= 1, fp = sum_k D_jk phi_k and lap = sum_k L_jk phi_k
 * (D = D1, L = D2 + 2 D1/y_j; at the centre D = 0 and L = 3 D2):
 *
 *   pd  = (3/x) [(g - 1) chi s/x - g p v]                                     (T1)
 *   u   = [(g - 1) chi fp/x - x y_j pd/3] / (g p)                              (T2)
 *   f_j = a B - (u - y_j v) fp/x,   a = K~ (g - 1) theta/(g p),  B = pd + chi lap/x^2  (T3)
 *
 * and, since d theta/d phi = 1/K~, da/dphi_j = (g - 1)(ka theta + K~)/(g p K~).  The
 * derivatives below follow by the chain rule; the row of v by finite differences (header).
 */
#include "hb_thermal_jac.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "hb_internal.h"

int hb_thermal_jac_covers(const hb_thermal *th) {
  return th != NULL && th->n >= 2 && th->dim == (size_t)th->n + 2;
}

/* theta from phi (T5), as hb_thermal.c */
static double theta_of(const hb_thermal *th, double phi) {
  return 1.0 + 2.0 * phi / (1.0 + sqrt(1.0 + 2.0 * th->ka * phi));
}

/* Row 1 (dv/dtau) by forward differences: columns x, v, p; the phi columns through the one
 * direction that moves the wall gradient s (dv/dtau sees phi only in dp/dtau, (T1)); tau. */
static int row_v(double tau, const double y[], const double *f0, double *dfdy, double dfdt[],
                 hb_rhs_ctx *c, double *yy, double *f1) {
  const hb_thermal *th = c->th;
  const size_t n = th->dim;
  const int N = th->n;
  const double *w = th->d1; /* row 0: s = sum_k w_k phi_k */
  memcpy(yy, y, n * sizeof *yy);
  for (size_t j = 0; j < 3; j++) {
    const double h = sqrt(DBL_EPSILON) * fmax(fabs(y[j]), 1e-3);
    yy[j] = y[j] + h;
    const int st = hb_rhs_thermal(tau, yy, f1, c);
    yy[j] = y[j];
    if (st != 0) {
      return st;
    }
    dfdy[n + j] = (f1[1] - f0[1]) / h;
  }
  double ww = 0.0, s = 0.0;
  for (int k = 1; k < N; k++) {
    ww += w[k] * w[k];
    s += w[k] * y[2 + k];
  }
  const double h = sqrt(DBL_EPSILON) * fmax(fabs(s), 1.0);
  for (int k = 1; k < N; k++) {
    yy[2 + k] = y[2 + k] + h * w[k] / ww; /* moves s by h */
  }
  int st = hb_rhs_thermal(tau, yy, f1, c);
  if (st != 0) {
    return st;
  }
  const double dvds = (f1[1] - f0[1]) / h;
  for (int k = 1; k < N; k++) {
    dfdy[n + 2 + (size_t)k] = dvds * w[k];
  }
  const double ht = sqrt(DBL_EPSILON) * fmax(fabs(tau), 1e-3);
  st = hb_rhs_thermal(tau + ht, y, f1, c);
  if (st != 0) {
    return st;
  }
  dfdt[1] = (f1[1] - f0[1]) / ht;
  return 0;
}

int hb_thermal_jacobian(double tau, const double y[], double *dfdy, double dfdt[], void *vctx) {
  hb_rhs_ctx *c = vctx;
  const hb_thermal *th = c->th;
  const size_t n = th->dim;
  const int N = th->n;
  double f0[HB_THERMAL_MAX_DIM], f1[HB_THERMAL_MAX_DIM], yy[HB_THERMAL_MAX_DIM];
  int st = hb_rhs_thermal(tau, y, f0, c);
  if (st != 0) {
    return st;
  }
  memset(dfdy, 0, n * n * sizeof *dfdy);
  memset(dfdt, 0, n * sizeof *dfdt); /* only the row of v depends on tau (forcing) */
  const double x = y[0], v = y[1], p = y[2], g = th->gamma, chi = th->chi;
  const double *d1 = th->d1, *d2 = th->d2;
  /* row 0: dx/dtau = v */
  dfdy[1] = 1.0;
  /* row 2: pd (T1); column 2 + k is phi_k */
  double s = 0.0;
  for (int k = 1; k < N; k++) {
    s += d1[k] * y[2 + k];
  }
  const double pd = 3.0 / x * ((g - 1.0) * chi * s / x - g * p * v);
  const double pd_x = -pd / x - 3.0 * (g - 1.0) * chi * s / (x * x * x);
  const double pd_v = -3.0 * g * p / x, pd_p = -3.0 * g * v / x;
  const double cphi = 3.0 * (g - 1.0) * chi / (x * x); /* pd_phi_k = cphi D1[0][k] */
  double *r2 = dfdy + 2 * n;
  r2[0] = pd_x, r2[1] = pd_v, r2[2] = pd_p;
  for (int k = 1; k < N; k++) {
    r2[2 + k] = cphi * d1[k];
  }
  /* rows 2 + j, j = 1 .. N - 1: (T3) */
  for (int j = 1; j < N; j++) {
    const int centre = j == N - 1;
    const double yj = th->y[j], *a1 = d1 + (size_t)j * N, *a2 = d2 + (size_t)j * N;
    double fp = 0.0, lap = 0.0;
    for (int k = 1; k < N; k++) {
      const double Dk = centre ? 0.0 : a1[k];
      const double Lk = centre ? 3.0 * a2[k] : a2[k] + 2.0 * a1[k] / yj;
      fp += Dk * y[2 + k];
      lap += Lk * y[2 + k];
    }
    const double t = theta_of(th, y[2 + j]), K = th->ka * t + th->kb;
    const double a = K * (g - 1.0) * t / (g * p), B = pd + chi * lap / (x * x);
    const double u = ((g - 1.0) * chi * fp / x - x * yj * pd / 3.0) / (g * p);
    const double q = u - yj * v; /* the relative velocity in y */
    double *r = dfdy + (size_t)(2 + j) * n;
    const double u_x =
        (-(g - 1.0) * chi * fp / (x * x) - yj * pd / 3.0 - x * yj * pd_x / 3.0) / (g * p);
    r[0] = a * (pd_x - 2.0 * chi * lap / (x * x * x)) - u_x * fp / x + q * fp / (x * x);
    const double u_v = -x * yj * pd_v / (3.0 * g * p);
    r[1] = a * pd_v - (u_v - yj) * fp / x;
    const double u_p = -u / p - x * yj * pd_p / (3.0 * g * p);
    r[2] = -a * B / p + a * pd_p - u_p * fp / x;
    for (int k = 1; k < N; k++) {
      const double Dk = centre ? 0.0 : a1[k];
      const double Lk = centre ? 3.0 * a2[k] : a2[k] + 2.0 * a1[k] / yj;
      const double pdk = cphi * d1[k];
      const double u_k = ((g - 1.0) * chi * Dk / x - x * yj * pdk / 3.0) / (g * p);
      r[2 + k] = a * (pdk + chi * Lk / (x * x)) - (u_k * fp + q * Dk) / x;
    }
    r[2 + j] += (g - 1.0) * (th->ka * t + K) / (g * p * K) * B;
  }
  return row_v(tau, y, f0, dfdy, dfdt, c, yy, f1);
}
