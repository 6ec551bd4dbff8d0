/* cli_fit.c — `hyperbubble fit SCENE.toml --data frames.csv --free KEY[=INIT[:LO:HI]] ...`:
 * arguments, checks, and the report (fit.json and a table on stderr; docs/fitting.md). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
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
          "usage: hyperbubble fit SCENE.toml --data frames.csv[:SCENE2.toml] [--data ...]\n"
          "                       --free KEY[=INIT[:LO:HI]] ...\n"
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
          "  --data FILE:SCENE.toml  repeat --data for several experiments on the same\n"
          "                    material, each with its own scene for its fixed values\n"
          "                    (its R_max, ...; without :SCENE the main SCENE).  The text\n"
          "                    after the last ':' is a scene when it ends in .toml.\n"
          "                    Material keys are shared; bubble.* keys and data.time_shift\n"
          "                    are fitted per experiment, reported as KEY[1], KEY[2], ...\n"
          "                    (in --data order).  Either every experiment has sigma_m or\n"
          "                    none (one common sigma is then estimated)\n"
          "  --free KEY[=INIT[:LO:HI]]  a key to fit: medium.parameters.NAME, medium.viscosity,\n"
          "                    bubble.radius, bubble.initial_radius, ..., data.time_shift\n"
          "                    (model time = t_s - shift).  INIT defaults to the scene's\n"
          "                    value, LO:HI to the key's range; positive keys are fitted\n"
          "                    in log space (LO > 0)\n"
          "  --window t0:t1    fit only the frames with t0 <= t_s <= t1 (every experiment)\n"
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
          "                    (.png .pdf .svg .eps .ps; needs Python 3 with matplotlib);\n"
          "                    one panel pair per experiment\n"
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

/* the --data arguments as given, and each experiment's frames file and scene */
typedef struct fit_inputs {
  size_t n;
  const char *arg[FIT_MAX_EXPERIMENTS];
  char *file[FIT_MAX_EXPERIMENTS];
  char *scene[FIT_MAX_EXPERIMENTS]; /* NULL: the main scene */
} fit_inputs;

/* several experiments: what each one is and how well it is fitted */
static void write_experiments(FILE *fp, const fit_problem *p, const fit_result *r,
                              const fit_inputs *in, const char *scene_path, int ok) {
  fputs("  \"experiments\": [", fp);
  for (size_t e = 0; e < p->nexp; e++) {
    fputs(e ? ",\n    {\"data\": " : "\n    {\"data\": ", fp);
    hb_json_write_string(fp, in->file[e]);
    fputs(", \"scene\": ", fp);
    hb_json_write_string(fp, in->scene[e] != NULL ? in->scene[e] : scene_path);
    fprintf(fp, ", \"n_points\": %zu, \"keys\": [", p->exp[e].data->n);
    int first = 1;
    for (size_t j = 0; j < p->nkeys; j++) {
      if (p->keys[j].exp == (int)e) {
        fputs(first ? "" : ", ", fp);
        hb_json_write_string(fp, p->keys[j].label);
        first = 0;
      }
    }
    fputs("], \"chi2\": ", fp);
    jnum(fp, ok && p->sigma_known ? r->exp_chi2[e] : NAN);
    fputs(", \"rss_m2\": ", fp);
    jnum(fp, ok ? r->exp_rss[e] : NAN);
    fputc('}', fp);
  }
  fputs("\n  ],\n", fp);
}

