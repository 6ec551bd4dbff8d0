/* cli.h — subcommands of the `hyperbubble` executable (dispatch table in cli_main.c).
 * Each takes the arguments after the subcommand name (argv[0] is the subcommand)
 * and returns the process exit status: 0 ok, 1 the run failed (outputs still
 * written), 2 usage or input error. */
#ifndef HB_CLI_H
#define HB_CLI_H

#include "hyperbubble.h"

int hb_cli_run(int argc, char **argv);     /* cli_run.c */
int hb_cli_analyze(int argc, char **argv); /* cli_analyze.c */
int hb_cli_models(int argc, char **argv);  /* cli_models.c (registry listing) */
int hb_cli_elastic(int argc, char **argv); /* cli_models.c (E(L) table of a model) */
int hb_cli_verify(int argc, char **argv);  /* cli_models.c (python3 -m derive verify) */
int hb_cli_sweep(int argc, char **argv);   /* cli_sweep.c (parameter sweeps, maps) */
int hb_cli_fit(int argc, char **argv);     /* cli_fit.c (least-squares fit to frames) */

/* Shared helpers (cli_main.c). */
int hb_cli_load_scene(const char *path, int nset, char **sets, hb_scene **out);

#endif
