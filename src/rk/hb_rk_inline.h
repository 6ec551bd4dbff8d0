/* hb_rk_inline.h — the one implementation of the embedded Runge–Kutta steppers, as a template.
 *
 * Include it after defining any of:
 *   HB_RK_PREFIX  name prefix of the generated type and functions        (default hb_rki_)
 *   HB_RK_DIM     fixed dimension: arrays live inside the state, no heap (default: runtime n)
 *   HB_RK_RHS(t, y, dydt, params)   an expression (e.g. a static inline function call) that
 *                 evaluates the RHS; no function pointer is stored   (default: s->f, hb_rk_rhs)
 *   HB_RK_METHOD  pointer to a tableau of hb_rk_tableaux.h, e.g. (&hb_rk_method_dopri5), fixed at
 *                 compile time so that its coefficients fold         (default: s->m at run time)
 * It defines (all static inline, PFX = HB_RK_PREFIX):
 *   PFX##state, PFX##init, PFX##step, PFX##dense, PFX##y, PFX##dydt, PFX##y_prev
 * and, without HB_RK_DIM, PFX##work_size / PFX##attach to hand it caller-owned buffers.
 * The macros are #undef'd at the end, so the header can be instantiated several times in one
 * translation unit with different prefixes.
 *
 * Example (a generated specialised solver):
 *   static inline int my_rhs(double t, const double *y, double *dy, void *p) { ... }
 *   #define HB_RK_PREFIX my_
 *   #define HB_RK_DIM 2
 *   #define HB_RK_METHOD (&hb_rk_method_dopri5)
 *   #define HB_RK_RHS(t, y, dy, p) my_rhs(t, y, dy, p)
 *   #include "hb_rk_inline.h"
 *   ... my_state s; my_init(&s, params, t0, y0, &ctl); while (my_step(&s, t_end) == 0) ...
 *
 * The library (hb_rk.c) is this template instantiated with a function pointer and a run-time
 * dimension, so both give bit-identical results for the same problem (tested).  No heap
 * allocation happens here at all.
 *
 * Algorithm (Hairer, Nørsett & Wanner, Solving ODEs I, §II.4–II.6, as in DOPRI5/DOP853):
 * error norm err = sqrt(1/n sum_i (h sum_j e_j k_ji / sc_i)^2), sc_i = atol + rtol
 * max(|y_i|, |ynew_i|) (DOP853: Hairer's combination of its 5th- and 3rd-order estimates);
 * PI control h_new = h err^(-alpha) err_prev^beta with alpha = 1/(q+1) - 0.75 beta, safety 0.9,
 * ratio clamped to [facmin, facmax] and no growth right after a rejection; FSAL; Hairer's
 * automatic initial step.  A trial whose RHS returns > 0, or whose new state, FSAL derivative
 * or error estimate is not finite, is rejected and retried with h/4; after
 * HB_RK_MAX_CONSECUTIVE_REJECTIONS the step fails instead of being accepted.
 */
#ifndef HB_RK_INLINE_COMMON_H
#define HB_RK_INLINE_COMMON_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "hb_rk.h"
#include "hb_rk_tableaux.h"

#define HB_RK__CAT2(a, b) a##b
#define HB_RK__CAT(a, b) HB_RK__CAT2(a, b)

#define HB_RK_SAFETY 0.9
#define HB_RK_NONFINITE_SHRINK 0.25
#define HB_RK_STIFF_LIMIT 2.0 /* reject trials with h lambda above this many x* (see step) */
#define HB_RK_LOG2_1EM4 (-13.287712379549449) /* log2(1e-4): Hairer's floor on err_prev */

/* sc-scaled value, robust to sc == 0 (pure relative control of a zero component). */
static inline double hb_rk__scaled(double v, double sc) {
  if (sc > 0.0)
    return v / sc;
  return v == 0.0 ? 0.0 : HUGE_VAL;
}

/* log2 and exp2 for the step-size controller, where 3 digits would do: relative error below
 * 1e-7 and no libm call; the PI factor err^alpha / err_prev^beta then costs one of each per
 * step (log2 of err_prev is kept).  log2 returns -HUGE_VAL for x <= 0 and falls back to libm
 * for subnormal or non-finite x; exp2 saturates outside [-1000, 1000]. */
