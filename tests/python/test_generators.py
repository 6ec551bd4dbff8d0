"""The generators are deterministic: no wall clock decides what they emit.

Closed form versus quadrature is decided by the spec (top-level `closed_form`) and by the form
of the integrand, never by how long sympy takes; the generated C is printed from sympy codegen
ASTs, with no text edited after printing.
"""

from __future__ import annotations

import ast
import inspect
import math
import re
import tempfile
import time
import unittest
from pathlib import Path

from derive import emit, scene_rhs
from derive.elastic import derive_elastic
from derive.mechanics import derive_mechanics
from derive.spec import SpecError, load_spec

from ._support import ROOT


def write_spec(tmp: str, extra: str, law: str = 'strain_energy = "mu/2 * (I1 - 3)"') -> Path:
    p = Path(tmp) / "m.toml"
    p.write_text(f'name = "m"\ndescription = "d"\nreference = "r"\nlinear_shear_modulus = "mu"\n'
                 f'{law}\n{extra}\n[[parameters]]\nname = "mu"\nunit = "Pa"\ndefault = 1.0\n'
                 f'range = [0.0, 10.0]\ndescription = "x"\n', encoding="utf-8")
    return p


class NoWallClock(unittest.TestCase):
    def test_no_signal_or_timer_in_derive(self):
        # a timer makes the emitted method depend on machine load
        for f in sorted((ROOT / "derive").glob("*.py")):
            tree = ast.parse(f.read_text(encoding="utf-8"))
            names = {n.name for node in ast.walk(tree) if isinstance(node, (ast.Import, ast.ImportFrom))
                     for n in node.names} | {node.module for node in ast.walk(tree)
                                             if isinstance(node, ast.ImportFrom) and node.module}
            self.assertFalse(names & {"signal", "threading", "time"}, f"{f.name} imports {names & {'signal', 'threading', 'time'}}")

    def test_shipped_quadrature_models_say_so(self):
        for name in ("fung", "gent", "ogden"):
            s = load_spec(ROOT / "derive" / "models" / f"{name}.toml")
            self.assertIs(s.closed_form, False, name)

    def test_closed_form_false_gives_quadrature_at_once(self):
        with tempfile.TemporaryDirectory() as d:
            s = load_spec(write_spec(d, "closed_form = false"))
            t0 = time.process_time()
            term = derive_elastic(s, derive_mechanics(s))
            self.assertEqual(term.method, "quadrature")
            self.assertIn("closed_form = false", term.note)
            self.assertLess(time.process_time() - t0, 30)

    def test_default_takes_laurent_closed_form(self):
        # benign twin: neo-Hookean-like law, no flag: closed form
        with tempfile.TemporaryDirectory() as d:
            s = load_spec(write_spec(d, ""))
            self.assertIsNone(s.closed_form)
            self.assertEqual(derive_elastic(s, derive_mechanics(s)).method, "closed_form")

    def test_default_does_not_ask_sympy_integrate(self):
        # a non-Laurent integrand without the flag goes to the quadrature without sympy's
        # unbounded integrate: the decision is a property of the expression
        with tempfile.TemporaryDirectory() as d:
            s = load_spec(write_spec(d, "", 'strain_energy = "mu/2 * (exp(I1 - 3) - 1)"'))
            term = derive_elastic(s, derive_mechanics(s))
            self.assertEqual(term.method, "quadrature")
            self.assertIn("closed_form = true", term.note)

    def test_closed_form_must_be_boolean(self):
        with tempfile.TemporaryDirectory() as d:
            with self.assertRaises(SpecError) as cm:
                load_spec(write_spec(d, 'closed_form = "no"'))
            self.assertIn("key 'closed_form'", str(cm.exception))
            self.assertIn("expected true or false", str(cm.exception))


class FreshUnderAnotherSympy(unittest.TestCase):
    """tests/check_fresh.py's equivalence path (another sympy than MANIFEST's): it compiles both
    trees' headers and must pass on equal code and fail on a changed coefficient."""

    def run_check(self, perturb: bool):
        import shutil
        import subprocess
        import sys
        with tempfile.TemporaryDirectory() as d:
            root, new = Path(d) / "root", Path(d) / "new"
            (root / "derive" / "models").mkdir(parents=True)
            for sub in ("src",):
                (root / sub).symlink_to(ROOT / sub)
            for f in (ROOT / "derive").glob("*.py"):
                (root / "derive" / f.name).symlink_to(f)
            (root / "derive" / "models" / "neo_hookean.toml").symlink_to(ROOT / "derive" / "models" / "neo_hookean.toml")
            shutil.copytree(ROOT / "generated", root / "generated")
            m = root / "generated" / "MANIFEST"
            m.write_text(re.sub(r"(?m)^sympy .*$", "sympy 0.0-not-this-one", m.read_text()))
            shutil.copytree(ROOT / "generated", new)
            (new / "hb_rk_tableaux.h").unlink()
            (new / "hb_km_sens.h").unlink()  # none of the three is an output of derive generate
            (new / "hb_thermal_jac_pt.h").unlink()
            (new / "models.md").write_text("as the build writes it\n")  # docs/models.md's twin
            if perturb:
                h = new / "hb_model_neo_hookean.h"
                text = h.read_text()
                i = text.index("hb_neo_hookean_E(double L")
                j = text.index("5.0*", i)
                h.write_text(text[:j] + "5.00000000001*" + text[j + 4:])
            return subprocess.run([sys.executable, str(ROOT / "tests" / "check_fresh.py"), str(new), str(root)],
                                  capture_output=True, text=True, timeout=120)

    def test_equal_code_passes(self):
        r = self.run_check(False)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("checking numerical equivalence", r.stdout)
        self.assertIn("neo_hookean: 226 stretches", r.stdout)

    def test_changed_coefficient_fails(self):
        r = self.run_check(True)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("neo_hookean", r.stdout)
        self.assertIn("DIFFERENT", r.stdout)


