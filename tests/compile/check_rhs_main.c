/* check_rhs_main.c — specialised vs generic RHS for every variant of one model.
 *
 * Compiled with -DHB_CHECK_TU="file.c", a translation unit written by
 * `python3 -m derive.scene_rhs --check` with every equation × forcing × medium variant of one
 * model.  For each variant: load its scene with its --set assignments (the runtime validates
 * it), then compare at 1000 random states (hb_cs_compare_rhs: error of R-ddot in ulps of the
 * largest term of the sum).  Exit 1 if any variant exceeds 16 ulps or accepts a different set
 * of states than the runtime. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include HB_CHECK_TU

int main(void) {
  int fails = 0;
  for (int i = 0; i < hb_cs_n_variants; i++) {
    const hb_cs_variant *v = &hb_cs_variants[i];
    char err[1024], buf[4096];
    hb_scene *scene = NULL;
    if (hb_scene_load(v->scene, &scene, err, sizeof err) != 0) {
      printf("FAIL %s: %s\n", v->label, err);
      fails++;
      continue;
    }
    snprintf(buf, sizeof buf, "%s", v->sets);
    int bad = 0;
    for (char *tok = strtok(buf, "\n"); tok != NULL; tok = strtok(NULL, "\n"))
      bad |= hb_scene_set(scene, tok, err, sizeof err) != 0;
    const hb_config *cfg = hb_scene_config(scene);
    hb_forcing forcing;
    if (bad || hb_forcing_init(&forcing, cfg, scene->tab_interp) != 0) {
      printf("FAIL %s: cannot set up: %s\n", v->label, err);
      fails++;
      hb_scene_free(scene);
      continue;
    }
    hb_cs_params F;
    hb_cs_params_fill(&F, cfg, &forcing);
    int n_ok = 0, n_mis = 0;
    const double worst =
        hb_cs_compare_rhs(cfg, &forcing, v->rhs, &F, 1000, 777u + (unsigned)i, &n_ok, &n_mis);
    const int ok = worst <= 16.0 && n_mis == 0 && n_ok >= 500;
    printf("%s %s: %d states accepted, %d mismatched, worst %.3g ulps of the largest term\n",
           ok ? "ok  " : "FAIL", v->label, n_ok, n_mis, worst);
    fails += !ok;
    hb_forcing_free(&forcing);
    hb_scene_free(scene);
  }
  printf("%d variants, %d failed\n", hb_cs_n_variants, fails);
  return fails ? 1 : 0;
}
