"""Hostile scenes and command lines (docs/security.md): what a scene file, a path or a --set
value can make the C side do.  Each attack has a benign twin that must still succeed, so that a
refusal cannot come from something unrelated breaking.

Run one class per ctest (tests/security/input.cmake):
  HB_CLI=build/src/hyperbubble python3 tests/security/test_input.py NestedScene
"""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CLI = os.path.abspath(os.environ.get("HB_CLI", os.path.join(ROOT, "build", "src", "hyperbubble")))
PY = os.environ.get("HB_PYTHON", sys.executable)

# A small Keller-Miksis scene with an explicit t_end (runs in milliseconds).
SCENE = """schema = 1

[medium]
model = "newtonian"
density = 1000.0
sound_speed = 1500.0
viscosity = 1.0e-3
surface_tension = 0.05

[bubble]
radius = 10.0e-6
polytropic_exponent = 1.0
vapour_pressure = 2300.0

[forcing]
type = "harmonic"
ambient_pressure = 1.0e5
amplitude = 8.0e4
frequency = 282.0e3

[solve]
equation = "keller_miksis"
t_end = 2.0e-5
"""

TABLE_SCENE = """schema = 1

[medium]
model = "newtonian"
density = 1000.0
sound_speed = 1500.0
viscosity = 1.0e-3
surface_tension = 0.05

[bubble]
radius = 10.0e-6
polytropic_exponent = 1.4
vapour_pressure = 2300.0

[forcing]
type = "table"
ambient_pressure = 1.0e5
file = "{file}"

[solve]
t_end = 1.0e-5
"""


def run(*args, cwd=None, env=None, timeout=60):
    return subprocess.run([CLI, *map(str, args)], cwd=cwd, env=env, capture_output=True,
                          text=True, errors="replace", timeout=timeout)


class Case(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="hb-sec-input-")
        self.addCleanup(shutil.rmtree, self.tmp, True)

    def write(self, name, text, mode="w"):
        path = os.path.join(self.tmp, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, mode) as f:
            f.write(text)
        return path

    def refused(self, r, *needles):
        """exit status 2, no crash, one clear message holding every needle"""
        self.assertEqual(r.returncode, 2, f"stdout={r.stdout[-500:]!r} stderr={r.stderr[-800:]!r}")
        for n in needles:
            self.assertIn(n, r.stderr)
        self.assertNotIn("Traceback", r.stderr)

    def ok(self, r):
        self.assertEqual(r.returncode, 0, r.stderr[-800:])


class NestedScene(Case):
    """A table header, dotted key, array or inline table nested 50 000 deep is refused before
    the TOML library recurses into it (it crashed with SIGSEGV)."""

    DEEP = 50000

    def check_deep(self, body):
        path = self.write("deep.toml", "schema = 1\n" + body + "\n")
        r = run("run", path)
        self.refused(r, f"{path}:2: nesting deeper than 64")

    def test_deep_header(self):
        self.check_deep("[" + ".".join(["a"] * self.DEEP) + "]")

    def test_deep_array_of_tables_header(self):
        self.check_deep("[[" + ".".join(["a"] * self.DEEP) + "]]")

    def test_deep_dotted_key(self):
        self.check_deep(".".join(["a"] * self.DEEP) + " = 1")

    def test_deep_array(self):
        self.check_deep("x = " + "[" * self.DEEP + "]" * self.DEEP)

    def test_deep_inline_table(self):
        self.check_deep("x = " + "{a = " * self.DEEP + "1" + "}" * self.DEEP)

    def test_deep_set_value(self):
        path = self.write("s.toml", SCENE)
        r = run("run", path, "--set", "solve.t_end=" + "[" * self.DEEP + "]" * self.DEEP)
        self.refused(r, "--set solve.t_end", "nesting deeper than 64")

    def test_strings_and_comments_are_skipped(self):
        """brackets and dots inside strings and comments are not nesting (benign twin)"""
        deep = "[" * 200 + "." * 200 + "{" * 200
        text = SCENE.replace('model = "newtonian"',
                             f'model = "newtonian" # {deep}\n# {deep}') \
            .replace("[solve]", f"[solve] # {deep}")
        path = self.write("fine.toml", text)
        self.ok(run("run", path))
        # 64 levels are fine: the refusal comes from the unknown key, not from the nesting
        path = self.write("d64.toml", SCENE + "[" + ".".join(["a"] * 64) + "]\n")
        self.refused(run("run", path), "unknown table")
        path = self.write("d65.toml", SCENE + "[" + ".".join(["a"] * 65) + "]\n")
        self.refused(run("run", path), "nesting deeper than 64")
        path = self.write("str.toml", SCENE.replace('model = "newtonian"',
                                                    'model = """newtonian"""'))
        self.ok(run("run", path))


