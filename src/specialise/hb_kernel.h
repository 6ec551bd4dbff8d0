/*
 * hb_kernel.h — the ABI between `hyperbubble sweep` and a compiled sweep kernel.
 *
 * A kernel is a specialised solver (hb_compile_driver.h, built by `hyperbubble compile
 * SCENE --kernel -o NAME.so --free KEYS`) built as a shared object instead of an executable.
 * The sweep loads it with dlopen and calls hb_kernel_solve once per point; the kernel's
 * references to libhyperbubble (scene, forcing, models) resolve to the host executable's own
 * copy (it is linked with ENABLE_EXPORTS), so the kernel and the host share one library, one
 * set of struct layouts (the kernel is compiled from the host's headers, which are part of its
 * cache key, src/cli/kernel_key.h) and one version.  docs/design.md, "Sweeps".
 *
 * Thread safety: hb_kernel_solve keeps all its state on the stack and in the scene it is
 * given, so any number of threads may call it at once on different scenes.
 */
#ifndef HB_KERNEL_H
#define HB_KERNEL_H

#include <stddef.h>

#include "hyperbubble.h"

#define HB_KERNEL_ABI 3 /* 2: hb_kernel_describe fills a caller buffer; 3: hb_kernel_lanes */

/* Called for every located extremum of R, in time order (t in s, R in m). */
typedef void (*hb_kernel_event_fn)(void *ctx, hb_event_kind kind, double t, double R);

/* Return codes of hb_kernel_solve. */
enum {
  HB_KERNEL_SOLVED = 0,   /* *sum is filled; its status may be a failure of the run */
  HB_KERNEL_MISMATCH = 1, /* the scene differs from the compiled one in a folded constant,
                             the model, the equation or the forcing; err says which */
  HB_KERNEL_SETUP = 2,    /* the forcing could not be set up; err says why */
  HB_KERNEL_SCALAR = 3    /* (hb_kernel_lanes) not solved in lanes: solve it with hb_kernel_solve */
};

/* The lane path (src/specialise/hb_compile_lanes.h): the kernel asks the host for points
 * (next: a scene and a token, or NULL when none is left) and reports each (done: the token,
 * HB_KERNEL_SOLVED with its summary, or HB_KERNEL_SCALAR).  The host owns the scenes; a scene
 * stays in use until its done call.  on_event gets the point's token as ctx. */
typedef const hb_scene *(*hb_kernel_next_fn)(void *host, void **token);
typedef void (*hb_kernel_done_fn)(void *host, void *token, int code, const hb_summary *sum);

/* The symbols a kernel exports (looked up by these names):
 *   int hb_kernel_abi(void);                         HB_KERNEL_ABI of the kernel
 *   void hb_kernel_describe(char *buf, size_t len);  "model, equation, forcing, method, free"
 *   int hb_kernel_solve(const hb_scene *scene, hb_kernel_event_fn on_event, void *ctx,
 *                       hb_summary *sum, char *err, size_t errlen);
 *   int hb_kernel_lanes(int width, hb_kernel_next_fn next, hb_kernel_done_fn done,
 *                       hb_kernel_event_fn on_event, void *host);          (optional)
 * `scene` is loaded and validated by the host (hb_scene_load + hb_scene_set).
 * hb_kernel_lanes solves points `width` at a time in SIMD lanes (0: the widest this CPU has,
 * 4: AVX2, 8: AVX-512F) and returns the width used, or 0 (none: this CPU or compiler has no
 * such lanes; nothing was asked of next).  With next == NULL it only returns the width.  Only
 * kernels of a scene with a lane RHS (constant, step or harmonic forcing) export it. */
typedef int (*hb_kernel_abi_fn)(void);
typedef void (*hb_kernel_describe_fn)(char *buf, size_t len);
typedef int (*hb_kernel_solve_fn)(const hb_scene *scene, hb_kernel_event_fn on_event, void *ctx,
                                  hb_summary *sum, char *err, size_t errlen);
typedef int (*hb_kernel_lanes_fn)(int width, hb_kernel_next_fn next, hb_kernel_done_fn done,
                                  hb_kernel_event_fn on_event, void *host);

#endif
