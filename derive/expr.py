"""The spec expression language: parsed with Python's `ast`, never evaluated as Python.

A spec expression is arithmetic over numbers, declared names and a fixed table of functions:

    numbers        int and float literals (1, 2.5, 1e5); no strings, booleans or complex numbers
    names          those the caller allows (the law's variables and the parameters)
    operators      + - * / ** (and ^, read as **), unary + and -, parentheses
    calls          FUNCTIONS[name](positional arguments), with the arity given there

`ast.parse(text, mode="eval")` only builds a syntax tree; the tree is then checked node by node
against that whitelist and the sympy expression is built from it here, by applying sympy's own
operators to sympy numbers and symbols.  No text of a spec reaches eval, exec, sympify or
parse_expr, so no attribute, subscript, string or call outside the table can do anything.

The checks that bound the work sympy does while building happen before each operation: a literal
outside double range, a constant power outside double range (9**9**9 would be computed to 370
million digits) and a polynomial degree above MAX_EXPONENT are refused; so is nesting deeper
than MAX_DEPTH (a chain of + and - or of * and / counts as one level).
"""

from __future__ import annotations

import ast
import keyword
import math
import re
from decimal import Decimal, InvalidOperation
from fractions import Fraction

import sympy as sp

MAX_LENGTH = 4000    # characters of one expression
MAX_DEPTH = 64       # nesting of operators and calls
MAX_EXPONENT = 64    # largest numeric exponent of a non-constant base (degree limit)
MAX_ARGS = 8         # arguments of Min and Max

# name -> (sympy function, least number of arguments, most)
FUNCTIONS: dict[str, tuple[object, int, int]] = {
    "exp": (sp.exp, 1, 1), "log": (sp.log, 1, 1), "sqrt": (sp.sqrt, 1, 1),
    "sin": (sp.sin, 1, 1), "cos": (sp.cos, 1, 1), "tanh": (sp.tanh, 1, 1),
    "sinh": (sp.sinh, 1, 1), "cosh": (sp.cosh, 1, 1), "atan": (sp.atan, 1, 1),
    "Abs": (sp.Abs, 1, 1), "Min": (sp.Min, 2, MAX_ARGS), "Max": (sp.Max, 2, MAX_ARGS),
}

_BINOPS = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.Pow: "**"}
_CHAIN = {ast.Add: 0, ast.Sub: 0, ast.Mult: 1, ast.Div: 1}   # left-associative chains
_UNARY = {ast.USub: "-", ast.UAdd: "+"}


class ExprError(ValueError):
    """The expression is not in the language; str(e) says what is wrong (the caller adds the
    file and the key)."""


def _what(node: ast.AST) -> str:
    """A person's name for a node the language does not have."""
    names = {
        ast.Attribute: "attribute access ('.')", ast.Subscript: "subscripts ('[...]')",
        ast.Lambda: "lambda", ast.Compare: "comparisons", ast.BoolOp: "'and'/'or'",
        ast.IfExp: "'if'/'else'", ast.Starred: "'*' unpacking", ast.keyword: "keyword arguments",
        ast.Tuple: "tuples (',')", ast.List: "lists", ast.Dict: "dicts", ast.Set: "sets",
        ast.JoinedStr: "strings", ast.NamedExpr: "':='", ast.Await: "await",
        ast.ListComp: "comprehensions", ast.SetComp: "comprehensions",
        ast.DictComp: "comprehensions", ast.GeneratorExp: "comprehensions",
        ast.Slice: "slices", ast.Yield: "yield", ast.YieldFrom: "yield",
    }
    for cls, text in names.items():
        if isinstance(node, cls):
            return text
    if isinstance(node, ast.Constant):
        return f"{type(node.value).__name__} constants ({node.value!r:.40})"
    if isinstance(node, ast.BinOp):
        return f"the operator {type(node.op).__name__}"
    if isinstance(node, ast.UnaryOp):
        return f"the unary operator {type(node.op).__name__}"
    return type(node).__name__


def _depth_ok(tree: ast.AST) -> None:
    """Refuse nesting deeper than MAX_DEPTH, iteratively (no recursion on hostile input)."""
    stack = [(tree, 0)]
    while stack:
        node, d = stack.pop()
        if d > MAX_DEPTH:
            raise ExprError(f"expression nested deeper than {MAX_DEPTH} levels")
        for child in ast.iter_child_nodes(node):
            same_chain = (isinstance(node, ast.BinOp) and isinstance(child, ast.BinOp)
                          and child is node.left and _CHAIN.get(type(node.op), -1) ==
                          _CHAIN.get(type(child.op), -2))
            stack.append((child, d if same_chain else d + 1))


