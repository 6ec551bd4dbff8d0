/*
 * test_scene.c — scene validation (docs/scene-format.md): every error names file,
 * line, column and key; p_G0 rules of Gaudron et al. (2015) §4.2.
 */
#define _POSIX_C_SOURCE 200809L
#include <fcntl.h>
#include <setjmp.h>
#include <unistd.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <gsl/gsl_errno.h>

#include "test_runtime_util.h"

static const char *BASE = "schema = 1\n"                   /* 1 */
                          "[medium]\n"                     /* 2 */
                          "model = \"neo_hookean\"\n"      /* 3 */
                          "density = 1000.0\n"             /* 4 */
                          "sound_speed = 1500.0\n"         /* 5 */
                          "viscosity = 1.0e-3\n"           /* 6 */
                          "surface_tension = 0.05\n"       /* 7 */
                          "[medium.parameters]\n"          /* 8 */
                          "shear_modulus = 1.0e5\n"        /* 9 */
                          "[bubble]\n"                     /* 10 */
                          "radius = 10.0e-6\n"             /* 11 */
                          "polytropic_exponent = 1.0\n"    /* 12 */
                          "vapour_pressure = 2300.0\n"     /* 13 */
                          "[forcing]\n"                    /* 14 */
                          "type = \"constant\"\n"          /* 15 */
                          "ambient_pressure = 1.0e5\n"     /* 16 */
                          "[solve]\n"                      /* 17 */
                          "equation = \"keller_miksis\"\n" /* 18 */
                          "t_end = 1e-6\n";                /* 19 */

/* BASE with line `line` (1-based) replaced by `repl` (NULL: deleted). */
static char *edit(int line, const char *repl) {
  static char out[4096];
  out[0] = '\0';
  const char *p = BASE;
  for (int l = 1; *p; l++) {
    const char *e = strchr(p, '\n');
    size_t n = (size_t)(e - p) + 1;
    if (l == line) {
      if (repl != NULL) {
        strcat(out, repl);
        strcat(out, "\n");
      }
    } else {
      strncat(out, p, n);
    }
    p += n;
  }
  return out;
}

static int load(const char *text, char *err, size_t n) {
  hb_scene *s = NULL;
  int rc = hb_scene_load_string(text, "scene.toml", &s, err, n);
  hb_scene_free(s);
  return rc;
}

static void expect_error(const char *text, const char *fragment1, const char *fragment2) {
  char err[1024] = "";
  assert_int_equal(load(text, err, sizeof err), HB_E_SCENE);
  if (strstr(err, fragment1) == NULL || (fragment2 != NULL && strstr(err, fragment2) == NULL)) {
    print_error("message: %s\nexpected: '%s' and '%s'\n", err, fragment1,
                fragment2 ? fragment2 : "");
    fail();
  }
}

static void test_base_is_valid(void **state) {
  (void)state;
  char err[512];
  hb_scene *s = NULL;
  assert_int_equal(hb_scene_load_string(BASE, "scene.toml", &s, err, sizeof err), 0);
  const hb_config *c = hb_scene_config(s);
  assert_true(c->density == 1000.0 && c->sound_speed == 1500.0 && c->params[0] == 1e5);
  /* default p_G0: equilibrium at R0 under p0 */
  assert_true(tu_rel(c->gas_pressure, 1e5 - 2300.0 + 2 * 0.05 / 10e-6) < 1e-15);
  assert_true(c->initial_radius == c->radius && c->initial_velocity == 0.0);
  assert_string_equal(c->method, "rk8pd");
  assert_true(c->rtol == 1e-10 && c->atol == 1e-12);
  hb_scene_free(s);
}

