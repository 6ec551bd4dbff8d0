"""derive/mechanics.py: kinematics (2.1)–(2.2), Cauchy stress (2.5), the factored integrand.

The oracle for the stress is computed here from F = diag(λ⁻², λ, λ) independently of
derive/mechanics.py; equalities are checked symbolically where sympy proves them quickly and at
30-digit random points (stretches 0.05–20, parameters drawn from their ranges) otherwise.
"""

from __future__ import annotations

import random
import unittest

import mpmath
import sympy as sp

from derive import mechanics
from derive.elastic import Reference
from derive.mechanics import I1_of_lam, I2_of_lam, STRETCHES, derive_mechanics, lam

from ._support import MODEL_NAMES, build, defaults_subs

I1, I2 = sp.Symbol("I1", real=True), sp.Symbol("I2", real=True)
F = sp.diag(lam**-2, lam, lam)   # deformation gradient of the spherical deformation, (2.1)–(2.2)
B = F * F.T


def strain_energy_models():
    return [n for n in MODEL_NAMES if build(n)[0].law == "strain_energy"]


def cauchy_difference(W):
    """T_θθ − T_rr from (2.5) with B = F Fᵀ, written out here (the pseudo-pressure cancels)."""
    W1, W2 = sp.diff(W, I1), sp.diff(W, I2)
    T = 2 * ((W1 + I1 * W2) * B - W2 * B**2)
    I1v = B.trace()
    I2v = (B.trace()**2 - (B**2).trace()) / 2
    return (T[1, 1] - T[0, 0]).subs({I1: I1v, I2: I2v})


def random_points(spec, rng, n=12):
    """n random (λ, parameter values) pairs, λ log-uniform in [0.05, 20], parameters in range."""
    out = []
    for _ in range(n):
        lv = sp.Float(mpmath.exp(mpmath.mpf(rng.uniform(-3.0, 3.0))), 30)
        vals = {}
        for p in spec.parameters:
            lo, hi = max(p.lo, 1e-3 * p.default if p.default else p.lo), min(p.hi, 10 * p.default + 1)
            vals[p.symbol] = sp.Float(rng.uniform(max(lo, p.lo), hi) if hi > lo else p.default, 30)
        out.append((lv, vals))
    return out


def rel_gap(a, b, at):
    a, b = sp.N(a.subs(at), 30), sp.N(b.subs(at), 30)
    return abs(a - b) / max(abs(a), abs(b), sp.Float(1e-300))


class Kinematics(unittest.TestCase):
    def test_invariants(self):
        self.assertEqual(sp.simplify(I1_of_lam - (lam**-4 + 2 * lam**2)), 0)
        self.assertEqual(sp.simplify(I2_of_lam - (lam**4 + 2 * lam**-2)), 0)
        self.assertEqual(sp.simplify(mechanics.B - B), sp.zeros(3, 3))

    def test_incompressible(self):
        self.assertEqual(sp.simplify(F.det()), 1)
        self.assertEqual(sp.simplify(sp.Mul(*STRETCHES)), 1)
        self.assertEqual(sp.simplify(B.det()), 1)  # I3 = 1

    def test_reference_configuration(self):
        self.assertEqual(I1_of_lam.subs(lam, 1), 3)
        self.assertEqual(I2_of_lam.subs(lam, 1), 3)


