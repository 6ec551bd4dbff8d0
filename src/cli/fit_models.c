/* fit_models.c — model selection for `hyperbubble fit --models` (fit_models.h,
 * docs/fitting.md "Model selection"): one fit per candidate through fit_core.h, ranked by the
 * information criteria of each fit (AIC, BIC; Akaike weights w_i = exp(-D_i/2) / sum_j
 * exp(-D_j/2), D_i = AIC_i - min AIC, Burnham & Anderson (2002) eq. (2.14)). */
#define _POSIX_C_SOURCE 200809L
#include "fit_models.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hb_json.h"
#include "hb_registry.h"

/* the box of a parameter at its nested point 0, [0, HI]: HI = NESTED_SPAN times the scene's
 * linear shear modulus for a parameter in Pa, NESTED_SPAN for another, within the documented
 * range; the start is NESTED_INIT HI (the bound transform cannot start on a bound) */
#define NESTED_SPAN 1e3
#define NESTED_INIT 1e-4

static void registered(char *buf, size_t len) {
  buf[0] = '\0';
  for (size_t i = 0; i < hb_model_count(); i++) {
    size_t l = strlen(buf);
    snprintf(buf + l, len - l, "%s%s", i ? ", " : "", hb_model_at(i)->name);
  }
}

/* the entries of `list`: known, not repeated, not empty.  0, or 2 + message */
static int parse_list(fit_models *ms, const char *list, char *err, size_t errlen) {
  const char *s = list;
  char known[1024];
  for (;;) {
    size_t l = strcspn(s, ",");
    char name[64];
    if (l == 0 || l >= sizeof name) {
      snprintf(err, errlen, "--models %s: expected a comma-separated list of model names%s", list,
               l == 0 ? " (an entry is empty)" : " (an entry is too long)");
      return 2;
    }
    memcpy(name, s, l);
    name[l] = '\0';
    if (hb_model_find(name) == NULL) {
      registered(known, sizeof known);
      snprintf(err, errlen, "--models: unknown model '%s' (registered: %s)", name, known);
      return 2;
    }
    for (size_t i = 0; i < ms->n; i++) {
      if (strcmp(ms->m[i].name, name) == 0) {
        snprintf(err, errlen, "--models: model '%s' is given twice", name);
        return 2;
      }
    }
    if (ms->n == FIT_MAX_MODELS) {
      snprintf(err, errlen, "--models: at most %d models", FIT_MAX_MODELS);
      return 2;
    }
    snprintf(ms->m[ms->n++].name, sizeof ms->m[0].name, "%s", name);
    if (s[l] == '\0') {
      return 0;
    }
    s += l + 1;
  }
}

static const char *param_of(const char *free_arg, char *key, size_t keylen) {
  size_t kl = strcspn(free_arg, "=");
  snprintf(key, keylen, "%.*s", (int)kl, free_arg);
  const char *mp = "medium.parameters.";
  return strncmp(key, mp, strlen(mp)) == 0 ? key + strlen(mp) : NULL;
}

/* a --free medium.parameters.NAME that no candidate has is refused (a typo, or a parameter of
 * a model that is not a candidate); one that some candidates have applies to those */
static int check_frees(const fit_models *ms, char **frees, int nfree, char *err, size_t errlen) {
  for (int f = 0; f < nfree; f++) {
    char key[160];
    const char *name = param_of(frees[f], key, sizeof key);
    if (name == NULL) {
      continue;
    }
    int found = 0;
    for (size_t i = 0; i < ms->n; i++) {
      found |= hb_model_param_index(hb_model_find(ms->m[i].name), name) >= 0;
    }
    if (!found) {
      char names[512] = "";
      for (size_t i = 0; i < ms->n; i++) {
        size_t l = strlen(names);
        snprintf(names + l, sizeof names - l, "%s%s", i ? ", " : "", ms->m[i].name);
      }
      snprintf(err, errlen,
               "--free %s: no candidate model has the parameter '%s' (--models %s; `hyperbubble "
               "models` lists each model's parameters)",
               key, name, names);
      return 2;
    }
  }
  return 0;
}