def _number(node: ast.Constant, text: str) -> sp.Rational:
    v = node.value
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ExprError(f"{_what(node)} are not allowed; expected a number")
    if isinstance(v, int):
        if v != 0 and not (1e-300 < abs(v) < 1e300):
            raise ExprError("the number %.3g is outside double range" % v)
        return sp.Integer(v)
    # A float literal is its exact decimal value (1e-1 is 1/10), read from the source text so
    # that a literal below double range (1e-400) is seen as such, not as 0.0.
    seg = ast.get_source_segment(text, node) or repr(v)
    try:
        dec = Decimal(seg)
    except InvalidOperation:
        dec = Decimal(repr(v))
    if not dec.is_finite() or (dec != 0 and not (Decimal("1e-300") < abs(dec) < Decimal("1e300"))):
        raise ExprError(f"the number {seg} is outside double range")
    f = Fraction(dec)
    return sp.Rational(f.numerator, f.denominator)


def _check_pow(base: sp.Expr, exp: sp.Expr) -> None:
    """Before base**exp is formed: constant powers in double range, degrees <= MAX_EXPONENT."""
    if exp.free_symbols:
        return
    try:
        e = float(sp.N(exp, 15))
    except (TypeError, ValueError, OverflowError):
        raise ExprError(f"exponent {exp} is not a finite number") from None
    if not math.isfinite(e):
        raise ExprError(f"exponent {exp} is not a finite number")
    if not base.free_symbols:
        try:
            b = abs(complex(sp.N(base, 15)))
        except (TypeError, ValueError, OverflowError):
            raise ExprError(f"number {base} out of range") from None
        if b not in (0.0, 1.0) and math.isfinite(b) and abs(e * math.log10(b)) > 300:
            raise ExprError(f"the number {base}**{exp} is outside double range")
        return
    degree = abs(e)
    if isinstance(base, sp.Pow) and not base.exp.free_symbols:   # (x**a)**b is x**(a*b)
        try:
            degree *= abs(float(base.exp))
        except (TypeError, ValueError):
            pass
    if degree > MAX_EXPONENT:
        raise ExprError(f"exponent {exp} is larger than {MAX_EXPONENT}; expected a polynomial "
                        f"degree of at most {MAX_EXPONENT}")


class _Builder:
    def __init__(self, text: str, names: dict[str, sp.Basic]):
        self.text = text
        self.names = names

    def unknown(self, name: str) -> ExprError:
        return ExprError(f"unknown symbol '{name}'; expected one of: {', '.join(sorted(self.names))} "
                         f"(and functions {', '.join(sorted(FUNCTIONS))})")

    def build(self, node: ast.AST) -> sp.Expr:
        if isinstance(node, ast.Expression):
            return self.build(node.body)
        if isinstance(node, ast.Constant):
            return _number(node, self.text)
        if isinstance(node, ast.Name):
            if node.id in self.names:
                return self.names[node.id]
            if node.id in FUNCTIONS:
                raise ExprError(f"function '{node.id}' used without arguments")
            raise self.unknown(node.id)
        if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
            v = self.build(node.operand)
            return -v if isinstance(node.op, ast.USub) else +v
        if isinstance(node, ast.BinOp) and type(node.op) in _CHAIN:
            # a + b - c ... as one loop, in Python's (left-to-right) order
            chain, cls = [], _CHAIN[type(node.op)]
            while isinstance(node, ast.BinOp) and _CHAIN.get(type(node.op), -1) == cls:
                chain.append((node.op, node.right))
                node = node.left
            acc = self.build(node)
            for op, right in reversed(chain):
                r = self.build(right)
                if isinstance(op, ast.Add):
                    acc = acc + r
                elif isinstance(op, ast.Sub):
                    acc = acc - r
                elif isinstance(op, ast.Mult):
                    acc = acc * r
                else:
                    acc = acc / r
            return acc
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow):
            base, exp = self.build(node.left), self.build(node.right)
            _check_pow(base, exp)
            return base ** exp
        if isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name):
                raise ExprError(f"only calls of the functions {', '.join(sorted(FUNCTIONS))} "
                                f"are allowed, not of {_what(node.func)}")
            name = node.func.id
            if name not in FUNCTIONS:
                raise self.unknown(name)
            if node.keywords:
                raise ExprError(f"keyword arguments are not allowed (in the call of '{name}')")
            fn, lo, hi = FUNCTIONS[name]
            if any(isinstance(a, ast.Starred) for a in node.args):
                raise ExprError(f"'*' unpacking is not allowed (in the call of '{name}')")
            if not lo <= len(node.args) <= hi:
                want = str(lo) if lo == hi else f"{lo} to {hi}"
                raise ExprError(f"'{name}' takes {want} argument(s), got {len(node.args)}")
            return fn(*[self.build(a) for a in node.args])
        raise ExprError(f"{_what(node)} not allowed in an expression")


