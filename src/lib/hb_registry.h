/*
 * hb_registry.h — look up constitutive models by name.
 *
 * Two generated, NULL-terminated tables feed it: the shipped models
 * (generated/hb_registry_shipped.c, committed) and the models found in the
 * user's HB_MODEL_DIRS (hb_registry_user.c, generated into the build tree at
 * every build; empty when there are none).  Shipped models come first, in
 * name order, then user models in name order.
 */
#ifndef HB_REGISTRY_H
#define HB_REGISTRY_H

#include <stddef.h>

#include "hb_model.h"

/* Generated tables (NULL-terminated). */
extern const hb_model *const hb_registry_shipped[];
extern const hb_model *const hb_registry_user[];

/* Number of registered models. */
size_t hb_model_count(void);

/* The i-th model (0 <= i < hb_model_count()), or NULL. */
const hb_model *hb_model_at(size_t i);

/* The model called `name`, or NULL if there is none. */
const hb_model *hb_model_find(const char *name);

/* Index of parameter `name` in model `m`, or -1. */
int hb_model_param_index(const hb_model *m, const char *name);

/* Fill p[0..n_params) with the model's defaults. */
void hb_model_default_params(const hb_model *m, double *p);

#endif /* HB_REGISTRY_H */
