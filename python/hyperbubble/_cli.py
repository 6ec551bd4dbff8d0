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


def _free_arg(item):
    """One --free argument from 'key', ('key', init) or ('key', init, lo, hi)."""
    if isinstance(item, str):
        key, rest = item, ()
    elif isinstance(item, (tuple, list)) and item and isinstance(item[0], str) and \
            len(item) in (2, 4):
        key, rest = item[0], tuple(item[1:])
    else:
        raise TypeError(f"free: expected 'key', ('key', init) or ('key', init, lo, hi), got {item!r}")
    if not key or any(c in key for c in "=: \t\n"):
        raise ValueError(f"free: not a scene key: {key!r}")
    nums = []
    for v in rest:
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
            raise TypeError(f"free['{key}']: expected numbers, got {v!r}")
        if not math.isfinite(float(v)):
            raise ValueError(f"free['{key}']: expected finite numbers, got {v!r}")
        nums.append(repr(float(v)))
    if not nums:
        return key
    return f"{key}={nums[0]}" + (f":{nums[1]}:{nums[2]}" if len(nums) == 3 else "")


def _frames_path(data, path):
    """The CSV path of one experiment's frames: data itself, or (t, R[, sigma]) written to path."""
    if isinstance(data, (str, os.PathLike)):
        return os.fspath(data)
    if isinstance(data, (tuple, list)) and len(data) in (2, 3):
        cols = []
        for name, col in zip(("t", "R", "sigma"), data):
            a = np.asarray(col, dtype=float)
            if a.ndim != 1:
                raise ValueError(f"data: {name} must be a 1-d array, got shape {a.shape}")
            cols.append(a)
        if len({len(c) for c in cols}) != 1:
            raise ValueError("data: t, R (and sigma) must have the same length")
        with open(path, "w", encoding="utf-8") as f:
            f.write("t_s,R_m" + (",sigma_m" if len(cols) == 3 else "") + "\n")
            for row in zip(*cols):
                f.write(",".join(repr(float(v)) for v in row) + "\n")
        return path
    raise TypeError("data: expected a CSV path or a (t, R[, sigma]) tuple of arrays, or a list "
                    "of them (several experiments)")


def fit(scene, data, free=None, *, models=None, window=None, starts=None, jacobian="auto",
        plot=None, timeout=None):
    """Fit free scene keys to a measured radius history with `hyperbubble fit` (docs/fitting.md).

    data: the path of a CSV with columns t_s, R_m[, sigma_m], or a (t, R) or (t, R, sigma)
    tuple of 1-d arrays (written to a temporary CSV); or, for several experiments on the same
    material (a repeated --data), a list of them, each optionally paired with its own Scene
    for its fixed values: [path, (t, R), (path, scene2), ...] (docs/fitting.md, "Several
    experiments").  free: a list of 'key', ('key', init) or ('key', init, lo, hi).
    window: (t0, t1).  starts: the number of starts.  jacobian: 'auto' (forward
    sensitivities where every key has one, else fd), 'fd' or 'analytic'.
    models: a list of model names (`--models`, one experiment: each candidate fitted with its
    own parameters free plus `free`, ranked by AIC and BIC; the report is the best model's by
    BIC with "models", "best_aic", "best_bic").
    plot: a path for the fit plot.  Returns the JSON report as a dict (status, parameters
    {key: {value, stderr, ci95}}, correlation, chi2, aic, bic, ...); a failed fit comes back
    with its status, bad input raises ValueError/TypeError (SceneError for the scene)."""
    if not isinstance(scene, Scene):
        raise TypeError(f"scene: expected a hyperbubble.Scene, got {type(scene).__name__}")
    if free is None:
        free = []
    if isinstance(free, (str, tuple)):
        free = [free]
    if not isinstance(free, list) or (not free and models is None):
        raise TypeError("free: expected a non-empty list of keys")
    fargs = []
    if models is not None:
        if isinstance(models, str):
            models = [models]
        if (not isinstance(models, (list, tuple)) or not models
                or not all(isinstance(m, str) and m and "," not in m for m in models)):
            raise TypeError("models: expected a non-empty list of model names")
        fargs += ["--models", ",".join(models)]
    for item in free:
        fargs += ["--free", _free_arg(item)]
    if jacobian not in ("fd", "analytic", "auto"):
        raise ValueError(f"jacobian: expected 'auto', 'fd' or 'analytic', got {jacobian!r}")
    multi = isinstance(data, list) and any(isinstance(x, (str, os.PathLike, tuple)) for x in data)
    with tempfile.TemporaryDirectory(prefix="hyperbubble-fit-") as tmp:
        dargs = []
        own = False
        for e, item in enumerate(data if multi else [data]):
            escene = None
            if multi and isinstance(item, tuple) and len(item) == 2 and isinstance(item[1], Scene):
                item, escene = item
            name = f"frames{e}.csv" if multi else "frames.csv"
            dpath = _frames_path(item, os.path.join(tmp, name))
            if escene is not None:
                own = True
                spath = os.path.join(tmp, f"scene{e}.toml")
                with open(spath, "w", encoding="utf-8") as f:
                    f.write(escene.to_toml())
                dpath += ":" + spath
            dargs += ["--data", dpath]
        if own:  # the main scene's overrides would apply to every experiment's scene: none
            sargs = [os.path.join(tmp, "scene.toml")]
            with open(sargs[0], "w", encoding="utf-8") as f:
                f.write(scene.to_toml())
        else:
            sargs = _scene_file(scene, tmp)
        out = os.path.join(tmp, "fit.json")
        args = ["fit", *sargs, *dargs, *fargs, "-o", out,
                "--jacobian", jacobian]
        if window is not None:
            if not (isinstance(window, (tuple, list)) and len(window) == 2):
                raise TypeError("window: expected (t0, t1)")
            args += ["--window", f"{float(window[0])!r}:{float(window[1])!r}"]
        if starts is not None:
            if isinstance(starts, bool) or not isinstance(starts, numbers.Integral) or starts < 1:
                raise ValueError(f"starts: expected a positive integer, got {starts!r}")
            args += ["--starts", str(int(starts))]
        if plot is not None:
            args += ["--plot", os.fspath(plot)]
        proc = _run_cli(args, timeout)
        if proc.returncode in (0, 1) and os.path.exists(out):
            with open(out, encoding="utf-8") as f:
                return json.load(f)
    msg = _message(proc)
    if proc.returncode == 2 and ": key '" in msg:
        raise SceneError(msg.removeprefix("hyperbubble fit: "))
    if proc.returncode == 2:
        raise ValueError(msg.removeprefix("hyperbubble fit: "))
    raise CommandError(msg)
