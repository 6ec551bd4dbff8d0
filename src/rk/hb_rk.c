/* hb_rk.c — library stepper: hb_rk_inline.h instantiated with a function-pointer RHS, a
 * run-time dimension and a run-time tableau.  Everything else is in the template, so the
 * specialised solvers and the library run exactly the same arithmetic. */
#include <stdlib.h>

#include "hb_rk.h"

#define HB_RK_PREFIX hb_rk__lib_
#include "hb_rk_inline.h"

struct hb_rk {
  /* The dense output evaluates its extra stages lazily; hb_rk_dense takes a const hb_rk *,
   * so the state is reached through this pointer (to `storage`) rather than by casting. */
  hb_rk__lib_state *st;
  hb_rk__lib_state storage;
  double work[]; /* stage sets, states, stage argument */
};

static const hb_rk_method *const methods[] = {&hb_rk_method_dopri5, &hb_rk_method_tsit5,
                                              &hb_rk_method_vern65, &hb_rk_method_dop853};
static const char *const method_names[] = {HB_RK_METHOD_NAMES, NULL};
_Static_assert(sizeof methods / sizeof methods[0] + 1 ==
                   sizeof method_names / sizeof method_names[0],
               "one tableau per name of HB_RK_METHOD_NAMES");

const hb_rk_method *hb_rk_method_find(const char *name) {
  if (!name)
    return NULL;
  for (size_t i = 0; i < sizeof methods / sizeof methods[0]; ++i)
    if (strcmp(methods[i]->name, name) == 0)
      return methods[i];
  return NULL;
}

const char *const *hb_rk_method_names(void) {
  return method_names;
}

const char *hb_rk_method_name(const hb_rk_method *m) {
  return m ? m->name : NULL;
}

int hb_rk_method_order(const hb_rk_method *m) {
  return m ? m->order : 0;
}

int hb_rk_method_order_embedded(const hb_rk_method *m) {
  return m ? m->order_emb : 0;
}

int hb_rk_method_order_dense(const hb_rk_method *m) {
  return m ? m->order_dense : 0;
}

int hb_rk_method_stages(const hb_rk_method *m) {
  return m ? m->stages - 1 : 0;
}

hb_rk *hb_rk_alloc(const hb_rk_method *m, size_t dim) {
  if (!m || dim == 0)
    return NULL;
  const size_t nwork = hb_rk__lib_work_size(m, dim);
  if (nwork / dim < 2 * (size_t)m->stages_dense) /* overflow */
    return NULL;
  hb_rk *r = malloc(sizeof *r + nwork * sizeof(double));
  if (!r)
    return NULL;
  hb_rk__lib_attach(&r->storage, m, dim, r->work);
  r->st = &r->storage;
  return r;
}

void hb_rk_free(hb_rk *r) {
  free(r);
}

int hb_rk_init(hb_rk *r, hb_rk_rhs f, void *params, double t0, const double *y0,
               const hb_rk_control *ctl) {
  if (!r)
    return HB_RK_E_INVALID;
  return hb_rk__lib_init(r->st, f, params, t0, y0, ctl);
}

int hb_rk_step(hb_rk *r, double t_end) {
  if (!r)
    return HB_RK_E_INVALID;
  return hb_rk__lib_step(r->st, t_end);
}

int hb_rk_dense(const hb_rk *r, double t, double *y_out) {
  if (!r || !y_out)
    return HB_RK_E_INVALID;
  return hb_rk__lib_dense(r->st, t, y_out);
}

double hb_rk_t(const hb_rk *r) {
  return r->st->t;
}

double hb_rk_t_prev(const hb_rk *r) {
  return r->st->t_prev;
}

const double *hb_rk_y(const hb_rk *r) {
  return hb_rk__lib_y(r->st);
}

const double *hb_rk_dydt(const hb_rk *r) {
  return hb_rk__lib_dydt(r->st);
}

double hb_rk_h_next(const hb_rk *r) {
  return r->st->h;
}

long hb_rk_nsteps(const hb_rk *r) {
  return r->st->nsteps;
}

long hb_rk_nrejected(const hb_rk *r) {
  return r->st->nrejected;
}

long hb_rk_nrhs(const hb_rk *r) {
  return r->st->nrhs;
}

const char *hb_rk_strerror(int code) {
  switch (code) {
  case HB_RK_OK:
    return "success";
  case HB_RK_E_MAX_STEPS:
    return "maximum number of steps reached";
  case HB_RK_E_STEP_UNDERFLOW:
    return "step size underflow (below h_min, or t + h == t)";
  case HB_RK_E_RHS_FATAL:
    return "right-hand side reported a fatal error";
  case HB_RK_E_NONFINITE:
    return "too many rejected steps: right-hand side failed or produced non-finite values";
  case HB_RK_E_INVALID:
    return "invalid argument";
  case HB_RK_E_NOT_READY:
    return "stepper not initialised";
  case HB_RK_E_REJECTIONS:
    return "too many consecutive rejected steps";
  case HB_RK_E_DENSE_RHS:
    return "right-hand side failed in an extra stage of the dense output";
  default:
    return "unknown error";
  }
}
