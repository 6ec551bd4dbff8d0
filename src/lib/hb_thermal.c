/*
 * hb_thermal.c — the gas temperature field of a thermal scene (hb_thermal.h, docs/thermal.md).
 *
 * Model (Prosperetti, Crum & Commander 1988, uniform pressure; ideal gas, so
 * rho c_p = gamma p/((gamma - 1) T) and no gas constant is needed), in y = r/R:
 *
 *   dp/dt = (3/R) [(gamma - 1) K dT/dr|_R - gamma p Rdot]                          (T1)
 *   u(r)  = [(gamma - 1) K dT/dr - r dp/dt/3] / (gamma p)                            (T2)
 *   dT/dt|_y = (gamma - 1) T/(gamma p) [dp/dt + (1/r^2) d/dr(r^2 K dT/dr)]
 *              - (u - y Rdot) dT/dr                                                  (T3)
 *
 * with T(R) = T_inf and dT/dr = 0 at r = 0.  (T2) is continuity with (T1) eliminating the
 * density; u(R) = Rdot follows.  Dimensionless (hb_thermal.h), with chi = K_inf T_inf/(R0 U
 * p0) and K~ = K/K_inf = ka theta + kb:
 *
 *   dp/dtau = (3/x) [(gamma - 1) chi theta'(1)/x - gamma p v]
 *   u~ = [(gamma - 1) chi K~ theta'/x - x y dp/dtau/3] / (gamma p)
 *   dtheta/dtau = (gamma - 1) theta/(gamma p) [dp/dtau + chi/x^2 (K~ (theta'' + 2 theta'/y)
 *                 + ka theta'^2)] - (u~ - y v) theta'/x,
 *
 * (' = d/dy).  The state holds not theta but the Kirchhoff variable (as IMRv2 solves it)
 *
 *   phi = int_{T_inf}^{T} K dT' / (K_inf T_inf) = ka (theta^2 - 1)/2 + kb (theta - 1),      (T5)
 *   theta = 1 + 2 phi / (1 + sqrt(1 + 2 ka phi))     (ka + kb = 1; no cancellation),
 *
 * for which the conduction terms are linear, K~ theta' = phi' and
 * (1/y^2)(y^2 K~ theta')' = phi'' + 2 phi'/y (3 phi'' at the centre), and
 *
 *   dphi/dtau = K~ (gamma - 1) theta/(gamma p) [dp/dtau + chi/x^2 (phi'' + 2 phi'/y)]
 *               - (u~ - y v) phi'/x,   u~ = [(gamma - 1) chi phi'/x - x y dp/dtau/3]/(gamma p).
 *
 * The gas amount m ~ p R^3 int_0^1 y^2/T dy (T4) is conserved by (T1)-(T3), and by their
 * collocation only to its error; with thermal.conserve_gas hb_thermal_rhs adds the correction
 * of hb_thermal_mass.c that holds the discrete amount exactly.
 *
 * Discretisation: theta is even in y, so it is collocated at the Chebyshev points
 * cos(pi j/M), M = 2(N - 1), of [-1, 1] with the values at -y_j equal to those at y_j: the
 * derivative matrices of the full grid (Trefethen 2000, Spectral Methods in MATLAB, cheb.m)
 * folded onto the N nodes y_j >= 0.  Spectral accuracy for a smooth even field.
 */
#include "hb_thermal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "hb_vec.h"

void hb_thermal_free(hb_thermal *th) {
  if (th == NULL) {
    return;
  }
  free(th->y);
  free(th->d1);
  free(th->d2);
  free(th->d1t);
  free(th->e1t);
  free(th->w);
  free(th->tp);
  free(th->s);
  free(th->e1);
  free(th->e2);
  free(th->f);
  free(th);
}

/* a (n x n, row-major) transposed into t */
static void transpose(int n, const double *a, double *t) {
  for (int i = 0; i < n; i++) {
    for (int k = 0; k < n; k++) {
      t[(size_t)k * n + i] = a[(size_t)i * n + k];
    }
  }
}

/* o1 += A1 v, o2 += A2 v over the columns k = 1 .. n-1 (A1, A2 transposed: column k at
 * a + k n): each row's terms in the order of k, as its dot product would add them, but the
 * loop over the rows vectorises (a dot product's serial sum does not without reassociation). */
HB_VEC_CLONES static void col_sums(int n, const double *restrict a1, const double *restrict a2,
                                   const double *restrict v, double *restrict o1,
                                   double *restrict o2) {
  for (int k = 1; k < n; k++) {
    const double *c1 = a1 + (size_t)k * n, *c2 = a2 + (size_t)k * n, t = v[k];
    for (int i = 0; i < n; i++) {
      o1[i] += c1[i] * t;
      o2[i] += c2[i] * t;
    }
  }
}

/* Full Chebyshev differentiation matrix on M + 1 points (cheb.m, with the negative-sum
 * trick for the diagonal). */
