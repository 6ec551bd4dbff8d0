"""Limits of a spec file, each refused with exit status 2 and a message naming the file (and the
key), never a bare RecursionError, a traceback or unbounded reading; each with a benign twin:

  - nesting: 50 000 nested arrays, inline tables, table headers or dotted keys (100 KB), and
    deeply nested expressions;
  - size: /dev/zero, a 2 MiB file, a directory (a 100 KB spec of comments still loads);
  - parameter names and symbols that become C identifiers: C and Python keywords, <math.h>
    names, names of the generated code, of the expression language, non-ASCII;
  - `verify --set NAME=VALUE` outside the parameter's range, nan, inf;
  - W(3, 3) != 0: the report says the constant can be subtracted.
"""

from __future__ import annotations

import unittest

from derive.spec import SpecError, load_spec

from ._spec_support import TempDir, run_derive, shipped

NH = shipped("neo_hookean")
NH_LAW = 'strain_energy = "shear_modulus/2 * (I1 - 3)"'
DEEP = 50_000


class Nesting(TempDir):
    def refused(self, text: str, phrase: str, key: str | None = None, cli: bool = False):
        spec = self.write("deep.toml", text)
        with self.assertRaises(SpecError) as cm:
            load_spec(spec)
        msg = str(cm.exception)
        self.assertTrue(msg.startswith(f"{spec}"), msg)
        if key:
            self.assertIn(f"key '{key}'", msg)
        self.assertIn(phrase, msg)
        if not cli:
            return
        rc, out, err, _ = run_derive(["verify", str(spec)])
        self.assertEqual(rc, 2, out + err[-2000:])
        self.assertNotIn("Traceback", err)
        self.assertNotIn("RecursionError", err)
        self.assertIn(str(spec), err)

    def test_deep_arrays(self):
        self.refused(NH + "\nx = " + "[" * DEEP + "]" * DEEP + "\n", "nested deeper than 64", cli=True)

    def test_deep_inline_tables(self):
        self.refused(NH + "\nx = " + "{a = " * DEEP + "1" + "}" * DEEP + "\n", "nested deeper than 64")

    def test_deep_table_header_and_dotted_key(self):
        self.refused(NH + "\n[" + ".".join(["a"] * DEEP) + "]\nb = 1\n", "nested deeper than 64")
        self.refused(NH + "\n" + ".".join(["a"] * DEEP) + " = 1\n", "nested deeper than 64")

    def test_brackets_inside_strings_and_comments_do_not_count(self):
        text = NH.replace('description = "', 'description = "' + "[" * 200 + "{" * 200) + \
            "# " + "[" * 1000 + "\n"
        self.assertEqual(load_spec(self.write("ok.toml", text)).name, "neo_hookean")

    def test_deep_expressions(self):
        for law in ["-" * 3000 + "eta*(I1-3)", "exp(" * 100 + "I1-3" + ")" * 100,
                    "(" * 1900 + "I1-3" + ")" * 1900, "eta*" + "(I1-3)**" * 300 + "1",
                    "eta*(I1-3)" + "*(1+(I1-3)" * 100 + ")" * 100]:
            with self.subTest(law[:20]):
                text = NH.replace(NH_LAW, f'strain_energy = "{law}"')
                spec = self.write("e.toml", text)
                with self.assertRaises(SpecError) as cm:
                    load_spec(spec)
                self.assertIn(f"{spec}: key 'strain_energy'", str(cm.exception))

    def test_benign_nesting(self):
        law = "eta/2*(I1-3)" + "".join(f" + 0*(I1-{k})" for k in range(200))  # long, flat chain
        text = NH.replace(NH_LAW, f'strain_energy = "{law}"') + "\n"
        spec = load_spec(self.write("flat.toml", text))
        self.assertEqual(str(spec.law_expr), "eta*(I1 - 3)/2")
        nested = "(" * 60 + "eta/2*(I1-3)" + ")" * 60
        spec = load_spec(self.write("paren.toml", NH.replace(NH_LAW, f'strain_energy = "{nested}"')))
        self.assertEqual(str(spec.law_expr), "eta*(I1 - 3)/2")


