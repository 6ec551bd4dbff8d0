/* hb_ros_inline.h — an L-stable Rosenbrock stepper for small stiff systems, as a template with
 * the interface of hb_rk_inline.h (PFX##state, init, step, dense, y, dydt, y_prev; fields t,
 * nsteps, nrejected, nrhs), so that a time loop written for the explicit pairs runs it too.
 *
 * Why: in the fig-4 map's corner G >= 1.7 MPa, f <= 50 kHz the response is quasi-static
 * (amplitude 0.002 - 0.012) but the bubble's natural period (~0.3 us at G = 10 MPa) limits
 * every explicit pair by stability; that corner is 23% of the map's RHS evaluations (20x20
 * sample, dop853, rtol 1e-7).  Measured at G = 10 MPa, f = 10 kHz (15 cycles, 1.5 ms):
 * dop853 rtol 1e-7: 23155 steps, 279590 RHS (atol 1e-7: 5737 steps, 77815 RHS, but the map's
 * error in that corner grows to 5.8e-4); this method at rtol 1e-3, atol 1e-5: 1034 steps,
 * 5908 RHS, amplitude within 1.2e-6.  On the whole 100x100 map, choosing it a priori where
 * the linearised natural frequency is > 50x the forcing's and the static response < 0.05
 * (bench/map_bench.py numbers, driver change proposed, not wired in here): CPU 13.2 s ->
 * 11.0 s on 2 threads, max error 1.7e-6 -> 3.2e-6.
 *
 * Method: the modified Rosenbrock triple of Shampine & Reichelt, "The MATLAB ODE suite", SIAM
 * J. Sci. Comput. 18 (1997) 1-22, §3 (MATLAB's ode23s): order 2, L-stable, with an embedded
 * error estimate of order 3 and a free continuous extension of order 2.  With d = 1/(2+sqrt 2),
 * e32 = 6 + sqrt 2, W = I - h d J, J = df/dy(t, y), T = df/dt(t, y):
 *   F0 = f(t, y)                                       (FSAL: F2 of the previous step)
 *   k1 = W^-1 (F0 + h d T)
 *   F1 = f(t + h/2, y + h/2 k1),   k2 = W^-1 (F1 - k1) + k1
 *   y_new = y + h k2,              F2 = f(t + h, y_new)
 *   k3 = W^-1 (F2 - e32 (k2 - F1) - 2 (k1 - F0) + h d T)
 *   err = h/6 (k1 - 2 k2 + k3)
 *   y(t + s h) = y + h (s (1 - s) k1 + s (s - 2 d) k2) / (1 - 2 d)
 * J and T by forward differences (Shampine & Reichelt's numjac idea, plain): dim + 1 RHS
 * evaluations per step, so 2 + dim + 1 per step in all (5 for the bubble).  J is formed once
 * per step and reused by the retries of that step.
 *
 * Step control (as ode23s): h_new = h min(5, max(0.2, 0.8 err^(-1/3))), no growth after a
 * rejection; the error norm, the landing on t_end, the RHS-refusal handling (retry with h/4),
 * max_steps, h_min and HB_RK_MAX_CONSECUTIVE_REJECTIONS are those of hb_rk_inline.h.
 *
 * Needs HB_RK_DIM (<= 8) and HB_RK_RHS(t, y, dy, params); HB_RK_PREFIX as in hb_rk_inline.h
 * (default hb_ros_).  HB_RK_METHOD is ignored (there is one method).  No heap.
 */
#ifndef HB_ROS_INLINE_COMMON_H
#define HB_ROS_INLINE_COMMON_H

#include <float.h>
#include <math.h>
#include <string.h>

#include "hb_rk.h"

#define HB_ROS_D 0.29289321881345248      /* 1 / (2 + sqrt 2) */
#define HB_ROS_E32 7.4142135623730950     /* 6 + sqrt 2 */
#define HB_ROS_DENSE_C 2.4142135623730950 /* 1 / (1 - 2 d) = 1 + sqrt 2 */
#define HB_ROS_SAFETY 0.8
#define HB_ROS_FACMIN 0.2
#define HB_ROS_FACMAX 5.0