static void cheb_full(int M, const double *x, double *D) {
  const int P = M + 1;
  for (int i = 0; i < P; i++) {
    double ci = (i == 0 || i == M) ? 2.0 : 1.0;
    double sum = 0.0;
    for (int j = 0; j < P; j++) {
      if (i == j) {
        continue;
      }
      double cj = (j == 0 || j == M) ? 2.0 : 1.0;
      double sgn = ((i + j) % 2 == 0) ? 1.0 : -1.0;
      D[i * P + j] = ci / cj * sgn / (x[i] - x[j]);
      sum += D[i * P + j];
    }
    D[i * P + i] = -sum;
  }
}

/* Clenshaw-Curtis weights on the M + 1 Chebyshev points (clencurt.m, M even). */
static void clencurt(int M, double *w) {
  for (int j = 0; j <= M; j++) {
    if (j == 0 || j == M) {
      w[j] = 1.0 / ((double)M * M - 1.0);
      continue;
    }
    double th = M_PI * j / M, v = 1.0;
    for (int k = 1; k < M / 2; k++) {
      v -= 2.0 * cos(2.0 * k * th) / (4.0 * k * k - 1.0);
    }
    v -= cos(M * th) / ((double)M * M - 1.0);
    w[j] = 2.0 * v / M;
  }
}

/* thermal.grid = "fd2": the discretisation of IMRv2 (f_imr_fd.m, as the peer references'
 * README describes it), for comparing with its trajectories: N nodes uniform in y (node j at
 * 1 - j/(N - 1)), second-order central differences inside, a three-point one-sided gradient
 * at the wall, and at the centre the Laplacian 6 (phi_1 - phi_0)/dy^2; trapezoidal weights. */
static void fd2_grid(hb_thermal *th) {
  const int N = th->n;
  const double h = 1.0 / (N - 1);
  memset(th->d1, 0, (size_t)N * N * sizeof *th->d1);
  memset(th->d2, 0, (size_t)N * N * sizeof *th->d2);
  for (int i = 0; i < N; i++) {
    th->y[i] = i == N - 1 ? 0.0 : 1.0 - i * h;
    double *r1 = th->d1 + (size_t)i * N, *r2 = th->d2 + (size_t)i * N;
    if (i == 0) { /* y decreases with j */
      r1[0] = 1.5 / h, r1[1] = -2.0 / h, r1[2] = 0.5 / h;
    } else if (i == N - 1) {
      r2[N - 2] = 2.0 / (h * h), r2[N - 1] = -2.0 / (h * h); /* 3 phi'' = 6 (phi_1 - phi_0)/h^2 */
    } else {
      r1[i - 1] = 0.5 / h, r1[i + 1] = -0.5 / h;
      r2[i - 1] = 1.0 / (h * h), r2[i] = -2.0 / (h * h), r2[i + 1] = 1.0 / (h * h);
    }
    th->w[i] = (i == 0 || i == N - 1 ? 0.5 : 1.0) * h * th->y[i] * th->y[i];
  }
}

/* The medium grid (docs/thermal.md (M4)): M nodes in xi in [1, -1] (node 0 the wall, node M-1
 * at r = infinity), Chebyshev cos(pi j/(M - 1)) or, with thermal.grid = "fd2", uniform with
 * IMRv2's second-order stencils (three-point one-sided at the wall); mapped by
 * s = r/R = 1 + L (2/(1 + xi) - 1), so d/ds = xi' d/dxi and d^2/ds^2 = xi'^2 d^2/dxi^2 +
 * xi'' d/dxi with xi' = -(1 + xi)^2/(2 L), xi'' = (1 + xi)^3/(2 L^2). */
