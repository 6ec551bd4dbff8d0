"""hb.sweep, hb.verify_spec, hb.fit: the `hyperbubble` program's subcommands, run without a
shell (argv only), so that a sweep uses the same compiled kernels, cache, journal and CSV as
the command line."""
import csv
import json
import math
import numbers
import os
import subprocess
import tempfile

import numpy as np

from . import _paths, _toml
from ._scene import Scene, SceneError


class SpecError(ValueError):
    """An invalid model spec; str(e) is the derivation's message."""


class CommandError(RuntimeError):
    """The `hyperbubble` program failed; str(e) holds its message."""


def cli_path():
    return os.environ.get("HB_CLI") or _paths.CLI


def _env():
    # the CLI puts its own derive/ first on PYTHONPATH (src/cli/cli_tools.c), whatever ours holds
    return dict(os.environ)


def _run_cli(args, timeout=None):
    try:
        return subprocess.run([cli_path(), *args], capture_output=True, text=True,
                              timeout=timeout, stdin=subprocess.DEVNULL, env=_env())
    except OSError as exc:
        raise CommandError(f"cannot run {cli_path()}: {exc}") from None


def _message(proc):
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    return "\n".join(lines) if lines else f"exit status {proc.returncode}"


def _scene_file(scene, tmp):
    """A scene file and --set arguments that reproduce `scene` for the CLI."""
    if scene.path is not None:
        args = [scene.path]
        for a in scene.overrides:
            args += ["--set", a]
        return args
    p = os.path.join(tmp, "scene.toml")
    with open(p, "w", encoding="utf-8") as f:
        f.write(scene.to_toml())
    return [p]


def _vary_arg(key, values):
    if not isinstance(key, str) or not key:
        raise TypeError(f"vary: keys must be scene keys (str), got {key!r}")
    if isinstance(values, np.ndarray) and values.ndim != 1:
        raise ValueError(f"vary['{key}']: expected a 1-d array of values, got shape {values.shape}")
    if isinstance(values, (str, bytes)) or not hasattr(values, "__len__"):
        raise TypeError(f"vary['{key}']: expected a sequence of values, got "
                        f"{type(values).__name__}")
    if len(values) == 0:
        raise ValueError(f"vary['{key}']: must not be empty")
    out = []
    for i, v in enumerate(values):
        if isinstance(v, (bool, np.bool_)):
            raise TypeError(f"vary['{key}'][{i}]: expected a number or a word, got bool")
        if isinstance(v, numbers.Real):
            if not math.isfinite(float(v)):
                raise ValueError(f"vary['{key}'][{i}]: expected a finite number, got {v!r}")
            out.append(_toml.value(v, key))
        elif isinstance(v, str) and v and all(c.isalnum() or c in "_-" for c in v):
            out.append(v)  # a bare word (forcing.type=step,harmonic)
        else:
            raise TypeError(f"vary['{key}'][{i}]: expected a number or a bare word, got {v!r}")
    return f"{key}={','.join(out)}", len(out)


class Sweep:
    """The outcome of hb.sweep: `values` is an ndarray shaped like the grid (one axis per
    varied key, in the order given; the last varies fastest) for the first measure, `measures`
    maps every measure's CSV column to such an array, `axes` lists (key, values), `status` and
    `message` are per-point arrays, `frame` a pandas DataFrame of the CSV (None without pandas).
    np.asarray(sweep) is `values`."""

    def __init__(self, axes, measures, status, message, frame, returncode, stderr):
        self.axes = axes
        self.measures = measures
        self.values = next(iter(measures.values()))
        self.status = status
        self.message = message
        self.frame = frame
        self.returncode = returncode
        self.stderr = stderr

    @property
    def shape(self):
        return self.values.shape

    def __array__(self, dtype=None, copy=None):
        return self.values if dtype is None else self.values.astype(dtype)

    def __repr__(self):
        return f"<hyperbubble.Sweep {'x'.join(map(str, self.shape))}: {list(self.measures)}>"


