/* cli_analyze.c — `hyperbubble analyze SCENE.toml [--set K=V ...]`. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "hyperbubble.h"

#define MAX_SETS 64

static void analyze_help(FILE *fp) {
  fprintf(fp, "usage: hyperbubble analyze SCENE.toml [--set section.key=value ...]\n\n"
              "Prints JSON with closed-form results of Gaudron et al. (2015) for the scene:\n"
              "  natural, peak (3.5) and damped ring-down frequencies from the model's\n"
              "  linear shear modulus; the equilibrium radius after a step (4.1) for any\n"
              "  model; the stability condition (3.7) as derived (the printed form is\n"
              "  misprinted); the neo-Hookean collapse-radius estimate (3.10).\n"
              "A thermal scene ([thermal] gas = \"heat_transfer\") adds thermal_linear_theory:\n"
              "  Prosperetti's (1977) natural frequency and decay rate (the complex root of\n"
              "  -rho R0^2 w^2 + 4 i mu w + p_B0 Phi(w) - 2S/R0 + dE/dL(1) = 0), the effective\n"
              "  polytropic exponent Re Phi/3, the gas's thermal diffusivity and the Peclet\n"
              "  number w R0^2/D (docs/thermal.md); the other keys keep the polytropic k.\n");
}

int hb_cli_analyze(int argc, char **argv) {
  const char *path = NULL;
  char *sets[MAX_SETS];
  int nset = 0;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      analyze_help(stdout);
      return 0;
    } else if (strcmp(argv[i], "--set") == 0 && i + 1 < argc && nset < MAX_SETS) {
      sets[nset++] = argv[++i];
    } else if (argv[i][0] == '-' || path != NULL) {
      fprintf(stderr, "hyperbubble analyze: unexpected argument %s\n", argv[i]);
      analyze_help(stderr);
      return 2;
    } else {
      path = argv[i];
    }
  }
  if (path == NULL) {
    analyze_help(stderr);
    return 2;
  }
  hb_scene *scene = NULL;
  int rc = hb_cli_load_scene(path, nset, sets, &scene);
  if (rc != 0) {
    return rc;
  }
  hb_analysis a;
  char err[512];
  if (hb_analyze(scene, &a, err, sizeof err) != 0) {
    fprintf(stderr, "hyperbubble: %s\n", err);
    hb_scene_free(scene);
    return 2;
  }
  hb_analysis_write_json(scene, &a, stdout);
  hb_scene_free(scene);
  return 0;
}