static int medium_grid(hb_thermal *th, int fd2, double L) {
  const int M = th->m, Mm = M - 1;
  double *xi = malloc((size_t)M * sizeof *xi), *D = malloc((size_t)M * M * sizeof *D);
  double *D2 = malloc((size_t)M * M * sizeof *D2);
  th->s = malloc((size_t)M * sizeof *th->s);
  th->e1 = malloc((size_t)M * M * sizeof *th->e1);
  th->e2 = malloc((size_t)M * M * sizeof *th->e2);
  if (xi == NULL || D == NULL || D2 == NULL || th->s == NULL || th->e1 == NULL || th->e2 == NULL) {
    free(xi);
    free(D);
    free(D2);
    return HB_E_NOMEM;
  }
  if (fd2) {
    const double h = 2.0 / Mm;
    memset(D, 0, (size_t)M * M * sizeof *D);
    memset(D2, 0, (size_t)M * M * sizeof *D2);
    for (int i = 0; i < M; i++) {
      xi[i] = i == Mm ? -1.0 : 1.0 - i * h;
      double *r1 = D + (size_t)i * M, *r2 = D2 + (size_t)i * M;
      if (i == 0) { /* xi decreases with j */
        r1[0] = 1.5 / h, r1[1] = -2.0 / h, r1[2] = 0.5 / h;
      } else if (i < Mm) {
        r1[i - 1] = 0.5 / h, r1[i + 1] = -0.5 / h;
        r2[i - 1] = 1.0 / (h * h), r2[i] = -2.0 / (h * h), r2[i + 1] = 1.0 / (h * h);
      }
    }
  } else {
    for (int j = 0; j < M; j++) {
      xi[j] = cos(M_PI * j / Mm);
    }
    xi[Mm] = -1.0;
    cheb_full(Mm, xi, D);
    for (int i = 0; i < M; i++) {
      for (int j = 0; j < M; j++) {
        double a = 0.0;
        for (int k = 0; k < M; k++) {
          a += D[i * M + k] * D[k * M + j];
        }
        D2[i * M + j] = a;
      }
    }
  }
  for (int i = 0; i < M; i++) {
    const double z = 1.0 + xi[i], d1 = -z * z / (2.0 * L), d2 = z * z * z / (2.0 * L * L);
    th->s[i] = i == Mm ? 0.0 : 1.0 + L * (2.0 / z - 1.0);
    for (int k = 0; k < M; k++) {
      th->e1[i * M + k] = d1 * D[i * M + k];
      th->e2[i * M + k] = d1 * d1 * D2[i * M + k] + d2 * D[i * M + k];
    }
  }
  free(xi);
  free(D);
  free(D2);
  th->e1t = malloc((size_t)(2 * M * M + 2 * M) * sizeof *th->e1t);
  if (th->e1t == NULL) {
    return HB_E_NOMEM;
  }
  th->e2t = th->e1t + (size_t)M * M;
  th->ma = th->e2t + (size_t)M * M;
  transpose(M, th->e1, th->e1t);
  transpose(M, th->e2, th->e2t);
  return 0;
}

int hb_thermal_alloc(const hb_config *cfg, double R0, double U, double p0, hb_thermal **out) {
  *out = NULL;
  const int N = cfg->bubble_points, M = 2 * (N - 1), P = M + 1;
  hb_thermal *th = calloc(1, sizeof *th);
  double *x = malloc((size_t)P * sizeof *x), *D = malloc((size_t)P * P * sizeof *D);
  double *D2 = malloc((size_t)P * P * sizeof *D2), *wf = malloc((size_t)P * sizeof *wf);
  if (th != NULL) {
    th->y = malloc((size_t)N * sizeof *th->y);
    th->d1 = malloc((size_t)N * N * sizeof *th->d1);
    th->d2 = malloc((size_t)N * N * sizeof *th->d2);
    th->w = malloc((size_t)N * sizeof *th->w);
    th->tp = malloc((size_t)2 * N * sizeof *th->tp);
  }
  if (th == NULL || x == NULL || D == NULL || D2 == NULL || wf == NULL || th->y == NULL ||
      th->d1 == NULL || th->d2 == NULL || th->w == NULL || th->tp == NULL) {
    free(x);
    free(D);
    free(D2);
    free(wf);
    hb_thermal_free(th);
    return HB_E_NOMEM;
  }
  th->tpp = th->tp + N;
  th->n = N;
  th->dim = (size_t)N + 2;
  th->gamma = cfg->gamma;
  th->conserve = cfg->thermal_conserve;
  const double Tinf = cfg->ambient_temperature;
  const double Kinf = cfg->conductivity_a * Tinf + cfg->conductivity_b;
  th->chi = Kinf * Tinf / (R0 * U * p0);
  th->ka = cfg->conductivity_a * Tinf / Kinf;
  th->kb = cfg->conductivity_b / Kinf;
  for (int j = 0; j < P; j++) {
    x[j] = cos(M_PI * j / M);
  }
  x[N - 1] = 0.0; /* exactly: cos(pi/2) is 6e-17 */
  cheb_full(M, x, D);
  for (int i = 0; i < P; i++) {
    for (int j = 0; j < P; j++) {
      double s = 0.0;
      for (int k = 0; k < P; k++) {
        s += D[i * P + k] * D[k * P + j];
      }
      D2[i * P + j] = s;
    }
  }
  clencurt(M, wf);
  /* fold: f(-y_k) = f(y_k), and -y_k is node M - k */
  for (int i = 0; i < N; i++) {
    th->y[i] = x[i];
    for (int k = 0; k < N; k++) {
      double a = D[i * P + k], b = D2[i * P + k];
      if (k != N - 1) {
        a += D[i * P + (M - k)];
        b += D2[i * P + (M - k)];
      }
      th->d1[i * N + k] = a;
      th->d2[i * N + k] = b;
    }
    /* int_0^1 y^2 f = 1/2 int_-1^1 y^2 f */
    th->w[i] = (i == N - 1 ? 0.5 * wf[i] : wf[i]) * x[i] * x[i];
  }
  free(x);
  free(D);
  free(D2);
  free(wf);
  if (cfg->thermal_fd2) {
    fd2_grid(th);
  }
  th->d1t = malloc(((size_t)2 * N * N + 2 * (size_t)N) * sizeof *th->d1t);
  if (th->d1t == NULL) {
    hb_thermal_free(th);
    return HB_E_NOMEM;
  }
  th->d2t = th->d1t + (size_t)N * N;
  th->y2 = th->d2t + (size_t)N * N;
  th->tn = th->y2 + N;
  for (int j = 0; j < N; j++) {
    th->y2[j] = j == N - 1 ? 0.0 : 2.0 / th->y[j]; /* the centre (y = 0) uses 3 D2 instead */
  }
  transpose(N, th->d1, th->d1t);
  transpose(N, th->d2, th->d2t);
  if (cfg->medium_conduction) {
    th->m = cfg->medium_points;
    th->dim += (size_t)th->m - 2;
    th->km = cfg->medium_conductivity / Kinf;
    th->chim = cfg->medium_diffusivity / (R0 * U);
    th->qv = 12.0 * cfg->viscosity * U * cfg->medium_diffusivity /
             (R0 * cfg->medium_conductivity * Tinf);
    if (medium_grid(th, cfg->thermal_fd2, cfg->medium_length) != 0) {
      hb_thermal_free(th);
      return HB_E_NOMEM;
    }
  }
  if (cfg->mass_transfer) {
    th->mt = 1;
    th->koff = (int)th->dim;
    th->dim += (size_t)N - 1;
    /* R_g = R_u/M_g, R_u = 8.3144598 J/(mol K) */
    th->lam = cfg->latent_heat * p0 * cfg->vapour_diffusivity /
              (8.3144598 / cfg->gas_molar_mass * Tinf * Kinf * Tinf);
    th->delta = cfg->vapour_diffusivity / (R0 * U);
    th->rv = cfg->gas_molar_mass / cfg->vapour_molar_mass;
    th->psa = cfg->saturation_a / p0;
    th->psb = cfg->saturation_b / Tinf;
    th->kva = cfg->vapour_conductivity_a * Tinf / Kinf;
    th->kvb = cfg->vapour_conductivity_b / Kinf;
    th->f = malloc((size_t)4 * N * sizeof *th->f);
    if (th->f == NULL) {
      hb_thermal_free(th);
      return HB_E_NOMEM;
    }
    th->fp = th->f + N;
    th->cp = th->f + 2 * N;
    th->cpp = th->f + 3 * N;
  }
  *out = th;
  return 0;
}