/* a --free KEY=INIT:LO:HI whose LO is 0 */
static int user_lo_zero(const char *arg) {
  const char *eq = strchr(arg, '=');
  const char *c1 = eq != NULL ? strchr(eq + 1, ':') : NULL;
  const char *c2 = c1 != NULL ? strchr(c1 + 1, ':') : NULL;
  if (c2 == NULL) {
    return 0;
  }
  char *end;
  double lo = strtod(c1 + 1, &end);
  return end == c2 && lo == 0.0;
}

/* the candidate's keys on its switched scene: each model parameter (the user's --free for it,
 * or the default below), then the other --free keys.  0, or 2 + message */
static int add_keys(fit_model_entry *e, const hb_scene *s, char **frees, int nfree, char *err,
                    size_t errlen) {
  const hb_config *cfg = hb_scene_config(s);
  const hb_model *m = cfg->model;
  double eta = m->shear_modulus(cfg->params);
  int used[FIT_MAX_KEYS * 2] = {0};
  char msg[768];
  for (int i = 0; i < m->n_params; i++) {
    const hb_param_info *pi = &m->params[i];
    const char *arg = NULL;
    char key[160], buf[256];
    int user = 0, linear = 0;
    for (int f = 0; f < nfree && arg == NULL; f++) {
      const char *name = param_of(frees[f], key, sizeof key);
      if (name != NULL && strcmp(name, pi->name) == 0) {
        arg = frees[f];
        used[f] = user = 1;
      }
    }
    int nested = cfg->params[i] == 0.0 && pi->min_value == 0.0;
    if (user && nested && user_lo_zero(arg) && strtod(strchr(arg, '=') + 1, NULL) > 0.0) {
      /* the user's box from the nested point 0: linear, as the default one below; fit_add_key
       * gets LO = INIT/2 for its checks, then LO = 0 */
      const char *eq = strchr(arg, '='), *c1 = strchr(eq + 1, ':'), *c2 = strchr(c1 + 1, ':');
      double init = strtod(eq + 1, NULL);
      snprintf(buf, sizeof buf, "%.*s:%.17g%s", (int)(c1 - arg), arg, 0.5 * init, c2);
      arg = buf;
      linear = 1;
    } else if (!user && nested) {
      /* the nested point (hb_scene_set_model): linear on [0, HI], so that the fit can reach the
       * neo-Hookean limit, which ln(theta) cannot */
      double scale = strcmp(pi->unit, "Pa") == 0 && eta > 0.0 ? eta : 1.0;
      double hi = fmin(NESTED_SPAN * scale, pi->max_value);
      snprintf(buf, sizeof buf, "medium.parameters.%s=%.17g:%.17g:%.17g", pi->name,
               NESTED_INIT * hi, 0.5 * NESTED_INIT * hi, hi);
      arg = buf;
      linear = 1;
    } else if (!user) {
      snprintf(buf, sizeof buf, "medium.parameters.%s", pi->name);
      arg = buf;
    }
    if (fit_add_key(e->p, s, arg, msg, sizeof msg) != 0) {
      snprintf(err, errlen, "--models %s: %s", e->name, msg);
      return 2;
    }
    /* the ladder of starts (fit_candidate) runs over the extra parameters the user left alone */
    e->extra[e->p->nkeys - 1] = !user && (nested || strcmp(pi->unit, "Pa") != 0);
    if (linear) {
      /* fit_add_key takes a positive INIT with LO >= 0 to log space, where LO = 0 cannot be:
       * the key is linear on [0, HI] (u = theta, a = 0) */
      fit_key *k = &e->p->keys[e->p->nkeys - 1];
      k->log = 0;
      k->lo = k->a = 0.0;
      k->b = k->hi;
    }
  }
  for (int f = 0; f < nfree; f++) {
    char key[160];
    if (used[f] || param_of(frees[f], key, sizeof key) != NULL) {
      continue; /* a parameter of another candidate */
    }
    if (fit_add_key(e->p, s, frees[f], msg, sizeof msg) != 0) {
      snprintf(err, errlen, "%s", msg);
      return 2;
    }
  }
  if (e->p->nkeys == 0) {
    snprintf(err, errlen,
             "--models: model '%s' has no parameter and no --free key applies to it: nothing to "
             "fit (give --free medium.viscosity, say, or leave it out)",
             e->name);
    return 2;
  }
  return 0;
}

