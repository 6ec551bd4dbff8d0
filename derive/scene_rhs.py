"""Specialised right-hand sides: a resolved scene (JSON from `hyperbubble compile`) -> C.

The equation is exactly the runtime's (src/lib/hb_equations.c): Keller–Miksis (2.19)–(2.20) of
Gaudron, Warnez & Johnsen (2015) with the errata (E/rho in (2.19), 4 mu Rdot/R in (2.20)) and
Rddot solved exactly (the viscous Rddot term of dp_a/dt moved to the left), which for
inv_c = U/c = 0 is Rayleigh–Plesset (2.17) term by term:

    lhs = (1 - v ic) x + 4 mu ic
    rhs = (1 + v ic)(p_a - p_inf) - 3/2 (1 - v ic/3) v^2
          + x ic (dp_B + 2 S v/x^2 + 4 mu v^2/x^2 - dE v - dp_inf)
    p_a = p_B - 2 S/x - 4 mu v/x - E,   p_B = p_v + p_G x^(-3k)   (2.13),   dp_B = -3k (p_B - p_v) v/x

in x = R/R0, v = Rdot/U, tau = t U/R0 (groups: src/specialise/hb_compile.h).  What is specialised:
every group that is not --free is a named `static const double` with its exact value (C99
hex float), so the compiler folds it; a group that is exactly 0 or 1 is substituted before
printing, so its terms vanish (S = 0, mu = 0, p_v = 0, c = inf -> Rayleigh–Plesset, constant
or step forcing -> no dp_inf/dt, E = 0 for a Newtonian medium); 3k integer or half-integer
gives products and sqrt (derive/cprinter.py), not pow(); sympy's CSE shares subexpressions.
E(L), dE/dL are the model's generated static inline functions (generated/hb_model_<name>.h),
i.e. the very code the runtime calls, inlined here with its parameters folded.

Usage:  python3 -m derive.scene_rhs SCENE.json -o NAME.c              (a standalone solver)
        python3 -m derive.scene_rhs --check A.json B.json ... -o T.c   (test TU: every variant)
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys

import sympy as sp
from sympy.codegen.ast import CodeBlock, Declaration, FunctionCall, Pointer, Type, Variable, real, value_const

from derive.cescape import c_comment_text, c_string_literal
from derive.cprinter import (AddressOf, Guard, HbCPrinter, Index, InlineFunction, Member, OrderedAdd,
                             OrderedDiv, OrderedMul, OrderedSub, c_statement, OutCall, ReturnValue, Store, Unused, const_double, cse_block,
                             drop_unused, isfinite, ordered_arith, statement_uses)
from sympy.codegen.ast import String, Token

GENERATOR = "hyperbubble derive scene_rhs 0.1.0 (python3 -m derive.scene_rhs)"

# Order = src/specialise/hb_compile.h, HB_CS_GROUP_NAMES.
GROUPS = ["inv_c", "mu_h", "S_h", "pv_h", "pG_h", "k3", "inv_p0", "pstep_h", "sA_h", "w",
          "tscale", "phase", "sAw_h", "L_min", "L_max"]
ENUM = {g: "HB_CS_" + g.upper() for g in GROUPS}

# Scene keys that may stay free, and the groups each one feeds.
FREE_KEYS = {
    "medium.viscosity": ["mu_h"],
    "medium.surface_tension": ["S_h", "pG_h"],
    "medium.sound_speed": ["inv_c"],
    "bubble.vapour_pressure": ["pv_h", "pG_h"],
    "bubble.gas_pressure": ["pG_h"],
    "bubble.equilibrium_radius": ["pG_h"],
    "bubble.polytropic_exponent": ["k3", "pG_h"],
    "forcing.amplitude": ["pstep_h", "sA_h", "sAw_h"],
    "forcing.frequency": ["w", "sAw_h"],
    "forcing.phase": ["phase"],
    "forcing.sign": ["sA_h", "sAw_h"],
}
STRUCTURAL = {"medium.density", "bubble.radius", "forcing.ambient_pressure", "medium.model",
              "forcing.type", "solve.equation"}
SPECIALISED_FORCING = {"constant", "step", "harmonic"}


class SceneError(ValueError):
    pass


def _c_double(x: float) -> str:
    if math.isinf(x):
        return "HUGE_VAL" if x > 0 else "(-HUGE_VAL)"
    if x == 0.0:
        return "0.0"
    return f"{float(x).hex()} /* {x!r} */"


def free_groups(scene: dict) -> tuple[set[str], set[int]]:
    """Groups and model-parameter indices that stay run-time values."""
    groups: set[str] = set()
    params: set[int] = set()
    names = scene["param_names"]
    for key in scene.get("free", []):
        if key in FREE_KEYS:
            groups.update(FREE_KEYS[key])
        elif key.startswith("medium.parameters."):
            name = key[len("medium.parameters."):]
            if name not in names:
                raise SceneError(f"--free {key}: model '{scene['model']}' has no parameter '{name}'")
            params.add(names.index(name))
            groups.update(["L_min", "L_max"])
        elif scene.get("thermal", False) and key.startswith(("thermal.", "bubble.", "forcing.")):
            pass  # a thermal scene's field, initial state and p_inf(t) are the library's, read at run time
        elif key in STRUCTURAL:
            raise SceneError(f"--free {key}: sets the scales or the structure of the equation; "
                             "compile one solver per value")
        else:
            raise SceneError(f"--free {key}: not a key of the right-hand side (solve.*, output.* and "
                             "the initial state are always read at run time)")
    return groups, params



def km_lhs_rhs(x, v, ic, mu, S, pv, gas, k3, E, dE, pinf, dpinf):
    """The one symbolic Keller–Miksis (2.19)–(2.20) / Rayleigh–Plesset (2.17) (ic = 0): the bracket
    Rddot is multiplied by (lhs) and the right-hand side (rhs), dimensionless (module docstring).
    gas = p_G x^(-3k); used by the specialised solvers and by derive/scene_sens.py."""
    return km_wall_lhs_rhs(x, v, ic, mu, S, pv + gas, -k3 * gas * v / x, E, dE, pinf, dpinf)


def km_wall_lhs_rhs(x, v, ic, mu, S, pB, dpB, E, dE, pinf, dpinf):
    """km_lhs_rhs for a given bubble pressure p_B and its tau-derivative (the polytropic gas of
    km_lhs_rhs, or the thermal gas's p_B of derive/scene_thermal_jac.py), as src/lib/hb_equations.c
    km_wall."""
    pa = pB - 2 * S / x - 4 * mu * v / x - E  # (2.20), errata
    lhs = (1 - v * ic) * x + 4 * mu * ic
    rhs = ((1 + v * ic) * (pa - pinf) - sp.Rational(3, 2) * (1 - v * ic / 3) * v**2
           + x * ic * (dpB + 2 * S * v / x**2 + 4 * mu * v**2 / x**2 - dE * v - dpinf))
    return lhs, rhs


class _Raw(Token):
    """A C statement written out (the lane RHS's model-parameter array); defines and uses nothing
    that drop_unused tracks."""
    __slots__ = _fields = ("text",)
    _construct_text = String


class _LanePrinter(HbCPrinter):
    """The lane RHS (hbs_rhs_lane): a refusal is accumulated instead of returned, so that the
    body is straight-line code a loop over SIMD lanes vectorises (the first failed guard wins,
    as the early return of the scalar RHS)."""

    def _print_Guard(self, g):  # noqa: N802
        return f"why_ = why_ != HB_RHS_OK ? why_ : ({self._print(g.ok)}) ? HB_RHS_OK : {self._print(g.fail)};"

    def _print__Raw(self, r):  # noqa: N802
        return r.text.text


class _Emitter:
    """Builds one specialised RHS (prefix PFX) from a resolved scene."""

    def __init__(self, scene: dict, pfx: str):
        self.s = scene
        self.pfx = pfx
        self.free, self.free_params = free_groups(scene)
        self.used: list[str] = []  # groups the code depends on (folded ones are checked)
        self.consts: dict[str, float] = {}
        self.syms: dict[str, sp.Symbol] = {}
        self.uses_sincos = False  # harmonic forcing: the solver includes hb_compile_sincos.h

    def g(self, name: str) -> sp.Expr:
        """A group as a sympy value: exact 0/1 if folded to them, else a named symbol."""
        if name not in self.used:
            self.used.append(name)
        val = float(self.s["groups"][name])
        if name in self.free:
            sym = sp.Symbol(f"f_{name}", real=True)
            return sym
        if val == 0.0:
            return sp.Integer(0)
        if val == 1.0:
            return sp.Integer(1)
        self.consts[name] = val
        return sp.Symbol(f"{self.pfx}c_{name}", real=True)

    def build(self, lane: bool = False) -> str:
        """The RHS as a codegen AST (derive/cprinter.py's tokens), unused statements dropped on
        the AST, printed by HbCPrinter.  lane: the same RHS as {pfx}rhs_lane(tau, x, v, g_, m_,
        st_, dx, dv) for one SIMD lane of a batch (src/specialise/hb_compile_lanes.h): the free
        groups and model parameters are read as g_[G * st_] and m_[k * st_] (struct of arrays,
        st_ lanes), refusals are accumulated (_LanePrinter), the returned value is the first
        refusal's code.  None when the forcing is not specialised (no lane RHS)."""
        s = self.s
        pfx = self.pfx
        x, v, tau = sp.symbols("x v tau", real=True)
        F, y, dy, vp = sp.symbols("F y dy vp")
        x_in, v_in, g_in, m_in, dx_out, dv_out = sp.symbols("x_ v_ g_ m_ dx_ dv_")
        if lane and s["forcing"] not in SPECIALISED_FORCING:
            return None
        if lane:
            fail = {code: sp.Symbol(code) for code in ("HB_RHS_NONFINITE", "HB_RHS_NONPOSITIVE", "HB_RHS_DOMAIN")}
            st: list = [const_double(x, x_in), const_double(v, v_in)]
        else:
            fail = {code: FunctionCall("hb_cs_fail", [F, sp.Symbol(code)])
                    for code in ("HB_RHS_NONFINITE", "HB_RHS_NONPOSITIVE", "HB_RHS_DOMAIN")}
            st = [Declaration(Pointer(F, type=Type("hb_cs_params"), value=vp)),
                  const_double(x, Index(y, 0)), const_double(v, Index(y, 1))]
        for gname in sorted(self.free):
            src = (Index(g_in, sp.Symbol(f"{ENUM[gname]} * st_")) if lane
                   else Index(Member.make(F, "g", arrow=True), sp.Symbol(ENUM[gname])))
            st.append(const_double(sp.Symbol(f"f_{gname}", real=True), src))
        # guards, as hb_rhs: non-finite, R <= 0, outside the model's domain
        dom = []
        for name, op in (("L_min", sp.StrictGreaterThan), ("L_max", sp.StrictLessThan)):
            trivial = s["groups"][name] == (0.0 if name == "L_min" else math.inf)
            if trivial and name not in self.free:
                self.used.append(name)  # (0, inf): only R > 0 is checked; still compared
            else:
                dom.append(op(x, self.g(name)))
        st.append(Guard(sp.And(isfinite(x), isfinite(v)), fail["HB_RHS_NONFINITE"]))
        st.append(Guard(sp.StrictGreaterThan(x, 0), fail["HB_RHS_NONPOSITIVE"]))
        if dom:
            st.append(Guard(sp.And(*dom), fail["HB_RHS_DOMAIN"]))
        # elastic term
        if s["elastic_zero"] and not self.free_params:
            E = dE = sp.Integer(0)
        else:
            P = Member.make(F, "model", arrow=True) if self.free_params else sp.Symbol(f"{pfx}model")
            if lane and self.free_params:
                vals = ", ".join(f"m_[{k} * st_]" if k in self.free_params else f"{pfx}model[{k}]"
                                 for k in range(len(s["params"])))
                st.append(_Raw(f"const double mp_[HB_MODEL_MAX_PARAMS] = {{{vals}}};"))
                P = sp.Symbol("mp_")
            ip0 = self.g("inv_p0")
            el = sp.Symbol("el_")
            E, dE = sp.symbols("E dE", real=True)
            st.append(OutCall("hb_elastic", [el], FunctionCall(f"hb_{s['model']}_elastic", [x, P, AddressOf(el)])))
            st.append(const_double(E, Member.make(el, "E") * ip0))
            st.append(const_double(dE, Member.make(el, "dE_dL") * ip0))
        # forcing
        ftype = s["forcing"]
        if ftype == "constant":
            pinf, dpinf = sp.Integer(1), sp.Integer(0)
        elif ftype == "step":
            pinf, dpinf = self.g("pstep_h"), sp.Integer(0)
        elif ftype == "harmonic":
            # the argument exactly as hb_forcing_eval forms it: w (tau t*) + phi
            arg, sn, cs = sp.symbols("arg_ sn_ cs_", real=True)
            st.append(const_double(arg, OrderedMul(self.g("w"), OrderedMul(tau, self.g("tscale"))) + self.g("phase")))
            st.append(OutCall("double", [sn, cs], FunctionCall("hbs_sincos_lane_" if lane else "hbs_sincos_",
                                                               [arg, AddressOf(sn), AddressOf(cs)])))
            self.uses_sincos = True
            pinf = 1 - self.g("sA_h") * sn
            dpinf = -self.g("sAw_h") * cs
        else:
            ip0, ts = self.g("inv_p0"), self.g("tscale")
            pd, dpd = sp.symbols("pd_ dpd_", real=True)
            pinf, dpinf = sp.symbols("pinf dpinf", real=True)
            st.append(OutCall("double", [pd, dpd], FunctionCall("hb_forcing_eval", [
                Member.make(F, "forcing", arrow=True), OrderedMul(tau, ts), AddressOf(pd), AddressOf(dpd)])))
            st.append(const_double(pinf, pd * ip0))
            st.append(const_double(dpinf, OrderedMul(dpd, ts, ip0)))
        # gas: 3k integer or half-integer -> products / sqrt; otherwise one pow()
        k3v = float(s["groups"]["k3"])
        pG = self.g("pG_h")
        if "k3" not in self.free and (2.0 * k3v).is_integer() and 0 < k3v <= 16:
            k3 = sp.Rational(int(round(2 * k3v)), 2)
            self.used.append("k3") if "k3" not in self.used else None
            self.consts.pop("k3", None)
            gas = pG * x ** (-k3)
        else:
            k3 = self.g("k3")
            xk = sp.Symbol("xk_", real=True)
            st.append(const_double(xk, sp.Pow(x, -k3)))
            gas = pG * xk
        pv, S, mu, ic = self.g("pv_h"), self.g("S_h"), self.g("mu_h"), self.g("inv_c")
        lhs, rhs = km_lhs_rhs(x, v, ic, mu, S, pv, gas, k3, E, dE, pinf, dpinf)
        # one division for every negative power of x: x^-n -> ix^n, ix = 1/x
        ix = sp.Symbol("ix_", positive=True)

        def _inv(e):
            return e.replace(lambda q: q.is_Pow and q.base == x and q.exp.is_negative,
                             lambda q: ix ** (-q.exp))
        lhs, rhs = _inv(lhs), _inv(rhs)
        st.append(const_double(ix, 1 / x))
        reps, (lhs_r, rhs_r) = cse_block([lhs, rhs], prefix="t")
        st += [const_double(sym, e) for sym, e in reps]
        lhs_s, rhs_s = sp.symbols("lhs_ rhs_", real=True)
        d0, d1 = (Index(dx_out, 0), Index(dv_out, 0)) if lane else (Index(dy, 0), Index(dy, 1))
        st += [const_double(lhs_s, lhs_r), const_double(rhs_s, rhs_r),
               Store(d0, v), Store(d1, rhs_s / lhs_s)]
        ok = isfinite(d1)
        if lhs != x:
            ok = sp.And(ok, sp.StrictGreaterThan(lhs_s, 0))
        why = sp.Symbol("why_")
        st += [Guard(ok, fail["HB_RHS_NONFINITE"]), ReturnValue(why if lane else sp.Symbol("HB_RHS_OK"))]
        st = drop_unused(st)
        used = set().union(*(statement_uses(t) for t in st))
        kept = getattr(self, "_scalar_consts", set())  # the lane build keeps the scalar one's too
        self.consts = {k: c for k, c in self.consts.items()
                       if k in kept or sp.Symbol(f"{pfx}c_{k}", real=True) in used}
        if not lane:
            self._scalar_consts = set(self.consts)
        if lane:
            st.insert(0, Declaration(Variable(why, type=Type("int"), value=sp.Symbol("HB_RHS_OK"))))
            if tau not in used:
                st.insert(1, Unused(tau))
            # the struct-of-arrays inputs, whichever of them the folded RHS still reads
            st[1:1] = [Unused(g_in), Unused(m_in), Unused(sp.Symbol("st_"))]
            fn = InlineFunction("int", f"{pfx}rhs_lane",
                                [Variable(tau, type=real), Variable(x_in, type=real), Variable(v_in, type=real),
                                 Pointer(g_in, type=real, attrs={value_const}),
                                 Pointer(m_in, type=real, attrs={value_const}), Variable(sp.Symbol("st_"), type=Type("int")),
                                 Pointer(dx_out, type=real), Pointer(dv_out, type=real)],
                                CodeBlock(*st))
            return _LanePrinter()._print(fn)
        if tau not in used:
            st.insert(1, Unused(tau))
        fn = InlineFunction("int", f"{pfx}rhs", [Variable(tau, type=real),
                                                Pointer(y, type=real, attrs={value_const}),
                                                Pointer(dy, type=real), Pointer(vp, type=Type("void"))],
                            CodeBlock(*st))
        return c_statement(fn)

    def decls(self) -> str:
        s, pfx = self.s, self.pfx
        cm = c_comment_text
        out = [f"/* scene: {cm(s['scene'])}\n * model {cm(s['model'])}, {cm(s['equation'])}, forcing "
               f"{cm(s['forcing'])}; free: {cm(', '.join(s.get('free', [])) or 'none')} */"]
        for name in GROUPS:
            if name in self.consts:
                out.append(f"static const double {pfx}c_{name} = {_c_double(self.consts[name])};")
        n = len(s["params"])
        vals = ", ".join(_c_double(p) for p in s["params"]) or "0.0"
        out.append(f"static const double {pfx}model[HB_MODEL_MAX_PARAMS] = {{{vals}}}; /* {n} model parameter(s) */")
        return "\n".join(out) + "\n"

    def meta(self) -> str:
        """Identity of the specialisation, checked by the driver against the loaded scene."""
        s, pfx = self.s, self.pfx
        folded = [g for g in self.used if g not in self.free]
        fi = ", ".join(ENUM[g] for g in folded) or "-1"
        fv = ", ".join(_c_double(float(s["groups"][g])) for g in folded) or "0.0"
        fp = [i for i in range(len(s["params"])) if i not in self.free_params]
        fpi = ", ".join(str(i) for i in fp) or "-1"
        free = ", ".join(c_string_literal(k) for k in s.get("free", []))
        return "\n".join([
            f"static const int {pfx}folded_idx[] = {{{fi}}};",
            f"static const double {pfx}folded_val[] = {{{fv}}};",
            f"static const int {pfx}n_folded = {len(folded)};",
            f"static const int {pfx}folded_param_idx[] = {{{fpi}}};",
            f"static const int {pfx}n_folded_params = {len(fp)};",
            f"static const char *const {pfx}free_keys[] = {{{free + ', ' if free else ''}NULL}};",
            f"static const char {pfx}model_name[] = {c_string_literal(s['model'])};",
            f"static const char {pfx}equation[] = {c_string_literal(s['equation'])};",
            f"static const char {pfx}forcing[] = {c_string_literal(s['forcing'])};",
            f"static const char {pfx}scene_path[] = {c_string_literal(s['scene'])};",
            f"static const char {pfx}default_method[] = {c_string_literal(s.get('method', 'dop853'))};",
        ]) + "\n"


def _banner(inputs: list[str], what: str) -> str:
    return ("/*\n * GENERATED FILE - DO NOT EDIT. " + what + "\n"
            f" * Generator: {GENERATOR}, sympy {sp.__version__}\n"
            " * Input:     " + c_comment_text(", ".join(inputs)) + "\n"
            " * Equation:  src/lib/hb_equations.c (RP 2.17 / KM 2.19-2.20 with errata), groups src/specialise/hb_compile.h\n"
            " * Regenerate: hyperbubble compile SCENE.toml -o NAME (or hyperbubble_add_solver)\n */\n")


def emit_solver(scene: dict, json_name: str) -> str:
    if scene.get("thermal", False):
        return emit_thermal_solver(scene, json_name)
    e = _Emitter(scene, "hbs_")
    rhs = e.build()
    lane = e.build(lane=True)  # after build(): the folded constants are the scalar RHS's
    if lane is not None:
        rhs += ("\n/* the same RHS for one lane of a batch (src/specialise/hb_compile_lanes.h) */\n"
                "#define HBS_HAVE_LANE_RHS 1\n" + lane)
    return (_banner([json_name], "Specialised solver for one scene.")
            + "#define _POSIX_C_SOURCE 200809L\n#include <math.h>\n#include <stddef.h>\n\n"
            + "#include \"hb_specialised.h\"\n"
            + f"#include \"hb_model_{scene['model']}.h\"\n\n"
            + ("#include \"hb_compile_sincos.h\"\n\n" if e.uses_sincos else "")
            + e.decls() + "\n" + e.meta() + "\n" + rhs
            + "\n#include \"hb_compile_driver.h\"\n")


# ---------------------------------------------------------------- thermal scenes
# A thermal scene (thermal.gas = "heat_transfer") keeps the library's gas field and stepper
# (src/lib/hb_thermal.c, hb_solver.c); what is specialised is the wall equation km_wall of
# src/lib/hb_equations.c with p_B and dp_B/dtau as inputs (km_wall_lhs_rhs), plugged into
# hb_rhs_thermal (hb_cs_wall_fn, hb_specialised.h).  It is built from the Ordered* operations
# (derive/cprinter.py) in km_wall's own order, so that with the groups folded (the compiler folds
# 2.0 * S_h as the runtime computes it) and the terms of a group that is exactly 0 dropped (each
# such term is +-0 where km_wall adds it, and a + (+-0) = a) it rounds as km_wall does, bit for
# bit: the compiled solver's summary is `hyperbubble run`'s.  The tree is checked against
# km_wall_lhs_rhs symbolically.


def _o_add(a, b):
    return a if b is None else OrderedAdd(a, b)


def _o_sub(a, b):
    return a if b is None else OrderedSub(a, b)


def _o_div(a, b):
    return None if a is None else OrderedDiv(a, b)


def _o_mul(*fs):
    """a * b * ... left to right; None (a group that is 0) makes it 0, a factor 1.0 is dropped
    (exact)."""
    if any(f is None for f in fs):
        return None
    fs = [f for f in fs if f != sp.Float(1.0)] or [sp.Float(1.0)]
    return fs[0] if len(fs) == 1 else OrderedMul(*fs)


def emit_thermal_solver(scene: dict, json_name: str) -> str:
    """A compiled solver of a thermal scene: hbs_wall (hb_cs_wall_fn) + hb_compile_driver.h's
    thermal path (HBS_THERMAL: the library's solver, hb_cs_solve_thermal)."""
    e = _Emitter(scene, "hbs_")
    # E(L) reads the model's parameters at run time (F->model: no constant folding of them, so
    # E rounds as the runtime's call does); where E = 0 they stay folded (checked at run time)
    elastic = not scene["elastic_zero"] or bool(e.free_params)
    if elastic:
        e.free_params = set(range(len(scene["params"])))
    tau, x, v, pB, dpB = sp.symbols("tau x v pB dpB", real=True)
    F, vp, lhs_p, el = sp.symbols("F vp lhs el_")
    E, dE, pd, dpd, pinf_s, dpinf_s, pa = sp.symbols("E_ dE_ pd_ dpd_ pinf_ dpinf_ pa_", real=True)
    st: list = [Declaration(Pointer(F, type=Type("hb_cs_params"), value=vp))]
    val: dict[str, sp.Expr] = {}  # the groups' symbols, for the check against km_wall_lhs_rhs

    def grp(name):
        g = e.g(name)
        if g == 0:
            return None
        if name in e.free:
            sym = sp.Symbol(f"f_{name}", real=True)
            st.append(const_double(sym, Index(Member.make(F, "g", arrow=True), sp.Symbol(ENUM[name]))))
        else:
            sym = sp.Symbol(f"hbs_c_{name}", real=True)
            e.consts[name] = float(scene["groups"][name])  # 1 too: kept as the named constant
        val[name] = sym
        return sym
    ic, mu, S = grp("inv_c"), grp("mu_h"), grp("S_h")
    p0 = Member.make(F, "p0", arrow=True)
    Ev, dEv = (E, dE) if elastic else (None, None)
    if elastic:
        st += [OutCall("hb_elastic", [el], FunctionCall(f"hb_{scene['model']}_elastic",
                                                        [x, Member.make(F, "model", arrow=True), AddressOf(el)])),
               const_double(E, OrderedDiv(Member.make(el, "E"), p0)),
               const_double(dE, OrderedDiv(Member.make(el, "dE_dL"), p0))]
    ftype = scene["forcing"]
    if ftype == "constant":
        pinf, dpinf = sp.Float(1.0), None
    elif ftype == "step":
        pinf, dpinf = grp("pstep_h"), None
    else:  # the runtime's p_inf(t) (hb_forcing_eval), scaled as km_wall scales it
        ts = grp("tscale")
        pinf, dpinf = pinf_s, dpinf_s
        st += [OutCall("double", [pd, dpd], FunctionCall("hb_forcing_eval", [
                   Member.make(F, "forcing", arrow=True), OrderedMul(tau, ts), AddressOf(pd), AddressOf(dpd)])),
               const_double(pinf_s, OrderedDiv(pd, p0)),
               const_double(dpinf_s, OrderedDiv(OrderedMul(dpd, ts), p0))]
    f1, f2, f3, f4, f15 = (sp.Float(c) for c in (1.0, 2.0, 3.0, 4.0, 1.5))
    xx = OrderedMul(x, x)
    pa_t = _o_sub(_o_sub(_o_sub(pB, _o_div(_o_mul(f2, S), x)), _o_div(_o_mul(f4, mu, v), x)), Ev)  # (2.20)
    lhs_t = _o_add(_o_mul(_o_sub(f1, _o_mul(v, ic)), x), _o_mul(f4, mu, ic))
    inner = _o_sub(_o_sub(_o_add(_o_add(dpB, _o_div(_o_mul(f2, S, v), xx)), _o_div(_o_mul(f4, mu, v, v), xx)),
                          _o_mul(dEv, v)), dpinf)
    rhs_t = _o_add(_o_sub(_o_mul(_o_add(f1, _o_mul(v, ic)), _o_sub(pa, pinf)),
                          _o_mul(f15, _o_sub(f1, _o_div(_o_mul(v, ic), f3)), v, v)),
                   _o_mul(x, ic, inner))
    # the tree is km_wall_lhs_rhs with the dropped groups 0
    z = sp.Integer(0)
    ref = km_wall_lhs_rhs(x, v, val.get("inv_c", z), val.get("mu_h", z), val.get("S_h", z), pB, dpB,
                          E if elastic else z, dE if elastic else z, ordered_arith(pinf),
                          dpinf if dpinf is not None else z)
    mine = [ordered_arith(lhs_t), ordered_arith(rhs_t).subs(pa, ordered_arith(pa_t))]
    if any(sp.simplify(a - b) != 0 for a, b in zip(mine, ref)):
        raise SceneError("internal error: the thermal wall equation differs from km_wall_lhs_rhs")
    st += [const_double(pa, pa_t), Store(Index(lhs_p, 0), lhs_t), ReturnValue(rhs_t)]
    st = drop_unused(st)
    used = set().union(*(statement_uses(t) for t in st))
    st[0:0] = [Unused(a) for a in (tau, dpB, vp) if a not in used and not (a == vp and F in used)]
    e.consts = {k: c for k, c in e.consts.items() if sp.Symbol(f"hbs_c_{k}", real=True) in used}
    fn = InlineFunction("double", "hbs_wall", [Variable(tau, type=real), Variable(x, type=real),
                                               Variable(v, type=real), Variable(pB, type=real),
                                               Variable(dpB, type=real), Pointer(lhs_p, type=real),
                                               Pointer(vp, type=Type("void"))], CodeBlock(*st))
    return (_banner([json_name], "Specialised solver for one thermal scene (wall equation).")
            + "#define _POSIX_C_SOURCE 200809L\n#include <math.h>\n#include <stddef.h>\n\n"
            + "#include \"hb_specialised.h\"\n"
            + f"#include \"hb_model_{scene['model']}.h\"\n\n"
            + "#define HBS_THERMAL 1\n"
            + e.decls() + "\n" + e.meta()
            + "\n/* the wall equation of src/lib/hb_equations.c km_wall, (2.19)-(2.20), for the gas field's\n"
            " * p_B and dp_B/dtau (hb_cs_wall_fn), in km_wall's order of operations, folded groups,\n"
            " * terms of the groups that are 0 dropped */\n"
            + c_statement(fn) + "\n#include \"hb_compile_driver.h\"\n")


def emit_check(scenes: list[tuple[str, dict]]) -> str:
    """One translation unit with every variant's RHS and a table of them (tests/compile)."""
    parts = [_banner([n for n, _ in scenes], "Specialised RHS variants for the equality test."),
             "#include <math.h>\n#include <stddef.h>\n\n#include \"hb_compile.h\"\n"]
    models = sorted({s["model"] for _, s in scenes})
    parts += [f"#include \"hb_model_{m}.h\"\n" for m in models]
    parts.append("#include \"hb_compile_sincos.h\"\n")
    table = []
    for i, (name, s) in enumerate(scenes):
        e = _Emitter(s, f"hbs{i}_")
        rhs = e.build()
        parts += ["\n", e.decls(), rhs]
        label = f"{s['model']} {s['equation']} {s['forcing']} " + " ".join(s.get("sets", []))
        sets = "\n".join(s.get("sets", []))
        table.append(f"  {{{c_string_literal(label)}, {c_string_literal(s['scene'])}, {c_string_literal(sets)}, hbs{i}_rhs}},")
    parts.append("\ntypedef struct {\n  const char *label, *scene, *sets; /* sets: --set assignments, one a line */\n"
                 "  hb_cs_rhs_fn rhs;\n} hb_cs_variant;\n"
                 "static const hb_cs_variant hb_cs_variants[] = {\n" + "\n".join(table) + "\n};\n"
                 f"static const int hb_cs_n_variants = {len(scenes)};\n")
    return "".join(parts)


MAX_SCENE_JSON_BYTES = 1 << 20
_MODEL_NAME = re.compile(r"[a-z][a-z0-9_]*\Z")


def _load(path: str) -> dict:
    """The resolved scene `hyperbubble compile` wrote, checked field by field: every value that
    reaches the C is a name of the right form, a string (escaped when emitted) or a number."""
    try:
        with open(path, "rb") as fp:
            raw = fp.read(MAX_SCENE_JSON_BYTES + 1)
    except OSError as exc:
        raise SceneError(f"{path}: cannot read: {exc.strerror or exc}") from None
    if len(raw) > MAX_SCENE_JSON_BYTES:
        raise SceneError(f"{path}: larger than {MAX_SCENE_JSON_BYTES} bytes")
    try:
        s = json.loads(raw.decode("utf-8"))
    except UnicodeDecodeError:
        raise SceneError(f"{path}: not UTF-8 text") from None
    except (json.JSONDecodeError, RecursionError) as exc:
        raise SceneError(f"{path}: not valid JSON ({getattr(exc, 'msg', type(exc).__name__)}; a "
                         f"--free or --set value with a quote or a control character?)") from None
    if not isinstance(s, dict):
        raise SceneError(f"{path}: expected a JSON object")

    def need(key, kind, what):
        if not isinstance(s.get(key), kind) or isinstance(s.get(key), bool) and kind is not bool:
            raise SceneError(f"{path}: key '{key}': expected {what}")
        return s[key]
    for key in ("scene", "equation", "forcing"):
        need(key, str, "a string")
    if not _MODEL_NAME.match(need("model", str, "a model name")):
        raise SceneError(f"{path}: key 'model': expected a model name (lower-case identifier), "
                         f"got {s['model']!r}")
    if "method" in s:
        need("method", str, "a string")
    need("elastic_zero", bool, "true or false")
    if "thermal" in s:
        need("thermal", bool, "true or false")
    for key in ("free", "sets", "param_names"):
        if key in s or key == "param_names":
            if not isinstance(s.get(key), list) or not all(isinstance(k, str) for k in s[key]):
                raise SceneError(f"{path}: key '{key}': expected an array of strings")
    params = need("params", list, "an array of numbers")
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in params):
        raise SceneError(f"{path}: key 'params': expected an array of numbers")
    groups = need("groups", dict, "an object of numbers")
    missing = [g for g in GROUPS if g not in groups]
    if missing:
        raise SceneError(f"{path}: key 'groups': missing {', '.join(missing)}")
    out = {}
    for k, v in groups.items():
        if v is not None and (isinstance(v, bool) or not isinstance(v, (int, float))):
            raise SceneError(f"{path}: key 'groups.{k}': expected a number or null")
        out[k] = math.inf if v is None else float(v)
    s["groups"] = out
    return s


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m derive.scene_rhs", description=__doc__.split("\n")[0])
    ap.add_argument("scenes", nargs="+", help="resolved-scene JSON from `hyperbubble compile`")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--check", action="store_true", help="emit the test TU with every variant")
    a = ap.parse_args(argv)
    try:
        if a.check:
            text = emit_check([(p, _load(p)) for p in a.scenes])
        else:
            if len(a.scenes) != 1:
                ap.error("one scene JSON (or --check)")
            text = emit_solver(_load(a.scenes[0]), a.scenes[0])
    except SceneError as exc:
        print(f"scene_rhs: {exc}", file=sys.stderr)
        return 2
    try:
        with open(a.output, "w", encoding="utf-8") as fp:
            fp.write(text)
    except OSError as exc:
        print(f"scene_rhs: cannot write {a.output}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
