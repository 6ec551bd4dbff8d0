/*
 * hb_output.c — summary JSON, series CSV and profile CSV writers.
 * JSON never contains NaN or Inf: a value that does not exist is null.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hb_internal.h"
#include "hb_json.h"

const hb_config *hb_solver_config_(const hb_solver *s);
const hb_scene *hb_solver_scene_(const hb_solver *s);

static void json_num(FILE *fp, const char *key, double x, int last) {
  if (isfinite(x)) {
    fprintf(fp, "  \"%s\": %.17g%s\n", key, x, last ? "" : ",");
  } else {
    fprintf(fp, "  \"%s\": null%s\n", key, last ? "" : ",");
  }
}

static void json_str_body(FILE *fp, const char *s) {
  (void)hb_json_write_string(fp, s); /* a failed write shows in ferror(fp) */
}

static void json_str(FILE *fp, const char *key, const char *s, int last) {
  fprintf(fp, "  \"%s\": ", key);
  json_str_body(fp, s);
  fprintf(fp, "%s\n", last ? "" : ",");
}

int hb_summary_write_json_data(FILE *fp, const hb_scene *sc, const hb_summary *u,
                               const char *method, int specialised, double time_per_solve_s) {
  const hb_config *cfg = hb_scene_config(sc);
  fprintf(fp, "{\n");
  json_num(fp, "R_min_first", u->has_min_first ? u->R_min_first : NAN, 0);
  json_num(fp, "t_min_first", u->has_min_first ? u->t_min_first : NAN, 0);
  json_num(fp, "R_min", u->R_min, 0);
  json_num(fp, "R_max", u->R_max, 0);
  json_num(fp, "Rdot_max_abs", u->Rdot_max_abs, 0);
  json_num(fp, "mach_max", u->mach_max, 0);
  json_num(fp, "R_final", u->R_final, 0);
  json_num(fp, "t_final", u->t_final, 0);
  json_num(fp, "collapse_time", u->has_min_first ? u->t_min_first : NAN, 0);
  if (cfg->thermal) {
    json_num(fp, "T_max", u->T_max, 0);
    json_num(fp, "gas_mass_drift", u->gas_mass_drift, 0);
  }
  fprintf(fp, "  \"n_minima\": %zu,\n  \"n_maxima\": %zu,\n", u->n_minima, u->n_maxima);
  fprintf(fp, "  \"steps\": %ld,\n  \"rejected_steps\": %ld,\n  \"rhs_evals\": %ld,\n", u->steps,
          u->rejected_steps, u->rhs_evals);
  if (time_per_solve_s >= 0.0) {
    json_num(fp, "time_per_solve_s", time_per_solve_s, 0);
  }
  json_str(fp, "status", hb_status_name(u->status), 0);
  json_str(fp, "message", u->message, 0);
  fprintf(fp, "  \"warnings\": [");
  for (size_t i = 0; i < u->n_warnings; i++) {
    fprintf(fp, "%s", i ? ", " : "");
    json_str_body(fp, u->warnings[i]);
  }
  fprintf(fp, "],\n");
  fprintf(fp, "  \"provenance\": {\n    \"version\": ");
  json_str_body(fp, hb_version());
  fprintf(fp, ",\n    \"scene\": ");
  json_str_body(fp, hb_scene_name(sc));
  fprintf(fp, ",\n    \"scene_sha256\": ");
  json_str_body(fp, hb_scene_sha256(sc));
  fprintf(fp, ",\n    \"overrides\": [");
  for (size_t i = 0; i < hb_scene_override_count(sc); i++) {
    fprintf(fp, "%s", i ? ", " : "");
    json_str_body(fp, hb_scene_override(sc, i));
  }
  fprintf(fp, "],\n    \"model\": ");
  json_str_body(fp, cfg->model->name);
  fprintf(fp, ",\n    \"model_spec_sha256\": ");
  json_str_body(fp, cfg->model->spec_sha256 != NULL ? cfg->model->spec_sha256 : "");
  fprintf(fp, ",\n    \"equation\": \"%s\",\n    \"method\": ",
          cfg->equation == HB_EQ_KELLER_MIKSIS ? "keller_miksis" : "rayleigh_plesset");
  json_str_body(fp, method != NULL ? method : cfg->method);
  if (specialised) {
    fprintf(fp, ",\n    \"specialised\": true");
  }
  fprintf(fp, ",\n    \"rtol\": %.17g,\n    \"atol\": %.17g\n  }\n}\n", cfg->rtol, cfg->atol);
  return ferror(fp) ? HB_E_IO : 0;
}

int hb_summary_write_json(const hb_solver *solver, FILE *fp, double time_per_solve_s) {
  return hb_summary_write_json_data(fp, hb_solver_scene_(solver), hb_solver_summary(solver), NULL,
                                    0, time_per_solve_s);
}

int hb_series_write_csv(const hb_solver *solver, FILE *fp) {
  const hb_config *cfg = hb_solver_config_(solver);
  int emit = cfg->emitted_pressure_distance > 0.0, th = cfg->thermal, mt = cfg->mass_transfer;
  fprintf(fp, "t_s,R_m,Rdot_m_per_s,Rddot_m_per_s2,pB_Pa,pinf_Pa,E_Pa%s%s%s\n",
          emit ? ",p_emit_Pa" : "", th ? ",T_wall_K,T_centre_K" : "", mt ? ",wall_vapour" : "");
  const hb_sample *p = hb_solver_series(solver);
  for (size_t i = 0; i < hb_solver_series_length(solver); i++) {
    fprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", p[i].t, p[i].R, p[i].Rdot, p[i].Rddot,
            p[i].pB, p[i].pinf, p[i].E);
    if (emit) {
      fprintf(fp, ",%.17g", p[i].p_emit);
    }
    if (th) {
      fprintf(fp, ",%.17g,%.17g", p[i].T_wall, p[i].T_centre);
    }
    if (mt) {
      fprintf(fp, ",%.17g", p[i].wall_vapour);
    }
    fputc('\n', fp);
  }
  return ferror(fp) ? HB_E_IO : 0;
}

int hb_profiles_write_csv(const hb_solver *solver, FILE *fp) {
  fprintf(fp, "t_s,R_m,r_m,hoop_stretch,tau_rr_Pa,tau_tt_Pa,visc_rr_Pa,visc_tt_Pa,p_Pa\n");
  const hb_profile *pr = hb_solver_profiles(solver);
  for (size_t k = 0; k < hb_solver_profile_count(solver); k++) {
    const hb_profile *p = &pr[k];
    for (int i = 0; i < p->n; i++) {
      fprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", p->t, p->R, p->r[i],
              p->stretch[i], p->tau_rr[i], p->tau_tt[i], p->visc_rr[i], p->visc_tt[i], p->p[i]);
    }
  }
  return ferror(fp) ? HB_E_IO : 0;
}
