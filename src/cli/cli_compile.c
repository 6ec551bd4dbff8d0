/* cli_compile.c — `hyperbubble compile SCENE.toml -o NAME`: a specialised solver for one scene.
 *
 * The runtime loads and validates the scene; its dimensionless groups (hb_compile.h, computed
 * by the runtime's own hb_rhs_setup) and the model are written to NAME.scene.json;
 * `python3 -m derive.scene_rhs` turns that into NAME.c (the scene's RHS, constants folded,
 * + src/specialise/hb_compile_driver.h); the C compiler found at configure time builds NAME against
 * libhyperbubble (scene loading, validation, output).  derive/, the headers and the library
 * are the source and build trees', or the installation's (cli_tools.h).  docs/design.md,
 * "Specialised solvers". */
#define _XOPEN_SOURCE 700
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli_output.h"
#include "cli_spawn.h"
#include "cli_tools.h"
#include "hb_compile.h"
#include "kernel_key.h"
#include "hb_json.h"
#include "hyperbubble.h"

#ifndef HB_PYTHON_EXE
#define HB_PYTHON_EXE "python3"
#endif
#ifndef HB_COMPILE_CC
#define HB_COMPILE_CC "cc"
#endif
#ifndef HB_COMPILE_CFLAGS
#define HB_COMPILE_CFLAGS "-O3 -std=c11"
#endif
#ifndef HB_COMPILE_INCLUDES
#define HB_COMPILE_INCLUDES ""
#endif
#ifndef HB_KERNEL_CFLAGS
#define HB_KERNEL_CFLAGS                                                                           \
  "-DHBS_KERNEL -fPIC -shared -fopenmp-simd -fno-trapping-math -fno-math-errno"
#endif
/* A kernel runs one stepper, the one it was compiled for: -DHBS_ONLY=I (its index in
 * HB_RK_METHOD_NAMES) instantiates only that one (hb_compile_driver.h), a third of the
 * compile time of all four.  Writes "" for a name not in the list. */
static void kernel_only_flag(const char *method, char *buf, size_t len) {
  static const char *const names[] = {"dopri5", "tsit5", "vern65", "dop853"};
  buf[0] = '\0';
  for (size_t i = 0; method != NULL && i < sizeof names / sizeof names[0]; i++)
    if (strcmp(method, names[i]) == 0)
      snprintf(buf, len, "-DHBS_ONLY=%zu", i);
}

#ifndef HB_COMPILE_MAIN
#define HB_COMPILE_MAIN "solver_main.c"
#endif
#ifndef HB_COMPILE_LIBS
#define HB_COMPILE_LIBS "-lhyperbubble -lgsl -lgslcblas -ltomlplusplus -lstdc++ -lm"
#endif
#ifndef HB_INSTALL_LIBS /* after the installed libhyperbubble.a */
#define HB_INSTALL_LIBS "-lgsl -lgslcblas -ltomlplusplus -lstdc++ -lm"
#endif

int hb_cli_compile(int argc, char **argv);
int hb_compile_kernel(const char *scene_path, char **sets, int nset, const char *free_keys,
                      const char *method, char *so_path, size_t so_len, int *cached);

static void compile_help(FILE *fp) {
  fprintf(fp,
          "usage: hyperbubble compile SCENE.toml -o NAME [--free KEY1,KEY2] [--method M]\n"
          "                           [--set K=V ...] [--emit-c FILE.c]\n\n"
          "Writes a standalone solver NAME for this scene: the right-hand side with the scene's\n"
          "constants folded and vanishing terms dropped, inlined into a fixed-size stepper.\n"
          "NAME [SCENE.toml] [--set K=V] [--summary F] [--repeat N] [--method M] then writes\n"
          "the summary JSON of `hyperbubble run`.  Options:\n"
          "  --free K1,K2   keys that stay run-time values (e.g. forcing.frequency,\n"
          "                 medium.parameters.shear_modulus), so that a sweep compiles once\n"
          "  --method M     default stepper of NAME: dopri5 tsit5 vern65 dop853 (default: the\n"
          "                 scene's solve.method if it is one of them, else dop853); a thermal\n"
          "                 scene: any method `run` takes for it (default: its solve.method)\n"
          "  --kernel       NAME is a shared object for `hyperbubble sweep` (hb_kernel.h)\n"
          "                 instead of an executable; sweeps build and cache these themselves\n"
          "  --emit-c FILE  only write the generated C (for hyperbubble_add_solver in CMake)\n"
          "  --emit-json F  only write the resolved scene (input of derive/scene_rhs.py)\n");
}

