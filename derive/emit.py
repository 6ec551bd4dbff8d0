"""Emit C for verified models: generated/hb_model_<name>.h, the registry, MANIFEST, reference data.

Output is deterministic: no timestamps, sorted inputs, CSE with numbered names; regenerating gives
byte-identical files.  Every file carries a banner (generator, spec and hash, verified accuracy).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from . import __version__
from .cprinter import HbCPrinter, c_body
from .elastic import NEAR, NEAR_NODES, QUADRATURE, ElasticTerm, gauss_legendre
from .mechanics import I1_of_lam, I2_of_lam, I1s, I2s, L, Mechanics, lam
from .cescape import c_comment_text, c_string_literal
from .spec import ModelSpec
from .verify import Report

ABI_VERSION = 2


@dataclass
class Built:
    spec: ModelSpec
    mech: Mechanics
    term: ElasticTerm
    report: Report
    spec_rel: str          # spec path as written into banners


def c_string(s: str) -> str:
    return c_string_literal(s)


def c_double(v: float) -> str:
    if v == float("inf"):
        return "INFINITY"
    if v == float("-inf"):
        return "-INFINITY"
    r = repr(float(v))
    return r if ("e" in r or "." in r or "n" in r) else r + ".0"


def ascii_comment(s: str) -> str:
    """Text for a C comment (derive/cescape.py: no */, /*, trigraph, newline or non-ASCII)."""
    return c_comment_text(s)


def banner(b: Built, what: str) -> str:
    r = b.report
    import sympy
    acc = (f"max |E - E_mp|/max(|E_mp|, eta|L-1|) = {r.max_err_E:.2e} (at L = {r.where_E:.9g}); "
           f"max |dE/dL - g_mp|/max(|g_mp|, eta) = {r.max_err_dE:.2e} (at L = {r.where_dE:.9g})")
    method = "closed form" if b.term.method == "closed_form" else \
        f"adaptive {QUADRATURE['nodes']}-point Gauss-Legendre in s = ln(lambda) ({b.term.note})"
    lines = [
        f"GENERATED FILE - DO NOT EDIT. {what}",
        f"Generator: hyperbubble derive {__version__} (python3 -m derive), sympy {sympy.__version__}",
        f"Spec:      {b.spec_rel}",
        f"Spec hash: sha256 {b.spec.sha256}",
        f"Law:       {b.spec.law} = {b.spec.law_expr}",
        f"E(L):      {method}",
        f"Verified:  {acc}",
        f"           over {r.n_points} stretches in [1e-3, 1e3] within the domain, parameters at",
        "           their defaults; float64 mirror of this code vs mpmath at 30+ digits.",
        "Regenerate: cmake --build <build> --target regenerate",
    ]
    return "/*\n" + "\n".join((" * " + ascii_comment(x)).rstrip() for x in lines) + "\n */\n"


def _params_decl(spec: ModelSpec, used: set) -> str:
    out = []
    for i, prm in enumerate(spec.parameters):
        if prm.symbol in used:
            out.append(f"  const double {prm.symbol} = p[{i}]; /* {prm.name}, {ascii_comment(prm.unit)} */")
    return "\n".join(out)


def _fn(spec, name: str, var: str, expr: sp.Expr, doc: str, prefix: str) -> str:
    """static inline double PREFIX_NAME(double VAR, const double *p): expr, after CSE."""
    expr = expr.subs(L, sp.Symbol(var, positive=True)) if var != "L" else expr
    used = expr.free_symbols
    decl = _params_decl(spec, used)
    unused_p = "" if any(p.symbol in used for p in spec.parameters) else "  (void)p;\n"
    unused_v = "" if sp.Symbol(var, positive=True) in used else f"  (void){var};\n"
    body = c_body([expr], ["const double r_"])
    return (f"/* {doc} */\nstatic inline double {prefix}_{name}(double {var}, const double *p) {{\n"
            f"{unused_p}{unused_v}{decl + chr(10) if decl else ''}{body}\n  return r_;\n}}\n")


def _nodes(name: str, nodes) -> str:
    xs = ", ".join(c_double(x) for x, _ in nodes)
    ws = ", ".join(c_double(w) for _, w in nodes)
    return (f"static const double {name}_x[{len(nodes)}] = {{{xs}}};\n"
            f"static const double {name}_w[{len(nodes)}] = {{{ws}}};\n")


def _dp_fill(s, P: str) -> str:
    if not s.parameters:
        return "  (void)L;\n  (void)p;\n  (void)dE_dp;\n  (void)dg_dp;\n"
    return "".join(f"  dE_dp[{j}] = {P}_E_dp{j}(L, p);\n  dg_dp[{j}] = {P}_g_dp{j}(L, p);\n"
                   for j in range(len(s.parameters)))


def _emit_dp(b: Built) -> str:
    """dE/dp_j and d(dE/dL)/dp_j for every parameter: sympy differentiates the same E and g the
    header evaluates; E's near-reference branch and the quadrature integrate dg/dp_j exactly as
    they integrate g (the derivative under the integral)."""
    s, t = b.spec, b.term
    P = f"hb_{s.name}"
    out = []
    for j, prm in enumerate(s.parameters):
        x = prm.symbol
        name = f"{prm.name}, p[{j}]"
        if t.g_singular:
            out.append(_fn(s, f"dD_dp{j}", "lam", sp.diff(t.dD, x), f"d2(T_tt - T_rr)/dlam d({name})", P))
            out.append(_fn(s, f"g_direct_dp{j}", "L", sp.diff(t.g, x), f"d g_direct/d({name}); 0/0 at L = 1", P))
            out.append(f"""/* d g/d({name}): near L = 1 from int_0^1 dD'/dp (1 + t h) dt, as g. */
static inline double {P}_g_dp{j}(double L, const double *p) {{
  if (fabs(L - 1.0) < {c_double(NEAR)}) {{
    const double q = hb_gl_sum({P}_dD_dp{j}, 1.0, L - 1.0, p, {NEAR_NODES}, {P}_near_x, {P}_near_w);
    return 2.0 * q / (L * (L * L + L + 1.0));
  }}
  return {P}_g_direct_dp{j}(L, p);
}}
""")
        else:
            out.append(_fn(s, f"g_dp{j}", "L", sp.diff(t.g, x), f"d(dE/dL)/d({name})", P))
        if t.method == "closed_form" and t.E_rational:
            out.append(_fn(s, f"E_dp{j}", "L", sp.diff(t.E, x), f"dE/d({name}), closed form", P))
        elif t.method == "closed_form":
            out.append(_fn(s, f"E_closed_dp{j}", "L", sp.diff(t.E, x), f"dE/d({name}), closed form (cancels near L = 1)", P))
            out.append(f"""/* dE/d({name}).  Near L = 1: h int_0^1 dg/dp (1 + t h) dt, as E. */
static inline double {P}_E_dp{j}(double L, const double *p) {{
  if (fabs(L - 1.0) < {c_double(NEAR)}) {{
    return (L - 1.0) * hb_gl_sum({P}_g_dp{j}, 1.0, L - 1.0, p, {NEAR_NODES}, {P}_near_x, {P}_near_w);
  }}
  return {P}_E_closed_dp{j}(L, p);
}}
""")
        else:
            q = QUADRATURE
            out.append(f"""/* dE/d({name}) = int_1^L dg/dp, as E (the derivative under the integral); near L = 1,
 * where dg/dp cancels to rounding and the adaptive test could not be met, one fixed panel. */
static inline double {P}_E_dp{j}(double L, const double *p) {{
  if (fabs(L - 1.0) < {c_double(NEAR)}) {{
    return (L - 1.0) * hb_gl_sum({P}_g_dp{j}, 1.0, L - 1.0, p, {NEAR_NODES}, {P}_near_x, {P}_near_w);
  }}
  return hb_quad_log({P}_g_dp{j}, L, p, {q['nodes']}, {P}_quad_x, {P}_quad_w, {c_double(q['panel'])}, {c_double(q['rtol'])}, {q['max_depth']});
}}
""")
    return "\n".join(out)


def emit_header(b: Built) -> str:
    s, t, m = b.spec, b.term, b.mech
    P = f"hb_{s.name}"
    guard = f"HB_MODEL_{s.name.upper()}_H"
    out = [banner(b, f"Model '{s.name}'."), f"#ifndef {guard}\n#define {guard}\n",
           "#include <math.h>\n", '#include "hb_model.h"', '#include "hb_model_support.h"\n']
    out.append(f"/* {ascii_comment(s.description)}\n * Reference: {ascii_comment(s.reference)} */\n")
    enum = [f"  HB_{s.name.upper()}_{prm.name.upper()} = {i}," for i, prm in enumerate(s.parameters)]
    out.append("enum {\n" + "\n".join(enum + [f"  HB_{s.name.upper()}_N_PARAMS = {len(s.parameters)}"]) + "\n};\n")
    # (quadrature models: dE/dp near L = 1, where their integrands cancel, _emit_dp)
    needs_near = t.g_singular or t.method == "quadrature" or (t.method == "closed_form" and not t.E_rational)
    if needs_near:
        out.append("/* Gauss-Legendre nodes on [0, 1] for the near-reference branch (derive/elastic.py) */")
        out.append(_nodes(f"{P}_near", gauss_legendre(NEAR_NODES)))
    if t.method == "quadrature":
        out.append("/* Gauss-Legendre nodes on [0, 1] for the quadrature of E */")
        out.append(_nodes(f"{P}_quad", gauss_legendre(QUADRATURE["nodes"])))
    out.append(_fn(s, "shear_modulus_", "L", s.shear_modulus, "linear shear modulus eta, Pa", P))
    out.append(f"static inline double {P}_shear_modulus(const double *p) {{\n  return {P}_shear_modulus_(1.0, p);\n}}\n")
    out.append(_fn(s, "D", "lam", t.D, "T_tt - T_rr at hoop stretch lam, Pa", P))
    if t.g_singular:
        out.append(_fn(s, "dD", "lam", t.dD, "d(T_tt - T_rr)/dlam", P))
        out.append(_fn(s, "d2D", "lam", t.d2D, "d2(T_tt - T_rr)/dlam2", P))
        out.append(_fn(s, "g_direct", "L", t.g, "2 (T_tt - T_rr)/(L (L^3 - 1)); 0/0 at L = 1", P))
        out.append(_fn(s, "dg_direct", "L", t.dg, "derivative of g_direct", P))
        out.append(f"""/* dE/dL = g(L).  Near L = 1: D/(L-1) = int_0^1 D'(1 + t h) dt, no cancellation. */
static inline double {P}_g(double L, const double *p) {{
  if (fabs(L - 1.0) < {c_double(NEAR)}) {{
    const double q = hb_gl_sum({P}_dD, 1.0, L - 1.0, p, {NEAR_NODES}, {P}_near_x, {P}_near_w);
    return 2.0 * q / (L * (L * L + L + 1.0));
  }}
  return {P}_g_direct(L, p);
}}

/* d2E/dL2 = g'(L); near L = 1 from q = int_0^1 D'(1+th) dt and q' = int_0^1 t D''(1+th) dt. */
static inline double {P}_dg(double L, const double *p) {{
  if (fabs(L - 1.0) < {c_double(NEAR)}) {{
    const double h = L - 1.0;
    double q = 0.0, qp = 0.0;
    for (int i = 0; i < {NEAR_NODES}; i++) {{
      const double x = 1.0 + {P}_near_x[i] * h;
      q += {P}_near_w[i] * {P}_dD(x, p);
      qp += {P}_near_w[i] * {P}_near_x[i] * {P}_d2D(x, p);
    }}
    const double c = L * (L * L + L + 1.0), dc = 3.0 * L * L + 2.0 * L + 1.0;
    return 2.0 * qp / c - 2.0 * q * dc / (c * c);
  }}
  return {P}_dg_direct(L, p);
}}
""")
    else:
        out.append(_fn(s, "g", "L", t.g, "dE/dL = g(L) = 2 (T_tt - T_rr)/(L (L^3 - 1)), Pa", P))
        out.append(_fn(s, "dg", "L", t.dg, "d2E/dL2 = g'(L), Pa", P))
    if t.method == "closed_form" and t.E_rational:
        out.append(_fn(s, "E", "L", t.E, "elastic term E(L), Pa: closed form, factored (exact near L = 1)", P))
    elif t.method == "closed_form":
        out.append(_fn(s, "E_closed", "L", t.E, "elastic term E(L), Pa: closed form (cancels near L = 1)", P))
        out.append(f"""/* E(L), Pa.  Near L = 1: E = h int_0^1 g(1 + t h) dt (Gauss-Legendre), closed form elsewhere. */
static inline double {P}_E(double L, const double *p) {{
  if (fabs(L - 1.0) < {c_double(NEAR)}) {{
    return (L - 1.0) * hb_gl_sum({P}_g, 1.0, L - 1.0, p, {NEAR_NODES}, {P}_near_x, {P}_near_w);
  }}
  return {P}_E_closed(L, p);
}}
""")
    else:
        q = QUADRATURE
        out.append(f"""/* E(L) = int_1^L g, Pa: adaptive Gauss-Legendre in s = ln(lambda) (no closed form). */
static inline double {P}_E(double L, const double *p) {{
  return hb_quad_log({P}_g, L, p, {q['nodes']}, {P}_quad_x, {P}_quad_w, {c_double(q['panel'])}, {c_double(q['rtol'])}, {q['max_depth']});
}}
""")
    out.append(_emit_dp(b))
    # domain
    if s.constraint is not None:
        margin = s.constraint.subs({I1s: I1_of_lam.subs(lam, L), I2s: I2_of_lam.subs(lam, L)})
        out.append(_fn(s, "margin", "L", margin, f"domain margin, > 0 where the model exists: {ascii_comment(s.constraint_text)}", P))
    check_margin = f"  if (!({P}_margin(L, p) > 0.0)) {{\n    return 0;\n  }}\n" if s.constraint is not None else ""
    out.append(f"""/* Inside the valid interval: model exists and E, dE/dL are finite in double precision. */
static inline int {P}_ok(double L, const double *p) {{
{check_margin}  const double E = {P}_E(L, p), g = {P}_g(L, p);
  return isfinite(E) && isfinite(g) && fabs(E) < 1e300 && fabs(g) < 1e300;
}}

static inline void {P}_domain(const double *p, double *L_min, double *L_max) {{
  *L_min = hb_domain_edge({P}_ok, p, -1.0);
  *L_max = hb_domain_edge({P}_ok, p, +1.0);
}}

static inline void {P}_elastic(double L, const double *p, hb_elastic *out) {{
  out->E = {P}_E(L, p);
  out->dE_dL = {P}_g(L, p);
}}

static inline void {P}_elastic_dp(double L, const double *p, double *dE_dp, double *dg_dp) {{
{_dp_fill(s, P)}}}

static inline void {P}_elastic_d2(double L, const double *p, hb_elastic *out) {{
  out->E = {P}_E(L, p);
  out->dE_dL = {P}_g(L, p);
  out->d2E_dL2 = {P}_dg(L, p);
}}

/* Deviatoric elastic stress at hoop stretch lam: tau_rr = -2D/3, tau_tt = D/3. */
static inline void {P}_stress(double lam, const double *p, double out[2]) {{
  const double d = {P}_D(lam, p);
  out[0] = -2.0 * d / 3.0;
  out[1] = d / 3.0;
}}

extern const hb_model hb_model_{s.name};

#endif /* {guard} */
""")
    return "\n".join(out)


def emit_registry(builts: list[Built], table: str, what: str) -> str:
    names = [b.spec.name for b in builts]
    lines = ["/*", f" * GENERATED FILE - DO NOT EDIT. {ascii_comment(what)}",
             f" * Generator: hyperbubble derive {__version__} (python3 -m derive)",
             " * Models: " + ascii_comment(", ".join(names) if names else "(none)"), " */",
             '#include "hb_registry.h"', ""]
    for b in builts:
        lines.append(f'#include "hb_model_{b.spec.name}.h"')
    lines.append("")
    for b in builts:
        s, r = b.spec, b.report
        P = f"hb_{s.name}"
        if s.parameters:
            lines.append(f"static const hb_param_info {P}_params[] = {{")
            for prm in s.parameters:
                lines.append(f"    {{{c_string(prm.name)}, {c_string(prm.unit)}, {c_string(prm.description)}, "
                             f"{c_double(prm.default)}, {c_double(prm.lo)}, {c_double(prm.hi)}}},")
            lines.append("};")
        method = "closed_form" if b.term.method == "closed_form" else \
            f"quadrature:gauss_legendre_{QUADRATURE['nodes']}_adaptive_log"
        lines += [f"const hb_model hb_model_{s.name} = {{",
                  f"    .abi_version = HB_MODEL_ABI_VERSION,",
                  f"    .name = {c_string(s.name)},",
                  f"    .description = {c_string(s.description)},",
                  f"    .reference = {c_string(s.reference)},",
                  f"    .law = {c_string(s.law if s.law_expr != 0 else 'none')},",
                  f"    .method = {c_string(method)},",
                  f"    .spec_path = {c_string(b.spec_rel)},",
                  f"    .spec_sha256 = {c_string(s.sha256)},",
                  f"    .verified_rel_error = {c_double(float(f'{max(r.max_err_E, r.max_err_dE):.3e}'))},",
                  f"    .n_params = {len(s.parameters)},",
                  f"    .params = {P + '_params' if s.parameters else 'NULL'},",
                  f"    .shear_modulus = {P}_shear_modulus,",
                  f"    .domain = {P}_domain,",
                  f"    .elastic = {P}_elastic,",
                  f"    .elastic_d2 = {P}_elastic_d2,",
                  f"    .elastic_dp = {P}_elastic_dp,",
                  f"    .stress = {P}_stress,",
                  "};", ""]
    lines.append(f"const hb_model *const {table}[] = {{")
    for b in builts:
        lines.append(f"    &hb_model_{b.spec.name},")
    lines.append("    NULL,\n};\n")
    return "\n".join(lines)


def reference_csv(b: Built) -> str:
    """mpmath reference values at the verification stretches, parameters at their defaults."""
    import mpmath
    head = [f"# GENERATED FILE - DO NOT EDIT. mpmath reference values for model '{b.spec.name}'",
            f"# spec {c_comment_text(b.spec_rel)} sha256 {b.spec.sha256}",
            "# parameters: " + ", ".join(f"{p.name}={p.default!r}" for p in b.spec.parameters),
            f"# eta={float(b.spec.shear_modulus.subs(b.spec.defaults()))!r}",
            "L,E,dE_dL,d2E_dL2"]
    rows = []
    for x, E, g, dg in b.report.reference_table:
        rows.append(",".join([repr(x)] + [mpmath.nstr(v, 20, min_fixed=0, max_fixed=0) for v in (E, g, dg)]))
    return "\n".join(head + rows) + "\n"


def write_if_changed(path: Path, text: str) -> bool:
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.exists() and path.read_text() == text:
        return False
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)
    return True
