"""Spec files: one TOML file per constitutive model (see docs/models.md, "Writing a spec").

A spec names exactly one constitutive law:

    strain_energy     = "W(I1, I2)"          invariants of B = F Fᵀ
    stretch_energy    = "W(l1, l2, l3)"      principal stretches (Ogden-type laws)
    stress_difference = "D(lam)"             T_θθ − T_rr as a function of the hoop stretch λ = r/r_o

Every error raised here is a SpecError whose message names the file, the key and what was
expected, so a user can fix a spec without reading this code.
"""

from __future__ import annotations

import hashlib
import math
import os
import re
import stat
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp

from . import budget, expr
from .expr import FUNCTIONS, identifier_problem

LAW_KEYS = ("strain_energy", "stretch_energy", "stress_difference")
TOP_KEYS = {"name", "description", "reference", "linear_shear_modulus", "parameters", "oracle",
            "domain", "closed_form", *LAW_KEYS}
PARAM_KEYS = {"name", "symbol", "unit", "default", "range", "description"}
ORACLE_KEYS = {"E", "source"}
DOMAIN_KEYS = {"constraint"}

# Variables each kind of expression may use (besides the parameters).
LAW_VARIABLES = {
    "strain_energy": ("I1", "I2"),
    "stretch_energy": ("l1", "l2", "l3"),
    "stress_difference": ("lam",),
}
RESERVED = {"I1", "I2", "l1", "l2", "l3", "lam", "L", "pi", "E"}

_EXPR_CHARS = re.compile(r"^[A-Za-z0-9_+\-*/^().,\s<>=]*$")
_NAME = re.compile(r"^[a-z][a-z0-9_]*$")
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


class SpecError(ValueError):
    """A spec file is invalid.  str(e) is a complete message for a person."""


@dataclass(frozen=True)
class Parameter:
    name: str          # spec key, also the C parameter name
    symbol: sp.Symbol  # symbol used in expressions
    unit: str
    default: float
    lo: float
    hi: float
    description: str


@dataclass
class ModelSpec:
    path: Path
    name: str
    description: str
    reference: str
    law: str                  # one of LAW_KEYS
    law_expr: sp.Expr         # W(I1, I2), W(l1, l2, l3) or D(lam)
    parameters: list[Parameter]
    shear_modulus: sp.Expr    # linear shear modulus η in terms of the parameter symbols
    oracle: sp.Expr | None = None   # closed form E(L) to check against
    oracle_source: str = ""
    constraint: sp.Expr | None = None   # margin > 0 inside the domain, in I1, I2 and parameters
    constraint_text: str = ""
    sha256: str = ""
    text: str = field(default="", repr=False)
    # How E(L) is found (derive/elastic.py): None (key absent) = closed form only when the
    # integrand is a Laurent polynomial in the stretch; True = also ask sympy's integrate (no
    # time limit); False = always the verified quadrature.
    closed_form: bool | None = None

    @property
    def symbols(self) -> list[sp.Symbol]:
        return [p.symbol for p in self.parameters]

    def defaults(self) -> dict[sp.Symbol, float]:
        return {p.symbol: p.default for p in self.parameters}


def _err(path: Path, key: str, expected: str) -> SpecError:
    return SpecError(f"{path}: key '{key}': {expected}")


def _symbol(name: str) -> sp.Symbol:
    # All quantities of a spec are real; stretches and moduli are positive.
    return sp.Symbol(name, real=True)


def parse_expression(path: Path, key: str, text: object, allowed: dict[str, sp.Basic]) -> sp.Expr:
    """Parse `text` into a sympy expression using only the names in `allowed` and FUNCTIONS
    (derive/expr.py: a syntax tree checked against a whitelist, never evaluated as Python)."""
    if isinstance(text, str) and len(text) <= expr.MAX_LENGTH and (
            not _EXPR_CHARS.match(text) or any(t in text for t in ("__", "lambda", ";"))):
        raise _err(path, key, f"expression has characters other than names, numbers and "
                              f"+ - * / ^ ( ) , : {text!r}")
    try:
        return expr.parse(text, allowed)
    except expr.ExprError as exc:
        raise _err(path, key, str(exc)) from None


MAX_EXPONENT = expr.MAX_EXPONENT


