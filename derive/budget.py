"""Deterministic bounds on the work a spec can ask of the derivation (no wall clock).

sympy's simplify, factor and integrate take time that grows steeply with the size and the
polynomial degree of what they are given, and the adaptive quadrature of a non-elementary E(L)
takes work that grows with how often the integrand oscillates.  A spec is therefore refused,
with a message naming its law, when

  - its law has more than MAX_LAW_OPS operations (sympy's count_ops), or
  - its polynomial degree in the law's variables exceeds MAX_LAW_DEGREE: (I1 - 3)**64 expands to
    a Laurent polynomial of degree 256 in the stretch, whose simplification alone takes minutes,
    or
  - one evaluation of E(L) by the quadrature needs more than QUAD_MAX_PANELS panels (the
    integrand oscillates, as sin(I1) does: I1 = λ⁻⁴ + 2λ² makes it oscillate without bound as
    λ → 0; derive/mirror.py counts them).

The limits are far above what the shipped models need (their laws have at most 31 operations
and degree 5; their quadratures at most a few hundred panels) and far below what takes minutes.
"""

from __future__ import annotations

import sympy as sp

MAX_LAW_OPS = 400
MAX_LAW_DEGREE = 12
QUAD_MAX_PANELS = 4096

# sympy's integrate is not attempted when the integrand has one of these functions of the
# stretch: it does not find elementary antiderivatives for them in these laws, and its attempt
# is the slowest step of a derivation.
NO_INTEGRATE = (sp.sin, sp.cos, sp.tanh, sp.sinh, sp.cosh, sp.atan, sp.Abs, sp.Min, sp.Max)


class BudgetError(Exception):
    """A bound of this module was exceeded; str(e) says which and by what."""


def degree(expr: sp.Basic, variables: set[sp.Symbol]) -> int:
    """An upper bound on the polynomial degree of expr in `variables`, counting an integer power
    as a repeated product (the form expansion gives it), any other function as its argument's.
    Iterative, postorder."""
    memo: dict[sp.Basic, int] = {}
    stack = [(expr, False)]
    while stack:
        node, done = stack.pop()
        if node in memo:
            continue
        if not done:
            stack.append((node, True))
            stack.extend((a, False) for a in node.args if a not in memo)
            continue
        if node.is_Symbol:
            d = 1 if node in variables else 0
        elif not node.args:
            d = 0
        elif node.is_Mul:
            d = sum(memo[a] for a in node.args)
        elif node.is_Pow:
            base, exp = node.args
            db = memo[base]
            if db and exp.is_Number:
                d = int(abs(exp) * db + 0.999999) if exp.is_finite else db
            else:
                d = max(db, memo[exp])
        else:
            d = max(memo[a] for a in node.args)
        memo[node] = d
    return memo[expr]


def check_law(law: sp.Expr, variables: set[sp.Symbol]) -> None:
    ops = sp.count_ops(law)
    if ops > MAX_LAW_OPS:
        raise BudgetError(f"the law has {ops} operations, more than the {MAX_LAW_OPS} that the "
                          f"derivation accepts; expected a shorter expression")
    deg = degree(law, variables)
    if deg > MAX_LAW_DEGREE:
        raise BudgetError(f"the law has polynomial degree {deg} in {', '.join(sorted(map(str, variables)))}, "
                          f"more than the {MAX_LAW_DEGREE} that the derivation accepts (its "
                          f"symbolic work and the cancellation in double precision grow with "
                          f"the degree); expected a polynomial degree of at most {MAX_LAW_DEGREE}")


def integrate_allowed(g: sp.Expr, var: sp.Symbol) -> bool:
    return not any(f.has(var) for f in g.atoms(*NO_INTEGRATE))