#endif /* HB_ROS_INLINE_COMMON_H */

#ifndef HB_RK_DIM
#error "hb_ros_inline.h needs HB_RK_DIM"
#endif
#ifndef HB_RK_RHS
#error "hb_ros_inline.h needs HB_RK_RHS"
#endif
#ifndef HB_RK_PREFIX
#define HB_RK_PREFIX hb_ros_
#endif
#define HB_ROS__C2(a, b) a##b
#define HB_ROS__C(a, b) HB_ROS__C2(a, b)
#define HB_ROS__F(name) HB_ROS__C(HB_RK_PREFIX, name)
#define HB_ROS__S HB_ROS__F(state)
#define HB_ROS__N HB_RK_DIM
#define HB_ROS__CALL(s, t, y, dy) (HB_RK_RHS((t), (y), (dy), (s)->params))

typedef struct {
  void *params;
  hb_rk_control ctl;
  double y[2][HB_ROS__N];    /* current and previous state (roles: yc) */
  double f[2][HB_ROS__N];    /* f at them (FSAL) */
  double k[2][2][HB_ROS__N]; /* k1, k2 of the committed [kc] and the trial step, for dense */
  double ytr[HB_ROS__N], ftr[HB_ROS__N];
  double lu[HB_ROS__N][HB_ROS__N]; /* LU of W, row pivots */
  int piv[HB_ROS__N];
  double jac[HB_ROS__N][HB_ROS__N], dfdt[HB_ROS__N];
  double t, t_prev, h;
  int yc, kc, ready, jac_ok;
  long nsteps, nrejected, nrhs;
} HB_ROS__S;

static inline const double *HB_ROS__F(y)(const HB_ROS__S *s) {
  return s->y[s->yc];
}

static inline const double *HB_ROS__F(y_prev)(const HB_ROS__S *s) {
  return s->y[1 - s->yc];
}

static inline const double *HB_ROS__F(dydt)(const HB_ROS__S *s) {
  return s->f[s->yc];
}

static inline double HB_ROS__F(probe)(const double *v) {
  double acc = 0.0;
  for (int i = 0; i < HB_ROS__N; ++i)
    acc += v[i] - v[i];
  return acc;
}

/* J and T at the current point by forward differences: increment sqrt(eps) max(|y_j|, 1) (the
 * states of a solver are scaled to O(1)), and sqrt(eps) max(|t|, h) in t. */
static inline int HB_ROS__F(jacobian)(HB_ROS__S *s, double h) {
  const double *y = s->y[s->yc], *f0 = s->f[s->yc];
  double yp[HB_ROS__N], fp[HB_ROS__N];
  memcpy(yp, y, sizeof yp);
  for (int j = 0; j < HB_ROS__N; ++j) {
    const double dj = 1.4901161193847656e-08 * (fabs(y[j]) > 1.0 ? fabs(y[j]) : 1.0);
    yp[j] = y[j] + dj;
    const double del = yp[j] - y[j]; /* the increment actually represented */
    const int rc = HB_ROS__CALL(s, s->t, yp, fp);
    s->nrhs++;
    if (rc != 0)
      return rc;
    for (int i = 0; i < HB_ROS__N; ++i)
      s->jac[i][j] = (fp[i] - f0[i]) / del;
    yp[j] = y[j];
  }
  const double at = fabs(s->t) > h ? fabs(s->t) : h;
  const double tp = s->t + 1.4901161193847656e-08 * at, dt = tp - s->t;
  const int rc = HB_ROS__CALL(s, tp, y, fp);
  s->nrhs++;
  if (rc != 0)
    return rc;
  for (int i = 0; i < HB_ROS__N; ++i)
    s->dfdt[i] = (fp[i] - f0[i]) / dt;
  s->jac_ok = isfinite(HB_ROS__F(probe)(s->dfdt)) && isfinite(HB_ROS__F(probe)(&s->jac[0][0]));
  return s->jac_ok ? 0 : 1;
}

