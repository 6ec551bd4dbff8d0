/* cli_sweep_kernel.c — a sweep's compiled kernel: decide, build (cached), load.
 *
 * `hyperbubble sweep` compiles the scene once with the varied keys left free (`compile
 * --free`) into a shared object (hb_kernel.h), cached under HB_KERNEL_CACHE,
 * $XDG_CACHE_HOME/hyperbubble/kernels or ~/.cache/hyperbubble/kernels and keyed by its inputs
 * (kernel_key.h), and solves every point with it.  It falls back to the generic runtime,
 * with a line on stderr saying why, when the scene has no kernel: a stepper that is not one of
 * src/rk (an implicit GSL method), a varied key that is not a run-time value (bubble.radius,
 * medium.model, ...), or no compiler.  rk8pd, the runtime's default, is compiled as dop853
 * (both explicit 8th-order pairs; docs/performance.md).  docs/design.md, "Sweeps". */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

#include "cli_sweep_kernel.h"
#include "cli_tools.h"

#ifdef HB_CLI_HAVE_COMPILE
int hb_compile_kernel(const char *scene_path, char **sets, int nset, const char *free_keys,
                      const char *method, char *so_path, size_t so_len, int *cached);

/* Keys the compiled solver reads at run time anyway (not --free; scene_rhs.py refuses them). */
static int runtime_key(const char *k) {
  return strncmp(k, "solve.", 6) == 0 || strncmp(k, "output.", 7) == 0 ||
         strncmp(k, "bubble.initial_", 15) == 0;
}
#endif

int sweep_kernel_open(sweep_grid *sw, void **handle, char *why, size_t whylen) {
  *handle = NULL;
#ifndef HB_CLI_HAVE_COMPILE
  (void)sw;
  snprintf(why, whylen, "this build has no `hyperbubble compile`");
  return 1;
#else
  if (!sw->solve) {
    snprintf(why, whylen, "the measures need no solve");
    return 1;
  }
  hb_scene *scene = NULL;
  char err[1024];
  int rc = hb_scene_load(sw->scene_path, &scene, err, sizeof err);
  for (size_t i = 0; rc == HB_OK && i < sw->nset; i++) {
    rc = hb_scene_set(scene, sw->sets[i], err, sizeof err);
  }
  if (rc != HB_OK) {
    hb_scene_free(scene);
    snprintf(why, whylen, "%s", err);
    return 1;
  }
  if (hb_scene_config(scene)->thermal) {
    hb_scene_free(scene);
    snprintf(why, whylen,
             "key 'thermal.gas': \"heat_transfer\" has no compiled kernel yet (docs/thermal.md), "
             "each point runs in the library's solver");
    return 1;
  }
  const char *m = hb_scene_config(scene)->method;
  char method[32];
  snprintf(method, sizeof method, "%s", strcmp(m, "rk8pd") == 0 ? "dop853" : m);
  hb_scene_free(scene);
  if (!hb_cli_compiled_method(method)) {
    snprintf(why, whylen,
             "solve.method = %s has no compiled kernel (dopri5, tsit5, vern65, "
             "dop853 and rk8pd have)",
             m);
    return 1;
  }
  char free_keys[2048] = "";
  size_t nf = 0;
  for (size_t a = 0; a < sw->naxes; a++) {
    const char *k = sw->axes[a].key;
    if (strcmp(k, "solve.method") == 0) {
      snprintf(why, whylen, "the sweep varies solve.method");
      return 1;
    }
    if (!runtime_key(k)) {
      nf += (size_t)snprintf(free_keys + nf, sizeof free_keys - nf, "%s%s", nf ? "," : "", k);
      if (nf >= sizeof free_keys) {
        snprintf(why, whylen, "too many varied keys");
        return 1;
      }
    }
  }
  char so[4096];
  int cached = 0;
  int crc = hb_compile_kernel(sw->scene_path, sw->sets, (int)sw->nset, nf ? free_keys : NULL,
                              method, so, sizeof so, &cached);
  if (crc > 128) {
    snprintf(why, whylen, "interrupted while building the kernel");
    return crc;
  }
  if (crc != 0) {
    snprintf(why, whylen, "compiling the scene with --free %s failed (see above)",
             nf ? free_keys : "(none)");
    return 1;
  }
  void *h = dlopen(so, RTLD_NOW | RTLD_LOCAL);
  if (h == NULL) {
    snprintf(why, whylen, "cannot load the kernel %s: %s", so, dlerror());
    return 1;
  }
  /* POSIX: dlsym's void * converts to a function pointer (the C standard leaves it open) */
  hb_kernel_abi_fn abi;
  hb_kernel_describe_fn describe;
  hb_kernel_solve_fn solve;
  *(void **)&abi = dlsym(h, "hb_kernel_abi");
  *(void **)&describe = dlsym(h, "hb_kernel_describe");
  *(void **)&solve = dlsym(h, "hb_kernel_solve");
  if (abi == NULL || describe == NULL || solve == NULL || abi() != HB_KERNEL_ABI) {
    snprintf(why, whylen, "%s is not a hyperbubble kernel of ABI %d", so, HB_KERNEL_ABI);
    dlclose(h);
    return 1;
  }
  /* the identity enters the journal fingerprint; the cache key does not, so that a rebuilt
   * kernel of the same scene (another compiler, an edited header) resumes a journal, as a
   * rebuilt runtime does */
  char id[1101];
  describe(id, sizeof id);
  snprintf(sw->kernel_id, sizeof sw->kernel_id, "%s", id);
  snprintf(why, whylen, "%s %.3000s", cached ? "from the cache" : "built now", so);
  sw->kernel = solve;
  *(void **)&sw->lanes = dlsym(h, "hb_kernel_lanes"); /* optional: kernels with a lane RHS */
  *handle = h;
  return 0;
#endif
}

void sweep_kernel_close(sweep_grid *sw, void *handle) {
  sw->kernel = NULL;
  sw->lanes = NULL;
  sw->lane_width = 0;
  sw->kernel_id[0] = '\0';
  if (handle != NULL) {
    dlclose(handle);
  }
}