def parse(text: object, names: dict[str, sp.Basic]) -> sp.Expr:
    """The sympy expression of `text`, which may use `names` and FUNCTIONS only."""
    if not isinstance(text, str):
        raise ExprError(f"expected a string holding an expression, got {type(text).__name__}")
    if not text.strip():
        raise ExprError("expected an expression, got an empty string")
    if len(text) > MAX_LENGTH:
        raise ExprError(f"expression longer than {MAX_LENGTH} characters")
    if "\x00" in text:
        raise ExprError("expression contains a NUL character")
    # ^ is power (as in the papers); Python's ^ (xor) binds more loosely than +, so it is
    # replaced before parsing, not mapped afterwards.  The language has no strings, so the
    # replacement cannot change the meaning of anything else.
    src = text.replace("^", "**")
    try:
        tree = ast.parse(src.strip(), mode="eval")
    except SyntaxError as exc:
        raise ExprError(f"could not parse expression {text!r}: {exc.msg}") from None
    except (ValueError, RecursionError, MemoryError, OverflowError) as exc:
        raise ExprError(f"could not parse expression {text!r}: {type(exc).__name__}") from None
    _depth_ok(tree)
    try:
        expr = _Builder(src.strip(), names).build(tree)
    except ExprError:
        raise
    except RecursionError:   # not reached with MAX_DEPTH; kept so that no traceback can escape
        raise ExprError(f"expression nested too deeply: {text!r}") from None
    except (ValueError, TypeError, ArithmeticError, AttributeError, NotImplementedError) as exc:
        # sympy refusing an operation, e.g. Min(1/0, 8): "The argument 'zoo' is not comparable"
        raise ExprError(f"expression is not finite or not real (a division by zero?): {text!r} "
                        f"({type(exc).__name__}: {exc})") from None
    if not isinstance(expr, sp.Expr):
        raise ExprError(f"expected an arithmetic expression, got {text!r}")
    if expr.has(sp.zoo, sp.oo, -sp.oo, sp.nan):
        raise ExprError(f"expression is not finite (a division by zero or log(0)?): {text!r}")
    if expr.has(sp.I):
        raise ExprError(f"expression is not real (the root of a negative number?): {text!r}")
    extra = {str(s) for s in expr.free_symbols} - set(names)
    if extra:
        raise ExprError(f"unknown symbol(s) {sorted(extra)} in {text!r}")
    return expr


# --- names of parameters ----------------------------------------------------------------------
# A parameter's name and symbol become identifiers: `const double mu = p[0];` in the emitted C,
# `mu = p[0]` in the Python mirror of it (derive/mirror.py), enum constants HB_<MODEL>_<NAME>.

C_KEYWORDS = frozenset("""
auto break case char const continue default do double else enum extern float for goto if inline
int long register restrict return short signed sizeof static struct switch typedef union unsigned
void volatile while _Alignas _Alignof _Atomic _Bool _Complex _Generic _Imaginary _Noreturn
_Static_assert _Thread_local alignas alignof bool constexpr false nullptr static_assert
thread_local true typeof typeof_unqual asm fortran
""".split())

