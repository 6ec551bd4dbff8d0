/*
 * hb_model.h — the contract between generated constitutive models and the
 * hyperbubble runtime.  Hand-written; the ONLY header that generated code
 * (generated/hb_model_*.h, generated/hb_registry.c) and the runtime share.
 *
 * A model describes the elastic term E(L) of the Rayleigh–Plesset /
 * Keller–Miksis equations, Gaudron, Warnez & Johnsen (2015) eqs (2.17),
 * (2.19), as a function of the stretch L = R/R0 of the bubble wall:
 *
 *     E(L) = 2 ∫_1^L (T_θθ − T_rr)(λ) / (λ (λ³ − 1)) dλ          [Pa]
 *
 * where λ = r/r_o is the hoop stretch of a material shell.  E > 0 for L > 1
 * (restoring), E(1) = 0, and E ≈ 4 η (L − 1) for small strain, η being the
 * linear shear modulus.
 *
 * Bump HB_MODEL_ABI_VERSION whenever this struct changes shape; the
 * generator writes the version it targets into every model and the runtime
 * refuses a model built for another version.
 */
#ifndef HB_MODEL_H
#define HB_MODEL_H

#include <stddef.h>

#define HB_MODEL_ABI_VERSION 2

/* Upper bound on parameters per model; lets callers use fixed arrays. */
#define HB_MODEL_MAX_PARAMS 8

/* One material parameter of a model, as declared in its spec file. */
typedef struct hb_param_info {
  const char *name;        /* spec key, e.g. "shear_modulus" */
  const char *unit;        /* SI unit, e.g. "Pa"; "1" if dimensionless */
  const char *description; /* one line */
  double default_value;    /* in `unit` */
  double min_value;        /* allowed closed range [min_value, max_value] */
  double max_value;
} hb_param_info;

/* Elastic term and its derivatives at one stretch. */
typedef struct hb_elastic {
  double E;       /* elastic term E(L), Pa */
  double dE_dL;   /* dE/dL, Pa (L = R/R0 is dimensionless) */
  double d2E_dL2; /* d²E/dL², Pa; only filled by `elastic_d2` */
} hb_elastic;

typedef struct hb_model {
  int abi_version; /* == HB_MODEL_ABI_VERSION of the generator */

  const char *name;          /* identical in spec file, header and CLI */
  const char *description;   /* one line */
  const char *reference;     /* literature reference */
  const char *law;           /* "none", "strain_energy", "stretch_energy", "stress_difference" */
  const char *method;        /* how E is evaluated: "closed_form" or "quadrature:..." */
  const char *spec_path;     /* spec file, relative to the source tree */
  const char *spec_sha256;   /* hash of the spec file's bytes */
  double verified_rel_error; /* worst measured error of E, dE/dL vs mpmath,
                                relative to max(|E|, η|L−1|) over the
                                verification grid */

  int n_params;
  const hb_param_info *params; /* n_params entries, in spec order */

  /* Linear shear modulus η(p), Pa (e.g. η1 + η2 for Mooney–Rivlin). */
  double (*shear_modulus)(const double *p);

  /* Valid stretch interval (L_min, L_max): where the model exists (e.g.
   * I1 − 3 < J_m for Gent) and E, dE/dL are finite in double precision.
   * L_min >= 0, L_max may be +inf.  A trajectory leaving it is an error. */
  void (*domain)(const double *p, double *L_min, double *L_max);

  /* E and dE/dL at L (d2E_dL2 left untouched).  Hot path of every RHS. */
  void (*elastic)(double L, const double *p, hb_elastic *out);

  /* E, dE/dL and d²E/dL² at L (for analytic Jacobians). */
  void (*elastic_d2)(double L, const double *p, hb_elastic *out);

  /* Deviatoric elastic Cauchy stress in the medium at hoop stretch
   * lam = r/r_o: out[0] = τ_rr, out[1] = τ_θθ = τ_φφ (Pa), trace-free:
   * τ_rr + 2 τ_θθ = 0.  Total stress = τ − p δ + viscous part. */
  void (*stress)(double lam, const double *p, double out[2]);

  /* dE/dp_j and d(dE/dL)/dp_j at L for every parameter j (n_params values each, Pa per unit of
   * p_j): the parameter terms of the forward sensitivity equations (hb_sens.c), differentiated
   * symbolically by derive/ from the same E and dE/dL.  NULL: the runtime differentiates E
   * numerically (a model written by hand).  Added in ABI 2. */
  void (*elastic_dp)(double L, const double *p, double *dE_dp, double *dg_dp);
} hb_model;

#endif /* HB_MODEL_H */
