/* cli_spawn.c — fork/exec of the generator and the compiler, interruptible (cli_spawn.h). */
#define _POSIX_C_SOURCE 200809L
#include "cli_spawn.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

/* the signal that interrupted the child (0: none); the CLI's own process state */
static volatile sig_atomic_t g_spawn_signal = 0;

static void on_signal(int sig) {
  g_spawn_signal = sig;
}

void hb_argv_add(hb_argv *a, const char *s) {
  if (a->oom) {
    return;
  }
  if (a->n + 2 > a->cap) {
    size_t cap = a->cap ? 2 * a->cap : 16;
    char **v = realloc(a->v, cap * sizeof *v);
    if (v == NULL) {
      a->oom = 1;
      return;
    }
    a->v = v;
    a->cap = cap;
  }
  size_t len = strlen(s);
  char *copy = malloc(len + 1);
  if (copy == NULL) {
    a->oom = 1;
    return;
  }
  memcpy(copy, s, len + 1);
  a->v[a->n++] = copy;
  a->v[a->n] = NULL;
}

void hb_argv_add_words(hb_argv *a, const char *words) {
  const char *p = words;
  while (*p != '\0') {
    while (*p == ' ' || *p == '\t') {
      p++;
    }
    size_t k = strcspn(p, " \t");
    if (k > 0) {
      char *w = malloc(k + 1);
      if (w == NULL) {
        a->oom = 1;
        return;
      }
      memcpy(w, p, k);
      w[k] = '\0';
      hb_argv_add(a, w);
      free(w);
    }
    p += k;
  }
}

void hb_argv_free(hb_argv *a) {
  for (size_t i = 0; i < a->n; i++) {
    free(a->v[i]);
  }
  free(a->v);
  memset(a, 0, sizeof *a);
}

void hb_argv_text(const hb_argv *a, char *out, size_t n) {
  size_t k = 0;
  out[0] = '\0';
  for (size_t i = 0; i < a->n && k + 1 < n; i++) {
    const char *s = a->v[i];
    int q = s[0] == '\0' || strpbrk(s, " \t\n'\"\\$`;&|<>()*?") != NULL;
    int w = snprintf(out + k, n - k, q ? "%s'%s'" : "%s%s", i ? " " : "", s);
    if (w < 0) {
      break;
    }
    k += (size_t)w;
  }
}

static void sleep_ms(long ms) {
  struct timespec ts = {ms / 1000, (ms % 1000) * 1000000L};
  nanosleep(&ts, NULL); /* an interruption just ends the nap early */
}

/* SIGTERM to the child's group, SIGKILL if it is still there after 2 s; reaps the child */
static void kill_child(pid_t pid) {
  int st;
  kill(-pid, SIGTERM);
  kill(pid, SIGTERM);
  for (int i = 0; i < 200; i++) {
    if (waitpid(pid, &st, WNOHANG) == pid) {
      kill(-pid, SIGKILL); /* the compiler's own children, if any are left */
      return;
    }
    sleep_ms(10);
  }
  kill(-pid, SIGKILL);
  kill(pid, SIGKILL);
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
}

int hb_cli_spawn(const hb_argv *a, const char *const *partial) {
  if (a->oom || a->n == 0) {
    fprintf(stderr, "hyperbubble: out of memory building a command line\n");
    return 1;
  }
  struct sigaction sa, old_int, old_term;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  g_spawn_signal = 0;
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  fflush(NULL); /* nothing buffered is written twice */
  pid_t pid = fork();
  if (pid == 0) {
    /* own process group: a Ctrl-C at the terminal reaches only the CLI, which then stops the
     * child quietly (no KeyboardInterrupt traceback from python) */
    setpgid(0, 0);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) {
      dup2(devnull, STDIN_FILENO);
      close(devnull);
    }
    execvp(a->v[0], a->v);
    fprintf(stderr, "hyperbubble: cannot run %s: %s\n", a->v[0], strerror(errno));
    _exit(127);
  }
  int rc = 1, st = 0;
  if (pid < 0) {
    fprintf(stderr, "hyperbubble: cannot start %s: %s\n", a->v[0], strerror(errno));
  } else {
    setpgid(pid, pid); /* also here, so that the group exists before any kill */
    for (;;) {
      pid_t r = waitpid(pid, &st, WNOHANG);
      if (r == pid) {
        rc = WIFEXITED(st) && WEXITSTATUS(st) == 0 ? 0 : 1;
        break;
      }
      if (r < 0 && errno != EINTR) {
        break;
      }
      if (g_spawn_signal != 0) {
        kill_child(pid);
        rc = 128 + (int)g_spawn_signal;
        break;
      }
      sleep_ms(10);
    }
  }
  if (rc == 0 && g_spawn_signal != 0) {
    rc = 128 + (int)g_spawn_signal; /* it arrived as the child finished */
  }
  if (rc > 128) {
    for (size_t i = 0; partial != NULL && partial[i] != NULL; i++) {
      remove(partial[i]);
    }
  }
  sigaction(SIGINT, &old_int, NULL);
  sigaction(SIGTERM, &old_term, NULL);
  return rc;
}
