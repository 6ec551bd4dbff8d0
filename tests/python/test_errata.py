"""Errata of Gaudron, Warnez & Johnsen (2015), each proved symbolically (docs/errata.md)."""

import json
import os
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

import sympy as sp

from derive.elastic import derive_elastic
from derive.mechanics import L, B, cauchy_stress_invariants, derive_mechanics, lam
from derive.spec import load_spec

ROOT = Path(__file__).resolve().parents[2]
eta1, eta2 = sp.symbols("eta1 eta2", positive=True)


class MooneyRivlin(unittest.TestCase):
    """(A2) and (A4): the η2 terms."""

    @classmethod
    def setUpClass(cls):
        spec = load_spec(ROOT / "derive/models/mooney_rivlin.toml")
        cls.mech = derive_mechanics(spec)
        cls.term = derive_elastic(spec, cls.mech)

    def test_printed_A4_fails_small_strain(self):
        printed = eta1 / 2 * (5 - 4 / L - L**-4) - eta2 * (2 * L - L**-2 - 1)
        slope = sp.simplify(sp.diff(printed, L).subs(L, 1))
        self.assertEqual(sp.simplify(slope - 4 * (eta1 - eta2)), 0)   # 4(η1 − η2), not 4η
        self.assertNotEqual(sp.simplify(slope - 4 * (eta1 + eta2)), 0)

    def test_corrected_A4_is_the_derivation(self):
        corrected = eta1 / 2 * (5 - 4 / L - L**-4) + eta2 * (2 * L - L**-2 - 1)
        E = self.term.E.subs({sp.Symbol("eta1", real=True): eta1, sp.Symbol("eta2", real=True): eta2})
        self.assertEqual(sp.simplify(E - corrected), 0)
        self.assertEqual(sp.simplify(sp.diff(corrected, L).subs(L, 1) - 4 * (eta1 + eta2)), 0)

    def test_printed_A2_not_stress_free(self):
        # (A2) as printed: T_rr = η1 λ⁻⁴ − 2η2 λ⁻², T_θθ = η1 λ² − η2 (λ⁴ − λ⁻²)
        t_rr = eta1 * lam**-4 - 2 * eta2 * lam**-2
        t_tt = eta1 * lam**2 - eta2 * (lam**4 - lam**-2)
        self.assertEqual(sp.simplify((t_tt - t_rr).subs(lam, 1)), 2 * eta2)

    def test_corrected_A2_equals_2_5(self):
        # T = 2 W1 B − 2 W2 B⁻¹ differs from (2.5) only by an isotropic part (Cayley–Hamilton)
        I1, I2 = sp.Symbol("I1", real=True), sp.Symbol("I2", real=True)
        T = cauchy_stress_invariants(eta1 / 2 * (I1 - 3) + eta2 / 2 * (I2 - 3))
        Binv = B.inv()
        T2 = eta1 * B - eta2 * Binv
        self.assertEqual(sp.simplify((T[1, 1] - T[0, 0]) - (T2[1, 1] - T2[0, 0])), 0)
        self.assertEqual(sp.simplify(T2[0, 0] - (eta1 * lam**-4 - eta2 * lam**4)), 0)
        self.assertEqual(sp.simplify(T2[1, 1] - (eta1 * lam**2 - eta2 * lam**-2)), 0)


class Linearisation(unittest.TestCase):
    """(3.7) and (3.10) from the paper's own (3.4) and (3.9)."""

    def test_3_7_elastic_term_is_4eta_over_3(self):
        p_inf, p_v, S, R, eta = sp.symbols("p_inf p_v S R eta", positive=True)
        pG0 = p_inf - p_v + 2 * S / R                 # equilibrium at R0 (§3.2)
        omega2 = 3 * pG0 - 2 * S / R + 4 * eta        # ρR²ω² from (3.4), k = 1
        bound = sp.solve(sp.Eq(omega2, 0), p_v)[0] - p_inf   # stable iff p_v − p_inf < bound
        self.assertEqual(sp.simplify(bound - (4 * S / R + 4 * eta) / 3), 0)
        self.assertNotEqual(sp.simplify(bound - (4 * S / R + eta) / 3), 0)

    def test_3_10_newtonian_limit(self):
        A, C, x = sp.symbols("A C x", positive=True)
        # (3.9) with η = 0: Ṙ = 0 where C + A log(R/R0) = 0
        root = sp.solve(sp.Eq(C + A * sp.log(x), 0), x)[0]
        self.assertEqual(sp.simplify(root - sp.exp(-C / A)), 0)   # not exp(A/C)


