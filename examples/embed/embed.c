/* embed.c — a host program driving hyperbubble through its public API.
 *
 * Part 1 runs a scene as the CLI does and reads its summary.  Part 2 is what a
 * CFD code with sub-grid bubbles does: it advances the bubble with its own time
 * steps and supplies the far-field pressure itself (here a ramp it would take
 * from its flow field).  The library never prints: messages come back through
 * the `err` buffers and the summary. */
#include <stdio.h>

#include <gsl/gsl_errno.h>
#include <hyperbubble.h>

typedef struct host_flow {
  double p0, dpdt; /* Pa, Pa/s: the pressure the host sees at the bubble */
} host_flow;

static void host_pressure(double t, double *p, double *dpdt, void *ctx) {
  const host_flow *f = ctx;
  *p = f->p0 + f->dpdt * t;
  *dpdt = f->dpdt;
}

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
  const double amplitudes[] = {5.0e6, 1.0e7, 2.0e7};
  for (int i = 0; i < 3; i++) {
    char set[64];
    snprintf(set, sizeof set, "forcing.amplitude=%g", amplitudes[i]);
    hb_solver *solver = NULL;
    if (hb_scene_set(scene, set, err, sizeof err) != HB_OK ||
        hb_solver_alloc(scene, HB_RECORD_SERIES, &solver, err, sizeof err) != HB_OK) {
      fprintf(stderr, "%s\n", err);
      hb_scene_free(scene);
      return 2;
    }
    hb_status st = hb_solver_run(solver);
    const hb_summary *s = hb_solver_summary(solver);
    printf("amplitude %8.3g Pa: status %s, R_min %.6e m at t = %.6e s, %zu samples\n",
           amplitudes[i], hb_status_name(st), s->R_min_first, s->t_min_first,
           hb_solver_series_length(solver));
    hb_solver_free(solver);
  }

  /* Part 2: host-driven, 100 host steps of 1 ns, pressure ramp 1 bar -> 51 bar */
  hb_solver *bubble = NULL;
  if (hb_solver_alloc(scene, 0, &bubble, err, sizeof err) != HB_OK) {
    fprintf(stderr, "%s\n", err);
    hb_scene_free(scene);
    return 2;
  }
  host_flow flow = {1.0e5, 5.0e6 / 1.0e-7};
  hb_solver_set_forcing(bubble, host_pressure, &flow);
  hb_status st = hb_solver_start(bubble);
  for (int k = 1; k <= 100 && st == HB_STATUS_OK; k++) {
    st = hb_solver_advance(bubble, k * 1.0e-9);
  }
  double t, R, Rdot;
  hb_solver_state(bubble, &t, &R, &Rdot);
  printf("host-driven: status %s, t = %.3e s, R = %.6e m, Rdot = %.4f m/s\n", hb_status_name(st), t,
         R, Rdot);
  hb_solver_free(bubble);
  hb_scene_free(scene);
  return st == HB_STATUS_OK ? 0 : 1;
}
