"""A small TOML writer for scene dictionaries (tomllib reads; nothing in the stdlib writes).

Values: bool, int, float (inf and nan as TOML spells them), str, lists of these, dicts
(tables; inside lists, inline tables), numpy scalars and 1-d arrays.  Anything else is a
TypeError naming the key.
"""
import json
import math
import numbers
import re

import numpy as np

_BARE = re.compile(r"^[A-Za-z0-9_-]+$")


def key(k):
    return k if _BARE.match(k) else string(k)


def string(s):
    # JSON's escapes are TOML's, except that TOML has no surrogate pairs and forbids DEL
    out = json.dumps(s, ensure_ascii=False)
    return out.replace("\x7f", "\\u007F")


def value(v, where):
    """The TOML literal of v; `where` names it in errors ("medium.density")."""
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        x = float(v)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return repr(x)
    if isinstance(v, str):
        return string(v)
    if isinstance(v, np.ndarray):
        if v.ndim != 1:
            raise ValueError(f"{where}: expected a 1-d array, got shape {v.shape}")
        v = v.tolist()
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(value(x, f"{where}[{i}]") for i, x in enumerate(v)) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{key(_k(k, where))} = {value(x, f'{where}.{k}')}"
                               for k, x in v.items()) + "}"
    raise TypeError(f"{where}: expected a bool, number, string, list or table, "
                    f"got {type(v).__name__}")


def _k(k, where):
    if not isinstance(k, str):
        raise TypeError(f"{where}: table keys must be strings, got {type(k).__name__} {k!r}")
    return k


def dumps(d):
    """TOML text for the dict d (scalars of a table first, then its sub-tables)."""
    if not isinstance(d, dict):
        raise TypeError(f"scene: expected a dict, got {type(d).__name__}")
    lines = []
    _table(d, [], lines)
    return "\n".join(lines) + "\n"


def _table(d, path, lines):
    where = ".".join(path) if path else "<top level>"
    subs = []
    for k, v in d.items():
        _k(k, where)
        if isinstance(v, dict):
            subs.append((k, v))
        else:
            lines.append(f"{key(k)} = {value(v, '.'.join(path + [k]))}")
    for k, v in subs:
        p = path + [k]
        lines.append("")
        lines.append("[" + ".".join(key(x) for x in p) + "]")
        _table(v, p, lines)
