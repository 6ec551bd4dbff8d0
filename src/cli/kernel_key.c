/* kernel_key.c — the cache key of a sweep kernel, from its inputs (kernel_key.h). */
#define _XOPEN_SOURCE 700
#include "kernel_key.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "hb_internal.h" /* hb_sha256_hex */
#include "hb_kernel.h"
#include "hb_specialised.h"

/* What is hashed, in one growing buffer (a few hundred kB: the headers and derive/). */
typedef struct {
  unsigned char *p;
  size_t n, cap;
  int oom;
} buf;

static void put(buf *b, const void *data, size_t len) {
  if (b->oom)
    return;
  if (b->n + len > b->cap) {
    size_t cap = b->cap ? b->cap : 1 << 16;
    while (cap < b->n + len)
      cap *= 2;
    unsigned char *q = realloc(b->p, cap);
    if (q == NULL) {
      b->oom = 1;
      return;
    }
    b->p = q;
    b->cap = cap;
  }
  memcpy(b->p + b->n, data, len);
  b->n += len;
}

static void puts_(buf *b, const char *s) {
  put(b, s, strlen(s) + 1); /* with its NUL: "ab" + "c" differs from "a" + "bc" */
}

/* The file's bytes (a file that cannot be read contributes a marker), less the lines that
 * start with `skip` (NULL: none).  Files are the scene JSON and the project's headers and
 * sources: a cap of 16 MiB is far above any of them.
 * The scene JSON is read without its "sets" line: the --set list is provenance (every folded
 * value it changes is in the groups and parameters), so a sweep at another solve.rtol or
 * output.* setting reuses its kernel.  The line is written by cli_compile.c's write_scene_json,
 * one line. */
static void put_file(buf *b, const char *path, const char *skip) {
  FILE *fp = fopen(path, "rb");
  if (fp == NULL) {
    puts_(b, "<unreadable>");
    return;
  }
  char *line = NULL;
  size_t cap = 0, total = 0;
  ssize_t k;
  size_t ls = skip != NULL ? strlen(skip) : 0;
  while (total < (16u << 20) && (k = getline(&line, &cap, fp)) > 0) {
    if (skip == NULL || strncmp(line, skip, ls) != 0) {
      put(b, line, (size_t)k);
    }
    total += (size_t)k;
  }
  free(line);
  fclose(fp);
  puts_(b, ""); /* the end of the file */
}

static int cmp_str(const void *a, const void *b) {
  return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Every regular file of `dir` whose name ends in `suffix`, in name order. */
static void put_dir(buf *b, const char *dir, const char *suffix) {
  puts_(b, dir);
  DIR *d = opendir(dir);
  if (d == NULL) {
    puts_(b, "<no directory>");
    return;
  }
  char **names = NULL;
  size_t n = 0, cap = 0;
  const size_t ls = strlen(suffix);
  struct dirent *e;
  while ((e = readdir(d)) != NULL) {
    const size_t l = strlen(e->d_name);
    if (l <= ls || strcmp(e->d_name + l - ls, suffix) != 0)
      continue;
    if (n == cap) {
      cap = cap ? 2 * cap : 64;
      char **q = realloc(names, cap * sizeof *q);
      if (q == NULL) {
        b->oom = 1;
        break;
      }
      names = q;
    }
    names[n] = strdup(e->d_name);
    if (names[n] == NULL) {
      b->oom = 1;
      break;
    }
    n++;
  }
  closedir(d);
  if (n > 0)
    qsort(names, n, sizeof *names, cmp_str);
  for (size_t i = 0; i < n; i++) {
    char path[2 * 4096 + 2];
    snprintf(path, sizeof path, "%s/%s", dir, names[i]);
    struct stat st;
    if (stat(path, &st) == 0 && S_ISREG(st.st_mode)) {
      puts_(b, names[i]);
      put_file(b, path, NULL);
    }
    free(names[i]);
  }
  free(names);
}

/* A program's identity without running it: the path found on PATH (as execvp would), its size
 * and modification time.  Upgrading the compiler or the interpreter changes the key. */
static void put_program(buf *b, const char *prog) {
  puts_(b, prog);
  char found[4096] = "";
  if (strchr(prog, '/') != NULL) {
    snprintf(found, sizeof found, "%s", prog);
  } else {
    const char *path = getenv("PATH");
    while (path != NULL && *path != '\0' && found[0] == '\0') {
      const char *colon = strchr(path, ':');
      const size_t l = colon ? (size_t)(colon - path) : strlen(path);
      char cand[4096];
      snprintf(cand, sizeof cand, "%.*s/%s", (int)(l < 2048 ? l : 2048), path, prog);
      struct stat st;
      if (stat(cand, &st) == 0 && S_ISREG(st.st_mode))
        snprintf(found, sizeof found, "%s", cand);
      path = colon ? colon + 1 : NULL;
    }
  }
  char real[4096];
  struct stat st;
  if (found[0] != '\0' && realpath(found, real) != NULL && stat(real, &st) == 0) {
    char id[4096 + 64];
    snprintf(id, sizeof id, "%s %lld %lld", real, (long long)st.st_size, (long long)st.st_mtime);
    puts_(b, id);
  } else {
    puts_(b, "<not found>");
  }
}

int hb_kernel_cache_key(const char *scene_json, const hb_argv *cc_flags, const char *derive_dir,
                        const char *python, char key[25]) {
  buf b = {0};
  char abi[64];
  snprintf(abi, sizeof abi, "hyperbubble kernel key 1, kernel ABI %d, specialised ABI %d",
           HB_KERNEL_ABI, HB_SPECIALISED_ABI);
  puts_(&b, abi);
  put_file(&b, scene_json,
           "  \"sets\": "); /* its content: the file lies in a fresh temporary dir */
  for (size_t i = 0; i < cc_flags->n; i++) {
    const char *f = cc_flags->v[i];
    puts_(&b, f);
    if (strncmp(f, "-I", 2) == 0 && f[2] != '\0')
      put_dir(&b, f + 2, ".h");
  }
  if (cc_flags->n > 0)
    put_program(&b, cc_flags->v[0]);
  put_dir(&b, derive_dir, ".py");
  put_program(&b, python);
  if (b.oom) {
    free(b.p);
    return -1;
  }
  char hex[65];
  hb_sha256_hex(b.p, b.n, hex);
  free(b.p);
  memcpy(key, hex, 24);
  key[24] = '\0';
  return 0;
}
