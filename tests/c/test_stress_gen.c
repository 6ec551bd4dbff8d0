/* test_stress_gen.c — the stress suite's scene generator (tests/stress/hb_stress_gen.c).
 *
 * Scene i of seed S must be a pure function of (S, i), and consecutive scenes must be
 * independent draws.  The second failed until the index was hashed: the generator's state
 * was S C + i gamma and every draw adds gamma, so scene i + 1 repeated scene i's draws one
 * place later, and where the numbers of draws lined up whole scenes shared R0, rtol and
 * method (bench scenes 14709-14711 of seed 20261213).  With independent draws, R0 and t_end
 * (continuous, log-uniform) coincide between two scenes with probability 0, so any
 * coincidence in 2000 consecutive pairs is the defect.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "hb_stress_gen.h"

#define NSCENES 2000
#define TOML_MAX (1 << 16)

static char dir[] = "/tmp/hb_stress_gen_XXXXXX";

static int setup(void **state) {
  (void)state;
  return mkdtemp(dir) != NULL ? 0 : -1;
}

static void test_consecutive_scenes_independent(void **state) {
  (void)state;
  char *a = malloc(TOML_MAX), *b = malloc(TOML_MAX);
  assert_non_null(a);
  assert_non_null(b);
  hb_stress_meta prev, cur;
  int same_r0 = 0, same_tend = 0, same_rtol = 0;
  assert_int_equal(hb_stress_scene(20261213u, 0, 400, dir, a, TOML_MAX, &prev), 0);
  for (long i = 1; i < NSCENES; i++) {
    assert_int_equal(hb_stress_scene(20261213u, i, 400, dir, a, TOML_MAX, &cur), 0);
    same_r0 += cur.R0 == prev.R0;
    same_tend += cur.t_end == prev.t_end;
    /* rtol is 1e-10 in about half the scenes by design; a drawn one must not repeat */
    same_rtol += cur.rtol == prev.rtol && cur.rtol != 1e-10;
    prev = cur;
  }
  print_message("%d consecutive pairs: equal R0 %d, equal t_end %d, equal drawn rtol %d\n",
                NSCENES - 1, same_r0, same_tend, same_rtol);
  assert_int_equal(same_r0, 0);
  assert_int_equal(same_tend, 0);
  assert_int_equal(same_rtol, 0);
  /* a pure function of (seed, index): the same text again, and another seed differs */
  assert_int_equal(hb_stress_scene(20261213u, 14710, 400, dir, a, TOML_MAX, &cur), 0);
  assert_int_equal(hb_stress_scene(20261213u, 14710, 400, dir, b, TOML_MAX, &prev), 0);
  assert_string_equal(a, b);
  assert_int_equal(hb_stress_scene(20261214u, 14710, 400, dir, b, TOML_MAX, &prev), 0);
  assert_true(strcmp(a, b) != 0);
  free(a);
  free(b);
}

static int teardown(void **state) {
  (void)state;
  char cmd[64];
  snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
  return system(cmd) == 0 ? 0 : -1;
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_consecutive_scenes_independent),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