static void test_errors_name_file_line_key(void **state) {
  (void)state;
  expect_error(edit(4, "densty = 1000.0"), "scene.toml:4:1: key 'medium.densty'", "unknown key");
  expect_error(edit(4, "density = \"heavy\""),
               "scene.toml:4:", "'medium.density': must be a number");
  expect_error(edit(4, "density = -1.0"), "scene.toml:4:", "> 0");
  expect_error(edit(4, "density = 0"), "scene.toml:4:", "> 0");
  expect_error(edit(5, "sound_speed = 0.0"), "scene.toml:5:", "medium.sound_speed");
  expect_error(edit(5, "sound_speed = \"fast\""), "scene.toml:5:", "\"inf\"");
  expect_error(edit(6, "viscosity = -1e-3"), "scene.toml:6:", ">= 0");
  expect_error(edit(7, "surface_tension = -0.05"), "scene.toml:7:", ">= 0");
  expect_error(edit(11, "radius = 0.0"), "scene.toml:11:", "bubble.radius");
  expect_error(edit(12, "polytropic_exponent = 0.9"), "scene.toml:12:", ">= 1");
  expect_error(edit(3, "model = \"jelly\""), "scene.toml:3:", "unknown model \"jelly\"");
  expect_error(edit(9, "shear_modulus = -5.0"), "scene.toml:9:", "allowed range");
  expect_error(edit(9, "bulk_modulus = 5.0"), "scene.toml:9:", "has no parameter");
  expect_error(edit(15, "type = \"sawtooth\""), "scene.toml:15:", "unknown forcing type");
  expect_error(edit(16, "ambient_pressure = 1.0e5\nfrequency = 1e5"),
               "scene.toml:17:", "not used by forcing type \"constant\"");
  expect_error(edit(15, "type = \"step\""), "scene.toml",
               "missing required key 'forcing.amplitude'");
  expect_error(edit(1, NULL), "scene.toml", "missing required key 'schema'");
  expect_error(edit(1, "schema = 2"), "scene.toml:1:", "unsupported scene schema");
  expect_error(edit(18, "equation = \"gilmore\""), "scene.toml:18:", "unknown equation");
  expect_error(edit(19, "t_end = 1e-6\ncycles = 3"), "scene.toml", "exactly one of");
  expect_error(edit(19, "t_end = 1e-6\nmethod = \"euler\""), "scene.toml:20:", "unknown method");
  expect_error(edit(19, "t_end = 1e-6\nrtol = 0.5"), "scene.toml:20:", "[1e-15, 0.1]");
  expect_error(edit(19, "t_end = 1e-6\nmax_steps = 0"), "scene.toml:20:", ">= 1");
  expect_error(edit(13, "vapour_pressure = 2300.0\ngas_pressure = 1e5\nequilibrium_radius = 5e-6"),
               "scene.toml:14:", "at most one of");
  expect_error(edit(19, "t_end = 1e-6\n[output]\ntimes = [0.0, 2e-6]"),
               "scene.toml:21:", "outside [0, t_end");
  expect_error(edit(19, "t_end = 1e-6\n[output]\ntimes = [5e-7, 1e-7]"),
               "scene.toml:21:", "increasing");
  expect_error(edit(4, "density = 1000.0 oops"), "scene.toml:4:", "TOML syntax error");
  expect_error("", "scene.toml", "missing required key");
}

/* §4.2: p_G0 from R_eq^N; the paper's initial pressure difference
 * dp = p_B(0) - p0 = p_v + p_G0 - p0 is -0.83 bar for R0/R_eq^N = 2 and
 * +7.24 bar for 0.5 (k = 1). */
static void test_equilibrium_radius_rule(void **state) {
  (void)state;
  char err[512];
  const double ratios[2] = {2.0, 0.5}, paper[2] = {-0.83e5, 7.24e5};
  for (int i = 0; i < 2; i++) {
    char line[128];
    snprintf(line, sizeof line, "vapour_pressure = 2300.0\nequilibrium_radius = %.17g",
             10e-6 / ratios[i]);
    hb_scene *s = NULL;
    assert_int_equal(hb_scene_load_string(edit(13, line), "s", &s, err, sizeof err), 0);
    const hb_config *c = hb_scene_config(s);
    double Req = 10e-6 / ratios[i];
    double pG = (1e5 - 2300.0 + 2 * 0.05 / Req) * pow(Req / 10e-6, 3.0);
    assert_true(tu_rel(c->gas_pressure, pG) < 1e-14);
    double dp = c->vapour_pressure + c->gas_pressure - c->ambient_pressure;
    print_message("R0/R_eq^N = %g: p_G0 = %.6g Pa, dp = %+.4f bar (paper %+.2f)\n", ratios[i],
                  c->gas_pressure, dp / 1e5, paper[i] / 1e5);
    assert_true(fabs(dp - paper[i]) < 0.005e5);
    hb_scene_free(s);
  }
}

