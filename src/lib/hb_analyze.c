/*
 * hb_analyze.c — closed-form analysis of a scene, Gaudron et al. (2015) §3–§4.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_lambert.h>

#include "hb_internal.h"
#include "hb_json.h"

typedef struct eq_ctx {
  const hb_config *cfg;
  double p_after;
} eq_ctx;

/* Static balance (4.1) for any model, in Pa, at L = R/R0:
 * F(L) = p_G0 L^(-3k) + p_v - p_after - 2S/(R0 L) - E(L)
 * ((4.1) writes the neo-Hookean -E explicitly: eta/2 [4/L + 1/L^4 - 5]). */
static double balance(double L, void *vp) {
  const eq_ctx *q = vp;
  const hb_config *c = q->cfg;
  hb_elastic el;
  c->model->elastic(L, c->params, &el);
  return c->gas_pressure * pow(L, -3.0 * c->polytropic_exponent) + c->vapour_pressure - q->p_after -
         2.0 * c->surface_tension / (c->radius * L) - el.E;
}

static int equilibrium(const hb_config *c, double p_after, double *L_out) {
  eq_ctx q = {c, p_after};
  double Lmin = 0.0, Lmax = INFINITY;
  c->model->domain(c->params, &Lmin, &Lmax);
  double a = 1.0, b = 1.0, fa = balance(1.0, &q), fb = fa;
  if (fa == 0.0) {
    *L_out = 1.0;
    return 0;
  }
  /* walk away from L = 1 until F changes sign, staying inside the domain */
  for (int i = 0; i < 200 && (fa > 0) == (fb > 0); i++) {
    a = b;
    fa = fb;
    if (fb > 0) {
      b = fmin(2.0 * b, 0.5 * (b + Lmax));
      if (!isfinite(b) || b >= Lmax) {
        return -1;
      }
    } else {
      b = fmax(0.5 * b, 0.5 * (b + Lmin));
      if (b <= Lmin) {
        return -1;
      }
    }
    fb = balance(b, &q);
    if (!isfinite(fb)) {
      return -1;
    }
  }
  if ((fa > 0) == (fb > 0)) {
    return -1;
  }
  gsl_function F = {balance, &q};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (s == NULL) {
    return -1;
  }
  double lo = fmin(a, b), hi = fmax(a, b), r = 0.5 * (lo + hi);
  gsl_root_fsolver_set(s, &F, lo, hi);
  for (int it = 0; it < 200; it++) {
    if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS) {
      break;
    }
    r = gsl_root_fsolver_root(s);
    lo = gsl_root_fsolver_x_lower(s);
    hi = gsl_root_fsolver_x_upper(s);
    if (gsl_root_test_interval(lo, hi, 0.0, 1e-15) == GSL_SUCCESS) {
      break;
    }
  }
  gsl_root_fsolver_free(s);
  *L_out = r;
  return 0;
}

int hb_equilibrium_stretch(const hb_config *c, double p_inf, double *L) {
  return equilibrium(c, p_inf, L); /* GSL's handler is the host's (hyperbubble.h) */
}

/* Small oscillations about a state of rest L = R/R0 (F(L) = 0, F the balance above): with
 * x = L + d, (2.17) at Rdot = 0 linearises to rho R0^2 L d'' + (4 mu/L) d' + K d = 0
 * (at an L that is not a rest, the same K is the local stiffness; hb_solver.c uses both),
 *   K = -dF/dL = 3k p_G0 L^(-3k-1) - 2S/(R0 L^2) + dE/dL(L),
 * so omega^2 = K/(rho R0^2 L) and the viscous decay rate is beta = 2 mu/(rho R0^2 L^2)
 * (2 nu/R0^2 of (3.4) at L = 1).  Keller–Miksis adds acoustic radiation damping
 * (~ omega^2 R0/(2c)), which this leaves out: beta is a lower bound. */
void hb_linear_oscillation(const hb_config *c, double L, double *omega2, double *beta) {
  const double rho = c->density, R0 = c->radius, k = c->polytropic_exponent;
  hb_elastic el;
  c->model->elastic(L, c->params, &el);
  const double K = 3.0 * k * c->gas_pressure * pow(L, -3.0 * k - 1.0) -
                   2.0 * c->surface_tension / (R0 * L * L) + el.dE_dL;
  *omega2 = K / (rho * R0 * R0 * L);
  *beta = 2.0 * c->viscosity / (rho * R0 * R0 * L * L);
}

