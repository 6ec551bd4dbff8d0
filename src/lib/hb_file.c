/* hb_file.c — size-capped opening of input files (hb_file.h). */
#define _POSIX_C_SOURCE 200809L
#include "hb_file.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *kind_of(mode_t m) {
  if (S_ISCHR(m)) {
    return "a character device";
  }
  if (S_ISBLK(m)) {
    return "a block device";
  }
  if (S_ISFIFO(m)) {
    return "a FIFO";
  }
  if (S_ISSOCK(m)) {
    return "a socket";
  }
  return "a special file";
}

FILE *hb_file_open_capped(const char *path, size_t cap, const char *what, int *refused, char *err,
                          size_t errlen) {
  *refused = 0;
  /* O_NONBLOCK: opening a FIFO with no writer would otherwise wait forever */
  int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) {
    if (errno == EISDIR) {
      *refused = 1;
      snprintf(err, errlen, "%s: is a directory, not a %s file", path, what);
    } else {
      snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    }
    return NULL;
  }
  struct stat st;
  if (fstat(fd, &st) != 0) {
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    close(fd);
    return NULL;
  }
  *refused = 1;
  if (S_ISDIR(st.st_mode)) {
    snprintf(err, errlen, "%s: is a directory, not a %s file", path, what);
  } else if (!S_ISREG(st.st_mode)) {
    snprintf(err, errlen, "%s: not a regular file (%s), not a %s file", path, kind_of(st.st_mode),
             what);
  } else if ((unsigned long long)st.st_size > (unsigned long long)cap) {
    snprintf(err, errlen, "%s: larger than %zu bytes: not a %s file", path, cap, what);
  } else {
    *refused = 0;
    int fl = fcntl(fd, F_GETFL);
    if (fl != -1) {
      (void)fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    }
    FILE *fp = fdopen(fd, "rb");
    if (fp != NULL) {
      return fp;
    }
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
  }
  close(fd);
  return NULL;
}