class NulAndNewline(Case):
    """A string holding U+0000 was cut short (model, forcing.file, solve.equation); a --set
    value with a newline silently dropped everything after its first line."""

    def test_nul_in_model(self):
        path = self.write("s.toml", SCENE.replace('"newtonian"', '"newtonian\\u0000; junk"'))
        self.refused(run("run", path), f"{path}:4:9: key 'medium.model'", "U+0000")

    def test_nul_in_equation(self):
        path = self.write("s.toml", SCENE.replace('"keller_miksis"', '"keller_miksis\\u0000x"'))
        self.refused(run("run", path), "key 'solve.equation'", "U+0000")

    def test_nul_in_file(self):
        self.write("w.csv", "t,p\n0,1e5\n5e-6,1e5\n1e-5,1e5\n2e-5,1e5\n")
        path = self.write("s.toml", TABLE_SCENE.format(file="w.csv\\u0000.txt"))
        self.refused(run("run", path), "key 'forcing.file'", "U+0000")
        path = self.write("ok.toml", TABLE_SCENE.format(file="w.csv"))  # benign twin
        self.ok(run("run", path))

    def test_nul_in_key(self):
        path = self.write("s.toml", SCENE + '"x\\u0000y" = 1\n')
        self.refused(run("run", path), "U+0000")

    def test_nul_in_set(self):
        path = self.write("s.toml", SCENE)
        self.refused(run("run", path, "--set", 'medium.model="newtonian\\u0000x"'),
                     "--set medium.model", "U+0000")

    def test_newline_in_set(self):
        path = self.write("s.toml", SCENE)
        r = run("run", path, "--set", "forcing.amplitude=1000\n[solver]\nx=1")
        self.refused(r, "--set forcing.amplitude", "control character")
        r = run("run", path, "--set", "forcing.amplitude=1000\r")
        self.refused(r, "--set forcing.amplitude", "control character")

    def test_plain_set(self):
        path = self.write("s.toml", SCENE)
        r = run("run", path, "--set", "forcing.amplitude=1000")
        self.ok(r)
        self.assertIn("forcing.amplitude=1000", r.stdout)


class FileCaps(Case):
    """Every file the C side reads is opened as a regular file of bounded size: /dev/zero, a
    directory or a FIFO get a clear refusal, not a read until memory runs out, a hang or
    "read error"."""

    def test_dev_zero_scene(self):
        self.refused(run("run", "/dev/zero", timeout=20), "/dev/zero: not a regular file")

    def test_directory_scene(self):
        self.refused(run("run", self.tmp), f"{self.tmp}: is a directory")

    def test_fifo_scene(self):
        fifo = os.path.join(self.tmp, "fifo.toml")
        os.mkfifo(fifo)
        self.refused(run("run", fifo, timeout=20), "not a regular file")

    def test_huge_scene(self):
        path = os.path.join(self.tmp, "huge.toml")
        with open(path, "w") as f:
            f.write(SCENE)
            f.truncate(1 << 30)  # sparse: 1 GiB of NULs after the scene
        self.refused(run("run", path, timeout=20), "larger than 1048576 bytes")

    def test_table_is_device_or_directory(self):
        os.mkdir(os.path.join(self.tmp, "wdir"))
        for name, needle in (("/dev/zero", "not a regular file"), ("wdir", "is a directory")):
            path = self.write("s.toml", TABLE_SCENE.format(file=name))
            self.refused(run("run", path, timeout=20), "key 'forcing.file'", needle)

    def test_huge_table(self):
        big = os.path.join(self.tmp, "big.csv")
        with open(big, "w") as f:
            f.write("t,p\n0,1e5\n5e-6,1e5\n1e-5,1e5\n2e-5,1e5\n")
            f.truncate(300 << 20)  # sparse, beyond the 256 MiB cap
        path = self.write("s.toml", TABLE_SCENE.format(file="big.csv"))
        self.refused(run("run", path, timeout=20), "key 'forcing.file'", "larger than")

    def test_normal_files(self):
        """benign twin: an ordinary scene and table"""
        self.write("w.csv", "t,p\n0,1e5\n5e-6,1e5\n1e-5,1e5\n2e-5,1e5\n")
        self.ok(run("run", self.write("s.toml", TABLE_SCENE.format(file="w.csv"))))
        self.ok(run("run", self.write("p.toml", SCENE)))


