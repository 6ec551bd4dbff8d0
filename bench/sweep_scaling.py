#!/usr/bin/env python3
"""Scaling of `hyperbubble sweep`: threads, MPI ranks, points and cycles, in one run.

The fig-4 scene (examples/fig4_neo_hookean.toml, its own tolerances), warm kernel cache:
- parallel efficiency T1 / (2 T2) from 1 to 2 OpenMP threads (`-j 1`, `-j 2`) and from 1 to 2
  MPI ranks (`mpirun -np 1|2 hyperbubble-mpi sweep ... -j 1`);
- cost linear in points: wall per point of an N x N map against a 2N x N map;
- cost linear in cycles: the same map at `solve.cycles` = 15 and 30 (cost per cycle; the
  amplitude measure's latter half grows with it, so it is the whole solve that doubles).
Every configuration runs --rounds times, interleaved (the machine is shared); the minimum wall
of each is used, so each ratio is measured in one run.  Needs a build with hyperbubble-mpi
(CMake finds MPI) and mpirun on PATH for the MPI rows; without them those rows are skipped.

  python3 bench/sweep_scaling.py [--build build-bench] [--n 40] [--rounds 3] [--doc]
--doc appends nothing by hand: it writes docs/sweep_scaling.md.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.join(ROOT, "examples", "fig4_neo_hookean.toml")


def cmd_for(hb: str, n_g: int, n_f: int, out: str, threads: int, sets: list[str]) -> list[str]:
    c = [hb, "sweep", SCENE, "--vary", f"medium.parameters.shear_modulus=1:1e7:{n_g}:log",
         "--vary", f"forcing.frequency=1e4:1e7:{n_f}:log", "--measure", "amplitude",
         "-o", out, "-j", str(threads), "--quiet"]
    for s in sets:
        c += ["--set", s]
    return c


def wall(cmd: list[str], env: dict) -> float:
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    dt = time.monotonic() - t0
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stderr[-1500:]}")
    return dt


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build-bench"))
    ap.add_argument("--n", type=int, default=40, help="map side N (default 40)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--doc", action="store_true", help="write docs/sweep_scaling.md")
    a = ap.parse_args()
    hb = os.path.join(a.build, "src", "hyperbubble")
    hbm = os.path.join(a.build, "src", "hyperbubble-mpi")
    if not os.path.exists(hb):
        print(f"sweep_scaling: no {hb}: build first (bench/run builds build-bench/)", file=sys.stderr)
        return 2
    if not os.path.exists(hbm):
        subprocess.run(["cmake", "--build", a.build, "--target", "hyperbubble-mpi", "-j", "2"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    mpirun = shutil.which("mpirun")
    have_mpi = os.path.exists(hbm) and mpirun is not None
    tmp = tempfile.mkdtemp(prefix="hb_scaling_")
    env = dict(os.environ, HB_KERNEL_CACHE=os.path.join(tmp, "cache"), OMPI_MCA_rmaps_base_oversubscribe="1")
    n = a.n
    out = os.path.join(tmp, "map.csv")
    configs = {
        "threads 1": cmd_for(hb, n, n, out, 1, []),
        "threads 2": cmd_for(hb, n, n, out, 2, []),
        "points 2N x N, threads 1": cmd_for(hb, 2 * n, n, out, 1, []),
        "cycles 30, threads 1": cmd_for(hb, n, n, out, 1, ["solve.cycles=30"]),
    }
    if have_mpi:
        for r in (1, 2):
            pre = [mpirun, "--allow-run-as-root", "-np", str(r), "--bind-to", "none"]
            configs[f"mpi ranks {r}"] = pre + cmd_for(hbm, n, n, out, 1, [])
            # the fixed cost of mpirun and the ranks' start: a 1-point sweep
            configs[f"mpi ranks {r}, 1 point"] = pre + cmd_for(hbm, 1, 1, out, 1, [])
    wall(configs["threads 1"], env)  # warm the kernel cache (compiles once)
    best: dict[str, float] = {}
    for _ in range(a.rounds):
        for k, c in configs.items():
            if os.path.exists(out):
                os.remove(out)
            best[k] = min(best.get(k, float("inf")), wall(c, env))
    shutil.rmtree(tmp, ignore_errors=True)
    lines = [f"Map {n} x {n} (G = 1 Pa ... 10 MPa, f = 10 kHz ... 10 MHz), fig-4 scene's tolerances, "
             f"warm kernel cache, minimum wall of {a.rounds} interleaved rounds; load "
             f"{os.getloadavg()[0]:.1f} at the end, {os.cpu_count()} CPUs.", "",
             "| configuration | wall [s] |", "|---|---|"]
    lines += [f"| {k} | {v:.3f} |" for k, v in best.items()]
    lines += ["", "| ratio | measured | ideal |", "|---|---|---|"]
    lines.append(f"| thread efficiency T(1) / (2 T(2)) | {best['threads 1'] / (2 * best['threads 2']):.2f} | 1 |")
    if have_mpi:
        lines.append(f"| MPI efficiency T(1 rank) / (2 T(2 ranks)) | "
                     f"{best['mpi ranks 1'] / (2 * best['mpi ranks 2']):.2f} | 1 |")
        w1 = best["mpi ranks 1"] - best["mpi ranks 1, 1 point"]
        w2 = best["mpi ranks 2"] - best["mpi ranks 2, 1 point"]
        lines.append(f"| the same less mpirun's start (a 1-point sweep) | {w1 / (2 * w2):.2f} | 1 |")
    else:
        lines.append("| MPI efficiency | not measured (no hyperbubble-mpi or mpirun) | 1 |")
    lines.append(f"| wall(2N x N) / wall(N x N) | {best['points 2N x N, threads 1'] / best['threads 1']:.2f} | 2 |")
    lines.append(f"| wall(30 cycles) / wall(15 cycles) | {best['cycles 30, threads 1'] / best['threads 1']:.2f} | 2 |")
    print("\n".join(lines))
    if a.doc:
        doc = os.path.join(ROOT, "docs", "sweep_scaling.md")
        with open(doc, "w", encoding="utf-8") as f:
            f.write("# Sweep scaling: threads, MPI ranks, points, cycles\n\nWritten by `python3 "
                    "bench/sweep_scaling.py --doc`; do not edit by hand, rerun it. A fixed cost per "
                    "sweep (process start, kernel lookup, CSV) makes the points and cycles ratios "
                    "fall below 2; MPI adds mpirun's start-up to both rows.\n\n")
            f.write("\n".join(lines) + "\n")
        print(f"wrote {doc}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