def sweep(scene, vary, measure="amplitude", *, jobs=None, kernel="auto", timeout=None):
    """Solve `scene` on the grid `vary` = {key: values, ...} with `hyperbubble sweep` (same
    kernels, cache and CSV as the command line).  measure: a name or a list of names
    (`hyperbubble sweep --help`).  jobs: threads (-j).  kernel: "auto", "compiled" or
    "generic".  Points that fail are NaN in the arrays with their status and message; bad
    arguments raise TypeError/ValueError, a bad scene SceneError, other failures CommandError.
    """
    if not isinstance(scene, Scene):
        raise TypeError(f"scene: expected a hyperbubble.Scene, got {type(scene).__name__}")
    if not isinstance(vary, dict) or not vary:
        raise TypeError("vary: expected a non-empty dict {scene key: values}")
    measures = [measure] if isinstance(measure, str) else measure
    if not isinstance(measures, (list, tuple)) or not measures or \
            not all(isinstance(m, str) and m for m in measures):
        raise TypeError("measure: expected a measure name or a list of names")
    if kernel not in ("auto", "compiled", "generic"):
        raise ValueError(f"kernel: expected 'auto', 'compiled' or 'generic', got {kernel!r}")
    if jobs is not None and (isinstance(jobs, bool) or not isinstance(jobs, numbers.Integral)
                             or jobs < 1):
        raise ValueError(f"jobs: expected a positive integer, got {jobs!r}")
    shape, vargs = [], []
    for k, v in vary.items():
        a, n = _vary_arg(k, v)
        vargs += ["--vary", a]
        shape.append(n)
    with tempfile.TemporaryDirectory(prefix="hyperbubble-sweep-") as tmp:
        out = os.path.join(tmp, "map.csv")
        args = ["sweep", *_scene_file(scene, tmp), *vargs, "-o", out, "--quiet",
                "--kernel", kernel]
        for m in measures:
            args += ["--measure", m]
        if jobs is not None:
            args += ["-j", str(int(jobs))]
        proc = _run_cli(args, timeout)
        if proc.returncode not in (0, 1) or not os.path.exists(out):
            msg = _message(proc)
            if proc.returncode == 2 and (": key '" in msg or "--set" in msg):
                raise SceneError(msg.removeprefix("hyperbubble sweep: "))
            if proc.returncode == 2:
                raise ValueError(msg.removeprefix("hyperbubble sweep: "))
            raise CommandError(msg)
        with open(out, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
        frame = None
        try:
            import pandas
            frame = pandas.read_csv(out, keep_default_na=False, na_values=[""])
        except ImportError:
            pass
    head, body = rows[0], rows[1:]
    nk = len(vary)
    mcols = head[1 + nk:len(head) - 2]
    npts = int(np.prod(shape))
    if len(body) != npts:
        raise CommandError(f"sweep wrote {len(body)} rows for {npts} points")
    body.sort(key=lambda r: int(r[0]))
    res = {}
    for j, name in enumerate(mcols):
        col = np.array([float(r[1 + nk + j]) if r[1 + nk + j] != "" else np.nan for r in body])
        res[name] = col.reshape(shape)
    axes = []
    for i, k in enumerate(vary):
        vals = np.asarray(vary[k])
        axes.append((k, vals))
    status = np.array([r[-2] for r in body], dtype=object).reshape(shape)
    message = np.array([r[-1] for r in body], dtype=object).reshape(shape)
    return Sweep(axes, res, status, message, frame, proc.returncode, proc.stderr)


def verify_spec(path, **params):
    """Derive and check one model spec (`hyperbubble verify SPEC --json`) without building
    anything; parameters for the numerical checks by keyword.  Returns the report as a dict
    (model, law, method, domain, E, checks: [{name, passed, value, detail}], passed).  An
    invalid spec raises SpecError with the derivation's message."""
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path: expected a str or os.PathLike, got {type(path).__name__}")
    args = ["verify", os.fspath(path), "--json"]
    for k, v in params.items():
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
            raise TypeError(f"{k}: expected a number, got {type(v).__name__}")
        args += ["--set", f"{k}={float(v)!r}"]
    proc = _run_cli(args)
    if proc.returncode in (0, 1):
        try:
            return json.loads(proc.stdout)
        except ValueError:
            pass
    msg = _message(proc)
    if proc.returncode == 2:
        raise SpecError(msg.removeprefix("error: "))
    raise CommandError(msg)


def fit(*args, **kwargs):
    """Binding point for `hyperbubble fit` (fitting model parameters to measured R(t)).

    The command does not exist in this version of the CLI; once it does, this function runs
    it like sweep runs `hyperbubble sweep` and returns its JSON report as a dict."""
    proc = _run_cli(["fit", "--help"])
    if proc.returncode != 0:
        raise NotImplementedError("hyperbubble.fit: this hyperbubble has no `fit` command yet")
    raise NotImplementedError("hyperbubble.fit: the binding for `hyperbubble fit` is not "
                              "written yet (see `hyperbubble fit --help`)")
