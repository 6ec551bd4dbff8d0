/*
 * hb_compile_lanes.h — a sweep kernel's lane path: a batch of points integrated in lockstep,
 * one point per SIMD lane (hb_kernel.h, hb_kernel_lanes).  docs/design.md, "Sweeps".
 *
 * Included by hb_compile_driver.h in a sweep kernel whose generated C has a lane RHS
 * (HBS_HAVE_LANE_RHS: derive/scene_rhs.py's hbs_rhs_lane, the scalar RHS with refusals
 * accumulated instead of returned), with HBL_M the kernel's one stepper (dopri5, ...).
 * Instantiated twice: HBL_W = 4 (AVX2) and 8 (AVX-512F), each under its own target, chosen at
 * run time by __builtin_cpu_supports; the scalar path (hb_kernel_solve) stays.
 *
 * What runs in lanes is the trial step: the stages with the lane RHS, the new state, the error
 * estimate and the stiffness estimate of hb_rk_inline.h's attempt(), in the same operations in
 * the same order (no contraction: the kernel is compiled -std=c11, fp-contract off), so a lane
 * computes what the scalar stepper computes.  Everything else is the scalar code, per lane:
 * the accept/reject decision and the step-size controller of hb_rk_inline.h's step(), the
 * Jacobian check of a flagged stiff trial, the step loop of hb_loop_inline.h's advance(), and
 * the event layer (extrema located on the accepted step's dense output, which is the scalar
 * stepper's: the lane's stages are copied into a scalar state only when a step needs it).
 * A lane whose point ends takes the next point from the host at once (no lane waits for the
 * batch).  Each point depends only on its own lane's arithmetic, never on its neighbours.
 */
#ifndef HB_COMPILE_LANES_ONCE
#define HB_COMPILE_LANES_ONCE

#define HBL__CAT2(a, b) a##b
#define HBL__CAT(a, b) HBL__CAT2(a, b)
#define HBL_RK(name) HBL__CAT(HBL__CAT(hbs_, HBL_M), HBL__CAT(_rk_, name))
#define HBL_METHOD (&HBL__CAT(hb_rk_method_, HBL_M))
#define HBL_S 16 /* >= stages of every method (HB_RK_MAX_STAGES) */

/* one lane's point: the scalar state that is not in the batch's vectors */
typedef struct hbl_lane {
  hbs_run u;           /* event layer, summary, counters outside the stepper */
  hb_cs_params F;      /* the point's parameters, for the scalar RHS calls */
  hb_forcing *forcing; /* owned */
  HBL_RK(state) s;     /* scalar stepper: init, and the dense output of the accepted step */
  int mat;             /* s holds the accepted step's stages */
  const double *K;     /* the batch's stages (lane l of stride W) while events run */
  int l, W;            /* lane, batch width */
  hb_rk_control ctl;
  double t, hprop, lfacold;    /* stepper: time, proposed step, log2 of the last error */
  double h, hs, t_new, t_stop; /* the step in progress: trial h, its size, end, limit */
  int nrej, nonfinite, clipped;
  long nsteps, nrejected, nrhs;
  void *host_ctx; /* the host's token of this point */
} hbl_lane;

/* y (and f) inside the accepted step on the scalar stepper's dense output (hb_compile_loop.h's
 * inside()): the lane's stages are copied into the scalar state on the first call */
