/*
 * hb_scene.c — scene loading, validation and overrides (docs/scene-format.md).
 *
 * The TOML is flattened by hb_toml.cpp into leaf values with positions; this
 * file checks every one of them against the key table below: unknown keys,
 * wrong types and values out of range are errors naming file, line, column
 * and key, and nothing is resolved.  p_G0 follows the rules built
 * on Gaudron et al. (2015) eq. (2.13) and §4.2.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hb_file.h"
#include "hb_internal.h"
#include "hb_registry.h"
#include "hb_thermal.h"
#ifdef HB_HAVE_RK
#include "hb_rk.h" /* HB_RK_METHOD_NAMES */
#endif

#define HB_SCENE_MAX_BYTES (1u << 20) /* a scene is a few hundred bytes */
#define HB_MAX_OUTPUT_TIMES 10000000u
/* solve.max_steps: the solver counts trial steps up to 20 * max_steps in a long */
#define HB_MAX_STEPS_LIMIT 1000000000000LL
/* t_end in units of R0/sqrt(p0/rho): beyond this no step can resolve the bubble (with
 * max_steps <= 1e12 the run could not reach it anyway) and t loses its last digits */
#define HB_MAX_TIME_SCALES 1e12

typedef enum { K_NUM, K_INT, K_STR, K_NUMS, K_NUM_OR_WORD, K_BOOL } key_kind;

typedef struct key_spec {
  const char *key;
  key_kind kind;
  const char *word; /* K_NUM_OR_WORD: the accepted word */
} key_spec;

enum {
  SCHEMA,
  M_MODEL,
  M_DENSITY,
  M_SOUND,
  M_VISC,
  M_SURF,
  B_RADIUS,
  B_RINIT,
  B_VINIT,
  B_REQ,
  B_K,
  B_PV,
  B_PG,
  F_TYPE,
  F_P0,
  F_A,
  F_FREQ,
  F_PHASE,
  F_SIGN,
  F_DELAY,
  F_WIDTH,
  F_POWER,
  F_FILE,
  F_INTERP,
  S_EQ,
  S_TEND,
  S_CYCLES,
  S_RTOL,
  S_ATOL,
  S_METHOD,
  S_MAXSTEPS,
  S_HINIT,
  S_HMIN,
  O_TIMES,
  O_INTERVAL,
  O_EMIT,
  P_TIMES,
  P_RMAX,
  P_POINTS,
  T_GAS,
  T_TINF,
  T_KA,
  T_KB,
  T_GAMMA,
  T_POINTS,
  T_GRID,
  T_MCOND,
  T_CONSERVE,
  T_MK,
  T_MD,
  T_MPOINTS,
  T_MLEN,
  T_MT,
  T_VD,
  T_PSA,
  T_PSB,
  T_MV,
  T_MG,
  T_KVA,
  T_KVB,
  T_LH,
  NKEYS
};

static const key_spec KEYS[NKEYS] = {
    [SCHEMA] = {"schema", K_INT, NULL},
    [M_MODEL] = {"medium.model", K_STR, NULL},
    [M_DENSITY] = {"medium.density", K_NUM, NULL},
    [M_SOUND] = {"medium.sound_speed", K_NUM_OR_WORD, "inf"},
    [M_VISC] = {"medium.viscosity", K_NUM, NULL},
    [M_SURF] = {"medium.surface_tension", K_NUM, NULL},
    [B_RADIUS] = {"bubble.radius", K_NUM, NULL},
    [B_RINIT] = {"bubble.initial_radius", K_NUM, NULL},
    [B_VINIT] = {"bubble.initial_velocity", K_NUM_OR_WORD, "paper"},
    [B_REQ] = {"bubble.equilibrium_radius", K_NUM, NULL},
    [B_K] = {"bubble.polytropic_exponent", K_NUM, NULL},
    [B_PV] = {"bubble.vapour_pressure", K_NUM, NULL},
    [B_PG] = {"bubble.gas_pressure", K_NUM, NULL},
    [F_TYPE] = {"forcing.type", K_STR, NULL},
    [F_P0] = {"forcing.ambient_pressure", K_NUM, NULL},
    [F_A] = {"forcing.amplitude", K_NUM, NULL},
    [F_FREQ] = {"forcing.frequency", K_NUM, NULL},
    [F_PHASE] = {"forcing.phase", K_NUM, NULL},
    [F_SIGN] = {"forcing.sign", K_NUM, NULL},
    [F_DELAY] = {"forcing.delay", K_NUM, NULL},
    [F_WIDTH] = {"forcing.width", K_NUM, NULL},
    [F_POWER] = {"forcing.power", K_NUM, NULL},
    [F_FILE] = {"forcing.file", K_STR, NULL},
    [F_INTERP] = {"forcing.interpolation", K_STR, NULL},
    [S_EQ] = {"solve.equation", K_STR, NULL},
    [S_TEND] = {"solve.t_end", K_NUM, NULL},
    [S_CYCLES] = {"solve.cycles", K_NUM, NULL},
    [S_RTOL] = {"solve.rtol", K_NUM, NULL},
    [S_ATOL] = {"solve.atol", K_NUM, NULL},
    [S_METHOD] = {"solve.method", K_STR, NULL},
    [S_MAXSTEPS] = {"solve.max_steps", K_INT, NULL},
    [S_HINIT] = {"solve.h_init", K_NUM, NULL},
    [S_HMIN] = {"solve.h_min", K_NUM, NULL},
    [O_TIMES] = {"output.times", K_NUMS, NULL},
    [O_INTERVAL] = {"output.interval", K_NUM, NULL},
    [O_EMIT] = {"output.emitted_pressure_distance", K_NUM, NULL},
    [P_TIMES] = {"profiles.times", K_NUMS, NULL},
    [P_RMAX] = {"profiles.r_max", K_NUM, NULL},
    [P_POINTS] = {"profiles.points", K_INT, NULL},
    [T_GAS] = {"thermal.gas", K_STR, NULL},
    [T_TINF] = {"thermal.ambient_temperature", K_NUM, NULL},
    [T_KA] = {"thermal.conductivity_a", K_NUM, NULL},
    [T_KB] = {"thermal.conductivity_b", K_NUM, NULL},
    [T_GAMMA] = {"thermal.gamma", K_NUM, NULL},
    [T_POINTS] = {"thermal.bubble_points", K_INT, NULL},
    [T_GRID] = {"thermal.grid", K_STR, NULL},
    [T_MCOND] = {"thermal.medium_conduction", K_BOOL, NULL},
    [T_CONSERVE] = {"thermal.conserve_gas", K_BOOL, NULL},
    [T_MK] = {"thermal.medium_conductivity", K_NUM, NULL},
    [T_MD] = {"thermal.medium_diffusivity", K_NUM, NULL},
    [T_MPOINTS] = {"thermal.medium_points", K_INT, NULL},
    [T_MLEN] = {"thermal.medium_length", K_NUM, NULL},
    [T_MT] = {"thermal.mass_transfer", K_BOOL, NULL},
    [T_VD] = {"thermal.vapour_diffusivity", K_NUM, NULL},
    [T_PSA] = {"thermal.saturation_a", K_NUM, NULL},
    [T_PSB] = {"thermal.saturation_b", K_NUM, NULL},
    [T_MV] = {"thermal.vapour_molar_mass", K_NUM, NULL},
    [T_MG] = {"thermal.gas_molar_mass", K_NUM, NULL},
    [T_KVA] = {"thermal.vapour_conductivity_a", K_NUM, NULL},
    [T_KVB] = {"thermal.vapour_conductivity_b", K_NUM, NULL},
    [T_LH] = {"thermal.latent_heat", K_NUM, NULL},
};

/* The tables a scene may have; one may be empty ([output] with no keys). */
static const char *const SECTIONS[] = {"medium", "medium.parameters", "bubble", "forcing", "solve",
                                       "output", "profiles",          "thermal"};
#define SECTIONS_EXPECTED                                                                          \
  "[medium], [medium.parameters], [bubble], [forcing], [solve], [output], [profiles] or "          \
  "[thermal]"

static int known_section(const char *key) {
  for (size_t i = 0; i < sizeof SECTIONS / sizeof SECTIONS[0]; i++) {
    if (strcmp(SECTIONS[i], key) == 0) {
      return 1;
    }
  }
  return 0;
}

/* SUNDIALS CVODE's methods (hb_cvode.c): thermal scenes only, where CMake found CVODE. */
static int is_cvode_method(const char *m) {
  return strcmp(m, "cvode") == 0 || strcmp(m, "cvode_tight") == 0;
}

/* The Rosenbrock methods (hb_ros.c): thermal scenes only. */
static int is_ros_method(const char *m) {
  return strcmp(m, "rodas5p") == 0 || strcmp(m, "rodas4") == 0;
}

/* Solver methods: GSL odeiv2 steppers, then the hand-written RK pairs (src/rk). */
static const char *const METHODS[] = {"rk2",
                                      "rk4",
                                      "rkf45",
                                      "rkck",
                                      "rk8pd",
                                      "rk1imp",
                                      "rk2imp",
                                      "rk4imp",
                                      "bsimp",
                                      "msbdf",
                                      "cvode",       /* thermal scenes; refused without CVODE */
                                      "cvode_tight", /* the same, Newton to 0.003 (hb_cvode.c) */
                                      "rodas5p",     /* thermal scenes: Rosenbrock (hb_ros.c) */
                                      "rodas4",
#ifdef HB_HAVE_RK
                                      HB_RK_METHOD_NAMES,
#endif
                                      NULL};

