"""Spec-loader fuzzing ("Fuzzing and sanitizers"): a seeded corpus of ≥ 1000 mutated
copies of the shipped specs.  Each must end in a clean SpecError whose message names the file,
or in a valid model (load_spec) / a Report (the whole derivation) — never another exception, a
traceback or a hang.

load_spec runs on the whole corpus; the full derive + verify pipeline on a small subsample
(HB_TEST_SLOW=0 skips it).  Cases run in a child process (tests/python/_fuzz_worker.py) that is
killed when one exceeds its time limit.
"""

from __future__ import annotations

import json
import os
import random
import re
import select
import subprocess
import sys
import tempfile
import time
import unittest
from pathlib import Path

from ._support import MODEL_NAMES, ROOT, SLOW, spec_text

SEED = 20151212
N_CORPUS = 3000
N_PIPELINE = 15
LOAD_LIMIT_S = 10.0       # load_spec normally takes milliseconds
PIPELINE_LIMIT_S = 60.0   # derive + verify of one spec: 1–40 s for the shipped models
# Models whose mutants go through the pipeline: the fast ones (verify in a few seconds).
PIPELINE_MODELS = ("neo_hookean", "mooney_rivlin", "linear_elastic", "yang_church", "newtonian",
                   "quadratic_kv", "yeoh")

NUMBER = re.compile(r"(?<![A-Za-z_])[-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")
WEIRD_NUMBERS = ["1e999", "-1e308", "nan", "inf", "-inf", "-0", "1e-400", "99999999999999999999",
                 "-5", "0", "0.0", "1_000", "0x10", "+inf", "NaN", "1e5e5", "--1", ".5", "5.",
                 "1e308", "4.9e-324", "2**1000", '"1"', "true", "[]", "{}"]
UNKNOWN_KEYS = ["zzz = 1", "colour = \"red\"", "strain_energy2 = \"I1\"", "[extra]", "[[extra]]",
                "unit = \"Pa\"", "oracle = 3", "domain = \"x\"", "parameters = 1", "name = \"x\""]
EXPR_BITS = ["I1", "I2", "lam", "l1", "eta", "mu", "(", ")", "**", "^", "*", "/", "+", "-", ",",
             "exp(", "log(", "sqrt(", "1e9", "0", "__", "lambda", ";", "'", "\\\"", "<", "=", "."]


def expression_spans(text):
    """(start, end) of the string value of each key whose value is an expression."""
    keys = r"(?:strain_energy|stretch_energy|stress_difference|linear_shear_modulus|E|constraint)"
    return [m.span(1) for m in re.finditer(rf'^{keys}\s*=\s*"([^"\n]*)"', text, re.M)]


