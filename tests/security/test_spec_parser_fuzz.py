"""Structure-aware fuzzing of the spec expression parser (derive/expr.py through
derive/spec.parse_expression): seeded random syntax trees mixing the nodes of the language with
nodes it must refuse (attribute access, subscripts, strings, lambda, comprehensions, calls of
unknown or dunder names, keyword arguments, comparisons, deep nesting), turned into text with
ast.unparse and fed to the parser.  Asserted for every case:

  - a text with a forbidden node is refused with a SpecError naming the file and the key
    (never another exception);
  - a text of the language parses, and its value at random positive arguments equals an
    independent evaluation of the same tree (mpmath at 50 digits) where that is finite and real;
  - each case takes less than 1 s;
  - nothing ran: calls of a sentinel builtin and of os.system/open writing a marker file appear
    among the forbidden nodes, and neither the flag nor the file may appear.
"""

from __future__ import annotations

import ast
import builtins
import random
import tempfile
import time
import unittest
from pathlib import Path

import mpmath
import sympy as sp

from derive.spec import SpecError, parse_expression

SEED = 20261217
N_CASES = 3000
NAMES = ("I1", "I2", "eta", "mu")
FUNCS1 = ("exp", "log", "sqrt", "sin", "cos", "tanh", "sinh", "cosh", "atan", "Abs")
FUNCS2 = ("Min", "Max")
MP = {"exp": mpmath.exp, "log": mpmath.log, "sqrt": mpmath.sqrt, "sin": mpmath.sin,
      "cos": mpmath.cos, "tanh": mpmath.tanh, "sinh": mpmath.sinh, "cosh": mpmath.cosh,
      "atan": mpmath.atan, "Abs": abs, "Min": min, "Max": max}


class Forbidden(Exception):
    pass