static void json_double(FILE *fp, double x) {
  if (isfinite(x))
    fprintf(fp, "%.17g", x);
  else
    fprintf(fp, "null"); /* only L_max = +inf */
}

static int write_scene_json(const char *path, const char *scene_abs, const hb_config *cfg,
                            const char *free_keys, const char *method, char **sets, int nset) {
  static const char *const ftypes[] = {"constant", "step",        "harmonic",
                                       "gaussian", "histotripsy", "table"};
  static const char *const gnames[] = HB_CS_GROUP_NAMES;
  double g[HB_CS_N_GROUPS];
  hb_cs_groups(cfg, g);
  int zero = 1;
  const double Ls[] = {0.3, 0.7, 1.5, 2.0, 3.7};
  for (size_t i = 0; i < sizeof Ls / sizeof Ls[0]; i++) {
    hb_elastic el = {0.0, 0.0, 0.0};
    if (Ls[i] > g[HB_CS_L_MIN] && Ls[i] < g[HB_CS_L_MAX]) {
      cfg->model->elastic(Ls[i], cfg->params, &el);
      zero = zero && el.E == 0.0 && el.dE_dL == 0.0;
    }
  }
  FILE *fp = fopen(path, "w");
  if (fp == NULL)
    return -1;
  /* every string through hb_json_write_string: the scene's path, --free and --set are the
   * user's and may hold quotes, backslashes or control characters */
  fprintf(fp, "{\n  \"scene\": ");
  hb_json_write_string(fp, scene_abs);
  fprintf(fp, ",\n  \"model\": ");
  hb_json_write_string(fp, cfg->model->name);
  fprintf(fp, ",\n  \"equation\": ");
  hb_json_write_string(fp,
                       cfg->equation == HB_EQ_KELLER_MIKSIS ? "keller_miksis" : "rayleigh_plesset");
  fprintf(fp, ",\n  \"forcing\": ");
  hb_json_write_string(fp, ftypes[cfg->forcing]);
  fprintf(fp, ",\n  \"method\": ");
  hb_json_write_string(fp, method);
  fprintf(fp, ",\n");
  if (cfg->thermal) /* only then: every other scene's JSON (a sweep kernel's cache key) as before */
    fprintf(fp, "  \"thermal\": true,\n");
  fprintf(fp, "  \"elastic_zero\": %s,\n  \"params\": [", zero ? "true" : "false");
  for (int i = 0; i < cfg->model->n_params; i++) {
    fprintf(fp, "%s", i ? ", " : "");
    json_double(fp, cfg->params[i]);
  }
  fprintf(fp, "],\n  \"param_names\": [");
  for (int i = 0; i < cfg->model->n_params; i++) {
    fprintf(fp, "%s", i ? ", " : "");
    hb_json_write_string(fp, cfg->model->params[i].name);
  }
  fprintf(fp, "],\n  \"free\": [");
  int nf = 0;
  if (free_keys != NULL) {
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", free_keys);
    for (char *tok = strtok(buf, ","); tok != NULL; tok = strtok(NULL, ",")) {
      fprintf(fp, "%s", nf++ ? ", " : "");
      hb_json_write_string(fp, tok);
    }
  }
  fprintf(fp, "],\n  \"sets\": [");
  for (int i = 0; i < nset; i++) {
    fprintf(fp, "%s", i ? ", " : "");
    hb_json_write_string(fp, sets[i]);
  }
  fprintf(fp, "],\n  \"groups\": {");
  for (int i = 0; i < HB_CS_N_GROUPS; i++) {
    fprintf(fp, "%s\n    \"%s\": ", i ? "," : "", gnames[i]);
    json_double(fp, g[i]);
  }
  fprintf(fp, "\n  }\n}\n");
  int bad = ferror(fp) != 0;
  return fclose(fp) == 0 && !bad ? 0 : -1;
}

