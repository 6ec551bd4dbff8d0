/*
 * hb_thermal_mass.c — the gas amount of a thermal scene's discrete state, and the correction
 * of the fields' rates that holds it constant (hb_thermal.h, docs/thermal.md "The gas amount").
 *
 * The gas amount (T4), or with vapour the non-condensable gas's (V6), is the quadrature
 *
 *   m(y) = p x^3 sum_j w_j q(theta_j, k_j),   q = (1 - k)/(mr theta),  mr = 1 + k (r_v - 1)
 *
 * (q = 1/theta for a dry gas; node 0 is the wall, theta_w = 1 + e and k_w there from the
 * wall's condition).  (T1)-(T3) conserve the continuous amount, their collocation only to
 * its error, which on a violent collapse is large (the thin cold layer at the wall is not
 * resolved at the collapse: 4 % of the gas at N = 25).  With thermal.conserve_gas the rates
 * of phi at the inner nodes get c g_j (C1), g_j = K~_j (d phi = K~ d theta: every inner node's
 * theta changes by the same amount; direction() says why this one), with c the one number for
 * which
 *
 *   dm/dtau = grad m . (f + c g) = 0:   c = -A/B,  A = grad m . f,  B = grad m . g < 0,   (C2)
 *
 * so that the semi-discrete system conserves m exactly.  (T1)/(V1) is untouched, so the
 * energy identity of docs/thermal.md "Energy" still holds exactly; c vanishes as the
 * collocation converges (A is its error).
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include "hb_thermal.h"
#include "hb_vec.h"
#include "hb_thermal_jac_pt.h" /* generated: the wall's partials (derive/scene_thermal_jac.py) */

/* q and its partials q_theta, q_k at one node */
static inline void q_node(const hb_thermal *th, double theta, double k, double *q, double *qt,
                          double *qk) {
  if (!th->mt) {
    *q = 1.0 / theta;
    *qt = -*q * *q;
    *qk = 0.0;
    return;
  }
  const double mr = 1.0 + k * (th->rv - 1.0);
  *q = (1.0 - k) / (mr * theta);
  *qt = -*q / theta;
  *qk = -th->rv / (mr * mr * theta);
}

/* hb_thermal_mass_grad with theta at the inner nodes in tn[1 ..] where tn is not NULL */
static double mass_grad(const hb_thermal *th, const double *y, double e, double kw,
                        const double *tn, double *gm) {
  const int N = th->n, M = th->m, po = 2 + N - 1, ko = th->koff - 1;
  const double x = y[0], p = y[2], x3 = x * x * x, P = p * x3;
  double Q = 0.0, q, qt, qk;
  const double tw = 1.0 + e;
  q_node(th, tw, kw, &q, &qt, &qk);
  Q += th->w[0] * q;
  const double qt0 = qt, qk0 = qk;
  for (int j = 1; j < N; j++) {
    const double t = tn != NULL ? tn[j] : hb_thermal_theta(th->ka, y[2 + j]);
    q_node(th, t, th->mt ? y[ko + j] : 0.0, &q, &qt, &qk);
    Q += th->w[j] * q;
    if (gm != NULL) {
      gm[2 + j] = P * th->w[j] * qt / (th->ka * t + th->kb); /* d theta/d phi = 1/K~ (T5) */
      if (th->mt) {
        gm[ko + j] = P * th->w[j] * qk;
      }
    }
  }
  if (gm == NULL) {
    return P * Q;
  }
  gm[0] = 3.0 * p * x * x * Q;
  gm[1] = 0.0;
  gm[2] = x3 * Q;
  for (int k = 1; k < M - 1; k++) {
    gm[po + k] = 0.0;
  }
  const double P0 = P * th->w[0];
  if (M == 0 && th->mt) { /* k_w(p) at T_inf (V3) */
    const double ps = th->psa * exp(-th->psb);
    gm[2] += P0 * qk0 * (-kw * kw * th->rv / ps);
  } else if (M > 0) {
    /* e of the wall's condition, a function of G = D1_0 . phi, H = E1_0 . psi (inner nodes)
     * and, with vapour, Gk = D1_0 . k and p (M3), (M3') */
    double G = 0.0, H = 0.0, Gk = 0.0;
    for (int k = 1; k < N; k++) {
      G += th->d1[k] * y[2 + k];
      Gk += th->mt ? th->d1[k] * y[ko + k] : 0.0;
    }
    for (int k = 1; k < M - 1; k++) {
      H += th->e1[k] * y[po + k];
    }
    double eG, eH, eGk = 0.0, ep = 0.0, de = qt0, dp = 0.0;
    if (!th->mt) {
      double mw[3];
      hb_thermal_pt_mwall(G, H, th->d1[0], th->e1[0], th->ka, th->km, mw);
      eG = mw[1], eH = mw[2];
    } else {
      double W[15];
      hb_thermal_pt_vmwall(e, p, G, H, Gk, th->d1[0], th->e1[0], th->ka, th->kb, th->kva, th->kvb,
                           th->km, th->lam, th->rv, th->psa, th->psb, W);
      eG = -W[2] / W[1], eH = -W[3] / W[1], eGk = -W[4] / W[1], ep = -W[5] / W[1];
      de = qt0 + qk0 * W[10]; /* k_w = k_w(e, p) */
      dp = qk0 * W[11];
    }
    for (int k = 1; k < N; k++) {
      gm[2 + k] += P0 * de * eG * th->d1[k];
      if (th->mt) {
        gm[ko + k] += P0 * de * eGk * th->d1[k];
      }
    }
    for (int k = 1; k < M - 1; k++) {
      gm[po + k] += P0 * de * eH * th->e1[k];
    }
    gm[2] += P0 * (de * ep + dp);
  }
  return P * Q;
}

