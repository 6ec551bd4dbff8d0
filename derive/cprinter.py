"""Printers: sympy expressions -> C99 (emitted) and -> Python (the float64 mirror verify.py runs).

All shaping of the output happens here, in printer subclasses; nothing edits emitted text.
Statements (derive/scene_rhs.py) are sympy codegen ASTs, with the tokens below for the C forms
sympy.codegen lacks; unused ones are dropped on the AST (drop_unused).
Both printers expand small integer powers into products and half-integer powers into sqrt, so
that the C and the mirror evaluate the same operations, and so that k = 1 gives x*x*x, not pow().
"""

from __future__ import annotations

import sympy as sp
from sympy.codegen.ast import (Assignment, CodeBlock, Declaration, FunctionCall, Pointer, String,
                               Token, Variable, real, value_const)
from sympy.core.basic import Basic
from sympy.logic.boolalg import BooleanFunction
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


# --- C statements as sympy codegen ASTs (derive/scene_rhs.py builds them, HbCPrinter prints) --
#
# sympy.codegen.ast provides Declaration, Variable, Pointer, Assignment, CodeBlock and
# FunctionCall; the few C forms it lacks (a guard that returns, a call with out-parameters, a
# member, an element, a product in a fixed order) are the tokens below.  Nothing edits printed
# text: a statement is dropped, renamed or reordered on the AST.



class isfinite(BooleanFunction):  # noqa: N801 (the C99 macro's name)
    """C99 isfinite(x), as a condition."""
    nargs = 1


class AddressOf(sp.Function):
    """&x, an out-parameter."""
    nargs = 1


class Member(sp.Function):
    """base.field, or base->field when the base is a pointer (args: base, String field, arrow)."""
    is_real = True
    nargs = 3

    @classmethod
    def make(cls, base: sp.Symbol, field: str, arrow: bool = False) -> "Member":
        return cls(base, String(field), sp.true if arrow else sp.false)


class Index(sp.Function):
    """base[index], index an integer or an enumerator's name."""
    is_real = True
    nargs = 2


class OrderedMul(sp.Function):
    """a * b * c evaluated left to right exactly as written: sympy's Mul would reorder the factors,
    which changes the rounding where the runtime's order must be reproduced bit for bit."""
    is_real = True


class OrderedAdd(sp.Function):
    """a + b as written (OrderedMul's reason): a tree of OrderedAdd/Sub/Mul/Div is C's left-to-right
    evaluation of the runtime's expression, operation for operation."""
    is_real = True
    nargs = 2


class OrderedSub(sp.Function):
    """a - b as written (OrderedAdd)."""
    is_real = True
    nargs = 2


class OrderedDiv(sp.Function):
    """a / b as written (OrderedAdd)."""
    is_real = True
    nargs = 2


def ordered_arith(e: sp.Expr) -> sp.Expr:
    """The plain sympy value of an expression built from the Ordered* operations (to check it
    symbolically against the equation it reproduces)."""
    return (e.replace(OrderedAdd, lambda a, b: a + b).replace(OrderedSub, lambda a, b: a - b)
            .replace(OrderedDiv, lambda a, b: a / b).replace(OrderedMul, lambda *a: sp.Mul(*a)))


class Guard(Token):
    """if (!(ok)) return fail;  ok is a condition, fail an expression."""
    __slots__ = _fields = ("ok", "fail")
    _construct_ok = staticmethod(lambda x: x)
    _construct_fail = staticmethod(lambda x: x)


class OutCall(Token):
    """TYPE o1, o2; call(..., &o1, &o2);  the call's results by out-parameters."""
    __slots__ = _fields = ("ctype", "outs", "call")
    _construct_ctype = String
    _construct_outs = staticmethod(lambda xs: sp.Tuple(*xs))
    _construct_call = staticmethod(lambda x: x)


