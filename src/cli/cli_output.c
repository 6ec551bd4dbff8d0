/* cli_output.c — checked, all-or-nothing writes of the CLI's output files (cli_output.h). */
#define _XOPEN_SOURCE 700
#define _DEFAULT_SOURCE /* mkstemps */
#include "cli_output.h"

#include <errno.h>
#include <stdio.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static int cannot_write(const char *path, int err) {
  fprintf(stderr, "hyperbubble: cannot write %s: %s\n", path, strerror(err != 0 ? err : EIO));
  return 2;
}

static int copy_str(char *out, size_t n, const char *s) {
  size_t l = strlen(s);
  if (l + 1 > n) {
    errno = ENAMETOOLONG;
    return -1;
  }
  memcpy(out, s, l + 1);
  return 0;
}

/* The directory part of path ("." when it has none) into out (PATH_MAX). */
static int dir_of(const char *path, char *out) {
  const char *slash = strrchr(path, '/');
  if (slash == NULL) {
    return copy_str(out, PATH_MAX, ".");
  }
  size_t n = slash == path ? 1 : (size_t)(slash - path);
  if (n + 1 > PATH_MAX) {
    errno = ENAMETOOLONG;
    return -1;
  }
  memcpy(out, path, n);
  out[n] = '\0';
  return 0;
}

/* Where the bytes of an output to `path` go: the file `target` renamed over (*in_place = 0), or
 * written directly (*in_place = 1: FIFO, device, socket).  -1 with errno: a directory (EISDIR),
 * a symlink loop, an unreadable path. */
static int resolve(const char *path, char *target, int *in_place) {
  struct stat st;
  *in_place = 0;
  if (stat(path, &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      errno = EISDIR;
      return -1;
    }
    struct stat fd1, fd2;
    int is_std =
        (fstat(STDOUT_FILENO, &fd1) == 0 && fd1.st_dev == st.st_dev && fd1.st_ino == st.st_ino) ||
        (fstat(STDERR_FILENO, &fd2) == 0 && fd2.st_dev == st.st_dev && fd2.st_ino == st.st_ino);
    if (!S_ISREG(st.st_mode) || is_std) {
      /* nothing to replace; or the file our stdout/stderr already writes to (-o /dev/stdout
       * > FILE), which a rename would unlink from under them */
      *in_place = 1;
      return copy_str(target, PATH_MAX, path);
    }
    struct stat lst;
    if (lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode)) {
      /* a symlink to a regular file: replace the file, keep the link */
      return realpath(path, target) != NULL ? 0 : -1;
    }
    return copy_str(target, PATH_MAX, path);
  }
  if (errno != ENOENT) {
    return -1;
  }
  /* nothing there, or a dangling symlink: follow the chain to the name to create */
  char cur[PATH_MAX];
  if (copy_str(cur, sizeof cur, path) != 0) {
    return -1;
  }
  for (int hop = 0; hop < 40; hop++) {
    struct stat lst;
    if (lstat(cur, &lst) != 0 || !S_ISLNK(lst.st_mode)) {
      return copy_str(target, PATH_MAX, cur);
    }
    char link[PATH_MAX], next[PATH_MAX], dir[PATH_MAX];
    ssize_t k = readlink(cur, link, sizeof link - 1);
    if (k < 0) {
      return -1;
    }
    link[k] = '\0';
    if (link[0] == '/') {
      memcpy(next, link, (size_t)k + 1);
    } else if (dir_of(cur, dir) != 0 ||
               (size_t)snprintf(next, sizeof next, "%s/%s", dir, link) >= sizeof next) {
      errno = ENAMETOOLONG;
      return -1;
    }
    memcpy(cur, next, strlen(next) + 1);
  }
  errno = ELOOP;
  return -1;
}

/* Mode (and, for root, owner) of the file the temporary replaces, or 0666 & ~umask for a new
 * one, as fopen(path, "w") would have left it. */
static void take_mode(int fd, const char *target) {
  struct stat st;
  if (stat(target, &st) == 0) {
    if (fchmod(fd, st.st_mode & 07777) != 0) {
      return; /* keep the temporary's 0600 */
    }
    if (geteuid() == 0 && fchown(fd, st.st_uid, st.st_gid) != 0) {
      return;
    }
    return;
  }
  mode_t um = umask(0);
  umask(um);
  if (fchmod(fd, 0666 & ~um) != 0) {
    return;
  }
}

/* A new temporary beside dir/BASE: "dir/.BASE.XXXXXX" + suffix; fd or -1. */
static int make_temp(char *tmp, const char *target, const char *suffix) {
  const char *slash = strrchr(target, '/');
  const char *base = slash != NULL ? slash + 1 : target;
  int dl = slash != NULL ? (int)(slash - target) + 1 : 0;
  if ((size_t)snprintf(tmp, PATH_MAX, "%.*s.%s.XXXXXX%s", dl, target, base, suffix) >= PATH_MAX) {
    errno = ENAMETOOLONG;
    return -1;
  }
  return mkstemps(tmp, (int)strlen(suffix));
}