static inline double hb_rk__log2(double x) {
  uint64_t u;
  memcpy(&u, &x, sizeof u);
  const int bexp = (int)((u >> 52) & 0x7ff);
  if (!(x > 0.0))
    return -HUGE_VAL;
  if (bexp == 0 || bexp == 0x7ff)
    return log2(x);
  int e = bexp - 1023;
  u = (u & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL;
  double m;
  memcpy(&m, &u, sizeof m); /* x = m 2^e, m in [1, 2) */
  if (m > 1.4142135623730951) {
    m *= 0.5;
    e += 1;
  }
  /* log2(m) = (2/ln 2) atanh(t), t = (m-1)/(m+1), |t| < 0.172: odd series to t^7 */
  const double t = (m - 1.0) / (m + 1.0), t2 = t * t;
  return e + t * (2.8853900817779268 +
                  t2 * (0.9617966939259756 + t2 * (0.5770780163555854 + t2 * 0.4121985831111324)));
}

static inline double hb_rk__exp2(double y) {
  if (!(y > -1000.0))
    return 0.0;
  if (!(y < 1000.0))
    return HUGE_VAL;
  const double n = (double)(long)(y + (y >= 0.0 ? 0.5 : -0.5)); /* nearest integer */
  const double f = (y - n) * 0.6931471805599453;                /* |f| <= ln2/2 */
  /* e^f, Taylor to f^7: error < 4e-9 */
  const double ef =
      1.0 +
      f * (1.0 + f * (0.5 + f * (1.0 / 6 +
                                 f * (1.0 / 24 + f * (1.0 / 120 + f * (1.0 / 720 + f / 5040))))));
  const uint64_t pb = (uint64_t)((long)n + 1023) << 52;
  double p2;
  memcpy(&p2, &pb, sizeof p2);
  return ef * p2;
}

#endif /* HB_RK_INLINE_COMMON_H */

/* ------------------------------------------------------------------ template instantiation */
#ifndef HB_RK_PREFIX
#define HB_RK_PREFIX hb_rki_
#endif
#define HB_RK__F(name) HB_RK__CAT(HB_RK_PREFIX, name)
#define HB_RK__S HB_RK__F(state)

#ifdef HB_RK_DIM
#define HB_RK__N(s) ((size_t)(HB_RK_DIM))
#define HB_RK__K(s, set, j) ((s)->kbuf[(set)][(j)])
#define HB_RK__Y(s, idx) ((s)->ybuf[(idx)])
#define HB_RK__P(s, k) ((s)->pbuf[(k)])
#else
#define HB_RK__N(s) ((s)->n)
#define HB_RK__K(s, set, j)                                                                        \
  ((s)->kbuf + ((size_t)(set) * (size_t)HB_RK__M(s)->stages_dense + (size_t)(j)) * (s)->n)
#define HB_RK__Y(s, idx) ((s)->ybuf + (size_t)(idx) * (s)->n)
#define HB_RK__P(s, k) ((s)->pbuf + (size_t)(k) * (s)->n)
#endif

#ifdef HB_RK_METHOD
#define HB_RK__M(s) (HB_RK_METHOD)
#else
#define HB_RK__M(s) ((s)->m)
#endif

/* With the tableau and the dimension fixed at compile time, unroll the stage and component
 * loops completely so that the coefficients fold into the code and zero ones vanish (the
 * operations and their order are unchanged, so results stay bit-identical to the library). */
#if defined(HB_RK_METHOD) && defined(__clang__)
#define HB_RK__UNROLL_S _Pragma("clang loop unroll(full)")
#elif defined(HB_RK_METHOD) && defined(__GNUC__)
#define HB_RK__UNROLL_S _Pragma("GCC unroll 16")
#else
#define HB_RK__UNROLL_S
#endif
#if defined(HB_RK_DIM) && defined(__clang__)
#define HB_RK__UNROLL_N _Pragma("clang loop unroll(full)")
#elif defined(HB_RK_DIM) && defined(__GNUC__)
#define HB_RK__UNROLL_N _Pragma("GCC unroll 8")
#else
#define HB_RK__UNROLL_N
#endif

#ifdef HB_RK_RHS
#define HB_RK__CALL(s, t, y, dy) (HB_RK_RHS((t), (y), (dy), (s)->params))
#else
#define HB_RK__CALL(s, t, y, dy) ((s)->f((t), (y), (dy), (s)->params))
#endif

typedef struct {
#ifndef HB_RK_METHOD
  const hb_rk_method *m;
#endif
#ifndef HB_RK_RHS
  hb_rk_rhs f;
#endif
  void *params;
#ifdef HB_RK_DIM
  double kbuf[2][HB_RK_MAX_STAGES][HB_RK_DIM];    /* committed and trial stage sets */
  double ybuf[3][HB_RK_DIM];                      /* y, y_prev, trial y (roles rotate) */
  double tmp[HB_RK_DIM];                          /* stage argument */
  double pbuf[HB_RK_MAX_DENSE_DEGREE][HB_RK_DIM]; /* dense-output coefficients, see dense */
  double ystf[2 * HB_RK_DIM]; /* argument and raw value of stage s-1 (stiffness test) */
#else
  size_t n;
  double *kbuf, *ybuf, *tmp, *pbuf, *ystf; /* caller-owned, see work_size (ystf: 2 n) */
#endif
  hb_rk_control ctl;
  double t, t_prev; /* current time and start of the last accepted step */
  double h;         /* proposed next step (> 0) */
  double lfacold;   /* log2 of the previous accepted error (>= 1e-4), for the PI controller */
  int kc;           /* committed stage set (0/1); its last stage is f(t, y) */
  int yc, yp, yn;   /* roles of ybuf: current, previous, trial */
  int dense_ready;  /* extra dense stages of the committed step evaluated, pbuf filled */
  int ready;        /* init succeeded */
  long nsteps, nrejected, nrhs;
} HB_RK__S;

#ifndef HB_RK_DIM
/* Doubles of workspace needed for dimension n (stage sets, 3 states, one stage argument, the
 * dense-output coefficients, the argument and value of stage s-1). */
static inline size_t HB_RK__F(work_size)(const hb_rk_method *m, size_t n) {
  return (2 * (size_t)m->stages_dense + 6 + (size_t)m->dense_degree) * n;
}

static inline void HB_RK__F(attach)(HB_RK__S *s,
#ifndef HB_RK_METHOD
                                    const hb_rk_method *m,
#endif
                                    size_t n, double *work) {
  memset(s, 0, sizeof *s);
#ifndef HB_RK_METHOD
  s->m = m;
#endif
  s->n = n;
  s->kbuf = work;
  s->ybuf = work + 2 * (size_t)HB_RK__M(s)->stages_dense * n;
  s->tmp = s->ybuf + 3 * n;
  s->pbuf = s->tmp + n;
  s->ystf = s->pbuf + (size_t)HB_RK__M(s)->dense_degree * n;
}
#endif

static inline const double *HB_RK__F(y)(const HB_RK__S *s) {
  return HB_RK__Y(s, s->yc);
}

static inline const double *HB_RK__F(y_prev)(const HB_RK__S *s) {
  return HB_RK__Y(s, s->yp);
}

static inline const double *HB_RK__F(dydt)(const HB_RK__S *s) {
  return HB_RK__K(s, s->kc, HB_RK__M(s)->stages - 1);
}

/* Sum of (x - x) over the vector: 0 if all finite, NaN otherwise (never overflows). */
static inline double HB_RK__F(nonfinite_probe)(const double *v, size_t n) {
  double acc = 0.0;
  for (size_t i = 0; i < n; ++i)
    acc += v[i] - v[i];
  return acc;
}

/* Hairer's starting step (Solving ODEs I, §II.4, algorithm of DOPRI5's HINIT). */
static inline int HB_RK__F(hinit)(HB_RK__S *s, double *h_out) {
  const hb_rk_method *m = HB_RK__M(s);
  const size_t n = HB_RK__N(s);
  const double *y0 = HB_RK__Y(s, s->yc);
  const double *f0 = HB_RK__F(dydt)(s);
  double *y1 = s->tmp;
  double *f1 = HB_RK__K(s, 1 - s->kc, 0);
  const double hmax = s->ctl.h_max;
  double dnf = 0.0, dny = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double sk = s->ctl.atol + s->ctl.rtol * fabs(y0[i]);
    const double a = hb_rk__scaled(f0[i], sk), b = hb_rk__scaled(y0[i], sk);
    dnf += a * a;
    dny += b * b;
  }
  dnf /= (double)n;
  dny /= (double)n;
  double h = (dnf <= 1e-10 || dny <= 1e-10 || !isfinite(dnf) || !isfinite(dny))
                 ? 1e-6
                 : sqrt(dny / dnf) * 0.01;
  if (hmax > 0.0 && h > hmax)
    h = hmax;
  int ok = 0;
  for (int tries = 0; tries < 20 && !ok; ++tries) {
    for (size_t i = 0; i < n; ++i)
      y1[i] = y0[i] + h * f0[i];
    const int rc = HB_RK__CALL(s, s->t + h, y1, f1);
    s->nrhs++;
    if (rc < 0)
      return HB_RK_E_RHS_FATAL;
    if (rc == 0 && isfinite(HB_RK__F(nonfinite_probe)(f1, n)))
      ok = 1;
    else
      h *= 0.1;
  }
  if (!ok) {
    *h_out = h; /* the step loop will keep shrinking it if the RHS keeps failing */
    return HB_RK_OK;
  }
  double der2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double sk = s->ctl.atol + s->ctl.rtol * fabs(y0[i]);
    const double d = hb_rk__scaled(f1[i] - f0[i], sk);
    der2 += d * d;
  }
  der2 = sqrt(der2 / (double)n) / h;
  const double der12 = fmax(fabs(der2), sqrt(dnf));
  const double h1 = (der12 <= 1e-15 || !isfinite(der12)) ? fmax(1e-6, h * 1e-3)
                                                         : pow(0.01 / der12, 1.0 / m->order);
  h = fmin(100.0 * h, h1);
  if (hmax > 0.0 && h > hmax)
    h = hmax;
  *h_out = h;
  return HB_RK_OK;
}

