/*
 * hb_stress_gen.h — random scenes for the numerical-stability stress suite.
 *
 * Scene i of seed S is a pure function of (S, i): a TOML string (and, for the table
 * forcing, a CSV waveform written into a directory the caller owns) drawn from the
 * box — every registered model with its parameters across their
 * documented ranges, both equations, every forcing type, R0 0.1–1000 µm, step
 * Δp −0.95 p0 … 1000 bar, η = 0 or 1 Pa–10 MPa, μ 1e-4–1 Pa s, S 0–0.1 N/m,
 * k 1–5/3, harmonic f 1 kHz–10 MHz with pA ≤ 10 MPa, R(0)/R0 0.2–5.
 */
#ifndef HB_STRESS_GEN_H
#define HB_STRESS_GEN_H

#include <stddef.h>
#include <stdint.h>

typedef struct hb_stress_meta {
  char model[48];
  char forcing[16];
  char method[16]; /* "default" when the scene names none */
  int equation;    /* 0 rayleigh_plesset, 1 keller_miksis */
  double rtol;     /* as drawn (1e-10 when the scene names none) */
  double atol;
  double R0, ratio, t_end; /* m, R(0)/R0, s */
  char csv[512];           /* the waveform file, "" if none */
} hb_stress_meta;

/* splitmix64: small, fast, good enough for drawing scenes. */
typedef struct hb_rng {
  uint64_t s;
} hb_rng;
uint64_t hb_rng_next(hb_rng *r);
/* The generator's state for scene `index` of `seed`: the index is hashed, so scenes i and
 * i + 1 start from unrelated states.  (Until the fix the state was seed C + index gamma, and
 * as each draw adds gamma, scene i + 1 drew what scene i drew one draw later: bench scenes
 * 14709-14711 had three models but one R0, rtol and method.  test_stress_gen checks it.) */
uint64_t hb_rng_scene_state(uint64_t seed, long index);
double hb_rng_uniform(hb_rng *r, double a, double b);

/* Write scene `index` of `seed` into toml[0..n) (NUL-terminated).  `dir` is where a
 * table forcing's CSV goes.  `max_steps` is the step budget (solve.max_steps).
 * Returns 0, or -1 if the buffer is too small or the CSV cannot be written. */
int hb_stress_scene(uint64_t seed, long index, long max_steps, const char *dir, char *toml,
                    size_t n, hb_stress_meta *meta);

#endif