/* The GSL steppers: the first 10 of METHODS. */
static int is_gsl_method(const char *m) {
  for (int i = 0; i < 10; i++) {
    if (strcmp(METHODS[i], m) == 0) {
      return 1;
    }
  }
  return 0;
}

/* Defaults when the scene gives none (they reproduce R_min
 * of the §4.1 reference to 1e-8 relative). */
#define HB_DEFAULT_METHOD "rk8pd"
#define HB_DEFAULT_RTOL 1e-10
#define HB_DEFAULT_ATOL 1e-12
#define HB_DEFAULT_MAX_STEPS 1000000L

/* Forcing keys each type uses (1) or requires (2). */
static const struct {
  const char *name;
  hb_forcing_type type;
  signed char use[NKEYS];
} FORCINGS[] = {
    {"constant", HB_FORCING_CONSTANT, {[F_P0] = 2}},
    {"step", HB_FORCING_STEP, {[F_P0] = 2, [F_A] = 2}},
    {"harmonic",
     HB_FORCING_HARMONIC,
     {[F_P0] = 2, [F_A] = 2, [F_FREQ] = 2, [F_PHASE] = 1, [F_SIGN] = 1}},
    {"gaussian", HB_FORCING_GAUSSIAN, {[F_P0] = 2, [F_A] = 2, [F_DELAY] = 2, [F_WIDTH] = 2}},
    {"histotripsy",
     HB_FORCING_HISTOTRIPSY,
     {[F_P0] = 2, [F_A] = 2, [F_FREQ] = 2, [F_DELAY] = 2, [F_POWER] = 2}},
    {"table", HB_FORCING_TABLE, {[F_P0] = 2, [F_FILE] = 2, [F_INTERP] = 1}},
};

const char *hb_version(void) {
  return HB_VERSION_STRING;
}

/* ------------------------------------------------------------- messages */

typedef struct ctx {
  hb_scene *s;
  const hb_tv *slot[NKEYS];
  char *err;
  size_t errlen;
} ctx;