/* Wright omega: the w with w + ln w = z, i.e. W0(e^z); the "Wright function" of (3.10). */
static double wright_omega(double z) {
  if (z < 500.0) {
    return gsl_sf_lambert_W0(exp(z));
  }
  double w = z - log(z);
  for (int i = 0; i < 50; i++) {
    double dw = (w + log(w) - z) / (1.0 + 1.0 / w);
    w -= dw;
    if (fabs(dw) < 1e-16 * w) {
      break;
    }
  }
  return w;
}

/* Prosperetti's (1977) Phi(w) of a gas bubble with conduction in the gas and a cold-liquid
 * wall (PCC 1988, eqs. 13-16; docs/thermal.md "Linear theory"):
 *   Phi = 3 gamma / (1 - 3 (gamma - 1) i chi [sqrt(i/chi) coth sqrt(i/chi) - 1]),
 *   chi = D/(w R0^2), w complex. */
static double complex prosperetti_phi(double complex w, double R0, double D, double gamma) {
  const double complex chi = D / (w * R0 * R0);
  const double complex z = csqrt(I / chi);
  double complex g;
  if (cabs(z) < 1e-3) { /* z coth z - 1 = z^2/3 - z^4/45 + ...: no cancellation */
    g = z * z / 3.0 - z * z * z * z / 45.0;
  } else if (creal(z) > 350.0) { /* coth z = 1 to double precision */
    g = z - 1.0;
  } else {
    g = z / ctanh(z) - 1.0;
  }
  return 3.0 * gamma / (1.0 - 3.0 * (gamma - 1.0) * I * chi * g);
}

typedef struct lin_ctx {
  double rho, R0, mu, S, pB0, D, gamma, k_el;
} lin_ctx;

/* -rho R0^2 w^2 + 4 i mu w + p_B0 Phi(w) - 2S/R0 + dE/dL(1): the linearised (2.17) with the
 * gas pressure perturbation -p_B0 Phi(w) x of the thermal gas */
static double complex lin_residual(const lin_ctx *q, double complex w) {
  return -q->rho * q->R0 * q->R0 * w * w + 4.0 * I * q->mu * w +
         q->pB0 * prosperetti_phi(w, q->R0, q->D, q->gamma) - 2.0 * q->S / q->R0 + q->k_el;
}

/* The ring-down root of lin_residual by Newton's method in complex arithmetic from the
 * adiabatic undamped guess (as tests/thermal/prosperetti_linear.py).  0, or -1. */
static int thermal_linear(const hb_config *c, hb_analysis *a) {
  hb_elastic el;
  c->model->elastic(1.0, c->params, &el);
  const double Kinf = c->conductivity_a * c->ambient_temperature + c->conductivity_b;
  lin_ctx q = {c->density,      c->radius, c->viscosity, c->surface_tension,
               c->gas_pressure, 0.0,       c->gamma,     el.dE_dL};
  if (!(q.pB0 > 0.0) || !(Kinf > 0.0)) {
    return -1;
  }
  q.D = Kinf * (q.gamma - 1.0) * c->ambient_temperature / (q.gamma * q.pB0);
  const double w2 = (3.0 * q.gamma * q.pB0 - 2.0 * q.S / q.R0 + q.k_el) / (q.rho * q.R0 * q.R0);
  double complex w = sqrt(fmax(w2, 1e-300));
  for (int it = 0; it < 100; it++) {
    const double h = 1e-7 * cabs(w);
    /* lin_residual is analytic in w: a real step gives its derivative */
    const double complex df = (lin_residual(&q, w + h) - lin_residual(&q, w - h)) / (2.0 * h);
    const double complex step = lin_residual(&q, w) / df;
    w -= step;
    if (!isfinite(creal(w)) || !isfinite(cimag(w))) {
      return -1;
    }
    if (cabs(step) <= 1e-12 * cabs(w)) {
      const double wr = creal(w);
      const double complex ph = prosperetti_phi(wr, q.R0, q.D, q.gamma);
      a->has_thermal = wr > 0.0;
      a->thermal_omega = wr;
      a->thermal_f = wr / (2.0 * M_PI);
      a->thermal_decay_rate = cimag(w);
      a->thermal_phi_re = creal(ph);
      a->thermal_phi_im = cimag(ph);
      a->thermal_k_eff = creal(ph) / 3.0;
      a->thermal_diffusivity = q.D;
      a->thermal_peclet = wr * q.R0 * q.R0 / q.D;
      return a->has_thermal ? 0 : -1;
    }
  }
  return -1;
}

