/*
 * test_cli.c — the `hyperbubble` executable end to end.
 *
 * 1. Every bundled scene examples/NAME.toml runs with its defaults and its summary
 *    matches examples/expected/NAME.json: status equal, and R_min_first,
 *    t_min_first, R_min, R_max, Rdot_max_abs, R_final within a relative 1e-6
 *    (the defaults are accurate to ~1e-10 against rtol 1e-13 on all scenes but
 *    one; see SENSITIVE below).  The JSON is parsed strictly (a small recursive
 *    descent parser), so malformed output fails.
 * 2. Bad input exits with status 2 and names file, line and key; a failed run
 *    exits with 1 and still writes a complete summary.
 * 3. analyze reproduces the frequencies of §4.3 (282 and 425 kHz).
 */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <dirent.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include <cmocka.h>

/* ------------------------------------------------------------- a strict JSON reader */

#define MAXKEYS 64
typedef struct jdoc {
  int n;
  char key[MAXKEYS][64];
  char type[MAXKEYS]; /* 'n' number, 's' string, '0' null, 'b' bool, 'a' array, 'o' object */
  double num[MAXKEYS];
  char str[MAXKEYS][256];
} jdoc;

typedef struct jp {
  const char *p;
  int ok;
} jp;

static void ws(jp *j) {
  while (isspace((unsigned char)*j->p)) {
    j->p++;
  }
}

static void jstring(jp *j, char *out, size_t n) {
  size_t k = 0;
  if (*j->p != '"') {
    j->ok = 0;
    return;
  }
  j->p++;
  while (*j->p && *j->p != '"') {
    char c = *j->p++;
    if (c == '\\') {
      c = *j->p++;
      if (c == 'u') {
        for (int i = 0; i < 4; i++) {
          if (!isxdigit((unsigned char)*j->p++)) {
            j->ok = 0;
          }
        }
        c = '?';
      } else if (!strchr("\"\\/bfnrt", c)) {
        j->ok = 0;
      }
    } else if ((unsigned char)c < 0x20) {
      j->ok = 0;
    }
    if (out != NULL && k + 1 < n) {
      out[k++] = c;
    }
  }
  if (out != NULL) {
    out[k] = '\0';
  }
  if (*j->p != '"') {
    j->ok = 0;
    return;
  }
  j->p++;
}

static char jvalue(jp *j, double *num, char *str, size_t n);

static void jcontainer(jp *j, char open, char close) {
  j->p++;
  ws(j);
  if (*j->p == close) {
    j->p++;
    return;
  }
  for (;;) {
    ws(j);
    if (open == '{') {
      jstring(j, NULL, 0);
      ws(j);
      if (*j->p++ != ':') {
        j->ok = 0;
        return;
      }
    }
    jvalue(j, NULL, NULL, 0);
    ws(j);
    if (!j->ok) {
      return;
    }
    if (*j->p == ',') {
      j->p++;
      continue;
    }
    if (*j->p == close) {
      j->p++;
      return;
    }
    j->ok = 0;
    return;
  }
}

static char jvalue(jp *j, double *num, char *str, size_t n) {
  ws(j);
  char c = *j->p;
  if (c == '"') {
    jstring(j, str, n);
    return 's';
  }
  if (c == '{' || c == '[') {
    jcontainer(j, c, c == '{' ? '}' : ']');
    return c == '{' ? 'o' : 'a';
  }
  if (strncmp(j->p, "null", 4) == 0) {
    j->p += 4;
    return '0';
  }
  if (strncmp(j->p, "true", 4) == 0 || strncmp(j->p, "false", 5) == 0) {
    j->p += c == 't' ? 4 : 5;
    return 'b';
  }
  char *end;
  double x = strtod(j->p, &end);
  if (end == j->p || !isfinite(x) || strchr("nNiI", *j->p)) {
    j->ok = 0;
    return 0;
  }
  j->p = end;
  if (num != NULL) {
    *num = x;
  }
  return 'n';
}