static int fail_at(ctx *c, const hb_tv *v, const char *fmt, ...) {
  char msg[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  if (c->err != NULL && c->errlen > 0) {
    if (v == NULL) {
      snprintf(c->err, c->errlen, "%s: %s", c->s->name, msg);
    } else if (v->line > 0) {
      snprintf(c->err, c->errlen, "%s:%d:%d: key '%s': %s", c->s->name, v->line, v->column, v->key,
               msg);
    } else {
      snprintf(c->err, c->errlen, "%s: --set %s: %s", c->s->name, v->key, msg);
    }
  }
  return HB_E_SCENE;
}

static const char *type_name(hb_tv_type t) {
  switch (t) {
  case HB_TV_INT:
    return "an integer";
  case HB_TV_FLOAT:
    return "a number";
  case HB_TV_STRING:
    return "a string";
  case HB_TV_BOOL:
    return "a boolean";
  case HB_TV_ARRAY:
    return "an array";
  case HB_TV_TABLE:
    return "a table";
  default:
    return "a date, time or table array";
  }
}

/* ------------------------------------------------------------- getters */

static int has(const ctx *c, int k) {
  return c->slot[k] != NULL;
}

/* Number at key k (already type-checked); *out untouched when absent. */
static void num(const ctx *c, int k, double *out) {
  if (c->slot[k] != NULL && (c->slot[k]->type == HB_TV_INT || c->slot[k]->type == HB_TV_FLOAT)) {
    *out = c->slot[k]->num;
  }
}

typedef enum { R_POS, R_NONNEG, R_FINITE, R_POS_OR_INF } range_kind;

static int check_range(ctx *c, int k, range_kind r) {
  const hb_tv *v = c->slot[k];
  if (v == NULL || !(v->type == HB_TV_INT || v->type == HB_TV_FLOAT)) {
    return 0;
  }
  double x = v->num;
  if (isnan(x)) {
    return fail_at(c, v, "must be a number, got nan");
  }
  switch (r) {
  case R_POS:
    if (!(x > 0.0) || isinf(x)) {
      return fail_at(c, v, "must be finite and > 0, got %g", x);
    }
    break;
  case R_NONNEG:
    if (!(x >= 0.0) || isinf(x)) {
      return fail_at(c, v, "must be finite and >= 0, got %g", x);
    }
    break;
  case R_FINITE:
    if (isinf(x)) {
      return fail_at(c, v, "must be finite, got %g", x);
    }
    break;
  case R_POS_OR_INF:
    if (!(x > 0.0)) {
      return fail_at(c, v, "must be > 0 (or \"inf\"), got %g", x);
    }
    break;
  }
  return 0;
}

static int check_times(ctx *c, int k, double t_end) {
  const hb_tv *v = c->slot[k];
  if (v == NULL) {
    return 0;
  }
  for (size_t i = 0; i < v->n_arr; i++) {
    double t = v->arr[i];
    if (!isfinite(t) || t < 0.0 || t > t_end * (1.0 + 1e-12)) {
      return fail_at(c, v, "element %zu = %g is outside [0, t_end = %g]", i, t, t_end);
    }
    if (i > 0 && !(t >= v->arr[i - 1])) {
      return fail_at(c, v, "times must be in increasing order (element %zu)", i);
    }
  }
  return 0;
}

/* ------------------------------------------------------------- resolve */

/* x in the fewest %g digits (6 to 17) that read back as x: "2e-07", yet every digit that
 * tells two neighbouring doubles apart */
static const char *shortest_g(char buf[32], double x) {
  for (int prec = 6; prec <= 17; prec++) {
    snprintf(buf, 32, "%.*g", prec, x);
    if (strtod(buf, NULL) == x) {
      break;
    }
  }
  return buf;
}

static int interp_min_rows(int kind) {
  return kind == 1 ? 5 : 3;
}

static char *join_path(const char *dir, const char *file) {
  size_t n = strlen(dir) + strlen(file) + 2;
  char *p = malloc(n);
  if (p == NULL) {
    return NULL;
  }
  if (file[0] == '/' || dir[0] == '\0') {
    snprintf(p, n, "%s", file);
  } else {
    snprintf(p, n, "%s/%s", dir, file);
  }
  return p;
}

/* 1. every key known, every type right */
static int resolve_keys(ctx *c) {
  hb_scene *s = c->s;
  for (size_t i = 0; i < s->n_vals; i++) {
    const hb_tv *v = &s->vals[i];
    int k = -1;
    for (int j = 0; j < NKEYS; j++) {
      if (strcmp(KEYS[j].key, v->key) == 0) {
        k = j;
        break;
      }
    }
    if (v->type == HB_TV_TABLE && k < 0) { /* a table with no keys: known, or a typo */
      if (known_section(v->key)) {
        continue;
      }
      return fail_at(c, v,
                     "unknown table (expected " SECTIONS_EXPECTED "; see docs/scene-format.md)");
    }
    if (strncmp(v->key, "medium.parameters.", 18) == 0) {
      continue; /* after the model is known */
    }
    if (k < 0) {
      return fail_at(c, v, "unknown key (see docs/scene-format.md)");
    }
    const key_spec *ks = &KEYS[k];
    int isnum = v->type == HB_TV_INT || v->type == HB_TV_FLOAT;
    switch (ks->kind) {
    case K_NUM:
      if (!isnum) {
        return fail_at(c, v, "must be a number, got %s", type_name(v->type));
      }
      break;
    case K_INT:
      if (v->type != HB_TV_INT) {
        return fail_at(c, v, "must be an integer, got %s", type_name(v->type));
      }
      break;
    case K_BOOL:
      if (v->type != HB_TV_BOOL) {
        return fail_at(c, v, "must be a boolean (true or false), got %s", type_name(v->type));
      }
      break;
    case K_STR:
      if (v->type != HB_TV_STRING) {
        return fail_at(c, v, "must be a string, got %s", type_name(v->type));
      }
      break;
    case K_NUMS:
      if (v->type != HB_TV_ARRAY || !v->arr_ok) {
        return fail_at(c, v, "must be an array of numbers");
      }
      break;
    case K_NUM_OR_WORD:
      if (!isnum && !(v->type == HB_TV_STRING && strcmp(v->str, ks->word) == 0)) {
        return fail_at(c, v, "must be a number or \"%s\"", ks->word);
      }
      break;
    }
    c->slot[k] = v;
  }
  return 0;
}

/* 2. required keys and the schema version */
static int resolve_required(ctx *c) {
  static const int required[] = {SCHEMA, M_MODEL, M_DENSITY, B_RADIUS, B_K, F_TYPE};
  for (size_t i = 0; i < sizeof required / sizeof required[0]; i++) {
    if (!has(c, required[i])) {
      return fail_at(c, NULL, "missing required key '%s'", KEYS[required[i]].key);
    }
  }
  if (c->slot[SCHEMA]->ival != 1) {
    return fail_at(c, c->slot[SCHEMA], "unsupported scene schema %lld (this build reads 1)",
                   c->slot[SCHEMA]->ival);
  }
  return 0;
}

/* 3. medium: model, density, sound speed, viscosity, surface tension, model parameters */
static int resolve_medium(ctx *c) {
  hb_scene *s = c->s;
  hb_config *cfg = &s->cfg;
  int rc;
  memset(cfg, 0, sizeof *cfg);
  cfg->model = hb_model_find(c->slot[M_MODEL]->str);
  if (cfg->model == NULL) {
    char names[512] = "";
    for (size_t i = 0; i < hb_model_count(); i++) {
      size_t len = strlen(names);
      snprintf(names + len, sizeof names - len, "%s%s", i ? ", " : "", hb_model_at(i)->name);
    }
    return fail_at(c, c->slot[M_MODEL], "unknown model \"%s\" (registered: %s)",
                   c->slot[M_MODEL]->str, names);
  }
  if (cfg->model->abi_version != HB_MODEL_ABI_VERSION) {
    return fail_at(c, c->slot[M_MODEL], "model built for ABI %d, runtime expects %d",
                   cfg->model->abi_version, HB_MODEL_ABI_VERSION);
  }
  if ((rc = check_range(c, M_DENSITY, R_POS)) || (rc = check_range(c, M_SOUND, R_POS_OR_INF)) ||
      (rc = check_range(c, M_VISC, R_NONNEG)) || (rc = check_range(c, M_SURF, R_NONNEG))) {
    return rc;
  }
  num(c, M_DENSITY, &cfg->density);
  cfg->sound_speed = INFINITY;
  num(c, M_SOUND, &cfg->sound_speed);
  num(c, M_VISC, &cfg->viscosity);
  num(c, M_SURF, &cfg->surface_tension);

  hb_model_default_params(cfg->model, cfg->params);
  for (size_t i = 0; i < s->n_vals; i++) {
    const hb_tv *v = &s->vals[i];
    if (strncmp(v->key, "medium.parameters.", 18) != 0) {
      continue;
    }
    int j = hb_model_param_index(cfg->model, v->key + 18);
    if (j < 0) {
      char names[256] = "";
      for (int q = 0; q < cfg->model->n_params; q++) {
        size_t len = strlen(names);
        snprintf(names + len, sizeof names - len, "%s%s", q ? ", " : "",
                 cfg->model->params[q].name);
      }
      return fail_at(c, v, "model \"%s\" has no parameter \"%s\" (parameters: %s)",
                     cfg->model->name, v->key + 18, cfg->model->n_params ? names : "none");
    }
    if (!(v->type == HB_TV_INT || v->type == HB_TV_FLOAT)) {
      return fail_at(c, v, "must be a number, got %s", type_name(v->type));
    }
    const hb_param_info *pi = &cfg->model->params[j];
    if (!(v->num >= pi->min_value && v->num <= pi->max_value) || !isfinite(v->num)) {
      return fail_at(c, v, "%g %s is outside the allowed range [%g, %g] of %s", v->num, pi->unit,
                     pi->min_value, pi->max_value, pi->name);
    }
    cfg->params[j] = v->num;
  }
  return 0;
}

/* 4. forcing: type, the keys it uses, their ranges */
static int resolve_forcing(ctx *c) {
  hb_config *cfg = &c->s->cfg;
  int rc;
  const char *ft = c->slot[F_TYPE]->str;
  int fi = -1;
  for (size_t i = 0; i < sizeof FORCINGS / sizeof FORCINGS[0]; i++) {
    if (strcmp(FORCINGS[i].name, ft) == 0) {
      fi = (int)i;
    }
  }
  if (fi < 0) {
    return fail_at(c, c->slot[F_TYPE],
                   "unknown forcing type \"%s\" (constant, step, harmonic, gaussian, "
                   "histotripsy, table)",
                   ft);
  }
  cfg->forcing = FORCINGS[fi].type;
  for (int k = F_P0; k <= F_INTERP; k++) {
    if (has(c, k) && FORCINGS[fi].use[k] == 0) {
      return fail_at(c, c->slot[k], "not used by forcing type \"%s\"", ft);
    }
    if (!has(c, k) && FORCINGS[fi].use[k] == 2) {
      return fail_at(c, NULL, "missing required key '%s' for forcing type \"%s\"", KEYS[k].key, ft);
    }
  }
  if ((rc = check_range(c, F_P0, R_POS)) || (rc = check_range(c, F_A, R_FINITE)) ||
      (rc = check_range(c, F_FREQ, R_POS)) || (rc = check_range(c, F_PHASE, R_FINITE)) ||
      (rc = check_range(c, F_DELAY, R_FINITE)) || (rc = check_range(c, F_WIDTH, R_POS)) ||
      (rc = check_range(c, F_POWER, R_POS))) {
    return rc;
  }
  num(c, F_P0, &cfg->ambient_pressure);
  num(c, F_A, &cfg->amplitude);
  num(c, F_FREQ, &cfg->frequency);
  num(c, F_PHASE, &cfg->phase);
  cfg->sign = 1.0;
  num(c, F_SIGN, &cfg->sign);
  if (cfg->sign != 1.0 && cfg->sign != -1.0) {
    return fail_at(c, c->slot[F_SIGN], "must be 1 or -1, got %g", cfg->sign);
  }
  num(c, F_DELAY, &cfg->delay);
  num(c, F_WIDTH, &cfg->width);
  num(c, F_POWER, &cfg->power);
  if (has(c, F_POWER) && cfg->power < 1.0) {
    return fail_at(c, c->slot[F_POWER], "must be >= 1 so that dp/dt is continuous, got %g",
                   cfg->power);
  }
  return 0;
}

/* 5. solve: equation, t_end, tolerances, step limits, method (t_end is needed by the table and
 * output times) */
static int resolve_solve(ctx *c) {
  hb_scene *s = c->s;
  hb_config *cfg = &s->cfg;
  int rc;
  cfg->equation = HB_EQ_KELLER_MIKSIS;
  if (has(c, S_EQ)) {
    const char *e = c->slot[S_EQ]->str;
    if (strcmp(e, "keller_miksis") == 0) {
      cfg->equation = HB_EQ_KELLER_MIKSIS;
    } else if (strcmp(e, "rayleigh_plesset") == 0) {
      cfg->equation = HB_EQ_RAYLEIGH_PLESSET;
    } else {
      return fail_at(c, c->slot[S_EQ], "unknown equation \"%s\" (keller_miksis, rayleigh_plesset)",
                     e);
    }
  }
  if (cfg->equation == HB_EQ_KELLER_MIKSIS && !has(c, M_SOUND)) {
    return fail_at(c, NULL,
                   "missing required key 'medium.sound_speed' (Keller–Miksis needs it; "
                   "\"inf\" for an incompressible medium)");
  }
  if (has(c, S_TEND) == has(c, S_CYCLES)) {
    return fail_at(c, has(c, S_TEND) ? c->slot[S_CYCLES] : NULL,
                   "give exactly one of 'solve.t_end' and 'solve.cycles'");
  }
  if ((rc = check_range(c, S_TEND, R_POS)) || (rc = check_range(c, S_CYCLES, R_POS)) ||
      (rc = check_range(c, S_RTOL, R_POS)) || (rc = check_range(c, S_ATOL, R_NONNEG)) ||
      (rc = check_range(c, S_HINIT, R_POS)) || (rc = check_range(c, S_HMIN, R_NONNEG))) {
    return rc;
  }
  if (has(c, S_TEND)) {
    num(c, S_TEND, &cfg->t_end);
  } else {
    if (!has(c, F_FREQ)) {
      return fail_at(c, c->slot[S_CYCLES], "needs a forcing with a frequency");
    }
    cfg->t_end = c->slot[S_CYCLES]->num / cfg->frequency;
    if (!isfinite(cfg->t_end)) {
      return fail_at(c, c->slot[S_CYCLES],
                     "%g cycles at forcing.frequency = %g Hz give t_end = %g s, not a finite time",
                     c->slot[S_CYCLES]->num, cfg->frequency, cfg->t_end);
    }
  }
  cfg->rtol = HB_DEFAULT_RTOL;
  cfg->atol = HB_DEFAULT_ATOL;
  num(c, S_RTOL, &cfg->rtol);
  num(c, S_ATOL, &cfg->atol);
  if (cfg->rtol < 1e-15 || cfg->rtol > 0.1) {
    return fail_at(c, c->slot[S_RTOL], "must be in [1e-15, 0.1], got %g", cfg->rtol);
  }
  num(c, S_HINIT, &cfg->h_init);
  num(c, S_HMIN, &cfg->h_min);
  cfg->max_steps = HB_DEFAULT_MAX_STEPS;
  if (has(c, S_MAXSTEPS)) {
    if (c->slot[S_MAXSTEPS]->ival < 1 || c->slot[S_MAXSTEPS]->ival > HB_MAX_STEPS_LIMIT) {
      return fail_at(c, c->slot[S_MAXSTEPS], "must be >= 1 and <= %lld, got %lld",
                     HB_MAX_STEPS_LIMIT, c->slot[S_MAXSTEPS]->ival);
    }
    cfg->max_steps = (long)c->slot[S_MAXSTEPS]->ival;
  }
  snprintf(s->method, sizeof s->method, "%s", HB_DEFAULT_METHOD);
  if (has(c, S_METHOD)) {
    const char *m = c->slot[S_METHOD]->str;
    int ok = 0;
    char list[256] = "";
    for (int i = 0; METHODS[i] != NULL; i++) {
      size_t len = strlen(list);
      snprintf(list + len, sizeof list - len, "%s%s", i ? ", " : "", METHODS[i]);
      ok |= strcmp(METHODS[i], m) == 0;
    }
    if (!ok) {
      return fail_at(c, c->slot[S_METHOD], "unknown method \"%s\" (%s)", m, list);
    }
#ifndef HB_HAVE_CVODE
    if (is_cvode_method(m)) {
      return fail_at(c, c->slot[S_METHOD],
                     "method \"%s\" needs SUNDIALS CVODE, which this build lacks (install "
                     "libsundials-dev and rebuild, or use msbdf)",
                     m);
    }
#endif
    snprintf(s->method, sizeof s->method, "%s", m);
  }
  cfg->method = s->method;
  return 0;
}

/* Air defaults of [thermal] (docs/thermal.md): K(T) = A T + B of air as IMRv2 uses it
 * (A = 5.28e-5 W/(m K^2), B = 1.165e-2 W/(m K): K(300 K) = 0.0275 W/(m K), against 0.0263 in
 * the tables of Incropera & DeWitt), gamma = 1.4, T_inf = 298.15 K. */
#define HB_THERMAL_TINF 298.15
#define HB_THERMAL_KA 5.28e-5
#define HB_THERMAL_KB 1.165e-2
#define HB_THERMAL_GAMMA 1.4
#define HB_THERMAL_POINTS 16

/* Water defaults of the medium (docs/thermal.md): K_m = 0.55 W/(m K) (IMRv2; 0.598 at 20 C,
 * 0.607 at 25 C in the tables of Incropera & DeWitt), c_p,m = 4181 J/(kg K) (water at 20-25 C,
 * as IMRv2), so D_m = K_m/(rho c_p,m) with the scene's medium.density; M = 16 nodes; the map's
 * L = 0.05, which puts the nodes into the medium's thin thermal layer (IMRv2's L_t = 2 needs
 * many more: docs/thermal.md). */
#define HB_THERMAL_MEDIUM_K 0.55
#define HB_THERMAL_MEDIUM_CP 4181.0
#define HB_THERMAL_MEDIUM_POINTS 16
#define HB_THERMAL_MEDIUM_L 0.05

/* thermal.medium_*: conduction in the medium, or none (the cold-liquid wall) */
static int resolve_medium_conduction(ctx *c) {
  hb_config *cfg = &c->s->cfg;
  static const int mkeys[] = {T_MK, T_MD, T_MPOINTS, T_MLEN};
  int on = has(c, T_MCOND) && c->slot[T_MCOND]->ival != 0, rc;
  for (size_t i = 0; !on && i < sizeof mkeys / sizeof mkeys[0]; i++) {
    if (has(c, mkeys[i])) {
      return fail_at(c, c->slot[mkeys[i]],
                     "is a property of the medium's heat equation: set "
                     "thermal.medium_conduction = true, or remove this key");
    }
  }
  if (!on) {
    return 0;
  }
  if ((rc = check_range(c, T_MK, R_POS)) || (rc = check_range(c, T_MD, R_POS)) ||
      (rc = check_range(c, T_MLEN, R_POS))) {
    return rc;
  }
  cfg->medium_conduction = 1;
  cfg->medium_conductivity = HB_THERMAL_MEDIUM_K;
  cfg->medium_points = HB_THERMAL_MEDIUM_POINTS;
  cfg->medium_length = HB_THERMAL_MEDIUM_L;
  num(c, T_MK, &cfg->medium_conductivity);
  cfg->medium_diffusivity = cfg->medium_conductivity / (cfg->density * HB_THERMAL_MEDIUM_CP);
  num(c, T_MD, &cfg->medium_diffusivity);
  num(c, T_MLEN, &cfg->medium_length);
  if (has(c, T_MPOINTS)) {
    long long n = c->slot[T_MPOINTS]->ival;
    if (n < 4 || n > HB_THERMAL_MAX_POINTS) {
      return fail_at(c, c->slot[T_MPOINTS],
                     "must be in [4, %d] (wall, infinity and two more), got %lld",
                     HB_THERMAL_MAX_POINTS, n);
    }
    cfg->medium_points = (int)n;
  }
  return 0;
}

/* Water vapour in air (docs/thermal.md), as IMRv2: D = 24.2e-6 m^2/s, M_v = 18.01528e-3 and
 * M_g = 28.966e-3 kg/mol, K_v(T) = 3.30e-5 T + 1.742e-2 W/(m K).  The saturation law has no
 * default: a scene with mass transfer names its own. */
#define HB_THERMAL_VAP_D 24.2e-6
#define HB_THERMAL_VAP_M 18.01528e-3
#define HB_THERMAL_GAS_M 28.966e-3
#define HB_THERMAL_VAP_KA 3.30e-5
#define HB_THERMAL_VAP_KB 1.742e-2
#define HB_THERMAL_VAP_L 2264.76e3 /* J/kg, water at 100 C (IMRv2) */

/* thermal.mass_transfer and the vapour's properties */
static int resolve_mass_transfer(ctx *c) {
  hb_config *cfg = &c->s->cfg;
  static const int vkeys[] = {T_VD, T_PSA, T_PSB, T_MV, T_MG, T_KVA, T_KVB, T_LH};
  int on = has(c, T_MT) && c->slot[T_MT]->ival != 0, rc;
  for (size_t i = 0; !on && i < sizeof vkeys / sizeof vkeys[0]; i++) {
    if (has(c, vkeys[i])) {
      return fail_at(c, c->slot[vkeys[i]],
                     "is a property of the vapour: set thermal.mass_transfer = true, or "
                     "remove this key");
    }
  }
  if (!on) {
    return 0;
  }
  if (!has(c, T_PSA) || !has(c, T_PSB)) {
    return fail_at(c, c->slot[T_MT],
                   "needs the saturation law p_v,sat(T) = a exp(-b/T): give "
                   "thermal.saturation_a (Pa) and thermal.saturation_b (K), e.g. 1.17e11 "
                   "and 5200 for water");
  }
  if ((rc = check_range(c, T_VD, R_POS)) || (rc = check_range(c, T_PSA, R_POS)) ||
      (rc = check_range(c, T_PSB, R_NONNEG)) || (rc = check_range(c, T_MV, R_POS)) ||
      (rc = check_range(c, T_MG, R_POS)) || (rc = check_range(c, T_KVA, R_NONNEG)) ||
      (rc = check_range(c, T_KVB, R_NONNEG)) || (rc = check_range(c, T_LH, R_NONNEG))) {
    return rc;
  }
  cfg->mass_transfer = 1;
  cfg->latent_heat = HB_THERMAL_VAP_L;
  num(c, T_LH, &cfg->latent_heat);
  cfg->vapour_diffusivity = HB_THERMAL_VAP_D;
  cfg->vapour_molar_mass = HB_THERMAL_VAP_M;
  cfg->gas_molar_mass = HB_THERMAL_GAS_M;
  cfg->vapour_conductivity_a = HB_THERMAL_VAP_KA;
  cfg->vapour_conductivity_b = HB_THERMAL_VAP_KB;
  num(c, T_VD, &cfg->vapour_diffusivity);
  num(c, T_PSA, &cfg->saturation_a);
  num(c, T_PSB, &cfg->saturation_b);
  num(c, T_MV, &cfg->vapour_molar_mass);
  num(c, T_MG, &cfg->gas_molar_mass);
  num(c, T_KVA, &cfg->vapour_conductivity_a);
  num(c, T_KVB, &cfg->vapour_conductivity_b);
  if (!(cfg->vapour_conductivity_a * cfg->ambient_temperature + cfg->vapour_conductivity_b > 0.0)) {
    return fail_at(c, has(c, T_KVB) ? c->slot[T_KVB] : c->slot[T_KVA],
                   "the vapour's conductivity K_v(T_inf) = a T_inf + b must be > 0");
  }
  return 0;
}

/* CVODE steps the thermal field only (a polytropic scene's two unknowns have rk8pd). */
static int polytropic_method(ctx *c) {
  if (is_cvode_method(c->s->method) || is_ros_method(c->s->method)) {
    return fail_at(c, c->slot[S_METHOD],
                   "method \"%s\" is for thermal scenes (thermal.gas = \"heat_transfer\"); "
                   "use rk8pd or another method for a polytropic gas",
                   c->s->method);
  }
  return 0;
}

/* 5b. thermal: the gas model and its properties (after solve: the method; before bubble: the
 * fill).  No [thermal] leaves cfg->thermal = 0 and nothing else. */
static int resolve_thermal(ctx *c) {
  hb_scene *s = c->s;
  hb_config *cfg = &s->cfg;
  static const int keys[] = {T_TINF,     T_KA,  T_KB, T_GAMMA,   T_POINTS, T_GRID, T_MCOND,
                             T_CONSERVE, T_MK,  T_MD, T_MPOINTS, T_MLEN,   T_MT,   T_VD,
                             T_PSA,      T_PSB, T_MV, T_MG,      T_KVA,    T_KVB,  T_LH};
  int any = 0, rc;
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
    any |= has(c, keys[i]);
  }
  if (!has(c, T_GAS)) {
    if (any) {
      return fail_at(c, NULL,
                     "missing required key 'thermal.gas' (\"polytropic\" or \"heat_transfer\")");
    }
    return polytropic_method(c);
  }
  const char *g = c->slot[T_GAS]->str;
  if (strcmp(g, "polytropic") == 0) {
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
      if (has(c, keys[i])) {
        return fail_at(c, c->slot[keys[i]],
                       "thermal.gas = \"polytropic\" uses bubble.polytropic_exponent and no "
                       "thermal properties (remove this key, or set gas = \"heat_transfer\")");
      }
    }
    return polytropic_method(c);
  }
  if (strcmp(g, "heat_transfer") != 0) {
    return fail_at(c, c->slot[T_GAS], "unknown gas \"%s\" (polytropic, heat_transfer)", g);
  }
  if ((rc = check_range(c, T_TINF, R_POS)) || (rc = check_range(c, T_KA, R_NONNEG)) ||
      (rc = check_range(c, T_KB, R_NONNEG)) || (rc = check_range(c, T_GAMMA, R_POS))) {
    return rc;
  }
  cfg->thermal = 1;
  cfg->ambient_temperature = HB_THERMAL_TINF;
  cfg->conductivity_a = HB_THERMAL_KA;
  cfg->conductivity_b = HB_THERMAL_KB;
  cfg->gamma = HB_THERMAL_GAMMA;
  cfg->bubble_points = HB_THERMAL_POINTS;
  num(c, T_TINF, &cfg->ambient_temperature);
  num(c, T_KA, &cfg->conductivity_a);
  num(c, T_KB, &cfg->conductivity_b);
  num(c, T_GAMMA, &cfg->gamma);
  if (!(cfg->conductivity_a * cfg->ambient_temperature + cfg->conductivity_b > 0.0)) {
    return fail_at(c, has(c, T_KB) ? c->slot[T_KB] : c->slot[T_KA],
                   "the conductivity K(T_inf) = a T_inf + b must be > 0");
  }
  if (!(cfg->gamma > 1.0)) {
    return fail_at(c, c->slot[T_GAMMA], "must be > 1 (ratio of specific heats), got %g",
                   cfg->gamma);
  }
  if (has(c, T_POINTS)) {
    long long n = c->slot[T_POINTS]->ival;
    if (n < 3 || n > HB_THERMAL_MAX_POINTS) {
      return fail_at(c, c->slot[T_POINTS],
                     "must be in [3, %d] (wall, centre and one more), got %lld",
                     HB_THERMAL_MAX_POINTS, n);
    }
    cfg->bubble_points = (int)n;
  }
  if (has(c, T_GRID)) {
    const char *gr = c->slot[T_GRID]->str;
    if (strcmp(gr, "fd2") == 0) {
      cfg->thermal_fd2 = 1;
    } else if (strcmp(gr, "chebyshev") != 0) {
      return fail_at(c, c->slot[T_GRID], "unknown grid \"%s\" (chebyshev, fd2)", gr);
    }
  }
  /* IMRv2's grid is there to reproduce IMRv2, which does not hold the gas amount */
  cfg->thermal_conserve = !cfg->thermal_fd2;
  if (has(c, T_CONSERVE)) {
    cfg->thermal_conserve = c->slot[T_CONSERVE]->ival != 0;
    if (cfg->thermal_conserve && cfg->thermal_fd2) {
      /* its quadrature of 1/T over the unresolved wall layer is so poor (a drift of 250 % on
       * imrv2_bubtherm) that the correction swamps the field: 0.44 of R_max off */
      return fail_at(c, c->slot[T_CONSERVE],
                     "is not available on grid = \"fd2\" (IMRv2's grid, kept to reproduce "
                     "IMRv2, which does not hold the gas amount; its drift there is the grid's "
                     "error): use grid = \"chebyshev\" or conserve_gas = false");
    }
  }
  if ((rc = resolve_medium_conduction(c)) != 0 || (rc = resolve_mass_transfer(c)) != 0) {
    return rc;
  }
  if (has(c, B_PV) && c->slot[B_PV]->num != 0.0 && cfg->mass_transfer) {
    return fail_at(c, c->slot[B_PV],
                   "must be 0 with thermal.mass_transfer: the vapour is a field at saturation "
                   "at the wall (thermal.saturation_a, saturation_b); set 0 or leave it out");
  }
  if (has(c, B_PV) && c->slot[B_PV]->num != 0.0) {
    return fail_at(c, c->slot[B_PV],
                   "not implemented yet for thermal.gas = \"heat_transfer\": the gas is dry "
                   "(vapour needs thermal.mass_transfer); set 0 or leave it out");
  }
  if (!has(c, S_METHOD)) {
    /* the field is stiff: BDF, CVODE's where it is built, with its Newton iteration tight
     * (docs/thermal_performance.md: the least work at every error from 1e-3 to 1e-6, half of
     * plain cvode's; its error at a given tolerance is up to 2x cvode's) */
#ifdef HB_HAVE_CVODE
    snprintf(s->method, sizeof s->method, "%s", "cvode_tight");
#else
    snprintf(s->method, sizeof s->method, "%s", "msbdf");
#endif
  } else if (!is_gsl_method(s->method) && !is_cvode_method(s->method) &&
             !is_ros_method(s->method)) {
    return fail_at(c, c->slot[S_METHOD],
                   "method \"%s\" is not supported for thermal scenes yet (use cvode_tight, "
                   "cvode, rodas4, rodas5p or a GSL method: msbdf, rk4imp, rk2imp, bsimp, or an "
                   "explicit rk8pd ...)",
                   s->method);
  }
  return 0;
}