static void test_initial_velocity_paper(void **state) {
  (void)state;
  char err[512];
  hb_scene *s = NULL;
  assert_int_equal(
      hb_scene_load_string(edit(13, "vapour_pressure = 2300.0\ninitial_velocity = \"paper\""), "s",
                           &s, err, sizeof err),
      0);
  /* §4.1: Rdot(0) = (p_v - p0)/(rho c) */
  assert_true(tu_rel(hb_scene_config(s)->initial_velocity, (2300.0 - 1e5) / (1000.0 * 1500.0)) <
              1e-15);
  hb_scene_free(s);
}

static void test_set_overrides(void **state) {
  (void)state;
  char err[512];
  hb_scene *s = NULL;
  assert_int_equal(hb_scene_load_string(BASE, "scene.toml", &s, err, sizeof err), 0);
  assert_int_equal(hb_scene_set(s, "medium.parameters.shear_modulus=2.5e4", err, sizeof err), 0);
  assert_true(hb_scene_config(s)->params[0] == 2.5e4);
  assert_int_equal(hb_scene_set(s, "solve.equation=rayleigh_plesset", err, sizeof err), 0);
  assert_int_equal(hb_scene_config(s)->equation, HB_EQ_RAYLEIGH_PLESSET);
  assert_int_equal(hb_scene_set(s, "medium.sound_speed=\"inf\"", err, sizeof err), 0);
  assert_true(isinf(hb_scene_config(s)->sound_speed));
  assert_int_equal(hb_scene_set(s, "bubble.gas_pressure = 5e4", err, sizeof err), 0);
  assert_true(hb_scene_config(s)->gas_pressure == 5e4);
  /* a bad override is an error naming --set and the key, and changes nothing */
  assert_int_equal(hb_scene_set(s, "medium.density=-3", err, sizeof err), HB_E_SCENE);
  assert_non_null(strstr(err, "--set medium.density"));
  assert_true(hb_scene_config(s)->density == 1000.0);
  assert_int_equal(hb_scene_set(s, "medium.colour=3", err, sizeof err), HB_E_SCENE);
  assert_non_null(strstr(err, "unknown key"));
  assert_int_equal(hb_scene_set(s, "nonsense", err, sizeof err), HB_E_ARG);
  assert_int_equal(hb_scene_override_count(s), 4);
  hb_scene_free(s);
}

/* hb_scene_clone: the copy has the original's values, overrides, name and hash, and the two
 * are independent (a sweep clones one base scene per point, from several threads). */
static void test_clone(void **state) {
  (void)state;
  char err[512];
  hb_scene *s = NULL, *c = NULL, *c2 = NULL;
  assert_int_equal(hb_scene_load_string(BASE, "dir/scene.toml", &s, err, sizeof err), 0);
  assert_int_equal(hb_scene_set(s, "medium.parameters.shear_modulus=2.5e4", err, sizeof err), 0);
  assert_int_equal(hb_scene_set(s, "output.times=[1e-7, 2e-7]", err, sizeof err), 0);
  assert_int_equal(hb_scene_set(s, "medium.model=neo_hookean", err, sizeof err), 0);
  assert_int_equal(hb_scene_clone(s, &c, err, sizeof err), 0);
  const hb_config *a = hb_scene_config(s), *b = hb_scene_config(c);
  assert_true(b->params[0] == 2.5e4 && b->density == a->density && b->t_end == a->t_end);
  assert_int_equal(b->n_output_times, 2);
  assert_true(b->output_times[1] == 2e-7 && b->output_times != a->output_times);
  assert_string_equal(b->model->name, "neo_hookean");
  assert_string_equal(hb_scene_name(c), "dir/scene.toml");
  assert_string_equal(hb_scene_sha256(c), hb_scene_sha256(s));
  assert_int_equal(hb_scene_override_count(c), hb_scene_override_count(s));
  assert_string_equal(hb_scene_override(c, 0), "medium.parameters.shear_modulus=2.5e4");
  /* independent: a set on the copy leaves the original, and the original outlives it */
  assert_int_equal(hb_scene_set(c, "medium.parameters.shear_modulus=7e3", err, sizeof err), 0);
  assert_true(hb_scene_config(s)->params[0] == 2.5e4);
  assert_int_equal(hb_scene_clone(c, &c2, err, sizeof err), 0);
  hb_scene_free(c);
  assert_true(hb_scene_config(c2)->params[0] == 7e3);
  assert_int_equal(hb_scene_override_count(c2), 4);
  hb_scene_free(c2);
  assert_true(hb_scene_config(s)->output_times[0] == 1e-7);
  hb_scene_free(s);
  assert_int_equal(hb_scene_clone(NULL, &c, err, sizeof err), HB_E_ARG);
  assert_null(c);
}