int hb_analyze(const hb_scene *scene, hb_analysis *a, char *err, size_t errlen) {
  const hb_config *c = hb_scene_config(scene);
  memset(a, 0, sizeof *a);
  const double rho = c->density, R0 = c->radius, k = c->polytropic_exponent;
  const double S = c->surface_tension, p0 = c->ambient_pressure, pv = c->vapour_pressure;
  const double nu = c->viscosity / rho;
  const double eta = c->model->shear_modulus(c->params);
  a->shear_modulus = eta;

  /* (3.5) with nu = 0 (natural) and as printed (peak); p_G0 at equilibrium at R0 */
  double wn2 = (3.0 * k * (p0 - pv) + (3.0 * k - 1.0) * 2.0 * S / R0 + 4.0 * eta) / (rho * R0 * R0);
  double wp2 = wn2 - 8.0 * nu * nu / (R0 * R0 * R0 * R0);
  double wd2 = wn2 - 4.0 * nu * nu / (R0 * R0 * R0 * R0); /* damped: beta = 2 nu/R0^2 in (3.4) */
  a->omega_natural = wn2 > 0 ? sqrt(wn2) : 0.0;
  a->omega_peak = wp2 > 0 ? sqrt(wp2) : 0.0;
  a->omega_damped = wd2 > 0 ? sqrt(wd2) : 0.0;
  a->f_natural = a->omega_natural / (2.0 * M_PI);
  a->f_peak = a->omega_peak / (2.0 * M_PI);
  a->f_damped = a->omega_damped / (2.0 * M_PI);

  /* general linearisation of (2.17) at R0 with the scene's p_G0 and the model's dE/dL(1):
   * rho R0^2 omega^2 = 3k p_G0 - 2S/R0 + dE/dL(1)   (= (3.4) for the neo-Hookean 4 eta) */
  double w2, beta;
  hb_linear_oscillation(c, 1.0, &w2, &beta);
  a->omega2_at_R0 = w2;
  a->omega_natural_general = w2 > 0 ? sqrt(w2) : 0.0;

  /* stability (3.7): omega_n^2 > 0 with p_G0 = p0 - p_v + 2S/R0 gives
   * p_v - p0 < ((6k - 2) S/R0 + 4 eta)/(3k), i.e. 4/3 (S/R0 + eta) for k = 1.
   * The printed (3.7) reads p_v - p0 > (4S/R0 + eta)/3: inequality reversed and eta for 4 eta. */
  a->blake_lhs = pv - p0;
  a->blake_rhs_derived = ((6.0 * k - 2.0) * S / R0 + 4.0 * eta) / (3.0 * k);
  a->blake_rhs_printed = (4.0 * S / R0 + eta) / 3.0;
  a->stable = a->blake_lhs < a->blake_rhs_derived;

  /* equilibrium after the step (4.1), for any model */
  double p_after = c->forcing == HB_FORCING_STEP ? p0 + c->amplitude : p0;
  double L;
  if (equilibrium(c, p_after, &L) == 0) {
    a->has_equilibrium_after = 1;
    a->R_eq_after = L * R0;
  }

  /* collapse radius (3.10), neo-Hookean, isothermal, after a step:
   * A ln x + B/x + C = 0 with A = 2 p_G0/rho, B = -eta/rho,
   * C = 2(p0 + dp - p_v)/(3 rho) + 2S/(rho R0) + 2 eta/(3 rho);
   * x = exp(omega(ln(-B/A) + C/A) - C/A), omega the Wright omega function.
   * For eta = 0, x = exp(-C/A) (printed: exp(A/C), a misprint). */
  if (strcmp(c->model->name, "neo_hookean") == 0 && c->forcing == HB_FORCING_STEP &&
      c->gas_pressure > 0.0) {
    double A = 2.0 * c->gas_pressure / rho, B = -eta / rho;
    double C = 2.0 * (p0 + c->amplitude - pv) / (3.0 * rho) + 2.0 * S / (rho * R0) +
               2.0 * eta / (3.0 * rho);
    double x = eta > 0.0 ? exp(wright_omega(log(-B / A) + C / A) - C / A) : exp(-C / A);
    if (isfinite(x) && x > 0.0) {
      a->has_collapse_estimate = 1;
      a->R_min_estimate = x * R0;
    }
    if (k != 1.0) {
      snprintf(a->note, sizeof a->note,
               "(3.10) assumes isothermal gas (k = 1); the scene has k = %g", k);
    }
  }
  if (c->thermal) {
    if (thermal_linear(c, a) != 0) {
      snprintf(a->note, sizeof a->note,
               "thermal gas: no oscillating root of Prosperetti's (1977) linear theory at R0");
    } else if (a->note[0] == '\0') {
      snprintf(a->note, sizeof a->note,
               "thermal gas (heat_transfer): the thermal_linear_theory block holds the linear "
               "theory of the gas field; the polytropic keys use bubble.polytropic_exponent");
    }
  }
  (void)err;
  (void)errlen;
  return 0;
}

