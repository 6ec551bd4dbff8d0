/*
 * hb_ros.c — embedded Rosenbrock methods with error control and dense output (hb_ros.h).
 *
 * The form of Hairer & Wanner, "Solving ODEs II" (2nd ed. 1996), IV.7 (7.25), in the
 * transformed stages U_i = sum_j gamma_ij h k_j, which needs no matrix-vector product:
 *
 *   (I/(h gamma) - J) U_i = f(t + c_i h, y + sum_{j<i} a_ij U_j) + sum_{j<i} (C_ij/h) U_j
 *                           + d_i h df/dt,                                    i = 1 .. s
 *   y1 = y + sum_j b_j U_j,  error estimate U_s  (both tableaux are stiffly accurate: the last
 *   stages start from the new solution, b_j = a_sj + delta_js)
 *
 * with J = df/dy and df/dt at (t, y), one LU a trial step.  The interpolant on [t, t + h],
 * theta = (t' - t)/h, with K_m = sum_j H_mj U_j (OrdinaryDiffEq.jl's form for the RODAS
 * family): y(theta) = (1 - theta) y + theta (y1 + (1 - theta)(K_1 + theta (K_2 + theta K_3))).
 *
 * Step control: the weighted RMS norm of U_s, Hairer's RODAS controller (safety 0.9, factors
 * 1/5 .. 6, Gustafsson's predictive step after an accepted one, no growth right after a
 * rejection).  A state the right-hand side or the Jacobian refuses, a singular matrix or a
 * non-finite error rejects the trial step and retries at a quarter of it.
 *
 * The LU: column-major, partial pivoting, in place, the trailing update and the solves as
 * column operations (contiguous, they vectorise), as in hb_cvode.c.
 */
#include "hb_ros.h"
#include "hb_lu.h"
#include "hb_vec.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXS 8 /* stages */
#define MAXH 3 /* vectors of the interpolant */

typedef struct {
  int s, nh;
  double q; /* the error estimate is O(h^q): the embedded order + 1 */
  double gamma;
  double a[MAXS][MAXS], C[MAXS][MAXS], c[MAXS], d[MAXS], b[MAXS], H[MAXH][MAXS];
} tableau;

/* RODAS5P: G. Steinebach, "Construction of Rosenbrock-Wanner method Rodas5P and numerical
 * benchmarks within the Julia Differential Equations package", BIT Numer. Math. 63 (2023) 27;
 * the constants as published in OrdinaryDiffEq.jl (Rodas5PTableau). */
#define R5A6                                                                                       \
  -7.502846399306121, 2.561846144803919, -11.627539656261098, -0.18268767659942256,                \
      0.030198172008377946
static const tableau RODAS5P = {
    8,
    3,
    5.0,
    0.21193756319429014,
    {{0},
     {3.0},
     {2.849394379747939, 0.45842242204463923},
     {-6.954028509809101, 2.489845061869568, -10.358996098473584},
     {2.8029986275628964, 0.5072464736228206, -0.3988312541770524, -0.04721187230404641},
     {R5A6},
     {R5A6, 1.0},
     {R5A6, 1.0, 1.0}},
    {{0},
     {-14.155112264123755},
     {-17.97296035885952, -2.859693295451294},
     {147.12150275711716, -1.41221402718213, 71.68940251302358},
     {165.43517024871676, -0.4592823456491126, 42.90938336958603, -5.961986721573306},
     {24.854864614690072, -3.0009227002832186, 47.4931110020768, 5.5814197821558125,
      -0.6610691825249471},
     {30.91273214028599, -3.1208243349937974, 77.79954646070892, 34.28646028294783,
      -19.097331116725623, -28.087943162872662},
     {37.80277123390563, -3.2571969029072276, 112.26918849496327, 66.9347231244047,
      -40.06618937091002, -54.66780262877968, -9.48861652309627}},
    {0.0, 0.6358126895828704, 0.4095798393397535, 0.9769306725060716, 0.4288403609558664, 1.0, 1.0,
     1.0},
    {0.21193756319429014, -0.42387512638858027, -0.3384627126235924, 1.8046452872882734,
     2.325825639765069, 0.0, 0.0, 0.0},
    {R5A6, 1.0, 1.0, 1.0},
    {{25.948786856663858, -2.5579724845846235, 10.433815404888879, -2.3679251022685204,
      0.524948541321073, 1.1241088310450404, 0.4272876194431874, -0.17202221070155493},
     {-9.91568850695171, -0.9689944594115154, 3.0438037242978453, -24.495224566215796,
      20.176138334709044, 15.98066361424651, -6.789040303419874, -6.710236069923372},
     {11.419903575922262, 2.8879645146136994, 72.92137995996029, 80.12511834622643,
      -52.072871366152654, -59.78993625266729, -0.15582684282751913, 4.883087185713722}}};

