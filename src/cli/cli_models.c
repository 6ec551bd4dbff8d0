/* cli_models.c — `hyperbubble models`, `hyperbubble elastic` and `hyperbubble verify`:
 * the registry and the derivation, seen from the command line. */
#define _POSIX_C_SOURCE 200809L /* setenv, execvp */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "cli_tools.h"
#include "hb_json.h"
#include "hb_registry.h"

#ifndef HB_PYTHON_EXE
#define HB_PYTHON_EXE "python3"
#endif

static void json_number(FILE *fp, double v) {
  if (isfinite(v)) {
    fprintf(fp, "%.17g", v);
  } else {
    fputs("null", fp);
  }
}

static void json_string(FILE *fp, const char *s) {
  (void)hb_json_write_string(fp, s); /* a failed write shows in ferror(fp) */
}

static int models_usage(FILE *fp) {
  fputs("usage: hyperbubble models [--json]\n\n"
        "List every registered constitutive model (shipped ones and those built from\n"
        "HB_MODEL_DIRS) with its parameters, units, defaults and allowed ranges, how E(R/R0)\n"
        "is evaluated, its verified accuracy and its valid stretch interval at the defaults.\n",
        fp);
  return fp == stdout ? 0 : 2;
}

int hb_cli_models(int argc, char **argv) {
  int json = 0;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--json") == 0) {
      json = 1;
    } else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      return models_usage(stdout);
    } else {
      fprintf(stderr, "hyperbubble models: unknown option '%s'\n", argv[i]);
      return models_usage(stderr);
    }
  }
  size_t n = hb_model_count();
  if (json) {
    fputs("[\n", stdout);
  }
  for (size_t i = 0; i < n; i++) {
    const hb_model *m = hb_model_at(i);
    double p[HB_MODEL_MAX_PARAMS], lo, hi;
    hb_model_default_params(m, p);
    m->domain(p, &lo, &hi);
    if (json) {
      fputs("  {\"name\": ", stdout);
      json_string(stdout, m->name);
      fputs(", \"description\": ", stdout);
      json_string(stdout, m->description);
      fputs(", \"method\": ", stdout);
      json_string(stdout, m->method);
      fputs(", \"verified_rel_error\": ", stdout);
      json_number(stdout, m->verified_rel_error);
      fputs(", \"domain\": [", stdout);
      json_number(stdout, lo);
      fputs(", ", stdout);
      json_number(stdout, hi);
      fputs("], \"parameters\": [", stdout);
      for (int k = 0; k < m->n_params; k++) {
        const hb_param_info *q = &m->params[k];
        fputs(k ? ", {\"name\": " : "{\"name\": ", stdout);
        json_string(stdout, q->name);
        fputs(", \"unit\": ", stdout);
        json_string(stdout, q->unit);
        fputs(", \"default\": ", stdout);
        json_number(stdout, q->default_value);
        fputs(", \"range\": [", stdout);
        json_number(stdout, q->min_value);
        fputs(", ", stdout);
        json_number(stdout, q->max_value);
        fputs("]}", stdout);
      }
      printf("]}%s\n", i + 1 < n ? "," : "");
      continue;
    }
    printf("%s\n  %s\n  E(L): %s, verified to %.1e; valid for R/R0 in (%.3g, %.3g) at defaults\n",
           m->name, m->description, m->method, m->verified_rel_error, lo, hi);
    if (m->n_params == 0) {
      printf("  parameters: none\n");
    }
    for (int k = 0; k < m->n_params; k++) {
      const hb_param_info *q = &m->params[k];
      printf("  %-20s %-4s default %-10g range [%g, %g]  %s\n", q->name, q->unit, q->default_value,
             q->min_value, q->max_value, q->description);
    }
  }
  if (json) {
    fputs("]\n", stdout);
  }
  return 0;
}

