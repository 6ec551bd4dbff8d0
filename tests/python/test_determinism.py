"""derive/emit.py: deterministic output, a stable banner, warning-free C.

SymForce-style: regenerating gives byte-identical text; banners name the generator, the spec and
its sha256 and say DO NOT EDIT, with no timestamp; generated C compiles under
-std=c11 -Wall -Wextra -Wpedantic -Werror.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import unittest

import sympy

from derive.elastic import derive_elastic
from derive.emit import Built, emit_header, emit_registry, reference_csv
from derive.mechanics import derive_mechanics
from derive.spec import load_spec
from derive.verify import Report, verify

from ._support import ROOT, TempDirCase

TIMESTAMP = re.compile(r"\b(19|20)\d\d-\d\d-\d\d\b|\b\d\d:\d\d:\d\d\b|\b(Mon|Tue|Wed|Thu|Fri|Sat|Sun) ")


@functools.lru_cache(maxsize=None)
def fresh_build(name: str, closed: bool = True, copy: int = 0, check: bool = True) -> Built:
    """A Built from scratch (copy k is independent of copy j): spec -> mechanics -> elastic ->
    verify.  check=False skips verify() (tens of seconds for quadrature models) and emits with
    a placeholder accuracy: enough to test the shape and compilability of the C."""
    rel = f"derive/models/{name}.toml"
    spec = load_spec(ROOT / rel)
    mech = derive_mechanics(spec)
    term = derive_elastic(spec, mech, allow_closed_form=closed)
    rep = verify(spec, mech, term) if check else Report(spec.name, max_err_E=1e-16, max_err_dE=1e-16,
                                                        n_points=240)
    return Built(spec, mech, term, rep, rel)


# Run in a child process: derive from scratch and print the emitted texts as JSON.
_CHILD = """
import json, sys
from derive.emit import emit_header, emit_registry
from tests.python.test_determinism import fresh_build
out = {}
for name, closed in (("neo_hookean", True), ("mooney_rivlin", True), ("ogden", False)):
    b = fresh_build(name, closed=closed, check=False)
    out[name + ".h"] = emit_header(b)
    out[name + ".registry.c"] = emit_registry([b], "t", "x")