static void write_json(FILE *fp, const fit_problem *p, const fit_result *r, const char *scene_path,
                       const fit_inputs *in, const char *window, int ok, const fit_models *ms) {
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
    hb_json_write_string(fp, k->label);
    fputs(": ", fp);
    fit_write_estimate_json(fp, k, r, j);
  }
  fputs(ok ? "\n  },\n  \"keys\": [" : "},\n  \"keys\": [", fp);
  for (size_t j = 0; j < p->nkeys; j++) {
    if (j) {
      fputs(", ", fp);
    }
    hb_json_write_string(fp, p->keys[j].label);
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
      snprintf(lab, sizeof lab, "%s%s%s", p->keys[j].log ? "ln(" : "", p->keys[j].label,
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
  if (p->nexp > 1) {
    write_experiments(fp, p, r, in, scene_path, ok);
  }
  if (ms != NULL) {
    fit_models_write_json(fp, ms);
  }
  fputs("  \"provenance\": {\"version\": ", fp);
  hb_json_write_string(fp, hb_version());
  fputs(", \"scene\": ", fp);
  hb_json_write_string(fp, scene_path);
  fputs(", \"data\": ", fp);
  if (in->n == 1) {
    hb_json_write_string(fp, in->arg[0]);
  } else {
    for (size_t e = 0; e < in->n; e++) {
      fputs(e ? ", " : "[", fp);
      hb_json_write_string(fp, in->arg[e]);
    }
    fputc(']', fp);
  }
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
    fprintf(fp, "  %-34s %-14.8g %-12s %-30s %s%s\n", p->keys[j].label, r->value[j], se, ci,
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
      fprintf(fp, "    %-34s", p->keys[a].label);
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
  for (size_t e = 0; p->nexp > 1 && e < p->nexp; e++) {
    fprintf(fp, "  experiment %zu: %zu frames, rss %.6g m^2%s", e + 1, p->exp[e].data->n,
            r->exp_rss[e], p->sigma_known ? "" : "\n");
    if (p->sigma_known) {
      fprintf(fp, ", chi2 %.6g\n", r->exp_chi2[e]);
    }
  }
  if (!r->identifiable) {
    fprintf(fp, "  warning: %s\n", r->ident_message);
  }
}

static int write_report(const char *out, const fit_problem *p, const fit_result *r,
                        const char *scene_path, const fit_inputs *in, const char *window, int ok,
                        const fit_models *ms) {
  if (out == NULL) {
    write_json(stdout, p, r, scene_path, in, window, ok, ms);
    return 0;
  }
  hb_out o;
  if (hb_out_open(&o, out) != 0) {
    return 2;
  }
  write_json(o.fp, p, r, scene_path, in, window, ok, ms);
  return hb_out_close(&o);
}

/* the plot's inputs of experiment e, in a private folder (nothing is written beside the plot):
 * its frames with their sigma (given, or the estimate) and the model at them (res: the
 * residuals of every frame at the optimum), and the fitted curve */
static int plot_inputs(fit_problem *p, const fit_result *r, const double *res, size_t e,
                       const char *frames, const char *curve) {
  const fit_data *d = p->exp[e].data;
  const double *re = res + p->exp[e].off;
  enum { NCURVE = 1000 };
  double *t = malloc(NCURVE * sizeof *t), *R = malloc(NCURVE * sizeof *R);
  int rc = t == NULL || R == NULL;
  if (rc == 0 && fit_curve_exp(p, e, r->u, NCURVE, t, R) != 0) {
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
      fprintf(o.fp, "%.17g,%.17g,%.17g,%.17g\n", d->t[i], d->R[i], s, d->R[i] + re[i] * w);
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
  free(t);
  free(R);
  return rc != 0 ? 2 : 0;
}

/* hb_fit_plot.py FRAMES CURVE OUT TITLE [FRAMES CURVE TITLE]...: one panel pair (R(t) above,
 * residuals below) per experiment */
static int plot(fit_problem *p, const fit_result *r, const char *png, const char *scene_path,
                const fit_inputs *in) {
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
  char dir[4096];
  typedef char path_t[4200];
  path_t *frames = malloc(3 * FIT_MAX_EXPERIMENTS * sizeof *frames);
  if (frames == NULL) {
    return 2;
  }
  path_t *curve = frames + FIT_MAX_EXPERIMENTS, *title = curve + FIT_MAX_EXPERIMENTS;
  snprintf(dir, sizeof dir, "%s/hyperbubble-fit-plot.XXXXXX", tmp != NULL && *tmp ? tmp : "/tmp");
  if (mkdtemp(dir) == NULL) {
    fprintf(stderr, "hyperbubble fit: cannot create a temporary folder %s\n", dir);
    free(frames);
    return 2;
  }
  double *res = malloc(p->n_points * sizeof *res);
  int rc = res == NULL ? 2 : 0;
  if (rc == 0 && fit_residuals(p, r->u, res) != 0) {
    fprintf(stderr, "hyperbubble fit: --plot: the fitted model could not be solved: %s\n",
            p->last_fail);
    rc = 2;
  }
  size_t made = 0;
  for (size_t e = 0; rc == 0 && e < p->nexp; e++) {
    snprintf(frames[e], sizeof frames[e], "%s/frames%zu.csv", dir, e);
    snprintf(curve[e], sizeof curve[e], "%s/curve%zu.csv", dir, e);
    if (p->nexp == 1) {
      snprintf(title[e], sizeof title[e], "%s", scene_path);
    } else {
      snprintf(title[e], sizeof title[e], "experiment %zu: %s (%s)", e + 1, in->file[e],
               in->scene[e] != NULL ? in->scene[e] : scene_path);
    }
    rc = plot_inputs(p, r, res, e, frames[e], curve[e]);
    made = e + 1;
  }
  free(res);
  hb_out o;
  const char *dot = strrchr(png, '.'); /* hb_cli_check_plot_path: there is one */
  if (rc == 0 && (rc = hb_out_reserve(&o, png, dot != NULL ? dot : ".png")) == 0) {
    char *args[6 + 3 * FIT_MAX_EXPERIMENTS + 1];
    size_t na = 0;
    args[na++] = (char *)py;
    args[na++] = (char *)script;
    args[na++] = frames[0];
    args[na++] = curve[0];
    args[na++] = o.tmp;
    args[na++] = title[0];
    for (size_t e = 1; e < p->nexp; e++) {
      args[na++] = frames[e];
      args[na++] = curve[e];
      args[na++] = title[e];
    }
    args[na] = NULL;
    rc = hb_out_plot(&o, "hyperbubble fit", args);
  }
  for (size_t e = 0; e < made; e++) {
    remove(frames[e]);
    remove(curve[e]);
  }
  rmdir(dir);
  free(frames);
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

/* --data FILE or FILE:SCENE: the text after the last ':' is a scene when it ends in ".toml"
 * (and FILE is not empty); otherwise the whole argument is the frames file, colons and all.
 * The rule reads only the text, never the file system, so it means the same whatever exists;
 * a frames file whose name ends in ".toml" after a colon, or a scene path with a colon, cannot
 * be named (docs/fitting.md).  0, or 2 (out of memory). */
static int split_inputs(fit_inputs *in) {
  for (size_t e = 0; e < in->n; e++) {
    const char *a = in->arg[e];
    const char *c = strrchr(a, ':');
    size_t ls = c != NULL ? strlen(c + 1) : 0;
    if (c != NULL && c > a && ls > 5 && strcmp(c + 1 + ls - 5, ".toml") == 0) {
      in->file[e] = strndup(a, (size_t)(c - a));
      in->scene[e] = strdup(c + 1);
      if (in->scene[e] == NULL) {
        return 2;
      }
    } else {
      in->file[e] = strdup(a);
    }
    if (in->file[e] == NULL) {
      fprintf(stderr, "hyperbubble fit: out of memory\n");
      return 2;
    }
  }
  return 0;
}

/* Before any work: every frames file exists and is given once, every per-experiment scene
 * loads (with the --set overrides), and no output is an input.  0, or 2 with a message. */
static int check_inputs(const fit_inputs *in, const char *scene_path, const hb_scene *scene,
                        const char *out, const char *png, int nset, char **sets) {
  struct stat st[FIT_MAX_EXPERIMENTS];
  const hb_cli_file outs[] = {{out, "-o"}, {png, "--plot"}};
  for (size_t e = 0; e < in->n; e++) {
    if (stat(in->file[e], &st[e]) != 0) {
      if (in->scene[e] == NULL && strchr(in->arg[e], ':') != NULL) {
        fprintf(stderr,
                "hyperbubble fit: --data %s: no such frames file (FILE:SCENE names a "
                "per-experiment scene only when SCENE ends in .toml)\n",
                in->arg[e]);
        return 2;
      }
      st[e].st_dev = 0; /* fit_data_read says why it cannot be read */
      st[e].st_ino = 0;
      continue;
    }
    for (size_t f = 0; f < e; f++) {
      if (st[e].st_ino != 0 && st[f].st_dev == st[e].st_dev && st[f].st_ino == st[e].st_ino) {
        fprintf(stderr,
                "hyperbubble fit: --data %s: the same frames file as --data %s (experiment "
                "%zu): an experiment given twice\n",
                in->arg[e], in->arg[f], f + 1);
        return 2;
      }
    }
  }
  hb_cli_file ins[1 + 2 * FIT_MAX_EXPERIMENTS];
  size_t nin = 0;
  ins[nin++] = (hb_cli_file){scene_path, "the scene"};
  for (size_t e = 0; e < in->n; e++) {
    ins[nin++] = (hb_cli_file){in->file[e], "--data"};
    if (in->scene[e] == NULL) {
      continue;
    }
    ins[nin++] = (hb_cli_file){in->scene[e], "a --data scene"};
    char err[1024];
    hb_scene *s = NULL;
    int rc = hb_scene_load(in->scene[e], &s, err, sizeof err);
    for (int i = 0; rc == 0 && i < nset; i++) {
      rc = hb_scene_set(s, sets[i], err, sizeof err);
    }
    if (rc != 0) {
      fprintf(stderr, "hyperbubble fit: --data %s: its scene: %s\n", in->arg[e], err);
      hb_scene_free(s);
      return 2;
    }
    rc = hb_cli_check_scene_outputs("fit", in->scene[e], s, outs, 2);
    hb_scene_free(s);
    if (rc != 0) {
      return 2;
    }
  }
  if (hb_cli_check_scene_outputs("fit", scene_path, scene, outs, 2) != 0 ||
      hb_cli_check_outputs("fit", ins, nin, outs, 2) != 0) {
    return 2;
  }
  return 0;
}

/* --models: every candidate fitted (fit_models.c); the report is the best model's by BIC with
 * the ranking added, the plot the best model's */
static int fit_with_models(const char *models, const char *scene_path, char **sets, int nset,
                           const hb_scene *scene, const fit_data *data, char **frees, int nfree,
                           int starts, fit_jacobian_kind jk, const char *out, const char *png,
                           const fit_inputs *in, const char *window) {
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
  rc = write_report(out, best->p, best->res, scene_path, in, window, ok, ms);
  if (rc == 0 && ok && png != NULL) {
    rc = plot(best->p, best->res, png, scene_path, in);
  }
  if (rc == 0 && !ok) {
    rc = 1;
  }
  fit_models_free(ms);
  free(ms);
  return rc;
}

int hb_cli_fit(int argc, char **argv) {
  const char *scene_path = NULL, *out = NULL, *window = NULL, *png = NULL;
  fit_inputs in;
  memset(&in, 0, sizeof in);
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
      if (in.n == FIT_MAX_EXPERIMENTS) {
        fprintf(stderr, "hyperbubble fit: at most %d --data experiments\n", FIT_MAX_EXPERIMENTS);
        return 2;
      }
      in.arg[in.n++] = argv[++i];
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
  if (scene_path == NULL || in.n == 0) {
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
  fit_data data[FIT_MAX_EXPERIMENTS];
  memset(data, 0, sizeof data);
  fit_problem *p = NULL;
  fit_result *res = NULL;
  rc = split_inputs(&in);
  if (rc == 0) {
    rc = check_inputs(&in, scene_path, scene, out, png, nset, sets);
  }
  char err[1024];
  for (size_t e = 0; rc == 0 && e < in.n; e++) {
    if (fit_data_read(in.file[e], &data[e], err, sizeof err) != 0) {
      fprintf(stderr, "hyperbubble fit: %s\n", err);
      rc = 2;
    } else if (window != NULL && fit_data_window(&data[e], w0, w1, window, err, sizeof err) != 0) {
      if (in.n > 1) {
        fprintf(stderr, "hyperbubble fit: --data %s: %s\n", in.file[e], err);
      } else {
        fprintf(stderr, "hyperbubble fit: %s\n", err);
      }
      rc = 2;
    }
  }
  /* --models fits one experiment (fit_models.c sets up one problem per candidate) */
  if (rc == 0 && models != NULL && (in.n > 1 || in.scene[0] != NULL)) {
    fprintf(stderr,
            "hyperbubble fit: --models with %s is not supported yet: give one --data "
            "FILE (docs/fitting.md)\n",
            in.n > 1 ? "several --data experiments" : "a per-experiment scene (--data FILE:SCENE)");
    rc = 2;
  }
  if (rc == 0 && models != NULL) {
    rc = fit_with_models(models, scene_path, sets, nset, scene, &data[0], frees, nfree, (int)starts,
                         jk, out, png, &in, window);
  } else if (rc == 0) {
    p = malloc(sizeof *p);
    res = malloc(sizeof *res);
    if (p == NULL || res == NULL) {
      fprintf(stderr, "hyperbubble fit: out of memory\n");
      rc = 2;
    }
  }
  /* the first experiment's own scene, when it has one, gives the defaults of the free keys */
  hb_scene *first = NULL;
  if (rc == 0 && models == NULL && in.scene[0] != NULL) {
    rc = hb_cli_load_scene(in.scene[0], nset, sets, &first);
    const char *m0 = rc == 0 ? hb_scene_config(first)->model->name : "";
    const char *m = hb_scene_config(scene)->model->name;
    if (rc == 0 && strcmp(m0, m) != 0) {
      fprintf(stderr,
              "hyperbubble fit: --data %s: %s: key 'medium.model': expected \"%s\" as in the "
              "main scene %s (the experiments share the material), got \"%s\"\n",
              in.file[0], in.scene[0], m, scene_path, m0);
      rc = 2;
    }
  }
  if (rc == 0 && models == NULL) {
    rc = fit_problem_init(p, in.scene[0] != NULL ? in.scene[0] : scene_path, sets, nset, &data[0],
                          err, sizeof err);
    if (rc == 0 && in.n > 1) {
      p->exp[0].data_path = in.file[0];
    }
    for (size_t e = 1; rc == 0 && e < in.n; e++) {
      rc = fit_add_experiment(p, in.scene[e] != NULL ? in.scene[e] : scene_path, in.file[e],
                              &data[e], err, sizeof err);
    }
    for (int i = 0; rc == 0 && i < nfree; i++) {
      rc = fit_add_key(p, first != NULL ? first : scene, frees[i], err, sizeof err);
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
      rc = write_report(out, p, res, scene_path, &in, window, ok, NULL);
      if (rc == 0 && ok && png != NULL) {
        rc = plot(p, res, png, scene_path, &in);
      }
      if (rc == 0 && !ok) {
        rc = 1;
      }
    }
  }
  free(p);
  free(res);
  hb_scene_free(first);
  for (size_t e = 0; e < in.n; e++) {
    fit_data_free(&data[e]);
    free(in.file[e]);
    free(in.scene[e]);
  }
  hb_scene_free(scene);
  return rc;
}