def mutate_once(text: str, rng: random.Random) -> str | bytes:
    lines = text.split("\n")
    op = rng.randrange(16)
    if op == 0 and lines:                                   # delete a line
        del lines[rng.randrange(len(lines))]
    elif op == 1 and lines:                                 # duplicate a line
        i = rng.randrange(len(lines))
        lines.insert(rng.randrange(len(lines) + 1), lines[i])
    elif op == 2 and len(lines) > 1:                        # swap two lines
        i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
    elif op == 3 and text:                                  # flip characters
        chars = list(text)
        for _ in range(rng.randint(1, 5)):
            chars[rng.randrange(len(chars))] = rng.choice(
                ['"', "'", "[", "]", "=", "\n", "#", "\\", "\t", " ", "\x00", "é", "\u2212",
                 chr(rng.randrange(32, 127)), chr(rng.randrange(0x80, 0x3000))])
        return "".join(chars)
    elif op == 4:                                           # replace a number
        nums = list(NUMBER.finditer(text))
        if nums:
            m = rng.choice(nums)
            return text[:m.start()] + rng.choice(WEIRD_NUMBERS) + text[m.end():]
    elif op == 5:                                           # insert an unknown key
        lines.insert(rng.randrange(len(lines) + 1), rng.choice(UNKNOWN_KEYS))
    elif op == 6:                                           # truncate
        return text[:rng.randrange(len(text) + 1)]
    elif op == 7:                                           # random bytes
        raw = text.encode()
        pos = rng.randrange(len(raw) + 1)
        junk = bytes(rng.randrange(256) for _ in range(rng.randint(1, 64)))
        return raw[:pos] + junk + raw[pos:] if rng.random() < 0.7 else junk * rng.randint(1, 50)
    elif op == 8:                                           # empty a string value
        strings = list(re.finditer(r'"[^"\n]*"', text))
        if strings:
            m = rng.choice(strings)
            return text[:m.start()] + '""' + text[m.end():]
    elif op in (9, 10, 11, 12):                             # mangle an expression
        spans = expression_spans(text)
        if spans:
            a, b = rng.choice(spans)
            e = text[a:b]
            if op == 9:                                     # deeply nested parentheses
                k = rng.choice([10, 50, 100, 300, 1000, 3000])
                e = "(" * k + e + ")" * k
            elif op == 10:                                  # very long expression
                e = " + ".join([e] * rng.choice([2, 10, 50, 200, 2000]))[:rng.choice([1000, 3999, 4001, 9000])]
            elif op == 11 and e:                            # splice in a token
                i = rng.randrange(len(e) + 1)
                e = e[:i] + rng.choice(EXPR_BITS) + e[i:]
            else:                                           # drop a slice
                i = rng.randrange(len(e) + 1)
                e = e[:i] + e[i + rng.randint(1, 5):]
            return text[:a] + e + text[b:]
    elif op == 13:                                          # rename the law
        laws = ["strain_energy", "stretch_energy", "stress_difference"]
        for law in laws:
            if law in text:
                return text.replace(law, rng.choice(laws), 1)
    elif op == 14:                                          # change a value's type
        m = list(re.finditer(r"^(\w+)\s*=\s*(.+)$", text, re.M))
        if m:
            g = rng.choice(m)
            new = rng.choice(["1", "true", "[1, 2]", "{a = 1}", '"x"', "2024-01-01", "[]",
                              '"""multi\nline"""', "nan"])
            return text[:g.start(2)] + new + text[g.end(2):]
    else:                                                   # the empty file and friends
        return rng.choice(["", "\n", " ", "\ufeff", "#", "[[parameters]]", "name = \"x\"", "\x00"])
    return "\n".join(lines)


def corpus(rng: random.Random, n: int):
    """n (label, content) pairs, each 1–3 mutations of a shipped spec."""
    bases = {name: spec_text(name) for name in MODEL_NAMES}
    out = []
    for i in range(n):
        name = MODEL_NAMES[i % len(MODEL_NAMES)]
        content: str | bytes = bases[name]
        for _ in range(rng.choice([1, 1, 1, 2, 3])):
            if isinstance(content, bytes):
                break
            content = mutate_once(content, rng)
        out.append((name, content))
    return out


class Worker:
    """The child process running _fuzz_worker; restarted after a case that hangs."""

    def __init__(self, mode: str):
        self.mode = mode
        self.proc = None

    def start(self):
        env = dict(os.environ, PYTHONPATH=str(ROOT), PYTHONDONTWRITEBYTECODE="1")
        self.proc = subprocess.Popen([sys.executable, "-m", "tests.python._fuzz_worker", self.mode],
                                     cwd=ROOT, env=env, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL, text=True, bufsize=1)
        self.fresh = True

    def run(self, path, limit: float) -> dict:
        if self.proc is None or self.proc.poll() is not None:
            self.start()
        limit += 30.0 if self.fresh else 0.0    # first case of a fresh child pays for importing sympy
        self.fresh = False
        self.proc.stdin.write(f"{path}\n")
        self.proc.stdin.flush()
        ready, _, _ = select.select([self.proc.stdout], [], [], limit)
        line = self.proc.stdout.readline() if ready else ""
        if not line:
            self.stop()
            return {"kind": "timeout" if not ready else "died", "path": str(path),
                    "message": f"no answer within {limit:.0f} s" if not ready else "worker exited"}
        return json.loads(line)

    def stop(self):
        if self.proc is not None:
            self.proc.kill()
            self.proc.wait()
            self.proc.stdin.close()
            self.proc.stdout.close()
            self.proc = None