int fit_models_setup(fit_models *ms, const char *list, const char *scene_path, char **sets,
                     int nset, const hb_scene *base, const fit_data *data, char **frees, int nfree,
                     char *err, size_t errlen) {
  memset(ms, 0, sizeof *ms);
  ms->best_aic = ms->best_bic = -1;
  if (nfree > FIT_MAX_KEYS * 2) {
    snprintf(err, errlen, "too many --free keys");
    return 2;
  }
  int rc = parse_list(ms, list, err, errlen);
  if (rc == 0) {
    rc = check_frees(ms, frees, nfree, err, errlen);
  }
  char first_fail[1024] = "";
  size_t n_init = 0;
  for (size_t i = 0; rc == 0 && i < ms->n; i++) {
    fit_model_entry *e = &ms->m[i];
    e->p = malloc(sizeof *e->p);
    e->res = calloc(1, sizeof *e->res);
    if (e->p == NULL || e->res == NULL) {
      snprintf(err, errlen, "out of memory");
      rc = 2;
      break;
    }
    rc = fit_problem_init(e->p, scene_path, sets, nset, data, err, errlen);
    if (rc != 0) {
      break;
    }
    hb_scene *s = NULL;
    char msg[768];
    if (hb_scene_clone(base, &s, msg, sizeof msg) != 0 ||
        hb_scene_set_model(s, e->name, NULL, msg, sizeof msg) != 0) {
      /* the model at its start is refused by the scene (R(0)/R0 outside its domain, say) */
      snprintf(e->res->status, sizeof e->res->status, "init_failed");
      snprintf(e->res->message, sizeof e->res->message, "%.500s", msg);
      if (first_fail[0] == '\0') {
        snprintf(first_fail, sizeof first_fail, "--models %s: %.900s", e->name, msg);
      }
      hb_scene_free(s);
      continue;
    }
    /* every evaluation switches with these values (then sets the free keys) */
    e->p->model = e->name;
    e->p->accept_iteration_limit = 1;
    memcpy(e->p->model_params, hb_scene_config(s)->params, sizeof e->p->model_params);
    rc = add_keys(e, s, frees, nfree, err, errlen);
    hb_scene_free(s);
    if (rc == 0 && data->n <= e->p->nkeys) {
      snprintf(err, errlen,
               "--models %s: %zu frame%s (in the window) for its %zu free keys: a fit needs more "
               "frames than free keys",
               e->name, data->n, data->n == 1 ? "" : "s", e->p->nkeys);
      rc = 2;
    }
    if (rc != 0) {
      break;
    }
    if (fit_check(e->p, msg, sizeof msg) != 0) {
      snprintf(e->res->status, sizeof e->res->status, "init_failed");
      snprintf(e->res->message, sizeof e->res->message, "%.500s", msg);
      if (first_fail[0] == '\0') {
        snprintf(first_fail, sizeof first_fail, "--models %s: %.900s", e->name, msg);
      }
      continue;
    }
    n_init++;
  }
  if (rc == 0 && n_init == 0) {
    /* what fails for every candidate is the data or the scene, not a model */
    snprintf(err, errlen, "%s",
             first_fail[0] ? first_fail : "--models: no candidate can be evaluated at its start");
    rc = 2;
  }
  if (rc != 0) {
    fit_models_free(ms);
  }
  return rc;
}