/* RODAS4: Hairer & Wanner (1996), IV.7, Table 7.2 and the dense output of their rodas.f
 * (coefficients as in rodas.f / OrdinaryDiffEq.jl's Rodas4Tableau). */
#define R4A5 1.221224509226641, 6.019134481288629, 12.53708332932087, -0.6878860361058950
static const tableau RODAS4 = {
    6,
    2,
    4.0,
    0.25,
    {{0},
     {1.544},
     {0.9466785280815826, 0.2557011698983284},
     {3.314825187068521, 2.896124015972201, 0.9986419139977817},
     {R4A5},
     {R4A5, 1.0}},
    {{0},
     {-5.6688},
     {-2.430093356833875, -0.2063599157091915},
     {-0.1073529058151375, -9.594562251023355, -20.47028614809616},
     {7.496443313967647, -10.24680431464352, -33.99990352819905, 11.70890893206160},
     {8.083246795921522, -7.981132988064893, -31.52159432874371, 16.31930543123136,
      -6.058818238834054}},
    {0.0, 0.386, 0.21, 0.63, 1.0, 1.0},
    {0.25, -0.1043, 0.1035, -0.03620000000000023, 0.0, 0.0},
    {R4A5, 1.0, 1.0},
    {{10.12623508344586, -7.487995877610167, -34.80091861555747, -7.992771707568823,
      1.025137723295662, 0.0},
     {-0.6762803392801253, 6.087714651680015, 16.43084320892478, 24.76722511418386,
      -6.594389125716872, 0.0}}};

struct hb_ros {
  size_t n;
  const tableau *tab;
  hb_ros_rhs f;
  hb_ros_jac jac;
  void *ctx;
  int autonomous;
  double rtol, atol, hmin;
  /* the state: t, y (at the last accepted step's end), f0 = f(t, y), J^T (column-major dfdy)
   * and dfdt at (t, y) once evaluated (have_jac) */
  double t, *y, *f0, *jt, *dfdt, *jrow;
  int have_f0, have_jac;
  double h;          /* the next trial step */
  double hacc, eacc; /* Gustafsson's predictor: the last accepted step and its error */
  int naccept, last_rejected;
  long nsteps, nrejected;
  double *lu, *rdiag; /* I/(h gamma) - J, column-major, factored in place; 1/u_kk */
  double *bf, *bb;    /* lu_blocks' diagonal blocks of L and of U */
  size_t *piv;
  double *k;       /* the stages U_1 .. U_s (s x n) */
  double *u, *rhs; /* a stage's argument and right-hand side */
  double *y1;      /* a trial step's end */
  /* the last accepted step for hb_ros_dense: [ta, ta + ha], its ends, K_m (computed once) */
  double ta, ha, *ya, *yb, *kd;
  int have_step, have_kd;
};

/* The diagonal blocks of four of hb_lu_factor's factors as the solves below take them (lu_solve):
 * forwards, rows k .. k + 3 of L (unit), k = 0, 4, .. while k + 5 <= n, as x_t = y_t +
 * sum_{u<t} m_tu y_u (six m a block); backwards, columns k, k - 1, k - 2, k - 3 of U, k = n - 1,
 * n - 5, .. while k >= 4, as x_a = sum_{b<=a} T_ab y_b, a, b the offsets below k (ten T a
 * block, the 1/u_kk included).  Each block's four unknowns then follow from its four
 * right-hand sides at once, where the substitution inside a block was a chain of six
 * dependent products and differences (lu_solve was latency-bound). */
