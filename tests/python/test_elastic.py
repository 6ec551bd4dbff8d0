"""derive/elastic.py: the elastic term E(L) of every shipped model.

Oracles: the paper's closed forms (2.18), (A4) corrected, (A8), (A10) and Table 1; the small-strain
limit E ≈ 4ηε; mpmath quadrature of g at 30+ digits; known limits between models (Ogden α = 2,
Gent Jm → ∞, Fung α → 0 and Mooney–Rivlin η2 = 0 are all neo-Hookean).
"""

from __future__ import annotations

import unittest

import mpmath
import sympy as sp

from derive.elastic import Reference
from derive.mechanics import L
from derive.mirror import Mirror

from ._support import MODEL_NAMES, QUADRATURE_MODELS, ROOT, build, defaults_subs, fast_reference

DPS = 30


def sym(name):
    return sp.Symbol(name, real=True)


eta, eta1, eta2 = sym("eta"), sym("eta1"), sym("eta2")

PAPER = {
    "neo_hookean": eta / 2 * (5 - 4 / L - 1 / L**4),                                   # (2.18)
    "linear_elastic": 2 * eta * (1 - 1 / L**2),                                        # (A8)
    "yang_church": 4 * eta / 3 * (1 - 1 / L**3),                                       # (A10)
    "mooney_rivlin": eta1 / 2 * (5 - 4 / L - 1 / L**4) + eta2 * (2 * L - 1 / L**2 - 1),  # (A4) corrected
    "newtonian": sp.Integer(0),                                                        # (2.17), η = 0
}
A4_PRINTED = eta1 / 2 * (5 - 4 / L - 1 / L**4) - eta2 * (2 * L - 1 / L**2 - 1)


def E_mp(name, subs=None):
    """mpmath E(L) of a shipped model at the given (or default) parameters: the closed form, or
    tanh–sinh quadrature of g (derive.elastic.Reference) on the quadrature path."""
    spec, _, term = build(name)
    subs = subs if subs is not None else defaults_subs(spec)
    if term.E is not None:
        f = sp.lambdify(L, term.E.subs(subs), modules="mpmath")
        return lambda x: f(mpmath.mpf(x))
    return fast_reference(term, subs, dps=DPS).E


def nh_E(etav):
    """(2.18) in mpmath, factored (no cancellation near L = 1) and at 40 digits."""
    def E(x):
        with mpmath.workdps(40):
            x = mpmath.mpf(x)
            return +(mpmath.mpf(etav) * (x - 1) * (5 * x**3 + x**2 + x + 1) / (2 * x**4))
    return E


def rel(a, b):
    return abs(a - b) / max(abs(b), mpmath.mpf(10)**-300)


class ClosedForms(unittest.TestCase):
    def test_paper_closed_forms(self):
        for name, paper in PAPER.items():
            with self.subTest(name):
                term = build(name)[2]
                self.assertEqual(term.method, "closed_form")
                self.assertTrue(term.E_rational)
                self.assertEqual(sp.simplify(term.E - paper), 0)

    def test_mooney_rivlin_printed_A4_fails_small_strain(self):
        # E ≈ 4ηε with η = η1 + η2; the printed (A4) gives 4(η1 − η2)ε.
        slope = sp.simplify(sp.diff(A4_PRINTED, L).subs(L, 1))
        self.assertEqual(sp.simplify(slope - 4 * (eta1 - eta2)), 0)
        self.assertNotEqual(sp.simplify(slope - 4 * (eta1 + eta2)), 0)
        corrected = sp.simplify(sp.diff(PAPER["mooney_rivlin"], L).subs(L, 1))
        self.assertEqual(sp.simplify(corrected - 4 * (eta1 + eta2)), 0)
        # both vanish at L = 1, so only the slope (and the stress route) expose the misprint
        self.assertEqual(A4_PRINTED.subs(L, 1), 0)

    def test_mooney_rivlin_printed_A4_fails_stress_route(self):
        # dE/dL must equal g = 2(T_θθ − T_rr)/(L(L³ − 1)) from (2.5); the printed form is off by
        # −2η2 d/dL(2L − 1/L² − 1) = −4η2(1 + 1/L³).
        g = build("mooney_rivlin")[2].g
        self.assertEqual(sp.simplify(sp.diff(PAPER["mooney_rivlin"], L) - g), 0)
        gap = sp.simplify(sp.diff(A4_PRINTED, L) - g)
        self.assertEqual(sp.simplify(gap + 4 * eta2 * (1 + 1 / L**3)), 0)

    def test_mooney_rivlin_eta2_zero_is_neo_hookean(self):
        E = build("mooney_rivlin")[2].E
        self.assertEqual(sp.simplify(E.subs({eta2: 0, eta1: eta}) - PAPER["neo_hookean"]), 0)

    def test_table1_force(self):
        # Table 1: non-dimensional force L² E/η and its asymptotes for L → 0 and L → ∞.
        table = {
            "neo_hookean": (sp.Rational(1, 2) * (5 * L**2 - 4 * L - L**-2),
                            -sp.Rational(1, 2) * L**-2, sp.Rational(5, 2) * L**2),
            "yang_church": (sp.Rational(4, 3) * (L**2 - 1 / L), -sp.Rational(4, 3) / L,
                            sp.Rational(4, 3) * L**2),
            "linear_elastic": (2 * (L**2 - 1), sp.Integer(-2), 2 * L**2),
        }
        for name, (force, small, large) in table.items():
            with self.subTest(name):
                f = sp.simplify(L**2 * build(name)[2].E / eta)
                self.assertEqual(sp.simplify(f - force), 0)
                self.assertEqual(sp.limit(f / small, L, 0, "+"), 1)
                self.assertEqual(sp.limit(f / large, L, sp.oo), 1)
                # the asymptote is the leading term: the remainder is of lower order
                self.assertEqual(sp.limit((f - small) / small, L, 0, "+"), 0)
        self.assertEqual(sp.limit(L**2 * build("linear_elastic")[2].E / eta, L, 0, "+"), -2)


