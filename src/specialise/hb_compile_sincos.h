/* hb_compile_sincos.h: hbs_sincos_(), included by generated specialised solvers whose
 * forcing is harmonic (derive/scene_rhs.py emits the #include).
 *
 * sin and cos of the harmonic forcing's phase in one go, without libm.  GCC already merges the
 * two libm calls into one glibc sincos(), but that call was 22% of the fig-4 map's samples
 * (perf, 20x20 map, dop853, rtol 1e-7); with this, that map 0.72-0.74 s -> 0.57-0.62 s
 * (interleaved, 2 rounds) and --time-rhs 48 -> 31 ns (fig-4 solver, min of 6 interleaved
 * rounds).  Algorithm (fdlibm, Sun Microsystems 1993: e_rem_pio2.c's medium case, k_sin.c,
 * k_cos.c, their coefficients): k = nearest integer to x 2/pi (the 1.5 2^52 trick: IEEE double
 * arithmetic, round to nearest, no -ffast-math, as the compile flags are), r = x - k pi/2
 * in Cody-Waite form with pi/2 = P1 + P1t, P1 of 33 bits so that k P1 is exact for |k| < 2^20
 * (|x| < 1.6e6; the phase w t is at most 2 pi times the number of cycles), then the minimax
 * polynomials of sin and cos on |r| <= pi/4 (error < 2^-58 relative) and the quadrant k mod 4.
 * Absolute error <= 1.2e-16 (1e7 points on [-100, 100] against glibc: 1.11e-16), far inside
 * --check-rhs's 16 ulps of the largest term; larger or non-finite x fall back to libm. */
#ifndef HB_COMPILE_SINCOS_H
#define HB_COMPILE_SINCOS_H

#include <math.h>

/* The polynomial part of hbs_sincos_ for |x| < 1.6e6: sin and cos of r = x - k pi/2 and k. */
static inline double hbs_sincos_core_(double x, double *s_out, double *c_out) {
  const double k = (x * 0x1.45f306dc9c883p-1 + 0x1.8p52) - 0x1.8p52; /* rint(x 2/pi) */
  const double r = (x - k * 0x1.921fb544p0) - k * 0x1.0b4611a626331p-34;
  const double z = r * r;
  *s_out =
      r + r * z *
              (-1.66666666666666324348e-01 +
               z * (8.33333333332248946124e-03 +
                    z * (-1.98412698298579493134e-04 +
                         z * (2.75573137070700676789e-06 + z * (-2.50507602534068634195e-08 +
                                                                z * 1.58969099521155010221e-10)))));
  const double hz = 0.5 * z, w = 1.0 - hz;
  *c_out =
      w +
      (((1.0 - w) - hz) +
       z * z *
           (4.16666666666666019037e-02 +
            z * (-1.38888888888741095749e-03 +
                 z * (2.48015872894767294178e-05 +
                      z * (-2.75573143513906633035e-07 +
                           z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11))))));
  return k;
}

static inline void hbs_sincos_(double x, double *sn, double *cs) {
  if (!(fabs(x) < 1.6e6)) {
    *sn = sin(x);
    *cs = cos(x);
    return;
  }
  double s, c;
  const double k = hbs_sincos_core_(x, &s, &c);
  switch ((int)((long)k & 3)) {
  case 0:
    *sn = s;
    *cs = c;
    break;
  case 1:
    *sn = c;
    *cs = -s;
    break;
  case 2:
    *sn = -s;
    *cs = -c;
    break;
  default:
    *sn = -c;
    *cs = s;
    break;
  }
}

/* The same values for one SIMD lane (hbs_rhs_lane): no branch, no libm fallback, so a loop
 * over lanes vectorises; only for |x| < 1.6e6 (the lane path keeps larger phases scalar,
 * hb_compile_lanes.h).  The quadrant as selects: k mod 4 = 1, 3 swap sin and cos, 2, 3 negate
 * sin, 1, 2 negate cos. */
static inline void hbs_sincos_lane_(double x, double *sn, double *cs) {
  double s, c;
  const int q = (int)hbs_sincos_core_(x, &s, &c) & 3;
  const double a = (q & 1) ? c : s, b = (q & 1) ? s : c;
  *sn = (q & 2) ? -a : a;
  *cs = ((q + 1) & 2) ? -b : b;
}

#endif