def _number(path: Path, key: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise _err(path, key, f"expected a number, got {type(value).__name__} {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise _err(path, key, f"expected a finite number, got {value!r}")
    return v


def _string(path: Path, data: dict, key: str, required: bool = True) -> str:
    if key not in data:
        if required:
            raise _err(path, key, "missing; expected a string")
        return ""
    v = data[key]
    if not isinstance(v, str):
        raise _err(path, key, f"expected a string, got {type(v).__name__}")
    return v


def _parameters(path: Path, raw: object) -> list[Parameter]:
    if raw is None:
        return []
    if not isinstance(raw, list):
        raise _err(path, "parameters", "expected an array of tables ([[parameters]])")
    out: list[Parameter] = []
    seen: set[str] = set()
    for i, entry in enumerate(raw):
        where = f"parameters[{i}]"
        if not isinstance(entry, dict):
            raise _err(path, where, "expected a table with name, unit, default, range")
        for k in entry:
            if k not in PARAM_KEYS:
                raise _err(path, f"{where}.{k}", f"unknown key; expected one of {sorted(PARAM_KEYS)}")
        name = _string(path, entry, "name") if "name" in entry else None
        if name is None:
            raise _err(path, f"{where}.name", "missing; expected the parameter's name")
        if not _NAME.match(name) or name in RESERVED:
            raise _err(path, f"{where}.name", f"expected a lower-case identifier not in "
                                              f"{sorted(RESERVED)}, got {name!r}")
        why = identifier_problem(name)
        if why:
            raise _err(path, f"{where}.name", f"parameter name {name!r} becomes a C and Python "
                                              f"identifier in the generated code: {why}")
        symbol = entry.get("symbol", name)
        if not isinstance(symbol, str) or not _IDENT.fullmatch(symbol) or symbol in RESERVED \
                or symbol in FUNCTIONS:
            raise _err(path, f"{where}.symbol", f"expected an identifier not in {sorted(RESERVED)}, "
                                                f"got {symbol!r}")
        why = identifier_problem(symbol)
        if why:
            raise _err(path, f"{where}.symbol", f"symbol {symbol!r} of parameter '{name}' becomes a C "
                                                f"and Python identifier in the generated code: {why}")
        if "unit" not in entry:
            raise _err(path, f"{where}.unit", f"parameter '{name}' has no unit; expected an SI unit "
                                              f"string such as \"Pa\", or \"1\" if dimensionless")
        unit = entry["unit"]
        if not isinstance(unit, str) or not unit.strip():
            raise _err(path, f"{where}.unit", "expected a non-empty string such as \"Pa\" or \"1\"")
        if "default" not in entry:
            raise _err(path, f"{where}.default", "missing; expected a number")
        default = _number(path, f"{where}.default", entry["default"])
        rng = entry.get("range")
        if not (isinstance(rng, list) and len(rng) == 2):
            raise _err(path, f"{where}.range", "expected [min, max], two numbers")
        lo = _number(path, f"{where}.range", rng[0])
        hi = _number(path, f"{where}.range", rng[1])
        if not lo <= default <= hi:
            raise _err(path, f"{where}.default", f"default {default} outside range [{lo}, {hi}]")
        if name in seen or symbol in seen:
            raise _err(path, f"{where}.name", f"duplicate parameter name or symbol {name!r}")
        seen.update({name, symbol})
        desc = entry.get("description", "")
        if not isinstance(desc, str):
            raise _err(path, f"{where}.description", "expected a string")
        out.append(Parameter(name, _symbol(symbol), unit.strip(), default, lo, hi, desc))
    return out


MAX_SPEC_BYTES = 1 << 20   # a spec is a few hundred bytes; 1 MiB leaves room for comments
MAX_NESTING = 64           # tables, arrays and dotted keys


def read_spec_bytes(path: Path) -> bytes:
    """The bytes of a spec file, refusing directories and anything over MAX_SPEC_BYTES before
    it is read whole (`verify /dev/zero` would otherwise read until memory runs out)."""
    try:
        with open(path, "rb") as fp:
            st = os.fstat(fp.fileno())
            if stat.S_ISDIR(st.st_mode):
                raise SpecError(f"{path}: is a directory; expected a TOML spec file")
            if stat.S_ISREG(st.st_mode) and st.st_size > MAX_SPEC_BYTES:
                raise SpecError(f"{path}: file of {st.st_size} bytes is larger than the limit of "
                                f"{MAX_SPEC_BYTES} bytes (1 MiB) for a spec")
            raw = fp.read(MAX_SPEC_BYTES + 1)
    except IsADirectoryError:
        raise SpecError(f"{path}: is a directory; expected a TOML spec file") from None
    except OSError as exc:
        raise SpecError(f"{path}: cannot read spec file: {exc.strerror or exc}") from None
    if len(raw) > MAX_SPEC_BYTES:
        raise SpecError(f"{path}: larger than the limit of {MAX_SPEC_BYTES} bytes (1 MiB) for a spec")
    return raw


def toml_nesting(text: str) -> tuple[int, int]:
    """(deepest nesting, its line) of TOML text: open brackets and braces plus the dots of the
    current dotted key, outside strings and comments.  Iterative, so that a hostile file cannot
    exhaust the recursion of tomllib (or of this check) before it is refused."""
    depth = dots = best = 0
    best_line = line = 1
    i, n = 0, len(text)
    while i < n:
        ch = text[i]
        if ch == "\n":
            line += 1
            dots = 0
        elif ch == "#":
            j = text.find("\n", i)
            i = n if j < 0 else j
            continue
        elif ch in "\"'":
            q3 = text.startswith(ch * 3, i)
            delim = ch * 3 if q3 else ch
            j = i + len(delim)
            while j < n:
                if ch == '"' and text[j] == "\\":
                    j += 2
                    continue
                if text.startswith(delim, j):
                    break
                if text[j] == "\n":
                    if not q3:
                        break      # an unterminated string: tomllib reports it
                    line += 1
                j += 1
            i = j + len(delim)
            continue
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth = max(0, depth - 1)
        elif ch in "=,":
            dots = 0
        elif ch == ".":
            dots += 1
        if depth + dots > best:
            best, best_line = depth + dots, line
        i += 1
    return best, best_line


def load_spec(path: str | Path) -> ModelSpec:
    """Read and validate one spec file."""
    path = Path(path)
    raw = read_spec_bytes(path)
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise SpecError(f"{path}: not a UTF-8 text file; expected a TOML spec") from None
    depth, line = toml_nesting(text)
    if depth > MAX_NESTING:
        raise SpecError(f"{path}:{line}: tables, arrays or dotted keys nested deeper than "
                        f"{MAX_NESTING} levels; expected a flat spec (see docs/models.md)")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SpecError(f"{path}: TOML syntax error: {exc}") from None
    except RecursionError:  # not reached below MAX_NESTING; no traceback may reach a user
        raise SpecError(f"{path}: nested too deeply to parse") from None
    for k in data:
        if k not in TOP_KEYS:
            raise _err(path, k, f"unknown key; expected one of {sorted(TOP_KEYS)}")
    name = _string(path, data, "name")
    if not _NAME.match(name) or len(name) > 48:
        raise _err(path, "name", f"expected a lower-case identifier such as \"neo_hookean\", got {name!r}")
    description = _string(path, data, "description")
    reference = _string(path, data, "reference")
    params = _parameters(path, data.get("parameters"))
    if len(params) > 8:
        raise _err(path, "parameters", "at most 8 parameters (HB_MODEL_MAX_PARAMS)")
    psyms: dict[str, sp.Basic] = {str(p.symbol): p.symbol for p in params}
    psyms.update({p.name: p.symbol for p in params})

    laws = [k for k in LAW_KEYS if k in data]
    if len(laws) != 1:
        raise _err(path, "/".join(LAW_KEYS), f"expected exactly one constitutive law, found "
                                             f"{len(laws)} ({', '.join(laws) or 'none'})")
    law = laws[0]
    variables = {v: _symbol(v) for v in LAW_VARIABLES[law]}
    law_expr = parse_expression(path, law, data[law], {**psyms, **variables})
    try:
        budget.check_law(law_expr, set(variables.values()))
    except budget.BudgetError as exc:
        raise _err(path, law, f"{exc}: {data[law]!r}") from None

    if "linear_shear_modulus" not in data:
        raise _err(path, "linear_shear_modulus", "missing; expected an expression of the parameters "
                                                 "giving the linear shear modulus η (\"0\" if none)")
    eta = parse_expression(path, "linear_shear_modulus", data["linear_shear_modulus"], psyms)

    oracle, oracle_source = None, ""
    if "oracle" in data:
        o = data["oracle"]
        if not isinstance(o, dict):
            raise _err(path, "oracle", "expected a table with keys E and source")
        for k in o:
            if k not in ORACLE_KEYS:
                raise _err(path, f"oracle.{k}", f"unknown key; expected one of {sorted(ORACLE_KEYS)}")
        oracle = parse_expression(path, "oracle.E", o.get("E"), {**psyms, "L": _symbol("L")})
        oracle_source = _string(path, o, "source")

    closed_form = data.get("closed_form")
    if closed_form is not None and not isinstance(closed_form, bool):
        raise _err(path, "closed_form", f"expected true or false, got {closed_form!r}")

    constraint, ctext = None, ""
    if "domain" in data:
        d = data["domain"]
        if not isinstance(d, dict):
            raise _err(path, "domain", "expected a table with key constraint")
        for k in d:
            if k not in DOMAIN_KEYS:
                raise _err(path, f"domain.{k}", f"unknown key; expected one of {sorted(DOMAIN_KEYS)}")
        ctext = _string(path, d, "constraint")
        m = re.fullmatch(r"\s*(.+?)\s*(<|>)\s*(.+?)\s*", ctext)
        if not m:
            raise _err(path, "domain.constraint", f"expected 'A < B' or 'A > B', got {ctext!r}")
        inv = {"I1": _symbol("I1"), "I2": _symbol("I2")}
        a = parse_expression(path, "domain.constraint", m.group(1), {**psyms, **inv})
        b = parse_expression(path, "domain.constraint", m.group(3), {**psyms, **inv})
        constraint = (b - a) if m.group(2) == "<" else (a - b)

    return ModelSpec(path=path, name=name, description=description, reference=reference, law=law,
                     law_expr=law_expr, parameters=params, shear_modulus=eta, oracle=oracle,
                     oracle_source=oracle_source, constraint=constraint, constraint_text=ctext,
                     sha256=hashlib.sha256(raw).hexdigest(), text=text, closed_form=closed_form)