static inline int HB_RK__F(init)(HB_RK__S *s,
#ifndef HB_RK_RHS
                                 hb_rk_rhs f,
#endif
                                 void *params, double t0, const double *y0,
                                 const hb_rk_control *ctl) {
  const size_t n = HB_RK__N(s);
  /* roles and counters first, so that the state is well defined even if we fail below */
  s->ready = 0;
  s->kc = 0;
  s->yc = 0;
  s->yp = 1;
  s->yn = 2;
  s->t = s->t_prev = t0;
  s->h = 0.0;
  s->nsteps = s->nrejected = s->nrhs = 0;
  s->dense_ready = 0;
  s->lfacold = HB_RK_LOG2_1EM4;
  if (!ctl || !y0 || !isfinite(t0) || !(ctl->rtol >= 0.0) || !(ctl->atol >= 0.0) ||
      !(ctl->rtol + ctl->atol > 0.0) || !isfinite(ctl->rtol + ctl->atol) || !(ctl->h_init >= 0.0) ||
      !(ctl->h_min >= 0.0) || !(ctl->h_max >= 0.0) ||
      !isfinite(ctl->h_init + ctl->h_min + ctl->h_max) ||
      (ctl->h_max > 0.0 && ctl->h_min > ctl->h_max))
    return HB_RK_E_INVALID;
#ifndef HB_RK_RHS
  if (!f)
    return HB_RK_E_INVALID;
  s->f = f;
#endif
  if (!isfinite(HB_RK__F(nonfinite_probe)(y0, n)))
    return HB_RK_E_INVALID;
  s->params = params;
  s->ctl = *ctl;
  memcpy(HB_RK__Y(s, s->yc), y0, n * sizeof(double));
  memcpy(HB_RK__Y(s, s->yp), y0, n * sizeof(double));
  double *f0 = HB_RK__K(s, s->kc, HB_RK__M(s)->stages - 1);
  const int rc = HB_RK__CALL(s, t0, HB_RK__Y(s, s->yc), f0);
  s->nrhs++;
  if (rc < 0)
    return HB_RK_E_RHS_FATAL;
  if (rc > 0 || !isfinite(HB_RK__F(nonfinite_probe)(f0, n)))
    return HB_RK_E_NONFINITE;
  double h = ctl->h_init;
  if (!(h > 0.0)) {
    const int rc2 = HB_RK__F(hinit)(s, &h);
    if (rc2 != HB_RK_OK)
      return rc2;
  }
  if (ctl->h_max > 0.0 && h > ctl->h_max)
    h = ctl->h_max;
  s->h = h;
  s->ready = 1;
  return HB_RK_OK;
}