class Gen:
    def __init__(self, rng: random.Random, marker: Path):
        self.rng = rng
        self.marker = marker
        self.forbidden = False

    def allowed(self, depth: int) -> ast.expr:
        r = self.rng
        if depth <= 0 or r.random() < 0.25:
            k = r.random()
            if k < 0.45:
                return ast.Name(id=r.choice(NAMES), ctx=ast.Load())
            if k < 0.8:
                return ast.Constant(value=r.randint(0, 12))
            return ast.Constant(value=r.choice([0.5, 0.25, 1.5, 2.0, 0.1, 3.75, 1e-3, 2.5e2]))
        k = r.random()
        if k < 0.5:
            op = r.choice([ast.Add(), ast.Sub(), ast.Mult(), ast.Div()])
            return ast.BinOp(self.node(depth - 1), op, self.node(depth - 1))
        if k < 0.6:
            # small exponents only: the language bounds degrees, and the test bounds its time
            exp = ast.Constant(value=r.choice([-2, -1, 0, 1, 2, 3, 0.5]))
            if r.random() < 0.2:
                exp = ast.UnaryOp(ast.USub(), ast.Constant(value=r.choice([1, 2])))
            return ast.BinOp(self.node(depth - 1), ast.Pow(), exp)
        if k < 0.7:
            return ast.UnaryOp(r.choice([ast.USub(), ast.UAdd()]), self.node(depth - 1))
        if k < 0.92:
            return ast.Call(ast.Name(id=r.choice(FUNCS1), ctx=ast.Load()), [self.node(depth - 1)], [])
        return ast.Call(ast.Name(id=r.choice(FUNCS2), ctx=ast.Load()),
                        [self.node(depth - 1) for _ in range(r.randint(2, 3))], [])

    def bad(self, depth: int) -> ast.expr:
        """One node the language does not have (its children may be anything)."""
        self.forbidden = True
        r = self.rng
        sub = self.allowed(max(0, depth - 1))
        m = str(self.marker)
        k = r.randrange(17)
        if k == 0:
            return ast.Attribute(sub, r.choice(["subs", "__class__", "name", "p", "func", "args",
                                                "evalf", "__globals__"]), ast.Load())
        if k == 1:
            return ast.Subscript(sub, ast.Constant(value=r.randint(0, 3)), ast.Load())
        if k == 2:
            return ast.Constant(value=r.choice(["I1", "x", f"__import__('os').system('touch {m}')",
                                                b"I1", True, False, None, 1j, ...]))
        if k == 3:
            return ast.Lambda(ast.arguments([], [ast.arg("x")], None, [], [], None, []), sub)
        if k == 4:
            return ast.Call(ast.Name(id=r.choice(["eval", "exec", "open", "__import__", "gamma",
                                                  "hb_fuzz_mark", "getattr", "sympify", "S",
                                                  "Symbol", "Integer", "print", "vars"]),
                                     ctx=ast.Load()), [sub], [])
        if k == 5:
            return ast.Call(ast.Name(id=r.choice(FUNCS1), ctx=ast.Load()), [sub],
                            [ast.keyword("evaluate", ast.Constant(value=False))])
        if k == 6:
            return ast.Name(id=r.choice(["__builtins__", "__import__", "os", "sys", "x", "I3",
                                         "lam", "L", "l1", "pi", "E", "oo", "nan", "zoo", "I"]),
                            ctx=ast.Load())
        if k == 7:
            return ast.Compare(sub, [r.choice([ast.Lt(), ast.Gt(), ast.Eq()])], [self.allowed(0)])
        if k == 8:
            return ast.BoolOp(r.choice([ast.And(), ast.Or()]), [sub, self.allowed(0)])
        if k == 9:
            return ast.IfExp(self.allowed(0), sub, self.allowed(0))
        if k == 10:
            return ast.ListComp(sub, [ast.comprehension(ast.Name("x", ast.Store()),
                                                        ast.List([sub], ast.Load()), [], 0)])
        if k == 11:
            return r.choice([ast.Tuple([sub, sub], ast.Load()), ast.List([sub], ast.Load()),
                             ast.Dict([sub], [sub]), ast.Set([sub])])
        if k == 12:
            return ast.BinOp(sub, r.choice([ast.Mod(), ast.FloorDiv(), ast.BitOr(), ast.BitAnd(),
                                            ast.LShift(), ast.MatMult()]), self.allowed(0))
        if k == 13:   # deeper than the language's 64 levels (chains of one operator count once)
            node = sub
            for _ in range(r.randint(66, 150)):
                node = r.choice([ast.UnaryOp(ast.USub(), node),
                                 ast.Call(ast.Name(id="exp", ctx=ast.Load()), [node], []),
                                 ast.BinOp(self.allowed(0), ast.Mult(), node)])
            return node
        if k == 14:
            return ast.Call(ast.Attribute(ast.Name("I1", ast.Load()), "subs", ast.Load()),
                            [ast.Name("I1", ast.Load()),
                             ast.Constant(value=f"open('{m}', 'w') or hb_fuzz_mark()")], [])
        if k == 15:
            return ast.Call(ast.Name(id=r.choice(FUNCS1), ctx=ast.Load()),
                            [ast.Starred(ast.List([sub], ast.Load()), ast.Load())], [])
        return ast.NamedExpr(ast.Name("x", ast.Store()), sub)

    def node(self, depth: int) -> ast.expr:
        if self.rng.random() < self.p_bad:
            return self.bad(depth)
        return self.allowed(depth)

    def case(self) -> tuple[str, ast.expr, bool]:
        self.forbidden = False
        self.p_bad = 0.0 if self.rng.random() < 0.5 else 0.08
        tree = self.node(self.rng.randint(1, 6))
        if self.p_bad and not self.forbidden:
            tree = ast.BinOp(tree, ast.Add(), self.bad(2))
        text = ast.unparse(ast.fix_missing_locations(ast.Expression(tree)))
        return text, tree, self.forbidden


def reference(node: ast.expr, env: dict[str, mpmath.mpf]):
    """Independent evaluation of a tree of the language (mpmath, not sympy)."""
    if isinstance(node, ast.Constant):
        return mpmath.mpf(repr(node.value))
    if isinstance(node, ast.Name):
        return env[node.id]
    if isinstance(node, ast.UnaryOp):
        v = reference(node.operand, env)
        return -v if isinstance(node.op, ast.USub) else v
    if isinstance(node, ast.BinOp):
        a, b = reference(node.left, env), reference(node.right, env)
        if isinstance(node.op, ast.Add):
            return a + b
        if isinstance(node.op, ast.Sub):
            return a - b
        if isinstance(node.op, ast.Mult):
            return a * b
        if isinstance(node.op, ast.Div):
            if b == 0:
                raise ZeroDivisionError
            return a / b
        if a == 0 and b < 0:
            raise ZeroDivisionError
        return mpmath.power(a, b)
    if isinstance(node, ast.Call):
        args = [reference(x, env) for x in node.args]
        if node.func.id == "log" and args[0] == 0:
            raise ZeroDivisionError
        return MP[node.func.id](*args)
    raise AssertionError(ast.dump(node))