static void lu_blocks(size_t n, const double *a, const double *rdiag, double *bf, double *bb) {
  for (size_t k = 0; k + 5 <= n; k += 4, bf += 6) {
    const double *c0 = a + k * n, *c1 = c0 + n, *c2 = c1 + n;
    const double l10 = c0[k + 1], l20 = c0[k + 2], l21 = c1[k + 2];
    const double l30 = c0[k + 3], l31 = c1[k + 3], l32 = c2[k + 3];
    const double m10 = -l10, m21 = -l21, m20 = -l20 - l21 * m10;
    const double m32 = -l32, m31 = -l31 - l32 * m21, m30 = -l30 - l31 * m10 - l32 * m20;
    bf[0] = m10, bf[1] = m20, bf[2] = m21, bf[3] = m30, bf[4] = m31, bf[5] = m32;
  }
  for (size_t k = n - 1; k >= 4; k -= 4, bb += 10) {
    const double *c0 = a + k * n, *c1 = c0 - n, *c2 = c1 - n;
    const double d0 = rdiag[k], d1 = rdiag[k - 1], d2 = rdiag[k - 2], d3 = rdiag[k - 3];
    const double T00 = d0, T11 = d1, T10 = -d1 * c0[k - 1] * T00;
    const double T22 = d2, T21 = -d2 * c1[k - 2] * T11;
    const double T20 = -d2 * (c0[k - 2] * T00 + c1[k - 2] * T10);
    const double u30 = c0[k - 3], u31 = c1[k - 3], u32 = c2[k - 3];
    const double T33 = d3, T32 = -d3 * u32 * T22, T31 = -d3 * (u31 * T11 + u32 * T21);
    const double T30 = -d3 * (u30 * T00 + u31 * T10 + u32 * T20);
    bb[0] = T00, bb[1] = T10, bb[2] = T11, bb[3] = T20, bb[4] = T21;
    bb[5] = T22, bb[6] = T30, bb[7] = T31, bb[8] = T32, bb[9] = T33;
  }
}

/* x = A^-1 x with hb_lu_factor's factors and lu_blocks' blocks: the interchanges, L (unit)
 * forwards, U backwards, four columns at a time (col_sub4) after their block. */
HB_VEC_CLONES static void lu_solve(size_t n, const double *a, const size_t *piv,
                                   const double *rdiag, const double *bf, const double *bb,
                                   double *x) {
  for (size_t k = 0; k < n; k++) {
    const size_t l = piv[k];
    if (l != k) {
      const double t = x[l];
      x[l] = x[k];
      x[k] = t;
    }
  }
  size_t k = 0;
  for (; k + 5 <= n; k += 4, bf += 6) { /* columns k .. k + 3: their own rows first */
    const double *c0 = a + k * n, *c1 = c0 + n, *c2 = c1 + n, *c3 = c2 + n;
    const double y0 = x[k], y1 = x[k + 1], y2 = x[k + 2], y3 = x[k + 3];
    const double x1 = y1 + bf[0] * y0, x2 = y2 + bf[1] * y0 + bf[2] * y1;
    const double x3 = y3 + bf[3] * y0 + bf[4] * y1 + bf[5] * y2;
    x[k + 1] = x1, x[k + 2] = x2, x[k + 3] = x3;
    hb_lu_col_sub4(n - k - 4, y0, x1, x2, x3, c0 + k + 4, c1 + k + 4, c2 + k + 4, c3 + k + 4,
                   x + k + 4);
  }
  for (; k + 1 < n; k++) {
    hb_lu_col_sub(n - k - 1, x[k], a + k * n + k + 1, x + k + 1);
  }
  k = n - 1;
  for (; k >= 4; k -= 4, bb += 10) { /* columns k .. k - 3 */
    const double *c0 = a + k * n, *c1 = c0 - n, *c2 = c1 - n, *c3 = c2 - n;
    const double y0 = x[k], y1 = x[k - 1], y2 = x[k - 2], y3 = x[k - 3];
    const double x0 = bb[0] * y0, x1 = bb[1] * y0 + bb[2] * y1;
    const double x2 = bb[3] * y0 + bb[4] * y1 + bb[5] * y2;
    const double x3 = bb[6] * y0 + bb[7] * y1 + bb[8] * y2 + bb[9] * y3;
    x[k] = x0, x[k - 1] = x1, x[k - 2] = x2, x[k - 3] = x3;
    hb_lu_col_sub4(k - 3, x0, x1, x2, x3, c0, c1, c2, c3, x);
  }
  for (; k > 0; k--) {
    x[k] *= rdiag[k];
    hb_lu_col_sub(k, x[k], a + k * n, x);
  }
  x[0] *= rdiag[0];
}

void hb_ros_free(hb_ros *r) {
  if (r == NULL) {
    return;
  }
  free(r->y);
  free(r->piv);
  free(r);
}

