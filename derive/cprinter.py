"""Printers: sympy expressions -> C99 (emitted) and -> Python (the float64 mirror verify.py runs).

All shaping of the output happens here, in printer subclasses; nothing edits emitted text.
Both printers expand small integer powers into products and half-integer powers into sqrt, so
that the C and the mirror evaluate the same operations, and so that k = 1 gives x*x*x, not pow().
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.precedence import PRECEDENCE
from sympy.printing.pycode import PythonCodePrinter

MAX_EXPANDED_POWER = 16


class _PowerMixin:
    _sqrt_name = "sqrt"

    def _print_Pow(self, expr):  # noqa: N802 (sympy naming)
        base, exp = expr.as_base_exp()
        if exp.is_Integer and 0 < abs(int(exp)) <= MAX_EXPANDED_POWER:
            b = self.parenthesize(base, PRECEDENCE["Mul"] + 1)
            n = abs(int(exp))
            prod = b if n == 1 else "(" + "*".join([b] * n) + ")"
            return prod if exp > 0 else f"(1.0/{prod})"
        if exp.is_Rational and exp.q == 2 and abs(exp.p) <= 2 * MAX_EXPANDED_POWER + 1:
            root = f"{self._sqrt_name}({self._print(base)})"
            k = (abs(exp.p) - 1) // 2
            parts = [root] + [self.parenthesize(base, PRECEDENCE["Mul"] + 1)] * k
            prod = "(" + "*".join(parts) + ")" if k else root
            return prod if exp > 0 else f"(1.0/{prod})"
        return super()._print_Pow(expr)


class HbCPrinter(_PowerMixin, C99CodePrinter):
    """C99 printer for generated models: doubles only, no pow() for small integer powers."""

    def _print_Integer(self, expr):  # noqa: N802
        return f"{int(expr)}.0"

    def _print_Rational(self, expr):  # noqa: N802
        return f"{int(expr.p)}.0/{int(expr.q)}.0"


class HbPyPrinter(_PowerMixin, PythonCodePrinter):
    """Python printer for the float64 mirror of the emitted C."""

    _sqrt_name = "math.sqrt"

    def _print_Integer(self, expr):  # noqa: N802
        return f"{int(expr)}.0"

    def _print_Rational(self, expr):  # noqa: N802
        return f"{int(expr.p)}.0/{int(expr.q)}.0"


def cse_block(exprs: list[sp.Expr], prefix: str = "t") -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[sp.Expr]]:
    """Common-subexpression elimination with deterministic names prefix0, prefix1, ..."""
    syms = sp.numbered_symbols(prefix, real=True)
    return sp.cse(exprs, symbols=syms, optimizations="basic", order="canonical")


def c_body(exprs: list[sp.Expr], targets: list[str], indent: str = "  ") -> str:
    """C statements computing each expr into the named lvalue (after CSE)."""
    p = HbCPrinter()
    reps, reduced = cse_block(exprs)
    lines = [f"{indent}const double {s} = {p.doprint(e)};" for s, e in reps]
    lines += [f"{indent}{t} = {p.doprint(e)};" for t, e in zip(targets, reduced)]
    return "\n".join(lines)


def py_body(exprs: list[sp.Expr], targets: list[str], indent: str = "    ") -> str:
    p = HbPyPrinter()
    reps, reduced = cse_block(exprs)
    lines = [f"{indent}{s} = {p.doprint(e)}" for s, e in reps]
    lines += [f"{indent}{t} = {p.doprint(e)}" for t, e in zip(targets, reduced)]
    return "\n".join(lines)
