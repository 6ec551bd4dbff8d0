"""derive.fresh: generated/ (and docs/models.md) must equal what derive/ makes now.

Usage: check_fresh.py BUILD_DERIVED_SHIPPED SOURCE_ROOT.  Exit 0 fresh, 1 stale (prints the diff
and the update command), 77 (skipped) when this sympy differs from generated/MANIFEST's.
"""
import difflib
import sys
from pathlib import Path

import sympy

new, root = Path(sys.argv[1]), Path(sys.argv[2])
old = root / "generated"
manifest = (old / "MANIFEST").read_text()
recorded = next((ln.split()[1] for ln in manifest.splitlines() if ln.startswith("sympy ")), "?")
if recorded != sympy.__version__:
    print(f"derive.fresh: skipped: generated/ was made with sympy {recorded}, this is {sympy.__version__}")
    sys.exit(77)
pairs = [(p, old / p.relative_to(new)) for p in sorted(new.rglob("*"))
         if p.is_file() and p.name not in ("stamp", "models.md")]
pairs.append((new / "models.md", root / "docs" / "models.md"))
stale = False
for n, o in pairs:
    a = o.read_text().splitlines(keepends=True) if o.exists() else []
    b = n.read_text().splitlines(keepends=True)
    if a != b:
        stale = True
        sys.stdout.writelines(list(difflib.unified_diff(a, b, str(o), str(n)))[:80])
extra = [p for p in sorted(old.rglob("*")) if p.is_file() and not (new / p.relative_to(old)).exists()]
for p in extra:
    stale = True
    print(f"{p}: in generated/ but no longer generated")
if stale:
    print("\ngenerated/ is stale. Update it with:  cmake --build build --target regenerate")
    sys.exit(1)
print(f"derive.fresh: {len(pairs)} files identical")
