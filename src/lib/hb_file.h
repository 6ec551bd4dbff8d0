/*
 * hb_file.h — opening the files the runtime reads (scene, waveform table) with a size cap.
 *
 * A scene names its table by path and a scene itself may come from anywhere: a directory, a
 * FIFO, /dev/zero or a huge file must give a clear refusal, not a hang, "read error" or a read
 * until memory runs out.  Internal header: not installed.
 */
#ifndef HB_FILE_H
#define HB_FILE_H

#include <stddef.h>
#include <stdio.h>

/* Open path for reading if it is a regular file of at most cap bytes; what names it in
 * messages ("scene", "waveform").  Never blocks on a FIFO.  Returns the stream, or NULL with
 * "PATH: is a directory", "PATH: not a regular file (...)", "PATH: larger than N bytes ..." or
 * "PATH: cannot open: reason" in err, and *refused = 1 when the file exists but is not
 * acceptable (0 when it could not be opened at all). */
FILE *hb_file_open_capped(const char *path, size_t cap, const char *what, int *refused, char *err,
                          size_t errlen);

#endif /* HB_FILE_H */
