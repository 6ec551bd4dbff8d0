#!/usr/bin/env python3
"""Convergence of R(t) in the number of bubble points (docs/thermal.md, the plot).

    python3 bench/thermal_convergence.py [HYPERBUBBLE] [--doc]

Runs examples/imrv2_bubtherm.toml (laser-cavitation bubble, heat transfer in the gas, cold
wall, 120 us, three collapses) at thermal.bubble_points = N for N = 6 ... 48, on the Chebyshev
grid with the gas amount held (thermal.conserve_gas, the default) and without, and on the
second-order grid (thermal.grid = "fd2", IMRv2's), at rtol = atol = 1e-10, and measures
max |R_N(t) - R_ref(t)| / R_max over 301 times against N = 96 (Chebyshev, held).  A run that
stops (a grid far too coarse for the collapse) is reported by its status, not plotted.
Prints the table; --doc writes docs/thermal_convergence.png (needs matplotlib) and the table
to docs/thermal_convergence.md.  The test of the same property is thermal.test_thermal
(spectral convergence of a collapse from 2.5 R0).
"""

from __future__ import annotations

import csv
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.join(ROOT, "examples", "imrv2_bubtherm.toml")
NS = [6, 8, 12, 16, 24, 32, 48]
R_MAX = 225e-6


def radius(hb: str, n: int, grid: str, work: str, conserve: bool = True) -> list[float] | str:
    """R(t) at the 301 times, or the status of a run that stops (exit 1)."""
    out = os.path.join(work, f"r_{grid}_{n}_{conserve}.csv")
    cmd = [hb, "run", SCENE, "-o", out, "--summary", os.devnull,
           "--set", f"thermal.bubble_points={n}", "--set", f'thermal.grid="{grid}"',
           "--set", f"thermal.conserve_gas={'true' if conserve else 'false'}",
           "--set", "solve.rtol=1e-10", "--set", "solve.atol=1e-10",
           "--set", "output.interval=4e-7"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode == 1 and "status" in r.stderr:
        return r.stderr.split("status ", 1)[1].split(":", 1)[0].strip()
    if r.returncode != 0:
        raise RuntimeError(f"N = {n} ({grid}): exit {r.returncode}: {r.stderr[-400:]}")
    with open(out, newline="") as f:
        return [float(row["R_m"]) for row in csv.DictReader(f)]


def main(argv: list[str]) -> int:
    args = [a for a in argv[1:] if not a.startswith("--")]
    hb = args[0] if args else os.path.join(ROOT, "build", "src", "hyperbubble")
    doc = "--doc" in argv
    with tempfile.TemporaryDirectory() as work:
        ref = radius(hb, 96, "chebyshev", work)
        if isinstance(ref, str):
            raise RuntimeError(f"the reference stopped: {ref}")
        rows = []
        for n in NS:
            e = {}
            for key, grid, cons in (("held", "chebyshev", True), ("plain", "chebyshev", False),
                                    ("fd2", "fd2", False)):
                r = radius(hb, n, grid, work, cons)
                e[key] = r if isinstance(r, str) else \
                    max(abs(a - b) for a, b in zip(r, ref)) / R_MAX
            rows.append((n, e["held"], e["plain"], e["fd2"]))

    def cell(v: float | str) -> str:
        return f"stops ({v})" if isinstance(v, str) else f"{v:.2e}"

    lines = ["| bubble_points N | Chebyshev, gas held (shipped): max abs(dR)/R_max | Chebyshev, "
             "conserve_gas = false | second order (fd2) |", "|---|---|---|---|"]
    lines += [f"| {n} | {cell(h)} | {cell(p)} | {cell(f)} |" for n, h, p, f in rows]
    print("\n".join(lines))
    if doc:
        with open(os.path.join(ROOT, "docs", "thermal_convergence.md"), "w", encoding="utf-8") as f:
            f.write("# Convergence in bubble_points (imrv2_bubtherm)\n\nWritten by "
                    "`python3 bench/thermal_convergence.py --doc`; do not edit by hand. Error of "
                    "R(t) over 301 times against N = 96 (Chebyshev), rtol = atol = 1e-10.\n\n")
            f.write("\n".join(lines) + "\n\n![convergence](thermal_convergence.png)\n")
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("thermal_convergence: no matplotlib: no plot", file=sys.stderr)
            return 0
        fig, ax = plt.subplots(figsize=(5.5, 3.8))
        for k, style, label in ((1, "o-", "Chebyshev, gas held (shipped)"),
                                (2, "^:", "Chebyshev, conserve_gas = false"),
                                (3, "s--", "second order (fd2, IMRv2's)")):
            pts = [(r[0], r[k]) for r in rows if not isinstance(r[k], str)]
            ax.semilogy([p[0] for p in pts], [p[1] for p in pts], style, label=label)
        ax.set_xlabel("bubble_points N")
        ax.set_ylabel("max |R_N - R_96| / R_max")
        ax.set_title("imrv2_bubtherm: heat transfer in the gas, 120 µs")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(ROOT, "docs", "thermal_convergence.png"), dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