/* Stage sums are formed in differences from the first stage, D_j = k_j - k_1, using the row-sum
 * and consistency conditions:  sum_j a_ij k_j = c_i k_1 + sum_{j>1} a_ij D_j,  sum_j b_j k_j =
 * k_1 + sum_{j>1} b_j D_j,  sum_j e_j k_j = sum_{j>1} e_j D_j,  sum_i b_i(theta) k_i = theta k_1 +
 * sum_{i>1} b_i(theta) D_i.  D_j = O(h), so the round-off of the large coefficients (|a_ij| up to
 * ~200 in vern65) is multiplied by O(h) instead of O(1): without this, vern65's fixed-step
 * error on Kepler stalls near 1e-11 and decays only like h (measured); with it, it reaches the
 * usual ~1e-13 floor.  Stored: k_1 and the FSAL stage k_s raw, every other stage as D_j. */
static inline double HB_RK__F(dsum)(const HB_RK__S *s, int set, const double *w, int from, int to,
                                    int fsal, size_t d) {
  double acc = 0.0;
  HB_RK__UNROLL_S
  for (int j = from; j < to; ++j)
    if (w[j] != 0.0)
      acc += w[j] *
             (j == fsal ? HB_RK__K(s, set, j)[d] - HB_RK__K(s, set, 0)[d] : HB_RK__K(s, set, j)[d]);
  return acc;
}

