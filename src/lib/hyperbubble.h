/*
 * hyperbubble.h — public C API of the hyperbubble runtime.
 *
 * One spherical bubble in a nonlinear Kelvin–Voigt medium, after Gaudron,
 * Warnez & Johnsen (2015), J. Fluid Mech. 766, 54–75: Rayleigh–Plesset
 * (2.17) or Keller–Miksis (2.19)–(2.20) with the elastic term E(R/R0) of
 * any registered model (hb_model.h, hb_registry.h).
 *
 * Objects and their life cycle (every object has an alloc/free pair; nothing
 * is global, nothing prints, nothing calls exit()):
 *
 *   hb_scene   a validated scene (TOML file or string, docs/scene-format.md)
 *              hb_scene_load / hb_scene_load_string / hb_scene_set / hb_scene_free
 *              (hb_scene_clone: a copy without reading the file again)
 *   hb_solver  the integrator for one scene, reusable for repeated runs
 *              hb_solver_alloc / hb_solver_run / hb_solver_free
 *              (hb_solver_set_output_times: the series at the caller's times)
 *   results    hb_solver_summary, hb_solver_series, hb_solver_events,
 *              hb_solver_profiles; writers hb_summary_write_json,
 *              hb_series_write_csv, hb_profiles_write_csv
 *   models     hb_elastic_eval (E, dE/dL over an array of stretches)
 *   analysis   hb_analyze (linear frequencies, equilibria, stability,
 *              collapse-radius estimate) and hb_analysis_write_json
 *
 * Errors: functions that can fail return 0 on success or a non-zero
 * hb_error, and write a one-line message into the caller's buffer
 * (err, errlen), which may be NULL.  A solver run that fails numerically is
 * not an API error: it returns a named hb_status and keeps what it computed.
 *
 * Units: SI everywhere in this API (m, s, m/s, Pa, kg/m^3, N/m, Pa s).
 * Thread safety: distinct objects may be used from distinct threads.
 *
 * GSL's error handler: the library never changes it (it is process-wide, so switching it around
 * a call would race with other threads) and checks every GSL return code itself.  GSL's default
 * handler aborts the process on an error that the library would report as a status: call
 * gsl_set_error_handler_off() once at start-up, before any thread solves (the CLI, the compiled
 * solvers and examples/embed do), or install a handler of your own that returns.
 */
#ifndef HYPERBUBBLE_H
#define HYPERBUBBLE_H

#include <stddef.h>
#include <stdio.h>

#include "hb_model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Library version, "MAJOR.MINOR.PATCH". */
const char *hb_version(void);

/* ---------------------------------------------------------------- errors */

typedef enum hb_error {
  HB_OK = 0,
  HB_E_SCENE = 1, /* invalid scene: syntax, unknown key, wrong type, out of range */
  HB_E_IO = 2,    /* a file could not be read or written */
  HB_E_NOMEM = 3, /* allocation failed */
  HB_E_ARG = 4    /* invalid argument to an API function */
} hb_error;

/* Outcome of a solver run. */
typedef enum hb_status {
  HB_STATUS_OK = 0,
  HB_STATUS_STEP_SIZE_UNDERFLOW, /* the step fell below the minimum step */
  HB_STATUS_MAX_STEPS,           /* solve.max_steps accepted steps were not enough */
  HB_STATUS_LEFT_MODEL_DOMAIN,   /* R/R0 left the model's domain() */
  HB_STATUS_NONFINITE,           /* the state or right-hand side became non-finite */
  HB_STATUS_STEPPER_FAILURE,     /* the stepper reported an internal failure */
  HB_STATUS_NOT_RUN,             /* hb_solver_run has not been called */
  HB_STATUS_WALL_BOILING         /* thermal.mass_transfer: p_B fell to p_v,sat(T_w) */
} hb_status;

/* "ok", "step_size_underflow", "max_steps", "left_model_domain", "nonfinite",
 * "stepper_failure", "not_run". */
const char *hb_status_name(hb_status status);

/* ----------------------------------------------------------------- scene */

typedef enum hb_equation { HB_EQ_RAYLEIGH_PLESSET, HB_EQ_KELLER_MIKSIS } hb_equation;

typedef enum hb_forcing_type {
  HB_FORCING_CONSTANT,
  HB_FORCING_STEP,
  HB_FORCING_HARMONIC,
  HB_FORCING_GAUSSIAN,
  HB_FORCING_HISTOTRIPSY,
  HB_FORCING_TABLE
} hb_forcing_type;

