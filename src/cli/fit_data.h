/* fit_data.h — the measured radius history that `hyperbubble fit` reads (docs/fitting.md).
 *
 * A CSV file: `#` comment lines and blank lines anywhere, one header line naming the columns
 * t_s, R_m and optionally sigma_m (in any order), then one row per frame.  Times increase
 * strictly (dropped frames are fine), radii are positive and finite, sigma_m > 0 and finite.
 * Nothing here prints: errors are "FILE:LINE:COL: column 'NAME': expected ..., got 'TEXT'".
 */
#ifndef FIT_DATA_H
#define FIT_DATA_H

#include <stddef.h>

typedef struct fit_data {
  size_t n;      /* frames (after fit_data_window: those inside the window) */
  double *t;     /* camera time, s */
  double *R;     /* radius, m */
  double *sigma; /* per-frame standard deviation, m; NULL when the file has no sigma_m */
  long *line;    /* the line of each frame in the file, for messages */
} fit_data;

/* Read path into *d (zeroed first).  0, or 2 with the message in err. */
int fit_data_read(const char *path, fit_data *d, char *err, size_t errlen);

/* Keep the frames with t0 <= t <= t1.  0, or 2 (t0 >= t1, or no frame inside) with a message
 * naming the window as given in `text`. */
int fit_data_window(fit_data *d, double t0, double t1, const char *text, char *err, size_t errlen);

void fit_data_free(fit_data *d);

#endif