/* Parse a top-level object; 0 on success. */
static int jparse(const char *text, jdoc *d) {
  jp j = {text, 1};
  memset(d, 0, sizeof *d);
  ws(&j);
  if (*j.p != '{') {
    return -1;
  }
  j.p++;
  for (;;) {
    ws(&j);
    if (*j.p == '}') {
      j.p++;
      break;
    }
    if (d->n == MAXKEYS) {
      return -1;
    }
    jstring(&j, d->key[d->n], sizeof d->key[0]);
    ws(&j);
    if (*j.p++ != ':') {
      return -1;
    }
    d->type[d->n] = jvalue(&j, &d->num[d->n], d->str[d->n], sizeof d->str[0]);
    if (!j.ok) {
      return -1;
    }
    d->n++;
    ws(&j);
    if (*j.p == ',') {
      j.p++;
      continue;
    }
    if (*j.p == '}') {
      j.p++;
      break;
    }
    return -1;
  }
  ws(&j);
  return (j.ok && *j.p == '\0') ? 0 : -1;
}

static int jfind(const jdoc *d, const char *key) {
  for (int i = 0; i < d->n; i++) {
    if (strcmp(d->key[i], key) == 0) {
      return i;
    }
  }
  return -1;
}

/* ------------------------------------------------------------- running the CLI */

static char *slurp(const char *path) {
  FILE *fp = fopen(path, "rb");
  if (fp == NULL) {
    return NULL;
  }
  size_t cap = 1 << 16, n = 0;
  char *b = malloc(cap);
  size_t r;
  while ((r = fread(b + n, 1, cap - n - 1, fp)) > 0) {
    n += r;
    if (n + 1 >= cap) {
      cap *= 2;
      b = realloc(b, cap);
    }
  }
  b[n] = '\0';
  fclose(fp);
  return b;
}