/* The resolved, validated content of a scene (read-only view). */
typedef struct hb_config {
  /* [medium] */
  const hb_model *model;              /* from the registry */
  double params[HB_MODEL_MAX_PARAMS]; /* model parameters, units from model->params */
  double density;                     /* rho, kg/m^3 */
  double sound_speed;                 /* c, m/s; INFINITY for an incompressible medium */
  double viscosity;                   /* mu, Pa s */
  double surface_tension;             /* S, N/m */
  /* [bubble] */
  double radius;              /* R0, stress-free radius, m */
  double initial_radius;      /* R(0), m */
  double initial_velocity;    /* Rdot(0), m/s (resolved if "paper") */
  double polytropic_exponent; /* k */
  double vapour_pressure;     /* p_v, Pa */
  double gas_pressure;        /* p_G0 of eq. (2.13), Pa (resolved) */
  /* [forcing] */
  hb_forcing_type forcing;
  double ambient_pressure; /* p0, Pa: the pressure before any step */
  double amplitude;        /* A, Pa */
  double frequency;        /* f, Hz */
  double phase;            /* phi, rad */
  double sign;             /* +1 or -1 (harmonic) */
  double delay;            /* t0, s */
  double width;            /* w, s (gaussian) */
  double power;            /* n (histotripsy) */
  size_t table_length;     /* table forcing: rows */
  const double *table_t;   /* s */
  const double *table_p;   /* Pa */
  /* [solve] */
  hb_equation equation;
  double t_end;      /* s */
  double rtol, atol; /* atol on the dimensionless state (R/R0, Rdot/U) */
  double h_init;     /* first step, s; 0 = automatic */
  double h_min;      /* minimum step, s; 0 = a few ulps of t */
  long max_steps;    /* accepted steps */
  const char *method;
  /* [output] */
  size_t n_output_times;
  const double *output_times;       /* s; series at these times (else at the steps) */
  double emitted_pressure_distance; /* m; 0 = no emitted-pressure column */
  /* [profiles] */
  size_t n_profile_times;
  const double *profile_times; /* s */
  double profile_r_max;        /* outer radius in units of R(t) */
  int profile_points;
  /* [thermal] (docs/thermal.md); thermal = 0 (no table, or gas = "polytropic"): the
   * polytropic law (2.13) and nothing below is used */
  int thermal;                /* 1: heat transfer in the gas, cold-liquid wall */
  double ambient_temperature; /* T_inf, K */
  double conductivity_a;      /* K(T) = a T + b: a in W/(m K^2) */
  double conductivity_b;      /* b in W/(m K) */
  double gamma;               /* ratio of specific heats */
  int bubble_points;          /* Chebyshev nodes in [0, R], wall and centre included */
  int thermal_fd2;            /* thermal.grid = "fd2": IMRv2's uniform second-order grid instead */
  int thermal_conserve;  /* thermal.conserve_gas: the discrete gas amount held (docs/thermal.md) */
  int medium_conduction; /* 1: heat equation in the medium, T and flux continuous at R */
  double medium_conductivity;   /* K_m, W/(m K) */
  double medium_diffusivity;    /* D_m = K_m/(rho c_p,m), m^2/s */
  int medium_points;            /* nodes in xi, wall and r = infinity included */
  double medium_length;         /* L of the map r/R = 1 + L (2/(1 + xi) - 1) */
  int mass_transfer;            /* 1: vapour mass fraction field, saturation at the wall */
  double vapour_diffusivity;    /* D, m^2/s, binary vapour-gas */
  double saturation_a;          /* p_v,sat(T) = a exp(-b/T): a in Pa */
  double saturation_b;          /* b in K */
  double vapour_molar_mass;     /* kg/mol */
  double gas_molar_mass;        /* kg/mol, the non-condensable gas */
  double vapour_conductivity_a; /* K_v(T) = a T + b, W/(m K^2) */
  double vapour_conductivity_b; /* W/(m K) */
  double latent_heat;           /* L, J/kg (with medium_conduction) */
} hb_config;

typedef struct hb_scene hb_scene;

/* Load and validate a scene file.  On success *out owns a new scene. */
int hb_scene_load(const char *path, hb_scene **out, char *err, size_t errlen);

/* The same from a string; `name` labels messages (and relative paths are
 * resolved against the current directory). */
int hb_scene_load_string(const char *text, const char *name, hb_scene **out, char *err,
                         size_t errlen);