/* One trial step of size h from (t, y) into the trial stage set and the trial state.
 * Returns 0 (error estimate in *err, possibly > 1 or +inf; stiffness estimate h*lambda in
 * *hlam, 0 if it cannot be formed), > 0 if the RHS asked for a smaller step or a value is not
 * finite, < 0 if the RHS failed fatally. */
static inline int HB_RK__F(attempt)(HB_RK__S *s, double h, double t_new, double *err,
                                    double *hlam) {
  const hb_rk_method *m = HB_RK__M(s);
  const size_t n = HB_RK__N(s);
  const int S = m->stages, Sd = m->stages_dense;
  const int tr = 1 - s->kc;
  const double *y = HB_RK__Y(s, s->yc);
  double *yn = HB_RK__Y(s, s->yn);
  double *tmp = s->tmp;
  double *k1 = HB_RK__K(s, tr, 0);
  memcpy(k1, HB_RK__K(s, s->kc, S - 1), n * sizeof(double)); /* FSAL */
  HB_RK__UNROLL_S
  for (int i = 1; i < S - 1; ++i) {
    const double *ai = m->a + (size_t)i * (size_t)Sd;
    HB_RK__UNROLL_N
    for (size_t d = 0; d < n; ++d)
      tmp[d] = y[d] + h * (m->c[i] * k1[d] + HB_RK__F(dsum)(s, tr, ai, 1, i, -1, d));
    double *ki = HB_RK__K(s, tr, i);
    const int rc = HB_RK__CALL(s, s->t + m->c[i] * h, tmp, ki);
    s->nrhs++;
    if (rc != 0)
      return rc;
    if (i == S - 2) {
      memcpy(s->ystf, tmp, n * sizeof(double));
      memcpy(s->ystf + n, ki, n * sizeof(double));
    }
    HB_RK__UNROLL_N
    for (size_t d = 0; d < n; ++d)
      ki[d] -= k1[d];
  }
  HB_RK__UNROLL_N
  for (size_t d = 0; d < n; ++d)
    yn[d] = y[d] + h * (k1[d] + HB_RK__F(dsum)(s, tr, m->b, 1, S - 1, -1, d));
  double *fs = HB_RK__K(s, tr, S - 1);
  const int rc = HB_RK__CALL(s, t_new, yn, fs);
  s->nrhs++;
  if (rc != 0)
    return rc;
  double sum = 0.0, sum3 = 0.0, probe = 0.0;
  HB_RK__UNROLL_N
  for (size_t d = 0; d < n; ++d) {
    const double e = HB_RK__F(dsum)(s, tr, m->e, 1, S, S - 1, d);
    const double ay = fabs(y[d]), an = fabs(yn[d]); /* (fmax is a libm call in C11 mode) */
    const double sc = s->ctl.atol + s->ctl.rtol * (ay > an ? ay : an);
    const double q = hb_rk__scaled(h * e, sc);
    sum += q * q;
    if (m->e3) {
      const double e3 = HB_RK__F(dsum)(s, tr, m->e3, 1, S, S - 1, d);
      const double q3 = hb_rk__scaled(h * e3, sc);
      sum3 += q3 * q3;
    }
    probe += (yn[d] - yn[d]) + (fs[d] - fs[d]);
  }
  if (!isfinite(probe))
    return 1;
  /* Stiffness, as in Hairer's DOPRI5/DOP853 (Solving ODEs II, §IV.2): stage s-1 and the FSAL
   * stage s both sit at t + h (c = 1), at states Y and y_new, so
   *   h lambda ~ h |f(y_new) - f(Y)| / |y_new - Y|,
   * 0 when y_new = Y.  Both differences are taken between the values actually passed to and
   * returned by the RHS: a difference formed from the stages' weights instead can lie below
   * the rounding of y, where the quotient is noise (test_rk's fixed-step runs saw it).  The
   * norm is the error test's (components over sc): in plain units the Jacobian of a collapse
   * (R/R0 ~ 0.01, Rdot/U ~ 1e3) is far from normal and |J dy|/|dy| overstates its
   * eigenvalues ~1e5-fold; scaled, its two off-diagonal entries balance (measured on
   * examples/rayleigh_collapse_newtonian.toml: 10 needless rejections at the collapse). */
  {
    double num = 0.0, den = 0.0;
    HB_RK__UNROLL_N
    for (size_t d = 0; d < n; ++d) {
      const double ay = fabs(y[d]), an = fabs(yn[d]);
      const double sc = s->ctl.atol + s->ctl.rtol * (ay > an ? ay : an);
      const double dk = hb_rk__scaled(fs[d] - s->ystf[n + d], sc);
      const double dy = hb_rk__scaled(yn[d] - s->ystf[d], sc);
      num += dk * dk;
      den += dy * dy;
    }
    const double r = den > 0.0 ? h * sqrt(num / den) : 0.0;
    *hlam = isfinite(r) ? r : 0.0;
  }
  if (m->e3) {
    /* DOP853 (Hairer): err = err5^2 / sqrt(n (err5^2 + 0.01 err3^2)), behaves like h^8 */
    double deno = sum + 0.01 * sum3;
    if (!(deno > 0.0))
      deno = 1.0;
    *err = sum / sqrt((double)n * deno);
  } else {
    *err = sqrt(sum / (double)n);
  }
  if (isnan(*err))
    return 1;
  return 0;
}