/* The generated C's include flags, the program's other source (solver_main.c) and the link
 * line: the build tree's (HB_COMPILE_INCLUDES, HB_COMPILE_MAIN, HB_COMPILE_LIBS) or the
 * installation's; PYTHONPATH then finds the matching derive/. */
static int tool_flags(hb_argv *inc, hb_argv *main_src, hb_argv *libs, char *derive_dir,
                      size_t derive_len) {
  hb_cli_tools t;
  char err[2 * PATH_MAX + 128];
  if (hb_cli_tools_find(&t, err, sizeof err) != 0) {
    fprintf(stderr, "hyperbubble compile: %s\n", err);
    return -1;
  }
  if (t.build_tree) { /* configure-time flags: blank-separated words */
    hb_argv_add_words(inc, HB_COMPILE_INCLUDES);
    hb_argv_add(main_src, HB_COMPILE_MAIN);
    hb_argv_add_words(libs, HB_COMPILE_LIBS);
  } else { /* the installation's paths: one argument each, whatever they hold */
    char flag[PATH_MAX + 4];
    snprintf(flag, sizeof flag, "-I%s", t.include_dir);
    hb_argv_add(inc, flag);
    char main_path[PATH_MAX + 16];
    snprintf(main_path, sizeof main_path, "%s/solver_main.c", t.include_dir);
    hb_argv_add(main_src, main_path);
    hb_argv_add(libs, t.library);
    hb_argv_add_words(libs, HB_INSTALL_LIBS);
  }
  if (hb_cli_tools_pythonpath(&t) != 0) {
    fprintf(stderr, "hyperbubble compile: cannot set PYTHONPATH\n");
    return -1;
  }
  if (derive_dir != NULL)
    snprintf(derive_dir, derive_len, "%s/derive", t.pythonpath);
  return 0;
}

/* Run one step of the build (no shell: cli_spawn.h).  0, 2 with "what: COMMAND" on stderr,
 * or 128 + SIG when interrupted (the partial outputs removed). */
static int run_step(const hb_argv *cmd, const char *const *partial, const char *what) {
  int rc = hb_cli_spawn(cmd, partial);
  if (rc > 128) {
    fprintf(stderr, "hyperbubble compile: interrupted\n");
    return rc;
  }
  if (rc != 0) {
    char text[8 * PATH_MAX];
    hb_argv_text(cmd, text, sizeof text);
    fprintf(stderr, "hyperbubble compile: %s: %s\n", what, text);
    return 2;
  }
  return 0;
}

/* Resolve the scene, write its JSON, generate C (python3 -m derive.scene_rhs) and, unless only
 * the C is wanted (emit_c), compile it: an executable, or with `kernel` a sweep kernel
 * (hb_kernel.h: -DHBS_KERNEL -fPIC -shared, libhyperbubble's symbols from the host). */