class Size(TempDir):
    def test_dev_zero(self):
        rc, out, err, secs = run_derive(["verify", "/dev/zero"], limit=60)
        self.assertEqual(rc, 2, err)
        self.assertIn("/dev/zero", err)
        self.assertIn("1 MiB", err)
        self.assertLess(secs, 30)

    def test_large_file(self):
        spec = self.write("big.toml", NH + "#" + "x" * (2 << 20) + "\n")
        rc, out, err, _ = run_derive(["verify", str(spec)])
        self.assertEqual(rc, 2, err)
        self.assertIn(f"{spec}: ", err)
        self.assertIn("larger than the limit", err)

    def test_directory(self):
        rc, out, err, _ = run_derive(["verify", str(self.tmp)])
        self.assertEqual(rc, 2, err)
        self.assertIn(f"{self.tmp}: is a directory", err)

    def test_benign_large_comment(self):
        spec = self.write("comments.toml", NH + ("# a comment line of the spec\n" * 3500))
        self.assertEqual(load_spec(spec).name, "neo_hookean")


class Names(TempDir):
    BAD_SYMBOLS = ["int", "_Bool", "while", "lambda", "None", "exp", "y0", "j1", "gamma", "erf",
                   "fabsf", "isfinite", "INFINITY", "errno", "p", "L", "x", "v", "tau", "F",
                   "r_", "t0", "x12", "hb_model", "HB_X", "abs", "min", "math", "I1", "pi", "E",
                   "Abs", "_x", "a__b", "linux", "M_PI", "\u03b7", "e\u0301ta"]

    def test_symbols_refused(self):
        for sym in self.BAD_SYMBOLS:
            with self.subTest(sym):
                text = NH.replace('symbol = "eta"', f'symbol = "{sym}"').replace("eta", sym) \
                    .replace(f'symbol = "{sym}"', f'symbol = "{sym}"', 1)
                spec = self.write("n.toml", text)
                with self.assertRaises(SpecError) as cm:
                    load_spec(spec)
                msg = str(cm.exception)
                self.assertIn(f"{spec}: key 'parameters[0].symbol'", msg)

    def test_names_refused(self):
        for name in ["int", "double", "exp", "y1", "log", "sqrt", "p", "x", "abs", "t3", "gamma",
                     "lam", "hb_x", "errno", "def", "case", "match"]:
            with self.subTest(name):
                text = NH.replace('name = "shear_modulus"', f'name = "{name}"') \
                    .replace('symbol = "eta"\n', "").replace("eta", name) \
                    .replace('linear_shear_modulus = "shear_modulus"', f'linear_shear_modulus = "{name}"') \
                    .replace("shear_modulus/2", f"{name}/2")
                spec = self.write("n.toml", text)
                with self.assertRaises(SpecError) as cm:
                    load_spec(spec)
                self.assertIn(f"{spec}: key 'parameters[0].name'", str(cm.exception))

    def test_words_the_printers_would_rename(self):
        from sympy.printing.c import C99CodePrinter
        from sympy.printing.pycode import PythonCodePrinter

        from derive.expr import identifier_problem
        for w in sorted(C99CodePrinter().reserved_words | PythonCodePrinter().reserved_words):
            self.assertIsNotNone(identifier_problem(w), w)

    def test_benign_names(self):
        for sym in ("mu", "eta", "G", "alpha", "Jm", "c1", "lm", "mu_1", "k2"):
            with self.subTest(sym):
                text = NH.replace('symbol = "eta"', f'symbol = "{sym}"').replace("eta/2", f"{sym}/2")
                self.assertEqual(str(load_spec(self.write("n.toml", text)).parameters[0].symbol), sym)


class VerifyValues(TempDir):
    def test_set_outside_range_nan_inf(self):
        spec = self.write("nh.toml", NH)
        for v in ("-1", "nan", "1e999"):
            with self.subTest(v):
                rc, out, err, secs = run_derive(["verify", str(spec), "--set", f"shear_modulus={v}"])
                self.assertEqual(rc, 2, out + err)
                self.assertIn(f"{spec}: --set shear_modulus=", err)
                self.assertIn("range [0.0, 10000000000.0]", err)
                self.assertNotIn("Traceback", err)

    def test_set_benign(self):
        spec = self.write("nh.toml", NH)
        rc, out, err, _ = run_derive(["verify", str(spec), "--set", "shear_modulus=2e5"])
        self.assertEqual(rc, 0, out + err)

    def test_constant_in_W_says_it_can_be_subtracted(self):
        # Carroll's published form carries an additive constant: W(3, 3) != 0.
        text = NH.replace(NH_LAW, 'strain_energy = "eta/2*(I1 - 3) + 7*eta"').split("[oracle]")[0]
        spec = self.write("carroll.toml", text)
        rc, out, err, _ = run_derive(["verify", str(spec)])
        self.assertEqual(rc, 1, out + err)
        self.assertIn("FAIL  zero energy at reference", out)
        self.assertIn("W(I1=3, I2=3) = 7*eta", out)
        self.assertIn("a constant does not change the stress, so subtract it: use W - (7*eta)", out)


if __name__ == "__main__":
    unittest.main()
