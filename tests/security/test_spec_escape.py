"""User strings in emitted C: every string field of a spec (description, reference, unit,
parameter description, the spec's own path) and of a resolved scene (scene path, equation,
forcing, --set lines) carries injection payloads: comment terminators, a trigraph, a newline
followed by #include, backslashes, quotes, control characters and non-ASCII.  The emitted model
header and registry must compile under the project's warning flags, the payload must not run,
and each string must come back unchanged: from the compiled program (literals) and from the
comments (derive.cescape.comment_text_decode).  The benign twin is the same spec with plain
strings, whose output must be exactly what the old emitter wrote.
"""

from __future__ import annotations

import ast
import json
import os
import re
import subprocess
import unittest
from pathlib import Path

from derive.cescape import c_comment_text, c_string_literal, comment_text_decode, json_string

from ._spec_support import ROOT, TempDir, run_derive, shipped

CC = os.environ.get("HB_CC", "cc")
CFLAGS = ["-std=c11", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-O0"]
LIT = r'"(?:[^"\\]|\\.)*"'   # one C string literal


def payloads(marker: Path) -> list[str]:
    evil = f'int evil = system("touch {marker}");'
    return [
        f"*/ {evil} /*",
        f"x */\n#include </dev/null>\n{evil}\n/* y",
        "??/\nint trigraph_splice;",
        "a??=b??(c??)d??'e??!f??<g??>h??-i ???? ?",
        "back\\slash\\",
        'quote " and \' and \\" end',
        "ctl \x01\x02\x1b\x7f tab\tcr\r",
        "non-ASCII: η λ µ ∫ — \U0001F600 é0 \xe9f",
        "hex-looking \\x41 \\101 \\u0041 after",
        "/* nested */ // line",
        "**/*/",
    ]


def spec_with(strings: dict[str, str]) -> str:
    def q(s: str) -> str:   # a TOML basic string: control characters escaped, the rest raw
        return '"' + "".join(f"\\u{ord(c):04x}" if ord(c) < 32 or ord(c) == 127 or c in '"\\'
                             else c for c in s) + '"'
    return (f'name = "inject"\ndescription = {q(strings["description"])}\n'
            f'reference = {q(strings["reference"])}\n'
            'linear_shear_modulus = "eta"\nstrain_energy = "eta/2 * (I1 - 3)"\n\n'
            f'[[parameters]]\nname = "shear_modulus"\nsymbol = "eta"\nunit = {q(strings["unit"])}\n'
            f'default = 1.0e5\nrange = [0.0, 1.0e10]\ndescription = {q(strings["pdesc"])}\n\n'
            f'[oracle]\nE = "eta/2 * (5 - 4/L - 1/L**4)"\nsource = {q(strings["source"])}\n')


PRINT_MAIN = r"""
#include <stdio.h>
#include "hb_registry.h"
extern const hb_model *const hb_registry_user[];
static void put(const char *tag, const char *s) {
  printf("%s=", tag);
  for (const unsigned char *c = (const unsigned char *)s; *c; c++)
    printf("%02x", *c);
  printf("\n");
}
int main(void) {
  const hb_model *m = hb_registry_user[0];
  put("description", m->description);
  put("reference", m->reference);
  put("spec_path", m->spec_path);
  put("unit", m->params[0].unit);
  put("pdesc", m->params[0].description);
  hb_elastic el;
  m->elastic(1.5, (const double[]){1e5}, &el);
  printf("E=%.17g\n", el.E);
  return 0;
}
"""


def decode_c_literal(lit: str) -> bytes:
    """The bytes of one C string literal (test-side decoder, independent of cescape.py)."""
    assert lit[0] == '"' and lit[-1] == '"', lit
    body, out, i = lit[1:-1], bytearray(), 0
    simple = {"n": 10, "t": 9, "r": 13, "\\": 92, '"': 34, "'": 39, "?": 63, "a": 7, "b": 8,
              "f": 12, "v": 11}
    while i < len(body):
        ch = body[i]
        if ch != "\\":
            assert ch != '"' and ord(ch) < 127 and ch not in "\n\r", repr(body)
            out.append(ord(ch))
            i += 1
        elif body[i + 1] in simple:
            out.append(simple[body[i + 1]])
            i += 2
        else:
            m = re.match(r"[0-7]{1,3}", body[i + 1:])
            assert m, body[i:i + 5]
            out.append(int(m.group(0), 8))
            i += 1 + len(m.group(0))
    return bytes(out)


def code_only(text: str) -> str:
    """C text with comments and string literals removed, read as a C lexer does (after
    trigraphs and line splices, which the payloads must not have produced: checked apart)."""
    out, i, n = [], 0, len(text)
    while i < n:
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            assert j >= 0, "unterminated comment"
            out.append(" ")
            i = j + 2
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text[i] in "\"'":
            q, j = text[i], i + 1
            while text[j] != q:
                assert text[j] != "\n", "newline in a literal"
                j += 2 if text[j] == "\\" else 1
            out.append(q + q)
            i = j + 1
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


def assert_inert(tc: unittest.TestCase, text: str, directives: set[str]) -> None:
    """No trigraph, no line splice, only the expected preprocessor lines, no payload code."""
    tc.assertNotIn("??", text)
    tc.assertNotIn("\\\n", text)
    code = code_only(text)
    tc.assertNotIn("evil", code)
    tc.assertNotIn("trigraph_splice", code)
    lines = {ln.strip() for ln in code.splitlines() if ln.strip().startswith("#")}
    tc.assertLessEqual(lines, directives, lines - directives)


class Escaper(unittest.TestCase):
    def test_plain_strings_unchanged(self):
        for s in ("Pa", "1", "linear shear modulus eta", "Gaudron et al. (2015) eq. (2.18)",
                  "W = eta/2 (I1 - 3): one-parameter", "m^2/s", "a*b", "a/b", "[0, 1e10]"):
            self.assertEqual(c_comment_text(s), s)
            self.assertEqual(c_string_literal(s), '"' + s + '"')
            self.assertEqual(json_string(s), json.dumps(s))

    def test_round_trip_and_no_dangerous_sequence(self):
        for s in payloads(Path("/tmp/x")):
            with self.subTest(s):
                t = c_comment_text(s)
                self.assertEqual(comment_text_decode(t), s)
                for bad in ("*/", "/*", "??", "\n", "\r"):
                    self.assertNotIn(bad, t)
                self.assertTrue(all(32 <= ord(c) < 127 for c in t))
                lit = c_string_literal(s)
                self.assertEqual(decode_c_literal(lit), s.encode())
                self.assertNotIn("??", lit)
                self.assertTrue(all(32 <= ord(c) < 127 for c in lit))
                self.assertEqual(json.loads(json_string(s)), s)
                self.assertTrue(json_string(s).isascii())


class EmittedModel(TempDir):
    def generate(self, strings: dict[str, str], spec_name: str):
        spec = self.tmp / spec_name
        spec.parent.mkdir(parents=True, exist_ok=True)
        spec.write_text(spec_with(strings), encoding="utf-8")
        out = self.tmp / "out"
        rc, so, se, _ = run_derive(["generate", "--out", str(out), "--table", "hb_registry_user",
                                    "--registry", str(out / "reg.c"), str(spec)], limit=200)
        self.assertEqual(rc, 0, so + se)
        return out

    def build_and_print(self, out: Path) -> dict[str, bytes]:
        (out / "main.c").write_text(PRINT_MAIN)
        exe = out / "prog"
        cmd = [CC, *CFLAGS, "-I", str(ROOT / "src" / "lib"), "-I", str(out), str(out / "main.c"),
               str(out / "reg.c"), "-o", str(exe), "-lm"]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr[-3000:])
        r = subprocess.run([str(exe)], capture_output=True, text=True, timeout=30, cwd=self.tmp)
        self.assertEqual(r.returncode, 0, r.stderr)
        vals = dict(line.split("=", 1) for line in r.stdout.splitlines())
        return {k: (bytes.fromhex(v) if k != "E" else v) for k, v in vals.items()}

    def test_payloads_compile_do_not_run_and_round_trip(self):
        marker = self.tmp / "PWNED"
        pl = payloads(marker)
        strings = {"description": pl[0] + pl[2] + pl[7], "reference": pl[1] + pl[3],
                   "unit": pl[0] + pl[4] + pl[5] + pl[6], "pdesc": pl[1] + pl[8] + pl[9] + pl[10],
                   "source": pl[0] + pl[1]}
        name = "sp*/ ??/ é.toml"
        out = self.generate(strings, name)
        got = self.build_and_print(out)
        self.assertFalse(marker.exists(), "an injected statement ran")
        for k in ("description", "reference", "unit", "pdesc"):
            self.assertEqual(got[k], strings[k].strip().encode() if k == "unit" else strings[k].encode(), k)
        self.assertTrue(got["spec_path"].decode().endswith(name))
        self.assertAlmostEqual(float(got["E"]), 1e5 / 2 * (5 - 4 / 1.5 - 1 / 1.5**4), delta=1e-6)
        header = (out / "hb_model_inject.h").read_text()
        self.assertTrue(header.isascii())
        m = re.search(r"const double eta = p\[0\]; /\* shear_modulus, (.*) \*/", header)
        self.assertIsNotNone(m)
        self.assertEqual(comment_text_decode(m.group(1)), strings["unit"].strip())
        m = re.search(r"^/\* (.*)\n \* Reference: (.*) \*/$", header, re.M)
        self.assertEqual(comment_text_decode(m.group(1)), strings["description"])
        self.assertEqual(comment_text_decode(m.group(2)), strings["reference"])
        assert_inert(self, header, {"#ifndef HB_MODEL_INJECT_H", "#define HB_MODEL_INJECT_H",
                                    "#include <math.h>", '#include ""', "#endif"})
        assert_inert(self, (out / "reg.c").read_text(), {'#include ""'})

    def test_benign_twin(self):
        strings = {"description": "Neo-Hookean solid, W = eta/2 (I1 - 3)", "reference": "Treloar (1943)",
                   "unit": "Pa", "pdesc": "linear shear modulus eta", "source": "eq. (2.18)"}
        out = self.generate(strings, "plain.toml")
        got = self.build_and_print(out)
        for k in ("description", "reference", "unit", "pdesc"):
            self.assertEqual(got[k], strings[k].encode())
        header = (out / "hb_model_inject.h").read_text()
        self.assertIn("const double eta = p[0]; /* shear_modulus, Pa */", header)
        self.assertIn("/* Neo-Hookean solid, W = eta/2 (I1 - 3)\n * Reference: Treloar (1943) */", header)
        reg = (out / "reg.c").read_text()
        self.assertIn('{"shear_modulus", "Pa", "linear shear modulus eta", ', reg)


