/* cli_fit.c — `hyperbubble fit SCENE.toml --data frames.csv --free KEY[=INIT[:LO:HI]] ...`:
 * arguments, checks, and the report (fit.json and a table on stderr; docs/fitting.md). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "cli_output.h"
#include "fit_core.h"
#include "fit_data.h"
#include "fit_models.h"
#include "hb_json.h"
#include "hyperbubble.h"

#define MAX_FREE FIT_MAX_KEYS

static void fit_help(FILE *fp) {
  fprintf(fp,
          "usage: hyperbubble fit SCENE.toml --data frames.csv --free KEY[=INIT[:LO:HI]] ...\n"
          "                       [-o fit.json] [--window t0:t1] [--starts N]\n"
          "                       [--jacobian auto|fd|analytic] [--set section.key=value ...]\n"
          "                       [--plot fit.png] [--models A,B,...]\n\n"
          "Fits free scene keys to a measured radius history by Levenberg-Marquardt\n"
          "(docs/fitting.md) and writes the estimates, standard errors, 95%% intervals,\n"
          "correlations and information criteria as JSON to stdout or -o FILE, and as a\n"
          "table to stderr.  Options:\n"
          "  --data FILE       CSV: header t_s,R_m[,sigma_m]; '#' comments; strictly\n"
          "                    increasing times.  Without sigma_m one common sigma is\n"
          "                    estimated from the residuals\n"
          "  --free KEY[=INIT[:LO:HI]]  a key to fit: medium.parameters.NAME, medium.viscosity,\n"
          "                    bubble.radius, bubble.initial_radius, ..., data.time_shift\n"
          "                    (model time = t_s - shift).  INIT defaults to the scene's\n"
          "                    value, LO:HI to the key's range; positive keys are fitted\n"
          "                    in log space (LO > 0)\n"
          "  --window t0:t1    fit only the frames with t0 <= t_s <= t1\n"
          "  --starts N        N starts: INIT and N-1 points of a space-filling design of\n"
          "                    the box (deterministic); the best is reported (default 1)\n"
          "  --jacobian auto   forward sensitivities (one augmented solve) when every free\n"
          "                    key has one, else fd (default); 'analytic' insists on them;\n"
          "                    'fd': central differences in the fitted coordinates\n"
          "  --set K=V         override a scene key before fitting\n"
          "  --models A,B,...  model selection: fit each registered model (its parameters\n"
          "                    free, at the start the scene's model switched to it, plus the\n"
          "                    --free keys; a --free medium.parameters.NAME applies to the\n"
          "                    models that have NAME) and rank them by AIC and BIC with\n"
          "                    Akaike weights; the report is the best model's by BIC with a\n"
          "                    \"models\" array (--free is then optional)\n"
          "  -o FILE           the JSON report to FILE instead of stdout\n"
          "  --plot FILE.png   the frames with error bars, the fitted R(t) and the residuals\n"
          "                    (.png .pdf .svg .eps .ps; needs Python 3 with matplotlib)\n"
          "Exit status: 0 ok, 1 the fit failed (report still written), 2 bad arguments or\n"
          "input, or a file that could not be written.\n");
}

static void jnum(FILE *fp, double x) {
  if (isfinite(x)) {
    fprintf(fp, "%.17g", x);
  } else {
    fputs("null", fp);
  }
}

static void write_json(FILE *fp, const fit_problem *p, const fit_result *r, const char *scene_path,
                       const char *data_path, const char *window, int ok, const fit_models *ms) {
  fputs("{\n  \"status\": ", fp);
  hb_json_write_string(fp, r->status);
  fputs(",\n  \"message\": ", fp);
  hb_json_write_string(fp, r->message);
  fprintf(fp, ",\n  \"iterations\": %d,\n  \"iterations_all_starts\": %d,\n", r->iterations,
          r->iterations_total);
  fprintf(fp, "  \"starts\": %d,\n  \"starts_failed\": %d,\n  \"best_start\": %d,\n", r->starts,
          r->starts_failed, r->best_start);
  fprintf(fp, "  \"rhs_evals\": %ld,\n  \"solves\": %ld,\n  \"failed_solves\": %ld,\n",
          p->rhs_evals, p->solves, p->failed_solves);
  fputs("  \"wall_s\": ", fp);
  jnum(fp, r->wall_s);
  fputs(",\n", fp);
  fprintf(fp, "  \"sensitivity_rhs_evals\": %ld,\n", p->sens_rhs_evals);
  fprintf(fp, "  \"jacobian\": \"%s\",\n  \"method\": ", p->jac_analytic ? "analytic" : "fd");
  hb_json_write_string(fp, p->method);
  fputs(",\n  \"parameters\": {", fp);
  for (size_t j = 0; ok && j < p->nkeys; j++) {
    const fit_key *k = &p->keys[j];
    fputs(j ? ",\n    " : "\n    ", fp);
    hb_json_write_string(fp, k->key);
    fputs(": {\"value\": ", fp);
    jnum(fp, r->value[j]);
    fputs(", \"stderr\": ", fp);
    jnum(fp, r->stderr_[j]);
    fputs(", \"ci95\": ", fp);
    if (r->has_se[j]) {
      fputc('[', fp);
      jnum(fp, r->ci_lo[j]);
      fputs(", ", fp);
      jnum(fp, r->ci_hi[j]);
      fputc(']', fp);
    } else {
      fputs("null", fp);
    }
    fputs(", \"unit\": ", fp);
    hb_json_write_string(fp, k->unit);
    fprintf(fp, ", \"scale\": \"%s\", \"init\": ", k->log ? "log" : "linear");
    jnum(fp, k->init);
    fputs(", \"bounds\": [", fp);
    jnum(fp, k->lo);
    fputs(", ", fp);
    jnum(fp, k->hi);
    fprintf(fp, "], \"at_bound\": %s}",
            r->at_bound[j] < 0   ? "\"lower\""
            : r->at_bound[j] > 0 ? "\"upper\""
                                 : "null");
  }
  fputs(ok ? "\n  },\n  \"keys\": [" : "},\n  \"keys\": [", fp);
  for (size_t j = 0; j < p->nkeys; j++) {
    if (j) {
      fputs(", ", fp);
    }
    hb_json_write_string(fp, p->keys[j].key);
  }
  fputs("],\n  \"correlation\": ", fp);
  if (!ok) {
    fputs("null", fp);
  } else {
    fputc('[', fp);
    for (size_t a = 0; a < p->nkeys; a++) {
      fputs(a ? ", [" : "[", fp);
      for (size_t b = 0; b < p->nkeys; b++) {
        if (b) {
          fputs(", ", fp);
        }
        jnum(fp, r->corr[a][b]);
      }
      fputc(']', fp);
    }
    fputc(']', fp);
  }
  fputs(",\n  \"chi2\": ", fp);
  jnum(fp, ok ? r->chi2 : NAN);
  fprintf(fp, ",\n  \"dof\": %ld,\n  \"reduced_chi2\": ", (long)r->n - (long)r->k);
  jnum(fp, ok ? r->reduced_chi2 : NAN);
  fprintf(fp, ",\n  \"sigma\": \"%s\",\n  \"sigma_estimated_m\": ",
          p->sigma_known ? "given" : "estimated");
  jnum(fp, ok ? r->sigma_est : NAN);
  fputs(",\n  \"rss_m2\": ", fp);
  jnum(fp, ok ? r->rss : NAN);
  fputs(",\n  \"aic\": ", fp);
  jnum(fp, ok ? r->aic : NAN);
  fputs(",\n  \"aicc\": ", fp);
  jnum(fp, ok ? r->aicc : NAN);
  fputs(",\n  \"bic\": ", fp);
  jnum(fp, ok ? r->bic : NAN);
  fprintf(fp, ",\n  \"n_points\": %zu,\n  \"identifiability\": {\"identifiable\": %s, ", r->n,
          !ok               ? "null"
          : r->identifiable ? "true"
                            : "false");
  fputs("\"condition_number\": ", fp);
  jnum(fp, ok ? r->cond : NAN);
  fputs(", \"weakest_direction\": ", fp);
  if (!ok) {
    fputs("null", fp);
  } else {
    fputc('{', fp);
    for (size_t j = 0; j < p->nkeys; j++) {
      if (j) {
        fputs(", ", fp);
      }
      char lab[160];
      snprintf(lab, sizeof lab, "%s%s%s", p->keys[j].log ? "ln(" : "", p->keys[j].key,
               p->keys[j].log ? ")" : "");
      hb_json_write_string(fp, lab);
      fputs(": ", fp);
      jnum(fp, r->weakest[j]);
    }
    fputc('}', fp);
  }
  fputs(", \"message\": ", fp);
  hb_json_write_string(fp, ok ? r->ident_message : "");
  fputs("},\n", fp);
  if (ms != NULL) {
    fit_models_write_json(fp, ms);
  }
  fputs("  \"provenance\": {\"version\": ", fp);
  hb_json_write_string(fp, hb_version());
  fputs(", \"scene\": ", fp);
  hb_json_write_string(fp, scene_path);
  fputs(", \"data\": ", fp);
  hb_json_write_string(fp, data_path);
  fputs(", \"window\": ", fp);
  if (window != NULL) {
    hb_json_write_string(fp, window);
  } else {
    fputs("null", fp);
  }
  fputs(", \"overrides\": [", fp);
  for (int i = 0; i < p->nset; i++) {
    if (i) {
      fputs(", ", fp);
    }
    hb_json_write_string(fp, p->sets[i]);
  }
  fputs("], \"rtol\": ", fp);
  jnum(fp, p->rtol);
  fputs(", \"atol\": ", fp);
  jnum(fp, p->atol);
  fputs("}\n}\n", fp);
}

static void write_table(FILE *fp, const fit_problem *p, const fit_result *r, int ok) {
  fprintf(fp,
          "hyperbubble fit: status %s, %d iterations (best of %d start%s, %d failed), %ld RHS "
          "evaluations in %ld solves, %.3g s\n",
          r->status, r->iterations, r->starts, r->starts == 1 ? "" : "s", r->starts_failed,
          p->rhs_evals, p->solves, r->wall_s);
  if (r->message[0] != '\0') {
    fprintf(fp, "  %s\n", r->message);
  }
  if (!ok) {
    return;
  }
  fprintf(fp, "  %-34s %-14s %-12s %-30s %s\n", "key", "value", "stderr", "ci95", "unit");
  for (size_t j = 0; j < p->nkeys; j++) {
    char ci[64] = "-", se[32] = "-";
    if (r->has_se[j]) {
      snprintf(ci, sizeof ci, "[%.6g, %.6g]", r->ci_lo[j], r->ci_hi[j]);
      snprintf(se, sizeof se, "%.4g", r->stderr_[j]);
    }
    fprintf(fp, "  %-34s %-14.8g %-12s %-30s %s%s\n", p->keys[j].key, r->value[j], se, ci,
            p->keys[j].unit,
            r->at_bound[j] < 0   ? "  (at the lower bound: no error bar)"
            : r->at_bound[j] > 0 ? "  (at the upper bound: no error bar)"
                                 : "");
  }
  if (p->sigma_known) {
    fprintf(fp,
            "  chi2 %.6g, dof %ld, reduced_chi2 %.4g, aic %.6g, aicc %.6g, bic %.6g, "
            "n_points %zu\n",
            r->chi2, r->dof, r->reduced_chi2, r->aic, r->aicc, r->bic, r->n);
  } else {
    fprintf(fp,
            "  sigma estimated %.4g m (chi2 = dof = %ld by construction), aic %.6g, aicc "
            "%.6g, bic %.6g, n_points %zu\n",
            r->sigma_est, r->dof, r->aic, r->aicc, r->bic, r->n);
  }
  if (p->nkeys > 1) {
    fprintf(fp, "  correlation:\n");
    for (size_t a = 0; a < p->nkeys; a++) {
      fprintf(fp, "    %-34s", p->keys[a].key);
      for (size_t b = 0; b < p->nkeys; b++) {
        if (isfinite(r->corr[a][b])) {
          fprintf(fp, " %+7.4f", r->corr[a][b]);
        } else {
          fprintf(fp, " %7s", "-");
        }
      }
      fputc('\n', fp);
    }
  }
  if (!r->identifiable) {
    fprintf(fp, "  warning: %s\n", r->ident_message);
  }
}

static int write_report(const char *out, const fit_problem *p, const fit_result *r,
                        const char *scene_path, const char *data_path, const char *window, int ok,
                        const fit_models *ms) {
  if (out == NULL) {
    write_json(stdout, p, r, scene_path, data_path, window, ok, ms);
    return 0;
  }
  hb_out o;
  if (hb_out_open(&o, out) != 0) {
    return 2;
  }
  write_json(o.fp, p, r, scene_path, data_path, window, ok, ms);
  return hb_out_close(&o);
}

/* the plot's inputs, in a private folder (nothing is written beside the plot): the frames
 * with their sigma (given, or the estimate) and the model at them, and the fitted curve */
