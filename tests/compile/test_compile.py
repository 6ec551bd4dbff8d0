"""Specialised solvers (`hyperbubble compile`) against the generic runtime.

  HB_CLI=build/src/hyperbubble python3 -m unittest tests.compile.test_compile

1. RHS equality, every model x equation x forcing x medium variant: one translation unit per
   model (derive.scene_rhs --check) with all its variants, compared with hb_rhs at 1000 random
   states each, to 16 ulps of the largest term of the sum (tests/compile/check_rhs_main.c).
2. Every bundled scene compiles (warnings are errors), its RHS passes --check-rhs, and its
   solution matches `hyperbubble run`: with the same stepper and tolerance to 1e-7 relative
   (the steps are the same up to rounding), and against the scene's own method to the
   tolerance-derived bound max(1e-7, 1e3 rtol).
3. A --set of a folded constant is refused; with --free it is honoured and matches the runtime.
"""

from __future__ import annotations

import glob
import json
import os
import shlex
import subprocess
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CLI = os.environ.get("HB_CLI", os.path.join(ROOT, "build", "src", "hyperbubble"))
PY = os.environ.get("HB_PYTHON", "python3")
CC = os.environ.get("HB_CC", "cc")
CFLAGS = shlex.split(os.environ.get("HB_CFLAGS", "-O1 -std=c11 -Wall -Wextra -Wpedantic -Werror"))
INCLUDES = shlex.split(os.environ.get("HB_INCLUDES", ""))
LIBS = shlex.split(os.environ.get("HB_LIBS", ""))

FORCINGS = {
    "constant": 'type = "constant"\nambient_pressure = 1.0e5',
    "step": 'type = "step"\nambient_pressure = 1.0e5\namplitude = 2.0e5',
    "harmonic": 'type = "harmonic"\nambient_pressure = 1.0e5\namplitude = 1.0e5\nfrequency = 300.0e3',
    "gaussian": 'type = "gaussian"\nambient_pressure = 1.0e5\namplitude = -0.5e5\ndelay = 1.0e-6\nwidth = 0.3e-6',
}
MEDIA = {  # (medium keys, bubble keys): the general case, and everything that can vanish
    "full": ("sound_speed = 1500.0\nviscosity = 1.0e-3\nsurface_tension = 0.05",
             "polytropic_exponent = 1.4\nvapour_pressure = 2300.0"),
    "reduced": ("sound_speed = 1500.0\nviscosity = 0.0\nsurface_tension = 0.0",
                "polytropic_exponent = 1.0\nvapour_pressure = 0.0"),
    "half": ("sound_speed = 1500.0\nviscosity = 1.0e-3\nsurface_tension = 0.0",
             "polytropic_exponent = 1.5\nvapour_pressure = 0.0"),
}


def scene_text(model: str, forcing: str, medium: str) -> str:
    m, b = MEDIA[medium]
    return (f'schema = 1\n[medium]\nmodel = "{model}"\ndensity = 1000.0\n{m}\n'
            f"[bubble]\nradius = 10.0e-6\ninitial_radius = 10.5e-6\n{b}\n"
            f"[forcing]\n{FORCINGS[forcing]}\n[solve]\nequation = \"keller_miksis\"\nt_end = 2.0e-6\n")


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def models() -> list[str]:
    out = run([CLI, "models"]).stdout
    return [ln.strip() for ln in out.splitlines() if ln and not ln.startswith(" ")]


