/*
 * hb_model_support.h — numerical helpers for GENERATED model code only (the runtime never
 * includes this).  Hand-written once so that every generated model shares one tested copy.
 *
 * Written by hand rather than taken from GSL: these run inside every right-hand-side
 * evaluation of models without a closed-form E, must not allocate (gsl_integration_qag needs a
 * workspace) and must be bit-for-bit reproducible; each is a few lines.
 */
#ifndef HB_MODEL_SUPPORT_H
#define HB_MODEL_SUPPORT_H

#include <math.h>

typedef double (*hb_model_fn)(double x, const double *p);

/* Σ w_i f(a + x_i h) for Gauss–Legendre nodes x_i, weights w_i on [0, 1]:
 * ∫_a^{a+h} f ≈ h · hb_gl_sum(...). */
static inline double hb_gl_sum(hb_model_fn f, double a, double h, const double *p, int n,
                               const double *x, const double *w) {
  double s = 0.0;
  for (int i = 0; i < n; i++) {
    s += w[i] * f(a + x[i] * h, p);
  }
  return s;
}

/* ∫_{a}^{a+h} f(e^s) e^s ds by one n-point Gauss–Legendre panel. */
static inline double hb_gl_log_panel(hb_model_fn g, double a, double h, const double *p, int n,
                                     const double *x, const double *w) {
  double s = 0.0;
  for (int i = 0; i < n; i++) {
    const double e = exp(a + x[i] * h);
    s += w[i] * g(e, p) * e;
  }
  return s * h;
}

/* E(L) = ∫_1^L g(λ) dλ = ∫_0^{ln L} g(e^s) e^s ds by adaptive Gauss–Legendre: panels of width
 * <= `panel` in s, each halved until |GL(a,b) − GL(a,m) − GL(m,b)| <= rtol·|GL(a,m) + GL(m,b)|
 * or `max_depth` halvings.  Fixed stack, no allocation.  derive/elastic.py documents the
 * accuracy this reaches (measured against mpmath, recorded in each generated banner). */
static inline double hb_quad_log(hb_model_fn g, double L, const double *p, int n, const double *x,
                                 const double *w, double panel, double rtol, int max_depth) {
  const double s_end = log(L);
  if (!(s_end != 0.0)) {
    return 0.0;
  }
  int np = (int)ceil(fabs(s_end) / panel);
  if (np < 1) {
    np = 1;
  }
  const double hp = s_end / np;
  double total = 0.0;
  for (int k = 0; k < np; k++) {
    double sa[64], sh[64], sv[64];
    int sd[64];
    int top = 0;
    sa[0] = k * hp;
    sh[0] = hp;
    sv[0] = hb_gl_log_panel(g, sa[0], hp, p, n, x, w);
    sd[0] = 0;
    top = 1;
    while (top > 0) {
      top--;
      const double a = sa[top], h = sh[top], whole = sv[top];
      const int d = sd[top];
      const double left = hb_gl_log_panel(g, a, 0.5 * h, p, n, x, w);
      const double right = hb_gl_log_panel(g, a + 0.5 * h, 0.5 * h, p, n, x, w);
      const double both = left + right;
      if (!(fabs(both - whole) > rtol * fabs(both)) || d >= max_depth || top > 60) {
        total += both;
        continue;
      }
      /* push right first so that the left half is integrated first (deterministic order) */
      sa[top] = a + 0.5 * h;
      sh[top] = 0.5 * h;
      sv[top] = right;
      sd[top] = d + 1;
      top++;
      sa[top] = a;
      sh[top] = 0.5 * h;
      sv[top] = left;
      sd[top] = d + 1;
      top++;
    }
  }
  return total;
}

/* Edge of the valid stretch interval on one side of L = 1 (dir = +1 or −1): the predicate
 * ok(L, p) must hold on an interval around 1.  Marches s = ln L outward by doubling, then
 * bisects.  Returns 0 or +inf when ok still holds at L = 1e∓100. */
static inline double hb_domain_edge(int (*ok)(double L, const double *p), const double *p,
                                    double dir) {
  const double s_far = 230.0; /* ln(1e100) */
  double s_ok = 0.0, s_bad = 0.0;
  int found = 0;
  for (double s = 1e-3; s <= s_far; s *= 2.0) {
    if (!ok(exp(dir * s), p)) {
      s_bad = s;
      found = 1;
      break;
    }
    s_ok = s;
  }
  if (!found) {
    if (ok(exp(dir * s_far), p)) {
      return dir > 0 ? INFINITY : 0.0;
    }
    s_bad = s_far;
  }
  for (int i = 0; i < 200 && s_bad - s_ok > 1e-15 * s_bad; i++) {
    const double m = 0.5 * (s_ok + s_bad);
    if (ok(exp(dir * m), p)) {
      s_ok = m;
    } else {
      s_bad = m;
    }
  }
  return exp(dir * s_ok);
}

#endif /* HB_MODEL_SUPPORT_H */
