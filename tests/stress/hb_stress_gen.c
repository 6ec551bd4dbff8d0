/*
 * hb_stress_gen.c — the random scene generator of the stress suite (see hb_stress_gen.h).
 *
 * Log-uniform draws for quantities that span decades, a few exact end points of the
 * documented ranges (a range's edge is where validation and models break first), and
 * t_end from the scene's own time scales so that a run covers its dynamics: a few
 * Rayleigh collapse times after a step, 0.5–5 cycles of a harmonic forcing, the whole
 * pulse of a Gaussian, histotripsy or table forcing.  The step budget keeps the cost
 * of each scene bounded whatever it draws.
 */
#define _POSIX_C_SOURCE 200809L
#include "hb_stress_gen.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "hb_registry.h"

#define HB_PI 3.14159265358979323846

/* splitmix64's output function (Steele, Lea & Flood 2014): a bijection of 64-bit words. */
static uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

uint64_t hb_rng_next(hb_rng *r) {
  return mix64(r->s += 0x9e3779b97f4a7c15ull);
}

uint64_t hb_rng_scene_state(uint64_t seed, long index) {
  return mix64(seed * 0x2545f4914f6cdd1dull ^ mix64((uint64_t)index + 0x632be59bd9b4e019ull));
}

double hb_rng_uniform(hb_rng *r, double a, double b) {
  double u = (double)(hb_rng_next(r) >> 11) * 0x1.0p-53;
  return a + (b - a) * u;
}

static double logu(hb_rng *r, double a, double b) {
  return exp(hb_rng_uniform(r, log(a), log(b)));
}

static int chance(hb_rng *r, double p) {
  return hb_rng_uniform(r, 0.0, 1.0) < p;
}

typedef struct buf {
  char *p;
  size_t n, len;
  int ok;
} buf;

static void put(buf *b, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int k = vsnprintf(b->p + b->len, b->n - b->len, fmt, ap);
  va_end(ap);
  if (k < 0 || (size_t)k >= b->n - b->len) {
    b->ok = 0;
    return;
  }
  b->len += (size_t)k;
}

/* A model parameter across its documented range [lo, hi]. */
static double draw_param(hb_rng *r, const hb_param_info *pi) {
  double lo = pi->min_value, hi = pi->max_value;
  if (strcmp(pi->unit, "Pa") == 0) {
    /* a modulus is 0 or 1 Pa – 10 MPa */
    if (lo <= 0.0 && chance(r, 0.1)) {
      return 0.0;
    }
    return logu(r, fmax(lo, 1.0), fmin(hi, 1e7));
  }
  double u = hb_rng_uniform(r, 0.0, 1.0);
  if (u < 0.03) {
    return lo;
  }
  if (u < 0.06) {
    return hi;
  }
  if (lo > 0.0 && hi / lo >= 100.0) {
    return logu(r, lo, hi);
  }
  if (lo == 0.0 && hi > 0.0) {
    return chance(r, 0.1) ? 0.0 : logu(r, hi * 1e-5, hi);
  }
  return hb_rng_uniform(r, lo, hi);
}

static const char *const METHODS[] = {"rk2",    "rk4",    "rkf45",  "rkck",  "rk8pd",
                                      "rk1imp", "rk2imp", "rk4imp", "bsimp", "msbdf",
                                      "dopri5", "tsit5",  "vern65", "dop853"};
static const char *const FORCINGS[] = {"constant", "step",        "harmonic",
                                       "gaussian", "histotripsy", "table"};

/* A smooth random waveform p0 + A g(t) on [0, t_end (1 + 1e-3)] with g in [-1, 1]. */
static int write_csv(hb_rng *r, const char *path, double p0, double A, double t_end, int rows) {
  FILE *fp = fopen(path, "w");
  if (fp == NULL) {
    return -1;
  }
  double w1 = hb_rng_uniform(r, 0.5, 6.0), w2 = hb_rng_uniform(r, 0.5, 12.0);
  double ph = hb_rng_uniform(r, 0.0, 6.283185307179586), mix = hb_rng_uniform(r, 0.0, 1.0);
  double span = t_end * (1.0 + 1e-3);
  fprintf(fp, "t_s,p_Pa\n");
  for (int i = 0; i < rows; i++) {
    /* jittered by up to 0.3 of the mean spacing: strictly increasing, ends exact */
    double jit = (i == 0 || i == rows - 1) ? 0.0 : hb_rng_uniform(r, -0.3, 0.3);
    double t = i == rows - 1 ? span : span * (i + jit) / (rows - 1);
    double x = t / span, env = sin(HB_PI * x);
    double g =
        env * ((1.0 - mix) * sin(2.0 * HB_PI * w1 * x + ph) + mix * sin(2.0 * HB_PI * w2 * x));
    fprintf(fp, "%.17g,%.17g\n", t, p0 + A * g);
  }
  return fclose(fp) == 0 ? 0 : -1;
}