static int by_bic(const fit_models *ms, size_t a, size_t b) {
  const fit_model_entry *x = &ms->m[a], *y = &ms->m[b];
  if (x->ok != y->ok) {
    return x->ok ? -1 : 1;
  }
  if (!x->ok || x->res->bic == y->res->bic) {
    return a < b ? -1 : 1;
  }
  return x->res->bic < y->res->bic ? -1 : 1;
}

/* The start of the extra key j on rung r of its ladder: the candidate's start (r = 0), then
 * further into its box: a linear key on [0, HI] at 1e-3 HI and 1e-2 HI (a decade apart: the
 * start is 1e-4 HI), a log key at 1/3 and 2/3 of its box in ln(theta). */
static double rung(const fit_key *k, int r) {
  if (r == 0) {
    return k->init;
  }
  if (!k->log) {
    return k->lo + (k->hi - k->lo) * (r == 1 ? 1e-3 : 1e-2);
  }
  return exp(k->a + (k->b - k->a) * (r == 1 ? 1.0 / 3.0 : 2.0 / 3.0));
}

/* The profile start of rung v of extra key x: the other keys fitted with x held at v (the
 * problem without key x, its model parameter at v), from the candidate's start; their
 * estimates become the inits of the full fit (x at v).  A stiffening parameter's neo-Hookean
 * plateau traps a full fit from the plain start, where the moduli still carry the stiffness
 * of another law; with x held they settle first in the valley that belongs to v.  Returns 1
 * when the profile fit converged (p's inits set), 0 when not (the rung is skipped), -1 on
 * fit_run's error (2 + message in err). */
static int profile_start(fit_model_entry *e, size_t x, double v, fit_jacobian_kind jac,
                         fit_result *tmp, double *wall, int *iters, char *err, size_t errlen) {
  fit_problem *p = e->p;
  const fit_key *kx = &p->keys[x];
  const char *mp = "medium.parameters.";
  int pi = strncmp(kx->key, mp, strlen(mp)) == 0
               ? hb_model_param_index(hb_model_find(e->name), kx->key + strlen(mp))
               : -1;
  if (pi < 0 || p->nkeys < 2) {
    p->keys[x].init = v; /* nothing else to fit first: the plain rung */
    return 1;
  }
  fit_problem *q = malloc(sizeof *q);
  if (q == NULL) {
    snprintf(err, errlen, "out of memory");
    return -1;
  }
  *q = *p;
  q->model_params[pi] = v;
  memmove(&q->keys[x], &q->keys[x + 1], (q->nkeys - x - 1) * sizeof q->keys[0]);
  q->nkeys--;
  int rc = fit_run(q, 1, jac, tmp, err, errlen);
  /* the profile's solves count as the candidate's */
  p->rhs_evals = q->rhs_evals;
  p->sens_rhs_evals = q->sens_rhs_evals;
  p->solves = q->solves;
  p->failed_solves = q->failed_solves;
  free(q);
  if (rc != 0) {
    return -1;
  }
  *wall += tmp->wall_s;
  *iters += tmp->iterations_total;
  if (strcmp(tmp->status, "ok") != 0) {
    return 0;
  }
  for (size_t j = 0, m = 0; j < p->nkeys; j++) {
    if (j == x) {
      p->keys[j].init = v;
      continue;
    }
    double w = tmp->value[m++];
    if (w > p->keys[j].lo && w < p->keys[j].hi) { /* inside: the bound transform's start */
      p->keys[j].init = w;
    }
  }
  return 1;
}

/* One candidate (docs/fitting.md, "Model selection"): the full fit from the candidate's start
 * (--starts N adds N - 1 design points to it) and from a ladder of two further starts of each
 * extra key, one key at a time, each a profile start (profile_start); the lowest chi2 (sigma
 * given) or RSS (sigma estimated) wins.
 * 0, or 2 + message (fit_run's). */