/* h times the spectral radius of the Jacobian at the trial state (t_new, y_new), for a trial
 * that the stiffness estimate of attempt() flags: the estimate is a norm ratio in one
 * direction and overstates the eigenvalues of a non-normal Jacobian (an oscillating bubble,
 * R/R0 ~ 1 and Rdot/U ~ 1e-2, read h lambda = 15 on steps of h omega < 1), so the flag is
 * confirmed on the Jacobian itself: forward differences, n RHS calls, once per flagged trial,
 * with increments sqrt(eps) max(|y_j|, 1) (the state is meant to be scaled, as the
 * solver's is).  Eigenvalues in closed form for n = 2 (every bubble model); for other n
 * the estimate is returned unchanged.  Returns the estimate if an RHS call fails. */
static inline double HB_RK__F(hlam_jacobian)(HB_RK__S *s, double h, double t_new, double est) {
  const hb_rk_method *m = HB_RK__M(s);
  const size_t n = HB_RK__N(s);
  if (n != 2)
    return est;
  const double *yn = HB_RK__Y(s, s->yn);
  const double *fs = HB_RK__K(s, 1 - s->kc, m->stages - 1);
  double J[2][2];
  for (size_t j = 0; j < 2; ++j) {
    memcpy(s->tmp, yn, n * sizeof(double));
    const double ay = fabs(yn[j]);
    const double dj = 1.4901161193847656e-08 * (ay > 1.0 ? ay : 1.0);
    s->tmp[j] = yn[j] + dj;
    const double dv = s->tmp[j] - yn[j]; /* the increment actually taken */
    const int rc = HB_RK__CALL(s, t_new, s->tmp, s->ystf);
    s->nrhs++;
    if (rc != 0 || !isfinite(HB_RK__F(nonfinite_probe)(s->ystf, n)))
      return est;
    for (size_t i = 0; i < 2; ++i)
      J[i][j] = (s->ystf[i] - fs[i]) / dv;
  }
  const double tr = J[0][0] + J[1][1], det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
  const double disc = 0.25 * tr * tr - det;
  const double rho = disc >= 0.0 ? fabs(0.5 * tr) + sqrt(disc) : sqrt(fabs(det));
  return isfinite(rho) ? h * rho : est;
}