double hb_thermal_mass_grad(const hb_thermal *th, const double *y, double e, double kw,
                            double *gm) {
  return mass_grad(th, y, e, kw, NULL, gm);
}

/* (T4) of a dry gas at the cold-liquid wall (theta_w = 1): Q = w_0 + sum w_j/theta_j with
 * 1/theta = (1 + s)/(1 + s + 2 phi), s = sqrt(1 + 2 ka phi) (T5), one square root and one
 * division a node where theta and then 1/theta took two divisions: the per-step diagnostic
 * was 5.6 % of an imrv2_bubtherm run (perf, N = 25) */
HB_VEC_CLONES static double mass_dry(const hb_thermal *th, const double *y) {
  const double *w = th->w, ka = th->ka, *phi = y + 2;
  const int N = th->n;
  /* the nodes' terms first (the square roots and divisions vectorise), then their sum in the
   * order of j: with the gas held by CVODE (hb_solver.c) this runs at every right-hand side,
   * and the serial loop was 14 % of a run (perf, imrv2_bubtherm N = 25) */
  double t[HB_THERMAL_MAX_POINTS];
  for (int j = 1; j < N; j++) {
    const double f = phi[j], s = sqrt(1.0 + 2.0 * ka * f);
    t[j] = w[j] * ((1.0 + s) / (1.0 + s + 2.0 * f));
  }
  double Q = w[0];
  for (int j = 1; j < N; j++) {
    Q += t[j];
  }
  return y[2] * y[0] * y[0] * y[0] * Q;
}

double hb_thermal_mass(const hb_thermal *th, const double *y) {
  if (th->m == 0 && !th->mt) {
    return mass_dry(th, y);
  }
  double e = 0.0, kw = 0.0;
  if ((th->m > 0 || th->mt) && hb_thermal_wall_state(th, y, &e, &kw) != 0) {
    return NAN;
  }
  return hb_thermal_mass_grad(th, y, e, kw, NULL);
}

int hb_thermal_p_of_mass(const hb_thermal *th, double m0, double *y) {
  if (!th->mt) {
    /* a dry gas: m = p S(x, phi, psi), S independent of p (the wall's e of (M3) is p's only
     * through the vapour) */
    y[2] = 1.0;
    y[2] = m0 / hb_thermal_mass(th, y);
    return isfinite(y[2]) && y[2] > 0.0 ? 0 : -1;
  }
  /* with vapour the wall's k_w (V3) (and, with the medium, its e (M3')) depend on p: Newton
   * on m(p) = m0 from the caller's p, dm/dp from the exact gradient (hb_thermal_mass_grad);
   * m is nearly linear in p (only the wall node's term is not), so two or three iterations */
  double gm[HB_THERMAL_MAX_DIM + 2], d = INFINITY;
  for (int it = 0; it < 40; it++) {
    double e = 0.0, kw = 0.0;
    if (!(y[2] > 0.0) || hb_thermal_wall_state(th, y, &e, &kw) != 0) {
      return -1;
    }
    const double m = hb_thermal_mass_grad(th, y, e, kw, gm);
    d = (m - m0) / gm[2];
    if (!isfinite(d)) {
      return -1;
    }
    y[2] = y[2] - d > 0.0 ? y[2] - d : 0.5 * y[2];
    if (fabs(d) <= 4.0 * DBL_EPSILON * y[2]) {
      return 0;
    }
  }
  return fabs(d) <= 1e-13 * y[2] ? 0 : -1; /* rounding's limit cycle */
}

