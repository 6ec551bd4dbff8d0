/*
 * hb_toml.h — the C side of the one C++ file in the runtime (hb_toml.cpp).
 *
 * toml++ (Debian's libtomlplusplus-dev) parses the scene; this shim flattens
 * the document into leaf values with dotted keys ("medium.density") and their
 * source positions, so that scene validation (hb_scene.c) stays in C.
 * Internal header: not installed.
 */
#ifndef HB_TOML_H
#define HB_TOML_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum hb_tv_type {
  HB_TV_INT,    /* integer; num holds it as a double too */
  HB_TV_FLOAT,  /* floating point, including inf and nan */
  HB_TV_STRING, /* str */
  HB_TV_BOOL,   /* ival 0/1 */
  HB_TV_ARRAY,  /* arr[0..n_arr) when every element is a number (arr_ok), else arr_ok = 0 */
  HB_TV_OTHER,  /* dates, times, arrays of tables: never valid in a scene */
  HB_TV_TABLE   /* a table with no keys (e.g. "[output]"), so that an unknown one is seen */
} hb_tv_type;

typedef struct hb_tv {
  char *key; /* dotted path, e.g. "medium.parameters.shear_modulus" */
  hb_tv_type type;
  double num;
  long long ival;
  char *str;
  double *arr;
  size_t n_arr;
  int arr_ok;
  int line, column; /* 1-based position in the source; 0 when unknown */
} hb_tv;

/* Parse TOML `text` (length len) and flatten every leaf value, and every table
 * with no keys (HB_TV_TABLE), into a newly allocated array *out of *n entries
 * (document order).  `name` labels error
 * messages.  Returns 0, or -1 with "name:line:column: description" in err. */
int hb_toml_flatten(const char *text, size_t len, const char *name, hb_tv **out, size_t *n,
                    char *err, size_t errlen);

/* Parse one TOML value written as on the right of "key = ..." (for --set).
 * Fills *out (key left NULL).  Returns 0, or -1 with a message. */
int hb_toml_parse_value(const char *text, hb_tv *out, char *err, size_t errlen);

/* Free the members of one value, and the array of n values. */
void hb_tv_clear(hb_tv *v);
void hb_toml_free(hb_tv *v, size_t n);

#ifdef __cplusplus
}
#endif

#endif /* HB_TOML_H */
