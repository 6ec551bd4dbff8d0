/* cli_tools.h — where the CLI finds its build-time tooling: the derive/ package that
 * `verify` and `compile` run, and the headers and libraries the generated C is built with.
 *
 * The source and build trees are used when they are still there (the paths baked in at
 * configure time exist and HB_IGNORE_BUILD_TREE is unset, empty or "0"); otherwise the
 * installation, found relative to the executable (/proc/self/exe): BINDIR/../share/hyperbubble/
 * python (derive/), BINDIR/../include/hyperbubble/compile (headers) and the installed
 * libhyperbubble.a (docs/design.md, "Installation"). */
#ifndef HB_CLI_TOOLS_H
#define HB_CLI_TOOLS_H

#include <limits.h>
#include <stddef.h>

typedef struct hb_cli_tools {
  int build_tree;             /* 1: source/build tree, 0: the installation */
  char pythonpath[PATH_MAX];  /* the directory holding derive/ */
  char include_dir[PATH_MAX]; /* installation only: headers of the generated C */
  char library[PATH_MAX];     /* installation only: libhyperbubble.a */
} hb_cli_tools;

/* Fill *t.  Returns 0, or -1 with a message in err when neither the trees nor an
 * installation next to the executable hold derive/. */
int hb_cli_tools_find(hb_cli_tools *t, char *err, size_t errlen);

/* Put t->pythonpath in front of PYTHONPATH, so that the project's derive/ is the one imported
 * whatever the caller's PYTHONPATH holds.  Returns 0 or -1 (out of memory). */
int hb_cli_tools_pythonpath(const hb_cli_tools *t);

/* 1 if `method` is a stepper that `hyperbubble compile` can build in (the src/rk pairs:
 * dopri5, tsit5, vern65, dop853), else 0.  Shared by compile and the sweep's kernels. */
int hb_cli_compiled_method(const char *method);

#endif