static int fit_candidate(fit_model_entry *e, int starts, fit_jacobian_kind jac, char *err,
                         size_t errlen) {
  fit_problem *p = e->p;
  const size_t k = p->nkeys;
  fit_result *tmp = malloc(sizeof *tmp);
  if (tmp == NULL) {
    snprintf(err, errlen, "out of memory");
    return 2;
  }
  int rc = 0;
  double wall = 0.0;
  double init0[FIT_MAX_KEYS], best_init[FIT_MAX_KEYS], best_cost = INFINITY;
  int have = 0, best_ok = 0, iters = 0, runs = 0, failed = 0;
  for (size_t j = 0; j < k; j++) {
    init0[j] = best_init[j] = p->keys[j].init;
  }
  for (size_t x = 0; rc == 0 && x <= k; x++) {
    if (x < k && !e->extra[x]) {
      continue;
    }
    for (int r = x == k ? 0 : 1; rc == 0 && r < (x == k ? 1 : 3); r++) {
      /* x == k: the start itself; else rung r of extra key x */
      for (size_t j = 0; j < k; j++) {
        p->keys[j].init = init0[j];
      }
      if (x < k) {
        double v = rung(&p->keys[x], r);
        if (!(v > p->keys[x].lo && v < p->keys[x].hi)) {
          continue;
        }
        int pr = profile_start(e, x, v, jac, tmp, &wall, &iters, err, errlen);
        if (pr < 0) {
          rc = 2;
          break;
        }
        if (pr == 0) {
          continue; /* the rung's start cannot be solved, or its profile did not converge */
        }
      }
      rc = fit_run(p, x == k ? starts : 1, jac, tmp, err, errlen);
      if (rc != 0) {
        break;
      }
      runs++;
      wall += tmp->wall_s;
      iters += tmp->iterations_total;
      failed += tmp->starts_failed;
      int ok = strcmp(tmp->status, "ok") == 0;
      /* the starts' cost: chi2 with sigma given; with sigma estimated chi2 = dof by
       * construction (s^2 = RSS/(n - p)), so the RSS */
      double cost = p->sigma_known ? tmp->chi2 : tmp->rss;
      if (!have || (ok && (!best_ok || cost < best_cost))) {
        *e->res = *tmp;
        best_ok = ok;
        best_cost = cost;
        for (size_t j = 0; j < k; j++) {
          /* a profile start begins at the candidate's start too: the report's init of a key
           * that is not on the ladder is that start */
          best_init[j] = e->extra[j] ? p->keys[j].init : init0[j];
        }
        have = 1;
      }
    }
  }
  for (size_t j = 0; j < k; j++) {
    p->keys[j].init = best_init[j]; /* the report's init: the winning start (above) */
  }
  if (rc == 0) {
    e->res->wall_s = wall;
    e->res->iterations_total = iters;
    e->res->starts_failed = failed;
    e->ladder = runs;
  }
  free(tmp);
  return rc;
}