json.dump(out, sys.stdout)
"""


def derive_in_child(hash_seed: str) -> dict:
    """The emitted texts of a derivation in a fresh interpreter (no sympy cache, no lru_cache
    shared with this process), with its own string-hash seed so set/dict order may differ."""
    env = dict(os.environ, PYTHONPATH=str(ROOT), PYTHONHASHSEED=hash_seed, PYTHONDONTWRITEBYTECODE="1")
    r = subprocess.run([sys.executable, "-c", _CHILD], cwd=ROOT, env=env, capture_output=True,
                       text=True, timeout=600)
    if r.returncode != 0:
        raise AssertionError(f"derivation in a child process failed:\n{r.stderr}")
    return json.loads(r.stdout)


class Determinism(TempDirCase):
    @classmethod
    def setUpClass(cls):
        cls.nh = [fresh_build("neo_hookean")]      # one in-process derivation each: the repeat
        cls.mr = [fresh_build("mooney_rivlin")]    # derivations run in child processes below
        cls.ogden = fresh_build("ogden", closed=False, check=False)  # quadrature, singular g

    def test_byte_identical(self):
        # Two independent derivations, each in its own process, emit the same bytes (verify() is
        # skipped there: its numbers only fill the banner; test_cli_generate_twice covers them).
        a, b = derive_in_child("1"), derive_in_child("2")
        self.assertEqual(sorted(a), sorted(b))
        self.assertIn("ogden.h", a)
        for k in a:
            with self.subTest(k):
                self.assertEqual(a[k], b[k])
        # and the same as this process's derivation
        self.assertEqual(a["neo_hookean.h"], emit_header(fresh_build("neo_hookean", check=False)))
        self.assertEqual(a["ogden.h"], emit_header(self.ogden))

    def test_matches_committed(self):
        manifest = (ROOT / "generated" / "MANIFEST").read_text()
        if f"sympy {sympy.__version__}\n" not in manifest:
            self.skipTest(f"generated/ was made with another sympy than {sympy.__version__}")
        for b in (self.nh[0], self.mr[0]):
            with self.subTest(b.spec.name):
                committed = (ROOT / "generated" / f"hb_model_{b.spec.name}.h").read_text()
                self.assertEqual(emit_header(b), committed)

    def test_banner(self):
        for b in (self.nh[0], self.mr[0], self.ogden):
            text = emit_header(b)
            banner = text[:text.index("*/")]
            with self.subTest(b.spec.name):
                self.assertTrue(text.startswith("/*\n * GENERATED FILE - DO NOT EDIT."))
                self.assertIn(f"Spec:      derive/models/{b.spec.name}.toml", banner)
                digest = hashlib.sha256((ROOT / "derive" / "models" / f"{b.spec.name}.toml")
                                        .read_bytes()).hexdigest()
                self.assertIn(f"Spec hash: sha256 {digest}", banner)
                self.assertIn(f"sympy {sympy.__version__}", banner)
                self.assertIn("Verified:  max |E - E_mp|", banner)
                self.assertIsNone(TIMESTAMP.search(text), TIMESTAMP.search(text))
                self.assertNotIn(str(ROOT), text)        # no absolute paths of this machine
                self.assertTrue(text.isascii())
        for text in (reference_csv(self.nh[0]), emit_registry(self.nh, "t", "Registry.")):
            self.assertIn("DO NOT EDIT", text.splitlines()[0] + text.splitlines()[1])
            self.assertIsNone(TIMESTAMP.search(text))

    def test_cli_generate_twice(self):
        # Two runs of the generator into different folders write identical bytes.
        env = dict(os.environ, PYTHONPATH=str(ROOT), HB_DERIVE_JOBS="1")
        outs = []
        for k in (1, 2):
            d = self.tmp / f"out{k}"
            r = subprocess.run([sys.executable, "-m", "derive", "generate", "--out", str(d),
                                "--table", "hb_test_models", "--registry", str(d / "registry.c"),
                                "--reference", str(d / "ref"), "--manifest", str(d / "MANIFEST"),
                                "--root", str(ROOT), "derive/models/neo_hookean.toml",
                                "derive/models/yang_church.toml"],
                               cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr)
            outs.append({p.relative_to(d).as_posix(): p.read_bytes()
                         for p in sorted(d.rglob("*")) if p.is_file()})
        self.assertEqual(sorted(outs[0]), sorted(outs[1]))
        self.assertIn("hb_model_neo_hookean.h", outs[0])
        self.assertIn("ref/yang_church.csv", outs[0])
        for k in outs[0]:
            self.assertEqual(outs[0][k], outs[1][k], k)


CC = shutil.which("cc") or shutil.which("gcc") or shutil.which("clang")
FLAGS = ["-std=c11", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-fsyntax-only"]


@unittest.skipIf(CC is None, "no C compiler")
class Compiles(TempDirCase):
    def compile(self, path):
        r = subprocess.run([CC, *FLAGS, "-I", str(ROOT / "src" / "lib"), "-I", str(self.tmp), str(path)],
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_generated_headers_and_registry(self):
        builts = [fresh_build("neo_hookean"), fresh_build("ogden", closed=False, check=False),
                  fresh_build("gent", closed=False, check=False)]          # gent: domain margin
        for b in builts:
            self.write(f"hb_model_{b.spec.name}.h", emit_header(b))
            tu = self.write(f"tu_{b.spec.name}.c", f'#include "hb_model_{b.spec.name}.h"\n')
            with self.subTest(b.spec.name):
                self.compile(tu)
        self.compile(self.write("registry.c", emit_registry(builts, "hb_test_models", "Test.")))


if __name__ == "__main__":
    unittest.main()