/* Takes one accepted step towards t_end (see hb_rk_step in hb_rk.h). */
static inline int HB_RK__F(step)(HB_RK__S *s, double t_end) {
  if (!s->ready)
    return HB_RK_E_NOT_READY;
  if (!(t_end > s->t))
    return HB_RK_E_INVALID;
  if (s->ctl.max_steps > 0 && s->nsteps >= s->ctl.max_steps)
    return HB_RK_E_MAX_STEPS;
  const hb_rk_method *m = HB_RK__M(s);
  const double expo = 1.0 / (m->err_order + 1) - 0.75 * m->beta;
  double h = s->h;
  int nrej = 0, nonfinite = 0;
  for (;;) {
    if (s->ctl.h_max > 0.0 && h > s->ctl.h_max)
      h = s->ctl.h_max;
    double hs = h, t_new;
    int clipped = 0;
    if (s->t + 1.01 * h >= t_end) { /* land exactly on t_end (stretch at most 1%) */
      hs = t_end - s->t;
      t_new = t_end;
      clipped = 1;
    } else {
      t_new = s->t + hs;
      if (hs < s->ctl.h_min || t_new == s->t)
        return nonfinite ? HB_RK_E_NONFINITE : HB_RK_E_STEP_UNDERFLOW;
    }
    double err = 0.0, hlam = 0.0;
    const int rc = HB_RK__F(attempt)(s, hs, t_new, &err, &hlam);
    if (rc < 0)
      return HB_RK_E_RHS_FATAL;
    /* A step far beyond the stability boundary passes the error test when the state is near
     * a rest point: the perturbation it amplifies is still below the tolerance at the end
     * point, but the continuous extension (extra stages) and the next steps are not.  Stress
     * scene 17653 (docs/robustness.md): dop853 at h lambda ~ 4e3 on a bubble at
     * rest, dense output 1.6e4 rtol off while both ends were R0.  A trial above
     * HB_RK_STIFF_LIMIT x* is rejected and retried just below it, and no proposal goes above
     * it; closer to the boundary the error test sees the growth itself.  The cheap estimate
     * flags, the Jacobian decides (hlam_jacobian).  Measured on a stiff linear test (test_rk,
     * eigenvalues -1 and -1e4, forced from rest): dense error 6e4 tol -> 4e-3 tol, steps
     * 1574 -> 1585 (dop853); retrying at x* instead doubled the trials (878 rejections). */
    const double hlam_max = HB_RK_STIFF_LIMIT * m->stab_real;
    if (rc == 0 && err <= 1.0 && hlam > hlam_max)
      hlam = HB_RK__F(hlam_jacobian)(s, hs, t_new, hlam);
    else
      hlam = 0.0; /* unconfirmed: no cap on the next proposal either */
    if (rc == 0 && err <= 1.0 && hlam > hlam_max) {
      s->nrejected++;
      nrej++;
      nonfinite = 0;
      h = hs * HB_RK_SAFETY * hlam_max / hlam;
      if (nrej >= HB_RK_MAX_CONSECUTIVE_REJECTIONS)
        return HB_RK_E_REJECTIONS;
      continue;
    }
    if (rc == 0 && err <= 1.0) {
      /* PI control: h_new = h / fac, fac = err^alpha / err_prev^beta / safety, clamped */
      const double lerr = hb_rk__log2(err);
      double fac = hb_rk__exp2(expo * lerr - m->beta * s->lfacold) / HB_RK_SAFETY;
      fac =
          fac < 1.0 / m->facmax ? 1.0 / m->facmax : (fac > 1.0 / m->facmin ? 1.0 / m->facmin : fac);
      double hnew = hs / fac;
      if (nrej > 0 && hnew > hs)
        hnew = hs; /* no growth right after a rejection */
      if (clipped && hnew < h && nrej == 0)
        hnew = h; /* the clip, not the error, made this step short */
      if (hlam > 0.0 && hnew > HB_RK_SAFETY * hs * hlam_max / hlam)
        hnew = HB_RK_SAFETY * hs * hlam_max / hlam; /* no proposal that the test above rejects */
      s->lfacold = err > 1e-4 ? lerr : HB_RK_LOG2_1EM4;
      const int old_prev = s->yp;
      s->yp = s->yc;
      s->yc = s->yn;
      s->yn = old_prev;
      s->kc = 1 - s->kc;
      s->t_prev = s->t;
      s->t = t_new;
      s->h = hnew;
      s->nsteps++;
      s->dense_ready = 0;
      return HB_RK_OK;
    }
    s->nrejected++;
    nrej++;
    if (rc > 0) { /* RHS refused the state, or a value is not finite */
      nonfinite = 1;
      h = hs * HB_RK_NONFINITE_SHRINK;
    } else if (!(err < HUGE_VAL)) { /* error estimate overflowed: largest decrease */
      nonfinite = 0;
      h = hs * m->facmin;
    } else {
      nonfinite = 0;
      const double fac = hb_rk__exp2(expo * hb_rk__log2(err)) / HB_RK_SAFETY;
      h = hs / (fac < 1.0 / m->facmin ? fac : 1.0 / m->facmin);
    }
    if (nrej >= HB_RK_MAX_CONSECUTIVE_REJECTIONS)
      return nonfinite ? HB_RK_E_NONFINITE : HB_RK_E_REJECTIONS;
  }
}

