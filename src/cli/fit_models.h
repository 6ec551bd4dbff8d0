/* fit_models.h — `hyperbubble fit --models A,B,...`: fit each candidate model (its own
 * parameters free, plus the --free keys) and rank them by AIC and BIC with Akaike weights
 * (docs/fitting.md, "Model selection").  Nothing here prints except the writers. */
#ifndef FIT_MODELS_H
#define FIT_MODELS_H

#include <stdio.h>

#include "fit_core.h"

#define FIT_MAX_MODELS 16

typedef struct fit_model_entry {
  char name[64];
  fit_problem *p;          /* its problem: keys, counters */
  fit_result *res;         /* its fit (res->status names a failure) */
  int fitted;              /* fit_run ran (else status says why not: init_failed) */
  int extra[FIT_MAX_KEYS]; /* the key is an extra parameter: at its nested point 0, or
                            * dimensionless (the moduli in Pa are the base ones) */
  int ladder;              /* full fits run (the start and the extra keys' ladder) */
  int ok;                  /* res->status is "ok" */
  double d_aic, d_bic;     /* AIC - min AIC, BIC - min BIC over the models that fitted */
  double w_aic, w_bic;     /* exp(-d/2) / sum over those models; NAN for a failed one */
} fit_model_entry;

typedef struct fit_models {
  size_t n;
  fit_model_entry m[FIT_MAX_MODELS];
  size_t order[FIT_MAX_MODELS]; /* by BIC, the failed models last (in the order given) */
  int best_aic, best_bic;       /* indices into m, -1 when no model fitted */
} fit_models;

/* Check the list and set up every candidate: the scene `base` (the file with the --set
 * overrides) switched to the model (hb_scene_set_model), every model parameter free (a
 * parameter at its nested point 0 in linear space on [0, HI], others as `--free KEY`), the
 * `--free` keys that apply to it (a medium.parameters.NAME key applies to the candidates that
 * have NAME; one that no candidate has is refused), and one evaluation at the start.  A
 * candidate whose start cannot be solved is kept as "init_failed".  0, or 2 + message for bad
 * input (an unknown, repeated or empty entry, a model with nothing to fit, too few frames, no
 * candidate that can be evaluated). */
int fit_models_setup(fit_models *ms, const char *list, const char *scene_path, char **sets,
                     int nset, const hb_scene *base, const fit_data *data, char **frees, int nfree,
                     char *err, size_t errlen);

/* Fit every candidate that could be set up, then rank.  0, or 2 + message (fit_run's). */
int fit_models_run(fit_models *ms, int starts, fit_jacobian_kind jac, char *err, size_t errlen);

/* The report's model-selection members ("model", "models", "best_aic", "best_bic", ...), each
 * line indented by two spaces and ending with ",\n". */
void fit_models_write_json(FILE *fp, const fit_models *ms);

/* The ranking table, and each model's parameters. */
void fit_models_write_table(FILE *fp, const fit_models *ms);

void fit_models_free(fit_models *ms);

#endif