static int plot_inputs(fit_problem *p, const fit_result *r, const char *frames, const char *curve) {
  const fit_data *d = p->data;
  enum { NCURVE = 1000 };
  double *res = malloc(d->n * sizeof *res), *t = malloc(NCURVE * sizeof *t),
         *R = malloc(NCURVE * sizeof *R);
  int rc = res == NULL || t == NULL || R == NULL;
  if (rc == 0 && (fit_residuals(p, r->u, res) != 0 || fit_curve(p, r->u, NCURVE, t, R) != 0)) {
    fprintf(stderr, "hyperbubble fit: --plot: the fitted model could not be solved: %s\n",
            p->last_fail);
    rc = 1;
  }
  hb_out o;
  if (rc == 0 && (rc = hb_out_open(&o, frames)) == 0) {
    fprintf(o.fp, "t_s,R_m,sigma_m,R_model_m\n");
    for (size_t i = 0; i < d->n; i++) {
      double w = p->sigma_known ? d->sigma[i] : p->wscale;
      double s = p->sigma_known ? d->sigma[i] : r->sigma_est;
      fprintf(o.fp, "%.17g,%.17g,%.17g,%.17g\n", d->t[i], d->R[i], s, d->R[i] + res[i] * w);
    }
    rc = hb_out_close(&o);
  }
  if (rc == 0 && (rc = hb_out_open(&o, curve)) == 0) {
    fprintf(o.fp, "t_s,R_m\n");
    for (size_t i = 0; i < NCURVE; i++) {
      fprintf(o.fp, "%.17g,%.17g\n", t[i], R[i]);
    }
    rc = hb_out_close(&o);
  }
  free(res);
  free(t);
  free(R);
  return rc != 0 ? 2 : 0;
}

