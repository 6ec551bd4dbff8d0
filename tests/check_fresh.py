"""derive.fresh: generated/ (and docs/models.md) must equal what derive/ makes now.

Usage: check_fresh.py BUILD_DERIVED_SHIPPED SOURCE_ROOT [--cc C_COMPILER] [--regenerate]

--regenerate first derives the shipped models into BUILD_DERIVED_SHIPPED with this interpreter
(the test derive.fresh_other_sympy runs it with a Python whose sympy differs from HB_PYTHON's).

With the sympy that generated/MANIFEST records (Debian 12's python3-sympy), every file must be
byte-identical.  With another sympy the printed expressions may legitimately differ (CSE order,
factoring), so instead the committed and the regenerated model headers are compiled into two
small programs and their E(L) and dE/dL compared at verify.py's stretches with the parameters at
their defaults (see TOL); the registry and MANIFEST must still agree outside their banners.
Exit 0 fresh or equivalent, 1 stale or not equivalent (prints what differs and the update
command), 2 usage or tool error.
"""
import difflib
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import sympy

# Not outputs of `derive generate`: derive/tableaux.py writes the first (rk.tableaux_fresh checks
# it), derive/scene_sens.py the second (fit.km_sens_fresh checks it), derive/scene_thermal_jac.py
# the third (thermal.jac_fresh checks it).
NOT_FROM_DERIVE = {"hb_rk_tableaux.h", "hb_km_sens.h", "hb_thermal_jac_pt.h"}


def read_lines(p: Path) -> list[str]:
    return p.read_text().splitlines(keepends=True) if p.exists() else []


def exact(new: Path, root: Path, old: Path) -> bool:
    pairs = [(p, old / p.relative_to(new)) for p in sorted(new.rglob("*"))
             if p.is_file() and p.name not in ("stamp", "models.md")]
    pairs.append((new / "models.md", root / "docs" / "models.md"))
    stale = False
    for n, o in pairs:
        a, b = read_lines(o), read_lines(n)
        if a != b:
            stale = True
            sys.stdout.writelines(list(difflib.unified_diff(a, b, str(o), str(n)))[:80])
    for p in sorted(old.rglob("*")):
        if p.is_file() and p.name not in NOT_FROM_DERIVE and not (new / p.relative_to(old)).exists():
            stale = True
            print(f"{p}: in generated/ but no longer generated")
    if not stale:
        print(f"derive.fresh: {len(pairs)} files identical")
    return not stale


# The C program: prints eta and the domain, then E and dE/dL (hex floats) at each stretch read
# from stdin; "nan" where the model is undefined.
PROGRAM = r"""#include <stdio.h>
#include "hb_model_@M@.h"
int main(void) {
  const double p[] = {@P@};
  double lo, hi, L;
  @N@_domain(p, &lo, &hi);
  printf("%a %a %a\n", @N@_shear_modulus(p), lo, hi);
  while (scanf("%la", &L) == 1) {
    if (!@N@_ok(L, p)) { printf("nan nan\n"); continue; }
    hb_elastic e;
    @N@_elastic(L, p, &e);
    printf("%a %a\n", e.E, e.dE_dL);
  }
  return 0;
}
"""