class Store(Token):
    """target = value;  target an Index (an output of the function)."""
    __slots__ = _fields = ("target", "value")
    _construct_target = staticmethod(lambda x: x)
    _construct_value = staticmethod(lambda x: x)


class ReturnValue(Token):
    """return value;"""
    __slots__ = _fields = ("value",)
    _construct_value = staticmethod(lambda x: x)


class Unused(Token):
    """(void)x;  a parameter the body does not read."""
    __slots__ = _fields = ("symbol",)
    _construct_symbol = staticmethod(lambda x: x)


class InlineFunction(Token):
    """static inline RET NAME(PARAMS) { BODY }"""
    __slots__ = _fields = ("ret", "name", "params", "body")
    _construct_ret = String
    _construct_name = String
    _construct_params = staticmethod(lambda xs: sp.Tuple(*xs))
    _construct_body = staticmethod(lambda x: x)


def _ctype(t) -> str:
    return "double" if t == real else getattr(t.name, "text", str(t.name))


def const_double(sym: sp.Symbol, value) -> Declaration:
    return Declaration(Variable(sym, type=real, attrs={value_const}, value=value))


def statement_defines(st: Basic) -> set:
    """Symbols a statement gives a value to."""
    if isinstance(st, Declaration):
        return {st.variable.symbol}
    if isinstance(st, OutCall):
        return set(st.outs)
    return set()


def statement_uses(st: Basic) -> set:
    if isinstance(st, Declaration):
        v = st.variable.value
        return set() if v is None or not isinstance(v, Basic) else set(v.free_symbols)
    if isinstance(st, OutCall):
        return set(st.call.free_symbols) - set(st.outs)
    if isinstance(st, Assignment):
        return set(st.rhs.free_symbols)
    if isinstance(st, Store):
        return set(st.value.free_symbols) | set(st.target.free_symbols)
    if isinstance(st, Guard):
        return set(st.ok.free_symbols) | set(st.fail.free_symbols)
    if isinstance(st, ReturnValue):
        return set(st.value.free_symbols)
    return set()


def drop_unused(statements: list) -> list:
    """Walk the statements backwards and keep those that define something a kept statement uses;
    a statement that defines nothing (a guard, an assignment to an output, a return) is always
    kept.  -Werror allows no unused variable (e.g. dE and dp_inf/dt drop out of Rayleigh–Plesset)."""
    need: set = set()
    kept = []
    for st in reversed(statements):
        defs = statement_defines(st)
        if defs and not (defs & need):
            continue
        kept.append(st)
        need |= statement_uses(st)
    return list(reversed(kept))


