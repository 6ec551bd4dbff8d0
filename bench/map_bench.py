#!/usr/bin/env python3
"""Work-precision table of the fig-4 frequency-response map (<= 1 s wall on 2 cores at
max abs amplitude error <= 1e-5 against the same map at rtol 1e-12).

Compiles the map's specialised solver once per --solver (or takes ready ones), runs the
`--map` mode for every (solver, method, rtol) with the runs of one round interleaved, so that
the machine's load hits all alternatives alike, and prints a Markdown table: wall time as the
solver reports it (inside the process, minimum over --rounds), CPU seconds of the child
(user + sys, which the other jobs on a shared machine inflate less than the wall), max abs
amplitude error against the reference map, the failed points, and the ratio of each wall to
the first solver's for the same method and rtol.

Usage (from the repository root):
  python3 bench/map_bench.py                                   # 100 x 100, this build
  python3 bench/map_bench.py --n 20 --methods dop853 --rtols 1e-7
  python3 bench/map_bench.py --solver base=/tmp/old_f4 --solver new=compile  # compare two
The reference (dop853, rtol = atol = 1e-12, the same probes) is cached in --ref (computed if
absent; ~70 s wall for 100 x 100 on the loaded 2-core machine).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import resource
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FREE = "forcing.frequency,medium.parameters.shear_modulus"


def axes(n: int) -> list[str]:
    return ["--map", f"medium.parameters.shear_modulus=1:1e7:{n}",
            "--map", f"forcing.frequency=1e4:1e7:{n}"]


def compile_solver(hb: str, scene: str, out: str) -> str:
    subprocess.run([hb, "compile", scene, "-o", out, "--free", FREE, "--method", "dop853"],
                   check=True)
    return out


def run_map(solver: str, method: str, rtol: float, atol: float | None, n: int, threads: int,
            probe: int, out: str) -> dict:
    exe, *extra = solver.split()
    cmd = [exe, *extra, "--method", method, "--set", f"solve.rtol={rtol!r}"]
    if atol is not None:
        cmd += ["--set", f"solve.atol={atol!r}"]
    cmd += axes(n) + ["--map-out", out, "--threads", str(threads), "--probe", str(probe)]
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall_outer = time.monotonic() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode not in (0, 1):
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}: {p.stderr}")
    res = json.loads(p.stdout.strip().splitlines()[-1])
    res["cpu_s"] = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    res["wall_outer_s"] = wall_outer
    return res


def read_map(path: str) -> list[tuple[float, int]]:
    with open(path, newline="") as fp:
        return [(float(r["amplitude"]), int(r["status"])) for r in csv.DictReader(fp)]


def max_err(ref: list[tuple[float, int]], got: list[tuple[float, int]]) -> tuple[float, int]:
    worst, idx = 0.0, -1
    for i, ((a, sa), (b, sb)) in enumerate(zip(ref, got)):
        if sa == 0 and sb == 0 and abs(a - b) > worst:
            worst, idx = abs(a - b), i
    return worst, idx


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--hyperbubble", default=None, help="the CLI (default: build-perf, then build)")
    ap.add_argument("--scene", default=os.path.join(ROOT, "examples", "fig4_neo_hookean.toml"))
    ap.add_argument("--solver", action="append", default=[],
                    help="NAME=PATH of a compiled map solver (PATH may be followed by extra "
                    "options, e.g. 'auto=/tmp/s --stiff 50'), or NAME=compile (this build); "
                    "repeatable; the first is the baseline of the ratio column (default new=compile)")
    ap.add_argument("--n", type=int, default=100, help="grid points per axis (default 100)")
    ap.add_argument("--methods", default="dopri5,tsit5,vern65,dop853")
    ap.add_argument("--rtols", default="1e-6,3e-7,1e-7")
    ap.add_argument("--atols", default="default",
                    help="comma list of 'default' (the scene's, 1e-12), 'rtol' (atol = rtol) or "
                    "numbers; every rtol is run with every atol")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--probe", type=int, default=7)
    ap.add_argument("--rounds", type=int, default=1)
    ap.add_argument("--ref", default=None, help="reference map CSV (cached; default in --work)")
    ap.add_argument("--work", default="/tmp/hb_map_bench")
    ap.add_argument("--csv", default=None, help="also write the rows here")
    a = ap.parse_args(argv)
    os.makedirs(a.work, exist_ok=True)
    hb = a.hyperbubble
    if hb is None:
        for b in ("build-perf", "build"):
            cand = os.path.join(ROOT, b, "src", "hyperbubble")
            if os.access(cand, os.X_OK):
                hb = cand
                break
    solvers: list[tuple[str, str]] = []
    for spec in a.solver or ["new=compile"]:
        name, _, path = spec.partition("=")
        if path == "compile":
            path = compile_solver(hb, a.scene, os.path.join(a.work, f"map_{name}"))
        solvers.append((name, path))
    ref_path = a.ref or os.path.join(a.work, f"ref_{a.n}.csv")
    if not os.path.exists(ref_path):
        r = run_map(solvers[-1][1].split()[0], "dop853", 1e-12, 1e-12, a.n, a.threads, a.probe,
                    ref_path)
        print(f"reference: dop853 rtol = atol = 1e-12, {r['wall_s']:.1f} s wall", file=sys.stderr)
    ref = read_map(ref_path)
    methods = a.methods.split(",")
    rtols = [float(x) for x in a.rtols.split(",")]
    atols = a.atols.split(",")
    rows: dict[tuple[str, str, float, str], dict] = {}
    for rnd in range(a.rounds):
        for m in methods:
            for tol in rtols:
                for at in atols:
                    atol = None if at == "default" else (tol if at == "rtol" else float(at))
                    for name, path in solvers:  # interleaved: the alternatives back to back
                        out = os.path.join(a.work, f"m_{name}_{m}_{tol:g}_{at}.csv")
                        r = run_map(path, m, tol, atol, a.n, a.threads, a.probe, out)
                        err, idx = max_err(ref, read_map(out))
                        row = rows.setdefault((name, m, tol, at), {"walls": [], "cpus": []})
                        row["walls"].append(r["wall_s"])
                        row["cpus"].append(r["cpu_s"])
                        row.update({"atol": f"{atol:g}" if atol is not None else "1e-12 (default)",
                                    "err": err, "worst_point": idx, "failed": r["failed"]})
                        print(f"round {rnd}: {name} {m} rtol {tol:g} atol {row['atol']}: "
                              f"{r['wall_s']:.3f} s wall, {r['cpu_s']:.2f} s CPU, err {err:.2e}",
                              file=sys.stderr)
    base = solvers[0][0]
    print(f"\nfig-4 map {a.n} x {a.n}, {a.threads} threads, probe {a.probe}; "
          f"reference {os.path.basename(ref_path)}; wall/CPU = min over {a.rounds} round(s)\n")
    print("| solver | method | rtol | atol | wall [s] | CPU [s] | wall / " + base + " | CPU / " +
          base + " | max abs error | failed |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    out_rows = []
    for (name, m, tol, at), row in rows.items():
        w, c = min(row["walls"]), min(row["cpus"])
        bw = min(rows[(base, m, tol, at)]["walls"])
        bc = min(rows[(base, m, tol, at)]["cpus"])
        print(f"| {name} | {m} | {tol:g} | {row['atol']} | {w:.3f} | {c:.2f} | {w / bw:.3f} | "
              f"{c / bc:.3f} | {row['err']:.2e} | {row['failed']} |")
        out_rows.append({"solver": name, "method": m, "rtol": tol, "atol": row["atol"],
                         "n": a.n, "threads": a.threads, "probe": a.probe, "wall_s": w,
                         "cpu_s": c, "wall_ratio": w / bw, "cpu_ratio": c / bc,
                         "max_abs_err": row["err"],
                         "worst_point": row["worst_point"], "failed": row["failed"]})
    if a.csv:
        with open(a.csv, "w", newline="") as fp:
            wr = csv.DictWriter(fp, fieldnames=list(out_rows[0]))
            wr.writeheader()
            wr.writerows(out_rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
