/* cli_output.h — how the CLI writes the files it is asked to write (docs/scene-format.md,
 * "Output files").
 *
 * An output is written to a temporary in the folder of the file it finally replaces and renamed
 * over it only once every byte is written, flushed and synced: a failed write leaves the old
 * file (or none), never a truncated one.  The rename is done only over a regular file or
 * nothing; a symlink is followed to its target (created if dangling); a FIFO, a device or a
 * terminal is written in place (there is nothing to replace); a directory is refused.  Before
 * any work, hb_cli_check_outputs refuses an output that is the same file (device and inode) as
 * an input (the scene, the table it reads) or as another output.  Every failure prints
 * "hyperbubble: cannot write PATH: reason" and the functions return 2 (the CLI's exit status
 * for an I/O error). */
#ifndef HB_CLI_OUTPUT_H
#define HB_CLI_OUTPUT_H

#include <limits.h>
#include <stddef.h>
#include <stdio.h>

#include "hyperbubble.h"

typedef struct hb_out {
  const char *path;      /* as given: named in messages */
  char target[PATH_MAX]; /* the file written: path, or the end of its symlink chain */
  char tmp[PATH_MAX];    /* the temporary renamed over target; "" when written in place */
  int in_place;          /* FIFO, device: written directly */
  FILE *fp;
} hb_out;

/* Open path for writing (o->fp).  0, or 2 with the message printed. */
int hb_out_open(hb_out *o, const char *path);
/* Check, flush, sync and close o->fp, then rename the temporary over the target.  0, or 2
 * with the message printed and the temporary removed (the target untouched). */
int hb_out_close(hb_out *o);
/* Drop an output opened by hb_out_open or hb_out_reserve: the target is left untouched. */
void hb_out_discard(hb_out *o);

/* For a file another program writes (the plots): an empty temporary o->tmp (its name ending in
 * `suffix`, e.g. ".png") for that program to fill, in the target's folder, or in TMPDIR when
 * the target is written in place.  0, or 2 with the message printed. */
int hb_out_reserve(hb_out *o, const char *path, const char *suffix);
/* Put the reserved temporary in place (rename, or copy into a FIFO/device).  It must hold at
 * least one byte.  0, or 2 with the message printed; the temporary is removed either way. */
int hb_out_commit(hb_out *o);
/* Run a plotting script into the reserved temporary: args[0] (an absolute path to Python),
 * args[1] the script, the rest its arguments (one of them o->tmp), NULL-terminated.  Commits
 * the plot when the script exits 0; otherwise prints "WHO: plotting failed ..." with the
 * matplotlib hint and discards it.  0, or 2. */
int hb_out_plot(hb_out *o, const char *who, char *const args[]);

/* At exit: flush and close standard output.  Returns rc, or 2 (message printed) when a write
 * to standard output failed. */
int hb_out_finish_stdout(int rc);

/* A file a command reads or writes, and what it is for the messages ("the scene", "-o"). */
typedef struct hb_cli_file {
  const char *path; /* NULL: skipped */
  const char *what;
} hb_cli_file;

/* Refuse (2, message "hyperbubble CMD: OPTION PATH is the same file as WHAT PATH: ...") an
 * output that is a directory, the same file as an input, or the same file as another output.
 * 0 when none is. */
int hb_cli_check_outputs(const char *cmd, const hb_cli_file *in, size_t nin, const hb_cli_file *out,
                         size_t nout);

/* As hb_cli_check_outputs with the inputs of a loaded scene: its file and its table. */
int hb_cli_check_scene_outputs(const char *cmd, const char *scene_path, const hb_scene *scene,
                               const hb_cli_file *out, size_t nout);

/* 0 if path ends in an extension the plot scripts write (.png .pdf .svg .eps .ps, any case),
 * else 2 with "hyperbubble CMD: --plot PATH: ..." naming the accepted ones. */
int hb_cli_check_plot_path(const char *cmd, const char *path);

#endif