static int compile_scene(const char *scene_path, char **sets, int nset, const char *free_keys,
                         const char *method, const char *out, const char *emit,
                         const char *emit_json, int kernel) {
  hb_scene *scene = NULL;
  char err[1024];
  if (hb_scene_load(scene_path, &scene, err, sizeof err) != 0) {
    fprintf(stderr, "hyperbubble: %s\n", err);
    return 2;
  }
  for (int i = 0; i < nset; i++) {
    if (hb_scene_set(scene, sets[i], err, sizeof err) != 0) {
      fprintf(stderr, "hyperbubble: %s\n", err);
      hb_scene_free(scene);
      return 2;
    }
  }
  const hb_config *cfg = hb_scene_config(scene);
  /* a thermal scene: the specialised wall equation in the library's solver and stepper
   * (docs/thermal.md, "Compiled solvers"); no sweep kernel, no explicit fixed-size stepper */
  if (cfg->thermal && kernel) {
    fprintf(stderr,
            "hyperbubble compile: %s: --kernel: key 'thermal.gas': \"heat_transfer\" has no "
            "sweep kernel (docs/thermal.md); a sweep runs each point in the library's solver\n",
            scene_path);
    hb_scene_free(scene);
    return 2;
  }
  if (method == NULL)
    method = cfg->thermal || hb_cli_compiled_method(cfg->method) ? cfg->method : "dop853";
  if (cfg->thermal && method != cfg->method) {
    /* the library validates it for a thermal scene, with the scene's file and the key */
    char set[64], serr[1024];
    snprintf(set, sizeof set, "solve.method=%s", method);
    hb_solver *probe = NULL;
    if (strlen(method) > 32 || hb_scene_set(scene, set, serr, sizeof serr) != 0 ||
        hb_solver_alloc(scene, 0u, &probe, serr, sizeof serr) != 0) {
      if (strlen(method) > 32)
        fprintf(stderr, "hyperbubble compile: %s: --method: not a method\n", scene_path);
      else
        fprintf(stderr, "hyperbubble compile: --method %s: %s\n", method, serr);
      hb_scene_free(scene);
      return 2;
    }
    hb_solver_free(probe);
  }
  if (!cfg->thermal && !hb_cli_compiled_method(method)) {
    fprintf(stderr, "hyperbubble compile: --method must be dopri5, tsit5, vern65 or dop853\n");
    hb_scene_free(scene);
    return 2;
  }
  char scene_abs[PATH_MAX];
  if (realpath(scene_path, scene_abs) == NULL)
    snprintf(scene_abs, sizeof scene_abs, "%s", scene_path);
  char cpath[PATH_MAX], jpath[PATH_MAX];
  /* the C and JSON files are positional arguments of cc and python3: "./" keeps a name such
   * as -fplugin=x from being read as an option */
  const char *name = emit != NULL ? emit : out != NULL ? out : "";
  const char *dot = name[0] == '-' ? "./" : "";
  if (emit != NULL)
    snprintf(cpath, sizeof cpath, "%s%s", dot, emit);
  else
    snprintf(cpath, sizeof cpath, "%s%s.c", dot, name);
  if (emit_json != NULL)
    snprintf(jpath, sizeof jpath, "%s", emit_json);
  else
    snprintf(jpath, sizeof jpath, "%s%s.scene.json", dot, name);
  /* none of the files written (NAME, NAME.c, NAME.scene.json) may be the scene or its table */
  const hb_cli_file outs[] = {
      {out, "-o"},
      {emit_json != NULL ? NULL : cpath, emit ? "--emit-c" : "the generated C"},
      {jpath, emit_json ? "--emit-json" : "the scene JSON"}};
  int rc = hb_cli_check_scene_outputs("compile", scene_path, scene, outs, 3) != 0 ? 2 : 0;
  if (rc == 0 && write_scene_json(jpath, scene_abs, cfg, free_keys, method, sets, nset) != 0) {
    fprintf(stderr, "hyperbubble compile: cannot write %s: %s\n", jpath, strerror(errno));
    rc = 2;
  }
  hb_scene_free(scene);
  if (rc != 0 || emit_json != NULL)
    return rc;
  hb_argv inc = {0}, main_src = {0}, libs = {0}, cmd = {0};
  rc = tool_flags(&inc, &main_src, &libs, NULL, 0) != 0 ? 2 : 0;
  const char *py = getenv("HB_PYTHON");
  hb_argv_add_words(&cmd, py && *py ? py : HB_PYTHON_EXE);
  /* -P: the working directory is not put on sys.path (python3 -m would put it first), so the
   * project's derive/ runs, never a derive/ package that happens to lie there */
  hb_argv_add(&cmd, "-P");
  hb_argv_add(&cmd, "-m");
  hb_argv_add(&cmd, "derive.scene_rhs");
  hb_argv_add(&cmd, jpath);
  hb_argv_add(&cmd, "-o");
  hb_argv_add(&cmd, cpath);
  /* what an interruption leaves half-written: the step's output */
  const char *gen_partial[] = {cpath, NULL}, *cc_partial[] = {out, NULL};
  if (rc == 0)
    rc = run_step(&cmd, gen_partial, "code generation failed");
  if (rc == 0 && emit == NULL) {
    const char *cc = getenv("CC");
    hb_argv_free(&cmd);
    hb_argv_add_words(&cmd, cc && *cc ? cc : HB_COMPILE_CC);
    hb_argv_add_words(&cmd, HB_COMPILE_CFLAGS);
    if (kernel) {
      char only[32];
      hb_argv_add_words(&cmd, HB_KERNEL_CFLAGS);
      kernel_only_flag(method, only, sizeof only);
      if (only[0])
        hb_argv_add(&cmd, only);
    }
    for (size_t i = 0; i < inc.n; i++)
      hb_argv_add(&cmd, inc.v[i]);
    hb_argv_add(&cmd, cpath);
    for (size_t i = 0; !kernel && i < main_src.n; i++)
      hb_argv_add(&cmd, main_src.v[i]);
    hb_argv_add(&cmd, "-o");
    hb_argv_add(&cmd, out);
    for (size_t i = 0; !kernel && i < libs.n; i++)
      hb_argv_add(&cmd, libs.v[i]);
    rc = run_step(&cmd, cc_partial, "compiling failed");
  }
  hb_argv_free(&cmd);
  hb_argv_free(&inc);
  hb_argv_free(&main_src);
  hb_argv_free(&libs);
  return rc;
}