_MATH_BASE = """
acos asin atan atan2 cos sin tan acosh asinh atanh cosh sinh tanh exp exp2 expm1 exp10 frexp
ilogb ldexp log log10 log1p log2 logb modf scalbn scalbln cbrt fabs hypot pow sqrt erf erfc
lgamma tgamma gamma ceil floor nearbyint rint lrint llrint round lround llround trunc fmod
remainder remquo copysign nan nextafter nexttoward nextup nextdown fdim fmax fmin fma j0 j1 jn
y0 y1 yn drem finite scalb significand sincos pow10 lgamma_r gamma_r roundeven fmaximum fminimum
fmaximum_num fminimum_num fmaximum_mag fminimum_mag fmaxmag fminmag canonicalize fromfp ufromfp
fromfpx ufromfpx llogb totalorder totalordermag getpayload setpayload setpayloadsig acospi asinpi
atanpi atan2pi cospi sinpi tanpi rsqrt compoundn pown powr rootn exp2m1 exp10m1 log2p1 log10p1
logp1 fadd fsub fmul fdiv ffma fsqrt dadd dsub dmul ddiv dfma dsqrt isinf isnan
""".split()
MATH_NAMES = frozenset(_MATH_BASE + [n + "f" for n in _MATH_BASE] + [n + "l" for n in _MATH_BASE]
                       + """
isfinite isnormal fpclassify signbit isgreater isgreaterequal isless islessequal islessgreater
isunordered iseqsig issignaling issubnormal iszero iscanonical INFINITY NAN HUGE_VAL HUGE_VALF
HUGE_VALL FP_NAN FP_INFINITE FP_ZERO FP_SUBNORMAL FP_NORMAL FP_FAST_FMA FP_ILOGB0 FP_ILOGBNAN
MATH_ERRNO MATH_ERREXCEPT math_errhandling float_t double_t signgam DOMAIN SING OVERFLOW
UNDERFLOW TLOSS PLOSS HUGE MAXFLOAT matherr exception
""".split())

# Names of the standard C library and the predefined macros of GCC/Clang in GNU modes that an
# emitted header or solver can see (<stddef.h>, <stdio.h> of the driver, <errno.h>, ...), and
# the rest of sympy's C99 reserved words (its printer would rename such a symbol, so that the
# declaration and its uses would disagree).
C_LIBRARY_NAMES = frozenset("""
NULL EOF errno assert offsetof size_t ptrdiff_t wchar_t max_align_t nullptr_t FILE stdin stdout
stderr printf fprintf sprintf snprintf puts fputs putchar fopen fclose fflush fread fwrite
malloc calloc realloc free abort exit atexit system getenv strlen strcmp strcpy memcpy memset
main EDOM ERANGE EILSEQ BUFSIZ RAND_MAX EXIT_SUCCESS EXIT_FAILURE CHAR_BIT INT_MAX DBL_MAX
DBL_MIN DBL_EPSILON unix linux i386 complex imaginary I entry
""".split())

# Identifiers the generator itself writes into the functions that declare parameters
# (derive/emit.py, derive/cprinter.py) or into the specialised solvers (derive/scene_rhs.py),
# and that the Python mirror binds (derive/mirror.py).
GENERATOR_NAMES = frozenset("""
L lam p r_ x v tau y dy vp F E dE el_ arg_ sn_ cs_ pd_ dpd_ pinf dpinf xk_ ix_ lhs_ rhs_ h q qp
c dc i g d out L_min L_max math _r
""".split())

# Names the expression language gives a meaning to, in any kind of expression.
LANGUAGE_NAMES = frozenset({"I1", "I2", "l1", "l2", "l3", "lam", "L", "pi", "E", "I", "oo", "nan",
                            "inf", "zoo", *FUNCTIONS})

_PLAIN = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
_GENERATED = re.compile(r"(?:t\d+|x\d+|f_\w*|hbs\w*|hb_\w*|HB_\w*|M_\w*|_\w*|\w*__\w*)\Z")
_BUILTINS = frozenset(dir(__import__("builtins")))


def identifier_problem(s: object) -> str | None:
    """Why `s` cannot be a parameter name or symbol, or None when it can."""
    if not isinstance(s, str):
        return f"expected a string, got {type(s).__name__}"
    if not _PLAIN.match(s) or len(s) > 32:
        return (f"expected a plain ASCII identifier (a letter, then letters, digits or '_', at "
                f"most 32 characters), got {s!r}")
    if s in LANGUAGE_NAMES:
        return f"{s!r} is a name of the expression language (variables, pi, E, functions)"
    if s in C_KEYWORDS or keyword.iskeyword(s) or keyword.issoftkeyword(s):
        return f"{s!r} is a C or Python keyword"
    if s in MATH_NAMES or s in C_LIBRARY_NAMES:
        return f"{s!r} is a name of <math.h> or of the C library"
    if s in GENERATOR_NAMES or _GENERATED.match(s):
        return f"{s!r} is a name the generated code uses itself"
    if s in _BUILTINS:
        return f"{s!r} is a Python built-in (the generated Python mirror would shadow it)"
    return None