int hb_out_open(hb_out *o, const char *path) {
  memset(o, 0, sizeof *o);
  o->path = path;
  if (resolve(path, o->target, &o->in_place) != 0) {
    return cannot_write(path, errno);
  }
  if (o->in_place) {
    o->fp = fopen(o->target, "w");
    return o->fp != NULL ? 0 : cannot_write(path, errno);
  }
  int fd = make_temp(o->tmp, o->target, "");
  if (fd < 0) {
    int e = errno;
    o->tmp[0] = '\0';
    return cannot_write(path, e);
  }
  take_mode(fd, o->target);
  o->fp = fdopen(fd, "w");
  if (o->fp == NULL) {
    int e = errno;
    close(fd);
    remove(o->tmp);
    o->tmp[0] = '\0';
    return cannot_write(path, e);
  }
  return 0;
}

int hb_out_close(hb_out *o) {
  if (o->fp == NULL) {
    return 2;
  }
  errno = 0;
  int bad = fflush(o->fp) != 0;
  int err = errno;
  bad |= ferror(o->fp) != 0;
  if (!bad && !o->in_place && fsync(fileno(o->fp)) != 0) {
    bad = 1;
    err = errno;
  }
  errno = 0;
  if (fclose(o->fp) != 0 && !bad) {
    bad = 1;
    err = errno;
  }
  o->fp = NULL;
  if (!bad && !o->in_place && rename(o->tmp, o->target) != 0) {
    bad = 1;
    err = errno;
  }
  if (bad) {
    if (o->tmp[0] != '\0') {
      remove(o->tmp);
    }
    o->tmp[0] = '\0';
    return cannot_write(o->path, err);
  }
  o->tmp[0] = '\0';
  return 0;
}

void hb_out_discard(hb_out *o) {
  if (o->fp != NULL) {
    fclose(o->fp);
    o->fp = NULL;
  }
  if (o->tmp[0] != '\0') {
    remove(o->tmp);
    o->tmp[0] = '\0';
  }
}

int hb_out_reserve(hb_out *o, const char *path, const char *suffix) {
  memset(o, 0, sizeof *o);
  o->path = path;
  if (resolve(path, o->target, &o->in_place) != 0) {
    return cannot_write(path, errno);
  }
  int fd;
  if (o->in_place) {
    const char *t = getenv("TMPDIR");
    char base[PATH_MAX];
    snprintf(base, sizeof base, "%s/hyperbubble-out", t != NULL && *t ? t : "/tmp");
    fd = make_temp(o->tmp, base, suffix);
  } else {
    fd = make_temp(o->tmp, o->target, suffix);
  }
  if (fd < 0) {
    int e = errno;
    o->tmp[0] = '\0';
    return cannot_write(path, e);
  }
  if (!o->in_place) {
    take_mode(fd, o->target);
  }
  close(fd);
  return 0;
}

int hb_out_commit(hb_out *o) {
  struct stat st;
  if (stat(o->tmp, &st) != 0 || st.st_size == 0) {
    fprintf(stderr, "hyperbubble: cannot write %s: the plotting script wrote nothing\n", o->path);
    hb_out_discard(o);
    return 2;
  }
  if (!o->in_place) {
    if (rename(o->tmp, o->target) != 0) {
      int e = errno;
      hb_out_discard(o);
      return cannot_write(o->path, e);
    }
    o->tmp[0] = '\0';
    return 0;
  }
  FILE *in = fopen(o->tmp, "rb");
  FILE *out = in != NULL ? fopen(o->target, "w") : NULL;
  int rc = 0, err = errno;
  if (out == NULL) {
    rc = 2;
  } else {
    char buf[65536];
    size_t n;
    errno = 0;
    while ((n = fread(buf, 1, sizeof buf, in)) > 0) {
      if (fwrite(buf, 1, n, out) != n) {
        err = errno;
        rc = 2;
        break;
      }
    }
    errno = 0;
    if (rc == 0 && (ferror(in) || fflush(out) != 0 || ferror(out))) {
      err = errno;
      rc = 2;
    }
    if (fclose(out) != 0 && rc == 0) {
      err = errno;
      rc = 2;
    }
  }
  if (in != NULL) {
    fclose(in);
  }
  hb_out_discard(o);
  return rc == 0 ? 0 : cannot_write(o->path, err);
}

int hb_out_finish_stdout(int rc) {
  errno = 0;
  int bad = fflush(stdout) != 0;
  int err = errno;
  bad |= ferror(stdout) != 0;
  errno = 0;
  if (fclose(stdout) != 0 && !bad) {
    bad = 1;
    err = errno;
  }
  if (bad) {
    fprintf(stderr, "hyperbubble: cannot write standard output: %s\n",
            strerror(err != 0 ? err : EIO));
    return 2;
  }
  return rc;
}

/* ---------------------------------------------------------------- same-file checks */

typedef struct ident {
  int exists;
  dev_t dev;
  ino_t ino;
  char name[PATH_MAX]; /* not there yet: the canonical name it will have */
} ident;