/* LU with partial pivoting of W = I - h d J; returns 1 if W is singular. */
static inline int HB_ROS__F(factor)(HB_ROS__S *s, double h) {
  const double hd = h * HB_ROS_D;
  for (int i = 0; i < HB_ROS__N; ++i)
    for (int j = 0; j < HB_ROS__N; ++j)
      s->lu[i][j] = (i == j ? 1.0 : 0.0) - hd * s->jac[i][j];
  for (int c = 0; c < HB_ROS__N; ++c) {
    int p = c;
    for (int i = c + 1; i < HB_ROS__N; ++i)
      if (fabs(s->lu[i][c]) > fabs(s->lu[p][c]))
        p = i;
    s->piv[c] = p;
    if (!(s->lu[p][c] != 0.0) || !isfinite(s->lu[p][c]))
      return 1;
    if (p != c)
      for (int j = 0; j < HB_ROS__N; ++j) {
        const double tmp = s->lu[c][j];
        s->lu[c][j] = s->lu[p][j];
        s->lu[p][j] = tmp;
      }
    for (int i = c + 1; i < HB_ROS__N; ++i) {
      const double m = s->lu[i][c] / s->lu[c][c];
      s->lu[i][c] = m;
      for (int j = c + 1; j < HB_ROS__N; ++j)
        s->lu[i][j] -= m * s->lu[c][j];
    }
  }
  return 0;
}

static inline void HB_ROS__F(solve)(const HB_ROS__S *s, double *b) {
  for (int c = 0; c < HB_ROS__N; ++c) {
    const int p = s->piv[c];
    if (p != c) {
      const double tmp = b[c];
      b[c] = b[p];
      b[p] = tmp;
    }
    for (int i = c + 1; i < HB_ROS__N; ++i)
      b[i] -= s->lu[i][c] * b[c];
  }
  for (int i = HB_ROS__N - 1; i >= 0; --i) {
    double acc = b[i];
    for (int j = i + 1; j < HB_ROS__N; ++j)
      acc -= s->lu[i][j] * b[j];
    b[i] = acc / s->lu[i][i];
  }
}

static inline int HB_ROS__F(init)(HB_ROS__S *s, void *params, double t0, const double *y0,
                                  const hb_rk_control *ctl) {
  memset(s, 0, sizeof *s);
  s->t = s->t_prev = t0;
  if (!ctl || !y0 || !isfinite(t0) || !(ctl->rtol >= 0.0) || !(ctl->atol >= 0.0) ||
      !(ctl->rtol + ctl->atol > 0.0) || !isfinite(ctl->rtol + ctl->atol) || !(ctl->h_init >= 0.0) ||
      !(ctl->h_min >= 0.0) || !(ctl->h_max >= 0.0) ||
      !isfinite(ctl->h_init + ctl->h_min + ctl->h_max) ||
      (ctl->h_max > 0.0 && ctl->h_min > ctl->h_max) || !isfinite(HB_ROS__F(probe)(y0)))
    return HB_RK_E_INVALID;
  s->params = params;
  s->ctl = *ctl;
  memcpy(s->y[0], y0, sizeof s->y[0]);
  memcpy(s->y[1], y0, sizeof s->y[1]);
  const int rc = HB_ROS__CALL(s, t0, s->y[0], s->f[0]);
  s->nrhs++;
  if (rc < 0)
    return HB_RK_E_RHS_FATAL;
  if (rc > 0 || !isfinite(HB_ROS__F(probe)(s->f[0])))
    return HB_RK_E_NONFINITE;
  memcpy(s->f[1], s->f[0], sizeof s->f[1]);
  double h = ctl->h_init;
  if (!(h > 0.0)) {
    /* first guess of Hairer's HINIT: 0.01 |y| / |f| in the scaled norm (the error control
     * corrects it within a few steps; a rejection costs one retry) */
    double dnf = 0.0, dny = 0.0;
    for (int i = 0; i < HB_ROS__N; ++i) {
      const double sk = ctl->atol + ctl->rtol * fabs(y0[i]);
      dnf += (s->f[0][i] / sk) * (s->f[0][i] / sk);
      dny += (y0[i] / sk) * (y0[i] / sk);
    }
    h = (dnf <= 1e-10 || dny <= 1e-10 || !isfinite(dnf + dny)) ? 1e-6 : 0.01 * sqrt(dny / dnf);
  }
  if (ctl->h_max > 0.0 && h > ctl->h_max)
    h = ctl->h_max;
  s->h = h;
  s->ready = 1;
  return HB_RK_OK;
}