/* Override one key: "section.key=value", the value written as in TOML (a
 * bare word is taken as a string).  The whole scene is re-validated; on
 * error the scene is left as it was. */
int hb_scene_set(hb_scene *scene, const char *assignment, char *err, size_t errlen);

/* Switch the scene's model to `model` (a registered name), replacing medium.model and the whole
 * [medium.parameters] table with the model's parameters: params[0..n_params) in spec order, or,
 * when params is NULL, starting values from the scene's present model (docs/scene-format.md,
 * "Switching the model"): a parameter that shares its name with one of the old model's keeps
 * that value; the largest set of the others whose ranges contain 0 and which make the model
 * neo-Hookean at 0 (its nested point: Mooney-Rivlin's shear_modulus_2, quadratic_kv's alpha)
 * start at 0; each remaining one at the point of a grid over its range nearest to neo-Hookean
 * (Fung's alpha near its lower bound) when that is clearly nearer than its registry default,
 * else at the default; and when no parameter in Pa kept a value by name, the parameters in Pa
 * are scaled so that the linear shear modulus is the old model's.  The scene is validated
 * again; on error it is left as it was.  The overrides list it as
 * "medium.model=NAME (parameters replaced)". */
int hb_scene_set_model(hb_scene *scene, const char *model, const double *params, char *err,
                       size_t errlen);

/* A new scene equal to `scene` (its values, overrides, name, folder and SHA-256), validated
 * again but not read or parsed again: a sweep makes one per point from a base scene.
 * `scene` is only read, so threads may clone one scene at once. */
int hb_scene_clone(const hb_scene *scene, hb_scene **out, char *err, size_t errlen);

void hb_scene_free(hb_scene *scene);

const hb_config *hb_scene_config(const hb_scene *scene);

/* Scene label (the file path) and SHA-256 of the scene file's bytes (hex). */
const char *hb_scene_name(const hb_scene *scene);
const char *hb_scene_sha256(const hb_scene *scene);
/* The table a `table` forcing reads (forcing.file, as opened), or NULL for other forcings. */
const char *hb_scene_table_file(const hb_scene *scene);

/* Overrides applied with hb_scene_set, in order ("key=value"). */
size_t hb_scene_override_count(const hb_scene *scene);
const char *hb_scene_override(const hb_scene *scene, size_t i);

/* Characteristic scales: U = sqrt(p0/rho) (m/s) and t* = R0/U (s). */
double hb_scene_velocity_scale(const hb_scene *scene);
double hb_scene_time_scale(const hb_scene *scene);

/* ------------------------------------------------------------- forcing */

/* p_inf(t) and dp_inf/dt (Pa, Pa/s) of the scene's forcing at t >= 0.
 * A step is applied at t = 0+, so every t >= 0 sees p0 + A. */
void hb_scene_forcing(const hb_scene *scene, double t, double *p, double *dpdt);

/* ---------------------------------------------------------- sensitivities */

#define HB_SENS_MAX_KEYS 16

/* Forward sensitivities (docs/fitting.md, "Sensitivities"): integrates the state together with
 * its derivatives with respect to the scene keys `keys` (medium.parameters.NAME,
 * medium.viscosity, medium.surface_tension, medium.sound_speed, bubble.radius,
 * bubble.initial_radius, bubble.initial_velocity, bubble.gas_pressure, bubble.vapour_pressure,
 * bubble.polytropic_exponent, bubble.equilibrium_radius) with the scene's solve.method (a src/rk
 * stepper; dense output), rtol and atol, the sensitivities in the error norm.  At the n
 * increasing times (s, >= 0) it writes R (m), Rdot (m/s) and dR[i * nkeys + k] = dR(t_i)/d
 * theta_k (SI).  *n_rhs (if not NULL) gets the augmented RHS evaluations.  0; 1 when the
 * integration failed; 2 for what cannot be done (an unsupported key, a GSL method); err says
 * which. */
int hb_sensitivities(const hb_scene *scene, const char *const *keys, size_t nkeys,
                     const double *times, size_t n, double *R, double *Rdot, double *dR,
                     long *n_rhs, char *err, size_t errlen);

/* ---------------------------------------------------------------- solver */

/* Flags for hb_solver_alloc: what to record besides the summary. */
#define HB_RECORD_SERIES 1u   /* time series (at output.times, else at every step) */
#define HB_RECORD_EVENTS 2u   /* every located extremum of R */
#define HB_RECORD_PROFILES 4u /* radial profiles at profiles.times */