static int plot(fit_problem *p, const fit_result *r, const char *png, const char *scene_path) {
  const char *py = getenv("HB_PLOT_PYTHON");
  if (py == NULL || py[0] == '\0') {
    py = HB_PLOT_PYTHON;
  }
  if (py[0] == '\0') {
    fprintf(stderr, "hyperbubble fit: --plot needs Python 3 with matplotlib; install it with\n"
                    "  apt-get install python3-matplotlib\n"
                    "and reconfigure (or set HB_PLOT_PYTHON=/path/to/python3)\n");
    return 2;
  }
  const char *script = access(HB_FIT_PLOT_SCRIPT_BUILD, R_OK) == 0 ? HB_FIT_PLOT_SCRIPT_BUILD
                                                                   : HB_FIT_PLOT_SCRIPT_INSTALL;
  const char *tmp = getenv("TMPDIR");
  char dir[4096], frames[4200], curve[4200];
  snprintf(dir, sizeof dir, "%s/hyperbubble-fit-plot.XXXXXX", tmp != NULL && *tmp ? tmp : "/tmp");
  if (mkdtemp(dir) == NULL) {
    fprintf(stderr, "hyperbubble fit: cannot create a temporary folder %s\n", dir);
    return 2;
  }
  snprintf(frames, sizeof frames, "%s/frames.csv", dir);
  snprintf(curve, sizeof curve, "%s/curve.csv", dir);
  int rc = plot_inputs(p, r, frames, curve);
  hb_out o;
  const char *dot = strrchr(png, '.'); /* hb_cli_check_plot_path: there is one */
  if (rc == 0 && (rc = hb_out_reserve(&o, png, dot != NULL ? dot : ".png")) == 0) {
    char *args[] = {(char *)py, (char *)script, frames, curve, o.tmp, (char *)scene_path, NULL};
    rc = hb_out_plot(&o, "hyperbubble fit", args);
  }
  remove(frames);
  remove(curve);
  rmdir(dir);
  return rc;
}

