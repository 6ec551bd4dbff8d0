/* cli_tools.c — the build-time tooling of `compile`, `sweep` and `verify`: in the build tree
 * or in the installation (cli_tools.h).  The paths come from CMake (src/lib/lib.cmake,
 * cmake/hyperbubble_solver.cmake). */
#define _XOPEN_SOURCE 700
#include "cli_tools.h"
#include "hb_rk.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef HB_DERIVE_PATH /* the source tree (holds derive/) */
#define HB_DERIVE_PATH ""
#endif
#ifndef HB_BUILD_TREE_LIB /* the build tree's libhyperbubble.a ("" when not compiling) */
#define HB_BUILD_TREE_LIB ""
#endif
#ifndef HB_REL_PYTHONDIR /* from the installed executable's directory */
#define HB_REL_PYTHONDIR "../share/hyperbubble/python"
#endif
#ifndef HB_REL_COMPILE_INCDIR
#define HB_REL_COMPILE_INCDIR "../include/hyperbubble/compile"
#endif
#ifndef HB_REL_LIBRARY
#define HB_REL_LIBRARY "../lib/libhyperbubble.a"
#endif

static int readable(const char *dir, const char *file) {
  char p[2 * PATH_MAX];
  snprintf(p, sizeof p, "%s%s%s", dir, *file ? "/" : "", file);
  return access(p, R_OK) == 0;
}

static int build_tree_ignored(void) {
  const char *e = getenv("HB_IGNORE_BUILD_TREE");
  return e != NULL && *e && strcmp(e, "0") != 0;
}

static int build_tree_present(void) {
  return HB_DERIVE_PATH[0] != '\0' && readable(HB_DERIVE_PATH, "derive/__init__.py") &&
         (HB_BUILD_TREE_LIB[0] == '\0' || readable(HB_BUILD_TREE_LIB, ""));
}

/* dir/rel (PATH_MAX bytes at out), resolved when it exists, so that messages and the kernel
 * cache key are plain paths */
static void join(char *out, const char *dir, const char *rel) {
  char p[PATH_MAX];
  size_t nd = strlen(dir), nr = strlen(rel);
  if (nd + nr + 2 > sizeof p) {
    out[0] = '\0'; /* too long: found nowhere */
    return;
  }
  memcpy(p, dir, nd);
  p[nd] = '/';
  memcpy(p + nd + 1, rel, nr + 1);
  if (realpath(p, out) == NULL) {
    memcpy(out, p, nd + nr + 2);
  }
}

int hb_cli_tools_find(hb_cli_tools *t, char *err, size_t errlen) {
  memset(t, 0, sizeof *t);
  if (!build_tree_ignored() && build_tree_present()) {
    t->build_tree = 1;
    snprintf(t->pythonpath, sizeof t->pythonpath, "%s", HB_DERIVE_PATH);
    return 0;
  }
  char exe[PATH_MAX];
  ssize_t k = readlink("/proc/self/exe", exe, sizeof exe - 1);
  char *slash = NULL;
  if (k > 0) {
    exe[k] = '\0';
    slash = strrchr(exe, '/');
  }
  if (slash == NULL) {
    snprintf(err, errlen, "cannot read /proc/self/exe to locate the installation");
    return -1;
  }
  *slash = '\0';
  join(t->pythonpath, exe, HB_REL_PYTHONDIR);
  join(t->include_dir, exe, HB_REL_COMPILE_INCDIR);
  join(t->library, exe, HB_REL_LIBRARY);
  if (!readable(t->pythonpath, "derive/__init__.py")) {
    snprintf(err, errlen, "no derive/ package: %s, and the installation has none in %s",
             build_tree_ignored() ? "HB_IGNORE_BUILD_TREE is set" : "the build tree is gone",
             t->pythonpath);
    return -1;
  }
  return 0;
}

int hb_cli_tools_pythonpath(const hb_cli_tools *t) {
  const char *old = getenv("PYTHONPATH");
  if (old == NULL || *old == '\0') {
    return setenv("PYTHONPATH", t->pythonpath, 1);
  }
  size_t np = strlen(t->pythonpath);
  if (strncmp(old, t->pythonpath, np) == 0 && (old[np] == ':' || !old[np])) {
    return 0; /* already first */
  }
  size_t n = np + strlen(old) + 2;
  char *v = malloc(n);
  if (v == NULL) {
    return -1;
  }
  snprintf(v, n, "%s:%s", t->pythonpath, old);
  int rc = setenv("PYTHONPATH", v, 1);
  free(v);
  return rc;
}

int hb_cli_compiled_method(const char *method) {
  return hb_rk_method_find(method) != NULL; /* specialised solvers have every src/rk method */
}