def run_model(cc: str, inc: Path, src_dir: Path, name: str, params: list[float], tmp: Path,
              tag: str, stretches: list[float] | None):
    c = tmp / f"{name}_{tag}.c"
    exe = tmp / f"{name}_{tag}"
    c.write_text(PROGRAM.replace("@M@", name).replace("@N@", f"hb_{name}").replace("@P@", ", ".join(repr(float(v)) for v in params) or "0.0"))
    r = subprocess.run([cc, "-std=c11", "-O2", "-ffp-contract=off", f"-I{inc}", f"-I{src_dir}", str(c), "-o", str(exe), "-lm"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"cannot compile {inc}/hb_model_{name}.h:\n{r.stderr[-2000:]}")
    inp = "".join(f"{x.hex()}\n" for x in (stretches or []))
    out = subprocess.run([str(exe)], input=inp, capture_output=True, text=True, check=True).stdout.split("\n")
    head = [float.fromhex(v) for v in out[0].split()]
    rows = [[float.fromhex(v) if v != "nan" else float("nan") for v in ln.split()] for ln in out[1:] if ln]
    return head, rows


def equivalent(new: Path, root: Path, old: Path, cc: str, recorded: str) -> bool:
    sys.path.insert(0, str(root))
    from derive.spec import load_spec
    from derive.verify import BOUND, stretches
    # Tolerance: the committed and the regenerated code each passed verify.py, which requires
    # |E - E_mp| <= BOUND max(|E_mp|, eta |L - 1|) and |dE/dL - g_mp| <= BOUND max(|g_mp|, eta)
    # against mpmath at exactly these stretches and parameters; by the triangle inequality they
    # differ by at most 2 BOUND on that scale (the scale of either, to O(BOUND)), whatever order
    # a different sympy prints the operations in.  A wrong term differs by O(1).
    tol = 2.0 * BOUND
    print(f"derive.fresh: generated/ was made with sympy {recorded}, this is {sympy.__version__}: "
          f"checking numerical equivalence (E, dE/dL within {tol:g} relative) instead of bytes")
    ok = True
    names_new = {p.relative_to(new) for p in new.rglob("*")
                 if p.is_file() and p.name not in ("stamp", "models.md")}  # models.md: docs/
    names_old = {p.relative_to(old) for p in old.rglob("*") if p.is_file() and p.name not in NOT_FROM_DERIVE}
    for p in sorted(names_old ^ names_new):
        print(f"{p}: in {'generated/' if p in names_old else 'the regenerated tree'} only")
        ok = False
    for fname in ("MANIFEST", "hb_registry_shipped.c"):
        strip = [ln for ln in read_lines(old / fname) if "sympy" not in ln]
        strip_new = [ln for ln in read_lines(new / fname) if "sympy" not in ln]
        if strip != strip_new:
            sys.stdout.writelines(list(difflib.unified_diff(strip, strip_new, str(old / fname), str(new / fname)))[:40])
            ok = False
    n_pts = 0
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        for spec_path in sorted((root / "derive" / "models").glob("*.toml")):
            spec = load_spec(spec_path)
            name, params = spec.name, [p.default for p in spec.parameters]
            if not (old / f"hb_model_{name}.h").exists() or not (new / f"hb_model_{name}.h").exists():
                continue
            (eta, lo, hi), _ = run_model(cc, old, root / "src" / "lib", name, params, tmp, "old", None)
            pts = stretches(lo, hi)
            _, a = run_model(cc, old, root / "src" / "lib", name, params, tmp, "old", pts)
            _, b = run_model(cc, new, root / "src" / "lib", name, params, tmp, "new", pts)
            worst = [0.0, 0.0]
            for L, ra, rb in zip(pts, a, b):
                for k, scale in ((0, max(abs(ra[0]), eta * abs(L - 1))), (1, max(abs(ra[1]), eta))):
                    if ra[k] != ra[k] or rb[k] != rb[k]:
                        if (ra[k] != ra[k]) != (rb[k] != rb[k]):
                            print(f"{name}: L = {L!r}: defined in one header only")
                            ok = False
                        continue
                    e = abs(ra[k] - rb[k]) / scale if scale > 0 else abs(ra[k] - rb[k])
                    worst[k] = max(worst[k], e)
            n_pts += len(pts)
            verdict = "ok" if max(worst) <= tol else "DIFFERENT"
            print(f"  {name}: {len(pts)} stretches, max rel. difference E {worst[0]:.2e}, dE/dL {worst[1]:.2e}: {verdict}")
            ok = ok and max(worst) <= tol
    print("  (docs/models.md and generated/reference/ are not compared: they print sympy's LaTeX "
          "and the verified errors, which differ by version)")
    if ok:
        print(f"derive.fresh: equivalent at {n_pts} stretches")
    return ok


def regenerate(new: Path, root: Path) -> None:
    specs = sorted(str(p) for p in (root / "derive" / "models").glob("*.toml"))
    cmd = [sys.executable, "-m", "derive", "generate", "--root", str(root), "--out", str(new),
           "--table", "hb_registry_shipped", "--registry", str(new / "hb_registry_shipped.c"),
           "--reference", str(new / "reference"), "--manifest", str(new / "MANIFEST"),
           "--docs", str(new / "models.md"), "--stamp", str(new / "stamp"), *specs]
    env = {**os.environ, "PYTHONPATH": str(root), "PYTHONDONTWRITEBYTECODE": "1"}
    r = subprocess.run(cmd, cwd=root, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"derive generate failed under {sys.executable}:\n{r.stdout[-2000:]}{r.stderr[-2000:]}")


def main(argv: list[str]) -> int:
    regen = "--regenerate" in argv
    argv = [a for a in argv if a != "--regenerate"]
    if len(argv) not in (2, 4) or (len(argv) == 4 and argv[2] != "--cc"):
        print("usage: check_fresh.py BUILD_DERIVED_SHIPPED SOURCE_ROOT [--cc C_COMPILER] [--regenerate]",
              file=sys.stderr)
        return 2
    new, root = Path(argv[0]), Path(argv[1]).resolve()
    cc = argv[3] if len(argv) == 4 else os.environ.get("CC", "cc")
    old = root / "generated"
    if regen:
        try:
            regenerate(new, root)
        except (RuntimeError, OSError) as exc:
            print(f"derive.fresh: {exc}", file=sys.stderr)
            return 2
    sys.path.insert(0, str(root))
    from derive.outfile import manifest_sympy
    recorded = manifest_sympy(old) or "?"
    try:
        fresh = exact(new, root, old) if recorded == sympy.__version__ else equivalent(new, root, old, cc, recorded)
    except (RuntimeError, OSError, subprocess.CalledProcessError) as exc:
        print(f"derive.fresh: {exc}", file=sys.stderr)
        return 2
    if not fresh:
        print("\ngenerated/ is stale. Update it with:  cmake --build build --target regenerate")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
