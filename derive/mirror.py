"""A float64 mirror of the emitted C, for measuring the accuracy that the banner records.

Python floats are IEEE doubles; the expressions come from the same CSE blocks and the same
power expansion as the C (cprinter.py), and the algorithms below are line-for-line those of
src/lib/hb_model_support.h and of the functions emit.py writes.  tests/c/test_models.c then checks the
compiled C itself against mpmath reference tables.
"""

from __future__ import annotations

import math

import sympy as sp

from .budget import QUAD_MAX_PANELS, BudgetError
from .cprinter import py_body
from .elastic import NEAR, NEAR_NODES, QUADRATURE, ElasticTerm, gauss_legendre
from .mechanics import L


def _compile(name: str, expr: sp.Expr, params: list[sp.Symbol]):
    src = [f"def {name}(L, p):"]
    src += [f"    {s} = p[{i}]" for i, s in enumerate(params)]
    src.append(py_body([expr], ["_r"]))
    src.append("    return _r")
    ns: dict = {"math": math}
    exec("\n".join(src), ns)  # code printed by our own printer from a verified sympy expression
    return ns[name]


def gl_sum(f, a, h, p, nodes):
    s = 0.0
    for x, w in nodes:
        s += w * f(a + x * h, p)
    return s


def gl_log_panel(g, a, h, p, nodes):
    s = 0.0
    for x, w in nodes:
        e = math.exp(a + x * h)
        s += w * g(e, p) * e
    return s * h


def quad_log(g, Lv, p, nodes, panel, rtol, max_depth, max_panels=None):
    """hb_quad_log; with max_panels, BudgetError once more panels than that are evaluated (the
    C has no such bound: verify.py refuses a model whose quadrature would need it)."""
    s_end = math.log(Lv)
    if not s_end != 0.0:
        return 0.0
    n_p = max(1, math.ceil(abs(s_end) / panel))
    hp = s_end / n_p
    total = 0.0
    panels = 0
    for k in range(n_p):
        stack = [(k * hp, hp, gl_log_panel(g, k * hp, hp, p, nodes), 0)]
        while stack:
            panels += 3
            if max_panels is not None and panels > max_panels:
                raise BudgetError(f"the quadrature of E(L) at L = {Lv:.6g} needs more than "
                                  f"{max_panels} panels (the integrand oscillates or is not smooth)")
            a, h, whole, d = stack.pop()
            left = gl_log_panel(g, a, 0.5 * h, p, nodes)
            right = gl_log_panel(g, a + 0.5 * h, 0.5 * h, p, nodes)
            both = left + right
            if not abs(both - whole) > rtol * abs(both) or d >= max_depth or len(stack) > 60:
                total += both
                continue
            stack.append((a + 0.5 * h, 0.5 * h, right, d + 1))
            stack.append((a, 0.5 * h, left, d + 1))
    return total


class Mirror:
    """E, dE/dL, d²E/dL² of one model in float64, as the emitted C computes them."""

    def __init__(self, term: ElasticTerm, params: list[sp.Symbol]):
        self.term = term
        self.near_nodes = gauss_legendre(NEAR_NODES)
        self.quad_nodes = gauss_legendre(QUADRATURE["nodes"])
        self._g = _compile("g", term.g, params)
        self._dg = _compile("dg", term.dg, params)
        if term.g_singular:
            self._dD = _compile("dD", term.dD, params)
            self._d2D = _compile("d2D", term.d2D, params)
        self._E = _compile("E", term.E, params) if term.E is not None else None

    def safe(self, f, x, p):
        """f(x, p), with Python's OverflowError/ZeroDivisionError/ValueError mapped to the
        inf/nan that the C code would produce (so a failing check fails, never crashes)."""
        try:
            return f(x, p)
        except OverflowError:
            return math.inf
        except (ZeroDivisionError, ValueError):
            return math.nan

    def g(self, x, p):
        if self.term.g_singular and abs(x - 1.0) < NEAR:
            h = x - 1.0
            q = gl_sum(self._dD, 1.0, h, p, self.near_nodes)
            return 2.0 * q / (x * (x * x + x + 1.0))
        return self._g(x, p)

    def dg(self, x, p):
        if self.term.g_singular and abs(x - 1.0) < NEAR:
            h = x - 1.0
            q = gl_sum(self._dD, 1.0, h, p, self.near_nodes)
            qp = 0.0
            for t, w in self.near_nodes:
                qp += w * t * self._d2D(1.0 + t * h, p)
            c = x * (x * x + x + 1.0)
            dc = 3.0 * x * x + 2.0 * x + 1.0
            return 2.0 * qp / c - 2.0 * q * dc / (c * c)
        return self._dg(x, p)

    def E(self, x, p):
        t = self.term
        if t.method == "closed_form":
            if not t.E_rational and abs(x - 1.0) < NEAR:
                h = x - 1.0
                return h * gl_sum(self.g, 1.0, h, p, self.near_nodes)
            return self._E(x, p)
        q = QUADRATURE
        return quad_log(self.g, x, p, self.quad_nodes, q["panel"], q["rtol"], q["max_depth"],
                        QUAD_MAX_PANELS)
