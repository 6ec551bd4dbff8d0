/*
 * test_bad_input.c — every kind of bad input, one table.
 *
 * Each row edits a valid base scene (rayleigh_collapse_neo_hookean.toml with a spare
 * comment line per section, so that line numbers stay put), or writes a file of its
 * own (empty, binary, 100 MB, a CSV waveform, a model spec), runs
 * `hyperbubble run FILE` (or `verify`) and asserts the exit status and the complete
 * output, or for a few messages that quote other tools (toml++, sympy) a substring
 * naming file, line and key.  @F stands for the scene's path, @D for its directory.
 * Exit statuses (`hyperbubble run --help`): 2 invalid scene or arguments, 1 a run or
 * a check that failed, 0 ok.
 *
 * HB_BAD_INPUT_SHOW=1 prints what each row actually produced.
 */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

/* The base scene; each line's number is what the messages below quote. */
static const char *const BASE[] = {
    /*  1 */ "schema = 1",
    /*  2 */ "[medium]",
    /*  3 */ "model = \"neo_hookean\"",
    /*  4 */ "density = 1000.0",
    /*  5 */ "sound_speed = 1500.0",
    /*  6 */ "viscosity = 1.0e-3",
    /*  7 */ "surface_tension = 0.05",
    /*  8 */ "# spare [medium] line",
    /*  9 */ "[medium.parameters]",
    /* 10 */ "shear_modulus = 1.0e5",
    /* 11 */ "# spare [medium.parameters] line",
    /* 12 */ "[bubble]",
    /* 13 */ "radius = 10.0e-6",
    /* 14 */ "polytropic_exponent = 1.4",
    /* 15 */ "vapour_pressure = 2300.0",
    /* 16 */ "# spare [bubble] line",
    /* 17 */ "[forcing]",
    /* 18 */ "type = \"step\"",
    /* 19 */ "ambient_pressure = 1.0e5",
    /* 20 */ "amplitude = 1.0e7",
    /* 21 */ "# spare [forcing] line",
    /* 22 */ "[solve]",
    /* 23 */ "equation = \"keller_miksis\"",
    /* 24 */ "t_end = 3.0e-7",
    /* 25 */ "# spare [solve] line",
};
#define NBASE (sizeof BASE / sizeof BASE[0])

/* A table waveform instead of the step: lines 18 and 20. */
#define TABLE "18:type = \"table\"", "20:file = \"wave.csv\""

enum {
  SP_NONE,     /* the edited base scene */
  SP_EMPTY,    /* a 0-byte scene file */
  SP_NUL,      /* bytes with NULs (a binary file) */
  SP_HIGH,     /* bytes >= 0x80 without NULs (a binary file that is not UTF-8) */
  SP_HUGE,     /* a 100 MB scene file (text) */
  SP_HUGE_CSV, /* the base scene with a 100 MB one-line waveform */
  SP_NO_SCENE, /* a path that does not exist */
  SP_SPEC,     /* `hyperbubble verify` on the spec text in `csv` */
};

typedef struct bad_case {
  const char *name;
  const char *edit[4]; /* "LINE:text": line LINE of the base scene becomes text */
  const char *csv;     /* DIR/wave.csv (SP_SPEC: the spec file DIR/spec.toml) */
  int special;
  const char *args; /* after the scene path */
  int exit_code;
  const char *want; /* the whole output, or with `sub` a substring of it */
  int sub;
} bad_case;

#define W_OK_CSV "t,p\n0,1e5\n1e-7,2e5\n2e-7,1e5\n3e-7,1e5\n4e-7,1e5\n"

