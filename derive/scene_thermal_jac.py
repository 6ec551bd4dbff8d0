"""Pointwise partial derivatives of the thermal gas model: generated/hb_thermal_jac_pt.h.

The dry gas below, the gas with vapour ((V1)-(V4) of docs/thermal.md, `vapour_model`) on the
same cold-liquid wall, assembled the same way with the vapour fraction's nodes as a second field,
and the dry gas with conduction in the medium (`medium_model`: the medium's rate and the wall
temperature of the flux condition, whose derivative carries every node's influence on the wall).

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
from derive.outfile import generated_main
from derive.scene_rhs import km_wall_lhs_rhs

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


VWALL_WRT = ["x", "v", "p", "s", "sk", "kw", "f0"]
VNODE_WRT = ["x", "v", "p", "pd", "phi", "k", "fp", "lap", "kp", "lapk", "fa"]
MIX_WRT = ["phi", "k"]


def vapour_model() -> tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr, dict[str, sp.Symbol]]:
    """(pd, F_phi, F_k, f) of the gas with vapour on the cold-liquid wall, docs/thermal.md
    (V1)-(V4): m = R_mix/R_g = 1 + k (r_v - 1), f = K_mix/K_gas, theta' = fp/K~_gas; the wall's
    k_w (V3) and f_0 enter (V1) as inputs, dp/dtau (pd) enters the field equations as one."""
    names = ["v", "s", "sk", "pd", "fp", "lap", "kp", "lapk", "fa", "y", "g", "chi", "ka", "kb",
             "kva", "kvb", "dl", "rv", "k", "kw", "f0"]
    sym = {n: sp.Symbol(n, real=True) for n in names}
    for n in ["x", "p", "phi"]:
        sym[n] = sp.Symbol(n, positive=True)
    x, v, p, phi, k = sym["x"], sym["v"], sym["p"], sym["phi"], sym["k"]
    g, chi, ka, kb, kva, kvb, dl, rv = (sym[n] for n in ["g", "chi", "ka", "kb", "kva", "kvb", "dl", "rv"])
    s, sk, kw, f0, pd, y = (sym[n] for n in ["s", "sk", "kw", "f0", "pd", "y"])
    fp, lap, kp, lapk, fa = (sym[n] for n in ["fp", "lap", "kp", "lapk", "fa"])
    mw = 1 + kw * (rv - 1)
    pdw = 3 / x * (-g * p * v + (g - 1) * chi * f0 * s / x
                   + g * p * dl * rv / mw * sk / (x * (1 - kw)))                  # (V1)
    theta = 1 + 2 * phi / (1 + sp.sqrt(1 + 2 * ka * phi))                       # (T5)
    Kg, Kv = ka * theta + kb, kva * theta + kvb
    f = (k * Kv + (1 - k) * Kg) / Kg
    m = 1 + k * (rv - 1)
    tp = fp / Kg
    div = f * lap + fa * fp
    u = ((g - 1) * chi * f * fp / x - x * y * pd / 3) / (g * p) + dl * (rv - 1) / m * kp / x  # (V2)
    dth = ((g - 1) * theta / (g * p) * (pd + chi * div / x**2)
           + dl * (rv - 1) / m * kp * tp / x**2 - (u - y * v) * tp / x)          # (V4), T
    fphi = Kg * dth
    fk = dl / x**2 * (lapk - ((rv - 1) / m * kp + tp / theta) * kp) - (u - y * v) * kp / x  # (V4), k
    return pdw, fphi, fk, f, sym


MEDIUM_WRT = ["x", "v", "a", "b"]
MWALL_WRT = ["G", "H"]


def medium_model() -> tuple[sp.Expr, sp.Expr, dict[str, sp.Symbol]]:
    """Conduction in the medium, dry gas (docs/thermal.md (M1)-(M4)): the rate of psi at a
    medium node s = r/R of a = psi_s, b = psi_ss there, and the wall's e = theta_w - 1 solved
    from the flux condition (M3) d1_00 phi_w + G = km (e1_00 e + H), phi_w = e (1 + ka e/2),
    as the root of a2 e^2 + a1 e + a0 = 0 that src/lib/hb_thermal.c takes (no cancellation)."""
    names = ["v", "a", "b", "chim", "qv", "G", "H", "d00", "e00", "ka", "km"]
    sym = {n: sp.Symbol(n, real=True) for n in names}
    for n in ["x", "s"]:
        sym[n] = sp.Symbol(n, positive=True)
    x, v, a, b, sn, chim, qv = (sym[n] for n in ["x", "v", "a", "b", "s", "chim", "qv"])
    rate = v / x * (sn - 1 / sn**2) * a + chim / x**2 * (b + 2 * a / sn) + qv * v**2 / (x**2 * sn**6)  # (M1)
    G, H, d00, e00, ka, km = (sym[n] for n in ["G", "H", "d00", "e00", "ka", "km"])
    a2, a1, a0 = d00 * ka / 2, d00 - km * e00, G - km * H
    e = -2 * a0 / (a1 + sp.sqrt(a1**2 - 4 * a2 * a0))                                        # (M3)
    return rate, e, sym


VMWALL_WRT = ["e", "G", "H", "Gk", "p"]
VMVAL_WRT = ["e", "p"]


def vapour_medium_wall() -> tuple[sp.Expr, list[sp.Expr], dict[str, sp.Symbol]]:
    """With vapour and conduction in the medium: the residual of the wall energy balance (M3')
    in e = theta_w - 1, whose root src/lib/hb_thermal.c finds by the secant method, so that
    de/dz = -R_z/R_e (implicit function), and the wall values it sets: phi_w (T5), k_w at
    saturation at T_w (V3) and f_0 = K_mix/K_gas there, as functions of (e, p)."""
    names = ["G", "H", "Gk", "d00", "e00", "ka", "kb", "kva", "kvb", "km", "lam", "rv", "psa",
             "psb"]
    sym = {n: sp.Symbol(n, real=True) for n in names}
    for n in ["p", "e"]:
        sym[n] = sp.Symbol(n, real=True)
    e, p, G, H, Gk = (sym[n] for n in ["e", "p", "G", "H", "Gk"])
    d00, e00, ka, kb, kva, kvb, km, lam, rv, psa, psb = (
        sym[n] for n in ["d00", "e00", "ka", "kb", "kva", "kvb", "km", "lam", "rv", "psa", "psb"])
    tw = 1 + e
    phiw = e * (1 + ka * e / 2)                                                  # (T5)
    kw = 1 / (1 + rv * (p / (psa * sp.exp(-psb / tw)) - 1))                      # (V3)
    Kg, Kv = ka * tw + kb, kva * tw + kvb
    fw = (kw * Kv + (1 - kw) * Kg) / Kg
    mw = 1 + kw * (rv - 1)
    kp = d00 * kw + Gk
    res = km * (e00 * e + H) - fw * (d00 * phiw + G) - lam * p / (mw * tw) * kp / (1 - kw)  # (M3')
    return res, [phiw, kw, fw], sym


KM_WRT = ["x", "v", "pB", "dpB", "E", "dE"]


def wall_equation() -> tuple[sp.Expr, dict[str, sp.Symbol]]:
    """The row of v: Rddot = rhs/lhs of the one symbolic Keller-Miksis / Rayleigh-Plesset
    (derive/scene_rhs.py km_wall_lhs_rhs) with the thermal gas's p_B = p and dp_B/dtau = pd."""
    names = ["v", "pB", "dpB", "E", "dE", "pinf", "dpinf", "ic", "mu", "S"]
    sym = {n: sp.Symbol(n, real=True) for n in names}
    sym["x"] = sp.Symbol("x", positive=True)
    lhs, rhs = km_wall_lhs_rhs(*(sym[n] for n in ["x", "v", "ic", "mu", "S", "pB", "dpB", "E", "dE",
                                                  "pinf", "dpinf"]))
    return rhs / lhs, sym


def c_function(p: HbCPrinter, name: str, args: str, doc: str, exprs: list[tuple[str, sp.Expr]],
               sym: dict[str, sp.Symbol], wrts: list[list[str]]) -> str:
    """static inline void name(args, out[]): for each (label, expr) its value and its partials
    with respect to the names of the matching wrts entry, in order."""
    flat, labels = [], []
    for (label, e), wrt in zip(exprs, wrts):
        flat.append(e)
        labels.append(f"{label}")
        for n in wrt:
            flat.append(sp.diff(e, sym[n]))
            labels.append(f"d{label}/d{n}")
    reps, red = cse_block(flat, prefix="t")
    body = [f"  const double {s} = {p.doprint(e)};" for s, e in reps]
    for i, (lab, e) in enumerate(zip(labels, red)):
        body.append(f"  out[{i}] = {p.doprint(e)}; /* {lab} */")
    return f"""/* {doc} */
static inline void {name}({args}, double out[{len(flat)}]) {{
{chr(10).join(body)}
}}"""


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
    vpd, vfphi, vfk, vf, vs = vapour_model()
    blocks.append(c_function(
        p, "hb_thermal_pt_vwall",
        "double x, double v, double p, double s, double sk, double kw, double f0, double g,\n"
        "                                       double chi, double dl, double rv",
        "with vapour, cold wall: dp/dtau (V1) of the wall gradients s = phi'(1), sk = k'(1), k_w "
        "and f_0 = K_mix/K_gas there: out[0] the value, out[1 ..] its partials",
        [("pd", vpd)], vs, [VWALL_WRT]))
    blocks.append(c_function(
        p, "hb_thermal_pt_vnode",
        "double x, double v, double p, double pd, double phi, double k, double fp,\n"
        "                                       double lap, double kp, double lapk, double fa, double y, double g,\n"
        "                                       double chi, double ka, double kb, double kva, double kvb,\n"
        "                                       double dl, double rv",
        "with vapour: dphi_j/dtau and dk_j/dtau (V4) at a node, of pd = dp/dtau, fp = phi', lap, "
        "kp = k', lapk (as lap) and fa = (K_mix/K_gas)': out[0] dphi, out[1 .. 11] its partials, "
        "out[12] dk, out[13 .. 23] its partials (in the order x, v, p, pd, phi, k, fp, lap, kp, "
        "lapk, fa)",
        [("fphi", vfphi), ("fk", vfk)], vs, [VNODE_WRT, VNODE_WRT]))
    mrate, me, ms = medium_model()
    blocks.append(c_function(
        p, "hb_thermal_pt_medium",
        "double x, double v, double a, double b, double s, double chim, double qv",
        "conduction in the medium (M1): dpsi/dtau at a node s = r/R of a = psi_s and b = psi_ss: "
        "out[0] the value, out[1 ..] d/dx, d/dv, d/da, d/db",
        [("psi", mrate)], ms, [MEDIUM_WRT]))
    blocks.append(c_function(
        p, "hb_thermal_pt_mwall",
        "double G, double H, double d00, double e00, double ka, double km",
        "the wall with conduction in the medium (M3): e = theta_w - 1 of G = D1_0 . phi and "
        "H = E1_0 . psi over the inner nodes: out[0] e, out[1] de/dG, out[2] de/dH",
        [("e", me)], ms, [MWALL_WRT]))
    vres, vvals, vms = vapour_medium_wall()
    blocks.append(c_function(
        p, "hb_thermal_pt_vmwall",
        "double e, double p, double G, double H, double Gk, double d00, double e00,\n"
        "                                        double ka, double kb, double kva, double kvb, double km,\n"
        "                                        double lam, double rv, double psa, double psb",
        "with vapour and conduction in the medium: the wall balance (M3') R(e) of G = D1_0 . phi, "
        "H = E1_0 . psi, Gk = D1_0 . k over the inner nodes and p: out[0] R, out[1 ..] dR/de, "
        "dR/dG, dR/dH, dR/dGk, dR/dp; then phi_w, k_w and f_0 = K_mix/K_gas at the wall, each "
        "followed by its d/de and d/dp (out[6 .. 14])",
        [("R", vres), ("phiw", vvals[0]), ("kw", vvals[1]), ("f0", vvals[2])], vms,
        [VMWALL_WRT, VMVAL_WRT, VMVAL_WRT, VMVAL_WRT]))
    F, ks = wall_equation()
    blocks.append(c_function(
        p, "hb_thermal_pt_km",
        "double x, double v, double pB, double dpB, double E, double dE, double pinf,\n"
        "                                    double dpinf, double ic, double mu, double S",
        "the wall equation with the thermal gas's p_B (km_wall of src/lib/hb_equations.c): "
        "out[0] Rddot = dv/dtau, out[1 ..] d/dx, d/dv, d/dpB, d/ddpB, d/dE, d/ddE (E, dE: E(x)/p0 "
        "and dE/dL/p0)",
        [("F", F)], ks, [KM_WRT]))
    blocks.append(c_function(
        p, "hb_thermal_pt_mix", "double phi, double k, double ka, double kb, double kva, double kvb",
        "f = K_mix/K_gas at a node of (phi, k): out[0] f, out[1] df/dphi, out[2] df/dk",
        [("f", vf)], vs, [MIX_WRT]))
    return f"""/*
 * GENERATED FILE - DO NOT EDIT. Pointwise partial derivatives of the thermal gas model.
 * Generator: {GENERATOR}, sympy {sp.__version__}
 * Equations: docs/thermal.md (T1)-(T3), (T5), (V1)-(V4), (M1)-(M3), as src/lib/hb_thermal.c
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
    return generated_main(HEADER, emit(), argv, "python3 -m derive.scene_thermal_jac", "thermal.test_thermal_jac", sp.__version__)

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