static int parse_window(const char *s, double *t0, double *t1) {
  const char *c = strchr(s, ':');
  if (c == NULL) {
    return -1;
  }
  char a[64], b[64];
  size_t la = (size_t)(c - s), lb = strlen(c + 1);
  if (la == 0 || lb == 0 || la >= sizeof a || lb >= sizeof b) {
    return -1;
  }
  memcpy(a, s, la);
  a[la] = '\0';
  memcpy(b, c + 1, lb + 1);
  char *e1, *e2;
  *t0 = strtod(a, &e1);
  *t1 = strtod(b, &e2);
  return *e1 == '\0' && *e2 == '\0' && isfinite(*t0) && isfinite(*t1) ? 0 : -1;
}

/* --models: every candidate fitted (fit_models.c); the report is the best model's by BIC with
 * the ranking added, the plot the best model's */
static int fit_with_models(const char *models, const char *scene_path, char **sets, int nset,
                           const hb_scene *scene, const fit_data *data, char **frees, int nfree,
                           int starts, fit_jacobian_kind jk, const char *out, const char *png,
                           const char *data_path, const char *window) {
  fit_models *ms = malloc(sizeof *ms);
  char err[1024];
  if (ms == NULL) {
    fprintf(stderr, "hyperbubble fit: out of memory\n");
    return 2;
  }
  int rc = fit_models_setup(ms, models, scene_path, sets, nset, scene, data, frees, nfree, err,
                            sizeof err);
  if (rc == 0 && (rc = fit_models_run(ms, starts, jk, err, sizeof err)) != 0) {
    fit_models_free(ms);
  }
  if (rc != 0) {
    fprintf(stderr, "hyperbubble fit: %s\n", err);
    free(ms);
    return rc;
  }
  const fit_model_entry *best = &ms->m[ms->best_bic >= 0 ? (size_t)ms->best_bic : ms->order[0]];
  int ok = best->ok;
  fit_models_write_table(stderr, ms);
  fprintf(stderr, "best by BIC: %s\n", ok ? best->name : "none (every model failed)");
  write_table(stderr, best->p, best->res, ok);
  rc = write_report(out, best->p, best->res, scene_path, data_path, window, ok, ms);
  if (rc == 0 && ok && png != NULL) {
    rc = plot(best->p, best->res, png, scene_path);
  }
  if (rc == 0 && !ok) {
    rc = 1;
  }
  fit_models_free(ms);
  free(ms);
  return rc;
}