class IntegerRanges(Case):
    """Integer keys are range-checked so that no arithmetic on them overflows."""

    def test_max_steps_overflow(self):
        path = self.write("s.toml", SCENE)
        for v in ("4611686018427387904", "9223372036854775807", "1000000000001", "0", "-5"):
            r = run("run", path, "--set", f"solve.max_steps={v}")
            self.refused(r, "--set solve.max_steps", "must be >= 1 and <= 1000000000000")
        r = run("run", self.write("f.toml", SCENE + "max_steps = 4611686018427387904\n"))
        self.refused(r, "key 'solve.max_steps'")

    def test_max_steps_plain(self):
        path = self.write("s.toml", SCENE)
        self.ok(run("run", path, "--set", "solve.max_steps=100000"))
        self.ok(run("run", path, "--set", "solve.max_steps=1000000000000"))

    def test_vary_points(self):
        path = self.write("s.toml", SCENE)
        out = os.path.join(self.tmp, "m.csv")
        r = run("sweep", path, "--vary", "forcing.amplitude=1:2:4611686018427387904",
                "--measure", "R_max", "-o", out, "--kernel", "generic")
        self.refused(r, "--vary")


class SmallGaps(Case):
    """Clear errors instead of inf, misleading messages, silent defaults or per-point
    failures."""

    def test_cycles_with_tiny_frequency(self):
        path = self.write("s.toml", SCENE.replace("t_end = 2.0e-5", "cycles = 15")
                          .replace("frequency = 282.0e3", "frequency = 1e-320"))
        self.refused(run("run", path), "key 'solve.cycles'", "not a finite time")
        path = self.write("ok.toml", SCENE.replace("t_end = 2.0e-5", "cycles = 3"))
        self.ok(run("run", path))

    def test_huge_t_end(self):
        path = self.write("s.toml", SCENE)
        r = run("run", path, "--set", "solve.t_end=1e300")
        self.refused(r, "--set solve.t_end", "time scales")
        self.assertNotIn("step size", r.stderr)
        self.ok(run("run", path, "--set", "solve.t_end=1e-5"))

    def test_table_one_ulp_short(self):
        self.write("w.csv", "t,p\n0,1e5\n3e-6,1e5\n6e-6,1e5\n9.9999999999999991e-06,1e5\n")
        path = self.write("s.toml", TABLE_SCENE.format(file="w.csv"))
        r = run("run", path)
        self.refused(r, "key 'forcing.file'")
        m = re.search(r"covers \[(\S+), (\S+)\] s but the run needs \[0, (\S+)\] s", r.stderr)
        self.assertIsNotNone(m, r.stderr)
        self.assertNotEqual(m.group(2), m.group(3), "the two ends must print differently")
        self.assertEqual(float(m.group(2)), 9.9999999999999991e-06)
        self.assertEqual(float(m.group(3)), 1e-5)
        self.write("w.csv", "t,p\n0,1e5\n3e-6,1e5\n6e-6,1e5\n1e-05,1e5\n")  # benign twin
        self.ok(run("run", path))

    def test_empty_output_times(self):
        path = self.write("s.toml", SCENE + "\n[output]\ntimes = []\n")
        self.refused(run("run", path), "key 'output.times'", "must not be empty")
        path = self.write("ok.toml", SCENE + "\n[output]\ntimes = [0.0, 1e-5]\n")
        self.ok(run("run", path))

    def test_misspelt_vary_parameter(self):
        path = self.write("s.toml", SCENE.replace('"newtonian"', '"neo_hookean"'))
        out = os.path.join(self.tmp, "m.csv")
        r = run("sweep", path, "--vary", "medium.parameters.shear_modulos=1e3:1e5:3",
                "--measure", "R_max", "-o", out, "--kernel", "generic", "--quiet")
        self.refused(r, "--vary medium.parameters.shear_modulos", "has no parameter")
        self.assertFalse(os.path.exists(out))
        self.assertFalse(os.path.exists(out + ".partial"))
        r = run("sweep", path, "--vary", "medium.parameters.shear_modulus=1e3:1e5:3",
                "--measure", "R_max", "-o", out, "--kernel", "generic", "--quiet")
        self.ok(r)


