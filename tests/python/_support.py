"""Shared helpers for the derive/ unit tests: paths, spec writing, cached derivations.

Derivations are cached per process (each test module runs in its own process under ctest), so
a module that needs every model pays for each derivation once.
"""

from __future__ import annotations

import functools
import os
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
MODELS_DIR = ROOT / "derive" / "models"
MODEL_NAMES = sorted(p.stem for p in MODELS_DIR.glob("*.toml"))

# Models whose E has no closed form (their specs say closed_form = false): the tests ask for the
# quadrature path directly (the emitted method; test_elastic checks it is the path the generator
# takes for them via the committed headers).
QUADRATURE_MODELS = ("fung", "gent", "ogden")

# Set HB_TEST_SLOW=0 to skip the slowest tests (CI runs them; the default is to run them).
SLOW = os.environ.get("HB_TEST_SLOW", "1") != "0"


def spec_path(name: str) -> Path:
    return MODELS_DIR / f"{name}.toml"


def spec_text(name: str) -> str:
    return spec_path(name).read_text(encoding="utf-8")


@functools.lru_cache(maxsize=None)
def build(name: str):
    """(spec, mech, term) of a shipped model."""
    from derive.elastic import derive_elastic
    from derive.mechanics import derive_mechanics
    from derive.spec import load_spec
    spec = load_spec(spec_path(name))
    mech = derive_mechanics(spec)
    term = derive_elastic(spec, mech, allow_closed_form=name not in QUADRATURE_MODELS)
    return spec, mech, term


@functools.lru_cache(maxsize=None)
def report(name: str):
    from derive.verify import verify
    spec, mech, term = build(name)
    return verify(spec, mech, term)


def defaults_subs(spec):
    """Parameter symbols -> default values as exact rationals (what verify() uses)."""
    import sympy as sp
    return {p.symbol: sp.nsimplify(p.default, rational=True) for p in spec.parameters}


def eta_of(spec) -> float:
    return float(spec.shear_modulus.subs(defaults_subs(spec)))


class TempDirCase(unittest.TestCase):
    """A TestCase with a private temporary directory, self.tmp."""

    def setUp(self):
        self._td = tempfile.TemporaryDirectory(prefix="hb_test_")
        self.tmp = Path(self._td.name)

    def tearDown(self):
        self._td.cleanup()

    def write(self, name: str, text: str | bytes) -> Path:
        p = self.tmp / name
        if isinstance(text, bytes):
            p.write_bytes(text)
        else:
            p.write_text(text, encoding="utf-8")
        return p


def fast_reference(term, subs, dps=30):
    """derive.elastic.Reference, with g of a singular integrand evaluated directly at dps + 60
    digits (Reference._at) rather than by the two nested quadratures Reference uses within 1e-4
    of L = 1: the 0/0 of g is first order, so 60 extra digits absorb it even at L = 1 ± 1e-60,
    and tables of E (a quadrature of g) are then ~20x faster.  g' keeps derive's own route
    (its 0/0 is second order)."""
    from derive.elastic import Reference

    class _Fast(Reference):
        def g(self, x):
            return self._at(self._g, x)

    return _Fast(term, subs, dps=dps)
