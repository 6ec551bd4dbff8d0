"""python3 -m derive — command line of the derivation pipeline.

    python3 -m derive verify SPEC.toml [--set NAME=VALUE ...] [--json]
        run the derivation and every check on one spec, print a report (or one JSON object),
        exit 1 on failure.
    python3 -m derive generate --out DIR --table NAME --registry FILE [--reference DIR]
                               [--docs FILE] [--manifest FILE] [--reserve NAME ...] SPEC_OR_DIR ...
        derive, verify and emit C for the given specs (a directory means its *.toml files).
    python3 -m derive list SPEC_OR_DIR ...
        print model names, one per line.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import hashlib
import json
import math
import os
import sys
from pathlib import Path

from .budget import BudgetError
from .cescape import c_comment_text
from .elastic import derive_elastic
from .emit import Built, emit_header, emit_registry, reference_csv, write_if_changed
from .mechanics import derive_mechanics
from .spec import SpecError, load_spec
from .verify import verify


def spec_files(items: list[str]) -> list[Path]:
    out: list[Path] = []
    for it in items:
        p = Path(it)
        if p.is_dir():
            out += sorted(p.glob("*.toml"))
        elif p.exists():
            out.append(p)
        else:
            raise SpecError(f"{p}: no such spec file or directory")
    return sorted(out, key=lambda q: q.name)


def rel_to(path: Path, root: Path | None) -> str:
    if root is not None:
        try:
            return path.resolve().relative_to(root.resolve()).as_posix()
        except ValueError:
            pass
    return path.as_posix()


def build_one(path: Path, root: Path | None, params: dict | None = None) -> Built:
    spec = load_spec(path)
    try:
        return _build(spec, path, root, params)
    except BudgetError as exc:
        raise SpecError(f"{path}: key '{spec.law}': {exc}, for the law {spec.law} = "
                        f"{spec.law_expr}") from None


def _build(spec, path: Path, root: Path | None, params: dict | None) -> Built:
    values = None
    if params:
        names = {p.name: p for p in spec.parameters}
        for k in params:
            if k not in names:
                raise SpecError(f"{path}: --set {k}: unknown parameter; expected one of {sorted(names)}")
        for i, p in enumerate(spec.parameters):
            v = params.get(p.name, p.default)
            if not (math.isfinite(v) and p.lo <= v <= p.hi):
                raise SpecError(f"{path}: --set {p.name}={v!r}: expected a finite number in the "
                                f"range [{p.lo!r}, {p.hi!r}] of parameters[{i}] ('{p.name}')")
        values = [params.get(p.name, p.default) for p in spec.parameters]
    mech = derive_mechanics(spec)
    term = derive_elastic(spec, mech)
    report = verify(spec, mech, term, values)
    bad = [c for c in report.checks if c.name.startswith("closed form vs mpmath") and not c.passed]
    if term.method == "closed_form" and bad and not term.E_rational:
        # sympy's integrate can return a wrong antiderivative (seen for Gent with a numeric Jm):
        # never emit it; fall back to the quadrature, which is verified on its own.
        term = derive_elastic(spec, mech, allow_closed_form=False)
        term.note = f"sympy's antiderivative disagreed with mpmath quadrature ({bad[0].value})"
        report = verify(spec, mech, term, values)
    return Built(spec, mech, term, report, rel_to(path, root))


def print_report(b: Built, out=sys.stdout) -> None:
    r = b.report
    print(f"model {b.spec.name}  ({b.spec_rel})", file=out)
    print(f"  law     {b.spec.law}: {b.spec.law_expr}", file=out)
    print(f"  method  {b.term.method}{' (' + b.term.note + ')' if b.term.note else ''}", file=out)
    print(f"  domain  L in ({r.domain[0]:.6g}, {r.domain[1]:.6g})", file=out)
    if b.term.E is not None:
        print(f"  E(L)    {b.term.E}", file=out)
    for c in r.checks:
        print(f"  {'PASS' if c.passed else 'FAIL'}  {c.name}: {c.value}", file=out)
        if c.detail and not c.passed:
            print(f"        {c.detail}", file=out)
    print(f"  {'OK' if r.passed else 'FAILED'}: {sum(c.passed for c in r.checks)}/{len(r.checks)} checks passed", file=out)


def report_json(b: Built) -> dict:
    """The report of print_report as data (`verify --json`, the Python package's verify_spec)."""
    r = b.report
    return {"model": b.spec.name, "spec": str(b.spec_rel), "law": b.spec.law,
            "law_expr": str(b.spec.law_expr), "method": b.term.method, "method_note": b.term.note or "",
            "domain": [r.domain[0], r.domain[1] if math.isfinite(r.domain[1]) else None],
            "E": str(b.term.E) if b.term.E is not None else None,
            "checks": [{"name": c.name, "passed": c.passed, "value": str(c.value), "detail": c.detail}
                       for c in r.checks],
            "passed": r.passed}


def cmd_verify(args) -> int:
    params = {}
    for kv in args.set or []:
        k, _, v = kv.partition("=")
        try:
            params[k] = float(v)
        except (ValueError, OverflowError):
            print(f"derive verify: --set {kv}: expected NAME=NUMBER", file=sys.stderr)
            return 2
    try:
        b = build_one(Path(args.spec), Path.cwd(), params)
    except SpecError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except Exception as exc:  # a law the pipeline cannot handle must still get a clean message
        print(f"error: {args.spec}: derivation failed: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 2
    if args.json:
        json.dump(report_json(b), sys.stdout, indent=1)
        print()
    else:
        print_report(b)
    return 0 if b.report.passed else 1


def _build_task(args):
    path, root = args
    try:
        return build_one(Path(path), Path(root) if root else None), None
    except SpecError as exc:
        return None, str(exc)
    except Exception as exc:  # a generator bug must still name the spec
        return None, f"{path}: derivation failed: {type(exc).__name__}: {exc}"


class _DeriveCache:
    """Verified derivations kept in the build tree, one file per spec, keyed by the sha256 of the
    spec's bytes, its path as written into banners, every generator file and the sympy/mpmath
    versions: a build re-derives only the specs whose key changed (a touched, unedited spec is
    a hash away from its cached result).  Entries of specs no longer given are removed."""

    def __init__(self, folder: Path, root: Path | None):
        import mpmath
        import pickle
        import sympy
        self.folder, self.root, self.pickle = folder, root, pickle
        h = hashlib.sha256(f"{sys.version} sympy {sympy.__version__} mpmath {mpmath.__version__}".encode())
        for f in sorted(Path(__file__).resolve().parent.glob("*.py")):
            h.update(f.name.encode() + b"\0" + f.read_bytes())
        self.generator = h.hexdigest()

    def path(self, spec: Path) -> Path:
        h = hashlib.sha256(self.generator.encode())
        h.update(rel_to(spec, self.root).encode() + b"\0" + spec.read_bytes())
        return self.folder / f"{spec.stem}-{h.hexdigest()[:32]}.pickle"

    def load(self, spec: Path):
        try:
            with open(self.path(spec), "rb") as fh:
                return self.pickle.load(fh), None
        except Exception:  # absent, truncated or from another Python: derive it again
            return None

    def store(self, files: list[Path], results) -> None:
        self.folder.mkdir(parents=True, exist_ok=True)
        keep = set()
        for f, (b, err) in zip(files, results):
            p = self.path(f)
            keep.add(p.name)
            if b is not None and b.report.passed and not p.exists():
                tmp = p.with_suffix(".tmp")
                tmp.write_bytes(self.pickle.dumps(b))
                os.replace(tmp, p)
        for old in self.folder.glob("*.pickle"):
            if old.name not in keep:
                old.unlink()


def cmd_generate(args) -> int:
    root = Path(args.root) if args.root else None
    try:
        files = spec_files(args.specs)
    except SpecError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    jobs = int(os.environ.get("HB_DERIVE_JOBS", "0")) or (os.cpu_count() or 1)
    tasks = [(str(f), str(root) if root else "") for f in files]
    cache = _DeriveCache(Path(args.cache), root) if args.cache else None
    results = [cache.load(f) if cache else None for f in files]
    todo = [t for t, r in zip(tasks, results) if r is None]
    if jobs > 1 and len(todo) > 1:
        with concurrent.futures.ProcessPoolExecutor(max_workers=min(jobs, len(todo))) as ex:
            fresh = iter(list(ex.map(_build_task, todo)))
    else:
        fresh = iter([_build_task(t) for t in todo])
    cached = {i for i, r in enumerate(results) if r is not None}
    results = [r if r is not None else next(fresh) for r in results]
    if cache:
        cache.store(files, results)
    errors = [e for _, e in results if e]
    builts = [b for b, _ in results if b is not None]
    names: dict[str, str] = {}
    for b in builts:
        if b.spec.name in names or b.spec.name in (args.reserve or []):
            errors.append(f"{b.spec_rel}: key 'name': model name '{b.spec.name}' is already used"
                          f"{' by ' + names[b.spec.name] if b.spec.name in names else ' by a shipped model'}")
        names[b.spec.name] = b.spec_rel
    for b in builts:
        if not b.report.passed:
            failed = [c for c in b.report.checks if not c.passed]
            errors.append(f"{b.spec_rel}: model '{b.spec.name}' failed verification: " +
                          "; ".join(f"{c.name}: {c.value}" + (f" ({c.detail})" if c.detail else "")
                                    for c in failed))
    if errors:
        for e in errors:
            print(f"error: {e}", file=sys.stderr)
        print("derive: no model emitted (fix the spec; `hyperbubble verify SPEC.toml` shows every check)",
              file=sys.stderr)
        return 1
    out = Path(args.out)
    builts.sort(key=lambda b: b.spec.name)
    written = []
    for b in builts:
        p = out / f"hb_model_{b.spec.name}.h"
        write_if_changed(p, emit_header(b))
        written.append(p)
    reg = Path(args.registry)
    write_if_changed(reg, emit_registry(builts, args.table, f"Registry table {args.table}."))
    written.append(reg)
    if args.reference:
        for b in builts:
            p = Path(args.reference) / f"{b.spec.name}.csv"
            write_if_changed(p, reference_csv(b))
            written.append(p)
    if args.docs:
        from .docs import models_markdown
        write_if_changed(Path(args.docs), models_markdown(builts))
    if args.manifest:
        import sympy
        lines = ["# GENERATED FILE - DO NOT EDIT. Inputs of the files in generated/.",
                 f"generator hyperbubble-derive {__import__('derive').__version__}",
                 f"sympy {sympy.__version__}"]
        for b in builts:
            lines.append(f"spec {c_comment_text(b.spec_rel)} sha256 {b.spec.sha256}")
        write_if_changed(Path(args.manifest), "\n".join(lines) + "\n")
    reused = {id(results[i][0]) for i in cached}
    for b in builts:
        r = b.report
        if id(b) in reused:
            print(f"derive: {b.spec.name:14s} unchanged   (spec and generator as cached; not re-derived)")
            continue
        print(f"derive: {b.spec.name:14s} {b.term.method:11s} max err E {r.max_err_E:.1e}, dE/dL {r.max_err_dE:.1e}")
    if args.stamp:
        write_if_changed(Path(args.stamp), hashlib.sha256("".join(sorted(str(w) for w in written)).encode()).hexdigest() + "\n")
        Path(args.stamp).touch()
    return 0


def cmd_list(args) -> int:
    for f in spec_files(args.specs):
        print(load_spec(f).name)
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m derive", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    v = sub.add_parser("verify", help="derive and check one spec file; print a report")
    v.add_argument("spec")
    v.add_argument("--set", action="append", metavar="NAME=VALUE", help="parameter value for the numerical checks")
    v.add_argument("--json", action="store_true", help="print the report as one JSON object")
    g = sub.add_parser("generate", help="derive, verify and emit C")
    g.add_argument("specs", nargs="*")
    g.add_argument("--out", required=True)
    g.add_argument("--table", required=True)
    g.add_argument("--registry", required=True)
    g.add_argument("--reference")
    g.add_argument("--docs")
    g.add_argument("--manifest")
    g.add_argument("--root")
    g.add_argument("--stamp")
    g.add_argument("--cache", help="folder of cached derivations: re-derive only specs that changed")
    g.add_argument("--reserve", action="append")
    li = sub.add_parser("list", help="list model names")
    li.add_argument("specs", nargs="+")
    args = ap.parse_args(argv)
    try:
        return {"verify": cmd_verify, "generate": cmd_generate, "list": cmd_list}[args.cmd](args)
    except SpecError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