/* One trial of size h into ytr, ftr and the trial k1, k2; 0 with *err, > 0 refused or not
 * finite, < 0 fatal. */
static inline int HB_ROS__F(attempt)(HB_ROS__S *s, double h, double t_new, double *err) {
  const double *y = s->y[s->yc], *f0 = s->f[s->yc];
  double *k1 = s->k[1 - s->kc][0], *k2 = s->k[1 - s->kc][1];
  double k3[HB_ROS__N], tmp[HB_ROS__N], f1[HB_ROS__N];
  if (HB_ROS__F(factor)(s, h) != 0)
    return 1;
  const double hd = h * HB_ROS_D;
  for (int i = 0; i < HB_ROS__N; ++i)
    k1[i] = f0[i] + hd * s->dfdt[i];
  HB_ROS__F(solve)(s, k1);
  for (int i = 0; i < HB_ROS__N; ++i)
    tmp[i] = y[i] + 0.5 * h * k1[i];
  int rc = HB_ROS__CALL(s, s->t + 0.5 * h, tmp, f1);
  s->nrhs++;
  if (rc != 0)
    return rc;
  for (int i = 0; i < HB_ROS__N; ++i)
    k2[i] = f1[i] - k1[i];
  HB_ROS__F(solve)(s, k2);
  for (int i = 0; i < HB_ROS__N; ++i) {
    k2[i] += k1[i];
    s->ytr[i] = y[i] + h * k2[i];
  }
  rc = HB_ROS__CALL(s, t_new, s->ytr, s->ftr);
  s->nrhs++;
  if (rc != 0)
    return rc;
  for (int i = 0; i < HB_ROS__N; ++i)
    k3[i] = s->ftr[i] - HB_ROS_E32 * (k2[i] - f1[i]) - 2.0 * (k1[i] - f0[i]) + hd * s->dfdt[i];
  HB_ROS__F(solve)(s, k3);
  double sum = 0.0, probe = 0.0;
  for (int i = 0; i < HB_ROS__N; ++i) {
    const double e = h / 6.0 * (k1[i] - 2.0 * k2[i] + k3[i]);
    const double ay = fabs(y[i]), an = fabs(s->ytr[i]);
    const double sc = s->ctl.atol + s->ctl.rtol * (ay > an ? ay : an);
    const double q = sc > 0.0 ? e / sc : (e == 0.0 ? 0.0 : HUGE_VAL);
    sum += q * q;
    probe += (s->ytr[i] - s->ytr[i]) + (s->ftr[i] - s->ftr[i]);
  }
  if (!isfinite(probe))
    return 1;
  *err = sqrt(sum / HB_ROS__N);
  return isnan(*err) ? 1 : 0;
}