/* g_j = K~_j at the inner nodes (0 elsewhere: d phi = K~ d theta, so every inner node's
 * theta moves by the same amount) and, where dg is not NULL, d g_j/d phi_j = ka/K~_j.  Of the
 * directions K~ theta^a tried on imrv2_bubtherm (rtol 1e-10, max |dR|/R_max against N = 128),
 * a = 0 is the most accurate at the resolutions in use: 3.1e-4, 1.1e-4, 4.5e-5 at N = 25, 32,
 * 48, against 7.6e-4, 3.6e-4, 1.1e-5 for a = 1 (a uniform relative change) and 5.7e-4, 3.7e-4,
 * 2.6e-4 without the correction; at N <= 16 all are 1e-3 or worse, and at N = 6 a = 1 ran on
 * to a centre at 4e5 K where a = 0 stops (nonfinite).  theta from tn[1 ..] where tn is not
 * NULL. */
static void direction(const hb_thermal *th, const double *y, const double *tn, double *g,
                      double *dg) {
  memset(g, 0, th->dim * sizeof *g);
  for (int j = 1; j < th->n; j++) {
    const double t = tn != NULL ? tn[j] : hb_thermal_theta(th->ka, y[2 + j]);
    const double K = th->ka * t + th->kb;
    g[2 + j] = K;
    if (dg != NULL) {
      dg[j] = th->ka / K;
    }
  }
}

/* A = grad m . f and B = grad m . g with f = (v, ., dp, dydt[3 ..]) (dm/dv = 0) */
static void a_b(const hb_thermal *th, const double *y, const double *gm, double dp,
                const double *dydt, const double *g, double *A, double *B) {
  double a = gm[0] * y[1] + gm[2] * dp, b = 0.0;
  for (size_t i = 3; i < th->dim; i++) {
    a += gm[i] * dydt[i];
    b += gm[i] * g[i];
  }
  *A = a, *B = b;
}

/* hb_thermal_conserve on a dry gas at the cold-liquid wall, in one pass: with r_j = 1/theta_j,
 * m = P Q, Q = w_0 + sum w_j r_j, grad m . g = -P sum w_j r_j^2 and grad m . F = P [Q (3 v/x +
 * dp/p) - sum w_j r_j^2 F_j/K~_j], so c = [Q (3 v/x + dp/p) - sum w_j r_j^2 F_j/K~_j]/sum w_j r_j^2
 * (P cancels).  The general path (mass_grad) costs twice as much here, where it is most used. */
HB_VEC_CLONES static int conserve_dry(const hb_thermal *th, const double *y, double dp,
                                      double *dydt) {
  const double *tn = th->tn, *w = th->w;
  double Q = w[0], S = 0.0, F = 0.0;
  for (int j = 1; j < th->n; j++) {
    /* one division a node: 1/(theta K~) gives both r = K~/(theta K~) and 1/K~ */
    const double K = th->ka * tn[j] + th->kb, inv = 1.0 / (tn[j] * K), r = K * inv;
    const double wr2 = w[j] * r * r;
    Q += w[j] * r;
    S += wr2;
    F += wr2 * dydt[2 + j] * (tn[j] * inv);
  }
  const double c = (Q * (3.0 * y[1] / y[0] + dp / y[2]) - F) / S;
  if (!isfinite(c)) {
    return -1;
  }
  for (int j = 1; j < th->n; j++) {
    dydt[2 + j] += c * (th->ka * tn[j] + th->kb);
  }
  return 0;
}

int hb_thermal_conserve(const hb_thermal *th, const double *y, double e, double kw, double dp,
                        double *dydt) {
  if (th->m == 0 && !th->mt) {
    return conserve_dry(th, y, dp, dydt);
  }
  /* theta at the inner nodes from the right-hand side just evaluated (th->tn), and g = K~
   * (direction()) from it: the same values direction() computes, without a second square root
   * and division per node (the correction was 7 % of a run's instructions with them) */
  double gm[HB_THERMAL_MAX_DIM + 2];
  const double *tn = th->tn;
  mass_grad(th, y, e, kw, tn, gm);
  double A = gm[0] * y[1] + gm[2] * dp, B = 0.0;
  for (size_t i = 3; i < th->dim; i++) {
    A += gm[i] * dydt[i];
  }
  for (int j = 1; j < th->n; j++) {
    B += gm[2 + j] * (th->ka * tn[j] + th->kb);
  }
  const double c = -A / B;
  if (!isfinite(c)) {
    return -1;
  }
  for (int j = 1; j < th->n; j++) {
    dydt[2 + j] += c * (th->ka * tn[j] + th->kb);
  }
  return 0;
}