int fit_models_run(fit_models *ms, int starts, fit_jacobian_kind jac, char *err, size_t errlen) {
  for (size_t i = 0; i < ms->n; i++) {
    fit_model_entry *e = &ms->m[i];
    if (e->res->status[0] != '\0') {
      continue; /* init_failed */
    }
    char msg[768];
    if (fit_candidate(e, starts, jac, msg, sizeof msg) != 0) {
      snprintf(err, errlen, "--models %s: %s", e->name, msg);
      return 2;
    }
    e->fitted = 1;
    e->ok = strcmp(e->res->status, "ok") == 0 && isfinite(e->res->aic) && isfinite(e->res->bic);
  }
  double min_aic = INFINITY, min_bic = INFINITY;
  for (size_t i = 0; i < ms->n; i++) {
    const fit_model_entry *e = &ms->m[i];
    if (e->ok && e->res->aic < min_aic) {
      min_aic = e->res->aic;
      ms->best_aic = (int)i;
    }
    if (e->ok && e->res->bic < min_bic) {
      min_bic = e->res->bic;
      ms->best_bic = (int)i;
    }
  }
  double sa = 0.0, sb = 0.0;
  for (size_t i = 0; i < ms->n; i++) {
    fit_model_entry *e = &ms->m[i];
    e->d_aic = e->d_bic = e->w_aic = e->w_bic = NAN;
    if (e->ok) {
      e->d_aic = e->res->aic - min_aic;
      e->d_bic = e->res->bic - min_bic;
      sa += exp(-0.5 * e->d_aic);
      sb += exp(-0.5 * e->d_bic);
    }
  }
  for (size_t i = 0; i < ms->n; i++) {
    fit_model_entry *e = &ms->m[i];
    ms->order[i] = i;
    if (e->ok) {
      e->w_aic = exp(-0.5 * e->d_aic) / sa;
      e->w_bic = exp(-0.5 * e->d_bic) / sb;
    }
  }
  for (size_t i = 1; i < ms->n; i++) { /* insertion sort: a handful of models */
    for (size_t j = i; j > 0 && by_bic(ms, ms->order[j], ms->order[j - 1]) < 0; j--) {
      size_t t = ms->order[j];
      ms->order[j] = ms->order[j - 1];
      ms->order[j - 1] = t;
    }
  }
  return 0;
}

static void jnum(FILE *fp, double x) {
  if (isfinite(x)) {
    fprintf(fp, "%.17g", x);
  } else {
    fputs("null", fp);
  }
}

static void write_params_json(FILE *fp, const fit_model_entry *e) {
  fputc('{', fp);
  for (size_t j = 0; e->ok && j < e->p->nkeys; j++) {
    const fit_key *k = &e->p->keys[j];
    const fit_result *r = e->res;
    fputs(j ? ", " : "", fp);
    hb_json_write_string(fp, k->key);
    fputs(": ", fp);
    fit_write_estimate_json(fp, k, r, j);
  }
  fputc('}', fp);
}

void fit_models_write_json(FILE *fp, const fit_models *ms) {
  fputs("  \"model\": ", fp);
  if (ms->best_bic >= 0) {
    hb_json_write_string(fp, ms->m[ms->best_bic].name);
  } else {
    fputs("null", fp);
  }
  fputs(",\n  \"criterion\": \"bic\",\n  \"best_aic\": ", fp);
  if (ms->best_aic >= 0) {
    hb_json_write_string(fp, ms->m[ms->best_aic].name);
  } else {
    fputs("null", fp);
  }
  fputs(",\n  \"best_bic\": ", fp);
  if (ms->best_bic >= 0) {
    hb_json_write_string(fp, ms->m[ms->best_bic].name);
  } else {
    fputs("null", fp);
  }
  fputs(",\n  \"models\": [", fp);
  for (size_t o = 0; o < ms->n; o++) {
    const fit_model_entry *e = &ms->m[ms->order[o]];
    const fit_result *r = e->res;
    fputs(o ? ",\n    {\"model\": " : "\n    {\"model\": ", fp);
    hb_json_write_string(fp, e->name);
    fputs(", \"status\": ", fp);
    hb_json_write_string(fp, r->status);
    fputs(", \"message\": ", fp);
    hb_json_write_string(fp, r->message);
    fprintf(fp, ", \"rank_bic\": ");
    if (e->ok) {
      fprintf(fp, "%zu", o + 1);
    } else {
      fputs("null", fp);
    }
    fprintf(fp, ", \"k\": %zu, \"n_points\": %zu, \"chi2\": ", e->p->nkeys, e->p->data->n);
    jnum(fp, e->ok ? r->chi2 : NAN);
    fputs(", \"rss_m2\": ", fp);
    jnum(fp, e->ok ? r->rss : NAN);
    fputs(", \"aic\": ", fp);
    jnum(fp, e->ok ? r->aic : NAN);
    fputs(", \"aicc\": ", fp);
    jnum(fp, e->ok ? r->aicc : NAN);
    fputs(", \"bic\": ", fp);
    jnum(fp, e->ok ? r->bic : NAN);
    fputs(", \"delta_aic\": ", fp);
    jnum(fp, e->d_aic);
    fputs(", \"delta_bic\": ", fp);
    jnum(fp, e->d_bic);
    fputs(", \"akaike_weight\": ", fp);
    jnum(fp, e->w_aic);
    fputs(", \"bic_weight\": ", fp);
    jnum(fp, e->w_bic);
    fprintf(fp, ", \"identifiable\": %s", !e->ok ? "null" : r->identifiable ? "true" : "false");
    fprintf(fp,
            ", \"iterations\": %d, \"iterations_all_starts\": %d, \"full_fits\": %d, "
            "\"rhs_evals\": %ld, \"solves\": %ld",
            e->fitted ? r->iterations : 0, e->fitted ? r->iterations_total : 0, e->ladder,
            e->p->rhs_evals, e->p->solves);
    fputs(", \"wall_s\": ", fp);
    jnum(fp, e->fitted ? r->wall_s : NAN);
    fputs(", \"parameters\": ", fp);
    write_params_json(fp, e);
    fputc('}', fp);
  }
  fputs("\n  ],\n", fp);
}