int hb_cli_fit(int argc, char **argv) {
  const char *scene_path = NULL, *data_path = NULL, *out = NULL, *window = NULL, *png = NULL;
  const char *jac = "auto", *models = NULL;
  char *frees[MAX_FREE + 1];
  char *sets[FIT_MAX_SETS];
  int nfree = 0, nset = 0;
  long starts = 1;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    int more = i + 1 < argc;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      fit_help(stdout);
      return 0;
    } else if (strcmp(a, "--data") == 0 && more) {
      if (data_path != NULL) {
        fprintf(stderr, "hyperbubble fit: --data given twice: fitting several experiments at "
                        "once is not implemented yet (docs/fitting.md)\n");
        return 2;
      }
      data_path = argv[++i];
    } else if (strcmp(a, "--free") == 0 && more) {
      if (nfree == MAX_FREE) {
        fprintf(stderr, "hyperbubble fit: at most %d --free keys\n", MAX_FREE);
        return 2;
      }
      frees[nfree++] = argv[++i];
    } else if (strcmp(a, "--set") == 0 && more) {
      if (nset == FIT_MAX_SETS) {
        fprintf(stderr, "hyperbubble fit: at most %d --set options\n", FIT_MAX_SETS);
        return 2;
      }
      sets[nset++] = argv[++i];
    } else if (strcmp(a, "-o") == 0 && more) {
      out = argv[++i];
    } else if (strcmp(a, "--window") == 0 && more) {
      window = argv[++i];
    } else if (strcmp(a, "--jacobian") == 0 && more) {
      jac = argv[++i];
    } else if (strcmp(a, "--starts") == 0 && more) {
      char *end;
      starts = strtol(argv[++i], &end, 10);
      if (*end != '\0' || starts < 1 || starts > 10000) {
        fprintf(stderr, "hyperbubble fit: --starts %s: expected an integer in [1, 10000]\n",
                argv[i]);
        return 2;
      }
    } else if (strcmp(a, "--plot") == 0 && more) {
      png = argv[++i];
    } else if (strcmp(a, "--models") == 0 && more) {
      if (models != NULL) {
        fprintf(stderr, "hyperbubble fit: --models given twice: give one comma-separated list\n");
        return 2;
      }
      models = argv[++i];
    } else if (a[0] == '-' && a[1] != '\0') {
      fprintf(stderr, "hyperbubble fit: unknown option or missing value: %s\n", a);
      fit_help(stderr);
      return 2;
    } else if (scene_path == NULL) {
      scene_path = a;
    } else {
      fprintf(stderr, "hyperbubble fit: more than one scene: %s\n", a);
      return 2;
    }
  }
  if (scene_path == NULL || data_path == NULL) {
    fprintf(stderr, "hyperbubble fit: %s\n",
            scene_path == NULL ? "no scene given" : "no --data FILE given");
    fit_help(stderr);
    return 2;
  }
  fit_jacobian_kind jk;
  if (strcmp(jac, "fd") == 0) {
    jk = FIT_JAC_FD;
  } else if (strcmp(jac, "analytic") == 0) {
    jk = FIT_JAC_ANALYTIC;
  } else if (strcmp(jac, "auto") == 0) {
    jk = FIT_JAC_AUTO;
  } else {
    fprintf(stderr, "hyperbubble fit: --jacobian %s: expected fd, analytic or auto\n", jac);
    return 2;
  }
  if (nfree == 0 && models == NULL) {
    fprintf(stderr, "hyperbubble fit: nothing to fit: give at least one --free KEY\n");
    return 2;
  }
  double w0 = 0.0, w1 = 0.0;
  if (window != NULL && parse_window(window, &w0, &w1) != 0) {
    fprintf(stderr, "hyperbubble fit: --window %s: expected t0:t1, two finite times in s\n",
            window);
    return 2;
  }
  if (png != NULL && hb_cli_check_plot_path("fit", png) != 0) {
    return 2;
  }
  hb_scene *scene = NULL;
  int rc = hb_cli_load_scene(scene_path, nset, sets, &scene);
  if (rc != 0) {
    return rc;
  }
  const hb_cli_file ins[] = {{scene_path, "the scene"}, {data_path, "--data"}};
  const hb_cli_file outs[] = {{out, "-o"}, {png, "--plot"}};
  if (hb_cli_check_scene_outputs("fit", scene_path, scene, outs, 2) != 0 ||
      hb_cli_check_outputs("fit", ins, 2, outs, 2) != 0) {
    hb_scene_free(scene);
    return 2;
  }
  char err[1024];
  if (strchr(data_path, ':') != NULL && access(data_path, F_OK) != 0) {
    fprintf(stderr,
            "hyperbubble fit: --data %s: no such file; a per-experiment scene "
            "(--data FILE:SCENE) is not implemented yet (docs/fitting.md)\n",
            data_path);
    hb_scene_free(scene);
    return 2;
  }
  fit_data data;
  if (fit_data_read(data_path, &data, err, sizeof err) != 0) {
    fprintf(stderr, "hyperbubble fit: %s\n", err);
    hb_scene_free(scene);
    return 2;
  }
  if (window != NULL && fit_data_window(&data, w0, w1, window, err, sizeof err) != 0) {
    fprintf(stderr, "hyperbubble fit: %s\n", err);
    fit_data_free(&data);
    hb_scene_free(scene);
    return 2;
  }
  if (models != NULL) {
    rc = fit_with_models(models, scene_path, sets, nset, scene, &data, frees, nfree, (int)starts,
                         jk, out, png, data_path, window);
    fit_data_free(&data);
    hb_scene_free(scene);
    return rc;
  }
  fit_problem *p = malloc(sizeof *p);
  fit_result *res = malloc(sizeof *res);
  rc = p == NULL || res == NULL ? 2 : 0;
  if (rc != 0) {
    snprintf(err, sizeof err, "out of memory");
  }
  if (rc == 0) {
    rc = fit_problem_init(p, scene_path, sets, nset, &data, err, sizeof err);
  }
  for (int i = 0; rc == 0 && i < nfree; i++) {
    rc = fit_add_key(p, scene, frees[i], err, sizeof err);
  }
  if (rc == 0) {
    rc = fit_check(p, err, sizeof err);
  }
  if (rc == 0) {
    rc = fit_run(p, (int)starts, jk, res, err, sizeof err);
  }
  if (rc != 0) {
    fprintf(stderr, "hyperbubble fit: %s\n", err);
  } else {
    int ok = strcmp(res->status, "ok") == 0;
    write_table(stderr, p, res, ok);
    rc = write_report(out, p, res, scene_path, data_path, window, ok, NULL);
    if (rc == 0 && ok && png != NULL) {
      rc = plot(p, res, png, scene_path);
    }
    if (rc == 0 && !ok) {
      rc = 1;
    }
  }
  free(p);
  free(res);
  fit_data_free(&data);
  hb_scene_free(scene);
  return rc;
}
