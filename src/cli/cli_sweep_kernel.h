/* cli_sweep_kernel.h — the compiled kernel of a sweep (cli_sweep_kernel.c). */
#ifndef HB_CLI_SWEEP_KERNEL_H
#define HB_CLI_SWEEP_KERNEL_H

#include <stddef.h>

#include "sweep_grid.h"

/* Build (or find in the cache) and load the sweep's kernel: 0 and sw->kernel set, *handle
 * for sweep_kernel_close, and in why whether it came from the cache; or 1 with the reason
 * in why (the sweep uses the generic runtime); or 128 + SIG when SIGINT/SIGTERM interrupted the
 * build (the sweep should stop with that status).  Prints the compiler's errors, if any, on stderr.
 * Call before any thread runs. */
int sweep_kernel_open(sweep_grid *sw, void **handle, char *why, size_t whylen);
void sweep_kernel_close(sweep_grid *sw, void *handle);

#endif