void fit_models_write_table(FILE *fp, const fit_models *ms) {
  const fit_problem *p0 = ms->m[0].p;
  fprintf(fp, "hyperbubble fit: model selection, %zu candidates ranked by BIC (sigma %s)\n", ms->n,
          p0->sigma_known ? "given" : "estimated");
  fprintf(fp, "  %-4s %-20s %-18s %3s %12s %9s %8s %12s %9s %8s\n", "rank", "model", "status", "k",
          "aic", "d_aic", "w_aic", "bic", "d_bic", "w_bic");
  for (size_t o = 0; o < ms->n; o++) {
    const fit_model_entry *e = &ms->m[ms->order[o]];
    if (e->ok) {
      fprintf(fp, "  %-4zu %-20s %-18s %3zu %12.6g %9.4g %8.4f %12.6g %9.4g %8.4f\n", o + 1,
              e->name, e->res->status, e->p->nkeys, e->res->aic, e->d_aic, e->w_aic, e->res->bic,
              e->d_bic, e->w_bic);
    } else {
      fprintf(fp, "  %-4s %-20s %-18s %3zu  %s\n", "-", e->name, e->res->status, e->p->nkeys,
              e->res->message);
    }
  }
  for (size_t o = 0; o < ms->n; o++) {
    const fit_model_entry *e = &ms->m[ms->order[o]];
    if (!e->ok) {
      continue;
    }
    fprintf(fp, "  %s:", e->name);
    for (size_t j = 0; j < e->p->nkeys; j++) {
      const fit_key *k = &e->p->keys[j];
      const char *name = strncmp(k->key, "medium.parameters.", 18) == 0 ? k->key + 18 : k->key;
      if (e->res->has_se[j]) {
        fprintf(fp, "%s %s = %.5g +- %.2g %s", j ? "," : "", name, e->res->value[j],
                e->res->stderr_[j], k->unit);
      } else {
        fprintf(fp, "%s %s = %.5g %s (%s)", j ? "," : "", name, e->res->value[j], k->unit,
                e->res->at_bound[j] < 0   ? "at the lower bound"
                : e->res->at_bound[j] > 0 ? "at the upper bound"
                                          : "no error bar");
      }
    }
    fputc('\n', fp);
  }
}

void fit_models_free(fit_models *ms) {
  for (size_t i = 0; i < ms->n; i++) {
    free(ms->m[i].p);
    free(ms->m[i].res);
    ms->m[i].p = NULL;
    ms->m[i].res = NULL;
  }
}