/* table forcing: read and validate the CSV now, so that nothing runs on a bad file */
static int resolve_table(ctx *c) {
  hb_scene *s = c->s;
  hb_config *cfg = &s->cfg;
  if (cfg->forcing == HB_FORCING_TABLE) {
    s->tab_interp = 0;
    if (has(c, F_INTERP)) {
      const char *in = c->slot[F_INTERP]->str;
      if (strcmp(in, "steffen") == 0) {
        s->tab_interp = 0;
      } else if (strcmp(in, "akima") == 0) {
        s->tab_interp = 1;
      } else if (strcmp(in, "cspline") == 0) {
        s->tab_interp = 2;
      } else {
        return fail_at(c, c->slot[F_INTERP],
                       "unknown interpolation \"%s\" (steffen, akima, cspline: all C1)", in);
      }
    }
    char *path = join_path(s->dir, c->slot[F_FILE]->str);
    if (path == NULL) {
      return HB_E_NOMEM;
    }
    s->tab_file = path; /* kept: the CLI refuses to write over an input */
    char msg[400];
    size_t n = 0;
    if (hb_table_read_csv(path, (size_t)interp_min_rows(s->tab_interp), &s->tab_t, &s->tab_p, &n,
                          msg, sizeof msg) != 0) {
      return fail_at(c, c->slot[F_FILE], "%s", msg);
    }
    if (s->tab_t[0] > 0.0 || s->tab_t[n - 1] < cfg->t_end) {
      /* exact digits: a table ending one ulp short must not read as covering the run */
      char a[32], b[32], e[32];
      return fail_at(c, c->slot[F_FILE], "the table covers [%s, %s] s but the run needs [0, %s] s",
                     shortest_g(a, s->tab_t[0]), shortest_g(b, s->tab_t[n - 1]),
                     shortest_g(e, cfg->t_end));
    }
    cfg->table_length = n;
    cfg->table_t = s->tab_t;
    cfg->table_p = s->tab_p;
  }
  return 0;
}

