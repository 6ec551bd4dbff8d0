/* cli_main.c — `hyperbubble` entry point: a table of subcommands.  The CLI is the
 * only part of hyperbubble that prints. */
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "cli.h"
#include "cli_output.h"
#include "hyperbubble.h"

#ifdef HB_CLI_HAVE_COMPILE
int hb_cli_compile(int argc, char **argv); /* cli_compile.c */
#endif

typedef struct command {
  const char *name;
  int (*fn)(int argc, char **argv);
  const char *summary;
} command;

static const command COMMANDS[] = {
    {"run", hb_cli_run, "solve a scene: summary JSON, series CSV, profiles, plot"},
    {"analyze", hb_cli_analyze, "closed-form analysis of a scene (frequencies, equilibria)"},
    {"fit", hb_cli_fit, "fit scene keys to a measured radius history (rheometry)"},
    {"sweep", hb_cli_sweep, "solve a scene over a grid of key values: CSV map, resume, plot"},
#ifdef HB_CLI_HAVE_MODELS
    {"models", hb_cli_models, "list the registered constitutive models"},
    {"elastic", hb_cli_elastic, "tabulate a model's elastic term E(R/R0)"},
    {"verify", hb_cli_verify, "derive and check a model spec file (no build needed)"},
#endif
#ifdef HB_CLI_HAVE_COMPILE
    {"compile", hb_cli_compile, "write a standalone solver specialised for a scene"},
#endif
};

static void usage(FILE *fp) {
  fprintf(fp, "usage: hyperbubble COMMAND [ARGS]   (hyperbubble COMMAND --help)\n\ncommands:\n");
  for (size_t i = 0; i < sizeof COMMANDS / sizeof COMMANDS[0]; i++) {
    fprintf(fp, "  %-9s %s\n", COMMANDS[i].name, COMMANDS[i].summary);
  }
  fprintf(fp, "\nhyperbubble %s\n", hb_version());
}

int hb_cli_load_scene(const char *path, int nset, char **sets, hb_scene **out) {
  char err[1024];
  int rc = hb_scene_load(path, out, err, sizeof err);
  if (rc != 0) {
    fprintf(stderr, "hyperbubble: %s\n", err);
    return 2;
  }
  for (int i = 0; i < nset; i++) {
    rc = hb_scene_set(*out, sets[i], err, sizeof err);
    if (rc != 0) {
      fprintf(stderr, "hyperbubble: %s\n", err);
      hb_scene_free(*out);
      *out = NULL;
      return 2;
    }
  }
  return 0;
}

static int dispatch(int argc, char **argv) {
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 ||
      strcmp(argv[1], "help") == 0) {
    usage(stdout);
    return 0;
  }
  if (strcmp(argv[1], "--version") == 0) {
    printf("hyperbubble %s\n", hb_version());
    return 0;
  }
  for (size_t i = 0; i < sizeof COMMANDS / sizeof COMMANDS[0]; i++) {
    if (strcmp(argv[1], COMMANDS[i].name) == 0) {
      return COMMANDS[i].fn(argc - 1, argv + 1);
    }
  }
  fprintf(stderr, "hyperbubble: unknown command '%s'\n", argv[1]);
  usage(stderr);
  return 2;
}

int main(int argc, char **argv) {
  /* the process is ours: GSL reports errors by return codes, never abort() */
  gsl_set_error_handler_off();
  /* what a command printed is only written once stdout is flushed: a full disk or a closed
   * pipe must not pass for success */
  return hb_out_finish_stdout(dispatch(argc, argv));
}
