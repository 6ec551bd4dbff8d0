/* kernel_key.h — the cache key of a sweep kernel, computed from what the kernel is built from,
 * so that a cache hit runs neither Python nor the C preprocessor (docs/design.md, "Sweeps").
 *
 * The key is the SHA-256 (first 24 hex digits) of: the kernel and specialised-code ABI versions;
 * the resolved scene JSON that derive/scene_rhs.py turns into C (every folded constant, the free
 * keys, the method; not its list of --set assignments, which is provenance); the compiler command
 * with its flags; every header (*.h) of every -I directory of that command, by name and content;
 * the compiler's and the Python interpreter's resolved path, size and modification time; and every
 * Python file of derive/ by name and content. What it cannot see: a Python package (sympy) upgraded
 * in place under the same interpreter; clear the cache (HB_KERNEL_CACHE,
 * $XDG_CACHE_HOME/hyperbubble/kernels or ~/.cache/hyperbubble/kernels) after such an upgrade. */
#ifndef HB_KERNEL_KEY_H
#define HB_KERNEL_KEY_H

#include "cli_spawn.h"

/* 0 with key set, -1 when out of memory. */
int hb_kernel_cache_key(const char *scene_json, const hb_argv *cc_flags, const char *derive_dir,
                        const char *python, char key[25]);

#endif