/* Run `hyperbubble ARGS`; stdout+stderr into *out (malloc'd); returns the exit status. */
static int cli(char **out, const char *fmt, ...) {
  char args[4096], cmd[8192];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(args, sizeof args, fmt, ap);
  va_end(ap);
  snprintf(cmd, sizeof cmd, "%s %s 2>&1", HB_CLI, args);
  FILE *p = popen(cmd, "r");
  assert_non_null(p);
  size_t cap = 1 << 16, n = 0, r;
  char *b = malloc(cap);
  while ((r = fread(b + n, 1, cap - n - 1, p)) > 0) {
    n += r;
    if (n + 1 >= cap) {
      cap *= 2;
      b = realloc(b, cap);
    }
  }
  b[n] = '\0';
  int st = pclose(p);
  if (out != NULL) {
    *out = b;
  } else {
    free(b);
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* ------------------------------------------------------------- tests */

static const char *const KEYS[] = {"R_min_first", "t_min_first",  "R_min",
                                   "R_max",       "Rdot_max_abs", "R_final"};

/* Scenes and keys whose value at the default tolerance differs from rtol 1e-13
 * by more than 1e-8: R_final of the 282 kHz Newtonian case follows four Mach-4
 * collapses and amplifies the integration error to 3e-6. */
static double tolerance(const char *scene, const char *key) {
  if (strcmp(scene, "harmonic_282kHz_newtonian") == 0 && strcmp(key, "R_final") == 0) {
    return 1e-4;
  }
  return 1e-6;
}

/* A build without SUNDIALS steps the thermal scenes with msbdf where the expected summaries
 * record cvode (provenance.method): two methods at the scene's rtol, each within ~1e3 rtol of
 * the exact solution on these collapses (thermal.test_cvode: 1.6e-5 at rtol 1e-8), so they
 * are compared within 1e-4 there (measured: 1.0e-6 to 1.3e-6). */
#define OTHER_METHOD_TOLERANCE 1e-4

/* provenance.method of a summary's text (the reader above keeps the top level only); "" if none */
static void summary_method(const char *text, char *out, size_t n) {
  const char *k = strstr(text, "\"method\": \"");
  out[0] = '\0';
  if (k != NULL) {
    k += strlen("\"method\": \"");
    const char *q = strchr(k, '"');
    if (q != NULL && (size_t)(q - k) < n) {
      memcpy(out, k, (size_t)(q - k));
      out[q - k] = '\0';
    }
  }
}

static void test_examples_match_expected(void **state) {
  (void)state;
  char dir[1024];
  snprintf(dir, sizeof dir, "%s/examples", HB_SOURCE_DIR);
  DIR *d = opendir(dir);
  assert_non_null(d);
  struct dirent *e;
  int n = 0;
  while ((e = readdir(d)) != NULL) {
    size_t len = strlen(e->d_name);
    if (len < 6 || strcmp(e->d_name + len - 5, ".toml") != 0) {
      continue;
    }
    char name[256], exp_path[2048], out_path[] = "/tmp/hb_cli_summary_XXXXXX";
    snprintf(name, sizeof name, "%.*s", (int)(len - 5), e->d_name);
    snprintf(exp_path, sizeof exp_path, "%s/expected/%s.json", dir, name);
    char *expected = slurp(exp_path);
    if (expected == NULL) {
      print_error("no expected summary %s\n", exp_path);
      fail();
    }
    int fd = mkstemp(out_path);
    assert_true(fd >= 0);
    int rc = cli(NULL, "run %s/%s --summary %s", dir, e->d_name, out_path);
    char *got = slurp(out_path);
    remove(out_path);
    jdoc a, b;
    assert_int_equal(jparse(got, &a), 0);
    assert_int_equal(jparse(expected, &b), 0);
    int sa = jfind(&a, "status"), sb = jfind(&b, "status");
    assert_true(sa >= 0 && sb >= 0);
    assert_string_equal(a.str[sa], b.str[sb]);
    assert_int_equal(rc, strcmp(a.str[sa], "ok") == 0 ? 0 : 1);
    double worst = 0.0;
    char ma[64], mb[64];
    summary_method(got, ma, sizeof ma);
    summary_method(expected, mb, sizeof mb);
    const int other = ma[0] && mb[0] && strcmp(ma, mb) != 0;
    if (other) {
      print_message("%s: run with %s, expected with %s: compared within %g\n", name, ma, mb,
                    OTHER_METHOD_TOLERANCE);
    }
    for (size_t k = 0; k < sizeof KEYS / sizeof KEYS[0]; k++) {
      int ia = jfind(&a, KEYS[k]), ib = jfind(&b, KEYS[k]);
      assert_true(ia >= 0 && ib >= 0);
      assert_int_equal(a.type[ia], b.type[ib]);
      if (a.type[ia] == 'n') {
        double rel = fabs(a.num[ia] - b.num[ib]) / fabs(b.num[ib]);
        const double tol = other ? fmax(OTHER_METHOD_TOLERANCE, tolerance(name, KEYS[k]))
                                 : tolerance(name, KEYS[k]);
        if (rel > tol) {
          print_error("%s: %s = %.17g, expected %.17g (rel %.2e)\n", name, KEYS[k], a.num[ia],
                      b.num[ib], rel);
          fail();
        }
        worst = fmax(worst, rel / tol);
      }
    }
    free(got);
    free(expected);
    n++;
  }
  closedir(d);
  print_message("%d bundled scenes match their expected summaries\n", n);
  assert_true(n >= 30);
}

static void test_bad_input(void **state) {
  (void)state;
  char path[] = "/tmp/hb_cli_bad_XXXXXX";
  int fd = mkstemp(path);
  assert_true(fd >= 0);
  FILE *fp = fdopen(fd, "w");
  fputs("schema = 1\n[medium]\nmodel = \"neo_hookean\"\ndensity = -1000.0\nsound_speed = 1500.0\n"
        "[bubble]\nradius = 1e-5\npolytropic_exponent = 1.4\n"
        "[forcing]\ntype = \"constant\"\nambient_pressure = 1e5\n[solve]\nt_end = 1e-6\n",
        fp);
  fclose(fp);
  char *out;
  assert_int_equal(cli(&out, "run %s", path), 2);
  char want[256];
  snprintf(want, sizeof want, "%s:4:1: key 'medium.density'", path);
  assert_non_null(strstr(out, want));
  free(out);
  assert_int_equal(cli(&out, "run /nonexistent.toml"), 2);
  assert_non_null(strstr(out, "/nonexistent.toml"));
  free(out);
  assert_int_equal(cli(&out,
                       "run %s/examples/rayleigh_collapse_neo_hookean.toml --set medium.density=x1",
                       HB_SOURCE_DIR),
                   2);
  assert_non_null(strstr(out, "--set medium.density"));
  free(out);
  assert_int_equal(cli(&out, "run"), 2);
  free(out);
  assert_int_equal(cli(&out, "frobnicate"), 2);
  free(out);
  remove(path);
}

static void test_failed_run_writes_summary(void **state) {
  (void)state;
  char *out;
  assert_int_equal(cli(&out,
                       "run %s/examples/rayleigh_collapse_neo_hookean.toml --set "
                       "solve.max_steps=20 --summary /dev/stdout",
                       HB_SOURCE_DIR),
                   1);
  char *brace = strchr(out, '{'), *end = strrchr(out, '}');
  assert_non_null(brace);
  end[1] = '\0';
  jdoc d;
  assert_int_equal(jparse(brace, &d), 0);
  assert_string_equal(d.str[jfind(&d, "status")], "max_steps");
  assert_true(strlen(d.str[jfind(&d, "message")]) > 0);
  assert_int_equal((int)d.num[jfind(&d, "steps")], 20);
  assert_int_equal(d.type[jfind(&d, "R_min_first")], '0'); /* not reached yet: null */
  free(out);
}

static void test_outputs(void **state) {
  (void)state;
  char *out;
  char csv[] = "/tmp/hb_cli_series_XXXXXX";
  int fd = mkstemp(csv);
  assert_true(fd >= 0);
  assert_int_equal(cli(&out,
                       "run %s/examples/rayleigh_collapse_neo_hookean.toml -o %s --repeat 3 "
                       "--set output.interval=1e-9 --set output.emitted_pressure_distance=1e-3",
                       HB_SOURCE_DIR, csv),
                   0);
  jdoc d;
  assert_int_equal(jparse(out, &d), 0);
  assert_true(jfind(&d, "time_per_solve_s") >= 0);
  assert_int_equal(jfind(&d, "steps") >= 0 && jfind(&d, "rhs_evals") >= 0, 1);
  free(out);
  char *series = slurp(csv);
  assert_true(strncmp(series, "t_s,R_m,Rdot_m_per_s,Rddot_m_per_s2,pB_Pa,pinf_Pa,E_Pa,p_emit_Pa\n",
                      65) == 0);
  int lines = 0;
  for (char *q = series; *q; q++) {
    lines += *q == '\n';
  }
  assert_int_equal(lines, 1 + 301); /* header + t = 0, 1 ns, ..., 300 ns */
  free(series);
  remove(csv);
  for (int i = 0; i < 2; i++) {
    assert_int_equal(cli(&out, "%s --help", i ? "analyze" : "run"), 0);
    assert_non_null(strstr(out, "usage: hyperbubble"));
    free(out);
  }
}

static void test_analyze_frequencies(void **state) {
  (void)state;
  const char *scenes[] = {"harmonic_282kHz_newtonian", "harmonic_425kHz_neo_hookean"};
  const double f[] = {281.6e3, 425.0e3};
  for (int i = 0; i < 2; i++) {
    char *out;
    assert_int_equal(cli(&out, "analyze %s/examples/%s.toml", HB_SOURCE_DIR, scenes[i]), 0);
    jdoc d;
    assert_int_equal(jparse(out, &d), 0);
    int k = jfind(&d, "natural_frequency_Hz");
    assert_true(k >= 0);
    print_message("%s: natural frequency %.1f Hz\n", scenes[i], d.num[k]);
    assert_true(fabs(d.num[k] / f[i] - 1.0) < 2e-4);
    assert_true(jfind(&d, "equilibrium_radius_after_step_m") >= 0);
    free(out);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_examples_match_expected),   cmocka_unit_test(test_bad_input),
      cmocka_unit_test(test_failed_run_writes_summary), cmocka_unit_test(test_outputs),
      cmocka_unit_test(test_analyze_frequencies),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
