"""derive/spec.py: every kind of bad spec ends in a SpecError naming the file, the key and what
was expected ("Spec files", "Bad input").  Specs that load but are physically
wrong (not stress-free, W ≠ 0 at the reference) are caught by verify(); those tests assert which
check fails and its measured value.
"""

from __future__ import annotations

import unittest

from derive.elastic import derive_elastic
from derive.mechanics import derive_mechanics
from derive.spec import SpecError, load_spec
from derive.verify import verify

from ._support import MODEL_NAMES, TempDirCase, spec_text

NH = spec_text("neo_hookean")
NH_LAW = 'strain_energy = "shear_modulus/2 * (I1 - 3)"'
NH_ORACLE = ('[oracle]\nE = "eta/2 * (5 - 4/L - 1/L**4)"\n'
             'source = "Gaudron et al. (2015) eq. (2.18)"\n')
FUNG = spec_text("fung")
FUNG_LAW = 'strain_energy = "mu/(2*alpha) * (exp(alpha*(I1 - 3)) - 1)"'
DUP_PARAM = ('\n[[parameters]]\nname = "shear_modulus"\nsymbol = "eta2"\nunit = "Pa"\n'
             'default = 1.0\nrange = [0.0, 2.0]\n')


def sub(text: str, old: str, new: str) -> str:
    assert old in text, old  # the fixture must really change the spec
    return text.replace(old, new, 1)