static int elastic_usage(FILE *fp) {
  fputs(
      "usage: hyperbubble elastic MODEL [--set NAME=VALUE ...] --stretch L [--stretch L ...]\n\n"
      "Print the elastic term of MODEL at the stretch L = R/R0 as one JSON object:\n"
      "  {\"model\", \"stretch\", \"E\" (Pa), \"dE_dL\" (Pa), \"d2E_dL2\" (Pa), \"shear_modulus\"\n"
      "   (linear, Pa), \"domain\" [L_min, L_max], \"parameters\" {...}}\n"
      "Several --stretch give a JSON array of such objects.  NAME is one of the model's\n"
      "parameters (hyperbubble models); the others keep their defaults.\n"
      "Example: hyperbubble elastic neo_hookean --set shear_modulus=1e5 --stretch 0.5\n",
      fp);
  return fp == stdout ? 0 : 2;
}

static int parse_double(const char *s, double *out) {
  char *end = NULL;
  errno = 0;
  double v = strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE) {
    return -1;
  }
  *out = v;
  return 0;
}

int hb_cli_elastic(int argc, char **argv) {
  const char *name = NULL;
  double stretch[64];
  int ns = 0;
  const char *sets[HB_MODEL_MAX_PARAMS * 4];
  int nset = 0;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      return elastic_usage(stdout);
    } else if (strcmp(argv[i], "--stretch") == 0 && i + 1 < argc) {
      if (ns == 64 || parse_double(argv[++i], &stretch[ns]) != 0) {
        fprintf(stderr, "hyperbubble elastic: --stretch '%s': expected a number (at most 64)\n",
                argv[i]);
        return 2;
      }
      ns++;
    } else if (strcmp(argv[i], "--set") == 0 && i + 1 < argc) {
      if (nset == (int)(sizeof sets / sizeof sets[0])) {
        fprintf(stderr, "hyperbubble elastic: too many --set options\n");
        return 2;
      }
      sets[nset++] = argv[++i];
    } else if (argv[i][0] != '-' && name == NULL) {
      name = argv[i];
    } else {
      fprintf(stderr, "hyperbubble elastic: unexpected argument '%s'\n", argv[i]);
      return elastic_usage(stderr);
    }
  }
  if (name == NULL || ns == 0) {
    return elastic_usage(stderr);
  }
  const hb_model *m = hb_model_find(name);
  if (m == NULL) {
    fprintf(stderr, "hyperbubble elastic: unknown model '%s'; expected one of:", name);
    for (size_t i = 0; i < hb_model_count(); i++) {
      fprintf(stderr, " %s", hb_model_at(i)->name);
    }
    fputc('\n', stderr);
    return 2;
  }
  double p[HB_MODEL_MAX_PARAMS];
  hb_model_default_params(m, p);
  for (int s = 0; s < nset; s++) {
    const char *eq = strchr(sets[s], '=');
    char key[128];
    size_t klen = eq ? (size_t)(eq - sets[s]) : 0;
    if (eq == NULL || klen == 0 || klen >= sizeof key) {
      fprintf(stderr, "hyperbubble elastic: --set '%s': expected NAME=VALUE\n", sets[s]);
      return 2;
    }
    memcpy(key, sets[s], klen);
    key[klen] = '\0';
    int k = hb_model_param_index(m, key);
    double v;
    if (k < 0) {
      fprintf(stderr, "hyperbubble elastic: --set %s: model '%s' has no parameter '%s'; expected",
              sets[s], m->name, key);
      for (int j = 0; j < m->n_params; j++) {
        fprintf(stderr, " %s", m->params[j].name);
      }
      fputc('\n', stderr);
      return 2;
    }
    if (parse_double(eq + 1, &v) != 0 || !isfinite(v)) {
      fprintf(stderr, "hyperbubble elastic: --set %s: expected a finite number\n", sets[s]);
      return 2;
    }
    if (v < m->params[k].min_value || v > m->params[k].max_value) {
      fprintf(stderr, "hyperbubble elastic: --set %s: %s must be in [%g, %g] %s\n", sets[s], key,
              m->params[k].min_value, m->params[k].max_value, m->params[k].unit);
      return 2;
    }
    p[k] = v;
  }
  double lo, hi;
  m->domain(p, &lo, &hi);
  for (int s = 0; s < ns; s++) {
    if (!(stretch[s] > lo && stretch[s] < hi)) {
      fprintf(stderr,
              "hyperbubble elastic: --stretch %g: outside the valid interval (%.6g, %.6g) of model "
              "'%s' at these parameters\n",
              stretch[s], lo, hi, m->name);
      return 2;
    }
  }
  if (ns > 1) {
    fputs("[\n", stdout);
  }
  for (int s = 0; s < ns; s++) {
    hb_elastic e;
    m->elastic_d2(stretch[s], p, &e);
    fputs("{\"model\": ", stdout);
    json_string(stdout, m->name);
    fputs(", \"stretch\": ", stdout);
    json_number(stdout, stretch[s]);
    fputs(", \"E\": ", stdout);
    json_number(stdout, e.E);
    fputs(", \"dE_dL\": ", stdout);
    json_number(stdout, e.dE_dL);
    fputs(", \"d2E_dL2\": ", stdout);
    json_number(stdout, e.d2E_dL2);
    fputs(", \"shear_modulus\": ", stdout);
    json_number(stdout, m->shear_modulus(p));
    fputs(", \"domain\": [", stdout);
    json_number(stdout, lo);
    fputs(", ", stdout);
    json_number(stdout, hi);
    fputs("], \"parameters\": {", stdout);
    for (int k = 0; k < m->n_params; k++) {
      fputs(k ? ", " : "", stdout);
      json_string(stdout, m->params[k].name);
      fputs(": ", stdout);
      json_number(stdout, p[k]);
    }
    printf("}}%s\n", (ns > 1 && s + 1 < ns) ? "," : "");
  }
  if (ns > 1) {
    fputs("]\n", stdout);
  }
  return 0;
}