/* One sample of the time series (SI). */
typedef struct hb_sample {
  double t;      /* s */
  double R;      /* m */
  double Rdot;   /* m/s */
  double Rddot;  /* m/s^2 */
  double pB;     /* bubble pressure (2.13), Pa */
  double pinf;   /* far-field pressure p_inf(t), Pa */
  double E;      /* elastic term E(R/R0), Pa */
  double p_emit; /* emitted pressure at output.emitted_pressure_distance, Pa (0 if off) */

  /* thermal scenes: gas temperature at r = R and r = 0, K (else 0); pB is then (T1) */
  double T_wall, T_centre;
  /* thermal.mass_transfer: the vapour mass fraction at r = R (else 0) */
  double wall_vapour;
} hb_sample;

typedef enum hb_event_kind { HB_EVENT_MIN = -1, HB_EVENT_MAX = 1 } hb_event_kind;

/* A local extremum of R for t > 0: a root of Rdot located to solver accuracy. */
typedef struct hb_event {
  hb_event_kind kind;
  double t; /* s */
  double R; /* m */
} hb_event;

/* A radial profile of the medium at time t: n points from r = R(t) outward.
 * Columns per point: r (m), hoop stretch r/r_o, elastic deviatoric stresses
 * tau_rr and tau_tt (Pa), viscous stresses (Pa), pressure p (Pa). */
typedef struct hb_profile {
  double t, R, Rdot, Rddot;
  int n;
  double *r, *stretch, *tau_rr, *tau_tt, *visc_rr, *visc_tt, *p;
} hb_profile;

#define HB_MAX_WARNINGS 4

typedef struct hb_summary {
  hb_status status;
  char message[256];               /* non-empty when status != ok */
  int has_min_first;               /* 0: there is no local minimum for t > 0 */
  double R_min_first, t_min_first; /* m, s: first local minimum (Rdot - to +) */
  double R_min, R_max;             /* m: global extremes, t = 0 and t_end included */
  double Rdot_max_abs;             /* m/s */
  double mach_max;                 /* Rdot_max_abs / c (0 when c = inf) */
  double R_final, t_final;         /* m, s: last state (t_end when ok) */
  long steps, rejected_steps, rhs_evals;
  size_t n_minima, n_maxima;
  size_t n_warnings;
  char warnings[HB_MAX_WARNINGS][160];
  /* thermal scenes (else 0): peak centre temperature over the accepted steps (K), and the
   * largest relative drift of the gas amount p R^3 int y^2/T dy from its initial value */
  double T_max, gas_mass_drift;
} hb_summary;

typedef struct hb_solver hb_solver;

/* Allocate a solver for `scene` (which must outlive it).  `record` is a set
 * of HB_RECORD_* flags; 0 keeps only the summary and allocates nothing else. */
int hb_solver_alloc(const hb_scene *scene, unsigned record, hb_solver **out, char *err,
                    size_t errlen);

/* Integrate from t = 0 to t_end.  May be called again (it starts over). */
hb_status hb_solver_run(hb_solver *solver);

void hb_solver_free(hb_solver *solver);

/* Record the series at `times` (s, n values in [0, t_end], increasing; copied) instead of the
 * scene's output times, for the next runs of this solver, from the dense output as
 * output.times does; n = 0 restores the scene's.  Lets several solvers of one const scene ask
 * for different times.  0, HB_E_ARG with a message naming `times`, or HB_E_NOMEM. */
int hb_solver_set_output_times(hb_solver *solver, const double *times, size_t n, char *err,
                               size_t errlen);

/* Step by step, for a host code that advances the bubble with its own time
 * steps (e.g. a sub-grid bubble in a CFD solver): hb_solver_start sets the
 * initial state (t = 0); hb_solver_advance integrates to t (s, clipped to
 * t_end) and returns the status so far; hb_solver_state gives the current t,
 * R and Rdot.  The summary and records accumulate over the calls. */
hb_status hb_solver_start(hb_solver *solver);
hb_status hb_solver_advance(hb_solver *solver, double t);
void hb_solver_state(const hb_solver *solver, double *t, double *R, double *Rdot);

/* Far-field pressure from the host instead of the scene's [forcing]: fn fills
 * p (Pa) and dp/dt (Pa/s) at time t (s); it must be smooth between the times
 * passed to hb_solver_advance.  fn = NULL restores the scene's forcing.  The
 * scene's ambient_pressure still sets p_G0 and the scales. */
typedef void (*hb_pinf_fn)(double t, double *p, double *dpdt, void *ctx);
void hb_solver_set_forcing(hb_solver *solver, hb_pinf_fn fn, void *ctx);