/* 6. bubble: radii, gas, vapour, initial velocity, model domain, time range */
static int resolve_bubble(ctx *c) {
  hb_config *cfg = &c->s->cfg;
  int rc;
  if ((rc = check_range(c, B_RADIUS, R_POS)) || (rc = check_range(c, B_RINIT, R_POS)) ||
      (rc = check_range(c, B_VINIT, R_FINITE)) || (rc = check_range(c, B_REQ, R_POS)) ||
      (rc = check_range(c, B_K, R_POS)) || (rc = check_range(c, B_PV, R_NONNEG)) ||
      (rc = check_range(c, B_PG, R_NONNEG))) {
    return rc;
  }
  num(c, B_RADIUS, &cfg->radius);
  cfg->initial_radius = cfg->radius;
  num(c, B_RINIT, &cfg->initial_radius);
  num(c, B_K, &cfg->polytropic_exponent);
  if (cfg->polytropic_exponent < 1.0) {
    return fail_at(c, c->slot[B_K], "must be >= 1 (1: isothermal, 1.4: adiabatic air), got %g",
                   cfg->polytropic_exponent);
  }
  num(c, B_PV, &cfg->vapour_pressure);
  double p0 = cfg->ambient_pressure, pv = cfg->vapour_pressure, S = cfg->surface_tension;
  if (cfg->mass_transfer) { /* the vapour at saturation at T_inf shares the equilibrium */
    pv = cfg->saturation_a * exp(-cfg->saturation_b / cfg->ambient_temperature);
  }
  /* a thermal scene fills its gas isothermally at T_inf: the amount the keys define is that of
   * k = 1 (docs/thermal.md) */
  double R0 = cfg->radius, k = cfg->thermal ? 1.0 : cfg->polytropic_exponent;
  if (has(c, B_REQ) && has(c, B_PG)) {
    return fail_at(c, c->slot[B_PG],
                   "give at most one of 'bubble.gas_pressure' and "
                   "'bubble.equilibrium_radius'");
  }
  if (has(c, B_PG)) {
    num(c, B_PG, &cfg->gas_pressure);
  } else if (has(c, B_REQ)) {
    /* R_eq^N: equilibrium radius without elasticity (§4.2):
     * p_G0 = (p0 - p_v + 2S/R_eq)(R_eq/R0)^(3k) */
    double Req = c->slot[B_REQ]->num;
    cfg->gas_pressure = (p0 - pv + 2.0 * S / Req) * pow(Req / R0, 3.0 * k);
    if (!(cfg->gas_pressure >= 0.0)) {
      return fail_at(c, c->slot[B_REQ], "gives a negative gas pressure %g Pa", cfg->gas_pressure);
    }
  } else {
    /* equilibrium at R0 under p0 (2.13)-(2.14): p_G0 = p0 - p_v + 2S/R0 */
    cfg->gas_pressure = p0 - pv + 2.0 * S / R0;
    if (!(cfg->gas_pressure >= 0.0)) {
      return fail_at(c, c->slot[B_PV],
                     "equilibrium at R0 needs p_G0 = p0 - p_v + 2S/R0 >= 0, got %g Pa; give "
                     "'bubble.gas_pressure'",
                     cfg->gas_pressure);
    }
  }
  if (has(c, B_VINIT) && c->slot[B_VINIT]->type == HB_TV_STRING) {
    /* §4.1, after Plesset & Prosperetti (1977): Rdot(0) = (p_v - p0)/(rho c) */
    cfg->initial_velocity = (pv - p0) / (cfg->density * cfg->sound_speed);
  } else {
    num(c, B_VINIT, &cfg->initial_velocity);
  }
  {
    double Lmin = 0.0, Lmax = INFINITY, L = cfg->initial_radius / R0;
    hb_scene *s = c->s;
    size_t np = (size_t)cfg->model->n_params * sizeof(double);
    if (s->dom_model == cfg->model && memcmp(s->dom_params, cfg->params, np) == 0) {
      Lmin = s->dom_lo;
      Lmax = s->dom_hi;
    } else {
      cfg->model->domain(cfg->params, &Lmin, &Lmax);
      s->dom_model = cfg->model;
      memcpy(s->dom_params, cfg->params, np);
      s->dom_lo = Lmin;
      s->dom_hi = Lmax;
    }
    if (!(L > Lmin && L < Lmax)) {
      return fail_at(c, has(c, B_RINIT) ? c->slot[B_RINIT] : c->slot[B_RADIUS],
                     "R(0)/R0 = %g is outside the domain (%g, %g) of model \"%s\" with these "
                     "parameters",
                     L, Lmin, Lmax, cfg->model->name);
    }
  }

  {
    /* R0/sqrt(p0/rho), the solver's time scale (hb_scene_time_scale) */
    double tscale = R0 / sqrt(p0 / cfg->density);
    if (!(cfg->t_end <= HB_MAX_TIME_SCALES * tscale)) {
      const hb_tv *tv = has(c, S_TEND) ? c->slot[S_TEND] : c->slot[S_CYCLES];
      return fail_at(c, tv,
                     "t_end = %g s is %.3g time scales R0/sqrt(p0/rho) = %.3g s; at most %.0e "
                     "can be solved",
                     cfg->t_end, cfg->t_end / tscale, tscale, HB_MAX_TIME_SCALES);
    }
  }
  return 0;
}