static int hbl_inside(hbl_lane *c, double tq, double y[2], double f[2]) {
  HBL_RK(state) *s = &c->s;
  if (!c->mat) {
    const hb_ev *e = &c->u.ev;
    const int S = HBL_METHOD->stages;
    s->ready = 1;
    s->kc = 0;
    s->yc = 0;
    s->yp = 1;
    s->yn = 2;
    s->t = e->tb;
    s->t_prev = e->ta;
    s->nsteps = 1;
    s->dense_ready = 0;
    s->params = &c->F;
    memcpy(s->ybuf[0], e->yb, 2 * sizeof(double));
    memcpy(s->ybuf[1], e->ya, 2 * sizeof(double));
    for (int j = 0; j < S; j++)
      for (int d = 0; d < 2; d++)
        s->kbuf[0][j][d] = c->K[(j * 2 + d) * c->W + c->l];
    c->mat = 1;
  }
  const long n0 = s->nrhs;
  const int rc = HBL_RK(dense)(s, tq, y);
  c->nrhs += s->nrhs - n0; /* the extra stages of the continuous extension */
  if (rc != HB_RK_OK)
    return HB_RHS_NONFINITE;
  if (f == NULL)
    return 0;
  c->u.extra_rhs++;
  return HBS_RHS(tq, y, f, &c->F);
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#define HB_LOOP_PREFIX hbl_loop_
#define HB_LOOP_CTX hbl_lane
#define HB_LOOP_EV(c) (&(c)->u.ev)
#define HB_LOOP_STATE_AT(c, t, y, f) hbl_inside((c), (t), (y), (f))
#define HB_LOOP_DENSE_DEGREE(c) (HBL_METHOD->dense_degree)
#define HB_LOOP_STEP(c, tau_stop) ((void)(c), (void)(tau_stop), 1) /* advance() is not used */
#define HB_LOOP_STEP_END(c) INFINITY
#define HB_LOOP_AFTER_STEP(c) 0
#define HB_LOOP_ACCEPTED(c) ((c)->nsteps)
#include "hb_loop_inline.h"
#pragma GCC diagnostic pop

/* The point's end (hb_compile_loop.h's run(): the summary after hb_ev_finish). */
static void hbl_finish(hbl_lane *c) {
  hb_ev_finish(&c->u.ev, c->u.cfg, c->nsteps, c->nrejected, c->nrhs + c->u.extra_rhs);
}

/* A failure of the stepper at the lane's time (hb_compile_loop.h's step_failed); the point ends */
static void hbl_fail(hbl_lane *c, int rc) {
  hbs_step_failed(&c->u, rc, c->t);
  hbl_finish(c);
}

/* Start a point in a lane: 0 (running: the first trial is set up), 1 (ended already: c->u.ev.sum
 * is its summary), 2 (not for lanes: the host solves it with hb_kernel_solve). */
static int hbl_start(hbl_lane *c, const hb_scene *scene, hb_kernel_event_fn on_event, void *tok) {
  const hb_config *cfg = hb_scene_config(scene);
  c->forcing = NULL;
  if (hb_cs_forcing_open(scene, &c->forcing) != 0)
    return 2;
  hb_cs_params_fill(&c->F, cfg, c->forcing);
  char err[8];
  if (hbs_check_scene(cfg, c->F.g, err, sizeof err) != 0)
    return 2;
  hbs_run *u = &c->u;
  memset(u, 0, sizeof *u);
  u->cfg = cfg;
  u->F = &c->F;
  u->ev.R0 = cfg->radius;
  u->ev.U = hb_scene_velocity_scale(scene);
  u->ev.tscale = hb_scene_time_scale(scene);
  u->ev.isolate_all = 0;
  u->on_event = on_event;
  u->ev_ctx = tok;
  /* the lane sin/cos has no large-argument fallback (hb_compile_sincos.h): such points
   * stay scalar */
  if (strcmp(hbs_forcing, "harmonic") == 0 &&
      !(fabs(c->F.g[HB_CS_W]) * cfg->t_end * 1.01 + fabs(c->F.g[HB_CS_PHASE]) < 1.5e6))
    return 2;
  hbs_begin(u);
  if (u->stopped)
    return 1;
  c->ctl = (hb_rk_control){cfg->rtol,    cfg->atol, cfg->h_init / u->ev.tscale,
                           u->hmin_user, 0.0,       cfg->max_steps};
  const int st = HBL_RK(init)(&c->s, &c->F, 0.0, u->ev.ya, &c->ctl);
  c->nsteps = c->nrejected = 0;
  c->nrhs = c->s.nrhs;
  if (st != HB_RK_OK) {
    u->ev.sum.status = HB_STATUS_STEPPER_FAILURE;
    snprintf(u->ev.sum.message, sizeof u->ev.sum.message, "%s", hb_rk_strerror(st));
    hb_ev_finish(&u->ev, cfg, 0, 0, c->nrhs + u->extra_rhs);
    return 1;
  }
  c->t = 0.0;
  c->hprop = c->s.h;
  c->lfacold = c->s.lfacold;
  return 0;
}

/* The head of step()'s trial loop: the trial's size and end; 0, or 1 (the point failed). */
static int hbl_trial(hbl_lane *c) {
  double h = c->h;
  if (c->ctl.h_max > 0.0 && h > c->ctl.h_max)
    h = c->ctl.h_max;
  c->h = h;
  c->hs = h;
  c->clipped = 0;
  if (c->t + 1.01 * h >= c->t_stop) {
    c->hs = c->t_stop - c->t;
    c->t_new = c->t_stop;
    c->clipped = 1;
  } else {
    c->t_new = c->t + c->hs;
    if (c->hs < c->ctl.h_min || c->t_new == c->t) {
      hbl_fail(c, c->nonfinite ? HB_RK_E_NONFINITE : HB_RK_E_STEP_UNDERFLOW);
      return 1;
    }
  }
  return 0;
}

/* The head of advance()'s loop and of step(): 0 (a trial is set up), or 1 (the point ended). */
static int hbl_step_begin(hbl_lane *c) {
  hb_ev *e = &c->u.ev;
  if (!(e->ta < c->u.tau_end)) {
    hbl_finish(c);
    return 1;
  }
  const long max_steps = c->u.cfg->max_steps;
  if (c->nsteps >= max_steps) {
    e->sum.status = HB_STATUS_MAX_STEPS;
    snprintf(e->sum.message, sizeof e->sum.message,
             "solve.max_steps = %ld accepted steps reached at t = %.9g s", max_steps,
             e->ta * e->tscale);
    hbl_finish(c);
    return 1;
  }
  double tau_stop = fmin(c->u.tau_end, hbs_step_end(&c->u));
  if (!(tau_stop > e->ta))
    tau_stop = c->u.tau_end;
  if (!(tau_stop > c->t)) {
    hbl_fail(c, HB_RK_E_INVALID);
    return 1;
  }
  if (c->ctl.max_steps > 0 && c->nsteps >= c->ctl.max_steps) {
    hbl_fail(c, HB_RK_E_MAX_STEPS);
    return 1;
  }
  c->t_stop = tau_stop;
  c->h = c->hprop;
  c->nrej = 0;
  c->nonfinite = 0;
  return hbl_trial(c);
}

/* hlam_jacobian of hb_rk_inline.h for the lane's trial state yn with f(yn) = fs */
static double hbl_hlam_jacobian(hbl_lane *c, double h, double t_new, const double yn[2],
                                const double fs[2], double est) {
  double J[2][2], tmp[2], fj[2];
  for (int j = 0; j < 2; ++j) {
    tmp[0] = yn[0];
    tmp[1] = yn[1];
    const double ay = fabs(yn[j]);
    const double dj = 1.4901161193847656e-08 * (ay > 1.0 ? ay : 1.0);
    tmp[j] = yn[j] + dj;
    const double dv = tmp[j] - yn[j];
    const int rc = HBS_RHS(t_new, tmp, fj, &c->F);
    c->nrhs++;
    if (rc != 0 || !isfinite((fj[0] - fj[0]) + (fj[1] - fj[1])))
      return est;
    for (int i = 0; i < 2; ++i)
      J[i][j] = (fj[i] - fs[i]) / dv;
  }
  const double tr = J[0][0] + J[1][1], det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
  const double disc = 0.25 * tr * tr - det;
  const double rho = disc >= 0.0 ? fabs(0.5 * tr) + sqrt(disc) : sqrt(fabs(det));
  return isfinite(rho) ? h * rho : est;
}

/* After the batch's trial: the decision of step() for lane c; 0 (accepted: the caller commits
 * the trial state), 1 (rejected: the next trial is set up), 2 (the point failed). */
static int hbl_decide(hbl_lane *c, int rc, double err, double hlam, const double yn[2],
                      const double fs[2]) {
  const hb_rk_method *m = HBL_METHOD;
  const double expo = 1.0 / (m->err_order + 1) - 0.75 * m->beta;
  const double hlam_max = HB_RK_STIFF_LIMIT * m->stab_real;
  const double hs = c->hs;
  if (rc == 0 && err <= 1.0 && hlam > hlam_max)
    hlam = hbl_hlam_jacobian(c, hs, c->t_new, yn, fs, hlam);
  else
    hlam = 0.0;
  if (rc == 0 && err <= 1.0 && hlam > hlam_max) {
    c->nrejected++;
    c->nrej++;
    c->nonfinite = 0;
    c->h = hs * HB_RK_SAFETY * hlam_max / hlam;
    if (c->nrej >= HB_RK_MAX_CONSECUTIVE_REJECTIONS) {
      hbl_fail(c, HB_RK_E_REJECTIONS);
      return 2;
    }
    return hbl_trial(c) ? 2 : 1;
  }
  if (rc == 0 && err <= 1.0) {
    const double lerr = hb_rk__log2(err);
    double fac = hb_rk__exp2(expo * lerr - m->beta * c->lfacold) / HB_RK_SAFETY;
    fac = fac < 1.0 / m->facmax ? 1.0 / m->facmax : (fac > 1.0 / m->facmin ? 1.0 / m->facmin : fac);
    double hnew = hs / fac;
    if (c->nrej > 0 && hnew > hs)
      hnew = hs;
    if (c->clipped && hnew < c->h && c->nrej == 0)
      hnew = c->h;
    if (hlam > 0.0 && hnew > HB_RK_SAFETY * hs * hlam_max / hlam)
      hnew = HB_RK_SAFETY * hs * hlam_max / hlam;
    c->lfacold = err > 1e-4 ? lerr : HB_RK_LOG2_1EM4;
    c->t = c->t_new;
    c->hprop = hnew;
    c->nsteps++;
    return 0;
  }
  c->nrejected++;
  c->nrej++;
  if (rc > 0) {
    c->nonfinite = 1;
    c->h = hs * HB_RK_NONFINITE_SHRINK;
  } else if (!(err < HUGE_VAL)) {
    c->nonfinite = 0;
    c->h = hs * m->facmin;
  } else {
    c->nonfinite = 0;
    const double fac = hb_rk__exp2(expo * hb_rk__log2(err)) / HB_RK_SAFETY;
    c->h = hs / (fac < 1.0 / m->facmin ? fac : 1.0 / m->facmin);
  }
  if (c->nrej >= HB_RK_MAX_CONSECUTIVE_REJECTIONS) {
    hbl_fail(c, c->nonfinite ? HB_RK_E_NONFINITE : HB_RK_E_REJECTIONS);
    return 2;
  }
  return hbl_trial(c) ? 2 : 1;
}

/* 1 where events() would find nothing in the accepted step, decided as it decides (the same
 * operations, inlined: most steps have no extremum, and the calls were 12 % of a lane sweep's
 * time): no sign change of Rdot or R-ddot, no pending extremum, and split_points()'s screen of
 * the Hermite cubic of Rdot (hb_ev_hermite_near0, hb_events.h: the same function) sees no
 * critical point near 0.  0 sends the step to events(). */
static int hbl_quiet(const hb_ev *e) {
  const double va = e->ya[1], vb = e->yb[1], aa = e->fa[1], ab = e->fb[1];
  if (e->has_pending || (va < 0.0 && vb >= 0.0) || (va > 0.0 && vb <= 0.0) ||
      (aa < 0.0 && ab > 0.0) || (aa > 0.0 && ab < 0.0))
    return 0;
  double herm[4];
  hb_ev_rdot_hermite(e, herm);
  return !hb_ev_hermite_near0(herm, va, vb);
}

/* The accepted step's records (advance() after HB_LOOP_STEP): 0, or 1 (the point ended). */
static int hbl_accepted(hbl_lane *c, const double y[2], const double f[2], const double *K, int l,
                        int W) {
  hb_ev *e = &c->u.ev;
  e->tb = c->t;
  memcpy(e->yb, y, 2 * sizeof(double));
  memcpy(e->fb, f, 2 * sizeof(double));
  hb_ev_track(e, e->yb);
  c->mat = 0;
  c->K = K;
  c->l = l;
  c->W = W;
  const int rec = hbl_quiet(e) ? 0 : hbl_loop_events(c);
  if (rec != 0) {
    e->sum.status = HB_STATUS_STEPPER_FAILURE;
    snprintf(e->sum.message, sizeof e->sum.message, "%s", "out of memory while recording");
  }
  e->ta = e->tb;
  memcpy(e->ya, e->yb, sizeof e->ya);
  memcpy(e->fa, e->fb, sizeof e->fa);
  if (rec != 0) {
    hbl_finish(c);
    return 1;
  }
  return hbl_step_begin(c);
}

#endif /* HB_COMPILE_LANES_ONCE */

/* ------------------------------------------------------------ the batch of width HBL_W */
#define HBL__F(name) HBL__CAT(HBL__CAT(hbl_, name), HBL__CAT(_w, HBL_W))

typedef struct {
  double T[HBL_W], H[HBL_W], TN[HBL_W]; /* the trials' start, size and end */
  double Y[2][HBL_W], F0[2][HBL_W];     /* committed state and f there (FSAL) */
  double K[HBL_S][2][HBL_W];            /* trial stages: k_1 and k_s raw, the others k_j - k_1 */
  double YN[2][HBL_W], YS[4][HBL_W];    /* trial state; argument and raw value of stage s-1 */
  double ERR[HBL_W], HLAM[HBL_W];
  double ATOL[HBL_W], RTOL[HBL_W];
  int RC[HBL_W], NC[HBL_W], WHY[HBL_W]; /* trial refused (> 0), RHS calls, the RHS's refusal */
  double G[HB_CS_N_GROUPS][HBL_W], M[HB_MODEL_MAX_PARAMS][HBL_W];
} HBL__F(batch);

/* attempt() of hb_rk_inline.h in every lane: stage sums as its dsum (weights ascending from
 * 0.0, zero weights skipped), the error norm, the stiffness estimate */
static void HBL__F(attempt)(HBL__F(batch) * b) {
  const hb_rk_method *m = HBL_METHOD;
  const int S = m->stages, Sd = m->stages_dense;
  double tmp[2][HBL_W], acc[2][HBL_W];
  int rc[HBL_W], nc[HBL_W];
#pragma omp simd
  for (int l = 0; l < HBL_W; l++) {
    rc[l] = 0;
    nc[l] = 0;
    b->K[0][0][l] = b->F0[0][l];
    b->K[0][1][l] = b->F0[1][l];
  }
  for (int i = 1; i < S - 1; ++i) {
    const double *ai = m->a + (size_t)i * (size_t)Sd;
    for (int d = 0; d < 2; d++)
#pragma omp simd
      for (int l = 0; l < HBL_W; l++)
        acc[d][l] = 0.0;
    for (int j = 1; j < i; ++j) {
      const double w = ai[j];
      if (w != 0.0)
        for (int d = 0; d < 2; d++)
#pragma omp simd
          for (int l = 0; l < HBL_W; l++)
            acc[d][l] += w * b->K[j][d][l];
    }
    const double ci = m->c[i];
#pragma omp simd
    for (int l = 0; l < HBL_W; l++) {
      const double h = b->H[l];
      tmp[0][l] = b->Y[0][l] + h * (ci * b->K[0][0][l] + acc[0][l]);
      tmp[1][l] = b->Y[1][l] + h * (ci * b->K[0][1][l] + acc[1][l]);
      const int why = hbs_rhs_lane(b->T[l] + ci * h, tmp[0][l], tmp[1][l], &b->G[0][l], &b->M[0][l],
                                   HBL_W, &b->K[i][0][l], &b->K[i][1][l]);
      nc[l] += rc[l] == 0;
      rc[l] = rc[l] != 0 ? rc[l] : why;
    }
    if (i == S - 2)
      for (int d = 0; d < 2; d++)
#pragma omp simd
        for (int l = 0; l < HBL_W; l++) {
          b->YS[d][l] = tmp[d][l];
          b->YS[2 + d][l] = b->K[i][d][l];
        }
    for (int d = 0; d < 2; d++)
#pragma omp simd
      for (int l = 0; l < HBL_W; l++)
        b->K[i][d][l] -= b->K[0][d][l];
  }
  for (int d = 0; d < 2; d++)
#pragma omp simd
    for (int l = 0; l < HBL_W; l++)
      acc[d][l] = 0.0;
  for (int j = 1; j < S - 1; ++j) {
    const double w = m->b[j];
    if (w != 0.0)
      for (int d = 0; d < 2; d++)
#pragma omp simd
        for (int l = 0; l < HBL_W; l++)
          acc[d][l] += w * b->K[j][d][l];
  }
#pragma omp simd
  for (int l = 0; l < HBL_W; l++) {
    const double h = b->H[l];
    b->YN[0][l] = b->Y[0][l] + h * (b->K[0][0][l] + acc[0][l]);
    b->YN[1][l] = b->Y[1][l] + h * (b->K[0][1][l] + acc[1][l]);
    const int why = hbs_rhs_lane(b->TN[l], b->YN[0][l], b->YN[1][l], &b->G[0][l], &b->M[0][l],
                                 HBL_W, &b->K[S - 1][0][l], &b->K[S - 1][1][l]);
    nc[l] += rc[l] == 0;
    rc[l] = rc[l] != 0 ? rc[l] : why;
  }
  double e5[2][HBL_W], e3[2][HBL_W];
  for (int d = 0; d < 2; d++)
#pragma omp simd
    for (int l = 0; l < HBL_W; l++) {
      e5[d][l] = 0.0;
      e3[d][l] = 0.0;
    }
  for (int j = 1; j < S; ++j) {
    const double w = m->e[j], w3 = m->e3 != NULL ? m->e3[j] : 0.0;
    for (int d = 0; d < 2; d++)
#pragma omp simd
      for (int l = 0; l < HBL_W; l++) {
        const double kj = j == S - 1 ? b->K[j][d][l] - b->K[0][d][l] : b->K[j][d][l];
        if (w != 0.0)
          e5[d][l] += w * kj;
        if (w3 != 0.0)
          e3[d][l] += w3 * kj;
      }
  }
  const int has3 = m->e3 != NULL;
#pragma omp simd
  for (int l = 0; l < HBL_W; l++) {
    const double h = b->H[l], atol = b->ATOL[l], rtol = b->RTOL[l];
    double sum = 0.0, sum3 = 0.0, probe = 0.0, num = 0.0, den = 0.0;
    for (int d = 0; d < 2; d++) {
      const double y = b->Y[d][l], yn = b->YN[d][l], fs = b->K[S - 1][d][l];
      const double ay = fabs(y), an = fabs(yn);
      const double sc = atol + rtol * (ay > an ? ay : an);
      const double q = hb_rk__scaled(h * e5[d][l], sc);
      sum += q * q;
      if (has3) {
        const double q3 = hb_rk__scaled(h * e3[d][l], sc);
        sum3 += q3 * q3;
      }
      probe += (yn - yn) + (fs - fs);
      const double dk = hb_rk__scaled(fs - b->YS[2 + d][l], sc);
      const double dy = hb_rk__scaled(yn - b->YS[d][l], sc);
      num += dk * dk;
      den += dy * dy;
    }
    const double r = den > 0.0 ? h * sqrt(num / den) : 0.0;
    b->HLAM[l] = isfinite(r) ? r : 0.0;
    double err;
    if (has3) {
      double deno = sum + 0.01 * sum3;
      if (!(deno > 0.0))
        deno = 1.0;
      err = sum / sqrt(2.0 * deno);
    } else {
      err = sqrt(sum / 2.0);
    }
    b->ERR[l] = err;
    b->RC[l] = rc[l] != 0 ? rc[l] : (!isfinite(probe) || isnan(err)) ? 1 : 0;
    b->NC[l] = nc[l];
    b->WHY[l] = rc[l];
  }
}

/* the lane's trial into the batch */
static void HBL__F(load_trial)(HBL__F(batch) * b, const hbl_lane *c, int l) {
  b->T[l] = c->t;
  b->H[l] = c->hs;
  b->TN[l] = c->t_new;
}

/* The next point into lane l: 1 (running), 0 (no point left) */
static int HBL__F(fill)(HBL__F(batch) * b, hbl_lane *c, int l, hb_kernel_next_fn next,
                        hb_kernel_done_fn done, hb_kernel_event_fn on_event, void *host) {
  for (;;) {
    void *tok = NULL;
    const hb_scene *scene = next(host, &tok);
    if (scene == NULL)
      return 0;
    const int r = hbl_start(c, scene, on_event, tok);
    if (r == 0 && hbl_step_begin(c) == 0) {
      for (int k = 0; k < HB_CS_N_GROUPS; k++)
        b->G[k][l] = c->F.g[k];
      for (int k = 0; k < HB_MODEL_MAX_PARAMS; k++)
        b->M[k][l] = c->F.model[k];
      b->ATOL[l] = c->ctl.atol;
      b->RTOL[l] = c->ctl.rtol;
      const double *y = HBL_RK(y)(&c->s), *f = HBL_RK(dydt)(&c->s);
      for (int d = 0; d < 2; d++) {
        b->Y[d][l] = y[d];
        b->F0[d][l] = f[d];
      }
      HBL__F(load_trial)(b, c, l);
      c->host_ctx = tok;
      return 1;
    }
    done(host, tok, r == 2 ? HB_KERNEL_SCALAR : HB_KERNEL_SOLVED, &c->u.ev.sum);
    hb_cs_forcing_close(c->forcing);
    c->forcing = NULL;
  }
}

/* Every point the host hands out, HBL_W at a time */
static void HBL__F(run)(hb_kernel_next_fn next, hb_kernel_done_fn done, hb_kernel_event_fn on_event,
                        void *host) {
  HBL__F(batch) b;
  memset(&b, 0, sizeof b);
  hbl_lane lanes[HBL_W];
  int active[HBL_W], nactive = 0;
  const int S = HBL_METHOD->stages;
  for (int l = 0; l < HBL_W; l++) {
    active[l] = HBL__F(fill)(&b, &lanes[l], l, next, done, on_event, host);
    nactive += active[l];
  }
  while (nactive > 0) {
    HBL__F(attempt)(&b);
    for (int l = 0; l < HBL_W; l++) {
      if (!active[l])
        continue;
      hbl_lane *c = &lanes[l];
      c->nrhs += b.NC[l];
      if (b.WHY[l] != HB_RHS_OK)
        c->F.last_fail = b.WHY[l]; /* as hb_cs_fail in the scalar RHS */
      const double yn[2] = {b.YN[0][l], b.YN[1][l]};
      const double fs[2] = {b.K[S - 1][0][l], b.K[S - 1][1][l]};
      int r = hbl_decide(c, b.RC[l], b.ERR[l], b.HLAM[l], yn, fs);
      if (r == 0) {
        for (int d = 0; d < 2; d++) {
          b.Y[d][l] = yn[d];
          b.F0[d][l] = fs[d];
        }
        r = hbl_accepted(c, yn, fs, &b.K[0][0][0], l, HBL_W) ? 2 : 1;
      }
      if (r == 1) {
        HBL__F(load_trial)(&b, c, l);
        continue;
      }
      done(host, c->host_ctx, HB_KERNEL_SOLVED, &c->u.ev.sum);
      hb_cs_forcing_close(c->forcing);
      c->forcing = NULL;
      active[l] = HBL__F(fill)(&b, c, l, next, done, on_event, host);
      nactive -= !active[l];
    }
  }
}

#undef HBL__F
#undef HBL_W