class Stress(unittest.TestCase):
    def test_integrand_equals_stress_route(self):
        """Factored g(λ) = 4λ⁻⁵(λ³+1)(W1+λ²W2) equals 2(T_θθ−T_rr)/(λ(λ³−1)) from (2.5)."""
        rng = random.Random(20150101)
        for name in strain_energy_models():
            spec, mech, _ = build(name)
            with self.subTest(name):
                D = cauchy_difference(spec.law_expr)
                self.assertLessEqual(max(rel_gap(D, mech.D, {lam: lv, **v})
                                         for lv, v in random_points(spec, rng)), 1e-25)
                raw = 2 * D / (lam * (lam**3 - 1))
                self.assertFalse(mech.singular)
                worst = max(rel_gap(raw, mech.integrand, {lam: lv, **v})
                            for lv, v in random_points(spec, rng))
                self.assertLessEqual(worst, 1e-25)

    def test_energy_route(self):
        """g(λ) = W'(λ)/(λ³ − 1) with W(λ) = W(I1(λ), I2(λ)): E = ∫ W'(λ)/(λ³−1) dλ."""
        rng = random.Random(7)
        for name in strain_energy_models():
            spec, mech, _ = build(name)
            with self.subTest(name):
                Wl = spec.law_expr.subs({I1: lam**-4 + 2 * lam**2, I2: lam**4 + 2 * lam**-2})
                route = sp.diff(Wl, lam) / (lam**3 - 1)
                worst = max(rel_gap(route, mech.integrand, {lam: lv, **v})
                            for lv, v in random_points(spec, rng))
                self.assertLessEqual(worst, 1e-25)
                # and the integrated E: mpmath quadrature of the W' route against the E that
                # derive/elastic.py produced (its closed form, or its mpmath reference)
                term = build(name)[2]
                subs = defaults_subs(spec)
                f = sp.lambdify(lam, route.subs(subs), modules="mpmath")
                if term.E is not None:
                    E = sp.lambdify(mechanics.L, term.E.subs(subs), modules="mpmath")
                else:
                    E = Reference(term, subs, dps=30).E
                with mpmath.workdps(30):
                    for Lv in ("0.6", "2.2"):  # inside every domain (Gent: I1 - 3 < 10)
                        a = mpmath.quad(f, [1, mpmath.mpf(Lv)])
                        b = E(mpmath.mpf(Lv))
                        self.assertLessEqual(abs(a - b), 1e-25 * abs(a), Lv)

    def test_neo_hookean_deviatoric_stress_is_2_10(self):
        spec, mech, _ = build("neo_hookean")
        eta = spec.parameters[0].symbol
        self.assertEqual(sp.simplify(mech.tau_rr - 2 * eta / 3 * (lam**-4 - lam**2)), 0)
        self.assertEqual(sp.simplify(mech.tau_tt - eta / 3 * (lam**2 - lam**-4)), 0)
        # (2.8): T_θθ − T_rr = η(λ² − λ⁻⁴)
        self.assertEqual(sp.simplify(mech.D - eta * (lam**2 - lam**-4)), 0)

    def test_mooney_rivlin_stress(self):
        # From (2.5) with W1 = η1/2, W2 = η2/2: T = (η1 + η2 I1) B − η2 B², hence
        # T_θθ − T_rr = η1(λ² − λ⁻⁴) + η2(λ⁴ − λ⁻²), zero at λ = 1.
        spec, mech, _ = build("mooney_rivlin")
        e1, e2 = spec.symbols
        self.assertEqual(sp.simplify(mech.D - (e1 * (lam**2 - lam**-4) + e2 * (lam**4 - lam**-2))), 0)

    def test_ogden_stress(self):
        # T_i = λ_i ∂W/∂λ_i − 𝒫: T_θθ − T_rr = (2μ/α)(λ^α − λ^(−2α)); α = 2 is neo-Hookean.
        spec, mech, _ = build("ogden")
        mu, alpha = spec.symbols
        expected = 2 * mu / alpha * (lam**alpha - lam**(-2 * alpha))
        rng = random.Random(3)
        worst = max(rel_gap(mech.D, expected, {lam: lv, **v}) for lv, v in random_points(spec, rng))
        self.assertLessEqual(worst, 1e-25)
        self.assertEqual(sp.simplify(mech.D.subs(alpha, 2) - mu * (lam**2 - lam**-4)), 0)
        self.assertTrue(mech.singular)  # λ^α is not rational: the 0/0 at λ = 1 stays

    def test_stress_laws_as_written(self):
        spec, mech, _ = build("linear_elastic")
        eta = spec.symbols[0]
        self.assertEqual(sp.simplify(mech.D - 2 * eta * ((lam - 1) - (lam**-2 - 1))), 0)  # (A6)
        spec, mech, _ = build("yang_church")
        eta = spec.symbols[0]
        self.assertEqual(sp.simplify(mech.D - 2 * eta * (1 - lam**-3)), 0)  # (A9)
        for name in ("linear_elastic", "yang_church"):
            self.assertFalse(build(name)[1].singular)  # rational D: (λ − 1) cancelled

    def test_deviatoric_stress_trace_free(self):
        for name in MODEL_NAMES:
            mech = build(name)[1]
            with self.subTest(name):
                self.assertEqual(sp.simplify(mech.tau_rr + 2 * mech.tau_tt), 0)
                self.assertEqual(sp.simplify(mech.tau_tt - mech.tau_rr - mech.D), 0)

    def test_stress_free_reference(self):
        for name in MODEL_NAMES:
            spec, mech, _ = build(name)
            with self.subTest(name):
                self.assertEqual(sp.simplify(mech.D.subs(lam, 1)), 0)
                if mech.reference_energy is not None:
                    self.assertEqual(sp.simplify(mech.reference_energy), 0)

    def test_derive_mechanics_deterministic(self):
        spec = build("mooney_rivlin")[0]
        a, b = derive_mechanics(spec), derive_mechanics(spec)
        self.assertEqual(sp.srepr(a.integrand), sp.srepr(b.integrand))


if __name__ == "__main__":
    unittest.main()