int hb_stress_scene(uint64_t seed, long index, long max_steps, const char *dir, char *toml,
                    size_t n, hb_stress_meta *meta) {
  hb_rng rng = {hb_rng_scene_state(seed, index)};
  hb_rng *r = &rng;
  for (int i = 0; i < 4; i++) {
    (void)hb_rng_next(r);
  }
  buf b = {toml, n, 0, 1};
  memset(meta, 0, sizeof *meta);

  /* medium */
  const hb_model *m = hb_model_at((size_t)(hb_rng_next(r) % hb_model_count()));
  double rho = chance(r, 0.8) ? 1000.0 : logu(r, 700.0, 1500.0);
  double p0 = chance(r, 0.8) ? 1.0e5 : logu(r, 2.0e4, 1.0e6);
  double mu = logu(r, 1e-4, 1.0);
  double S = chance(r, 0.2) ? 0.0 : logu(r, 1e-4, 0.1);
  int km = chance(r, 0.5);
  int c_inf = chance(r, 0.1);
  double c = logu(r, 1000.0, 2000.0);
  put(&b, "# hb_stress seed %llu scene %ld\nschema = 1\n\n[medium]\nmodel = \"%s\"\n",
      (unsigned long long)seed, index, m->name);
  put(&b, "density = %.17g\nviscosity = %.17g\nsurface_tension = %.17g\n", rho, mu, S);
  if (km || chance(r, 0.5)) {
    if (c_inf) {
      put(&b, "sound_speed = \"inf\"\n");
    } else {
      put(&b, "sound_speed = %.17g\n", c);
    }
  }
  if (m->n_params > 0) {
    put(&b, "\n[medium.parameters]\n");
    for (int i = 0; i < m->n_params; i++) {
      put(&b, "%s = %.17g\n", m->params[i].name, draw_param(r, &m->params[i]));
    }
  }

  /* bubble */
  double R0 = logu(r, 1e-7, 1e-3);
  double ratio = chance(r, 0.4) ? 1.0 : logu(r, 0.2, 5.0);
  double k = hb_rng_uniform(r, 1.0, 5.0 / 3.0);
  if (chance(r, 0.1)) {
    k = chance(r, 0.5) ? 1.0 : 5.0 / 3.0;
  }
  double pv = chance(r, 0.5) ? 2300.0 : 0.0;
  put(&b, "\n[bubble]\nradius = %.17g\npolytropic_exponent = %.17g\nvapour_pressure = %.17g\n", R0,
      k, pv);
  if (ratio != 1.0) {
    put(&b, "initial_radius = %.17g\n", ratio * R0);
  }
  if (km && !c_inf && chance(r, 0.2)) {
    put(&b, "initial_velocity = \"paper\"\n");
  }

  /* forcing: t_end from the scene's time scale t* = R0 sqrt(rho/p0) */
  double tstar = R0 * sqrt(rho / p0), t_end = tstar;
  int ft = (int)(hb_rng_next(r) % 6);
  int use_cycles = 0;
  double cycles = 0.0;
  put(&b, "\n[forcing]\ntype = \"%s\"\nambient_pressure = %.17g\n", FORCINGS[ft], p0);
  switch (ft) {
  case 0: /* constant */
    t_end = logu(r, 1.0, 50.0) * tstar;
    break;
  case 1: { /* step: dp from -0.95 p0 to 1000 bar */
    double A = chance(r, 0.3) ? -hb_rng_uniform(r, 0.0, 0.95) * p0 : logu(r, 1e3, 1e8);
    if (chance(r, 0.03)) {
      A = chance(r, 0.5) ? -0.95 * p0 : 1e8;
    }
    put(&b, "amplitude = %.17g\n", A);
    t_end = logu(r, 1.0, 10.0) * 0.915 * R0 * sqrt(rho / fmax(p0 + A, 0.05 * p0));
    break;
  }
  case 2: { /* harmonic: f 1 kHz - 10 MHz, pA <= 10 MPa */
    double f = logu(r, 1e3, 1e7), A = logu(r, 1e3, 1e7);
    put(&b, "amplitude = %.17g\nfrequency = %.17g\n", A, f);
    if (chance(r, 0.3)) {
      put(&b, "phase = %.17g\n", hb_rng_uniform(r, 0.0, 6.283185307179586));
    }
    if (chance(r, 0.3)) {
      put(&b, "sign = %d\n", chance(r, 0.5) ? 1 : -1);
    }
    cycles = hb_rng_uniform(r, 0.5, 5.0);
    use_cycles = chance(r, 0.5);
    t_end = cycles / f;
    break;
  }
  case 3: { /* gaussian pulse, either sign */
    double A = (chance(r, 0.5) ? 1.0 : -1.0) * logu(r, 1e3, 1e7);
    t_end = logu(r, 2.0, 20.0) * tstar;
    put(&b, "amplitude = %.17g\ndelay = %.17g\nwidth = %.17g\n", A,
        hb_rng_uniform(r, 0.0, 0.5) * t_end, logu(r, 0.01, 0.3) * t_end);
    break;
  }
  case 4: { /* histotripsy: one tensile cycle */
    double f = logu(r, 1e3, 1e7), A = logu(r, 1e4, 1e7);
    double delay = 0.5 / f * hb_rng_uniform(r, 1.0, 2.0);
    put(&b, "amplitude = %.17g\nfrequency = %.17g\ndelay = %.17g\npower = %.17g\n", A, f, delay,
        hb_rng_uniform(r, 1.0, 10.0));
    t_end = delay + 0.5 / f + logu(r, 1.0, 20.0) * tstar;
    break;
  }
  default: { /* table: a generated CSV waveform */
    double A = logu(r, 1e3, 1e7);
    t_end = logu(r, 1.0, 20.0) * tstar;
    int interp = (int)(hb_rng_next(r) % 3);
    static const char *const IN[] = {"steffen", "akima", "cspline"};
    int rows = 5 + (int)(hb_rng_next(r) % 200);
    snprintf(meta->csv, sizeof meta->csv, "%s/wave_%llu_%ld.csv", dir, (unsigned long long)seed,
             index);
    if (write_csv(r, meta->csv, p0, A, t_end, rows) != 0) {
      return -1;
    }
    put(&b, "file = \"%s\"\ninterpolation = \"%s\"\n", meta->csv, IN[interp]);
    break;
  }
  }

  /* solve: rtol from the default 1e-10 up to 1e-4; a method of either library */
  double rtol = 1e-10, atol = 1e-12;
  int set_tol = chance(r, 0.6);
  if (set_tol) {
    rtol = logu(r, 1e-10, 1e-4);
    atol = rtol * logu(r, 1e-4, 1e-1);
  }
  const char *method = chance(r, 0.6) ? NULL : METHODS[hb_rng_next(r) % 14];
  put(&b, "\n[solve]\nequation = \"%s\"\n", km ? "keller_miksis" : "rayleigh_plesset");
  if (use_cycles) {
    put(&b, "cycles = %.17g\n", cycles);
  } else {
    put(&b, "t_end = %.17g\n", t_end);
  }
  if (set_tol) {
    put(&b, "rtol = %.17g\natol = %.17g\n", rtol, atol);
  }
  if (method != NULL) {
    put(&b, "method = \"%s\"\n", method);
  }
  put(&b, "max_steps = %ld\n", max_steps);

  /* outputs: sometimes sampled series, emitted pressure, radial profiles */
  if (chance(r, 0.2)) {
    put(&b, "\n[output]\ninterval = %.17g\n", t_end / (double)(10 + hb_rng_next(r) % 500));
    if (chance(r, 0.5)) {
      put(&b, "emitted_pressure_distance = %.17g\n", R0 * logu(r, 1.0, 1e3));
    }
  }
  if (chance(r, 0.05)) {
    put(&b, "\n[profiles]\ntimes = [0.0, %.17g, %.17g]\npoints = %d\n", 0.5 * t_end, t_end,
        2 + (int)(hb_rng_next(r) % 50));
  }

  snprintf(meta->model, sizeof meta->model, "%s", m->name);
  snprintf(meta->forcing, sizeof meta->forcing, "%s", FORCINGS[ft]);
  snprintf(meta->method, sizeof meta->method, "%s", method != NULL ? method : "default");
  meta->equation = km;
  meta->rtol = rtol;
  meta->atol = atol;
  meta->R0 = R0;
  meta->ratio = ratio;
  meta->t_end = t_end;
  return b.ok ? 0 : -1;
}