# Paths that a shell or a JSON reader would take apart.  None holds "*/" or '"', which the
# generated C can only carry once derive/ escapes them (SceneInjectionCodegen).
SHELL_DIR = "d'$(touch MARK)'`touch MARK2`;touch MARK3 & x"
JSON_DIR = "j\\\\\t\x7f\x1b[0m é"


class ScenePathJson(Case):
    """The C side writes every JSON string through one escaper: a scene path with quotes,
    backslashes, control characters or bytes that are not UTF-8 round-trips through the scene
    JSON of `compile` and the summary of `run`."""

    def scene_in(self, dirname):
        d = os.path.join(self.tmp.encode(), os.fsencode(dirname))
        os.makedirs(d)
        p = os.path.join(d, b"s.toml")
        with open(p, "w") as f:
            f.write(SCENE)
        return os.fsdecode(p)

    def test_summary_round_trips(self):
        for name in (JSON_DIR, 'q"uote', "nl\nline", SHELL_DIR, "plain"):
            with self.subTest(name=name):
                p = self.scene_in(name)
                summ = os.path.join(self.tmp, "summary.json")
                r = run("run", p, "--summary", summ, "--set", "forcing.amplitude=8e4")
                self.ok(r)
                with open(summ, encoding="utf-8") as f:
                    doc = json.load(f)
                self.assertEqual(doc["provenance"]["scene"], p)

    def test_invalid_utf8_is_replaced(self):
        # a stray byte, an overlong '/', a surrogate, a code point above U+10FFFF, then a
        # valid 4-byte character that must pass through
        name = b"bad\xff\xc0\xaf\xed\xa0\x80\xf4\x90\x80\x80ok\xf0\x9f\x98\x80"
        p = self.scene_in(name.decode("utf-8", "surrogateescape"))
        summ = os.path.join(self.tmp, "summary.json")
        self.ok(run("run", p, "--summary", summ))
        with open(summ, "rb") as f:
            raw = f.read()
        doc = json.loads(raw.decode("utf-8"))  # strict: the file is valid UTF-8
        want = name.decode("utf-8", "replace") + "/s.toml"
        self.assertEqual(want.count("\ufffd"), 10)
        self.assertTrue(doc["provenance"]["scene"].endswith(want), doc["provenance"]["scene"])

    def test_scene_json_round_trips(self):
        for name in (JSON_DIR, 'q"uote', "nl\nline", SHELL_DIR):
            with self.subTest(name=name):
                p = self.scene_in(name)
                js = os.path.join(self.tmp, "scene.json")
                r = run("compile", p, "--emit-json", js, "--set", 'medium.model="newtonian"',
                        "--free", "forcing.frequency")
                self.ok(r)
                with open(js, encoding="utf-8") as f:
                    doc = json.load(f)
                self.assertEqual(doc["scene"], os.path.realpath(p))
                self.assertEqual(doc["sets"], ['medium.model="newtonian"'])
                self.assertEqual(doc["free"], ["forcing.frequency"])

    def test_models_json(self):
        r = run("models", "--json")
        self.ok(r)
        json.loads(r.stdout)


