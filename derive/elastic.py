"""The elastic term E(L) and its derivatives.

    E(L) = 2 ∫_1^L (T_θθ − T_rr)/(λ(λ³ − 1)) dλ = ∫_1^L g(λ) dλ,   dE/dL = g(L),   d²E/dL² = g'(L).

(The first form is 2∫_R^∞ (T_θθ − T_rr) dr/r under the change of variable r → λ = r/r_o, for which
dr/r = −dλ/(λ(λ³ − 1)) at fixed t, from (2.15).)  For W(I1, I2) it equals ∫_1^L W'(λ)/(λ³ − 1) dλ
with W(λ) = W(I1(λ), I2(λ)).

How each quantity is evaluated in double precision (the emitter writes exactly this into C):

* E, closed form, rational in L: the factored form (L − 1)·P(L)/Q(L), which loses no digits near 1.
* E, closed form, not rational (e.g. a log L term): for |L − 1| < NEAR, E = h ∫_0^1 g(1 + t h) dt
  with h = L − 1 by NEAR_NODES-point Gauss–Legendre (no cancellation); the closed form elsewhere.
* E, no verified closed form: adaptive Gauss–Legendre in s = ln λ, QUADRATURE below.
* g, when it keeps the removable 0/0 at λ = 1 (stress laws not rational in λ, e.g. Ogden):
  for |λ − 1| < NEAR, D(λ)/(λ − 1) = ∫_0^1 D'(1 + t h) dt by Gauss–Legendre, then
  g = 2 [D/(λ−1)] / (λ(λ² + λ + 1)); likewise g' from ∫_0^1 t D''(1 + t h) dt.

Closed form or quadrature is decided by the spec and the integrand, never by a clock, so the
emitted method does not depend on machine load: a Laurent polynomial in λ (every W polynomial in
I1, I2) is integrated term by term; otherwise sympy's integrate is asked only when the spec says
`closed_form = true` (it has no time limit then: it can take minutes, and fail), and
`closed_form = false` asks for the quadrature outright.  sympy's answer is trusted only after
verify.py has compared it with mpmath quadrature.
"""

from __future__ import annotations

from dataclasses import dataclass

import mpmath
import sympy as sp

from .budget import integrate_allowed
from .mechanics import L, Mechanics, lam
from .spec import ModelSpec

NEAR = 0.1          # half-width of the near-reference branch in L (and λ)
NEAR_NODES = 12     # Gauss–Legendre points on [0, 1] for that branch: error ~ (NEAR/2)^24

QUADRATURE = {
    "nodes": 20,            # Gauss–Legendre points per panel
    "panel": 0.5,           # initial panel width in s = ln λ
    "rtol": 1.0e-10,        # panel accepted when |GL(a,b) − GL(a,m) − GL(m,b)| <= rtol·|GL(a,m) + GL(m,b)|:
                            # that difference estimates the error of GL(a,b); the halves are ~2^-40
                            # times more accurate for analytic integrands, so 1e-10 gives ~1e-16
    "max_depth": 24,
}


@dataclass
class ElasticTerm:
    method: str                 # "closed_form" or "quadrature"
    E: sp.Expr | None           # closed form in L (factored when rational), or None
    E_rational: bool            # closed form is rational: no near-reference branch needed
    g: sp.Expr                  # dE/dL = g(L)
    dg: sp.Expr                 # d²E/dL² = g'(L)
    g_singular: bool            # g needs the near-reference branch
    D: sp.Expr                  # T_θθ − T_rr in L
    dD: sp.Expr
    d2D: sp.Expr
    note: str = ""              # why no closed form, if none


def laurent_antiderivative(g: sp.Expr) -> sp.Expr | None:
    """∫_1^L g dλ term by term when g is a Laurent polynomial in λ (every W polynomial in I1, I2),
    or None.  Exact and instant, where sympy's general integrate can take minutes on these."""
    E = sp.Integer(0)
    for term in sp.Add.make_args(sp.expand(g)):
        coeff, k = term.as_coeff_exponent(lam)
        if coeff.has(lam) or not k.is_Integer:
            return None
        E += coeff * (sp.log(L) if k == -1 else (L**(k + 1) - 1) / (k + 1))
    return E


def try_antiderivative(g: sp.Expr, closed_form: bool | None = None) -> tuple[sp.Expr | None, str]:
    """E(L) = ∫_1^L g dλ in closed form, or (None, reason).  closed_form is the spec's flag."""
    if closed_form is False:
        return None, "closed_form = false in the spec"
    E = laurent_antiderivative(g)
    if E is not None:
        return E, ""
    if closed_form is None:
        return None, ("the integrand is not a Laurent polynomial in the stretch; "
                      "closed_form = true in the spec asks sympy's integrate")
    if not integrate_allowed(g, lam):
        return None, "sympy integrate is not tried for trigonometric, hyperbolic, Abs, Min or Max terms"
    try:
        F = sp.integrate(g, lam)
        if F.has(sp.Integral) or F.has(sp.RootSum) or F.has(sp.Piecewise) or F.has(sp.RootOf):
            return None, "sympy returned no elementary antiderivative"
        F1 = F.subs(lam, 1)
        if F1.has(sp.zoo, sp.oo, sp.nan):
            F1 = sp.limit(F, lam, 1)
        return F.subs(lam, L) - F1, ""
    except Exception as exc:  # sympy can fail in many ways; the numerical path is always safe
        return None, f"sympy integrate failed: {type(exc).__name__}"