/* Continuous extension on [t_prev, t] (see hb_rk_dense in hb_rk.h).
 *
 * y(t_prev + theta h) = y0 + h (theta k_1 + sum_{i>1} b_i(theta) D_i), b_i(theta) = sum_k
 * d_ik theta^(k+1) (Hairer, Nørsett & Wanner I, §II.6), is evaluated as
 *   y0 + h theta (k_1 + sum_k theta^k P_k),   P_k = sum_{i>1} d_ik D_i,
 * with the P_k formed once per accepted step, on the first dense call (with the extra stages
 * of the continuous extension, if any), and each further call a Horner sum in theta: one
 * product-sum per degree instead of one per stage and degree.  The --map mode of a compiled
 * solver probes 7 points of every step, and the per-call stage sums were 25% of the fig-4
 * map's time with dop853 (probe 7 vs probe 1, 0.85 s vs 0.65 s on the 20x20 map, rtol 1e-7;
 * bench/map_bench.py). */
static inline int HB_RK__F(dense)(HB_RK__S *s, double t, double *y_out) {
  if (!s->ready)
    return HB_RK_E_NOT_READY;
  const hb_rk_method *m = HB_RK__M(s);
  const size_t n = HB_RK__N(s);
  if (t == s->t) {
    memcpy(y_out, HB_RK__Y(s, s->yc), n * sizeof(double));
    return HB_RK_OK;
  }
  if (s->nsteps == 0 || !(t >= s->t_prev && t <= s->t))
    return HB_RK_E_INVALID;
  const double *y0 = HB_RK__Y(s, s->yp);
  if (t == s->t_prev) {
    memcpy(y_out, y0, n * sizeof(double));
    return HB_RK_OK;
  }
  const int S = m->stages, Sd = m->stages_dense, deg = m->dense_degree;
  const double h = s->t - s->t_prev;
  const double *k1 = HB_RK__K(s, s->kc, 0);
  if (!s->dense_ready) {
    HB_RK__UNROLL_S
    for (int i = S; i < Sd; ++i) {
      const double *ai = m->a + (size_t)i * (size_t)Sd;
      HB_RK__UNROLL_N
      for (size_t d = 0; d < n; ++d)
        s->tmp[d] = y0[d] + h * (m->c[i] * k1[d] + HB_RK__F(dsum)(s, s->kc, ai, 1, i, S - 1, d));
      double *ki = HB_RK__K(s, s->kc, i);
      const int rc = HB_RK__CALL(s, s->t_prev + m->c[i] * h, s->tmp, ki);
      s->nrhs++;
      if (rc < 0)
        return HB_RK_E_RHS_FATAL;
      if (rc > 0 || !isfinite(HB_RK__F(nonfinite_probe)(ki, n)))
        return HB_RK_E_DENSE_RHS;
      HB_RK__UNROLL_N
      for (size_t d = 0; d < n; ++d)
        ki[d] -= k1[d];
    }
    HB_RK__UNROLL_S
    for (int k = 0; k < deg; ++k) {
      double dk[HB_RK_MAX_STAGES]; /* column k of the dense coefficients: d_ik, i = 0 .. Sd-1 */
      HB_RK__UNROLL_S
      for (int i = 0; i < Sd; ++i)
        dk[i] = m->dense[(size_t)i * (size_t)deg + (size_t)k];
      double *pk = HB_RK__P(s, k);
      HB_RK__UNROLL_N
      for (size_t d = 0; d < n; ++d)
        pk[d] = HB_RK__F(dsum)(s, s->kc, dk, 1, Sd, S - 1, d);
    }
    s->dense_ready = 1;
  }
  const double theta = (t - s->t_prev) / h;
  HB_RK__UNROLL_N
  for (size_t d = 0; d < n; ++d) {
    double p = HB_RK__P(s, deg - 1)[d];
    HB_RK__UNROLL_S
    for (int k = deg - 2; k >= 0; --k)
      p = p * theta + HB_RK__P(s, k)[d];
    y_out[d] = y0[d] + h * theta * (k1[d] + p);
  }
  return HB_RK_OK;
}

#undef HB_RK__F
#undef HB_RK__S
#undef HB_RK__N
#undef HB_RK__K
#undef HB_RK__Y
#undef HB_RK__P
#undef HB_RK__M
#undef HB_RK__CALL
#undef HB_RK__UNROLL_S
#undef HB_RK__UNROLL_N
#undef HB_RK_PREFIX
#undef HB_RK_DIM
#undef HB_RK_RHS
#undef HB_RK_METHOD
