/* hb_internal.h — runtime internals shared by the library's C files (not installed). */
#ifndef HB_INTERNAL_H
#define HB_INTERNAL_H

#include <gsl/gsl_interp.h>
#include <gsl/gsl_math.h> /* M_PI in strict C11 */

#include "hb_toml.h"
#include "hb_specialised.h" /* HB_RHS_* codes, the opaque forcing of specialised code */
#include "hyperbubble.h"

struct hb_scene {
  char *name;      /* file path or label */
  char *dir;       /* directory of the scene file, for relative paths */
  char sha256[65]; /* of the file's bytes */
  hb_tv *vals;     /* raw leaf values, file order, then overrides */
  size_t n_vals;
  char **overrides; /* "key=value" as given to hb_scene_set */
  size_t n_overrides;
  hb_config cfg; /* resolved from vals */
  char method[32];
  double *out_times, *prof_times, *tab_t, *tab_p;
  int tab_interp; /* 0 steffen, 1 akima, 2 cspline */
  char *tab_file; /* forcing.file as opened (relative to the scene's folder), or NULL */
  /* the model's domain at the last resolve (a quadrature model's domain() integrates E many
   * times; a --set of anything but the model or its parameters leaves it) */
  const hb_model *dom_model;
  double dom_params[HB_MODEL_MAX_PARAMS], dom_lo, dom_hi;
};

/* hb_scene.c */
int hb_scene_resolve(hb_scene *s, char *err, size_t errlen);

/* hb_forcing.c: p_inf(t), dp_inf/dt for the table type needs an interpolant. */
typedef struct hb_forcing {
  const hb_config *cfg;
  gsl_interp *interp;
  gsl_interp_accel *acc;
  hb_pinf_fn fn; /* host-supplied p_inf(t), replaces the scene's forcing */
  void *fn_ctx;
  size_t flat_lo, flat_hi; /* table: intervals flat_lo..flat_hi - 1 are flat (cache) */
} hb_forcing;
int hb_forcing_init(hb_forcing *f, const hb_config *cfg, int interp_kind);
void hb_forcing_free(hb_forcing *f);
void hb_forcing_eval(hb_forcing *f, double t, double *p, double *dpdt);
/* Step limit from the forcing's time scale: a step that starts at t (s) must
 * end by the returned time (s), so that no stepper steps over a pulse or a cycle.
 * INFINITY where p_inf is constant from t on, and for a host-supplied p_inf. */
double hb_forcing_step_end(hb_forcing *f, double t);
/* Read a two-column CSV (t s, p Pa).  Returns 0 or -1 with a message. */
int hb_table_read_csv(const char *path, size_t min_rows, double **t, double **p, size_t *n,
                      char *err, size_t errlen);

/* hb_analyze.c: the stretch L = R/R0 of the state of rest under a constant p_inf (Pa), by
 * the static balance (4.1) for the scene's model: 0, or -1 if none is found in its domain. */
int hb_equilibrium_stretch(const hb_config *c, double p_inf, double *L);
/* Linearisation of (2.17) about a state of rest L (or the local stiffness at any L):
 * omega^2 (rad^2/s^2; <= 0: not a stable rest) and the viscous decay rate beta (1/s) of
 * d'' + 2 beta d' + omega^2 d = 0. */
void hb_linear_oscillation(const hb_config *c, double L, double *omega2, double *beta);

/* hb_equations.c: dimensionless right-hand side. */
typedef struct hb_rhs_ctx {
  const hb_model *model;
  const double *params;
  double L_min, L_max; /* model domain */
  hb_forcing *forcing;
  hb_equation equation;
  /* scales */
  double R0, U, tscale, p0; /* m, m/s, s, Pa */
  /* dimensionless constants: pressures / p0, mu_h = mu/(rho U R0), inv_c = U/c */
  double inv_c, mu_h, S_h, pv_h, pG_h, k3;
  struct hb_thermal *th; /* thermal scenes: the gas field (hb_thermal.h); NULL: (2.13) */
  /* thermal scenes: a specialised wall equation in place of km_wall (set only by a compiled
   * solver, hb_cs_solve_thermal; NULL: km_wall) and its parameters */
  hb_cs_wall_fn wall;
  void *wall_params;
  long nrhs;
  long n_domain; /* evaluations rejected for leaving the domain */
  int last_fail; /* HB_RHS_* of the last failed evaluation */
} hb_rhs_ctx;
void hb_rhs_setup(hb_rhs_ctx *c, const hb_config *cfg, hb_forcing *f);
int hb_rhs(double tau, const double y[], double dydt[], void *ctx);
/* Thermal scenes (c->th set): the whole state (x, v, p, theta_1..; hb_thermal.h), p_B = p p0
 * from (T1) in (2.19); the same codes as hb_rhs. */
int hb_rhs_thermal(double tau, const double y[], double dydt[], void *ctx);
/* The same for a thermal state's x, v and p only (dydt[0 .. 2], the same values to the bit),
 * with the same refusals of the state (hb_thermal_dp); the fields' derivatives are not formed
 * (O(N) instead of O(N^2) for a dry gas): the end of each accepted step, where only Rdot and
 * Rddot are kept. */
int hb_rhs_thermal_wall(double tau, const double y[], double dydt[3], void *ctx);
/* For a state hb_rhs accepts: the largest magnitude among the terms of hb_rhs's sum (the scale
 * of its rounding error) and, in *lhs, the factor Rddot is divided by (hb_equations.c). */
double hb_rhs_rounding_scale(const hb_rhs_ctx *c, double tau, const double y[], double *lhs);
/* km_wall of hb_equations.c: (2.19)-(2.20) for a given p_B, dp_B/dtau (hb_cs_wall_fn's
 * contract); *scale (if not NULL) the largest magnitude of its terms times (1 + |v ic|). */
double hb_rhs_wall(const hb_rhs_ctx *c, double tau, double x, double v, double pB, double dpB,
                   double *lhs, double *scale);
/* hb_solver.c: the specialised wall equation of a thermal scene's solver (hb_cs_solve_thermal) */
void hb_solver_set_wall_(hb_solver *s, hb_cs_wall_fn wall, void *params);
/* Dimensional quantities at a dimensionless state. */
void hb_rhs_pressures(const hb_rhs_ctx *c, double tau, const double y[], double *pB, double *pinf,
                      double *E);

/* hb_sha256.c */
void hb_sha256_hex(const unsigned char *data, size_t len, char out[65]);

#endif