# (label, spec text or bytes, key named in the message, phrase saying what was expected)
BAD = [
    ("unknown top-level key", sub(NH, 'name = "neo_hookean"', 'name = "neo_hookean"\ncolour = "red"'),
     "colour", "unknown key; expected one of"),
    ("unknown parameter key", sub(NH, 'unit = "Pa"', 'unit = "Pa"\ncolour = "red"'),
     "parameters[0].colour", "unknown key; expected one of"),
    ("unknown oracle key", sub(NH, "[oracle]\n", "[oracle]\nsauce = 1\n"),
     "oracle.sauce", "unknown key; expected one of ['E', 'source']"),
    ("unknown domain key", sub(spec_text("gent"), "[domain]\n", "[domain]\nlimit = 1\n"),
     "domain.limit", "unknown key"),
    ("syntax error in W", sub(FUNG, FUNG_LAW, 'strain_energy = "mu*(I1-3"'),
     "strain_energy", "could not parse expression 'mu*(I1-3'"),
    ("syntax error: dangling operator", sub(NH, NH_LAW, 'strain_energy = "eta*(I1-3)*"'),
     "strain_energy", "could not parse expression"),
    ("syntax error in oracle", sub(NH, 'E = "eta/2 * (5 - 4/L - 1/L**4)"', 'E = "eta/2 * (5 - 4/L"'),
     "oracle.E", "could not parse expression"),
    ("unknown symbol in W", sub(FUNG, FUNG_LAW, 'strain_energy = "mu*(I3-3)"'),
     "strain_energy", "unknown symbol 'I3'"),
    ("stretch variable in a strain-energy law", sub(NH, NH_LAW, 'strain_energy = "eta*(l1 - 1)"'),
     "strain_energy", "unknown symbol 'l1'"),
    ("unknown function", sub(NH, NH_LAW, 'strain_energy = "eta*gamma(I1-2)"'),
     "strain_energy", "unknown symbol 'gamma'"),
    ("python escape attempt", sub(NH, NH_LAW, 'strain_energy = "__import__(\'os\')"'),
     "strain_energy", "expression has characters other than"),
    ("unknown symbol in linear_shear_modulus", sub(NH, 'linear_shear_modulus = "shear_modulus"',
                                                   'linear_shear_modulus = "G"'),
     "linear_shear_modulus", "unknown symbol 'G'"),
    ("parameter without a unit", sub(NH, 'unit = "Pa"\n', ""),
     "parameters[0].unit", "has no unit; expected an SI unit string"),
    ("empty unit", sub(NH, 'unit = "Pa"', 'unit = "  "'),
     "parameters[0].unit", "expected a non-empty string"),
    ("default below range", sub(NH, "default = 1.0e5", "default = -1.0"),
     "parameters[0].default", "default -1.0 outside range [0.0, 10000000000.0]"),
    ("default above range", sub(NH, "default = 1.0e5", "default = 1.0e11"),
     "parameters[0].default", "outside range"),
    ("range with one number", sub(NH, "range = [0.0, 1.0e10]", "range = [0.0]"),
     "parameters[0].range", "expected [min, max], two numbers"),
    ("missing default", sub(NH, "default = 1.0e5\n", ""),
     "parameters[0].default", "missing; expected a number"),
    ("infinite default", sub(NH, "default = 1.0e5", "default = inf"),
     "parameters[0].default", "expected a finite number"),
    ("NaN in range", sub(NH, "range = [0.0, 1.0e10]", "range = [0.0, nan]"),
     "parameters[0].range", "expected a finite number"),
    ("two laws", sub(NH, NH_LAW, 'stress_difference = "2*eta*(lam - 1)"\n' + NH_LAW),
     "strain_energy/stretch_energy/stress_difference",
     "expected exactly one constitutive law, found 2 (strain_energy, stress_difference)"),
    ("no law", sub(NH, NH_LAW + "\n", ""),
     "strain_energy/stretch_energy/stress_difference",
     "expected exactly one constitutive law, found 0 (none)"),
    ("law is a number", sub(NH, NH_LAW, "strain_energy = 3"),
     "strain_energy", "expected a string holding an expression, got int"),
    ("law is an empty string", sub(NH, NH_LAW, 'strain_energy = ""'),
     "strain_energy", "expected an expression, got an empty string"),
    ("default is a string", sub(NH, "default = 1.0e5", 'default = "big"'),
     "parameters[0].default", "expected a number, got str 'big'"),
    ("default is a boolean", sub(NH, "default = 1.0e5", "default = true"),
     "parameters[0].default", "expected a number, got bool"),
    ("name is a number", sub(NH, 'name = "neo_hookean"', "name = 7"),
     "name", "expected a string, got int"),
    ("name not an identifier", sub(NH, 'name = "neo_hookean"', 'name = "Neo Hookean"'),
     "name", "expected a lower-case identifier"),
    ("parameters is a table", sub(NH, "[[parameters]]", "[parameters]"),
     "parameters", "expected an array of tables"),
    ("missing description", sub(NH, NH.splitlines()[1] + "\n", ""),
     "description", "missing; expected a string"),
    ("missing linear_shear_modulus", sub(NH, 'linear_shear_modulus = "shear_modulus"\n', ""),
     "linear_shear_modulus", "missing; expected an expression of the parameters"),
    ("reserved parameter name", sub(NH, 'name = "shear_modulus"', 'name = "lam"'),
     "parameters[0].name", "expected a lower-case identifier not in"),
    ("duplicate parameter names", NH + DUP_PARAM,
     "parameters[1].name", "duplicate parameter name or symbol 'shear_modulus'"),
    ("empty file", "", "name", "missing; expected a string"),
    ("division by zero in W", sub(NH, NH_LAW, 'strain_energy = "eta*(I1-3)/0"'),
     "strain_energy", "expression is not finite"),
    ("log(0) in W", sub(NH, NH_LAW, 'strain_energy = "eta*(I1-3)*log(0)"'),
     "strain_energy", "expression is not finite"),
    ("number beyond double range", sub(NH, NH_LAW, 'strain_energy = "eta*(I1-3)*9**9**9"'),
     "strain_energy", "outside double range"),
    ("polynomial degree above the limit", sub(NH, NH_LAW, 'strain_energy = "eta*(I1-3)**1000000"'),
     "strain_energy", "expected a polynomial degree of at most"),
    ("domain constraint without comparison",
     sub(spec_text("gent"), 'constraint = "I1 - 3 < Jm"', 'constraint = "I1 - 3"'),
     "domain.constraint", "expected 'A < B' or 'A > B'"),
]