def scene_json(strings: dict[str, str]) -> dict:
    return {
        "scene": strings["scene"], "model": "neo_hookean", "equation": strings["equation"],
        "forcing": strings["forcing"], "method": "dop853", "elastic_zero": False,
        "params": [1000], "param_names": ["shear_modulus"], "free": ["forcing.frequency"],
        "sets": strings["sets"],
        "groups": {"inv_c": 0.0066666666666666671, "mu_h": 0.01, "S_h": 0.05, "pv_h": 0.023,
                   "pG_h": 1.077, "k3": 3, "inv_p0": 1e-05, "pstep_h": 1.8, "sA_h": 0.8,
                   "w": 1771858.2566246432, "tscale": 1e-06, "phase": 0, "sAw_h": 1.417486605299715,
                   "L_min": 4.5730505192733644e-60, "L_max": 1.6375474301491038e+76},
    }


class EmittedSolver(TempDir):
    def emit(self, scene: dict, check: bool) -> str:
        js = self.tmp / "s.json"
        js.write_text(json.dumps(scene))
        c = self.tmp / ("check.c" if check else "solver.c")
        import sys
        env = dict(os.environ, PYTHONPATH=str(ROOT), PYTHONDONTWRITEBYTECODE="1")
        p = subprocess.run([sys.executable, "-m", "derive.scene_rhs", *(["--check"] if check else []),
                            str(js), "-o", str(c)], capture_output=True, text=True, env=env, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        text = c.read_text()
        self.assertTrue(text.isascii())
        cc = subprocess.run([CC, *CFLAGS, "-fsyntax-only", "-I", str(ROOT / "src" / "specialise"), "-I", str(ROOT / "src" / "lib"), "-I", str(ROOT / "src" / "rk"), "-I",
                             str(ROOT / "generated"), str(c)], capture_output=True, text=True, timeout=120)
        self.assertEqual(cc.returncode, 0, cc.stderr[-3000:])
        return text

    def literal(self, text: str, name: str) -> bytes:
        m = re.search(name + r"\[\] = (" + LIT + ");", text)
        self.assertIsNotNone(m, name)
        return decode_c_literal(m.group(1))

    def test_scene_strings_escaped_in_solver_and_check_unit(self):
        marker = self.tmp / "PWNED"
        pl = payloads(marker)
        strings = {"scene": "/tmp/" + pl[0] + pl[2] + pl[7] + ".toml", "equation": pl[1] + pl[4],
                   "forcing": pl[3] + pl[5] + pl[6], "sets": [pl[8], pl[9] + pl[10]]}
        text = self.emit(scene_json(strings), check=False)
        self.assertEqual(self.literal(text, "hbs_scene_path"), strings["scene"].encode())
        self.assertEqual(self.literal(text, "hbs_equation"), strings["equation"].encode())
        self.assertEqual(self.literal(text, "hbs_forcing"), strings["forcing"].encode())
        m = re.search(r"^/\* scene: (.*)$", text, re.M)
        self.assertEqual(comment_text_decode(m.group(1)), strings["scene"])
        assert_inert(self, text, {"#define _POSIX_C_SOURCE 200809L", "#include <math.h>",
                                  "#include <stddef.h>", '#include ""'})
        check = self.emit(scene_json(strings), check=True)
        row = re.search(rf"^  \{{({LIT}), ({LIT}), ({LIT}), hbs0_rhs\}},$", check, re.M)
        self.assertIsNotNone(row)
        self.assertEqual(decode_c_literal(row.group(2)), strings["scene"].encode())
        self.assertEqual(decode_c_literal(row.group(3)), "\n".join(strings["sets"]).encode())
        assert_inert(self, check, {"#include <math.h>", "#include <stddef.h>", '#include ""',
                                   "#ifndef HBS_SINCOS_DEFINED", "#define HBS_SINCOS_DEFINED", "#endif"})
        self.assertFalse(marker.exists())

    def test_benign_scene(self):
        strings = {"scene": "/home/me/scenes/fig4.toml", "equation": "keller_miksis",
                   "forcing": "harmonic", "sets": ["medium.viscosity=0.01"]}
        text = self.emit(scene_json(strings), check=False)
        self.assertIn('hbs_scene_path[] = "/home/me/scenes/fig4.toml";', text)
        self.assertIn("/* scene: /home/me/scenes/fig4.toml\n * model neo_hookean, keller_miksis, "
                      "forcing harmonic; free: forcing.frequency */", text)

    def test_bad_json_and_bad_model_name_are_clean_errors(self):
        import sys
        env = dict(os.environ, PYTHONPATH=str(ROOT), PYTHONDONTWRITEBYTECODE="1")
        good = json.dumps(scene_json({"scene": "s", "equation": "e", "forcing": "harmonic", "sets": []}))
        cases = {"quote in --free": good.replace('"forcing.frequency"', '"forcing.frequency"x"'),
                 "newline in --set": good.replace('"sets": []', '"sets": ["a=1\n[x]"]'),
                 "model name": good.replace('"neo_hookean"', '"neo_hookean.h\\"\\n#include \\"x"'),
                 "not an object": "[1, 2]", "truncated": good[:40]}
        for label, text in cases.items():
            with self.subTest(label):
                js = self.tmp / "bad.json"
                js.write_text(text)
                p = subprocess.run([sys.executable, "-m", "derive.scene_rhs", str(js), "-o",
                                    str(self.tmp / "o.c")], capture_output=True, text=True, env=env)
                self.assertEqual(p.returncode, 2, p.stderr)
                self.assertIn(str(js), p.stderr)
                self.assertNotIn("Traceback", p.stderr)


@unittest.skipUnless(os.environ.get("HB_BIN"), "HB_BIN (the built hyperbubble) not set")
class CompileCli(TempDir):
    """`hyperbubble compile` with --free/--set values holding a quote, a backslash or a newline:
    exit status 2 and a message, never a Python traceback; a plain --free still generates C."""

    def compile(self, *args):
        scene = ROOT / "examples" / "fig4_neo_hookean.toml"
        p = subprocess.run([os.environ["HB_BIN"], "compile", str(scene), "-o", str(self.tmp / "s"),
                            "--emit-c", str(self.tmp / "s.c"), *args], capture_output=True,
                           text=True, timeout=120, cwd=self.tmp,
                           env=dict(os.environ, PYTHONPATH=str(ROOT)))
        return p.returncode, p.stderr

    def test_quote_backslash_newline(self):
        for args in (["--free", 'forcing.frequency"x'], ["--free", "forcing.frequency\\"],
                     ["--free", "forcing.frequency\nx"], ["--set", 'medium.viscosity=0.01 "'],
                     ["--set", "medium.viscosity=0.01\n[x]"]):
            with self.subTest(args):
                rc, err = self.compile(*args)
                self.assertEqual(rc, 2, err)
                self.assertNotIn("Traceback", err)
                self.assertTrue(err.strip(), "no message")
                self.assertNotIn("No module named", err)

    def test_benign_free(self):
        rc, err = self.compile("--free", "forcing.frequency")
        self.assertEqual(rc, 0, err)
        self.assertIn("hbs_rhs", (self.tmp / "s.c").read_text())


if __name__ == "__main__":
    unittest.main()