/* hb_scene_set_model (docs/scene-format.md, "Switching the model"): the parameter table is
 * replaced whole, shared names keep their values, the extra parameters start at the
 * neo-Hookean point, the moduli are scaled to the linear shear modulus; a refused switch leaves
 * the scene as it was. */
static void test_set_model(void **state) {
  (void)state;
  char err[512];
  hb_scene *s = NULL;
  assert_int_equal(
      hb_scene_load_string(edit(9, "shear_modulus = 2.5e3"), "s.toml", &s, err, sizeof err), 0);
  /* the plain override keeps [medium.parameters] and is refused */
  assert_int_equal(hb_scene_set(s, "medium.model=mooney_rivlin", err, sizeof err), HB_E_SCENE);
  assert_non_null(strstr(err, "has no parameter \"shear_modulus\""));
  /* Mooney-Rivlin: no name shared; eta2 = 0 makes it neo-Hookean, eta1 is scaled to G */
  assert_int_equal(hb_scene_set_model(s, "mooney_rivlin", NULL, err, sizeof err), 0);
  const hb_config *c = hb_scene_config(s);
  assert_string_equal(c->model->name, "mooney_rivlin");
  assert_true(fabs(c->params[0] - 2.5e3) <= 1e-12 * 2.5e3 && c->params[1] == 0.0);
  assert_string_equal(hb_scene_override(s, hb_scene_override_count(s) - 1),
                      "medium.model=mooney_rivlin (parameters replaced)");
  /* back to neo-Hookean: its one modulus is the linear shear modulus eta1 + eta2 */
  assert_int_equal(hb_scene_set_model(s, "neo_hookean", NULL, err, sizeof err), 0);
  assert_true(fabs(hb_scene_config(s)->params[0] - 2.5e3) <= 1e-12 * 2.5e3);
  /* quadratic_kv: shear_modulus by name, alpha at its nested point 0 */
  assert_int_equal(hb_scene_set_model(s, "quadratic_kv", NULL, err, sizeof err), 0);
  c = hb_scene_config(s);
  assert_true(c->params[0] == 2.5e3 && c->params[1] == 0.0);
  /* Fung: alpha = 0 is outside its range [1e-4, 100]; the grid point nearest to neo-Hookean is
   * the first above 1e-4 (a 60-step grid in ln alpha: 1e-4 * 10^(6/60)) */
  assert_int_equal(hb_scene_set_model(s, "fung", NULL, err, sizeof err), 0);
  c = hb_scene_config(s);
  assert_true(c->params[0] == 2.5e3);
  assert_true(fabs(c->params[1] / (1e-4 * pow(10.0, 0.1)) - 1.0) < 1e-9);
  /* explicit values; one outside the range is refused and the scene is unchanged */
  const double mr[] = {1e3, 5e2}, bad[] = {1e3, -1.0};
  assert_int_equal(hb_scene_set_model(s, "mooney_rivlin", bad, err, sizeof err), HB_E_SCENE);
  assert_non_null(strstr(err, "shear_modulus_2"));
  assert_string_equal(hb_scene_config(s)->model->name, "fung");
  assert_int_equal(hb_scene_set_model(s, "mooney_rivlin", mr, err, sizeof err), 0);
  c = hb_scene_config(s);
  assert_true(c->params[0] == 1e3 && c->params[1] == 5e2);
  assert_int_equal(hb_scene_set_model(s, "nosuch", NULL, err, sizeof err), HB_E_SCENE);
  assert_non_null(strstr(err, "unknown model \"nosuch\" (registered: "));
  /* the switch survives a clone */
  hb_scene *k = NULL;
  assert_int_equal(hb_scene_clone(s, &k, err, sizeof err), 0);
  assert_true(hb_scene_config(k)->params[1] == 5e2);
  hb_scene_free(k);
  hb_scene_free(s);
}