CC = shutil.which("cc") or shutil.which("gcc") or shutil.which("clang")


class ProjectFollowsTheCorrections(unittest.TestCase):
    """The shipped code, not only the algebra: the committed generated C and the CLI's analysis
    give the corrected forms and not the printed ones."""

    @unittest.skipIf(CC is None, "no C compiler")
    def test_generated_C_mooney_rivlin_is_corrected_A4(self):
        # E from generated/hb_model_mooney_rivlin.h, compiled and run, against (A4) both ways.
        e1, e2 = 7e4, 3e4
        xs = (0.3, 0.5, 0.9, 0.999, 1.001, 1.5, 3.0, 10.0)
        src = ('#include <stdio.h>\n#include "hb_model_mooney_rivlin.h"\n'
               "int main(void) { const double p[2] = {%r, %r}; const double x[] = {%s};\n"
               '  for (int i = 0; i < %d; i++) printf("%%.17g\\n", hb_mooney_rivlin_E(x[i], p));\n'
               "  return 0; }\n") % (e1, e2, ", ".join(map(repr, xs)), len(xs))
        with tempfile.TemporaryDirectory() as d:
            c, exe = Path(d) / "a4.c", Path(d) / "a4"
            c.write_text(src)
            r = subprocess.run([CC, "-std=c11", "-O1", "-I", str(ROOT / "src" / "lib"), "-I", str(ROOT / "generated"),
                                str(c), "-o", str(exe), "-lm"], capture_output=True, text=True, timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr)
            got = [float(v) for v in subprocess.run([str(exe)], capture_output=True, text=True,
                                                    timeout=30, check=True).stdout.split()]
        for x, E in zip(xs, got):
            corrected = e1 / 2 * (5 - 4 / x - x**-4) + e2 * (2 * x - x**-2 - 1)
            printed = e1 / 2 * (5 - 4 / x - x**-4) - e2 * (2 * x - x**-2 - 1)
            with self.subTest(L=x):
                self.assertLessEqual(abs(E - corrected), 1e-12 * max(abs(corrected), 4 * (e1 + e2) * abs(x - 1)))
                self.assertGreater(abs(E - printed), 1e-3 * abs(corrected))

    def test_analyze_uses_corrected_3_7(self):
        # hyperbubble analyze's stability threshold for k = 1 is (4S/R0 + 4η)/3, not (4S/R0 + η)/3,
        # and a scene between the two thresholds is reported stable.
        cli = os.environ.get("HB_CLI")
        if not cli:
            self.skipTest("HB_CLI (the built hyperbubble) not given; ctest sets it")
        # p_G0 = p0 − p_v + 2S/R0 ≥ 0 bounds p_v − p0 by 2S/R0 = 1e4 Pa; with η = 1 kPa the
        # thresholds are 7e3 Pa (printed) and 8e3 Pa (derived): 7.5e3 Pa lies between them.
        S, R0, eta = 0.05, 10e-6, 1e3
        scene = ROOT / "examples" / "harmonic_100kHz_neo_hookean.toml"
        for pv, stable in ((2300.0, True), (1.075e5, True), (1.09e5, False)):
            with self.subTest(p_v=pv):
                r = subprocess.run([cli, "analyze", str(scene), "--set", f"bubble.vapour_pressure={pv!r}",
                                    "--set", f"medium.parameters.shear_modulus={eta!r}"],
                                   capture_output=True, text=True, timeout=60)
                self.assertEqual(r.returncode, 0, r.stderr)
                a = json.loads(r.stdout)
                thr = a["stability"]["threshold_derived_Pa"]
                self.assertAlmostEqual(thr / ((4 * S / R0 + 4 * eta) / 3), 1.0, delta=1e-14)
                self.assertAlmostEqual(a["stability"]["threshold_printed_3_7_Pa"] / ((4 * S / R0 + eta) / 3),
                                       1.0, delta=1e-14)
                self.assertEqual(a["stable"], stable)


if __name__ == "__main__":
    unittest.main()
