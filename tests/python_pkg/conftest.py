"""Fixtures of the Python package tests (run with PYTHONPATH=build/python, see package.cmake)."""
import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def cli():
    import hyperbubble._paths
    return os.environ.get("HB_CLI") or hyperbubble._paths.CLI


def run_cli(*args, check=True, cwd=None):
    p = subprocess.run([cli(), *map(str, args)], capture_output=True, text=True, cwd=cwd)
    if check and p.returncode not in (0, 1):
        raise AssertionError(f"hyperbubble {' '.join(map(str, args))}: {p.returncode}: {p.stderr}")
    return p


def cli_json(*args, cwd=None):
    return json.loads(run_cli(*args, cwd=cwd).stdout)


@pytest.fixture(scope="session")
def collapse():
    return str(EXAMPLES / "rayleigh_collapse_neo_hookean.toml")


@pytest.fixture(scope="session")
def cheap():
    """A cheap scene: free oscillation of an out-of-equilibrium bubble, a few hundred steps."""
    return str(EXAMPLES / "out_of_equilibrium_ratio2_neo_hookean.toml")