/* 7. output and profiles */
static int resolve_output(ctx *c) {
  hb_scene *s = c->s;
  hb_config *cfg = &s->cfg;
  int rc;
  if (has(c, O_TIMES) && has(c, O_INTERVAL)) {
    return fail_at(c, c->slot[O_INTERVAL],
                   "give at most one of 'output.times' and "
                   "'output.interval'");
  }
  if ((rc = check_times(c, O_TIMES, cfg->t_end)) || (rc = check_times(c, P_TIMES, cfg->t_end)) ||
      (rc = check_range(c, O_INTERVAL, R_POS)) || (rc = check_range(c, O_EMIT, R_POS)) ||
      (rc = check_range(c, P_RMAX, R_POS))) {
    return rc;
  }
  if (has(c, O_TIMES) && c->slot[O_TIMES]->n_arr == 0) {
    return fail_at(c, c->slot[O_TIMES],
                   "must not be empty (leave 'output.times' out for the solver's own steps)");
  }
  if (has(c, O_TIMES)) {
    size_t n = c->slot[O_TIMES]->n_arr;
    s->out_times = malloc((n + 1) * sizeof(double));
    if (s->out_times == NULL) {
      return HB_E_NOMEM;
    }
    memcpy(s->out_times, c->slot[O_TIMES]->arr, n * sizeof(double));
    cfg->n_output_times = n;
  } else if (has(c, O_INTERVAL)) {
    double dt = c->slot[O_INTERVAL]->num;
    double nn = floor(cfg->t_end / dt * (1.0 + 1e-12)) + 1.0;
    if (nn > HB_MAX_OUTPUT_TIMES) {
      return fail_at(c, c->slot[O_INTERVAL], "gives %.0f output times (at most %u)", nn,
                     HB_MAX_OUTPUT_TIMES);
    }
    size_t n = (size_t)nn;
    s->out_times = malloc(n * sizeof(double));
    if (s->out_times == NULL) {
      return HB_E_NOMEM;
    }
    for (size_t i = 0; i < n; i++) {
      s->out_times[i] = fmin((double)i * dt, cfg->t_end);
    }
    cfg->n_output_times = n;
  }
  cfg->output_times = s->out_times;
  num(c, O_EMIT, &cfg->emitted_pressure_distance);
  cfg->profile_r_max = 10.0;
  num(c, P_RMAX, &cfg->profile_r_max);
  if (cfg->profile_r_max <= 1.0) {
    return fail_at(c, c->slot[P_RMAX], "must be > 1 (units of R(t)), got %g", cfg->profile_r_max);
  }
  cfg->profile_points = 200;
  if (has(c, P_POINTS)) {
    long long np = c->slot[P_POINTS]->ival;
    if (np < 2 || np > 1000000) {
      return fail_at(c, c->slot[P_POINTS], "must be in [2, 1000000], got %lld", np);
    }
    cfg->profile_points = (int)np;
  }
  if (has(c, P_TIMES)) {
    size_t n = c->slot[P_TIMES]->n_arr;
    s->prof_times = malloc((n + 1) * sizeof(double));
    if (s->prof_times == NULL) {
      return HB_E_NOMEM;
    }
    memcpy(s->prof_times, c->slot[P_TIMES]->arr, n * sizeof(double));
    cfg->n_profile_times = n;
    cfg->profile_times = s->prof_times;
  }
  return 0;
}

/* Validate the parsed values and fill s->cfg, stage by stage; the first failure is reported
 * (fail_at) and ends the resolution. */
static int resolve(ctx *c) {
  int rc;
  if ((rc = resolve_keys(c)) || (rc = resolve_required(c)) || (rc = resolve_medium(c)) ||
      (rc = resolve_forcing(c)) || (rc = resolve_solve(c)) || (rc = resolve_thermal(c)) ||
      (rc = resolve_table(c)) || (rc = resolve_bubble(c)) || (rc = resolve_output(c))) {
    return rc;
  }
  return 0;
}

static void free_resolved(hb_scene *s) {
  free(s->out_times);
  free(s->prof_times);
  free(s->tab_t);
  free(s->tab_p);
  free(s->tab_file);
  s->out_times = s->prof_times = s->tab_t = s->tab_p = NULL;
  s->tab_file = NULL;
}

int hb_scene_resolve(hb_scene *s, char *err, size_t errlen) {
  ctx c;
  memset(&c, 0, sizeof c);
  c.s = s;
  c.err = err;
  c.errlen = errlen;
  free_resolved(s);
  int rc = resolve(&c);
  if (rc != 0) {
    free_resolved(s);
    if (rc == HB_E_NOMEM && err != NULL && errlen > 0) {
      snprintf(err, errlen, "%s: out of memory", s->name);
    }
  }
  return rc;
}

/* ------------------------------------------------------------- public */

static hb_scene *scene_new(const char *name) {
  hb_scene *s = calloc(1, sizeof *s);
  if (s == NULL) {
    return NULL;
  }
  s->name = malloc(strlen(name) + 1);
  s->dir = malloc(strlen(name) + 1);
  if (s->name == NULL || s->dir == NULL) {
    free(s->name);
    free(s->dir);
    free(s);
    return NULL;
  }
  strcpy(s->name, name);
  strcpy(s->dir, name);
  char *slash = strrchr(s->dir, '/');
  if (slash != NULL) {
    *slash = '\0';
  } else {
    s->dir[0] = '\0';
  }
  return s;
}

static int load_text(hb_scene *s, const char *text, size_t len, char *err, size_t errlen) {
  if (memchr(text, '\0', len) != NULL) {
    if (err != NULL && errlen > 0) {
      snprintf(err, errlen, "%s: not a text file (contains NUL bytes)", s->name);
    }
    return HB_E_SCENE;
  }
  hb_sha256_hex((const unsigned char *)text, len, s->sha256);
  if (hb_toml_flatten(text, len, s->name, &s->vals, &s->n_vals, err, errlen) != 0) {
    return HB_E_SCENE;
  }
  return hb_scene_resolve(s, err, errlen);
}

int hb_scene_load_string(const char *text, const char *name, hb_scene **out, char *err,
                         size_t errlen) {
  *out = NULL;
  if (text == NULL || name == NULL) {
    return HB_E_ARG;
  }
  hb_scene *s = scene_new(name);
  if (s == NULL) {
    return HB_E_NOMEM;
  }
  s->dir[0] = '\0';
  int rc = load_text(s, text, strlen(text), err, errlen);
  if (rc != 0) {
    hb_scene_free(s);
    return rc;
  }
  *out = s;
  return 0;
}

