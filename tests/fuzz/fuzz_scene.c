/*
 * fuzz_scene.c — libFuzzer target for the scene parser and validator:
 * hb_scene_load_string on arbitrary bytes, then, for a scene that loads, one
 * hb_scene_set override taken from the input's last line and hb_analyze.
 * Every rejection must come with HB_E_SCENE/HB_E_ARG/HB_E_NOMEM and a message;
 * ASan/UBSan (HB_SANITIZE) turn any memory or UB error into a crash.
 */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "hyperbubble.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size > (1u << 16)) {
    return 0;
  }
  char *text = malloc(size + 1);
  if (text == NULL) {
    return 0;
  }
  memcpy(text, data, size);
  text[size] = '\0';
  hb_scene *scene = NULL;
  char err[1024] = "";
  int rc = hb_scene_load_string(text, "fuzz.toml", &scene, err, sizeof err);
  if (rc != 0) {
    if (scene != NULL || err[0] == '\0' || (rc != HB_E_SCENE && rc != HB_E_NOMEM)) {
      abort(); /* a rejection must name its reason */
    }
  } else {
    const char *last = strrchr(text, '\n');
    char set[256];
    size_t n = strlen(last != NULL ? last + 1 : text);
    if (n > 0 && n < sizeof set) {
      memcpy(set, last != NULL ? last + 1 : text, n + 1);
      err[0] = '\0';
      int src = hb_scene_set(scene, set, err, sizeof err);
      if (src != 0 && err[0] == '\0' && src != HB_E_NOMEM) {
        abort();
      }
    }
    hb_analysis a;
    (void)hb_analyze(scene, &a, err, sizeof err);
    hb_scene_free(scene);
  }
  free(text);
  return 0;
}