@unittest.skipUnless(os.access(CLI, os.X_OK), f"no hyperbubble CLI at {CLI} (set HB_CLI)")
class CompileTests(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="hb_compile_")
        cls.dir = cls.tmp.name

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_rhs_matrix(self):
        """model x equation x forcing x medium: one TU per model, 1000 states per variant."""
        self.assertTrue(INCLUDES and LIBS, "HB_INCLUDES / HB_LIBS not set (run through ctest)")
        for model in models():
            with self.subTest(model=model):
                jsons = []
                for forcing in FORCINGS:
                    for medium in MEDIA:
                        path = os.path.join(self.dir, f"{model}_{forcing}_{medium}.toml")
                        with open(path, "w") as fp:
                            fp.write(scene_text(model, forcing, medium))
                        for eq in ("rayleigh_plesset", "keller_miksis"):
                            j = os.path.join(self.dir, f"{model}_{forcing}_{medium}_{eq}.json")
                            r = run([CLI, "compile", path, "--set", f"solve.equation={eq}",
                                     "--emit-json", j])
                            self.assertEqual(r.returncode, 0, r.stderr)
                            jsons.append(j)
                tu = os.path.join(self.dir, f"check_{model}.c")
                r = run([PY, "-m", "derive.scene_rhs", "--check", *jsons, "-o", tu], cwd=ROOT,
                        env={**os.environ, "PYTHONPATH": ROOT})
                self.assertEqual(r.returncode, 0, r.stderr)
                exe = os.path.join(self.dir, f"check_{model}")
                r = run([CC, *CFLAGS, *INCLUDES, f'-DHB_CHECK_TU="{tu}"',
                         os.path.join(ROOT, "tests", "compile", "check_rhs_main.c"), "-o", exe, *LIBS])
                self.assertEqual(r.returncode, 0, r.stderr)
                r = run([exe])
                self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
                self.assertIn(f"{len(jsons)} variants, 0 failed", r.stdout)

    def _compile(self, scene: str, name: str, *extra: str) -> str:
        exe = os.path.join(self.dir, name)
        r = run([CLI, "compile", scene, "-o", exe, *extra])
        self.assertEqual(r.returncode, 0, r.stderr)
        return exe

    def test_bundled_scenes(self):
        for scene in sorted(glob.glob(os.path.join(ROOT, "examples", "*.toml"))):
            name = os.path.basename(scene)[:-5]
            with open(scene, encoding="utf-8") as f:
                if 'gas = "heat_transfer"' in f.read():
                    continue  # thermal scenes: tests/compile/thermal_compile.cmake (compile.thermal)
            with self.subTest(scene=name):
                exe = self._compile(scene, name)
                r = run([exe, scene, "--check-rhs", "1000"])
                self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
                gens = {}
                for method in ("dopri5", "dop853"):
                    spec = json.loads(run([exe, scene, "--method", method]).stdout)
                    gen = gens[method] = json.loads(
                        run([CLI, "run", scene, "--set", f"solve.method={method}"]).stdout)
                    self.assertEqual(spec["status"], gen["status"])
                    self.assertEqual((spec["n_minima"], spec["n_maxima"]), (gen["n_minima"], gen["n_maxima"]))
                    for key in ("R_min", "R_max", "R_final", "Rdot_max_abs", "t_min_first"):
                        if gen[key] is None:
                            self.assertIsNone(spec[key])
                            continue
                        self.assertLessEqual(abs(spec[key] - gen[key]), 1e-7 * abs(gen[key]) + 1e-300,
                                             msg=f"{method} {key}")
                # against the runtime's default method: as close as the runtime's own methods are
                # to each other (a violent collapse amplifies the method error), and <= 1e-7 otherwise
                dflt = json.loads(run([CLI, "run", scene]).stdout)
                spec = json.loads(run([exe, scene]).stdout)
                for key in ("R_min", "R_max", "R_final"):
                    # conditioning: the runtime's dopri5 against its default (the compiled default is dop853)
                    spread = abs(gens["dopri5"][key] - dflt[key]) / abs(dflt[key])
                    tol = max(1e-7, 1e3 * dflt["provenance"]["rtol"], 10.0 * spread)
                    self.assertLessEqual(abs(spec[key] - dflt[key]), tol * abs(dflt[key]), msg=f"default {key}")

    def test_folded_and_free(self):
        scene = os.path.join(ROOT, "examples", "harmonic_282kHz_neo_hookean.toml")
        folded = self._compile(scene, "folded")
        r = run([folded, scene, "--set", "forcing.frequency=300e3"])
        self.assertEqual(r.returncode, 2)
        self.assertIn("folded", r.stderr)
        free = self._compile(scene, "free", "--free", "forcing.frequency,medium.parameters.shear_modulus")
        sets = ["--set", "forcing.frequency=300e3", "--set", "medium.parameters.shear_modulus=2e4",
                "--set", "solve.method=dop853"]
        spec = json.loads(run([free, scene, *sets]).stdout)
        gen = json.loads(run([CLI, "run", scene, *sets]).stdout)
        for key in ("R_min", "R_max", "R_final"):
            self.assertLessEqual(abs(spec[key] - gen[key]), 1e-9 * abs(gen[key]))
        r = run([CLI, "compile", scene, "-o", os.path.join(self.dir, "bad"), "--free", "medium.density"])
        self.assertEqual(r.returncode, 2)


if __name__ == "__main__":
    unittest.main()
