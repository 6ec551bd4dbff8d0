"""A spec expression must never run code: the attack of a method chain ending in sympy's
sympify() of a string, through attribute access on a symbol (`I1.subs(I1, <string>)`), with a
string assembled from an integer literal and parameters named after attribute names.  It must be
refused with exit status 2 and a message naming the key, and its payload must not run.  The
benign twin (the shipped neo-Hookean spec) verifies.
"""

from __future__ import annotations

import unittest

from ._spec_support import TempDir, param, run_derive, shipped

NH_LAW = 'strain_energy = "shear_modulus/2 * (I1 - 3)"'


def attack_spec(marker) -> str:
    payload = f"__import__('os').system('touch {marker}')".encode()
    n = int.from_bytes(payload, "big")
    # (N).p is the Python int, .to_bytes(K) its big-endian bytes, .decode() the payload string;
    # Symbol.subs() sympifies a string new value, i.e. evaluates it.
    law = f"shear_modulus/2*(I1-3) + 0*I1.subs(I1, ({n}).p.to_bytes({len(payload)}).decode())"
    text = shipped("neo_hookean").split("[oracle]")[0].replace(NH_LAW, f'strain_energy = "{law}"')
    for name in ("p", "to_bytes", "decode", "subs"):
        text += param(name)
    return text


class ExpressionRunsNoCode(TempDir):
    def test_attribute_chain_to_sympify_is_refused(self):
        marker = self.tmp / "PWNED"
        spec = self.write("attack.toml", attack_spec(marker))
        rc, out, err, _ = run_derive(["verify", str(spec)])
        self.assertFalse(marker.exists(), "the spec expression ran a shell command")
        self.assertEqual(rc, 2, out + err)
        self.assertIn(f"{spec}: key '", err)     # the parameter 'p' is refused first now
        self.assertNotIn("Traceback", err)

    def test_parser_refuses_the_chain_even_with_those_names_declared(self):
        import sympy as sp

        from derive.spec import SpecError, parse_expression
        names = {n: sp.Symbol(n) for n in ("I1", "p", "to_bytes", "decode", "subs", "eta")}
        marker = self.tmp / "PWNED"
        payload = f"__import__('os').system('touch {marker}')".encode()
        n = int.from_bytes(payload, "big")
        for text in (f"I1.subs(I1, ({n}).p.to_bytes({len(payload)}).decode())",
                     "eta.subs(eta, decode)", "I1.p", "exp.subs", "(1).p", "I1 . subs"):
            with self.subTest(text):
                with self.assertRaises(SpecError) as cm:
                    parse_expression(self.tmp / "x.toml", "strain_energy", text, names)
                self.assertIn("key 'strain_energy'", str(cm.exception))
                self.assertIn("attribute access", str(cm.exception))
        self.assertFalse(marker.exists())

    def test_same_chain_in_every_expression_key(self):
        marker = self.tmp / "PWNED"
        payload = f"__import__('os').system('touch {marker}')".encode()
        n = int.from_bytes(payload, "big")
        chain = f"I1.subs(I1, ({n}).p.to_bytes({len(payload)}).decode())"
        base = shipped("neo_hookean").split("[oracle]")[0]
        for name in ("to_bytes", "decode", "subs"):
            base += param(name)
        chain = chain.replace(").p.", ").numerator.")   # 'p' is no longer a parameter name
        cases = {
            "linear_shear_modulus": base.replace('linear_shear_modulus = "shear_modulus"',
                                                 f'linear_shear_modulus = "eta + 0*{chain.replace("I1", "eta")}"'),
            "oracle.E": base + f'\n[oracle]\nE = "{chain.replace("I1", "L")}"\nsource = "x"\n',
            "domain.constraint": base + f'\n[domain]\nconstraint = "{chain} < 1"\n',
        }
        for key, text in cases.items():
            with self.subTest(key):
                spec = self.write(f"{key}.toml", text)
                rc, out, err, _ = run_derive(["verify", str(spec)])
                self.assertFalse(marker.exists(), f"{key}: the spec expression ran a shell command")
                self.assertEqual(rc, 2, out + err)
                self.assertIn(f"key '{key}'", err)

    def test_benign_twin_verifies(self):
        spec = self.write("neo.toml", shipped("neo_hookean"))
        rc, out, err, _ = run_derive(["verify", str(spec)])
        self.assertEqual(rc, 0, out + err)
        self.assertIn("OK:", out)


if __name__ == "__main__":
    unittest.main()