def shape_closed_form(E: sp.Expr) -> tuple[sp.Expr, bool]:
    """(form, rational): the factored form when E is rational in L."""
    if E.is_rational_function(L):
        return sp.factor(sp.cancel(sp.together(E))), True
    return sp.collect(sp.expand(E), sp.log(L)), False


def derive_elastic(spec: ModelSpec, mech: Mechanics, allow_closed_form: bool = True) -> ElasticTerm:
    g = mech.integrand.subs(lam, L)
    dg = sp.diff(g, L)
    if dg.is_rational_function(L):
        dg = sp.factor(sp.cancel(dg))
    D = mech.D.subs(lam, L)
    dD = sp.diff(D, L)
    d2D = sp.diff(dD, L)
    E, note = (None, "closed forms disabled")
    if allow_closed_form:
        E, note = try_antiderivative(mech.integrand, spec.closed_form)
    if E is not None:
        form, rational = shape_closed_form(E)
        return ElasticTerm("closed_form", form, rational, g, dg, mech.singular, D, dD, d2D)
    return ElasticTerm("quadrature", None, False, g, dg, mech.singular, D, dD, d2D, note)


# --- nodes ---------------------------------------------------------------------------------------

def gauss_legendre(n: int, dps: int = 40) -> list[tuple[float, float]]:
    """Gauss–Legendre nodes and weights on [0, 1], computed with mpmath, rounded to double."""
    out = []
    with mpmath.workdps(dps):
        for i in range(1, n + 1):
            x = mpmath.cos(mpmath.pi * (i - mpmath.mpf(1) / 4) / (n + mpmath.mpf(1) / 2))
            for _ in range(100):
                p0, p1 = mpmath.mpf(1), x
                for k in range(2, n + 1):
                    p0, p1 = p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k
                dp = n * (x * p1 - p0) / (x * x - 1)
                dx = p1 / dp
                x -= dx
                if abs(dx) < mpmath.mpf(10) ** (-dps + 5):
                    break
            w = 2 / ((1 - x * x) * dp * dp)
            out.append((float((1 - x) / 2), float(w / 2)))
    return sorted(out)


# --- high-precision references (mpmath) -------------------------------------------------------

class Reference:
    """mpmath reference values of g, g', E for one model at fixed parameter values."""

    def __init__(self, term: ElasticTerm, subs: dict, dps: int = 40):
        self.dps = dps
        self._g = sp.lambdify(L, term.g.subs(subs), modules="mpmath")
        self._dg = sp.lambdify(L, term.dg.subs(subs), modules="mpmath")
        self.singular = term.g_singular
        if self.singular:
            self._dD = sp.lambdify(L, term.dD.subs(subs), modules="mpmath")
            self._d2D = sp.lambdify(L, term.d2D.subs(subs), modules="mpmath")

    def _at(self, f, x):
        # Extra working digits absorb the removable 0/0 of singular forms near L = 1.
        with mpmath.workdps(self.dps + (60 if self.singular else 10)):
            x = mpmath.mpf(x)
            if x == 1:
                x += mpmath.mpf(10) ** (-(self.dps + 30))
            return f(x)

    def _near(self, x):
        """(g, g') for a singular integrand near L = 1 from q = ∫₀¹ D'(1+th) dt, q' = ∫₀¹ t D''(1+th) dt."""
        with mpmath.workdps(self.dps + 20):
            x = mpmath.mpf(x)
            h = x - 1
            q = mpmath.quad(lambda t: self._dD(1 + t * h), [0, 1], method="gauss-legendre")
            qp = mpmath.quad(lambda t: t * self._d2D(1 + t * h), [0, 1], method="gauss-legendre")
            c, dc = x * (x * x + x + 1), 3 * x * x + 2 * x + 1
            return 2 * q / c, 2 * qp / c - 2 * q * dc / (c * c)

    def g(self, x):
        # g's 0/0 at L = 1 is first order: 60 extra digits in _at suffice (only g' needs _near)
        return self._at(self._g, x)

    def dg(self, x):
        if self.singular and abs(x - 1) < 1e-4:
            return self._near(x)[1]
        return self._at(self._dg, x)

    def E(self, Lv) -> mpmath.mpf:
        """∫_1^L g dλ = ∫_0^{ln L} g(e^s) e^s ds, tanh–sinh on panels of width ≤ 0.25 in s."""
        with mpmath.workdps(self.dps + 10):
            s_end = mpmath.log(mpmath.mpf(Lv))
            if s_end == 0:
                return mpmath.mpf(0)
            n = max(1, int(abs(s_end) / 0.25) + 1)
            pts = [s_end * k / n for k in range(n + 1)]
            return mpmath.quad(lambda s: self.g(mpmath.exp(s)) * mpmath.exp(s), pts)