void hb_thermal_initial(const hb_thermal *th, const hb_config *cfg, double *y) {
  const double x0 = y[0];
  y[2] = cfg->gas_pressure / cfg->ambient_pressure / (x0 * x0 * x0);
  for (size_t j = 3; j < th->dim; j++) {
    y[j] = 0.0; /* phi = 0, psi = 0: T = T_inf */
  }
  if (th->mt) {
    /* (V5): the gas's partial pressure p_G0 (R0/R(0))^3 and vapour at saturation at T_inf,
     * k = 1/(1 + (R_v/R_g) p_g/p_v) uniform */
    const double pv = th->psa * exp(-th->psb), pg = y[2];
    y[2] = pg + pv;
    for (int j = 1; j < th->n; j++) {
      y[th->koff + j - 1] = 1.0 / (1.0 + th->rv * pg / pv);
    }
  }
}

/* (V3): vapour at saturation at the wall temperature theta_w, k_w = 1/(1 + (R_v/R_g)
 * (p/p_sat(T_w) - 1)); NAN where p <= p_sat (no gas fraction left) */
static double wall_vapour(const hb_thermal *th, double p, double theta_w) {
  const double ps = th->psa * exp(-th->psb / theta_w);
  if (!(p > ps)) {
    return NAN;
  }
  return 1.0 / (1.0 + th->rv * (p / ps - 1.0));
}

/* The wall (docs/thermal.md (M3)): K(T_w) dT/dr|gas = K_m dT_m/dr at r = R with T continuous.
 * With e = theta_w - 1, phi_w = e (1 + ka e/2) (T5) and psi_0 = e, the discrete condition
 * d1[0].phi = km e1[0].psi is the quadratic a2 e^2 + a1 e + a0 = 0 (a1 > 0: the wall row's
 * own coefficients, d1_00 > 0 > e1_00); the root near e = -a0/a1, in the form without
 * cancellation.  0, or -1 where it has no real root. */