int hb_scene_load(const char *path, hb_scene **out, char *err, size_t errlen) {
  *out = NULL;
  if (path == NULL) {
    return HB_E_ARG;
  }
  char ferr[512];
  int refused = 0;
  FILE *fp = hb_file_open_capped(path, HB_SCENE_MAX_BYTES, "scene", &refused, ferr, sizeof ferr);
  if (fp == NULL) {
    if (err != NULL && errlen > 0) {
      snprintf(err, errlen, "%s", ferr);
    }
    return refused ? HB_E_SCENE : HB_E_IO;
  }
  char *buf = malloc(HB_SCENE_MAX_BYTES + 1);
  if (buf == NULL) {
    fclose(fp);
    return HB_E_NOMEM;
  }
  size_t len = fread(buf, 1, HB_SCENE_MAX_BYTES + 1, fp);
  int rerr = ferror(fp) ? errno : 0;
  fclose(fp);
  if (rerr) {
    free(buf);
    if (err != NULL && errlen > 0) {
      snprintf(err, errlen, "%s: read error: %s", path, strerror(rerr));
    }
    return HB_E_IO;
  }
  if (len > HB_SCENE_MAX_BYTES) {
    free(buf);
    if (err != NULL && errlen > 0) {
      snprintf(err, errlen, "%s: larger than %u bytes: not a scene file", path, HB_SCENE_MAX_BYTES);
    }
    return HB_E_SCENE;
  }
  if (len == 0) {
    free(buf);
    if (err != NULL && errlen > 0) {
      snprintf(err, errlen, "%s: empty file", path);
    }
    return HB_E_SCENE;
  }
  buf[len] = '\0';
  hb_scene *s = scene_new(path);
  if (s == NULL) {
    free(buf);
    return HB_E_NOMEM;
  }
  int rc = load_text(s, buf, len, err, errlen);
  free(buf);
  if (rc != 0) {
    hb_scene_free(s);
    return rc;
  }
  *out = s;
  return 0;
}

static char *dup_str(const char *t) {
  char *d = malloc(strlen(t) + 1);
  if (d != NULL) {
    strcpy(d, t);
  }
  return d;
}

/* a deep copy of one raw value (hb_tv_clear frees it); 0 or HB_E_NOMEM */
static int tv_copy(hb_tv *d, const hb_tv *v) {
  *d = *v;
  d->key = v->key != NULL ? dup_str(v->key) : NULL;
  d->str = v->str != NULL ? dup_str(v->str) : NULL;
  d->arr = NULL;
  if (v->arr != NULL) {
    d->arr = malloc((v->n_arr ? v->n_arr : 1) * sizeof *d->arr);
    if (d->arr != NULL) {
      memcpy(d->arr, v->arr, v->n_arr * sizeof *d->arr);
    }
  }
  if ((v->key != NULL && d->key == NULL) || (v->str != NULL && d->str == NULL) ||
      (v->arr != NULL && d->arr == NULL)) {
    hb_tv_clear(d);
    return HB_E_NOMEM;
  }
  return 0;
}

int hb_scene_clone(const hb_scene *src, hb_scene **out, char *err, size_t errlen) {
  *out = NULL;
  if (src == NULL) {
    return HB_E_ARG;
  }
  hb_scene *s = scene_new(src->name);
  if (s == NULL) {
    return HB_E_NOMEM;
  }
  strcpy(s->dir, src->dir); /* a prefix of the name, or empty */
  memcpy(s->sha256, src->sha256, sizeof s->sha256);
  int rc = 0;
  s->vals = calloc(src->n_vals ? src->n_vals : 1, sizeof *s->vals);
  s->overrides = calloc(src->n_overrides ? src->n_overrides : 1, sizeof *s->overrides);
  rc = s->vals == NULL || s->overrides == NULL ? HB_E_NOMEM : 0;
  for (size_t i = 0; rc == 0 && i < src->n_vals; i++) {
    rc = tv_copy(&s->vals[i], &src->vals[i]);
    s->n_vals += rc == 0;
  }
  for (size_t i = 0; rc == 0 && i < src->n_overrides; i++) {
    s->overrides[i] = dup_str(src->overrides[i]);
    rc = s->overrides[i] == NULL ? HB_E_NOMEM : 0;
    s->n_overrides += rc == 0;
  }
  if (rc == 0) {
    rc = hb_scene_resolve(s, err, errlen);
  } else if (err != NULL && errlen > 0) {
    snprintf(err, errlen, "%s: out of memory", s->name);
  }
  if (rc != 0) {
    hb_scene_free(s);
    return rc;
  }
  *out = s;
  return 0;
}

static void trim(char *p) {
  size_t n = strlen(p);
  while (n > 0 && isspace((unsigned char)p[n - 1])) {
    p[--n] = '\0';
  }
  size_t i = 0;
  while (isspace((unsigned char)p[i])) {
    i++;
  }
  memmove(p, p + i, n - i + 1);
}

int hb_scene_set(hb_scene *s, const char *assignment, char *err, size_t errlen) {
  if (s == NULL || assignment == NULL) {
    return HB_E_ARG;
  }
  /* one --set sets one value: a newline would start a new TOML line that the value parser
   * drops silently (a tab is plain whitespace) */
  for (const unsigned char *q = (const unsigned char *)assignment; *q; q++) {
    if ((*q < 0x20 && *q != '\t') || *q == 0x7F) {
      size_t at = (size_t)(q - (const unsigned char *)assignment);
      size_t kl = strcspn(assignment, "=");
      if (err != NULL && errlen > 0) {
        snprintf(err, errlen,
                 "--set %.*s: contains a control character (0x%02x at offset %zu: a newline?); "
                 "one --set sets one value",
                 (int)(kl < at ? kl : at), assignment, (unsigned)*q, at);
      }
      return HB_E_SCENE;
    }
  }
  const char *eq = strchr(assignment, '=');
  if (eq == NULL || eq == assignment) {
    if (err != NULL && errlen > 0) {
      snprintf(err, errlen, "--set %s: expected section.key=value", assignment);
    }
    return HB_E_ARG;
  }
  size_t kl = (size_t)(eq - assignment);
  char *key = malloc(kl + 1);
  char *val = malloc(strlen(eq + 1) + 1);
  char **ov = realloc(s->overrides, (s->n_overrides + 1) * sizeof *ov);
  if (key == NULL || val == NULL || ov == NULL) {
    free(key);
    free(val);
    if (ov != NULL) {
      s->overrides = ov;
    }
    return HB_E_NOMEM;
  }
  s->overrides = ov;
  memcpy(key, assignment, kl);
  key[kl] = '\0';
  strcpy(val, eq + 1);
  trim(key);
  trim(val);

  hb_tv nv;
  char perr[256];
  if (hb_toml_parse_value(val, &nv, perr, sizeof perr) != 0) {
    /* a bare word is a string: --set medium.model=gent */
    int word = val[0] != '\0';
    for (const char *q = val; *q; q++) {
      word &= isalnum((unsigned char)*q) || *q == '_' || *q == '-' || *q == '.' || *q == '/';
    }
    if (!word) {
      if (err != NULL && errlen > 0) {
        snprintf(err, errlen, "--set %s: %s", key, perr);
      }
      free(key);
      free(val);
      return HB_E_SCENE;
    }
    memset(&nv, 0, sizeof nv);
    nv.type = HB_TV_STRING;
    nv.str = malloc(strlen(val) + 1);
    if (nv.str == NULL) {
      free(key);
      free(val);
      return HB_E_NOMEM;
    }
    strcpy(nv.str, val);
  }
  nv.key = key;
  free(val);

  /* replace the existing value or append, keeping the old one to restore */
  size_t idx = s->n_vals;
  for (size_t i = 0; i < s->n_vals; i++) {
    if (strcmp(s->vals[i].key, key) == 0) {
      idx = i;
    }
  }
  hb_tv old;
  memset(&old, 0, sizeof old);
  if (idx == s->n_vals) {
    hb_tv *grown = realloc(s->vals, (s->n_vals + 1) * sizeof *grown);
    if (grown == NULL) {
      hb_tv_clear(&nv);
      return HB_E_NOMEM;
    }
    s->vals = grown;
    s->vals[s->n_vals++] = nv;
  } else {
    old = s->vals[idx];
    s->vals[idx] = nv;
  }
  int rc = hb_scene_resolve(s, err, errlen);
  if (rc != 0) {
    hb_tv_clear(&s->vals[idx]);
    if (idx == s->n_vals - 1 && old.key == NULL) {
      s->n_vals--;
    } else {
      s->vals[idx] = old;
    }
    (void)hb_scene_resolve(s, NULL, 0); /* it was valid before */
    return rc;
  }
  hb_tv_clear(&old);
  s->overrides[s->n_overrides] = malloc(strlen(assignment) + 1);
  if (s->overrides[s->n_overrides] != NULL) {
    strcpy(s->overrides[s->n_overrides], assignment);
    s->n_overrides++;
  }
  return 0;
}

/* ------------------------------------------------------------- model switch */

/* E(L) of the neo-Hookean solid, Gaudron et al. (2015) eq. (2.18): eta/2 (5 - 4/L - 1/L^4) */
static double nh_E(double eta, double L) {
  return 0.5 * eta * (5.0 - 4.0 / L - 1.0 / (L * L * L * L));
}

/* How far the model at p is from the neo-Hookean solid of its own linear shear modulus
 * eta(p) > 0: the largest |E - E_NH| / max(|E_NH|, eta |L - 1|) on stretches from 0.3 to 8;
 * INFINITY when eta(p) is not positive or a stretch is outside the model's domain */
static double nh_distance(const hb_model *m, const double *p) {
  double eta = m->shear_modulus(p);
  if (!(eta > 0.0) || !isfinite(eta)) {
    return INFINITY;
  }
  static const double Ls[] = {0.3, 0.6, 0.9, 1.1, 1.5, 2.5, 4.0, 8.0};
  double Lmin = 0.0, Lmax = INFINITY, d = 0.0;
  m->domain(p, &Lmin, &Lmax);
  for (size_t i = 0; i < sizeof Ls / sizeof Ls[0]; i++) {
    if (!(Ls[i] > Lmin && Ls[i] < Lmax)) {
      return INFINITY;
    }
    hb_elastic e;
    m->elastic(Ls[i], p, &e);
    double ref = nh_E(eta, Ls[i]);
    double r = fabs(e.E - ref) / fmax(fabs(ref), eta * fabs(Ls[i] - 1.0));
    if (!(r <= INFINITY)) {
      return INFINITY;
    }
    d = fmax(d, r);
  }
  return d;
}