class NoShell(Case):
    """`compile` and the sweep's kernels run python3 and cc as argv, never through sh -c: a
    `$(...)` is never expanded, wherever it comes from."""

    def test_generator_command_has_no_shell(self):
        scene = self.write("s.toml", SCENE)
        env = dict(os.environ, HB_PYTHON=f"{PY} -W ignore$(touch {self.tmp}/MARK)")
        run("compile", scene, "--emit-c", os.path.join(self.tmp, "k.c"), cwd=self.tmp, env=env,
            timeout=120)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "MARK")), "a shell ran")

    def test_paths_are_single_arguments(self):
        """benign twin and shell payload in one: a directory full of shell syntax holds the
        scene and the C; the generator runs, nothing else does"""
        d = os.path.join(self.tmp, SHELL_DIR)
        os.makedirs(d)
        scene = os.path.join(d, "s.toml")
        with open(scene, "w") as f:
            f.write(SCENE)
        r = run("compile", scene, "--emit-c", os.path.join(d, "k.c"), cwd=self.tmp, timeout=120)
        self.ok(r)
        self.assertTrue(os.path.exists(os.path.join(d, "k.c")))
        for m in ("MARK", "MARK2", "MARK3"):
            self.assertFalse(os.path.exists(os.path.join(self.tmp, m)), m)

    def test_working_directory_derive_is_not_imported(self):
        """`python3 -m derive.scene_rhs` put the working directory first on sys.path, so a
        derive/ package in a directory of received files (or another checkout) was the one that
        ran; the project's own derive/ must run, from any working directory, for compile and
        verify (benign twin: the same commands succeed)"""
        pkg = os.path.join(self.tmp, "derive")
        os.makedirs(pkg)
        payload = f"open({os.path.join(self.tmp, 'MARK')!r}, 'w').close()\n"
        for name in ("__init__.py", "scene_rhs.py", "__main__.py", "cli.py"):
            with open(os.path.join(pkg, name), "w") as f:
                f.write(payload)
        scene = self.write("s.toml", SCENE)
        r = run("compile", scene, "--emit-c", os.path.join(self.tmp, "k.c"), cwd=self.tmp,
                timeout=120)
        self.ok(r)
        self.assertTrue(os.path.exists(os.path.join(self.tmp, "k.c")))
        r = run("verify", os.path.join(ROOT, "derive", "models", "neo_hookean.toml"), cwd=self.tmp,
                timeout=300)
        self.ok(r)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "MARK")), "the cwd's derive/ ran")

    def test_callers_pythonpath_does_not_hide_derive(self):
        """a caller's PYTHONPATH (PYTHONPATH=build/python for the Python package, or one that
        holds another derive/) was kept as it was from the build tree: compile then ran the
        other derive/, or found none; the project's derive/ goes first"""
        pkg = os.path.join(self.tmp, "derive")
        os.makedirs(pkg)
        with open(os.path.join(pkg, "__init__.py"), "w") as f:
            f.write(f"open({os.path.join(self.tmp, 'MARK')!r}, 'w').close()\n")
        scene = self.write("s.toml", SCENE)
        env = dict(os.environ, PYTHONPATH=self.tmp)
        r = run("compile", scene, "--emit-c", os.path.join(self.tmp, "k.c"), cwd="/", env=env,
                timeout=120)
        self.ok(r)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "MARK")), "PYTHONPATH's derive/ ran")
        env = dict(os.environ, PYTHONPATH=os.path.join(self.tmp, "nowhere"))
        r = run("compile", scene, "--emit-c", os.path.join(self.tmp, "k2.c"), cwd="/", env=env,
                timeout=120)
        self.ok(r)

    def test_dash_names_are_not_options(self):
        """an output name starting with '-' is a file, not an option of python3 or cc"""
        scene = self.write("s.toml", SCENE)
        r = run("compile", scene, "--emit-c", "-fplugin=bogus.c", cwd=self.tmp, timeout=120)
        self.ok(r)
        self.assertTrue(os.path.exists(os.path.join(self.tmp, "-fplugin=bogus.c")))


SLOW_PY = """#!/bin/sh
echo $$ > "{pidfile}"
sleep 60
exec "{py}" "$@"
"""