class NoTextSurgery(unittest.TestCase):
    def test_emitters_do_not_edit_c_text(self):
        # str.replace / re.sub on emitted C is forbidden; all shaping happens in derive/cprinter.py
        for mod in (emit, scene_rhs):
            src = inspect.getsource(mod)
            self.assertNotRegex(src, r"\.replace\(\s*f?[\"']", mod.__name__)
            self.assertNotIn("re.sub(", src, mod.__name__)
            self.assertNotIn("re.search(", src, mod.__name__)
            self.assertNotIn("re.findall(", src, mod.__name__)

    def test_no_c_in_python_strings(self):
        self.assertFalse(hasattr(scene_rhs, "SINCOS_C"))
        self.assertTrue((ROOT / "src" / "specialise" / "hb_compile_sincos.h").is_file())


class ThermalWall(unittest.TestCase):
    """derive.scene_rhs's wall equation of a thermal scene (docs/thermal.md, "Compiled solvers"):
    every forcing x equation x (all groups, the vanishing ones 0, free) emits, and the tree is
    checked against km_wall_lhs_rhs (a changed equation is refused); the terms of a group that
    is 0 are not in the C."""

    @staticmethod
    def scene(forcing, ic, zero, free=()):
        groups = {g: 0.5 for g in scene_rhs.GROUPS}
        groups.update(inv_c=ic, L_min=0.0, L_max=None, tscale=1e-6, inv_p0=1e-5, pstep_h=1.5)
        if zero:
            groups.update(mu_h=0.0, S_h=0.0)
        return {"scene": "t.toml", "model": "neo_hookean", "thermal": True,
                "equation": "keller_miksis" if ic else "rayleigh_plesset", "forcing": forcing,
                "method": "cvode", "elastic_zero": zero, "params": [2.5e3], "param_names": ["shear_modulus"],
                "free": list(free), "sets": [],
                "groups": {k: math.inf if v is None else v for k, v in groups.items()}}

    def wall(self, text):
        return text[text.index("double hbs_wall("):text.index("#include \"hb_compile_driver.h\"")]

    def test_every_variant(self):
        for forcing in ("constant", "step", "harmonic", "gaussian", "table"):
            for ic in (0.0, 1e-2):
                for zero in (False, True):
                    with self.subTest(forcing=forcing, ic=ic, zero=zero):
                        w = self.wall(scene_rhs.emit_thermal_solver(self.scene(forcing, ic, zero), "t.json"))
                        self.assertEqual("hb_forcing_eval" in w, forcing not in ("constant", "step"))
                        self.assertEqual("inv_c" in w, ic != 0.0)
                        self.assertEqual("(void)dpB;" in w, ic == 0.0)
                        for term in ("S_h", "mu_h", "E_", "el_"):
                            self.assertEqual(term in w, not zero, term)
        w = self.wall(scene_rhs.emit_thermal_solver(
            self.scene("harmonic", 1e-2, False, ["medium.viscosity", "thermal.bubble_points"]), "t.json"))
        self.assertIn("f_mu_h = F->g[HB_CS_MU_H]", w)
        self.assertNotIn("hbs_c_mu_h", w)

    def test_a_changed_equation_is_refused(self):
        real = scene_rhs.km_wall_lhs_rhs

        def other(x, v, ic, mu, S, pB, dpB, E, dE, pinf, dpinf):
            lhs, rhs = real(x, v, ic, mu, S, pB, dpB, E, dE, pinf, dpinf)
            return lhs, rhs + S * v / x  # a term the runtime does not have
        scene_rhs.km_wall_lhs_rhs = other
        try:
            with self.assertRaisesRegex(scene_rhs.SceneError, "differs from km_wall_lhs_rhs"):
                scene_rhs.emit_thermal_solver(self.scene("constant", 0.0, False), "t.json")
        finally:
            scene_rhs.km_wall_lhs_rhs = real


if __name__ == "__main__":
    unittest.main()
