/* embed.c — a host program driving hyperbubble through its public API.
 *
 * It loads a scene, changes the far-field amplitude the way a host code would
 * (e.g. from its local pressure), solves, and reads the summary and the series.
 * The library never prints: all messages come back through `err` buffers. */
#include <stdio.h>

#include <gsl/gsl_errno.h>
#include <hyperbubble.h>

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: embed SCENE.toml\n");
    return 2;
  }
  gsl_set_error_handler_off(); /* the host decides how GSL reports errors */
  char err[1024];
  hb_scene *scene = NULL;
  if (hb_scene_load(argv[1], &scene, err, sizeof err) != HB_OK) {
    fprintf(stderr, "%s\n", err);
    return 2;
  }
  hb_solver *solver = NULL;
  if (hb_solver_alloc(scene, HB_RECORD_SERIES, &solver, err, sizeof err) != HB_OK) {
    fprintf(stderr, "%s\n", err);
    hb_scene_free(scene);
    return 2;
  }
  const double amplitudes[] = {5.0e6, 1.0e7, 2.0e7};
  for (int i = 0; i < 3; i++) {
    char set[64];
    snprintf(set, sizeof set, "forcing.amplitude=%g", amplitudes[i]);
    if (hb_scene_set(scene, set, err, sizeof err) != HB_OK) {
      fprintf(stderr, "%s\n", err); /* e.g. the scene's forcing has no amplitude */
      break;
    }
    /* the solver reads the scene at each run: re-allocate after changing it */
    hb_solver_free(solver);
    if (hb_solver_alloc(scene, HB_RECORD_SERIES, &solver, err, sizeof err) != HB_OK) {
      fprintf(stderr, "%s\n", err);
      hb_scene_free(scene);
      return 2;
    }
    hb_status st = hb_solver_run(solver);
    const hb_summary *s = hb_solver_summary(solver);
    printf("amplitude %8.3g Pa: status %s, R_min %.6e m at t = %.6e s, %zu samples\n",
           amplitudes[i], hb_status_name(st), s->R_min_first, s->t_min_first,
           hb_solver_series_length(solver));
  }
  hb_solver_free(solver);
  hb_scene_free(scene);
  return 0;
}