class _StatementMixin:
    """How HbCPrinter prints the statement tokens above (and sympy's, in this project's layout)."""

    def _print_isfinite(self, e):  # noqa: N802
        return f"isfinite({self._print(e.args[0])})"

    def _print_AddressOf(self, e):  # noqa: N802
        return f"&{self._print(e.args[0])}"

    def _print_Member(self, e):  # noqa: N802
        base, field, arrow = e.args
        return f"{self._print(base)}{'->' if arrow == sp.true else '.'}{field.text}"

    def _print_Index(self, e):  # noqa: N802
        base, idx = e.args
        i = str(int(idx)) if idx.is_Integer else self._print(idx)
        return f"{self._print(base)}[{i}]"

    def _print_OrderedMul(self, e):  # noqa: N802
        parts = []
        for i, a in enumerate(e.args):
            s = self._print(a)
            low = isinstance(a, (OrderedAdd, OrderedSub)) or i > 0 and isinstance(a, OrderedDiv)
            parts.append(f"({s})" if isinstance(a, OrderedMul) or a.is_Add or low else s)
        return " * ".join(parts)

    def _print_ordered(self, e, op: str):
        """a OP b with the parentheses C needs to evaluate the tree as built (left-associative)."""
        a, b = e.args
        add = (OrderedAdd, OrderedSub)
        sa, sb = self._print(a), self._print(b)
        if op in "*/" and (isinstance(a, add) or a.is_Add):
            sa = f"({sa})"
        if isinstance(b, add) or b.is_Add or op in "*/" and isinstance(b, (OrderedMul, OrderedDiv)) or b.is_Mul:
            sb = f"({sb})"
        return f"{sa} {op} {sb}"

    def _print_OrderedAdd(self, e):  # noqa: N802
        return self._print_ordered(e, "+")

    def _print_OrderedSub(self, e):  # noqa: N802
        return self._print_ordered(e, "-")

    def _print_OrderedDiv(self, e):  # noqa: N802
        return self._print_ordered(e, "/")

    def _print_String(self, e):  # noqa: N802
        return e.text

    def _print_Declaration(self, d):  # noqa: N802
        var = d.variable
        const = "const " if value_const in var.attrs else ""
        ctype = _ctype(var.type)
        star = "*" if isinstance(var, Pointer) else ""
        init = "" if var.value is None else f" = {self._print(var.value)}"
        return f"{const}{ctype} {star}{self._print(var.symbol)}{init};"

    def _print_Assignment(self, a):  # noqa: N802
        return f"{self._print(a.lhs)} = {self._print(a.rhs)};"

    def _print_Store(self, a):  # noqa: N802
        return f"{self._print(a.target)} = {self._print(a.value)};"

    def _print_Guard(self, g):  # noqa: N802
        return f"if (!({self._print(g.ok)}))\n  return {self._print(g.fail)};"

    def _print_OutCall(self, o):  # noqa: N802
        return f"{o.ctype.text} {', '.join(self._print(s) for s in o.outs)};\n{self._print(o.call)};"

    def _print_ReturnValue(self, r):  # noqa: N802
        return f"return {self._print(r.value)};"

    def _print_Unused(self, u):  # noqa: N802
        return f"(void){self._print(u.symbol)};"

    def _print_CodeBlock(self, b):  # noqa: N802
        return "\n".join(self._print(st) for st in b.args)

    def _print_InlineFunction(self, f):  # noqa: N802
        params = []
        for p in f.params:
            const = "const " if value_const in p.attrs else ""
            ctype = _ctype(p.type)
            star = "*" if isinstance(p, Pointer) else ""
            params.append(f"{const}{ctype} {star}{self._print(p.symbol)}")
        body = "\n".join("  " + ln if ln else ln for ln in self._print(f.body).split("\n"))
        return f"static inline {f.ret.text} {f.name.text}({', '.join(params)}) {{\n{body}\n}}\n"



class HbCPrinter(_PowerMixin, _StatementMixin, C99CodePrinter):
    """C99 printer for generated models: doubles only, no pow() for small integer powers."""

    def _print_Integer(self, expr):  # noqa: N802
        return f"{int(expr)}.0"

    def _print_Rational(self, expr):  # noqa: N802
        return f"{int(expr.p)}.0/{int(expr.q)}.0"

    # sympy 1.11 prints 0, 1, -1 through these, not _print_Integer
    _print_Zero = _print_One = _print_NegativeOne = _print_Integer


class HbPyPrinter(_PowerMixin, PythonCodePrinter):
    """Python printer for the float64 mirror of the emitted C."""

    _sqrt_name = "math.sqrt"

    def _print_Integer(self, expr):  # noqa: N802
        return f"{int(expr)}.0"

    def _print_Rational(self, expr):  # noqa: N802
        return f"{int(expr.p)}.0/{int(expr.q)}.0"

    # sympy 1.11 prints 0, 1, -1 through these, not _print_Integer
    _print_Zero = _print_One = _print_NegativeOne = _print_Integer


def c_statement(node) -> str:
    """C text of a statement token (e.g. an InlineFunction): the printer's own layout, without
    CodePrinter.doprint's re-indentation, which is meant for expressions."""
    return HbCPrinter()._print(node)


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