static void jn(FILE *fp, const char *key, double x, int has, const char *end) {
  if (has && isfinite(x)) {
    fprintf(fp, "  \"%s\": %.17g%s\n", key, x, end);
  } else {
    fprintf(fp, "  \"%s\": null%s\n", key, end);
  }
}

int hb_analysis_write_json(const hb_scene *scene, const hb_analysis *a, FILE *fp) {
  const hb_config *c = hb_scene_config(scene);
  fprintf(fp, "{\n  \"model\": ");
  hb_json_write_string(fp, c->model->name);
  fprintf(fp, ",\n");
  jn(fp, "shear_modulus_Pa", a->shear_modulus, 1, ",");
  jn(fp, "natural_frequency_Hz", a->f_natural, a->omega_natural > 0, ",");
  jn(fp, "peak_frequency_Hz", a->f_peak, a->omega_peak > 0, ",");
  jn(fp, "damped_frequency_Hz", a->f_damped, a->omega_damped > 0, ",");
  jn(fp, "natural_frequency_general_Hz", a->omega_natural_general / (2.0 * M_PI),
     a->omega_natural_general > 0, ",");
  jn(fp, "omega2_at_R0_rad2_per_s2", a->omega2_at_R0, 1, ",");
  fprintf(fp, "  \"stable\": %s,\n", a->stable ? "true" : "false");
  fprintf(fp,
          "  \"stability\": {\"pv_minus_p0_Pa\": %.17g, \"threshold_derived_Pa\": %.17g, "
          "\"threshold_printed_3_7_Pa\": %.17g, \"condition\": \"stable iff p_v - p0 < "
          "((6k-2) S/R0 + 4 eta)/(3k); printed (3.7) has > and eta for 4 eta\"},\n",
          a->blake_lhs, a->blake_rhs_derived, a->blake_rhs_printed);
  jn(fp, "equilibrium_radius_after_step_m", a->R_eq_after, a->has_equilibrium_after, ",");
  jn(fp, "collapse_radius_estimate_3_10_m", a->R_min_estimate, a->has_collapse_estimate, ",");
  if (c->thermal && a->has_thermal) {
    fprintf(fp,
            "  \"thermal_linear_theory\": {\"natural_frequency_Hz\": %.17g, "
            "\"decay_rate_per_s\": %.17g, \"omega_rad_per_s\": %.17g, "
            "\"effective_polytropic_exponent\": %.17g, \"phi_real\": %.17g, "
            "\"phi_imag\": %.17g, \"thermal_diffusivity_m2_per_s\": %.17g, "
            "\"peclet_number\": %.17g, \"source\": \"Prosperetti (1977): root of -rho R0^2 w^2 "
            "+ 4 i mu w + p_B0 Phi(w) - 2S/R0 + dE/dL(1) = 0\"},\n",
            a->thermal_f, a->thermal_decay_rate, a->thermal_omega, a->thermal_k_eff,
            a->thermal_phi_re, a->thermal_phi_im, a->thermal_diffusivity, a->thermal_peclet);
  } else if (c->thermal) {
    fprintf(fp, "  \"thermal_linear_theory\": null,\n");
  }
  fprintf(fp, "  \"note\": ");
  hb_json_write_string(fp, a->note);
  fprintf(fp, "\n}\n");
  return ferror(fp) ? HB_E_IO : 0;
}