int hb_cli_compile(int argc, char **argv) {
  const char *scene_path = NULL, *out = NULL, *free_keys = NULL, *method = NULL, *emit = NULL;
  const char *emit_json = NULL;
  char *sets[64];
  int nset = 0, kernel = 0;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    const int more = i + 1 < argc;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      compile_help(stdout);
      return 0;
    } else if (strcmp(a, "-o") == 0 && more) {
      out = argv[++i];
    } else if (strcmp(a, "--free") == 0 && more) {
      free_keys = argv[++i];
    } else if (strcmp(a, "--method") == 0 && more) {
      method = argv[++i];
    } else if (strcmp(a, "--emit-c") == 0 && more) {
      emit = argv[++i];
    } else if (strcmp(a, "--emit-json") == 0 && more) {
      emit_json = argv[++i];
    } else if (strcmp(a, "--kernel") == 0) {
      kernel = 1;
    } else if (strcmp(a, "--set") == 0 && more && nset < 64) {
      sets[nset++] = argv[++i];
    } else if (a[0] == '-' || scene_path != NULL) {
      fprintf(stderr, "hyperbubble compile: unexpected argument: %s\n", a);
      compile_help(stderr);
      return 2;
    } else {
      scene_path = a;
    }
  }
  if (scene_path == NULL || (out == NULL && emit == NULL && emit_json == NULL)) {
    compile_help(stderr);
    return 2;
  }
  return compile_scene(scene_path, sets, nset, free_keys, method, out, emit, emit_json, kernel);
}

/* ------------------------------------------------------------ cached sweep kernels */

static int mkdir_p(const char *path) {
  char buf[PATH_MAX];
  snprintf(buf, sizeof buf, "%s", path);
  for (char *p = buf + 1; *p; p++) {
    if (*p == '/') {
      *p = '\0';
      if (mkdir(buf, 0755) != 0 && errno != EEXIST)
        return -1;
      *p = '/';
    }
  }
  return mkdir(buf, 0755) != 0 && errno != EEXIST ? -1 : 0;
}

static void kernel_cache_dir(char *out, size_t n) {
  const char *e = getenv("HB_KERNEL_CACHE"), *x = getenv("XDG_CACHE_HOME"), *h = getenv("HOME");
  if (e != NULL && *e)
    snprintf(out, n, "%s", e);
  else if (x != NULL && *x)
    snprintf(out, n, "%s/hyperbubble/kernels", x);
  else if (h != NULL && *h)
    snprintf(out, n, "%s/.cache/hyperbubble/kernels", h);
  else
    snprintf(out, n, "/tmp/hyperbubble-kernels-%ld", (long)getuid());
}

static void rm_tree_shallow(const char *dir) {
  static const char *const files[] = {"k.c", "k.c.scene.json", "k.i", "k.so"};
  char p[2 * PATH_MAX + 64];
  for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
    snprintf(p, sizeof p, "%s/%s", dir, files[i]);
    remove(p);
  }
  rmdir(dir);
}