static int wall_solve(const hb_thermal *th, const double *y, double *e_out) {
  const int N = th->n, M = th->m;
  const double *psi = y + 2 + N - 1; /* psi_k = psi[k], k = 1 .. M-2 */
  double G = 0.0, H = 0.0;
  for (int k = 1; k < N; k++) {
    G += th->d1[k] * y[2 + k];
  }
  for (int k = 1; k < M - 1; k++) {
    H += th->e1[k] * psi[k];
  }
  const double a2 = 0.5 * th->d1[0] * th->ka, a1 = th->d1[0] - th->km * th->e1[0];
  const double a0 = G - th->km * H, disc = a1 * a1 - 4.0 * a2 * a0;
  if (!(disc >= 0.0) || !(a1 > 0.0)) {
    return -1;
  }
  *e_out = -2.0 * a0 / (a1 + sqrt(disc));
  return 0;
}

/* theta from phi (T5) */
static inline double theta_of(const hb_thermal *th, double phi) {
  return hb_thermal_theta(th->ka, phi);
}

/* With vapour and medium conduction, the wall energy balance (M3'):
 * K_m dT_m/dr = K_mix dT/dr + L rho D/(1 - k_w) dk/dr at r = R, with k_w at saturation at
 * T_w (V3): km e1[0].psi - f_w d1[0].phi - lam p/(m_w theta_w) d1[0].k/(1 - k_w) = 0 in
 * e = theta_w - 1, NAN where k_w is not defined. */
static double wall_residual(const hb_thermal *th, const double *y, double e, double *kw_out) {
  const int N = th->n, M = th->m;
  const double *psi = y + 2 + N - 1, *kk = y + th->koff - 1, p = y[2], tw = 1.0 + e;
  const double kw = wall_vapour(th, p, tw);
  double G = 0.0, H = 0.0, Gk = 0.0;
  for (int k = 1; k < N; k++) {
    G += th->d1[k] * y[2 + k];
    Gk += th->d1[k] * kk[k];
  }
  for (int k = 1; k < M - 1; k++) {
    H += th->e1[k] * psi[k];
  }
  const double Kg = th->ka * tw + th->kb, Kv = th->kva * tw + th->kvb;
  const double fw = (kw * Kv + (1.0 - kw) * Kg) / Kg, mw = 1.0 + kw * (th->rv - 1.0);
  const double phiw = e * (1.0 + 0.5 * th->ka * e), kp = th->d1[0] * kw + Gk;
  *kw_out = kw;
  return th->km * (th->e1[0] * e + H) - fw * (th->d1[0] * phiw + G) -
         th->lam * p / (mw * tw) * kp / (1.0 - kw);
}

/* The wall: e = theta_w - 1 and k_w (0 on a dry gas).  Cold liquid: e = 0; medium conduction,
 * dry: the quadratic of wall_solve; with vapour: (M3') by the secant method from that root,
 * to rounding.  0, or -1. */
static int wall_state(const hb_thermal *th, const double *y, double *e_out, double *kw_out) {
  double e = 0.0, kw = 0.0;
  if (th->m > 0 && wall_solve(th, y, &e) != 0) {
    return -1;
  }
  if (th->m > 0 && th->mt) {
    double e0 = e, e1 = e + 1e-7, k0, k1;
    double g0 = wall_residual(th, y, e0, &k0), g1 = wall_residual(th, y, e1, &k1);
    for (int it = 0; it < 60 && isfinite(g1) && g1 != g0; it++) {
      const double e2 = e1 - g1 * (e1 - e0) / (g1 - g0);
      e0 = e1, g0 = g1, e1 = e2;
      g1 = wall_residual(th, y, e1, &k1);
      if (fabs(e1 - e0) <= 1e-15 * (1.0 + fabs(e1))) {
        break;
      }
    }
    if (!isfinite(g1) || !isfinite(e1) || fabs(e1 - e0) > 1e-12 * (1.0 + fabs(e1))) {
      /* the secant left the domain (p_sat(T_w) >= p) or stalled: Illinois regula falsi on
       * [theta = 0.1, the boiling point of p], where the residual decreases with e */
      double lo = -0.9, hi = th->psb / log(th->psa / y[2]) - 1.0, klo, khi;
      if (!(hi > lo)) {
        return y[2] > 0.0 && isfinite(y[2]) ? -2 : -1; /* p_B below p_v,sat at 0.1 T_inf */
      }
      hi = lo + (hi - lo) * (1.0 - 1e-13);
      double glo = wall_residual(th, y, lo, &klo), ghi = wall_residual(th, y, hi, &khi);
      if (!(glo > 0.0) || !(ghi < 0.0)) {
        return -1;
      }
      int side = 0;
      for (int it = 0; it < 200 && hi - lo > 1e-15 * (1.0 + fabs(hi)); it++) {
        e1 = (lo * ghi - hi * glo) / (ghi - glo);
        g1 = wall_residual(th, y, e1, &k1);
        if (!isfinite(g1)) {
          return -1;
        }
        if (g1 > 0.0) {
          lo = e1, glo = g1;
          if (side == 1) {
            ghi *= 0.5;
          }
          side = 1;
        } else {
          hi = e1, ghi = g1;
          if (side == -1) {
            glo *= 0.5;
          }
          side = -1;
        }
        if (g1 == 0.0) {
          break;
        }
      }
    }
    e = e1, kw = k1;
  } else if (th->mt) {
    kw = wall_vapour(th, y[2], 1.0);
  }
  if (th->mt && y[2] > 0.0 && isfinite(y[2]) && e > -1.0 && isnan(kw)) {
    return -2; /* p_B at or below p_v,sat(T_w): the wall boils (hb_thermal.h) */
  }
  if (!(e > -1.0) || (th->mt && !(kw >= 0.0 && kw < 1.0))) {
    return -1;
  }
  *e_out = e;
  *kw_out = kw;
  return 0;
}

