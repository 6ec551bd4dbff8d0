/* hb_registry.c — model lookup over the generated registries (hb_registry.h). */
#include "hb_registry.h"

#include <string.h>

static size_t table_len(const hb_model *const *t) {
  size_t n = 0;
  while (t[n] != NULL) {
    n++;
  }
  return n;
}

size_t hb_model_count(void) {
  return table_len(hb_registry_shipped) + table_len(hb_registry_user);
}

const hb_model *hb_model_at(size_t i) {
  size_t ns = table_len(hb_registry_shipped);
  if (i < ns) {
    return hb_registry_shipped[i];
  }
  i -= ns;
  if (i < table_len(hb_registry_user)) {
    return hb_registry_user[i];
  }
  return NULL;
}

const hb_model *hb_model_find(const char *name) {
  size_t n = hb_model_count();
  if (name == NULL) {
    return NULL;
  }
  for (size_t i = 0; i < n; i++) {
    const hb_model *m = hb_model_at(i);
    if (strcmp(m->name, name) == 0) {
      return m;
    }
  }
  return NULL;
}

int hb_model_param_index(const hb_model *m, const char *name) {
  for (int i = 0; i < m->n_params; i++) {
    if (strcmp(m->params[i].name, name) == 0) {
      return i;
    }
  }
  return -1;
}

void hb_model_default_params(const hb_model *m, double *p) {
  for (int i = 0; i < m->n_params; i++) {
    p[i] = m->params[i].default_value;
  }
}