int hb_compile_kernel(const char *scene_path, char **sets, int nset, const char *free_keys,
                      const char *method, char *so_path, size_t so_len, int *cached) {
  char dir[PATH_MAX], tmp[PATH_MAX + 32];
  kernel_cache_dir(dir, sizeof dir);
  *cached = 0;
  if (mkdir_p(dir) != 0) {
    fprintf(stderr, "hyperbubble: cannot create the kernel cache %s: %s\n", dir, strerror(errno));
    return 2;
  }
  snprintf(tmp, sizeof tmp, "%s/tmp.XXXXXX", dir);
  if (mkdtemp(tmp) == NULL) {
    fprintf(stderr, "hyperbubble: cannot write in the kernel cache %s: %s\n", dir, strerror(errno));
    return 2;
  }
  char cpath[PATH_MAX + 64], jpath[PATH_MAX + 64], opath[PATH_MAX + 64];
  snprintf(cpath, sizeof cpath, "%s/k.c", tmp);
  snprintf(jpath, sizeof jpath, "%s/k.c.scene.json", tmp);
  snprintf(opath, sizeof opath, "%s/k.so", tmp);
  /* the resolved scene only (no Python yet): with the tools it is the cache key */
  int rc = compile_scene(scene_path, sets, nset, free_keys, method, NULL, cpath, jpath, 1);
  hb_argv inc = {0}, main_src = {0}, libs = {0}, flags = {0}, cmd = {0};
  char derive_dir[PATH_MAX + 16] = "";
  if (rc == 0 && tool_flags(&inc, &main_src, &libs, derive_dir, sizeof derive_dir) != 0)
    rc = 2;
  const char *cc = getenv("CC");
  hb_argv_add_words(&flags, cc && *cc ? cc : HB_COMPILE_CC);
  hb_argv_add_words(&flags, HB_COMPILE_CFLAGS);
  hb_argv_add_words(&flags, HB_KERNEL_CFLAGS);
  char only[32];
  kernel_only_flag(method, only, sizeof only);
  if (only[0])
    hb_argv_add(&flags, only);
  for (size_t i = 0; i < inc.n; i++)
    hb_argv_add(&flags, inc.v[i]);
  hb_argv py = {0};
  const char *pyenv = getenv("HB_PYTHON");
  hb_argv_add_words(&py, pyenv && *pyenv ? pyenv : HB_PYTHON_EXE);
  char key[25];
  if (rc == 0 && (flags.oom || py.n == 0 ||
                  hb_kernel_cache_key(jpath, &flags, derive_dir, py.v[0], key) != 0)) {
    fprintf(stderr, "hyperbubble compile: out of memory for the sweep kernel's cache key\n");
    rc = 2;
  }
  hb_argv_free(&py);
  const char *opartial[] = {opath, NULL};
  if (rc == 0) {
    snprintf(so_path, so_len, "%s/%s.so", dir, key);
    if (access(so_path, R_OK) == 0) {
      *cached = 1; /* a hit: no Python, no preprocessor, no compiler */
    } else {
      rc = compile_scene(scene_path, sets, nset, free_keys, method, NULL, cpath, NULL, 1);
      for (size_t i = 0; rc == 0 && i < flags.n; i++)
        hb_argv_add(&cmd, flags.v[i]);
      if (rc == 0) {
        hb_argv_add(&cmd, cpath);
        hb_argv_add(&cmd, "-o");
        hb_argv_add(&cmd, opath);
        rc = run_step(&cmd, opartial, "compiling the sweep kernel failed");
      }
      if (rc == 0 && rename(opath, so_path) != 0) {
        fprintf(stderr, "hyperbubble compile: cannot move the sweep kernel to %s: %s\n", so_path,
                strerror(errno));
        rc = 2;
      }
    }
  }
  hb_argv_free(&cmd);
  hb_argv_free(&flags);
  hb_argv_free(&inc);
  hb_argv_free(&libs);
  hb_argv_free(&main_src);
  rm_tree_shallow(tmp);
  return rc;
}