class EveryModel(unittest.TestCase):
    def test_E_of_1_is_zero(self):
        for name in MODEL_NAMES:
            spec, _, term = build(name)
            with self.subTest(name):
                if term.E is not None:
                    self.assertEqual(sp.simplify(term.E.subs(L, 1)), 0)
                p = [q.default for q in spec.parameters]
                self.assertEqual(Mirror(term, spec.symbols).E(1.0, p), 0.0)

    def test_slope_at_reference_is_4_eta(self):
        for name in MODEL_NAMES:
            spec, mech, term = build(name)
            with self.subTest(name):
                if term.g_singular:
                    # g = 2D/(L(L³−1)) is 0/0 at L = 1 with D(1) = 0: g(1) = 2D'(1)/3
                    self.assertEqual(sp.simplify(term.D.subs(L, 1)), 0)
                    g1 = 2 * term.dD.subs(L, 1) / 3
                else:
                    g1 = term.g.subs(L, 1)
                self.assertEqual(sp.simplify(g1 - 4 * spec.shear_modulus), 0)
                # numerically, with the limit taken by mpmath at 40 digits
                subs = defaults_subs(spec)
                ref = Reference(term, subs, dps=40)
                with mpmath.workdps(40):
                    etav = mpmath.mpf(str(sp.N(spec.shear_modulus.subs(subs), 45)))
                    g = ref.g(mpmath.mpf(1) + mpmath.mpf(10)**-25)
                    self.assertLessEqual(abs(g - 4 * etav), 1e-18 * max(etav, 1))

    def test_small_strain(self):
        # E(1 + ε)/(4ηε) → 1 with an O(ε) error.
        for name in MODEL_NAMES:
            spec, _, term = build(name)
            with self.subTest(name):
                etav = mpmath.mpf(float(spec.shear_modulus.subs(defaults_subs(spec))))
                E = E_mp(name)
                with mpmath.workdps(DPS + 10):
                    for k in (3, 6, 9, 12):
                        eps = mpmath.mpf(10)**-k
                        for e in (eps, -eps):
                            v = E(1 + e)
                            if etav == 0:
                                self.assertEqual(v, 0)
                            else:
                                self.assertLess(abs(v / (4 * etav * e) - 1), 50 * eps, (k, e))

    def test_derivatives_consistent(self):
        for name in MODEL_NAMES:
            _, _, term = build(name)
            with self.subTest(name):
                self.assertEqual(sp.simplify(sp.diff(term.g, L) - term.dg), 0)
                self.assertEqual(sp.simplify(sp.diff(term.D, L) - term.dD), 0)
                if term.E is not None:
                    self.assertEqual(sp.simplify(sp.diff(term.E, L) - term.g), 0)

    def test_closed_forms_match_quadrature(self):
        # sympy's antiderivative is trusted only against mpmath: 30-digit quadrature of g.
        for name in MODEL_NAMES:
            spec, _, term = build(name)
            if term.E is None:
                continue
            with self.subTest(name):
                subs = defaults_subs(spec)
                ref = fast_reference(term, subs, dps=DPS)
                f = E_mp(name)
                etav = float(spec.shear_modulus.subs(subs))
                for x in ("0.001", "0.05", "0.7", "1.3", "20", "1000"):
                    with mpmath.workdps(DPS + 10):
                        q, c = ref.E(x), f(x)
                        scale = max(abs(q), etav * abs(mpmath.mpf(x) - 1), mpmath.mpf(10)**-300)
                        self.assertLess(abs(q - c) / scale, 1e-25, x)

    def test_quadrature_models_take_the_quadrature_path(self):
        # Their specs say closed_form = false; the committed headers confirm the generator
        # takes that path.
        for name in QUADRATURE_MODELS:
            with self.subTest(name):
                self.assertEqual(build(name)[2].method, "quadrature")
                text = (ROOT / "generated" / f"hb_model_{name}.h").read_text()
                self.assertIn("E(L):      adaptive 20-point Gauss-Legendre", text)