hb_ros *hb_ros_alloc(size_t n, hb_ros_method m, hb_ros_rhs f, hb_ros_jac jac, void *ctx) {
  if (n == 0 || f == NULL || jac == NULL) {
    return NULL;
  }
  hb_ros *r = calloc(1, sizeof *r);
  if (r == NULL) {
    return NULL;
  }
  r->n = n;
  r->tab = m == HB_ROS_RODAS4 ? &RODAS4 : &RODAS5P;
  r->f = f;
  r->jac = jac;
  r->ctx = ctx;
  /* one block: y f0 dfdt u rhs y1 ya yb rdiag (9 n), jt jrow lu (3 n^2), k (s n), kd (MAXH n),
   * bf bb (16 a block of four: 4 n + 16) */
  const size_t len = (9 + MAXS + MAXH) * n + 3 * n * n + 4 * n + 16;
  r->y = calloc(len, sizeof *r->y);
  r->piv = calloc(n, sizeof *r->piv);
  if (r->y == NULL || r->piv == NULL) {
    hb_ros_free(r);
    return NULL;
  }
  double *p = r->y + n;
  r->f0 = p, p += n;
  r->dfdt = p, p += n;
  r->u = p, p += n;
  r->rhs = p, p += n;
  r->y1 = p, p += n;
  r->ya = p, p += n;
  r->yb = p, p += n;
  r->rdiag = p, p += n;
  r->jt = p, p += n * n;
  r->jrow = p, p += n * n;
  r->lu = p, p += n * n;
  r->k = p, p += MAXS * n;
  r->kd = p, p += MAXH * n;
  r->bf = p;
  r->bb = p + 6 * (n / 4 + 1);
  return r;
}

void hb_ros_set_autonomous(hb_ros *r, int on) {
  r->autonomous = on != 0;
  r->have_jac = 0;
}

/* The weighted RMS norm of e with weights 1/(atol + rtol max(|ya_i|, |yb_i|)). */
static double wrms(const hb_ros *r, const double *e, const double *ya, const double *yb) {
  double s = 0.0;
  for (size_t i = 0; i < r->n; i++) {
    const double w = r->atol + r->rtol * fmax(fabs(ya[i]), fabs(yb[i]));
    const double q = e[i] / w;
    s += q * q;
  }
  return sqrt(s / (double)r->n);
}

int hb_ros_init(hb_ros *r, double t0, const double *y0, double rtol, double atol, double h0,
                double hmin, char *err, size_t errlen) {
  if (!(rtol >= 0.0) || !(atol >= 0.0) || rtol + atol <= 0.0) {
    if (err != NULL && errlen > 0) {
      snprintf(err, errlen, "Rosenbrock: tolerances must be >= 0, not both 0");
    }
    return -1;
  }
  r->t = t0;
  memcpy(r->y, y0, r->n * sizeof *y0);
  r->rtol = rtol;
  r->atol = atol;
  r->hmin = hmin > 0.0 ? hmin : 0.0;
  r->h = h0;
  r->have_f0 = r->have_jac = 0;
  r->have_step = r->have_kd = 0;
  r->naccept = r->last_rejected = 0;
  r->nsteps = r->nrejected = 0;
  r->hacc = r->eacc = 0.0;
  return 0;
}

static int need_f0(hb_ros *r) {
  if (!r->have_f0) {
    if (r->f(r->t, r->y, r->f0, r->ctx) != 0) {
      return -1;
    }
    r->have_f0 = 1;
  }
  return 0;
}

static int need_jac(hb_ros *r) {
  if (r->have_jac) {
    return 0;
  }
  if (r->jac(r->t, r->y, r->f0, r->jrow, r->autonomous ? NULL : r->dfdt, r->ctx) != 0) {
    return -1;
  }
  r->have_jac = 1;
  return 0;
}

/* A trial step of h from (t, y) into y1 and the stages: 0 (then *errn, the error's norm), or -1
 * (a refused state, a singular matrix). */