class SpecFuzz(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls._td = tempfile.TemporaryDirectory(prefix="hb_fuzz_")
        tmp = Path(cls._td.name)
        cls.cases = corpus(random.Random(SEED), N_CORPUS)
        cls.paths = []
        for i, (name, content) in enumerate(cls.cases):
            p = tmp / f"m{i:04d}_{name}.toml"
            (p.write_bytes if isinstance(content, bytes) else p.write_text)(content)
            cls.paths.append(p)
        w = Worker("load")
        t0 = time.monotonic()
        try:
            cls.loaded = [w.run(p, LOAD_LIMIT_S) for p in cls.paths]
        finally:
            w.stop()
        cls.load_seconds = time.monotonic() - t0

    @classmethod
    def tearDownClass(cls):
        cls._td.cleanup()

    def check_outcomes(self, results):
        bad = []
        for r in results:
            if r["kind"] == "spec_error":
                if not r["message"].startswith(f"{r['path']}: ") or "Traceback" in r["message"]:
                    bad.append(r)
            elif r["kind"] not in ("model", "report"):
                bad.append(r)
        if bad:
            lines = [f"{len(bad)} of {len(results)} mutants did not end cleanly:"]
            for r in bad[:10]:
                text = open(r["path"], "rb").read()[:300]
                lines.append(f"--- {r['kind']}: {r['message'][:300]}\n    spec: {text!r}\n"
                             f"{r.get('traceback', '')[-800:]}")
            self.fail("\n".join(lines))

    def test_corpus_is_varied(self):
        self.assertGreaterEqual(len(self.cases), 1000)
        contents = {c if isinstance(c, bytes) else c.encode() for _, c in self.cases}
        self.assertGreater(len(contents), 900)                 # mostly distinct
        self.assertTrue(any(isinstance(c, bytes) for _, c in self.cases))
        self.assertTrue(any(c == "" for _, c in self.cases))
        self.assertTrue(any(isinstance(c, str) and "(" * 100 in c for _, c in self.cases))
        self.assertTrue(any(isinstance(c, str) and len(c) > 5000 for _, c in self.cases))

    def test_load_spec_corpus(self):
        results = self.loaded
        self.assertEqual(len(results), len(self.cases))
        kinds = {k: sum(r["kind"] == k for r in results) for k in ("spec_error", "model")}
        print(f"\n  load_spec on {len(results)} mutants in {self.load_seconds:.1f} s: {kinds}",
              file=sys.stderr)
        # both outcomes occur: the mutations neither always break nor never break a spec
        self.assertGreater(kinds["spec_error"], 300, kinds)
        self.assertGreater(kinds["model"], 50, kinds)
        self.check_outcomes(results)

    @unittest.skipUnless(SLOW, "HB_TEST_SLOW=0")
    def test_pipeline_subsample(self):
        # Mutants of the fast models that still load: derive + verify must end in a Report.
        loadable = [p for p, (name, _), r in zip(self.paths, self.cases, self.loaded)
                    if name in PIPELINE_MODELS and r["kind"] == "model"]
        sample = random.Random(SEED + 1).sample(loadable, min(N_PIPELINE, len(loadable)))
        self.assertEqual(len(sample), N_PIPELINE)
        w = Worker("pipeline")
        t0 = time.monotonic()
        try:
            results = [w.run(p, PIPELINE_LIMIT_S) for p in sample]
        finally:
            w.stop()
        kinds = {k: sum(r["kind"] == k for r in results) for k in ("spec_error", "report")}
        print(f"\n  pipeline on {len(results)} mutants in {time.monotonic() - t0:.1f} s: {kinds}",
              file=sys.stderr)
        self.check_outcomes(results)


NH_LAW = 'strain_energy = "shear_modulus/2 * (I1 - 3)"'


class Regressions(unittest.TestCase):
    """Hostile specs found by hand and by the fuzzer.  Each must end cleanly within its limit.

    The expected failures are bugs in derive/ (reported to the lead; see each comment)."""

    @classmethod
    def setUpClass(cls):
        cls._td = tempfile.TemporaryDirectory(prefix="hb_regress_")
        cls.tmp = Path(cls._td.name)
        cls.load = Worker("load")
        cls.pipe = Worker("pipeline")

    @classmethod
    def tearDownClass(cls):
        cls.load.stop()
        cls.pipe.stop()
        cls._td.cleanup()

    def outcome(self, law, worker, limit):
        p = self.tmp / f"case{len(list(self.tmp.iterdir()))}.toml"
        text = spec_text("neo_hookean").replace(NH_LAW, f'strain_energy = "{law}"')
        p.write_text(text.split("[oracle]")[0])
        r = worker.run(p, limit)
        ok = r["kind"] in ("model", "report") or (
            r["kind"] == "spec_error" and r["message"].startswith(f"{p}: key 'strain_energy'"))
        return ok, r

    def assert_clean(self, law, worker, limit):
        ok, r = self.outcome(law, worker, limit)
        self.assertTrue(ok, f"{law!r}: {r['kind']}: {r['message'][:300]}\n{r.get('traceback', '')[-600:]}")

    def test_clean_cases(self):
        for law in ("eta*(I1-3)*1e999", "eta*(I1 - 3)*1e-400", "eta*(I1-3) < 1", "eta*(I1-3), 1",
                    "eta*(I1-3)=1", "(" * 90 + "I1-3" + ")" * 90 + "*eta", "(" * 2000 + "I1" + ")" * 2000,
                    "eta*(I1-3)**1000000", "eta*exp(exp(exp(I1)))", "eta*(I1-3)/0", "eta*log(0)*I1"):
            with self.subTest(law):
                self.assert_clean(law, self.load, LOAD_LIMIT_S)

    # FIXED (was a bug) derive/spec.py: parse_expr(..., evaluate=True) evaluates integer powers, so a spec
    # with "9**9**9" (or 10**10000000) makes load_spec compute a 370-million-digit integer:
    # it never returns (in C, no signal interrupts it), and the build hangs.
    def test_huge_integer_power_does_not_hang_loader(self):
        self.assert_clean("eta*(I1-3)*9**9**9", self.load, 8.0)

    # FIXED (was a bug) derive/mechanics.py: "eta*(I1-3)/0" loads (W = zoo·η(I1 − 3)); derive_mechanics then
    # fails with TypeError: 'NaN' object is not subscriptable, and `python3 -m derive verify`
    # prints a traceback.  load_spec should reject a law containing zoo/nan/oo.
    def test_division_by_zero_in_law(self):
        self.assert_clean("eta*(I1-3)/0", self.pipe, 90.0)

    # FIXED (was a bug) derive/verify.py: a law that overflows a double everywhere (exp(exp(exp(I1))) is
    # exp(5e8) at the reference) raises OverflowError from mirror.E(1 + 1e-6) in the
    # small-strain check instead of failing it; cmd_verify does not catch it (cmd_generate does).
    def test_overflowing_law_fails_checks_not_crashes(self):
        self.assert_clean("eta*exp(exp(exp(I1)))", self.pipe, 90.0)

    # FIXED (was a bug) derive/elastic.py: W = η(I1 − 3)^1000000 is polynomial in I1, and
    # laurent_antiderivative expands (2λ² + λ⁻⁴ − 3)^999999 term by term: the derivation does
    # not finish (minutes; the build hangs).  A degree limit in the loader, or a time limit on
    # the expansion, would end it with a SpecError or the quadrature path.
    def test_huge_polynomial_degree_does_not_hang_derivation(self):
        self.assert_clean("eta*(I1-3)**1000000", self.pipe, 60.0)


if __name__ == "__main__":
    unittest.main()
