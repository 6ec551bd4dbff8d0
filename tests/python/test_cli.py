"""python3 -m derive: the verify report, exit codes, and clear errors ("Verifying a
derivation"; "Bad input")."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import unittest

from ._support import ROOT, TempDirCase, spec_text

NH = "derive/models/neo_hookean.toml"
CHECK = re.compile(r"^  (PASS|FAIL)  (.+): (.*)$")
NUMBER = r"[-+]?\d+(?:\.\d*)?(?:e[-+]?\d+)?"


def derive(*args, timeout=180):
    env = dict(os.environ, PYTHONPATH=str(ROOT), HB_DERIVE_JOBS="1", PYTHONDONTWRITEBYTECODE="1")
    return subprocess.run([sys.executable, "-m", "derive", *map(str, args)], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=timeout)


def checks(stdout):
    return [m.groups() for m in map(CHECK.match, stdout.splitlines()) if m]


class Verify(TempDirCase):
    @classmethod
    def setUpClass(cls):
        cls.nh = derive("verify", NH)

    def test_passes_with_one_line_per_check(self):
        r = self.nh
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = checks(r.stdout)
        self.assertGreaterEqual(len(lines), 10)
        self.assertTrue(all(s == "PASS" for s, _, _ in lines), r.stdout)
        m = re.search(r"OK: (\d+)/(\d+) checks passed", r.stdout)
        self.assertIsNotNone(m, r.stdout)
        self.assertEqual(int(m.group(1)), len(lines))
        self.assertEqual(int(m.group(2)), len(lines))
        self.assertIn("model neo_hookean", r.stdout)

    def test_report_numbers(self):
        by = {name: value for _, name, value in checks(self.nh.stdout)}

        def value(prefix):
            hits = [v for k, v in by.items() if k.startswith(prefix)]
            self.assertEqual(len(hits), 1, (prefix, sorted(by)))
            return hits[0]

        self.assertEqual(float(value("E(1) = 0 (double)")), 0.0)
        ratio = float(re.match(NUMBER, value("small strain: E(1+1e-6)/(4*eta*1e-6)")).group())
        self.assertAlmostEqual(ratio, 1.0, delta=1e-5)   # E ≈ 4ηε; (2.18) gives 1 − 1.75e-6
        gap = re.match(rf"({NUMBER}) at L=({NUMBER})", value("closed form vs mpmath quadrature"))
        self.assertIsNotNone(gap)
        self.assertLess(float(gap.group(1)), 1e-25)
        for prefix in ("double E vs mpmath", "double dE/dL vs mpmath"):
            err = re.match(rf"({NUMBER}) at L=({NUMBER})", value(prefix))
            self.assertIsNotNone(err, prefix)
            self.assertLessEqual(float(err.group(1)), 1e-13)
            self.assertTrue(1e-3 <= float(err.group(2)) <= 1e3)
        self.assertIn("oracle (Gaudron et al. (2015) eq. (2.18))", " ".join(by))

    def test_broken_spec(self):
        p = self.write("broken.toml", spec_text("neo_hookean").replace(
            'strain_energy = "shear_modulus/2 * (I1 - 3)"', 'strain_energy = "eta*(I1-3"'))
        r = derive("verify", p)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn(str(p), r.stderr)
        self.assertIn("key 'strain_energy'", r.stderr)
        self.assertIn("could not parse expression", r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        self.assertEqual(r.stdout, "")

    def test_failing_check_exits_1(self):
        # W = η I1/2: the neo-Hookean stress and E (so the oracle holds), but W(3, 3) = 3η/2
        p = self.write("w0.toml", spec_text("neo_hookean").replace(
            'strain_energy = "shear_modulus/2 * (I1 - 3)"', 'strain_energy = "eta/2*I1"'))
        r = derive("verify", p)
        self.assertEqual(r.returncode, 1, r.stderr)
        failed = [(n, v) for s, n, v in checks(r.stdout) if s == "FAIL"]
        self.assertEqual(len(failed), 1, failed)
        self.assertTrue(failed[0][0].startswith("zero energy at reference"), failed)
        self.assertEqual(failed[0][1], "3*eta/2")
        self.assertIn("FAILED", r.stdout)

    def test_set_parameter(self):
        r = derive("verify", NH, "--set", "shear_modulus=2.5e3")
        self.assertEqual(r.returncode, 0, r.stderr)
        r = derive("verify", NH, "--set", "bogus=1")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--set bogus: unknown parameter; expected one of ['shear_modulus']", r.stderr)
        r = derive("verify", NH, "--set", "shear_modulus=abc")
        self.assertEqual(r.returncode, 2)
        self.assertIn("expected NAME=NUMBER", r.stderr)

    def test_missing_file(self):
        r = derive("verify", self.tmp / "absent.toml")
        self.assertEqual(r.returncode, 2)
        self.assertIn("absent.toml: cannot read spec file", r.stderr)
        self.assertNotIn("Traceback", r.stderr)


class Generate(TempDirCase):
    def generate(self, *specs, extra=()):
        out = self.tmp / "out"
        r = derive("generate", "--out", out, "--table", "hb_test_models", "--registry",
                   out / "registry.c", *extra, *specs)
        return r, out

    def test_name_clash_with_reserved(self):
        r, out = self.generate(NH, extra=("--reserve", "neo_hookean"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn(f"{NH}: key 'name': model name 'neo_hookean' is already used by a shipped model",
                      r.stderr)
        self.assertIn("no model emitted", r.stderr)
        self.assertFalse(out.exists() and any(out.iterdir()))

    def test_name_clash_between_specs(self):
        twin = self.tmp / "twin" / "neo_hookean_copy.toml"
        twin.parent.mkdir()
        twin.write_text(spec_text("neo_hookean"))
        r, out = self.generate(NH, twin)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("model name 'neo_hookean' is already used by", r.stderr)
        self.assertFalse(out.exists() and any(out.iterdir()))

    def test_bad_spec_emits_nothing(self):
        bad = self.write("bad.toml", spec_text("neo_hookean").replace('unit = "Pa"\n', ""))
        r, out = self.generate(NH, bad)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn(f"{bad}: key 'parameters[0].unit'", r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        self.assertFalse(out.exists() and any(out.iterdir()))

    def test_missing_spec_path(self):
        r, _ = self.generate(self.tmp / "nowhere")
        self.assertEqual(r.returncode, 2)
        self.assertIn("no such spec file or directory", r.stderr)

    def test_list(self):
        r = derive("list", "derive/models")
        self.assertEqual(r.returncode, 0, r.stderr)
        names = r.stdout.split()
        self.assertEqual(names, sorted(names))
        for n in ("neo_hookean", "mooney_rivlin", "linear_elastic", "yang_church", "gent", "fung",
                  "ogden", "yeoh", "arruda_boyce", "quadratic_kv", "newtonian"):
            self.assertIn(n, names)


if __name__ == "__main__":
    unittest.main()