HB_VEC_CLONES static int trial(hb_ros *r, double h, double *errn) {
  const size_t n = r->n;
  const tableau *tb = r->tab;
  const double g = 1.0 / (h * tb->gamma);
  /* dfdy's rows into the column-major matrix, four rows at a time (four adjacent entries of a
   * column a store: the transposition's strided stores one by one were half of this
   * function, perf) */
  size_t row = 0;
  for (; row + 4 <= n; row += 4) {
    const double *j0 = r->jrow + row * n, *j1 = j0 + n, *j2 = j1 + n, *j3 = j2 + n;
    for (size_t j = 0; j < n; j++) {
      double *c = r->lu + j * n + row;
      c[0] = -j0[j];
      c[1] = -j1[j];
      c[2] = -j2[j];
      c[3] = -j3[j];
    }
  }
  for (; row < n; row++) {
    const double *ji = r->jrow + row * n;
    for (size_t j = 0; j < n; j++) {
      r->lu[j * n + row] = -ji[j];
    }
  }
  for (row = 0; row < n; row++) {
    r->lu[row * n + row] += g;
  }
  if (hb_lu_factor(n, r->lu, r->piv, r->rdiag) != 0) {
    return -1;
  }
  lu_blocks(n, r->lu, r->rdiag, r->bf, r->bb);
  const double rh = 1.0 / h;
  for (int i = 0; i < tb->s; i++) {
    double *ki = r->k + (size_t)i * n;
    if (i == 0) {
      memcpy(ki, r->f0, n * sizeof *ki);
    } else {
      memcpy(r->u, r->y, n * sizeof *r->u);
      for (int j = 0; j < i; j++) {
        const double aij = tb->a[i][j];
        if (aij != 0.0) {
          const double *kj = r->k + (size_t)j * n;
          for (size_t m = 0; m < n; m++) {
            r->u[m] += aij * kj[m];
          }
        }
      }
      if (r->f(r->t + tb->c[i] * h, r->u, ki, r->ctx) != 0) {
        return -1;
      }
      for (int j = 0; j < i; j++) {
        const double cij = tb->C[i][j] * rh;
        const double *kj = r->k + (size_t)j * n;
        for (size_t m = 0; m < n; m++) {
          ki[m] += cij * kj[m];
        }
      }
    }
    if (!r->autonomous && tb->d[i] != 0.0) {
      const double hd = h * tb->d[i];
      for (size_t m = 0; m < n; m++) {
        ki[m] += hd * r->dfdt[m];
      }
    }
    lu_solve(n, r->lu, r->piv, r->rdiag, r->bf, r->bb, ki);
  }
  memcpy(r->y1, r->y, n * sizeof *r->y1);
  for (int j = 0; j < tb->s; j++) {
    const double bj = tb->b[j];
    const double *kj = r->k + (size_t)j * n;
    for (size_t m = 0; m < n; m++) {
      r->y1[m] += bj * kj[m];
    }
  }
  for (size_t m = 0; m < n; m++) {
    if (!isfinite(r->y1[m])) {
      return -1;
    }
  }
  *errn = wrms(r, r->k + (size_t)(tb->s - 1) * n, r->y, r->y1);
  return isfinite(*errn) ? 0 : -1;
}

/* The accepted trial step of h: the interpolant's data, and y1 the new state. */
static void accept(hb_ros *r, double h) {
  const size_t n = r->n;
  memcpy(r->ya, r->y, n * sizeof *r->ya);
  memcpy(r->yb, r->y1, n * sizeof *r->yb);
  r->ta = r->t;
  r->ha = h;
  r->have_step = 1;
  r->have_kd = 0;
  r->t += h;
  memcpy(r->y, r->y1, n * sizeof *r->y);
  r->have_f0 = r->have_jac = 0;
  r->nsteps++;
}

/* Hairer's starting step (Solving ODEs I, II.4): h0 from |y|/|f| and a difference of f. */
static double first_step(hb_ros *r, double span) {
  const size_t n = r->n;
  const double d0 = wrms(r, r->y, r->y, r->y), d1 = wrms(r, r->f0, r->y, r->y);
  double h0 = d0 < 1e-5 || d1 < 1e-5 ? 1e-6 : 0.01 * d0 / d1;
  h0 = fmin(h0, span);
  for (size_t i = 0; i < n; i++) {
    r->u[i] = r->y[i] + h0 * r->f0[i];
  }
  double h1 = 1e-3 * h0;
  if (r->f(r->t + h0, r->u, r->rhs, r->ctx) == 0) {
    for (size_t i = 0; i < n; i++) {
      r->rhs[i] -= r->f0[i];
    }
    const double d2 = wrms(r, r->rhs, r->y, r->y) / h0;
    const double dm = fmax(d1, d2);
    h1 = dm <= 1e-15 ? fmax(1e-6, h0 * 1e-3) : pow(0.01 / dm, 1.0 / r->tab->q);
  }
  return fmin(fmin(100.0 * h0, h1), span);
}

