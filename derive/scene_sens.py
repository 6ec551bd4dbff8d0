"""Forward-sensitivity right-hand side: generated/hb_km_sens.h from the one symbolic equation.

The bubble-wall equation of derive/scene_rhs.py (km_lhs_rhs: Keller–Miksis (2.19)–(2.20) with the
errata, Rayleigh–Plesset (2.17) at ic = 0), in x = R/R0, v = Rdot/U, written as
Rddot_h = F = rhs/lhs, is differentiated symbolically with respect to the state (x, v), to every
dimensionless group (ic = U/c, mu_h, S_h, pv_h, pG_h, k3 = 3k) and to the elastic term and its
stretch derivative (E, dE, both / p0) taken as independent inputs.  The library
(src/lib/hb_sens.c) chains these with dE/dL, d2E/dL2 and dE/dtheta of the model and with the
derivatives of the groups with respect to the scene's keys:

    d s/dtau = (s_v, F_x s_x + F_v s_v + sum_q F_q dq/dtheta),   F_x = dF/dx + F_E dE + F_dE d2E.

Usage:  python3 -m derive.scene_sens             (rewrite generated/hb_km_sens.h)
        python3 -m derive.scene_sens --check     (fail if the committed header is stale)
"""

from __future__ import annotations

import sys
from pathlib import Path

import sympy as sp

from derive.cprinter import HbCPrinter, cse_block
from derive.outfile import generated_main
from derive.scene_rhs import km_lhs_rhs

HEADER = Path(__file__).resolve().parent.parent / "generated" / "hb_km_sens.h"
GENERATOR = "hyperbubble derive scene_sens 0.1.0 (python3 -m derive.scene_sens)"

# Inputs whose partial derivative is emitted, in the order of out[1..] (enum HB_KS_*).
WRT = ["x", "v", "ic", "mu", "S", "pv", "pG", "k3", "E", "dE", "pinf", "dpinf"]
# The groups, in the order of the g[] argument.
GROUPS = ["ic", "mu", "S", "pv", "pG", "k3"]


def emit() -> str:
    sym = {n: sp.Symbol(n, real=True) for n in WRT}
    x = sp.Symbol("x", positive=True)
    sym["x"] = x
    gas = sym["pG"] * sp.Pow(x, -sym["k3"])
    lhs, rhs = km_lhs_rhs(x, sym["v"], sym["ic"], sym["mu"], sym["S"], sym["pv"], gas, sym["k3"],
                          sym["E"], sym["dE"], sym["pinf"], sym["dpinf"])
    exprs = [lhs, rhs]
    for n in WRT:
        exprs += [sp.diff(lhs, sym[n]), sp.diff(rhs, sym[n])]
    p = HbCPrinter()
    reps, red = cse_block(exprs, prefix="t")
    body = [f"  const double {s} = {p.doprint(e)};" for s, e in reps]
    body.append(f"  const double lhs = {p.doprint(red[0])};")
    body.append(f"  const double F = ({p.doprint(red[1])}) / lhs;")
    body.append("  out[HB_KS_F] = F;")
    for i, n in enumerate(WRT):
        dl, dr = red[2 + 2 * i], red[3 + 2 * i]
        if dl == 0:
            body.append(f"  out[HB_KS_{n.upper()}] = ({p.doprint(dr)}) / lhs;")
        else:
            body.append(f"  out[HB_KS_{n.upper()}] = (({p.doprint(dr)}) - F * ({p.doprint(dl)})) / lhs;")
    enum = ",\n".join(["  HB_KS_F = 0"] + [f"  HB_KS_{n.upper()} = {i + 1}" for i, n in enumerate(WRT)]
                      + [f"  HB_KS_N = {len(WRT) + 1}"])
    unpack = "\n".join(f"  const double {g} = g[{i}];" for i, g in enumerate(GROUPS))
    return f"""/*
 * GENERATED FILE - DO NOT EDIT. Partial derivatives of the bubble-wall equation.
 * Generator: {GENERATOR}, sympy {sp.__version__}
 * Equation:  derive/scene_rhs.py km_lhs_rhs (RP 2.17 / KM 2.19-2.20 with errata), as src/lib/hb_equations.c
 * Regenerate: python3 -m derive.scene_sens   (check: python3 -m derive.scene_sens --check)
 */
/* clang-format off */
#ifndef HB_KM_SENS_H
#define HB_KM_SENS_H

#include <math.h>

/* out[HB_KS_F] = Rddot_h = rhs/lhs; out[HB_KS_<q>] = its partial derivative with respect to q */
enum {{
{enum}
}};

/* Groups, in the order of g[]: ic = U/c, mu = mu/(rho U R0), S = S/(p0 R0), pv = p_v/p0,
 * pG = p_G0/p0, k3 = 3k.  E, dE: E(x)/p0 and (dE/dL)(x)/p0; pinf, dpinf: p_inf/p0 and its
 * tau-derivative.  x > 0 inside the model's domain (the caller checks, as hb_rhs does). */
static inline void hb_km_sens(double x, double v, const double g[6], double E, double dE,
                              double pinf, double dpinf, double out[HB_KS_N]) {{
{unpack}
{chr(10).join(body)}
}}

#endif /* HB_KM_SENS_H */
"""


def main(argv: list[str]) -> int:
    return generated_main(HEADER, emit(), argv, "python3 -m derive.scene_sens", "fit.sensitivities", sp.__version__)

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
