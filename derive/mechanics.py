"""Kinematics and stress of the spherical, incompressible deformation.

Gaudron, Warnez & Johnsen (2015), eqs (2.1)–(2.2) and (2.15): a material shell at r_o moves to
r(r_o, t) = (r_o³ + R³ − R_o³)^{1/3}.  With the hoop stretch λ = r/r_o, the principal stretches are
λ_r = λ⁻² (incompressibility, det F = 1) and λ_θ = λ_φ = λ, so

    B = F Fᵀ = diag(λ⁻⁴, λ², λ²),   I1 = tr B = λ⁻⁴ + 2λ²,   I2 = ½[(tr B)² − tr B²] = λ⁴ + 2λ⁻².

The elastic Cauchy stress follows from (2.5) for W(I1, I2), from T_i = λ_i ∂W/∂λ_i − 𝒫 for
W(λ1, λ2, λ3), or is given directly as D(λ) = T_θθ − T_rr.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .spec import ModelSpec

lam = sp.Symbol("lam", positive=True)   # hoop stretch λ = r / r_o
L = sp.Symbol("L", positive=True)       # stretch of the bubble wall, R / R_o
I1s, I2s = sp.Symbol("I1", real=True), sp.Symbol("I2", real=True)

# Kinematics, eqs (2.1)–(2.2): principal stretches and invariants as functions of λ.
STRETCHES = (lam**-2, lam, lam)
B = sp.diag(lam**-4, lam**2, lam**2)
I1_of_lam = sp.expand(B.trace())
I2_of_lam = sp.expand((B.trace()**2 - (B * B).trace()) / 2)


@dataclass
class Mechanics:
    """What the deformation gives for one model, as functions of λ (and the parameters)."""

    D: sp.Expr          # T_θθ − T_rr, Pa
    integrand: sp.Expr  # g(λ) = 2 D / (λ (λ³ − 1)), so that E(L) = ∫_1^L g dλ and dE/dL = g(L)
    singular: bool      # True if `integrand` still has the removable 0/0 at λ = 1
    tau_rr: sp.Expr     # deviatoric elastic stress components, Pa (trace-free)
    tau_tt: sp.Expr
    reference_energy: sp.Expr | None   # W at the reference configuration (strain-energy laws)


def _law_symbols(spec: ModelSpec) -> dict[str, sp.Symbol]:
    return {str(s): s for s in spec.law_expr.free_symbols}


def cauchy_stress_invariants(W: sp.Expr) -> sp.Matrix:
    """Elastic Cauchy stress (2.5) without the pseudo-pressure, for W(I1, I2), as a function of λ."""
    W1, W2 = sp.diff(W, I1s), sp.diff(W, I2s)
    T = 2 * ((W1 + I1s * W2) * B - W2 * B * B)
    return T.subs({I1s: I1_of_lam, I2s: I2_of_lam})


def stress_difference(spec: ModelSpec) -> sp.Expr:
    """T_θθ − T_rr as a function of λ for the spec's law."""
    if spec.law == "strain_energy":
        T = cauchy_stress_invariants(spec.law_expr)
        return sp.simplify(T[1, 1] - T[0, 0])
    if spec.law == "stretch_energy":
        syms = _law_symbols(spec)
        l1, l2 = (syms.get(n, sp.Symbol(n, real=True)) for n in ("l1", "l2"))
        W = spec.law_expr
        at = dict(zip((sp.Symbol("l1", real=True), sp.Symbol("l2", real=True),
                       sp.Symbol("l3", real=True)), STRETCHES))
        # Principal Cauchy stresses T_i = λ_i ∂W/∂λ_i − 𝒫 (incompressible): the 𝒫 cancels.
        t_rr = (l1 * sp.diff(W, l1)).subs(at)
        t_tt = (l2 * sp.diff(W, l2)).subs(at)
        return sp.powsimp(sp.expand_power_base(sp.simplify(t_tt - t_rr), force=True))
    # stress_difference: given directly in terms of λ
    return spec.law_expr.subs(sp.Symbol("lam", real=True), lam)


def integrand_strain_energy(W: sp.Expr) -> sp.Expr:
    """g(λ) for W(I1, I2) in factored form, free of the 0/0 at λ = 1.

    With B from (2.1), T_θθ − T_rr = 2λ⁻⁴(λ⁶ − 1)(W₁ + λ² W₂) (the B² term of (2.5) contributes
    −2W₂(λ⁴ − λ⁻⁸) = −2W₂λ⁻⁸(λ⁶−1)(λ⁶+1)), and (λ⁶ − 1)/(λ³ − 1) = λ³ + 1, hence

        g(λ) = 2(T_θθ − T_rr)/(λ(λ³ − 1)) = 4 λ⁻⁵ (λ³ + 1) (W₁ + λ² W₂).

    verify.py checks this identity against the stress computed from (2.5).
    """
    W1, W2 = sp.diff(W, I1s), sp.diff(W, I2s)
    inner = (W1 + lam**2 * W2).subs({I1s: I1_of_lam, I2s: I2_of_lam})
    return 4 * (lam**3 + 1) / lam**5 * inner


def derive_mechanics(spec: ModelSpec) -> Mechanics:
    D = stress_difference(spec)
    ref_energy = None
    if spec.law == "strain_energy":
        g = integrand_strain_energy(spec.law_expr)
        singular = False
        ref_energy = spec.law_expr.subs({I1s: 3, I2s: 3})
    else:
        raw = 2 * D / (lam * (lam**3 - 1))
        g = sp.cancel(sp.together(raw))
        # cancel() removes the common factor (λ − 1) whenever D is rational in λ.
        num, den = sp.fraction(g)
        singular = bool(den.subs(lam, 1) == 0) or not g.is_rational_function(lam)
        if not singular:
            g = sp.factor(g)
        else:
            g = raw
        if spec.law == "stretch_energy":
            at = dict(zip((sp.Symbol("l1", real=True), sp.Symbol("l2", real=True),
                           sp.Symbol("l3", real=True)), (1, 1, 1)))
            ref_energy = spec.law_expr.subs(at)
    return Mechanics(D=D, integrand=g, singular=singular, tau_rr=-2 * D / 3, tau_tt=D / 3,
                     reference_energy=ref_energy)