/* grad m at y + h d (the wall re-solved there): 0, or -1 where it is refused */
static int grad_at(const hb_thermal *th, const double *y, const double *d, double h, double *gm) {
  double z[HB_THERMAL_MAX_DIM + 2], e = 0.0, kw = 0.0;
  for (size_t i = 0; i < th->dim; i++) {
    z[i] = y[i] + h * d[i];
  }
  if ((th->m > 0 || th->mt) && hb_thermal_wall_state(th, z, &e, &kw) != 0) {
    return -1;
  }
  return isfinite(hb_thermal_mass_grad(th, z, e, kw, gm)) ? 0 : -1;
}

/* H_m d = d/dh grad m(y + h d) at h = 0, by the fourth-order central difference
 * [8 (g(h) - g(-h)) - (g(2h) - g(-2h))]/(12 h) with a step that moves no component by more
 * than 1e-3 of itself (1e-6 absolutely near 0): truncation ~1e-12 and rounding ~1e-13 of
 * grad m's scale (the second-order stencil's best, at 1e-5, was ~1e-9 either way: measured in
 * thermal.test_thermal_jac).  0 in hd where a shifted state is refused (the Jacobian is then
 * the uncorrected system's there, a Newton matrix still). */
static void hess_dir(const hb_thermal *th, const double *y, const double *d, double *hd) {
  double r = 0.0;
  for (size_t i = 0; i < th->dim; i++) {
    r = fmax(r, fabs(d[i]) / fmax(fabs(y[i]), 1e-3));
  }
  memset(hd, 0, th->dim * sizeof *hd);
  if (!(r > 0.0) || !isfinite(r)) {
    return;
  }
  const double h = 1e-3 / r;
  double g1[HB_THERMAL_MAX_DIM + 2], g2[HB_THERMAL_MAX_DIM + 2];
  double g3[HB_THERMAL_MAX_DIM + 2], g4[HB_THERMAL_MAX_DIM + 2];
  if (grad_at(th, y, d, h, g1) != 0 || grad_at(th, y, d, -h, g2) != 0 ||
      grad_at(th, y, d, 2.0 * h, g3) != 0 || grad_at(th, y, d, -2.0 * h, g4) != 0) {
    return;
  }
  for (size_t i = 0; i < th->dim; i++) {
    hd[i] = (8.0 * (g1[i] - g2[i]) - (g3[i] - g4[i])) / (12.0 * h);
  }
}

/* H_m d in closed form for a dry gas on the cold-liquid wall, where m = p x^3 Q,
 * Q = w_0 + sum_j w_j r_j, r = 1/theta(phi): with K~ = ka theta + kb (d theta/d phi = 1/K~, (T5)),
 * r' = -r^2/K~ and r'' = 2 r^3/K~^2 + ka r^2/K~^3, the only second partials are
 * m_xx = 6 p x Q, m_xp = 3 x^2 Q, m_x phi_j = 3 p x^2 w_j r'_j, m_p phi_j = x^3 w_j r'_j and
 * m_phi_j phi_j = p x^3 w_j r''_j (m_pp = 0, no phi_j phi_k with j != k): O(N), where
 * hess_dir's differences cost four gradients (a Jacobian of a Rosenbrock step, which needs the
 * exact one, spent a third of its time there).  thermal.test_thermal_jac checks the Jacobian
 * built on it against differences of the corrected right-hand side.  Both products at once,
 * H_m d into hd and H_m d2 into hd2, from theta at the inner nodes in tn[1 ..]. */
