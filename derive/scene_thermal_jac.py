"""Pointwise partial derivatives of the thermal gas model: generated/hb_thermal_jac_pt.h.

The homobaric gas of docs/thermal.md (Prosperetti, Crum & Commander 1988), dry, cold-liquid
wall, in the Kirchhoff variable phi (T5) on the collocation nodes y_j = r/R, dimensionless as
src/lib/hb_thermal.c (x = R/R0, v = Rdot/U, p = p_B/p0, chi = K(T_inf) T_inf/(R0 U p0)):

    pd  = (3/x) [(g - 1) chi s/x - g p v]                                     (T1)
    u   = [(g - 1) chi fp/x - x y pd/3] / (g p)                               (T2)
    f   = K~ (g - 1) theta/(g p) [pd + chi lap/x^2] - (u - y v) fp/x           (T3, in phi)
    theta = 1 + 2 phi/(1 + sqrt(1 + 2 ka phi)),  K~ = ka theta + kb             (T5)

where s = phi'(1) is the wall gradient, fp = phi'(y_j) and lap = phi'' + 2 phi'/y (3 phi'' at
the centre) are the grid's linear operators applied to the nodes.  Each right-hand side is a
function of a few pointwise inputs, so its Jacobian is

    d pd/d phi_k  = pd_s D1[0][k],
    d f_j/d phi_k = f_phi delta_jk + f_fp D[j][k] + f_lap L[j][k] + f_s D1[0][k],

assembled by src/lib/hb_thermal_jac.c from the partials emitted here (sympy differentiates the
statement above; nothing is differentiated by hand).  tests/thermal/test_thermal_jac.c checks
the assembled matrix against central differences of the C right-hand side.

Usage:  python3 -m derive.scene_thermal_jac            (rewrite generated/hb_thermal_jac_pt.h)
        python3 -m derive.scene_thermal_jac --check    (fail if the committed header is stale)
"""

from __future__ import annotations

import sys
from pathlib import Path

import sympy as sp

from derive.cprinter import HbCPrinter, cse_block
from derive.outfile import manifest_sympy, write_or_check

HEADER = Path(__file__).resolve().parent.parent / "generated" / "hb_thermal_jac_pt.h"
GENERATOR = "hyperbubble derive scene_thermal_jac 0.1.0 (python3 -m derive.scene_thermal_jac)"

WALL_WRT = ["x", "v", "p", "s"]
NODE_WRT = ["x", "v", "p", "phi", "fp", "lap", "s"]


def model() -> tuple[sp.Expr, sp.Expr, dict[str, sp.Symbol]]:
    """(pd, f) of (T1)-(T3) and their symbols."""
    names = ["v", "s", "fp", "lap", "y", "g", "chi", "ka", "kb"]
    sym = {n: sp.Symbol(n, real=True) for n in names}
    for n in ["x", "p", "phi"]:
        sym[n] = sp.Symbol(n, positive=True)
    x, v, p, phi, s = sym["x"], sym["v"], sym["p"], sym["phi"], sym["s"]
    fp, lap, y, g, chi, ka, kb = (sym[n] for n in ["fp", "lap", "y", "g", "chi", "ka", "kb"])
    pd = 3 / x * ((g - 1) * chi * s / x - g * p * v)                        # (T1)
    theta = 1 + 2 * phi / (1 + sp.sqrt(1 + 2 * ka * phi))                   # (T5)
    K = ka * theta + kb
    u = ((g - 1) * chi * fp / x - x * y * pd / 3) / (g * p)                 # (T2)
    f = K * (g - 1) * theta / (g * p) * (pd + chi * lap / x**2) - (u - y * v) * fp / x  # (T3)
    return pd, f, sym


def emit() -> str:
    pd, f, sym = model()
    p = HbCPrinter()
    blocks = []
    for name, expr, wrt, args, doc in [
        ("hb_thermal_pt_wall", pd, WALL_WRT, "double x, double v, double p, double s, double g, double chi",
         "dp/dtau (T1) and its partials"),
        ("hb_thermal_pt_node", f, NODE_WRT,
         "double x, double v, double p, double phi, double fp, double lap, double s, double y,\n"
         "                                      double g, double chi, double ka, double kb",
         "dphi_j/dtau (T3) at a node and its partials"),
    ]:
        exprs = [expr] + [sp.diff(expr, sym[n]) for n in wrt]
        reps, red = cse_block(exprs, prefix="t")
        body = [f"  const double {s} = {p.doprint(e)};" for s, e in reps]
        body.append(f"  out[0] = {p.doprint(red[0])};")
        for i, n in enumerate(wrt):
            body.append(f"  out[{i + 1}] = {p.doprint(red[i + 1])}; /* d/d{n} */")
        outs = ", ".join(f"{i + 1}: d/d{n}" for i, n in enumerate(wrt))
        blocks.append(f"""/* {doc}: out[0] the value; {outs} */
static inline void {name}({args}, double out[{len(wrt) + 1}]) {{
{chr(10).join(body)}
}}""")
    return f"""/*
 * GENERATED FILE - DO NOT EDIT. Pointwise partial derivatives of the thermal gas model.
 * Generator: {GENERATOR}, sympy {sp.__version__}
 * Equations: docs/thermal.md (T1)-(T3), (T5), as src/lib/hb_thermal.c (dry gas, cold-liquid wall)
 * Regenerate: python3 -m derive.scene_thermal_jac   (check: python3 -m derive.scene_thermal_jac --check)
 */
/* clang-format off */
#ifndef HB_THERMAL_JAC_PT_H
#define HB_THERMAL_JAC_PT_H

#include <math.h>

/* x = R/R0 > 0, v = Rdot/U, p = p_B/p0 > 0, s = phi'(1), phi at the node (1 + 2 ka phi > 0),
 * fp = phi'(y), lap = phi'' + 2 phi'/y (3 phi'' at the centre), y the node, g = gamma,
 * chi = K(T_inf) T_inf/(R0 U p0), K/K(T_inf) = ka theta + kb (derive/scene_thermal_jac.py) */

{(chr(10) + chr(10)).join(blocks)}

#endif /* HB_THERMAL_JAC_PT_H */
"""


def main(argv: list[str]) -> int:
    text = emit()
    check = "--check" in argv
    made_with = manifest_sympy(HEADER.parent) if check else None
    if made_with is not None and made_with != sp.__version__:
        # bytes are compared only under the sympy generated/ was made with (MANIFEST); the
        # header's numbers are checked against the C right-hand side by thermal.test_thermal_jac
        print(f"hb_thermal_jac_pt.h: generated/ was made with sympy {made_with}, this is "
              f"{sp.__version__}: byte comparison skipped (exit 77)")
        return 77
    return write_or_check(HEADER, text, check, "python3 -m derive.scene_thermal_jac")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