int hb_thermal_wall_state(const hb_thermal *th, const double *y, double *e, double *kw) {
  return wall_state(th, y, e, kw);
}

double hb_thermal_wall_vapour(const hb_thermal *th, const double *y) {
  double e, kw;
  return wall_state(th, y, &e, &kw) == 0 ? kw : NAN;
}

/* the medium (M1)-(M2) in s = r/R: dpsi/dtau = (v/x)(s - 1/s^2) psi_s
 * + chim/x^2 (psi_ss + 2 psi_s/s) + qv v^2/(x^2 s^6), the wall at psi_0 = ew */
static void medium_rhs(const hb_thermal *th, const double *y, double ew, double *dydt) {
  const int N = th->n, M = th->m;
  const double x = y[0], v = y[1], *psi = y + 2 + N - 1;
  double *pa = th->ma, *pb = th->ma + M;
  /* psi_s = E1 psi, psi_ss = E2 psi as sums of columns (each node's terms in the order of
   * k, as a row's dot product); node M-1, r = infinity, has psi = 0 */
  for (int i = 1; i < M - 1; i++) {
    pa[i] = th->e1t[i] * ew;
    pb[i] = th->e2t[i] * ew;
  }
  for (int k = 1; k < M - 1; k++) {
    const double *c1 = th->e1t + (size_t)k * M, *c2 = th->e2t + (size_t)k * M, t = psi[k];
    for (int i = 1; i < M - 1; i++) {
      pa[i] += c1[i] * t;
      pb[i] += c2[i] * t;
    }
  }
  for (int i = 1; i < M - 1; i++) {
    const double a = pa[i], b = pb[i];
    const double si = th->s[i], s3 = si * si * si;
    dydt[2 + N - 1 + i] = v / x * (si - 1.0 / (si * si)) * a +
                          th->chim / (x * x) * (b + 2.0 * a / si) +
                          th->qv * v * v / (x * x * s3 * s3);
  }
}

/* The gas with vapour (docs/thermal.md (V1)-(V4)), cold-liquid wall, in y = r/R with
 * m = R_mix/R_g = 1 + k (r_v - 1), f = K_mix/K_gas, F = K_mix theta' = f phi':
 *   dp/dtau = (3/x)[-g p v + (g-1) chi F_w/x + g p delta (r_v/m_w) k'_w/(x (1 - k_w))]     (V1)
 *   u~ = [(g-1) chi F/x - x y dp/3]/(g p) + delta (r_v - 1)/m k'/x                        (V2)
 *   dtheta/dtau = (g-1) theta/(g p)[dp + chi/x^2 (f lap phi + f' phi')]
 *                 + delta (r_v - 1)/m k' theta'/x^2 - (u~ - y v) theta'/x                  (V4)
 *   dk/dtau = delta/x^2 [lap k - ((r_v - 1)/m k' + theta'/theta) k'] - (u~ - y v) k'/x   (V4)
 * phi stays the gas's Kirchhoff variable (T5): dphi = K~_gas(theta) dtheta. */