static void identify(const char *path, ident *id) {
  struct stat st;
  memset(id, 0, sizeof *id);
  if (stat(path, &st) == 0) {
    id->exists = 1;
    id->dev = st.st_dev;
    id->ino = st.st_ino;
    return;
  }
  int in_place = 0;
  char target[PATH_MAX], dir[PATH_MAX], rdir[PATH_MAX];
  if (resolve(path, target, &in_place) != 0 || dir_of(target, dir) != 0 ||
      realpath(dir, rdir) == NULL) {
    copy_str(id->name, sizeof id->name, path);
    return;
  }
  const char *slash = strrchr(target, '/');
  const char *base = slash != NULL ? slash + 1 : target;
  size_t nd = strlen(rdir), nb = strlen(base);
  if (nd + nb + 2 > sizeof id->name) {
    copy_str(id->name, sizeof id->name, path);
    return;
  }
  memcpy(id->name, rdir, nd);
  id->name[nd] = '/';
  memcpy(id->name + nd + 1, base, nb + 1);
}

static int same(const ident *a, const ident *b) {
  if (a->exists && b->exists) {
    return a->dev == b->dev && a->ino == b->ino;
  }
  return !a->exists && !b->exists && strcmp(a->name, b->name) == 0;
}

int hb_cli_check_outputs(const char *cmd, const hb_cli_file *in, size_t nin, const hb_cli_file *out,
                         size_t nout) {
  ident *oid = calloc(nout + 1, sizeof *oid);
  ident iid;
  if (oid == NULL) {
    fprintf(stderr, "hyperbubble %s: out of memory\n", cmd);
    return 2;
  }
  int rc = 0;
  for (size_t i = 0; rc == 0 && i < nout; i++) {
    if (out[i].path == NULL) {
      continue;
    }
    struct stat st;
    if (stat(out[i].path, &st) == 0 && S_ISDIR(st.st_mode)) {
      fprintf(stderr, "hyperbubble %s: %s %s: is a directory (expected a file name)\n", cmd,
              out[i].what, out[i].path);
      rc = 2;
      break;
    }
    identify(out[i].path, &oid[i]);
    for (size_t k = 0; rc == 0 && k < nin; k++) {
      if (in[k].path == NULL) {
        continue;
      }
      identify(in[k].path, &iid);
      if (iid.exists && same(&oid[i], &iid)) {
        fprintf(stderr,
                "hyperbubble %s: %s %s is the same file as %s %s: refusing to overwrite an "
                "input\n",
                cmd, out[i].what, out[i].path, in[k].what, in[k].path);
        rc = 2;
      }
    }
    for (size_t k = 0; rc == 0 && k < i; k++) {
      if (out[k].path != NULL && same(&oid[i], &oid[k])) {
        fprintf(stderr, "hyperbubble %s: %s %s is the same file as %s %s: give two names\n", cmd,
                out[i].what, out[i].path, out[k].what, out[k].path);
        rc = 2;
      }
    }
  }
  free(oid);
  return rc;
}

int hb_cli_check_scene_outputs(const char *cmd, const char *scene_path, const hb_scene *scene,
                               const hb_cli_file *out, size_t nout) {
  char table_what[PATH_MAX + 64];
  snprintf(table_what, sizeof table_what, "the forcing table (forcing.file of %s)", scene_path);
  hb_cli_file in[2] = {{scene_path, "the scene"},
                       {scene != NULL ? hb_scene_table_file(scene) : NULL, table_what}};
  return hb_cli_check_outputs(cmd, in, 2, out, nout);
}

int hb_cli_check_plot_path(const char *cmd, const char *path) {
  static const char *const ext[] = {".png", ".pdf", ".svg", ".eps", ".ps"};
  size_t n = strlen(path);
  const char *slash = strrchr(path, '/');
  const char *base = slash != NULL ? slash + 1 : path;
  for (size_t i = 0; i < sizeof ext / sizeof ext[0]; i++) {
    size_t e = strlen(ext[i]);
    if (strlen(base) > e && strcasecmp(path + n - e, ext[i]) == 0) {
      return 0;
    }
  }
  struct stat st;
  if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
    fprintf(stderr, "hyperbubble %s: --plot %s: is a directory (expected a file name)\n", cmd,
            path);
    return 2;
  }
  fprintf(stderr,
          "hyperbubble %s: --plot %s: expected a file name ending in .png, .pdf, .svg, .eps or "
          ".ps (the format is taken from it)\n",
          cmd, path);
  return 2;
}

int hb_out_plot(hb_out *o, const char *who, char *const args[]) {
  fflush(NULL);
  pid_t pid = fork();
  if (pid < 0) {
    fprintf(stderr, "%s: cannot start %s: %s\n", who, args[0], strerror(errno));
    hb_out_discard(o);
    return 2;
  }
  if (pid == 0) {
    execv(args[0], args);
    _exit(127);
  }
  int wst = 0;
  waitpid(pid, &wst, 0);
  if (!WIFEXITED(wst) || WEXITSTATUS(wst) != 0) {
    fprintf(stderr,
            "%s: plotting failed (%s %s); if matplotlib is missing:\n"
            "  apt-get install python3-matplotlib\n",
            who, args[0], args[1]);
    hb_out_discard(o);
    return 2;
  }
  return hb_out_commit(o);
}