class BadSpecs(TempDirCase):
    def assert_spec_error(self, path, key, phrase):
        with self.assertRaises(SpecError) as cm:
            load_spec(path)
        msg = str(cm.exception)
        self.assertTrue(msg.startswith(f"{path}: "), msg)
        if key is not None:
            self.assertIn(f"key '{key}'", msg)
        self.assertIn(phrase, msg)
        self.assertNotIn("Traceback", msg)
        return msg

    def test_table(self):
        for i, (label, text, key, phrase) in enumerate(BAD):
            with self.subTest(label):
                self.assert_spec_error(self.write(f"bad{i}.toml", text), key, phrase)

    def test_non_utf8(self):
        p = self.write("latin1.toml", NH.replace("Neo-Hookean", "Néo-Hookean").encode("latin-1"))
        self.assert_spec_error(p, None, "not a UTF-8 text file; expected a TOML spec")

    def test_random_bytes(self):
        p = self.write("binary.toml", bytes(range(256)) * 4)
        self.assert_spec_error(p, None, "not a UTF-8 text file")

    def test_toml_syntax_error(self):
        p = self.write("unterminated.toml", sub(NH, 'name = "neo_hookean"', 'name = "neo_hookean'))
        msg = self.assert_spec_error(p, None, "TOML syntax error")
        self.assertIn("line 1", msg)

    def test_duplicate_toml_key(self):
        p = self.write("dupkey.toml", sub(NH, 'name = "neo_hookean"', 'name = "a"\nname = "b"'))
        self.assert_spec_error(p, None, "TOML syntax error")

    def test_missing_file(self):
        p = self.tmp / "absent.toml"
        self.assert_spec_error(p, None, "cannot read spec file")

    def test_long_expression(self):
        long = "+".join(["eta*(I1-3)"] * 500)
        p = self.write("long.toml", sub(NH, NH_LAW, f'strain_energy = "{long}"'))
        self.assert_spec_error(p, "strain_energy", "expression longer than 4000 characters")

    def test_shipped_specs_load(self):
        for name in MODEL_NAMES:
            with self.subTest(name):
                s = load_spec(f"derive/models/{name}.toml")
                self.assertEqual(s.name, name)  # model names identical in file name and spec
                self.assertEqual(len(s.sha256), 64)


class _ByPrefix:
    """checks[prefix] -> the one check whose name starts with prefix (names carry details)."""

    def __init__(self, checks):
        self.checks = checks

    def __getitem__(self, prefix):
        hits = [c for c in self.checks if c.name.startswith(prefix)]
        if len(hits) != 1:
            raise KeyError(f"{prefix!r}: {[c.name for c in self.checks]}")
        return hits[0]


class NotStressFree(TempDirCase):
    """Specs that parse but describe a medium that is not at rest at L = 1: verify() fails them."""

    def run_verify(self, text, closed=True):
        spec = load_spec(self.write("s.toml", text))
        mech = derive_mechanics(spec)
        rep = verify(spec, mech, derive_elastic(spec, mech, allow_closed_form=closed))
        return rep, _ByPrefix(rep.checks)

    def test_stress_difference_not_zero_at_reference(self):
        # D(λ) = 2ηλ: D(1) = 2η ≠ 0.
        text = sub(sub(NH, NH_LAW, 'stress_difference = "2*eta*lam"'), NH_ORACLE, "")
        rep, checks = self.run_verify(text, closed=False)
        c = checks["stress-free reference"]
        self.assertFalse(c.passed)
        self.assertEqual(c.value, "2*eta")
        self.assertFalse(rep.passed)

    def test_energy_not_zero_at_reference(self):
        # W = η I1/2: the stress is neo-Hookean (stress-free at λ = 1) but W(3, 3) = 3η/2.
        text = sub(sub(NH, NH_LAW, 'strain_energy = "eta/2*I1"'), NH_ORACLE, "")
        rep, checks = self.run_verify(text)
        self.assertTrue(checks["stress-free reference"].passed)
        c = checks["zero energy at reference"]
        self.assertFalse(c.passed)
        self.assertEqual(c.value, "3*eta/2")
        self.assertEqual([x.name for x in rep.checks if not x.passed], [c.name])

    def test_wrong_linear_shear_modulus(self):
        # η declared as 2·eta: the small-strain checks fail with coefficient ratio 1/2.
        text = sub(NH, 'linear_shear_modulus = "shear_modulus"', 'linear_shear_modulus = "2*eta"')
        rep, checks = self.run_verify(text)
        self.assertFalse(checks["small strain: dE/dL(1) = 4*eta"].passed)
        c = checks["small strain: E(1+1e-6)"]
        self.assertFalse(c.passed)
        self.assertAlmostEqual(float(c.value), 0.5, places=5)

    def test_wrong_oracle(self):
        text = sub(NH, 'E = "eta/2 * (5 - 4/L - 1/L**4)"', 'E = "eta/2 * (5 - 4/L - 1/L**3)"')
        rep, checks = self.run_verify(text)
        failed = [c for c in rep.checks if not c.passed]
        self.assertEqual(len(failed), 1)
        self.assertTrue(failed[0].name.startswith("oracle ("))


if __name__ == "__main__":
    unittest.main()