static int rhs_vapour(hb_thermal *th, const double *y, double *dp_out, double *dydt, double *ew_out,
                      double *kw_out) {
  const int N = th->n;
  const double x = y[0], v = y[1], p = y[2], g = th->gamma, chi = th->chi, dl = th->delta;
  const double rv = th->rv;
  const double *kk = y + th->koff - 1; /* k_j = kk[j], j = 1 .. N-1 */
  double ew, kw;
  if (!(p > 0.0) || !isfinite(p)) {
    return -1;
  }
  const int ws = wall_state(th, y, &ew, &kw);
  if (ws != 0) {
    return ws;
  }
  *ew_out = ew, *kw_out = kw;
  const double phi_w = ew * (1.0 + 0.5 * th->ka * ew);
  for (int j = 0; j < N; j++) {
    const double phi = j == 0 ? phi_w : y[2 + j], k = j == 0 ? kw : kk[j];
    if (!isfinite(phi) || !(1.0 + 2.0 * th->ka * phi > 0.0) || !(k >= -1e-3 && k < 1.0)) {
      return -1;
    }
    const double t = theta_of(th, phi), Kg = th->ka * t + th->kb, Kv = th->kva * t + th->kvb;
    th->f[j] = (k * Kv + (1.0 - k) * Kg) / Kg;
    th->tn[j] = t; /* for hb_thermal_conserve */
  }
  /* the five products as sums of columns (hb_thermal_rhs), each node's terms in the order of
   * k; node 0 holds phi_w and k_w */
  double *tp = th->tp, *tpp = th->tpp, *cp = th->cp, *cpp = th->cpp, *fp = th->fp;
  for (int i = 0; i < N; i++) {
    const double c1 = th->d1t[i], c2 = th->d2t[i];
    tp[i] = c1 * phi_w, tpp[i] = c2 * phi_w, cp[i] = c1 * kw, cpp[i] = c2 * kw;
    fp[i] = 0.0 + c1 * th->f[0];
  }
  for (int k = 1; k < N; k++) {
    const double *c1 = th->d1t + (size_t)k * N, *c2 = th->d2t + (size_t)k * N;
    const double t = y[2 + k], kt = kk[k], ft = th->f[k];
    for (int i = 0; i < N; i++) {
      tp[i] += c1[i] * t;
      tpp[i] += c2[i] * t;
      cp[i] += c1[i] * kt;
      cpp[i] += c2[i] * kt;
      fp[i] += c1[i] * ft;
    }
  }
  const double mw = 1.0 + kw * (rv - 1.0);
  const double dp = 3.0 / x *
                    (-g * p * v + (g - 1.0) * chi * th->f[0] * th->tp[0] / x +
                     g * p * dl * rv / mw * th->cp[0] / (x * (1.0 - kw))); /* (V1) */
  *dp_out = dp;
  for (int j = 1; j < N; j++) {
    const int c = j == N - 1;
    const double t = theta_of(th, y[2 + j]), Kg = th->ka * t + th->kb, k = kk[j];
    if (!(t > 0.0)) {
      return -1;
    }
    const double yj = th->y[j], fp = c ? 0.0 : th->tp[j], kp = c ? 0.0 : th->cp[j];
    const double m = 1.0 + k * (rv - 1.0), tp = fp / Kg;
    const double lap = c ? 3.0 * th->tpp[j] : th->tpp[j] + 2.0 * fp / yj;
    const double lapk = c ? 3.0 * th->cpp[j] : th->cpp[j] + 2.0 * kp / yj;
    const double div = th->f[j] * lap + (c ? 0.0 : th->fp[j]) * fp;
    const double u = ((g - 1.0) * chi * th->f[j] * fp / x - x * yj * dp / 3.0) / (g * p) +
                     dl * (rv - 1.0) / m * kp / x; /* (V2) */
    const double dth = (g - 1.0) * t / (g * p) * (dp + chi * div / (x * x)) +
                       dl * (rv - 1.0) / m * kp * tp / (x * x) - (u - yj * v) * tp / x;
    dydt[2 + j] = Kg * dth;
    dydt[th->koff + j - 1] = dl / (x * x) * (lapk - ((rv - 1.0) / m * kp + tp / t) * kp) -
                             (u - yj * v) * kp / x; /* (V4) */
  }
  medium_rhs(th, y, ew, dydt);
  return 0;
}

/* A dry gas's pressure and wall (hb_thermal_rhs, hb_thermal_dp): -1 where p is not positive
 * and finite or the medium's wall has no solution; else 0 with theta_w - 1 in *ew and phi_w in
 * *phi_w (both 0 on the cold-liquid wall). */
static int dry_wall(const hb_thermal *th, const double *y, double *ew, double *phi_w) {
  const double p = y[2];
  *ew = 0.0;
  *phi_w = 0.0;
  if (!(p > 0.0) || !isfinite(p)) {
    return -1;
  }
  if (th->m > 0) {
    if (wall_solve(th, y, ew) != 0 || !(*ew > -1.0)) {
      return -1;
    }
    *phi_w = *ew * (1.0 + 0.5 * th->ka * *ew); /* (T5) */
  }
  return 0;
}

/* (T1) of a dry gas, with s = dphi/dy at the wall */
static inline double dry_dp(const hb_thermal *th, const double *y, double s) {
  const double x = y[0], v = y[1], p = y[2], g = th->gamma, chi = th->chi;
  return 3.0 / x * ((g - 1.0) * chi * s / x - g * p * v); /* (T1) */
}

/* The fields' rates (T1)-(T3) or (V1)-(V4), (M1)-(M3'), without the gas amount's correction;
 * the wall's e and k_w in *ew, *kw. */
