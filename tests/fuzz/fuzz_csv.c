/*
 * fuzz_csv.c — libFuzzer target for the CSV waveform reader.  The input is
 * written to a file (the reader takes a path) and read by hb_table_read_csv with 3 or
 * 5 minimum rows (first byte); a table that reads is then loaded as a scene's table
 * forcing with each interpolation (the covering check and GSL's interpolant init)
 * and p_inf(t) is evaluated across it.  A failure must carry a message.
 */
#define _POSIX_C_SOURCE 200809L
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hb_internal.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char g_path[64];

static void remove_file(void) {
  remove(g_path);
}

static void scene_with_table(const char *path, double t_end, int interp) {
  static const char *const IN[] = {"steffen", "akima", "cspline"};
  char text[1024], err[1024];
  snprintf(text, sizeof text,
           "schema = 1\n[medium]\nmodel = \"newtonian\"\ndensity = 1000.0\n"
           "[bubble]\nradius = 1e-5\npolytropic_exponent = 1.4\n"
           "[forcing]\ntype = \"table\"\nambient_pressure = 1e5\nfile = \"%s\"\n"
           "interpolation = \"%s\"\n[solve]\nequation = \"rayleigh_plesset\"\nt_end = %.17g\n",
           path, IN[interp], t_end);
  hb_scene *scene = NULL;
  if (hb_scene_load_string(text, "fuzz.toml", &scene, err, sizeof err) != 0) {
    if (err[0] == '\0') {
      abort();
    }
    return;
  }
  const hb_config *cfg = hb_scene_config(scene);
  for (int i = 0; i <= 16; i++) {
    double p, dp;
    hb_scene_forcing(scene, cfg->t_end * i / 16.0, &p, &dp);
  }
  hb_scene_free(scene);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (g_path[0] == '\0') {
    snprintf(g_path, sizeof g_path, "/tmp/hb_fuzz_csv_%ld.csv", (long)getpid());
    atexit(remove_file);
  }
  if (size == 0 || size > (1u << 16)) {
    return 0;
  }
  FILE *fp = fopen(g_path, "wb");
  if (fp == NULL) {
    return 0;
  }
  fwrite(data + 1, 1, size - 1, fp);
  fclose(fp);
  double *t = NULL, *p = NULL;
  size_t n = 0;
  char err[512] = "";
  size_t min_rows = (data[0] & 1) ? 5 : 3;
  if (hb_table_read_csv(g_path, min_rows, &t, &p, &n, err, sizeof err) != 0) {
    if (err[0] == '\0' || t != NULL || p != NULL) {
      abort();
    }
    return 0;
  }
  if (n < min_rows || t == NULL || p == NULL) {
    abort();
  }
  for (size_t i = 1; i < n; i++) {
    if (!(t[i] > t[i - 1])) {
      abort(); /* the reader promises strictly increasing times */
    }
  }
  double t_end = t[n - 1];
  int interp = (data[0] >> 1) % 3;
  free(t);
  free(p);
  if (t_end > 0.0) {
    scene_with_table(g_path, t_end, interp);
  }
  return 0;
}
