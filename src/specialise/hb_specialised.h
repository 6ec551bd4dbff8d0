/*
 * hb_specialised.h — the contract between libhyperbubble and specialised code: the right-hand
 * side that derive/scene_rhs.py generates for one scene and the loop that hb_compile_driver.h
 * instantiates around it (`hyperbubble compile`, sweep kernels).  Hand-written, like
 * hb_model.h for the models: an ABI version, the dimensionless groups of the RHS, the
 * parameter struct, the refusal codes, and the few library functions that specialised code
 * calls.  Runtime internals (hb_internal.h) stay out: the forcing is an opaque handle.
 */
#ifndef HB_SPECIALISED_H
#define HB_SPECIALISED_H

#include "hb_model.h"
#include "hyperbubble.h"

/* Raised with any change of this header that specialised code compiled against it sees. */
#define HB_SPECIALISED_ABI                                                                         \
  3 /* 2: hb_cs_wall_fn, hb_cs_solve_thermal; 3: hb_config.thermal_conserve */

/* Why an RHS refuses a state (its return value; 0: accepted). */
/* HB_RHS_BOILING: a thermal scene's wall boils (hb_thermal.h); HB_RHS_FIELD: a thermal field
 * left its domain with the state finite (T <= 0 at a node, k outside [0, 1), no wall
 * temperature); never from specialised code */
enum {
  HB_RHS_OK = 0,
  HB_RHS_NONPOSITIVE = 1,
  HB_RHS_DOMAIN = 2,
  HB_RHS_NONFINITE = 3,
  HB_RHS_BOILING = 4,
  HB_RHS_FIELD = 5
};

/* Groups of the dimensionless RHS (docs/design.md, "Specialised solvers").  The order is
 * the order of HB_CS_GROUP_NAMES and of the generator's group table. */
enum {
  HB_CS_INV_C,   /* U/c, 0 for Rayleigh–Plesset or c = inf */
  HB_CS_MU_H,    /* mu/(rho U R0) */
  HB_CS_S_H,     /* S/(p0 R0) */
  HB_CS_PV_H,    /* p_v/p0 */
  HB_CS_PG_H,    /* p_G0/p0 */
  HB_CS_K3,      /* 3k */
  HB_CS_INV_P0,  /* 1/p0, Pa^-1 (scales E and dE/dL) */
  HB_CS_PSTEP_H, /* (p0 + A)/p0: step forcing */
  HB_CS_SA_H,    /* sign A/p0: harmonic forcing */
  HB_CS_W,       /* 2 pi f, rad/s: harmonic forcing (the argument is formed as the runtime's) */
  HB_CS_TSCALE,  /* t_s = R0/U, s */
  HB_CS_PHASE,   /* phi, rad */
  HB_CS_SAW_H,   /* sign A w t_s / p0 (dp_inf/dt, harmonic; t_s = R0/U) */
  HB_CS_L_MIN,   /* model domain (L_min, L_max) */
  HB_CS_L_MAX,
  HB_CS_N_GROUPS
};

#define HB_CS_GROUP_NAMES                                                                          \
  {                                                                                                \
    "inv_c", "mu_h", "S_h", "pv_h", "pG_h", "k3", "inv_p0", "pstep_h", "sA_h", "w", "tscale",      \
        "phase", "sAw_h", "L_min", "L_max"                                                         \
  }

/* p_inf(t) of the scene (hb_forcing.c), opaque to specialised code. */
typedef struct hb_forcing hb_forcing;

/* Run-time parameters of a specialised RHS: the free groups and model parameters, the
 * forcing for types that are not specialised, and the reason of the last refusal. */
typedef struct hb_cs_params {
  double g[HB_CS_N_GROUPS];
  double model[HB_MODEL_MAX_PARAMS];
  hb_forcing *forcing; /* gaussian, histotripsy, table: the runtime's p_inf(t) (opaque) */
  double tscale;       /* s, t = tau t* */
  double p0;           /* Pa */
  int last_fail;       /* HB_RHS_* of the last refused state */
} hb_cs_params;

/* A refused state: remember why (for the run's status), ask for a smaller step. */
static inline int hb_cs_fail(hb_cs_params *F, int why) {
  F->last_fail = why;
  return why;
}

/* A thermal scene's wall equation, specialised (derive/scene_rhs.py): (2.19)-(2.20) at (tau, x,
 * v) for the bubble pressure pB and its tau-derivative dpB (scaled by p0), as km_wall of
 * hb_equations.c: the right-hand side, *lhs the bracket Rddot is multiplied by.  params: an
 * hb_cs_params.  Refuses nothing (hb_rhs_thermal checks the state and the result). */
typedef double (*hb_cs_wall_fn)(double tau, double x, double v, double pB, double dpB, double *lhs,
                                void *params);

/* The groups of `cfg`, from the runtime's own set-up (identical numbers). */
void hb_cs_groups(const hb_config *cfg, double g[HB_CS_N_GROUPS]);
/* Fill the run-time parameters of a specialised RHS from a loaded scene. */
void hb_cs_params_fill(hb_cs_params *F, const hb_config *cfg, hb_forcing *forcing);
/* The scene's forcing (after --set): 0, or -1 (no memory); closed by hb_cs_forcing_close. */
int hb_cs_forcing_open(const hb_scene *scene, hb_forcing **out);
void hb_cs_forcing_close(hb_forcing *f);
/* p_inf (Pa) and dp_inf/dt (Pa/s) at t (s). */
void hb_forcing_eval(hb_forcing *f, double t, double *p, double *dpdt);
/* The latest end (s) of a step from t (s): the forcing's time scale; INFINITY for none. */
double hb_forcing_step_end(hb_forcing *f, double t);

/* A thermal scene (hb_thermal.h) solved by the library's solver (its field, its stepper: the
 * scene's solve.method, or `method` if not NULL) with `wall` (params F) in place of km_wall in
 * hb_rhs_thermal, `repeat` >= 1 times (*best_s, if not NULL: the fastest solve, s).  Every
 * located extremum of the last solve goes to on_event (if not NULL).  0 with *sum, or 2 with
 * the reason in err. */
int hb_cs_solve_thermal(const hb_scene *scene, const char *method, hb_cs_wall_fn wall,
                        hb_cs_params *F, long repeat, double *best_s,
                        void (*on_event)(void *ctx, hb_event_kind kind, double t, double R),
                        void *ctx, hb_summary *sum, char *err, size_t errlen);

#endif
