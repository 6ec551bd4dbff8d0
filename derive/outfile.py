"""Writing or checking one generated file (standard library only).

The generators of single headers (tableaux.py, scene_sens.py) either write their text or, with
--check, compare it with the committed file; `manifest_sympy` reads which sympy generated/ was
made with (generated/MANIFEST), for the checks that compare bytes only under that sympy.
"""

from __future__ import annotations

import sys
from pathlib import Path


def manifest_sympy(generated: Path) -> str | None:
    """The sympy version generated/MANIFEST records, or None (no MANIFEST, no sympy line)."""
    manifest = generated / "MANIFEST"
    if not manifest.exists():
        return None
    return next((ln.split()[1] for ln in manifest.read_text().splitlines()
                 if ln.startswith("sympy ")), None)


def write_or_check(header: Path, text: str, check: bool, regenerate: str) -> int:
    """Write `text` to `header` (0), or with `check` compare: 0 when identical, else 1 with a
    message naming the command that regenerates it."""
    if check:
        if not header.exists() or header.read_text() != text:
            print(f"{header} is stale: run {regenerate}", file=sys.stderr)
            return 1
        print(f"{header.name} is up to date")
        return 0
    header.write_text(text)
    print(f"wrote {header}")
    return 0
