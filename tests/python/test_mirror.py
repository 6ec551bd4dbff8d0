"""derive/mirror.py: the float64 mirror of the emitted C meets its accuracy bound,

    |E − E_mp| ≤ 1e-13 · max(|E_mp|, η|L − 1|),   |dE/dL − g_mp| ≤ 1e-13 · max(|g_mp|, η),

at ≥ 200 stretches from 1e-3 to 1e3 inside each model's domain (verify.stretches), including
points within 1e-8 of L = 1, against mpmath at 30+ digits (the verified closed form, or
quadrature of g).  Also: the Gauss–Legendre rules the C uses.
"""

from __future__ import annotations

import math
import re
import unittest
from fractions import Fraction

import mpmath
import sympy as sp

from derive.mechanics import L
from derive.elastic import NEAR_NODES, QUADRATURE, Reference, gauss_legendre
from derive.mirror import Mirror
from derive.verify import domain_edge, domain_ok, reference_E_table, stretches

from ._support import MODEL_NAMES, QUADRATURE_MODELS, ROOT, build, defaults_subs, fast_reference

BOUND = 1e-13
U = 2.0**-53


def kappa_floor(x, E, g):
    """Conditioning floor 4κu, κ = |L E'(L)/E(L)|: no double-precision evaluation can do better,
    since L itself carries a relative rounding error u (matters only for Fung far from L = 1,
    where κ ≈ 4αL²).  Same allowance as derive/verify.py; stated here so the test owns it."""
    return 4 * float(abs(x * g / E)) * U if E != 0 else 0.0