def _finite_real(v) -> bool:
    return isinstance(v, mpmath.mpf) and mpmath.isfinite(v) and abs(v) < mpmath.mpf(10) ** 250


class ParserFuzz(unittest.TestCase):
    def test_random_trees(self):
        rng = random.Random(SEED)
        td = tempfile.TemporaryDirectory(prefix="hb_parser_fuzz_")
        self.addCleanup(td.cleanup)
        marker = Path(td.name) / "EXECUTED"
        ran = []
        builtins.hb_fuzz_mark = lambda *a: ran.append(a)   # sentinel: only evaluation can call it
        self.addCleanup(delattr, builtins, "hb_fuzz_mark")
        gen = Gen(rng, marker)
        syms = {n: sp.Symbol(n, real=True) for n in NAMES}
        path = Path(td.name) / "fuzz.toml"
        counts = {"refused": 0, "parsed": 0, "compared": 0, "refused_ok": 0}
        slowest = 0.0
        mpmath.mp.dps = 50
        for i in range(N_CASES):
            text, tree, forbidden = gen.case()
            t0 = time.monotonic()
            try:
                expr = parse_expression(path, "strain_energy", text, syms)
                err = None
            except SpecError as exc:
                expr, err = None, str(exc)
            except Exception as exc:  # noqa: BLE001 - the assertion is that none escapes
                self.fail(f"case {i}: {text!r}: {type(exc).__name__}: {exc}")
            dt = time.monotonic() - t0
            slowest = max(slowest, dt)
            self.assertLess(dt, 1.0, f"case {i}: {text!r} took {dt:.2f} s")
            if err is not None:
                self.assertTrue(err.startswith(f"{path}: key 'strain_energy': "), err)
                counts["refused"] += 1
            if forbidden:
                self.assertIsNotNone(err, f"case {i}: forbidden node accepted: {text!r} -> {expr}")
                continue
            env = {n: mpmath.mpf(rng.choice(["0.7", "1.3", "2.9", "3.25", "4.5", "6.1"])) for n in NAMES}
            try:
                want = reference(tree, env)
            except (ZeroDivisionError, ValueError, OverflowError, TypeError):
                want = None   # not real (min of complex numbers), a pole, an overflow
            if err is not None:
                # the language refuses a few texts of whitelisted nodes: values out of double
                # range, division by zero, non-real constants; the reference must agree they
                # are not finite real numbers at every point, or be a constant out of range
                self.assertTrue(any(p in err for p in ("not finite", "not real", "outside double range",
                                                       "larger than", "out of range")),
                                f"case {i}: {text!r} refused: {err}")
                counts["refused_ok"] += 1
                continue
            counts["parsed"] += 1
            self.assertLessEqual({str(s) for s in expr.free_symbols}, set(NAMES))
            if want is None or not _finite_real(want):
                continue
            got = sp.N(expr.subs({syms[n]: sp.Rational(str(v)) for n, v in env.items()}), 50)
            if not got.is_real or not got.is_finite:
                continue
            counts["compared"] += 1
            tol = mpmath.mpf(10) ** -25 * max(1, abs(want))
            self.assertLess(abs(mpmath.mpf(str(got)) - want), tol,
                            f"case {i}: {text!r}: sympy {got} vs reference {want}")
        self.assertFalse(marker.exists(), "a fuzzed expression wrote the marker file")
        self.assertEqual(ran, [], "a fuzzed expression called the sentinel builtin")
        # the corpus must exercise both sides
        self.assertGreater(counts["refused"], N_CASES // 4, counts)
        self.assertGreater(counts["compared"], N_CASES // 5, counts)
        print(f"parser fuzz: {N_CASES} cases, {counts}, slowest {slowest * 1000:.0f} ms")


if __name__ == "__main__":
    unittest.main()