static void hess_dry(const hb_thermal *th, const double *y, const double *tn, const double *d,
                     const double *d2, double *hd, double *hd2) {
  const int N = th->n;
  const double x = y[0], p = y[2], x2 = x * x, x3 = x2 * x;
  double Q = th->w[0], Qd = 0.0, Qd2 = 0.0;
  memset(hd, 0, th->dim * sizeof *hd);
  memset(hd2, 0, th->dim * sizeof *hd2);
  for (int j = 1; j < N; j++) {
    const double t = tn[j], r = 1.0 / t;
    const double ik = 1.0 / (th->ka * t + th->kb), r1 = -r * r * ik;
    const double r2 = 2.0 * r * r * r * ik * ik + th->ka * r * r * ik * ik * ik;
    const double wr1 = th->w[j] * r1;
    Q += th->w[j] * r;
    Qd += wr1 * d[2 + j];
    Qd2 += wr1 * d2[2 + j];
    hd[2 + j] = 3.0 * p * x2 * wr1 * d[0] + x3 * wr1 * d[2] + p * x3 * th->w[j] * r2 * d[2 + j];
    hd2[2 + j] = 3.0 * p * x2 * wr1 * d2[0] + x3 * wr1 * d2[2] + p * x3 * th->w[j] * r2 * d2[2 + j];
  }
  hd[0] = 6.0 * p * x * Q * d[0] + 3.0 * x2 * Q * d[2] + 3.0 * p * x2 * Qd;
  hd[2] = 3.0 * x2 * Q * d[0] + x3 * Qd;
  hd2[0] = 6.0 * p * x * Q * d2[0] + 3.0 * x2 * Q * d2[2] + 3.0 * p * x2 * Qd2;
  hd2[2] = 3.0 * x2 * Q * d2[0] + x3 * Qd2;
}

/* HB_VEC_CLONES: the row sums of J^T grad m and the correction's rows at four doubles a vector */
HB_VEC_CLONES int hb_thermal_conserve_jac(hb_thermal *th, const double *y, double *dfdy) {
  const size_t n = th->dim;
  const int N = th->n;
  double f[HB_THERMAL_MAX_DIM + 2], gm[HB_THERMAL_MAX_DIM + 2], g[HB_THERMAL_MAX_DIM + 2];
  double dg[HB_THERMAL_MAX_POINTS], hf[HB_THERMAL_MAX_DIM + 2], hg[HB_THERMAL_MAX_DIM + 2];
  double e = 0.0, kw = 0.0, dp, A, B;
  const int rc = hb_thermal_rhs_raw(th, y, &dp, f);
  if (rc != 0) {
    return rc;
  }
  if ((th->m > 0 || th->mt) && hb_thermal_wall_state(th, y, &e, &kw) != 0) {
    return -1;
  }
  /* a dry gas: theta at the inner nodes as hb_thermal_rhs_raw just left them in th->tn (the
   * same values to the bit), for the gradient, the direction and H_m f, H_m g, where each had
   * taken a square root and two divisions a node again (a fifth of this function, perf) */
  const int dry = th->m == 0 && !th->mt;
  mass_grad(th, y, e, kw, dry ? th->tn : NULL, gm);
  direction(th, y, dry ? th->tn : NULL, g, dg);
  a_b(th, y, gm, dp, f, g, &A, &B);
  const double c = -A / B;
  if (!isfinite(c)) {
    return -1;
  }
  f[0] = y[1], f[1] = 0.0, f[2] = dp; /* dm/dv = 0: f[1] is never used */
  if (dry) {
    hess_dry(th, y, th->tn, f, g, hf, hg);
  } else {
    hess_dir(th, y, f, hf);
    hess_dir(th, y, g, hg);
  }
  /* grad c = -(grad A)/B + A (grad B)/B^2, grad A = H_m f + J^T grad m (J: the uncorrected
   * rows in dfdy; its row of v is not used, dm/dv = 0), grad B = H_m g + (dg/dy)^T grad m */
  double gc[HB_THERMAL_MAX_DIM + 2], jt[HB_THERMAL_MAX_DIM + 2];
  /* J^T grad m as a sum of J's rows (each column's terms in the order of r, as a column's dot
   * product would, but along rows, contiguous: the strided serial sums were most of this
   * function, perf at N = 25) */
  for (size_t col = 0; col < n; col++) {
    jt[col] = 0.0;
  }
  for (size_t r = 0; r < n; r++) {
    const double *row = dfdy + r * n, gr = gm[r];
    if (r == 1) {
      for (size_t col = 0; col < n; col++) {
        jt[col] += 0.0;
      }
      continue;
    }
    for (size_t col = 0; col < n; col++) {
      jt[col] += gr * row[col];
    }
  }
  for (size_t col = 0; col < n; col++) {
    double gb = hg[col];
    if (col >= 3 && col < (size_t)N + 2) {
      gb += dg[col - 2] * gm[col];
    }
    gc[col] = -(hf[col] + jt[col]) / B + A * gb / (B * B);
  }
  for (int j = 1; j < N; j++) {
    double *row = dfdy + (size_t)(2 + j) * n;
    for (size_t col = 0; col < n; col++) {
      row[col] += g[2 + j] * gc[col];
    }
    row[2 + j] += c * dg[j];
  }
  return 0;
}