class Limits(unittest.TestCase):
    """Quadrature-path models against neo-Hookean in their neo-Hookean limits (mpmath, 30 digits)."""

    XS = ("0.3", "0.6", "0.95", "1.05", "2", "3")

    def model_subs(self, name, **vals):
        spec = build(name)[0]
        return {p.symbol: sp.nsimplify(vals.get(p.name, p.default), rational=True)
                for p in spec.parameters}

    def test_ogden_alpha_2_is_neo_hookean(self):
        subs = self.model_subs("ogden", shear_modulus=1e5, alpha=2)
        E, nh = E_mp("ogden", subs), nh_E(1e5)
        for x in self.XS + ("0.01", "100"):
            with mpmath.workdps(DPS):
                self.assertLess(rel(E(x), nh(x)), 1e-25, x)
        # and in double precision: the float64 mirror of the emitted C
        spec, _, term = build("ogden")
        m = Mirror(term, spec.symbols)
        for x in (0.01, 0.5, 0.999999, 1.0 + 1e-9, 1.05, 2.0, 100.0):
            exact = nh(x)
            scale = max(abs(exact), 1e5 * abs(x - 1))
            self.assertLessEqual(float(abs(m.E(x, [1e5, 2.0]) - exact) / scale), 1e-13, x)

    def test_gent_tends_to_neo_hookean(self):
        # E_gent = E_nh + O(1/Jm): the gap falls 100-fold per 100-fold increase of Jm.
        nh = nh_E(1e5)
        gaps = []
        for jm in (1e4, 1e6, 1e8):
            E = E_mp("gent", self.model_subs("gent", locking_invariant=jm))
            with mpmath.workdps(DPS):
                gaps.append(max(rel(E(x), nh(x)) for x in self.XS))
        self.assertLess(gaps[-1], 1e-6)
        for a, b in zip(gaps, gaps[1:]):
            self.assertAlmostEqual(float(a / b), 100.0, delta=5.0)

    def test_fung_tends_to_neo_hookean(self):
        # E_fung = E_nh + O(α)
        nh = nh_E(1e5)
        gaps = []
        for alpha in (1e-4, 1e-6, 1e-8):
            E = E_mp("fung", self.model_subs("fung", alpha=alpha))
            with mpmath.workdps(DPS):
                gaps.append(max(rel(E(x), nh(x)) for x in self.XS))
        self.assertLess(gaps[-1], 1e-6)
        for a, b in zip(gaps, gaps[1:]):
            self.assertAlmostEqual(float(a / b), 100.0, delta=5.0)

    def test_quadratic_kv_alpha_0_is_neo_hookean(self):
        spec, _, term = build("quadratic_kv")
        mu, alpha = spec.symbols
        self.assertEqual(sp.simplify(term.E.subs({alpha: 0, mu: eta}) - PAPER["neo_hookean"]), 0)

    def test_yeoh_one_term_is_neo_hookean(self):
        spec, _, term = build("yeoh")
        c1, c2, c3 = spec.symbols
        self.assertEqual(sp.simplify(term.E.subs({c2: 0, c3: 0, c1: eta / 2}) - PAPER["neo_hookean"]), 0)


if __name__ == "__main__":
    unittest.main()
