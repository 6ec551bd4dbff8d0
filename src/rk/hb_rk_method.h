/* hb_rk_method.h — the layout of an explicit embedded Runge–Kutta pair (internal).
 *
 * Shared by the library stepper (hb_rk.c) and the inlinable template (hb_rk_inline.h); the
 * coefficients themselves live in generated/hb_rk_tableaux.h (source: derive/tableaux.py).
 *
 * Conventions, for every method: stage 1 is f(t, y); stage `stages` is the FSAL stage
 * f(t + h, y_new) with a_{s,j} = b_j; stages `stages`+1 .. `stages_dense` are extra stages of
 * the continuous extension, evaluated only when dense output is asked for.  Stage `stages`-1 has
 * c = 1 (checked by tableaux.py): with the FSAL stage it gives two values of f at t + h, whose
 * difference estimates the stiffness h*lambda of a step (hb_rk_inline.h).
 */
#ifndef HB_RK_METHOD_H
#define HB_RK_METHOD_H

#define HB_RK_MAX_STAGES 16      /* DOP853: 12 + FSAL + 3 dense */
#define HB_RK_MAX_DENSE_DEGREE 8 /* DOP853: 7 */

typedef struct hb_rk_method hb_rk_method;

struct hb_rk_method {
  const char *name;
  int order;           /* p: order of the propagated solution (weights b) */
  int order_emb;       /* order of the embedded solution (weights bhat) */
  int order_dense;     /* order of the continuous extension b_i(theta) */
  int err_order;       /* q: the error estimate behaves like h^(q+1); step exponent 1/(q+1) */
  int stages;          /* s, including the FSAL stage (s - 1 new RHS evaluations per step) */
  int stages_dense;    /* s plus the extra stages of the continuous extension */
  int dense_degree;    /* degree of b_i(theta) in theta */
  const double *c;     /* [stages_dense] nodes */
  const double *a;     /* [stages_dense * stages_dense] row-major, strictly lower triangular */
  const double *b;     /* [stages] propagated weights (b_s = 0) */
  const double *bhat;  /* [stages] embedded weights */
  const double *e;     /* [stages] b - bhat: local error estimate h * sum_j e_j k_j */
  const double *e3;    /* [stages] DOP853's 3rd-order estimator b - b3, or NULL */
  const double *dense; /* [stages_dense * dense_degree]: b_i(theta) = sum_k d[i*deg+k-1] theta^k */
  double beta;         /* PI controller: beta (Gustafsson; 0.2/(q+1), Hairer's 0.04 for q = 4) */
  double facmin;       /* smallest step-size ratio h_new / h */
  double facmax;       /* largest step-size ratio h_new / h */
  double stab_real;    /* real stability boundary x*: |R(-x)| <= 1 on [0, x*] (tableaux.py) */
};

#endif /* HB_RK_METHOD_H */