static const bad_case CASES[] = {
    /* keys */
    {"missing key",
     {"4:# no density"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F: missing required key 'medium.density'\n",
     0},
    {"missing key for the forcing type",
     {"20:# no amplitude"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F: missing required key 'forcing.amplitude' for forcing type \"step\"\n",
     0},
    {"unknown key",
     {"8:densty = 1000.0"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:8:1: key 'medium.densty': unknown key (see docs/scene-format.md)\n",
     0},
    {"unknown section",
     {"22:[solver]"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:23:1: key 'solver.equation': unknown key (see docs/scene-format.md)\n",
     0},
    {"unknown section with no keys (a typo of [solve])",
     {"25:[solver]"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:25:1: key 'solver': unknown table (expected [medium], [medium.parameters], "
     "[bubble], [forcing], [solve], [output], [profiles] or [thermal]; see "
     "docs/scene-format.md)\n",
     0},
    {"unknown table with no keys inside a section",
     {"16:[bubble.gas]"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:16:1: key 'bubble.gas': unknown table (expected [medium], "
     "[medium.parameters], [bubble], [forcing], [solve], [output], [profiles] or [thermal]; "
     "see docs/scene-format.md)\n",
     0},
    {"known sections with no keys are valid",
     {"21:[profiles]", "25:[output]"},
     NULL,
     SP_NONE,
     "",
     0,
     "\"status\": \"ok\"",
     1},
    {"wrong type: string for a number",
     {"4:density = \"1000\""},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:4:1: key 'medium.density': must be a number, got a string\n",
     0},
    {"wrong type: number for a string",
     {"3:model = 3"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:3:1: key 'medium.model': must be a string, got an integer\n",
     0},
    {"wrong type: float for an integer",
     {"25:max_steps = 1.5"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:25:1: key 'solve.max_steps': must be an integer, got a number\n",
     0},
    {"wrong type: boolean parameter",
     {"10:shear_modulus = true"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:10:1: key 'medium.parameters.shear_modulus': must be a number, got a "
     "boolean\n",
     0},
    {"TOML syntax error", {"4:density = = 1000.0"}, NULL, SP_NONE, "", 2, "@F:4:", 1},
    /* medium */
    {"density < 0",
     {"4:density = -1000.0"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:4:1: key 'medium.density': must be finite and > 0, got -1000\n",
     0},
    {"density = 0",
     {"4:density = 0.0"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:4:1: key 'medium.density': must be finite and > 0, got 0\n",
     0},
    {"density = nan",
     {"4:density = nan"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:4:1: key 'medium.density': must be a number, got nan\n",
     0},
    {"density = inf",
     {"4:density = inf"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:4:1: key 'medium.density': must be finite and > 0, got inf\n",
     0},
    {"sound speed = 0",
     {"5:sound_speed = 0.0"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:5:1: key 'medium.sound_speed': must be > 0 (or \"inf\"), got 0\n",
     0},
    {"sound speed < 0",
     {"5:sound_speed = -1500.0"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:5:1: key 'medium.sound_speed': must be > 0 (or \"inf\"), got -1500\n",
     0},
    {"sound speed, another word",
     {"5:sound_speed = \"infinite\""},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:5:1: key 'medium.sound_speed': must be a number or \"inf\"\n",
     0},
    {"viscosity < 0",
     {"6:viscosity = -1.0e-3"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:6:1: key 'medium.viscosity': must be finite and >= 0, got -0.001\n",
     0},
    {"surface tension < 0",
     {"7:surface_tension = -0.05"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:7:1: key 'medium.surface_tension': must be finite and >= 0, got -0.05\n",
     0},
    {"viscosity = 0 and surface tension = 0 are valid",
     {"6:viscosity = 0.0", "7:surface_tension = 0.0"},
     NULL,
     SP_NONE,
     "",
     0,
     "\"status\": \"ok\"",
     1},
    {"unknown model",
     {"3:model = \"neo_hooke\""},
     NULL,
     SP_NONE,
     "",
     2,
     "@F:3:1: key 'medium.model': unknown model \"neo_hooke\" (registered: ",
     1},
    {"parameter of another model",
     {"11:alpha = 2.0"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:11:1: key 'medium.parameters.alpha': model \"neo_hookean\" has no parameter "
     "\"alpha\" (parameters: shear_modulus)\n",
     0},
    {"model parameter out of range (< min)",
     {"10:shear_modulus = -1.0"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:10:1: key 'medium.parameters.shear_modulus': -1 Pa is outside the allowed "
     "range [0, 1e+10] of shear_modulus\n",
     0},
    {"model parameter out of range (> max)",
     {"3:model = \"ogden\"", "11:alpha = 31.0"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:11:1: key 'medium.parameters.alpha': 31 1 is outside the allowed range "
     "[0.1, 30] of alpha\n",
     0},
    {"Gent: initial stretch beyond J_m",
     {"3:model = \"gent\"", "11:locking_invariant = 1.0", "16:initial_radius = 20.0e-6"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:16:1: key 'bubble.initial_radius': R(0)/R0 = 2 is outside the domain "
     "(0.772637, 1.36185) of model \"gent\" with these parameters\n",
     0},
    {"Gent: a collapse that strains beyond J_m",
     {"3:model = \"gent\"", "11:locking_invariant = 1.0"},
     NULL,
     SP_NONE,
     "",
     1,
     "\"status\": \"left_model_domain\"",
     1},
    /* bubble */
    {"R0 = 0",
     {"13:radius = 0.0"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:13:1: key 'bubble.radius': must be finite and > 0, got 0\n",
     0},
    {"R0 < 0",
     {"13:radius = -10.0e-6"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:13:1: key 'bubble.radius': must be finite and > 0, got -1e-05\n",
     0},
    {"k < 1",
     {"14:polytropic_exponent = 0.9"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:14:1: key 'bubble.polytropic_exponent': must be >= 1 (1: isothermal, 1.4: "
     "adiabatic air), got 0.9\n",
     0},
    {"vapour pressure beyond equilibrium",
     {"15:vapour_pressure = 1.0e6"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:15:1: key 'bubble.vapour_pressure': equilibrium at R0 needs p_G0 = p0 - p_v "
     "+ 2S/R0 >= 0, got -890000 Pa; give 'bubble.gas_pressure'\n",
     0},
    /* forcing */
    {"unknown forcing type",
     {"18:type = \"sine\""},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:18:1: key 'forcing.type': unknown forcing type \"sine\" (constant, step, "
     "harmonic, gaussian, histotripsy, table)\n",
     0},
    {"key not used by the forcing type",
     {"21:frequency = 1.0e5"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:21:1: key 'forcing.frequency': not used by forcing type \"step\"\n",
     0},
    {"ambient pressure = 0",
     {"19:ambient_pressure = 0.0"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:19:1: key 'forcing.ambient_pressure': must be finite and > 0, got 0\n",
     0},
    /* solve */
    {"unknown equation",
     {"23:equation = \"gilmore\""},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:23:1: key 'solve.equation': unknown equation \"gilmore\" (keller_miksis, "
     "rayleigh_plesset)\n",
     0},
    {"rtol out of range",
     {"25:rtol = 0.5"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:25:1: key 'solve.rtol': must be in [1e-15, 0.1], got 0.5\n",
     0},
    {"both t_end and cycles",
     {"25:cycles = 3"},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:25:1: key 'solve.cycles': give exactly one of 'solve.t_end' and "
     "'solve.cycles'\n",
     0},
    /* waveform CSV */
    {"CSV: times out of order",
     {TABLE},
     "t,p\n0,1e5\n2e-7,2e5\n1e-7,1e5\n3e-7,1e5\n4e-7,1e5\n",
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:20:1: key 'forcing.file': @D/wave.csv:4: times must increase strictly "
     "(1e-07 after 2e-07)\n",
     0},
    {"CSV: repeated time",
     {TABLE},
     "t,p\n0,1e5\n1e-7,2e5\n1e-7,1e5\n3e-7,1e5\n4e-7,1e5\n",
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:20:1: key 'forcing.file': @D/wave.csv:4: times must increase strictly "
     "(1e-07 after 1e-07)\n",
     0},
    {"CSV: NaN",
     {TABLE},
     "t,p\n0,1e5\n1e-7,nan\n2e-7,1e5\n3e-7,1e5\n4e-7,1e5\n",
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:20:1: key 'forcing.file': @D/wave.csv:3: non-finite value\n",
     0},
    {"CSV: Inf",
     {TABLE},
     "t,p\n0,1e5\n1e-7,2e5\n2e-7,-inf\n3e-7,1e5\n4e-7,1e5\n",
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:20:1: key 'forcing.file': @D/wave.csv:4: non-finite value\n",
     0},
    {"CSV: too few rows",
     {TABLE},
     "t,p\n0,1e5\n4e-7,1e5\n",
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:20:1: key 'forcing.file': @D/wave.csv: 2 rows, the interpolant needs at "
     "least 3\n",
     0},
    {"CSV: too few rows for akima",
     {TABLE, "21:interpolation = \"akima\""},
     "t,p\n0,1e5\n1e-7,2e5\n2e-7,1e5\n4e-7,1e5\n",
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:20:1: key 'forcing.file': @D/wave.csv: 4 rows, the interpolant needs at "
     "least 5\n",
     0},
    {"CSV: empty",
     {TABLE},
     "",
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:20:1: key 'forcing.file': @D/wave.csv: 0 rows, the interpolant needs at "
     "least 3\n",
     0},
    {"CSV: one column",
     {TABLE},
     "t,p\n0\n1e-7\n",
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:20:1: key 'forcing.file': @D/wave.csv:2: expected a comma after the time\n",
     0},
    {"CSV: third column",
     {TABLE},
     "t,p\n0,1e5,3\n",
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:20:1: key 'forcing.file': @D/wave.csv:2: unexpected text after the second "
     "column\n",
     0},
    {"CSV: text in a row",
     {TABLE},
     "t,p\n0,1e5\nabc,def\n",
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:20:1: key 'forcing.file': @D/wave.csv:3: expected two numbers t,p\n",
     0},
    {"CSV: binary",
     {TABLE},
     "\x7f"
     "ELF\x01\x01\x01\x80\xff\xfe",
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:20:1: key 'forcing.file': @D/wave.csv:",
     1},
    {"CSV: does not cover t_end",
     {TABLE},
     "t,p\n0,1e5\n1e-7,2e5\n2e-7,1e5\n",
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:20:1: key 'forcing.file': the table covers [0, 2e-07] s but the run needs "
     "[0, 3e-07] s\n",
     0},
    {"CSV: missing file",
     {"18:type = \"table\"", "20:file = \"no_such.csv\""},
     NULL,
     SP_NONE,
     "",
     2,
     "hyperbubble: @F:20:1: key 'forcing.file': cannot open waveform @D/no_such.csv: No such file "
     "or directory\n",
     0},
    {"CSV: a valid one runs", {TABLE}, W_OK_CSV, SP_NONE, "", 0, "\"status\": \"ok\"", 1},
    {"CSV: 100 MB on one line",
     {TABLE},
     NULL,
     SP_HUGE_CSV,
     "",
     2,
     "hyperbubble: @F:20:1: key 'forcing.file': @D/wave.csv:1: line too long\n",
     0},
    /* whole files */
    {"empty file", {NULL}, NULL, SP_EMPTY, "", 2, "hyperbubble: @F: empty file\n", 0},
    {"binary file (NUL bytes)",
     {NULL},
     NULL,
     SP_NUL,
     "",
     2,
     "hyperbubble: @F: not a text file (contains NUL bytes)\n",
     0},
    {"binary file (not UTF-8)", {NULL}, NULL, SP_HIGH, "", 2, "hyperbubble: @F:1:", 1},
    {"100 MB file",
     {NULL},
     NULL,
     SP_HUGE,
     "",
     2,
     "hyperbubble: @F: larger than 1048576 bytes: not a scene file\n",
     0},
    {"no such file",
     {NULL},
     NULL,
     SP_NO_SCENE,
     "",
     2,
     "hyperbubble: @F: cannot open: No such file or directory\n",
     0},
    /* overrides obey the same rules */
    {"--set: negative density",
     {NULL},
     NULL,
     SP_NONE,
     "--set medium.density=-1",
     2,
     "hyperbubble: @F: --set medium.density: must be finite and > 0, got -1\n",
     0},
    {"--set: unknown key",
     {NULL},
     NULL,
     SP_NONE,
     "--set medium.densty=1",
     2,
     "hyperbubble: @F: --set medium.densty: unknown key (see docs/scene-format.md)\n",
     0},
    /* model specs: hyperbubble verify */
    {"spec: W not stress-free at the reference state",
     {NULL},
     "name = \"bad_ref\"\ndescription = \"D(1) = 2 eta\"\nreference = \"test\"\n"
     "linear_shear_modulus = \"eta\"\nstress_difference = \"2*eta*(2 - lam**-3)\"\n"
     "[[parameters]]\nname = \"shear_modulus\"\nsymbol = \"eta\"\nunit = \"Pa\"\n"
     "default = 1.0e5\nrange = [0.0, 1.0e10]\ndescription = \"eta\"\n",
     SP_SPEC,
     "",
     1,
     "FAIL  stress-free reference: (T_tt - T_rr)(1) = 0: 2*eta\n",
     1},
    {"spec: syntax error in W",
     {NULL},
     "name = \"syn\"\ndescription = \"unbalanced\"\nreference = \"test\"\n"
     "linear_shear_modulus = \"eta\"\nstrain_energy = \"eta/2 * (I1 - 3\"\n"
     "[[parameters]]\nname = \"shear_modulus\"\nsymbol = \"eta\"\nunit = \"Pa\"\n"
     "default = 1.0e5\nrange = [0.0, 1.0e10]\ndescription = \"eta\"\n",
     SP_SPEC,
     "",
     2,
     "@F: key 'strain_energy': could not parse expression 'eta/2 * (I1 - 3'",
     1},
};
#define NCASES (sizeof CASES / sizeof CASES[0])

/* ------------------------------------------------------------- helpers */

static char g_dir[] = "/tmp/hb_bad_input_XXXXXX";

static void write_bytes(const char *path, const char *data, size_t n) {
  FILE *fp = fopen(path, "wb");
  assert_non_null(fp);
  assert_int_equal(fwrite(data, 1, n, fp), n);
  assert_int_equal(fclose(fp), 0);
}

/* 100 MB: text lines for a scene (a comment repeated), one line for a CSV. */
static void write_huge(const char *path, int one_line) {
  FILE *fp = fopen(path, "wb");
  assert_non_null(fp);
  static char block[1 << 16];
  for (size_t i = 0; i < sizeof block; i++) {
    block[i] = one_line ? '1' : (i % 64 == 63 ? '\n' : (i % 64 == 0 ? '#' : 'x'));
  }
  for (int i = 0; i < 1600; i++) { /* 1600 x 64 KiB = 100 MiB */
    assert_int_equal(fwrite(block, 1, sizeof block, fp), sizeof block);
  }
  assert_int_equal(fclose(fp), 0);
}

static void write_scene(const char *path, const bad_case *c) {
  FILE *fp = fopen(path, "w");
  assert_non_null(fp);
  for (size_t i = 0; i < NBASE; i++) {
    const char *line = BASE[i];
    for (int e = 0; e < 4 && c->edit[e] != NULL; e++) {
      if ((size_t)atoi(c->edit[e]) == i + 1) {
        line = strchr(c->edit[e], ':') + 1;
      }
    }
    fprintf(fp, "%s\n", line);
  }
  assert_int_equal(fclose(fp), 0);
}

/* `want` with @F and @D replaced. */
static void expand(const char *want, const char *scene, char *out, size_t n) {
  size_t k = 0;
  for (const char *p = want; *p && k + 1 < n; p++) {
    const char *rep = NULL;
    if (p[0] == '@' && p[1] == 'F') {
      rep = scene;
    } else if (p[0] == '@' && p[1] == 'D') {
      rep = g_dir;
    }
    if (rep != NULL) {
      k += (size_t)snprintf(out + k, n - k, "%s", rep);
      if (k >= n) {
        k = n - 1;
      }
      p++;
    } else {
      out[k++] = *p;
    }
  }
  out[k] = '\0';
}

static int run_cli(const char *cmdargs, char **out) {
  char cmd[8192];
  snprintf(cmd, sizeof cmd, "%s %s 2>&1", HB_CLI, cmdargs);
  FILE *p = popen(cmd, "r");
  assert_non_null(p);
  size_t cap = 1 << 16, n = 0, r;
  char *b = malloc(cap);
  assert_non_null(b);
  while ((r = fread(b + n, 1, cap - n - 1, p)) > 0) {
    n += r;
    if (n + 1 >= cap) {
      cap *= 2;
      char *nb = realloc(b, cap);
      if (nb == NULL) {
        free(b);
        fail_msg("out of memory");
      }
      b = nb;
    }
  }
  b[n] = '\0';
  int st = pclose(p);
  *out = b;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* ------------------------------------------------------------- the test */

static void test_table(void **state) {
  (void)state;
  int show = getenv("HB_BAD_INPUT_SHOW") != NULL, failures = 0;
  char scene[512], csv[512], cmd[2048], want[4096];
  snprintf(csv, sizeof csv, "%s/wave.csv", g_dir);
  for (size_t i = 0; i < NCASES; i++) {
    const bad_case *c = &CASES[i];
    const char *verb = "run";
    snprintf(scene, sizeof scene, "%s/scene.toml", g_dir);
    remove(csv);
    switch (c->special) {
    case SP_EMPTY:
      write_bytes(scene, "", 0);
      break;
    case SP_NUL:
      write_bytes(scene,
                  "\x7f"
                  "ELF\x02\x01\x01\x00\x00\x00\x00\x00\x00\x00\x00\x00\x03\x00",
                  18);
      break;
    case SP_HIGH:
      write_bytes(scene, "\xff\xfe\x80\x81\xc3\x28\xa0\xa1\n", 9);
      break;
    case SP_HUGE:
      write_huge(scene, 0);
      break;
    case SP_HUGE_CSV:
      write_scene(scene, c);
      write_huge(csv, 1);
      break;
    case SP_NO_SCENE:
      snprintf(scene, sizeof scene, "%s/no_such_scene.toml", g_dir);
      break;
    case SP_SPEC:
      snprintf(scene, sizeof scene, "%s/spec.toml", g_dir);
      write_bytes(scene, c->csv, strlen(c->csv));
      verb = "verify";
      break;
    default:
      write_scene(scene, c);
      break;
    }
    if (c->csv != NULL && c->special != SP_SPEC) {
      write_bytes(csv, c->csv, strlen(c->csv));
    }
    snprintf(cmd, sizeof cmd, "%s %s %s", verb, scene, c->args);
    char *out = NULL;
    int rc = run_cli(cmd, &out);
    expand(c->want, scene, want, sizeof want);
    int ok = rc == c->exit_code && (c->sub ? strstr(out, want) != NULL : strcmp(out, want) == 0);
    if (show || !ok) {
      print_message("%s [%zu] %s: exit %d (want %d)\n%s", ok ? "ok  " : "FAIL", i, c->name, rc,
                    c->exit_code, out);
      if (!ok) {
        print_message("---- want %s:\n%s\n----\n", c->sub ? "a substring" : "exactly", want);
      }
    }
    failures += !ok;
    free(out);
    if (c->special == SP_HUGE || c->special == SP_HUGE_CSV) {
      remove(c->special == SP_HUGE ? scene : csv);
    }
  }
  remove(scene);
  remove(csv);
  snprintf(scene, sizeof scene, "%s/scene.toml", g_dir);
  remove(scene);
  print_message("%zu bad inputs, %d failed\n", NCASES, failures);
  assert_int_equal(failures, 0);
}

static int setup(void **state) {
  (void)state;
  return mkdtemp(g_dir) != NULL ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  char p[600];
  const char *const names[] = {"scene.toml", "wave.csv", "spec.toml"};
  for (size_t i = 0; i < 3; i++) {
    snprintf(p, sizeof p, "%s/%s", g_dir, names[i]);
    remove(p);
  }
  return rmdir(g_dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_table)};
  return cmocka_run_group_tests(tests, setup, teardown);
}