class MirrorAccuracy(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.data = {}
        for name in MODEL_NAMES:
            spec, _, term = build(name)
            p = [q.default for q in spec.parameters]
            subs = defaults_subs(spec)
            mirror = Mirror(term, spec.symbols)
            ok = domain_ok(mirror, spec, p)
            lo, hi = domain_edge(ok, -1.0), domain_edge(ok, +1.0)
            pts = stretches(lo, hi)
            ref = fast_reference(term, subs, dps=30)
            table = reference_E_table(ref, term, subs, pts)
            eta = float(spec.shear_modulus.subs(subs))
            cls.data[name] = (spec, term, mirror, p, (lo, hi), pts, ref, table, eta)

    def test_grid(self):
        for name, (spec, term, _, _, (lo, hi), pts, *_rest) in self.data.items():
            with self.subTest(name):
                self.assertGreaterEqual(len(pts), 200)
                self.assertTrue(all(lo < x < hi for x in pts))
                self.assertTrue(all(1e-3 <= x <= 1e3 for x in pts))
                near = [x for x in pts if 0 < abs(x - 1) <= 1e-8]
                self.assertTrue(any(x < 1 for x in near) and any(x > 1 for x in near))
                if lo < 1e-3 / 1.02:
                    self.assertAlmostEqual(pts[0], 1e-3, delta=1e-15)
                if hi > 1e3 * 1.02:
                    self.assertAlmostEqual(pts[-1], 1e3, delta=1e-9)

    def test_domains(self):
        # Gent exists only where I1 − 3 < Jm = 10: λ⁻⁴ + 2λ² = 13 at both edges.
        lo, hi = self.data["gent"][4]
        for edge in (lo, hi):
            self.assertAlmostEqual(edge**-4 + 2 * edge**2, 13.0, delta=1e-9)
        # Fung overflows a double far from 1: exp(α(I1 − 3)) with α = 0.5 reaches 1e300 near I1 ≈ 1380
        flo, fhi = self.data["fung"][4]
        self.assertTrue(0.1 < flo < 0.3 and 20 < fhi < 40, (flo, fhi))
        # laws without a limit of their own are bounded only by the double range (|E|, |g| < 1e300)
        for name in ("neo_hookean", "mooney_rivlin", "linear_elastic", "yang_church", "newtonian"):
            lo, hi = self.data[name][4]
            self.assertTrue(lo < 1e-50 and hi > 1e50, (name, lo, hi))

    def test_E_bound(self):
        for name, (spec, term, mirror, p, _, pts, ref, table, eta) in self.data.items():
            with self.subTest(name):
                worst, at = 0.0, None
                for x in pts:
                    exact = table[x]
                    with mpmath.workdps(40):
                        scale = max(abs(exact), eta * abs(mpmath.mpf(x) - 1), mpmath.mpf(10)**-300)
                        err = float(abs(mpmath.mpf(mirror.E(x, p)) - exact) / scale)
                    allow = BOUND + kappa_floor(x, exact, ref.g(x)) * float(abs(exact) / scale)
                    if err / allow > worst:
                        worst, at = err / allow, x
                self.assertLessEqual(worst, 1.0, f"worst at L = {at!r}")

    def test_dE_bound(self):
        for name, (spec, term, mirror, p, _, pts, ref, table, eta) in self.data.items():
            with self.subTest(name):
                worst, at = 0.0, None
                for x in pts:
                    g, dg = ref.g(x), ref.dg(x)
                    with mpmath.workdps(40):
                        scale = max(abs(g), mpmath.mpf(eta), mpmath.mpf(10)**-300)
                        err = float(abs(mpmath.mpf(mirror.g(x, p)) - g) / scale)
                    allow = BOUND + kappa_floor(x, g, dg) * float(abs(g) / scale)
                    if err / allow > worst:
                        worst, at = err / allow, x
                self.assertLessEqual(worst, 1.0, f"worst at L = {at!r}")

    def test_plain_bound_without_conditioning_floor(self):
        # The floor is needed only where the law itself is ill-conditioned; everywhere else the
        # plain 1e-13 bound holds (every model but Fung, and Fung for |ln L| < 1).
        for name, (spec, term, mirror, p, _, pts, ref, table, eta) in self.data.items():
            with self.subTest(name):
                for x in pts:
                    if name == "fung" and abs(math.log(x)) >= 1:
                        continue
                    exact = table[x]
                    with mpmath.workdps(40):
                        scale = max(abs(exact), eta * abs(mpmath.mpf(x) - 1), mpmath.mpf(10)**-300)
                        err = float(abs(mpmath.mpf(mirror.E(x, p)) - exact) / scale)
                    self.assertLessEqual(err, BOUND, x)

    def test_d2E_near_reference(self):
        # d²E/dL² (for implicit steppers' Jacobians) is finite and accurate to 1e-10 through L = 1.
        for name, (spec, term, mirror, p, _, pts, ref, table, eta) in self.data.items():
            with self.subTest(name):
                for x in (1 - 1e-3, 1 - 1e-8, 1 - 1e-12, 1 + 1e-12, 1 + 1e-8, 1 + 1e-3):
                    dg = ref.dg(x)
                    with mpmath.workdps(40):
                        err = float(abs(mpmath.mpf(mirror.dg(x, p)) - dg) / max(abs(dg), eta, 1e-300))
                    self.assertLessEqual(err, 1e-10, x)

    def test_reference_values_independent(self):
        # The quadrature references (tanh–sinh in s = ln λ of g) against a second mpmath route:
        # tanh–sinh in λ of 2D/(λ(λ³ − 1)), the stress difference not yet divided out.
        lam = sp.Symbol("lam", positive=True)
        for name in ("fung", "gent", "ogden"):
            spec, term, _, _, _, pts, _, table, _ = self.data[name]
            with self.subTest(name):
                subs = defaults_subs(spec)
                D = term.D.subs(subs).subs(L, lam)
                f = sp.lambdify(lam, 2 * D / (lam * (lam**3 - 1)), modules="mpmath")
                for x in (pts[0], pts[len(pts) // 4], 0.9, 1.1, pts[3 * len(pts) // 4], pts[-1]):
                    x = min(pts, key=lambda y: abs(y - x))
                    with mpmath.workdps(35):
                        q = mpmath.quad(f, mpmath.linspace(1, mpmath.mpf(x), 8)) if x != 1.0 else 0
                        self.assertLessEqual(abs(q - table[x]), 1e-25 * max(abs(q), mpmath.mpf(10)**-300), x)


class AtTheReference(unittest.TestCase):
    """Exactly at L = 1, against values l'Hôpital gives by hand."""

    def test_ogden_d2E_at_1(self):
        # D = (2μ/α)(λ^α − λ^(−2α)): D'(1) = 6μ, D''(1) = −6μ(α + 1); g = 2D/(L(L³ − 1)) gives
        # g'(1) = D''(1)/3 − 4D'(1)/3 = −2μ(α + 1) − 8μ = −16μ at α = 3.
        spec, _, term = build("ogden")
        m = Mirror(term, spec.symbols)
        self.assertAlmostEqual(m.dg(1.0, [1e5, 3.0]) / -1.6e6, 1.0, delta=1e-14)
        self.assertAlmostEqual(m.g(1.0, [1e5, 3.0]) / 4e5, 1.0, delta=1e-15)

    # derive/elastic.py Reference (bug, reported to the lead): at exactly L = 1 a singular form is
    # evaluated at 1 + 1e-(dps+30) with dps + 60 digits; g' has a second-order 0/0 there, whose
    # numerator (∝ h² = 1e-120) is below the working precision, so Reference.dg(1.0) returns
    # −4e5 instead of −1.6e6 for Ogden (α = 3).  verify() and the CSV tables never ask for L = 1
    # exactly, so no shipped number is affected.
    def test_reference_dg_at_1_ogden(self):
        spec, _, term = build("ogden")
        ref = Reference(term, defaults_subs(spec), dps=30)
        self.assertLess(abs(ref.dg(1.0) / mpmath.mpf(-1.6e6) - 1), 1e-20)


class GaussLegendre(unittest.TestCase):
    def test_polynomials_exact(self):
        for n in (1, 2, 3, 5, NEAR_NODES, QUADRATURE["nodes"]):
            nodes = gauss_legendre(n)
            with self.subTest(n=n):
                self.assertEqual(len(nodes), n)
                self.assertAlmostEqual(sum(w for _, w in nodes), 1.0, delta=1e-15)
                self.assertTrue(all(0 < x < 1 and w > 0 for x, w in nodes))
                self.assertEqual([x for x, _ in nodes], sorted(x for x, _ in nodes))
                for k in range(2 * n):          # ∫_0^1 x^k dx = 1/(k+1), exact to degree 2n − 1
                    s = math.fsum(w * x**k for x, w in nodes)
                    self.assertAlmostEqual(s, 1.0 / (k + 1), delta=1e-15, msg=f"degree {k}")
                # and not beyond: degree 2n is integrated with a visible error
                s = sum(Fraction(w) * Fraction(x)**(2 * n) for x, w in nodes)
                self.assertGreater(abs(float(s - Fraction(1, 2 * n + 1))), 1e-14 if n < 8 else 0)

    def test_symmetric(self):
        nodes = gauss_legendre(QUADRATURE["nodes"])
        for (x, w), (y, v) in zip(nodes, reversed(nodes)):
            self.assertAlmostEqual(x + y, 1.0, delta=1e-15)
            self.assertAlmostEqual(w, v, delta=1e-16)

    def test_independent_golub_welsch(self):
        # Newton on P_n (gauss_legendre) against a second algorithm: the eigenvalues of the Jacobi
        # matrix of the Legendre recurrence and the squared first components of its eigenvectors
        # (Golub & Welsch 1969), both at 40 digits, then rounded to double.  They must agree to the
        # last bit but one.
        for n in (NEAR_NODES, QUADRATURE["nodes"]):
            with self.subTest(n=n), mpmath.workdps(40):
                J = mpmath.zeros(n, n)
                for k in range(1, n):
                    J[k, k - 1] = J[k - 1, k] = k / mpmath.sqrt(4 * k * k - 1)
                vals, vecs = mpmath.eigsy(J)
                ref = sorted((float((1 - vals[i]) / 2), float(vecs[0, i]**2)) for i in range(n))
                for (x, w), (xr, wr) in zip(gauss_legendre(n), ref):
                    self.assertLessEqual(abs(x - xr), 2 * U * max(xr, 1e-300), (x, xr))
                    self.assertLessEqual(abs(w - wr), 2 * U * wr, (w, wr))

    def test_committed_C_uses_these_rules(self):
        # The node/weight tables of the committed quadrature headers are exactly these doubles.
        table = re.compile(r"static const double hb_(\w+)_(near|quad)_([xw])\[(\d+)\] = \{([^}]*)\};")
        for name in QUADRATURE_MODELS:
            seen = set()
            text = (ROOT / "generated" / f"hb_model_{name}.h").read_text()
            for model, which, xw, n, body in table.findall(text):
                nodes = gauss_legendre(int(n))
                want = [x for x, _ in nodes] if xw == "x" else [w for _, w in nodes]
                with self.subTest(f"{model} {which} {xw}"):
                    self.assertEqual(int(n), NEAR_NODES if which == "near" else QUADRATURE["nodes"])
                    self.assertEqual([float(v) for v in body.split(",")], want)
                seen.add((which, xw))
            self.assertLessEqual({("quad", "x"), ("quad", "w")}, seen, name)


if __name__ == "__main__":
    unittest.main()