static int rhs_fields(hb_thermal *th, const double *y, double *dp_out, double *dydt, double *ew,
                      double *kw) {
  if (th->mt) {
    return rhs_vapour(th, y, dp_out, dydt, ew, kw);
  }
  const int N = th->n, M = th->m;
  const double x = y[0], v = y[1], p = y[2], g = th->gamma, chi = th->chi;
  double phi_w;
  *kw = 0.0;
  if (dry_wall(th, y, ew, &phi_w) != 0) {
    return -1;
  }
  /* phi' = D1 phi, phi'' = D2 phi as sums of columns: each node's terms added in the order
   * of k, as a row's dot product would, but the loop over the nodes vectorises (a dot
   * product's serial sum does not without reassociation); node 0, the wall, has phi_w */
  double *tp = th->tp, *tpp = th->tpp;
  for (int i = 0; i < N; i++) {
    tp[i] = M > 0 ? th->d1t[i] * phi_w : 0.0;
    tpp[i] = M > 0 ? th->d2t[i] * phi_w : 0.0;
  }
  col_sums(N, th->d1t, th->d2t, y + 2, tp, tpp);
  const double dp = dry_dp(th, y, th->tp[0]);
  *dp_out = dp;
  /* the nodes' common factors, so that a node divides only in theta_of (~6 divisions a node
   * were as dear as the products above) */
  const double ix = 1.0 / x, igp = 1.0 / (g * p), cg = (g - 1.0) * chi, xdp3 = x * dp / 3.0;
  const double cx2 = chi * ix * ix, g1gp = (g - 1.0) * igp;
  double *tn = th->tn;
  for (int j = 1; j < N; j++) {
    const double phi = y[2 + j];
    /* T > 0 needs 1 + 2 ka phi > 0 and phi > -(1 - ka/2) (T5) */
    if (!isfinite(phi) || !(1.0 + 2.0 * th->ka * phi > 0.0)) {
      return -1;
    }
    tn[j] = theta_of(th, phi);
    if (!(tn[j] > 0.0)) {
      return -1;
    }
  }
  /* (T3) in phi at the inner nodes, without branches (it vectorises), then the centre */
  const double *yn = th->y, *y2 = th->y2;
  for (int j = 1; j < N - 1; j++) {
    const double t = tn[j], fp = tp[j], K = th->ka * t + th->kb;
    const double lap = tpp[j] + fp * y2[j];
    const double u = (cg * fp * ix - yn[j] * xdp3) * igp; /* (T2) */
    dydt[2 + j] = K * g1gp * t * (dp + cx2 * lap) - (u - yn[j] * v) * fp * ix;
  }
  {
    const int j = N - 1; /* y = 0: phi' = 0, lap = 3 phi'' */
    const double t = tn[j], K = th->ka * t + th->kb, u = (cg * 0.0 * ix - yn[j] * xdp3) * igp;
    dydt[2 + j] = K * g1gp * t * (dp + cx2 * (3.0 * tpp[j])) - (u - yn[j] * v) * 0.0 * ix;
  }
  medium_rhs(th, y, *ew, dydt);
  return 0;
}

int hb_thermal_rhs_raw(hb_thermal *th, const double *y, double *dp, double *dydt) {
  double ew, kw;
  return rhs_fields(th, y, dp, dydt, &ew, &kw);
}

int hb_thermal_rhs(hb_thermal *th, const double *y, double *dp, double *dydt) {
  double ew, kw;
  const int rc = rhs_fields(th, y, dp, dydt, &ew, &kw);
  if (rc != 0 || !th->conserve) {
    return rc;
  }
  return hb_thermal_conserve(th, y, ew, kw, *dp, dydt);
}

int hb_thermal_dp(hb_thermal *th, const double *y, double *dp_out) {
  if (th->mt) {
    double w[HB_THERMAL_MAX_DIM], ew, kw;
    return rhs_vapour(th, y, dp_out, w, &ew, &kw);
  }
  const int N = th->n, M = th->m;
  double ew, phi_w;
  if (dry_wall(th, y, &ew, &phi_w) != 0) {
    return -1;
  }
  double s = M > 0 ? th->d1[0] * phi_w : 0.0; /* phi'(1): hb_thermal_rhs's tp[0], same order */
  for (int k = 1; k < N; k++) {
    s += th->d1[k] * y[2 + k];
  }
  for (int j = 1; j < N; j++) { /* hb_thermal_rhs's refusals of the nodes */
    const double phi = y[2 + j];
    /* theta_of >= 1 where phi >= 0 (each operation's rounding is monotone), so only a node
     * colder than T_inf needs its theta (a square root and a division) */
    if (!isfinite(phi) || !(1.0 + 2.0 * th->ka * phi > 0.0) ||
        (phi < 0.0 && !(theta_of(th, phi) > 0.0))) {
      return -1;
    }
  }
  *dp_out = dry_dp(th, y, s);
  return 0;
}

double hb_thermal_centre(const hb_thermal *th, const double *y) {
  return theta_of(th, y[2 + th->n - 1]);
}

double hb_thermal_wall(const hb_thermal *th, const double *y) {
  double e = 0.0, kw;
  if (th->m > 0 && wall_state(th, y, &e, &kw) != 0) {
    return NAN;
  }
  return 1.0 + e;
}