int hb_ros_step(hb_ros *r, double tau_stop, double *t, double *y, char *err, size_t errlen) {
  const double span = tau_stop - r->t;
  r->have_step = 0; /* the trials below overwrite the last step's stages */
  if (!(span > 0.0)) {
    if (err != NULL && errlen > 0) {
      snprintf(err, errlen, "Rosenbrock: the stop time is not after t");
    }
    return -1;
  }
  if (need_f0(r) != 0) {
    if (err != NULL && errlen > 0) {
      snprintf(err, errlen, "Rosenbrock: the right-hand side refuses the step's start");
    }
    return -1;
  }
  if (r->h <= 0.0) {
    r->h = first_step(r, span);
  }
  const double q = r->tab->q;
  for (;;) {
    const double hmin = fmax(r->hmin, 4.0 * DBL_EPSILON * fmax(fabs(r->t), fabs(tau_stop)));
    const double hprop = r->h;
    /* the last step ends at tau_stop: stretched to it within 1% rather than leave a sliver */
    const double h = hprop >= 0.99 * span ? span : hprop;
    if (h < hmin) {
      if (err != NULL && errlen > 0) {
        snprintf(err, errlen, "Rosenbrock: the step %.3g fell below the minimum %.3g", h, hmin);
      }
      return -1;
    }
    double e = 0.0;
    const int ok = need_jac(r) == 0 && trial(r, h, &e) == 0;
    if (!ok) {
      r->nrejected++;
      r->last_rejected = 1;
      r->h = 0.25 * h;
      continue;
    }
    /* h_new = h / fac, fac = err^(1/q)/0.9 within [1/6, 5] */
    double fac = fmax(1.0 / 6.0, fmin(5.0, pow(e, 1.0 / q) / 0.9));
    if (e <= 1.0) {
      if (r->naccept > 0) { /* Gustafsson's predictive controller (rodas.f) */
        double fg = r->hacc / h * pow(e * e / r->eacc, 1.0 / q) / 0.9;
        fg = fmax(1.0 / 6.0, fmin(5.0, fg));
        fac = fmax(fac, fg);
      }
      r->hacc = h;
      r->eacc = fmax(1e-2, e);
      r->naccept++;
      double hn = h / fac;
      if (r->last_rejected) {
        hn = fmin(hn, h);
      }
      if (h < hprop) { /* a step cut short by tau_stop says little about the next */
        hn = fmax(hn, hprop);
      }
      r->h = hn;
      r->last_rejected = 0;
      accept(r, h);
      *t = r->t;
      memcpy(y, r->y, r->n * sizeof *y);
      return 0;
    }
    r->nrejected++;
    r->h = r->naccept == 0 && !r->last_rejected ? 0.1 * h : h / fac;
    r->last_rejected = 1;
  }
}

int hb_ros_step_fixed(hb_ros *r, double h, double *t, double *y) {
  double e = 0.0;
  if (need_f0(r) != 0 || need_jac(r) != 0 || trial(r, h, &e) != 0) {
    return -1;
  }
  accept(r, h);
  *t = r->t;
  memcpy(y, r->y, r->n * sizeof *y);
  return 0;
}

int hb_ros_dense(hb_ros *r, double t, double *y) {
  if (!r->have_step) {
    return -1;
  }
  const size_t n = r->n;
  const tableau *tb = r->tab;
  if (!r->have_kd) {
    for (int m = 0; m < tb->nh; m++) {
      double *km = r->kd + (size_t)m * n;
      memset(km, 0, n * sizeof *km);
      for (int j = 0; j < tb->s; j++) {
        const double hj = tb->H[m][j];
        const double *kj = r->k + (size_t)j * n;
        for (size_t i = 0; i < n; i++) {
          km[i] += hj * kj[i];
        }
      }
    }
    r->have_kd = 1;
  }
  const double th = (t - r->ta) / r->ha, th1 = 1.0 - th;
  for (size_t i = 0; i < n; i++) {
    double p = r->kd[(size_t)(tb->nh - 1) * n + i];
    for (int m = tb->nh - 2; m >= 0; m--) {
      p = r->kd[(size_t)m * n + i] + th * p;
    }
    y[i] = th1 * r->ya[i] + th * (r->yb[i] + th1 * p);
  }
  return 0;
}

int hb_ros_degree(const hb_ros *r) {
  return r->tab->nh + 1;
}

long hb_ros_rejected(const hb_ros *r) {
  return r->nrejected;
}

long hb_ros_steps(const hb_ros *r) {
  return r->nsteps;
}