static void test_table_csv_validation(void **state) {
  (void)state;
  char dir[] = "/tmp/hb_scene_test_XXXXXX";
  assert_non_null(mkdtemp(dir));
  struct {
    const char *csv, *fragment;
  } cases[] = {
      {"t_s,p_Pa\n0,1e5\n1e-6,2e5\n5e-7,1e5\n3e-6,1e5\n", "times must increase"},
      {"0,1e5\n1e-6,nan\n2e-6,1e5\n3e-6,1e5\n", "non-finite"},
      {"0,1e5\n3e-6,1e5\n", "needs at least 3"},
      {"0,1e5\n1e-6,1e5\n2e-7\n", "expected a comma"},
      {"0,1e5\n1e-7,1e5\n2e-7,1e5\n", "covers"},
      {NULL, "cannot open"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    char path[256], scene[2048], err[1024];
    snprintf(path, sizeof path, "%s/w%zu.csv", dir, i);
    if (cases[i].csv != NULL) {
      FILE *fp = fopen(path, "w");
      fputs(cases[i].csv, fp);
      fclose(fp);
    }
    char line[400];
    snprintf(line, sizeof line, "type = \"table\"\nfile = \"%s\"", path);
    snprintf(scene, sizeof scene, "%s", edit(15, line));
    expect_error(scene, "scene.toml:16:", cases[i].fragment);
    (void)err;
    remove(path);
  }
  /* a valid table: p = p0 + 1e11 t (linear), interpolated exactly by Steffen */
  char path[256], scene[2048], err[1024], line[400];
  snprintf(path, sizeof path, "%s/ok.csv", dir);
  FILE *fp = fopen(path, "w");
  fputs("# t (s), p (Pa)\nt_s,p_Pa\n", fp);
  for (int i = 0; i <= 20; i++) {
    fprintf(fp, "%.17g,%.17g\n", i * 1e-7, 1e5 + 1e11 * i * 1e-7);
  }
  fclose(fp);
  snprintf(line, sizeof line, "type = \"table\"\nfile = \"%s\"", path);
  snprintf(scene, sizeof scene, "%s", edit(15, line));
  hb_scene *s = NULL;
  assert_int_equal(hb_scene_load_string(scene, "scene.toml", &s, err, sizeof err), 0);
  double p, dp;
  hb_scene_forcing(s, 3.3e-7, &p, &dp);
  assert_true(tu_rel(p, 1e5 + 1e11 * 3.3e-7) < 1e-12);
  assert_true(tu_rel(dp, 1e11) < 1e-9);
  hb_scene_free(s);
  remove(path);
  rmdir(dir);
}

static void test_files(void **state) {
  (void)state;
  char err[512];
  hb_scene *s = NULL;
  assert_int_equal(hb_scene_load("/nonexistent/x.toml", &s, err, sizeof err), HB_E_IO);
  assert_non_null(strstr(err, "/nonexistent/x.toml"));
  char path[] = "/tmp/hb_scene_bin_XXXXXX";
  int fd = mkstemp(path);
  assert_true(fd >= 0);
  assert_int_equal(write(fd, "schema = 1\n\0\1\2", 14), 14);
  close(fd);
  assert_int_equal(hb_scene_load(path, &s, err, sizeof err), HB_E_SCENE);
  assert_non_null(strstr(err, "NUL"));
  fd = open(path, O_WRONLY | O_TRUNC);
  close(fd);
  assert_int_equal(hb_scene_load(path, &s, err, sizeof err), HB_E_SCENE);
  assert_non_null(strstr(err, "empty"));
  remove(path);
}

int main(void) {
  gsl_set_error_handler_off(); /* the library leaves GSL's handler to its host */
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_base_is_valid),
      cmocka_unit_test(test_errors_name_file_line_key),
      cmocka_unit_test(test_equilibrium_radius_rule),
      cmocka_unit_test(test_initial_velocity_paper),
      cmocka_unit_test(test_set_overrides),
      cmocka_unit_test(test_clone),
      cmocka_unit_test(test_set_model),
      cmocka_unit_test(test_table_csv_validation),
      cmocka_unit_test(test_files),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
