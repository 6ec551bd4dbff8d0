/* cli_spawn.h — running the code generator and the C compiler without a shell.
 *
 * `compile` and the sweep's kernels run python3 and cc on paths that come from the user (the
 * scene's, -o's, the kernel cache's): they go to the child as argv elements, never through
 * sh -c, so that no quote, `$(...)` or `;` in a path is ever interpreted.  The child runs in
 * its own process group; SIGINT or SIGTERM while it runs kills that group, removes the
 * partial outputs and makes the caller return 128 + the signal (130 for Ctrl-C). */
#ifndef HB_CLI_SPAWN_H
#define HB_CLI_SPAWN_H

#include <stddef.h>

/* A growing, NULL-terminated argument vector owning copies of its strings. */
typedef struct hb_argv {
  char **v;
  size_t n, cap;
  int oom; /* an allocation failed: the vector is incomplete */
} hb_argv;

void hb_argv_add(hb_argv *a, const char *s);
/* Add each blank-separated word of words (flags fixed at configure time, $CC, $HB_PYTHON). */
void hb_argv_add_words(hb_argv *a, const char *words);
void hb_argv_free(hb_argv *a);
/* The vector as one line for messages (elements with blanks or quotes in '...'). */
void hb_argv_text(const hb_argv *a, char *out, size_t n);

/* Run a->v[0] (found on PATH) with a->v and wait.  Returns 0 when it exited with status 0,
 * 1 when it could not be started or failed (its own messages are on stderr), or 128 + SIG
 * when SIGINT/SIGTERM arrived meanwhile: then the child's process group has been killed and
 * every path of the NULL-terminated list partial (may be NULL) removed. */
int hb_cli_spawn(const hb_argv *a, const char *const *partial);

#endif