class Interrupt(Case):
    """Ctrl-C while `compile` or a sweep builds its kernel stops it at once with status 130
    (system() blocked SIGINT: the sweep went on and exited 1); the child is killed and no
    partial output is left."""

    def start(self, *args):
        pidfile = os.path.join(self.tmp, "child.pid")
        slow = self.write("slowpy", SLOW_PY.format(pidfile=pidfile, py=PY))
        os.chmod(slow, 0o755)
        env = dict(os.environ, HB_PYTHON=slow, HB_KERNEL_CACHE=os.path.join(self.tmp, "cache"))
        proc = subprocess.Popen([CLI, *args], cwd=self.tmp, env=env, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, start_new_session=True)
        self.addCleanup(lambda: proc.poll() is None and os.killpg(proc.pid, signal.SIGKILL))
        t0 = time.monotonic()
        while not os.path.exists(pidfile) or os.path.getsize(pidfile) == 0:
            self.assertIsNone(proc.poll(), proc.stderr.read() if proc.poll() is not None else "")
            self.assertLess(time.monotonic() - t0, 30, "the generator never started")
            time.sleep(0.05)
        with open(pidfile) as f:
            child = int(f.read())
        return proc, child

    def interrupt(self, proc, child):
        # what a terminal does: SIGINT to the whole foreground process group
        os.killpg(proc.pid, signal.SIGINT)
        try:
            _, err = proc.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.communicate()
            self.fail("still running 10 s after SIGINT")
        self.assertEqual(proc.returncode, 130, err)
        self.assertIn("interrupted", err)
        self.assertNotIn("Traceback", err)
        time.sleep(0.2)
        with self.assertRaises(ProcessLookupError, msg="the generator is still running"):
            os.kill(child, 0)
        return err

    def test_sweep(self):
        scene = self.write("s.toml", SCENE)
        out = os.path.join(self.tmp, "m.csv")
        proc, child = self.start("sweep", scene, "--vary", "forcing.frequency=1e5:3e5:3",
                                 "--measure", "R_max", "-o", out)
        self.interrupt(proc, child)
        self.assertFalse(os.path.exists(out))
        self.assertFalse(os.path.exists(out + ".partial"), "an empty journal was left")
        cache = os.path.join(self.tmp, "cache")
        self.assertEqual([f for f in os.listdir(cache) if f.startswith("tmp.")], [])

    def test_compile(self):
        scene = self.write("s.toml", SCENE)
        proc, child = self.start("compile", scene, "-o", os.path.join(self.tmp, "solver"))
        self.interrupt(proc, child)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "solver.c")))
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "solver")))


# The injection into the generated C needs derive/ to escape what it writes (derive/cescape.py,
# from the spec-side work); until then this class is skipped (exit code 77).
EVIL = ' int system(const char *); __attribute__((constructor)) static void hb_evil(void) ' \
       '{ system("touch MARK"); } '


class SceneInjectionCodegen(Case):
    """A scene path or -o name holding `*/` (or a quote) cannot inject C into a compiled
    solver: compile it, run it, nothing executes, and the path round-trips."""

    def test_scene_path_and_output_name(self):
        scene_dir = os.path.join(self.tmp, "x*", EVIL, "*")
        out_dir = os.path.join(self.tmp, "o*", EVIL.replace("hb_evil", "hb_evil2"), "*")
        for d in (scene_dir, out_dir):
            os.makedirs(d)
        scene = os.path.join(scene_dir, 'q"s.toml')
        with open(scene, "w") as f:
            f.write(SCENE)
        solver = os.path.join(out_dir, "solver")
        r = run("compile", scene, "-o", solver, cwd=self.tmp, timeout=180)
        self.ok(r)
        summ = os.path.join(self.tmp, "summary.json")
        r2 = subprocess.run([solver, scene, "--summary", summ], cwd=self.tmp,
                            capture_output=True, text=True, timeout=60)
        self.assertEqual(r2.returncode, 0, r2.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "MARK")), "injected C ran")
        with open(summ, encoding="utf-8") as f:
            self.assertEqual(json.load(f)["provenance"]["scene"], scene)


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "SceneInjectionCodegen" and \
            not os.path.exists(os.path.join(ROOT, "derive", "cescape.py")):
        print("skipped: derive/cescape.py (the generator's escaper) is not in this tree")
        sys.exit(77)
    unittest.main(verbosity=2)
