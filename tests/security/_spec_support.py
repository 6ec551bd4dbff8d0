"""Helpers for the spec-file security tests: write a spec, run `python3 -m derive verify` on it
(what `hyperbubble verify` execs) in a child with a kill limit."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

from tests.python._support import TempDirCase

ROOT = Path(__file__).resolve().parents[2]
MODELS = ROOT / "derive" / "models"


def shipped(name: str) -> str:
    return (MODELS / f"{name}.toml").read_text(encoding="utf-8")


def param(name: str, symbol: str | None = None, unit: str = "1", default: float = 1.0,
          rng: tuple[float, float] = (0.0, 2.0), description: str = "") -> str:
    sym = f'symbol = "{symbol}"\n' if symbol else ""
    desc = f"description = {description}\n" if description else ""
    return (f'\n[[parameters]]\nname = "{name}"\n{sym}unit = {unit if unit.startswith(chr(34)) else chr(34) + unit + chr(34)}\n'
            f"default = {default!r}\nrange = [{rng[0]!r}, {rng[1]!r}]\n{desc}")


def run_derive(args: list[str], limit: float = 60.0, cwd: Path | None = None):
    """(returncode, stdout, stderr, seconds) of `python3 -m derive ARGS`."""
    env = dict(os.environ, PYTHONPATH=str(ROOT), PYTHONDONTWRITEBYTECODE="1")
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, "-m", "derive", *args], capture_output=True, text=True,
                       timeout=limit, env=env, cwd=cwd or ROOT)
    return p.returncode, p.stdout, p.stderr, time.monotonic() - t0


# a TestCase with a private temporary directory self.tmp and write(): the derive tests' own
TempDir = TempDirCase