int hb_cli_verify(int argc, char **argv) {
  if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
    FILE *fp = argc < 2 ? stderr : stdout;
    fputs("usage: hyperbubble verify SPEC.toml [--set NAME=VALUE ...] [--json]\n\n"
          "Run the symbolic derivation and every check on one spec file, without building\n"
          "anything, and print one line per check with its measured number: residual of E(1),\n"
          "small-strain coefficient against 4*eta, closed form vs mpmath quadrature, oracle gap,\n"
          "double-precision accuracy.  Exit status 0 if every check passes, 1 if one fails,\n"
          "2 if the spec is invalid.  --json prints the report as one JSON object.  (A wrapper\n"
          "over `python3 -m derive verify`.)\n",
          fp);
    return argc < 2 ? 2 : 0;
  }
  /* derive/ of the source tree, or of the installation (cli_tools.h) */
  hb_cli_tools tools;
  char err[2 * PATH_MAX + 128] = "cannot set PYTHONPATH";
  if (hb_cli_tools_find(&tools, err, sizeof err) != 0 || hb_cli_tools_pythonpath(&tools) != 0) {
    fprintf(stderr, "hyperbubble verify: %s\n", err);
    return 2;
  }
  /* argv: verify SPEC [--set ...] -> python -P -m derive verify SPEC [--set ...]; -P: the
   * working directory is not put on sys.path, so a derive/ package there never runs */
  char **args = calloc((size_t)argc + 5, sizeof *args);
  if (args == NULL) {
    fprintf(stderr, "hyperbubble verify: out of memory\n");
    return 2;
  }
  const char *py = getenv("HB_PYTHON");
  args[0] = (char *)(py && *py ? py : HB_PYTHON_EXE);
  args[1] = (char *)"-P";
  args[2] = (char *)"-m";
  args[3] = (char *)"derive";
  args[4] = (char *)"verify";
  for (int i = 1; i < argc; i++) {
    args[4 + i] = argv[i];
  }
  execvp(args[0], args);
  fprintf(stderr,
          "hyperbubble verify: cannot run '%s -P -m derive': %s (set HB_PYTHON to a Python 3 with "
          "sympy)\n",
          args[0], strerror(errno));
  free(args);
  return 2;
}