const hb_summary *hb_solver_summary(const hb_solver *solver);
size_t hb_solver_series_length(const hb_solver *solver);
const hb_sample *hb_solver_series(const hb_solver *solver);
size_t hb_solver_event_count(const hb_solver *solver);
const hb_event *hb_solver_events(const hb_solver *solver);
size_t hb_solver_profile_count(const hb_solver *solver);
const hb_profile *hb_solver_profiles(const hb_solver *solver);

/* Write the summary as JSON (keys in docs/scene-format.md).  A negative
 * time_per_solve_s leaves that key out.  Returns 0 or HB_E_IO. */
int hb_summary_write_json(const hb_solver *solver, FILE *fp, double time_per_solve_s);
/* The same JSON from data: a summary of `scene` solved with `method` (NULL: the scene's),
 * by a specialised solver if `specialised` (provenance "specialised": true). */
int hb_summary_write_json_data(FILE *fp, const hb_scene *scene, const hb_summary *summary,
                               const char *method, int specialised, double time_per_solve_s);

/* Write the series / profiles as CSV with a units header.  0 or HB_E_IO. */
int hb_series_write_csv(const hb_solver *solver, FILE *fp);
int hb_profiles_write_csv(const hb_solver *solver, FILE *fp);

/* ---------------------------------------------------------------- models */

/* E(L) and dE/dL (Pa) of `model` at n stretches L[i] with the parameters `params`
 * (model->n_params values, in the model's units): E[i], dE_dL[i]; NaN where L[i] is not
 * inside the model's domain (L_min, L_max).  Every parameter must be finite and inside its
 * declared range [min_value, max_value]: otherwise HB_E_ARG with a message naming it, and
 * nothing is written.  The arrays may be as long as memory allows; no allocation. */
int hb_elastic_eval(const hb_model *model, const double *params, size_t n, const double *L,
                    double *E, double *dE_dL, char *err, size_t errlen);

/* -------------------------------------------------------------- analysis */

typedef struct hb_analysis {
  double shear_modulus; /* eta(p) of the model, Pa */
  /* linear oscillations about R0 (eqs 3.4, 3.5); rad/s and Hz */
  double omega_natural, f_natural; /* nu = 0 in (3.5) */
  double omega_peak, f_peak;       /* (3.5); 0 if it does not exist */
  double omega_damped, f_damped;   /* ring-down: sqrt(omega_n^2 - (2 nu/R0^2)^2) */
  /* the same from the general linearisation at R0 with the model's dE/dL */
  double omega_natural_general;
  /* equilibrium after the forcing's step (4.1), any model: R_eq (m) */
  int has_equilibrium_after;
  double R_eq_after;
  /* stability (3.7), derived: omega_n^2 > 0 at R0 */
  double omega2_at_R0; /* rad^2/s^2 */
  int stable;
  double blake_lhs, blake_rhs_derived,
      blake_rhs_printed; /* p_v - p0, 4/3 (S/R0 + eta), (4 S/R0 + eta)/3 */
  /* collapse radius estimate (3.10), neo-Hookean isothermal: R_min (m) */
  int has_collapse_estimate;
  double R_min_estimate;
  char note[256];
  /* thermal scenes (gas = "heat_transfer"): Prosperetti's (1977) linear theory at R0
   * (docs/thermal.md), the complex root omega of
   * -rho R0^2 omega^2 + 4 i mu omega + p_B0 Phi(omega) - 2S/R0 + dE/dL(1) = 0 */
  int has_thermal;
  double thermal_omega, thermal_f;       /* Re omega, rad/s and Hz */
  double thermal_decay_rate;             /* Im omega, 1/s: viscous and thermal damping */
  double thermal_k_eff;                  /* Re Phi(Re omega)/3, the effective polytropic exponent */
  double thermal_phi_re, thermal_phi_im; /* Phi(Re omega) */
  double thermal_diffusivity;            /* D = K(T_inf)(gamma - 1) T_inf/(gamma p_B0), m^2/s */
  double thermal_peclet;                 /* Re omega R0^2/D */
} hb_analysis;

/* Fill *out for the scene.  0, or an error with a message. */
int hb_analyze(const hb_scene *scene, hb_analysis *out, char *err, size_t errlen);
int hb_analysis_write_json(const hb_scene *scene, const hb_analysis *a, FILE *fp);

#ifdef __cplusplus
}
#endif

#endif /* HYPERBUBBLE_H */
