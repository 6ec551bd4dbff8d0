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


def generated_main(header: Path, text: str, argv: list[str], regenerate: str, checked_by: str,
                   sympy_version: str) -> int:
    """The command line of a single-header generator: write `text` to `header`, or with --check
    compare bytes, but only under the sympy generated/MANIFEST records (another sympy may print
    the same expressions differently: exit 77, the header's numbers being checked by
    `checked_by` whatever the sympy)."""
    check = "--check" in argv
    made_with = manifest_sympy(header.parent) if check else None
    if made_with is not None and made_with != sympy_version:
        print(f"{header.name}: generated/ was made with sympy {made_with}, this is "
              f"{sympy_version}: byte comparison skipped (exit 77; {checked_by} checks its numbers)")
        return 77
    return write_or_check(header, text, check, regenerate)