/* The starting parameters of model m on a scene whose model is `old` with parameters `op`
 * (docs/scene-format.md, "Switching the model"): the registry's defaults; a parameter named as
 * one of old's keeps its value; of the others whose range contains 0, the largest set that
 * makes m the neo-Hookean solid when 0 (its nested point) is 0; and when no parameter in Pa
 * kept a value by name, the Pa parameters are scaled by one factor so that m's linear shear
 * modulus is old's (E is homogeneous of degree one in the moduli). */
static void switch_params(const hb_model *m, const hb_model *old, const double *op, double *p) {
  int kept[HB_MODEL_MAX_PARAMS] = {0}, pa_kept = 0;
  hb_model_default_params(m, p);
  for (int i = 0; i < m->n_params; i++) {
    int j = hb_model_param_index(old, m->params[i].name);
    if (j >= 0 && op[j] >= m->params[i].min_value && op[j] <= m->params[i].max_value) {
      p[i] = op[j];
      kept[i] = 1;
      pa_kept |= strcmp(m->params[i].unit, "Pa") == 0;
    }
  }
  int cand[HB_MODEL_MAX_PARAMS], nc = 0;
  for (int i = 0; i < m->n_params; i++) {
    if (!kept[i] && m->params[i].min_value <= 0.0 && m->params[i].max_value >= 0.0) {
      cand[nc++] = i;
    }
  }
  unsigned best = 0;
  int best_n = 0;
  for (unsigned mask = 1; mask < (1u << nc); mask++) {
    double q[HB_MODEL_MAX_PARAMS];
    memcpy(q, p, sizeof q);
    int n = 0;
    for (int b = 0; b < nc; b++) {
      if (mask & (1u << b)) {
        q[cand[b]] = 0.0;
        n++;
      }
    }
    if (n > best_n && nh_distance(m, q) <= 1e-9) {
      best = mask;
      best_n = n;
    }
  }
  for (int b = 0; b < nc; b++) {
    if (best & (1u << b)) {
      p[cand[b]] = 0.0;
    }
  }
  /* a parameter with no nested value: the point of a grid over its range (ends left out: the
   * fit cannot start on a bound) nearest to neo-Hookean, when it is clearly nearer than the
   * default (Fung's alpha -> 0, Gent's J_m -> infinity, Ogden's alpha = 2) */
  for (int i = 0; i < m->n_params; i++) {
    const hb_param_info *pi = &m->params[i];
    int zeroed = 0;
    for (int b = 0; b < nc; b++) {
      zeroed |= cand[b] == i && (best & (1u << b));
    }
    if (kept[i] || zeroed || !isfinite(pi->min_value) || !isfinite(pi->max_value) ||
        !(pi->max_value > pi->min_value)) {
      continue;
    }
    int lg = pi->min_value > 0.0;
    double a = lg ? log(pi->min_value) : pi->min_value, b = lg ? log(pi->max_value) : pi->max_value;
    double q[HB_MODEL_MAX_PARAMS];
    memcpy(q, p, sizeof q);
    double d_best = 0.5 * nh_distance(m, p), v_best = p[i];
    enum { NGRID = 60 };
    for (int g = 1; g < NGRID; g++) {
      double u = a + (b - a) * g / NGRID;
      q[i] = lg ? exp(u) : u;
      double d = nh_distance(m, q);
      if (d < d_best) {
        d_best = d;
        v_best = q[i];
      }
    }
    p[i] = v_best;
  }
  double eta_old = old->shear_modulus(op), eta = m->shear_modulus(p);
  if (!pa_kept && eta_old > 0.0 && eta > 0.0 && isfinite(eta_old) && isfinite(eta)) {
    double f = eta_old / eta;
    for (int i = 0; i < m->n_params; i++) {
      if (strcmp(m->params[i].unit, "Pa") == 0) {
        p[i] = fmin(fmax(p[i] * f, m->params[i].min_value), m->params[i].max_value);
      }
    }
  }
}

int hb_scene_set_model(hb_scene *s, const char *model, const double *params, char *err,
                       size_t errlen) {
  if (s == NULL || model == NULL) {
    return HB_E_ARG;
  }
  const hb_model *m = hb_model_find(model);
  if (m == NULL) {
    if (err != NULL && errlen > 0) {
      char names[512] = "";
      for (size_t i = 0; i < hb_model_count(); i++) {
        size_t len = strlen(names);
        snprintf(names + len, sizeof names - len, "%s%s", i ? ", " : "", hb_model_at(i)->name);
      }
      snprintf(err, errlen, "%s: medium.model: unknown model \"%s\" (registered: %s)", s->name,
               model, names);
    }
    return HB_E_SCENE;
  }
  double p[HB_MODEL_MAX_PARAMS];
  if (params != NULL) {
    memcpy(p, params, (size_t)m->n_params * sizeof *p);
  } else {
    switch_params(m, s->cfg.model, s->cfg.params, p);
  }
  /* the new values: the scene's without medium.model and medium.parameters.*, then those */
  size_t cap = s->n_vals + 1 + (size_t)m->n_params;
  hb_tv *nv = calloc(cap, sizeof *nv);
  char *ov = malloc(strlen(model) + 64);
  char **ovs = realloc(s->overrides, (s->n_overrides + 1) * sizeof *ovs);
  if (ovs != NULL) {
    s->overrides = ovs;
  }
  int rc = nv == NULL || ov == NULL || ovs == NULL ? HB_E_NOMEM : 0;
  size_t n = 0;
  for (size_t i = 0; rc == 0 && i < s->n_vals; i++) {
    const char *k = s->vals[i].key;
    if (strcmp(k, "medium.model") == 0 || strncmp(k, "medium.parameters.", 18) == 0) {
      continue;
    }
    rc = tv_copy(&nv[n], &s->vals[i]);
    n += rc == 0;
  }
  if (rc == 0) {
    nv[n].type = HB_TV_STRING;
    nv[n].key = dup_str("medium.model");
    nv[n].str = dup_str(model);
    rc = nv[n].key == NULL || nv[n].str == NULL ? HB_E_NOMEM : 0;
    n++;
  }
  for (int i = 0; rc == 0 && i < m->n_params; i++) {
    char key[160];
    snprintf(key, sizeof key, "medium.parameters.%s", m->params[i].name);
    nv[n].type = HB_TV_FLOAT;
    nv[n].num = p[i];
    nv[n].key = dup_str(key);
    rc = nv[n].key == NULL ? HB_E_NOMEM : 0;
    n++;
  }
  if (rc != 0) {
    hb_toml_free(nv, n);
    free(ov);
    if (err != NULL && errlen > 0) {
      snprintf(err, errlen, "%s: out of memory", s->name);
    }
    return HB_E_NOMEM;
  }
  hb_tv *old = s->vals;
  size_t old_n = s->n_vals;
  s->vals = nv;
  s->n_vals = n;
  rc = hb_scene_resolve(s, err, errlen);
  if (rc != 0) {
    s->vals = old;
    s->n_vals = old_n;
    hb_toml_free(nv, n);
    free(ov);
    (void)hb_scene_resolve(s, NULL, 0); /* it was valid before */
    return rc;
  }
  hb_toml_free(old, old_n);
  /* provenance: the switch as the override it stands for */
  snprintf(ov, strlen(model) + 64, "medium.model=%s (parameters replaced)", model);
  s->overrides[s->n_overrides++] = ov;
  return 0;
}

void hb_scene_free(hb_scene *s) {
  if (s == NULL) {
    return;
  }
  free_resolved(s);
  hb_toml_free(s->vals, s->n_vals);
  for (size_t i = 0; i < s->n_overrides; i++) {
    free(s->overrides[i]);
  }
  free(s->overrides);
  free(s->name);
  free(s->dir);
  free(s);
}

const hb_config *hb_scene_config(const hb_scene *s) {
  return &s->cfg;
}
const char *hb_scene_name(const hb_scene *s) {
  return s->name;
}
const char *hb_scene_table_file(const hb_scene *s) {
  return s->tab_file;
}
const char *hb_scene_sha256(const hb_scene *s) {
  return s->sha256;
}
size_t hb_scene_override_count(const hb_scene *s) {
  return s->n_overrides;
}
const char *hb_scene_override(const hb_scene *s, size_t i) {
  return i < s->n_overrides ? s->overrides[i] : NULL;
}

double hb_scene_velocity_scale(const hb_scene *s) {
  return sqrt(s->cfg.ambient_pressure / s->cfg.density);
}

double hb_scene_time_scale(const hb_scene *s) {
  return s->cfg.radius / hb_scene_velocity_scale(s);
}

const char *hb_status_name(hb_status st) {
  switch (st) {
  case HB_STATUS_OK:
    return "ok";
  case HB_STATUS_STEP_SIZE_UNDERFLOW:
    return "step_size_underflow";
  case HB_STATUS_MAX_STEPS:
    return "max_steps";
  case HB_STATUS_LEFT_MODEL_DOMAIN:
    return "left_model_domain";
  case HB_STATUS_NONFINITE:
    return "nonfinite";
  case HB_STATUS_STEPPER_FAILURE:
    return "stepper_failure";
  case HB_STATUS_NOT_RUN:
    return "not_run";
  case HB_STATUS_WALL_BOILING:
    return "wall_boiling";
  }
  return "unknown";
}