/* Takes one accepted step towards t_end (the contract of hb_rk_step in hb_rk.h). */
static inline int HB_ROS__F(step)(HB_ROS__S *s, double t_end) {
  if (!s->ready)
    return HB_RK_E_NOT_READY;
  if (!(t_end > s->t))
    return HB_RK_E_INVALID;
  if (s->ctl.max_steps > 0 && s->nsteps >= s->ctl.max_steps)
    return HB_RK_E_MAX_STEPS;
  double h = s->h;
  int nrej = 0, nonfinite = 0;
  s->jac_ok = 0;
  for (;;) {
    if (s->ctl.h_max > 0.0 && h > s->ctl.h_max)
      h = s->ctl.h_max;
    double hs = h, t_new;
    int clipped = 0;
    if (s->t + 1.01 * h >= t_end) {
      hs = t_end - s->t;
      t_new = t_end;
      clipped = 1;
    } else {
      t_new = s->t + hs;
      if (hs < s->ctl.h_min || t_new == s->t)
        return nonfinite ? HB_RK_E_NONFINITE : HB_RK_E_STEP_UNDERFLOW;
    }
    int rc = 0;
    if (!s->jac_ok)
      rc = HB_ROS__F(jacobian)(s, hs);
    double err = 0.0;
    if (rc == 0)
      rc = HB_ROS__F(attempt)(s, hs, t_new, &err);
    if (rc < 0)
      return HB_RK_E_RHS_FATAL;
    if (rc == 0 && err <= 1.0) {
      double fac = err > 0.0 ? HB_ROS_SAFETY * pow(err, -1.0 / 3.0) : HB_ROS_FACMAX;
      fac = fac > HB_ROS_FACMAX ? HB_ROS_FACMAX : (fac < HB_ROS_FACMIN ? HB_ROS_FACMIN : fac);
      double hnew = hs * fac;
      if (nrej > 0 && hnew > hs)
        hnew = hs;
      if (clipped && hnew < h && nrej == 0)
        hnew = h;
      s->yc = 1 - s->yc;
      memcpy(s->y[s->yc], s->ytr, sizeof s->ytr);
      memcpy(s->f[s->yc], s->ftr, sizeof s->ftr);
      s->kc = 1 - s->kc;
      s->t_prev = s->t;
      s->t = t_new;
      s->h = hnew;
      s->nsteps++;
      return HB_RK_OK;
    }
    s->nrejected++;
    nrej++;
    if (rc > 0) {
      nonfinite = 1;
      s->jac_ok = 0; /* a refused Jacobian evaluation is retried with the smaller step */
      h = hs * 0.25;
    } else {
      nonfinite = 0;
      double fac = err < HUGE_VAL ? HB_ROS_SAFETY * pow(err, -1.0 / 3.0) : HB_ROS_FACMIN;
      h = hs * (fac < HB_ROS_FACMIN ? HB_ROS_FACMIN : fac);
    }
    if (nrej >= HB_RK_MAX_CONSECUTIVE_REJECTIONS)
      return nonfinite ? HB_RK_E_NONFINITE : HB_RK_E_REJECTIONS;
  }
}

/* Continuous extension on [t_prev, t] (order 2, no RHS evaluation). */
static inline int HB_ROS__F(dense)(HB_ROS__S *s, double t, double *y_out) {
  if (!s->ready)
    return HB_RK_E_NOT_READY;
  if (t == s->t) {
    memcpy(y_out, s->y[s->yc], sizeof s->y[0]);
    return HB_RK_OK;
  }
  if (s->nsteps == 0 || !(t >= s->t_prev && t <= s->t))
    return HB_RK_E_INVALID;
  const double *y0 = s->y[1 - s->yc];
  const double h = s->t - s->t_prev, th = (t - s->t_prev) / h;
  const double w1 = th * (1.0 - th) * HB_ROS_DENSE_C,
               w2 = th * (th - 2.0 * HB_ROS_D) * HB_ROS_DENSE_C;
  const double *k1 = s->k[s->kc][0], *k2 = s->k[s->kc][1];
  for (int i = 0; i < HB_ROS__N; ++i)
    y_out[i] = y0[i] + h * (w1 * k1[i] + w2 * k2[i]);
  return HB_RK_OK;
}

#undef HB_ROS__C2
#undef HB_ROS__C
#undef HB_ROS__F
#undef HB_ROS__S
#undef HB_ROS__N
#undef HB_ROS__CALL
#undef HB_RK_PREFIX
#undef HB_RK_DIM
#undef HB_RK_RHS
#undef HB_RK_METHOD
