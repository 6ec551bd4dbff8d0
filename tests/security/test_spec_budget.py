"""The symbolic (and quadrature) work a spec can ask for is bounded deterministically, by the
size and degree of its law and a panel count of the quadrature, not by a clock: (I1-3)**64 and
a sin(I1) term, which made the derivation run past 60 s, are refused within seconds with exit
status 2 and a message naming the key and the law; a quadratic law (the benign twin) verifies.
"""

from __future__ import annotations

import unittest

from derive.spec import SpecError, load_spec

from ._spec_support import TempDir, run_derive, shipped

NH = shipped("neo_hookean").split("[oracle]")[0]
NH_LAW = 'strain_energy = "shear_modulus/2 * (I1 - 3)"'
LIMIT_S = 40.0   # refusals take 2-12 s on a loaded 2-core machine; the bugs took > 60 s


class Budget(TempDir):
    def spec(self, law: str):
        return self.write("law.toml", NH.replace(NH_LAW, f'strain_energy = "{law}"'))

    def refused(self, law: str, phrase: str):
        spec = self.spec(law)
        rc, out, err, secs = run_derive(["verify", str(spec)], limit=120)
        self.assertEqual(rc, 2, out + err)
        self.assertIn(f"{spec}: key 'strain_energy'", err)
        self.assertIn(phrase, err)
        self.assertNotIn("Traceback", err)
        self.assertLess(secs, LIMIT_S)
        return err

    def test_high_degree_polynomial(self):
        err = self.refused("eta/2*(I1-3)**64", "polynomial degree 64")
        self.assertIn("'eta/2*(I1-3)**64'", err)
        self.refused("eta/2*(I1-3) + eta*((I1-3)**8)**8", "polynomial degree 64")
        self.refused("eta/2*(I1-3) + eta*(I2-3)**7*(I1-3)**7", "polynomial degree 14")

    def test_oscillating_term(self):
        err = self.refused("eta/2*(I1-3) + eta*sin(I1-3)", "needs more than")
        self.assertIn("sin(I1 - 3)", err)

    def test_too_many_operations(self):
        law = "eta/2*(I1-3)" + "".join(f" + eta*exp(I1/{k})" for k in range(2, 150))
        spec = self.spec(law)
        with self.assertRaises(SpecError) as cm:
            load_spec(spec)
        self.assertIn("operations, more than the 400", str(cm.exception))

    def test_benign_polynomial_verifies(self):
        rc, out, err, secs = run_derive(["verify", str(self.spec("eta/2*(I1-3) + eta/10*(I1-3)**2"))],
                                        limit=200)
        self.assertEqual(rc, 0, out + err)
        self.assertIn("method  closed_form", out)

    def test_degree_at_the_limit_loads(self):
        spec = load_spec(self.spec("eta/2*(I1-3) + eta*(I1-3)**12"))
        self.assertEqual(spec.law, "strain_energy")


if __name__ == "__main__":
    unittest.main()
