"""`run` at equal error: the compiled solver against generic rk8pd (docs/sweep_performance.md).

The §4.1 scene (neo-Hookean, 100 bar step, examples/rayleigh_collapse_neo_hookean.toml).
Error = relative error of R_min (the located minimum) against GSL rk8pd at rtol = atol = 1e-14,
whose agreement with the compiled dop853 at the same tolerance is printed as its verified
digits.  For each path the tolerance rtol = atol runs over a fine grid; the cost at a target
error is read two ways: "reliable", at the loosest tolerance from which every tighter one on the
grid meets the target (what a user who picks a tolerance can count on), and "cheapest", the
cheapest configuration whose error is at most the target (counting a tolerance that lands
luckily below it).  Times are the
minimum per solve over `--repeat` inside one process, and the rounds interleave the paths, so
the ratio is measured in one run on the same (noisy, shared) machine.

    python3 bench/run_speed.py [--rounds N] [--target E] [--doc]   (also bench/run --run-speed)
builds build-bench/ like bench/run; --doc writes the tables into docs/run_speed.md.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench  # noqa: E402  (build(), compile_solver(), timed(), CLI, ROOT)

SCENE = "examples/rayleigh_collapse_neo_hookean.toml"
TOLS = [10.0 ** (-e / 4) for e in range(24, 49)]  # 1e-6 ... 1e-12


def r_min(cmd: list[str], tol: float) -> float:
    s = json.loads(bench.sh(cmd + ["--set", f"solve.rtol={tol!r}", "--set", f"solve.atol={tol!r}"]))
    return s["R_min"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--target", type=float, default=1e-9)
    ap.add_argument("--no-build", action="store_true")
    ap.add_argument("--doc", action="store_true", help="write docs/run_speed.md")
    a = ap.parse_args()
    if not a.no_build:
        bench.build()
    scene = os.path.join(bench.ROOT, SCENE)
    exe = bench.compile_solver(SCENE, "solver_run_speed")
    ref = r_min([bench.CLI, "run", scene, "--set", "solve.method=rk8pd"], 1e-14)
    chk = r_min([exe, scene, "--method", "dop853"], 1e-14)
    out: list[str] = []

    def say(line: str = "") -> None:
        print(line)
        out.append(line)

    say(f"Reference R_min = {ref!r} m (GSL rk8pd, rtol = atol = 1e-14); the compiled dop853 at "
        f"1e-14 agrees to {abs(chk - ref) / ref:.1e}.")
    paths = {"generic rk8pd": [bench.CLI, "run", scene, "--set", "solve.method=rk8pd"]}
    for m in ("dop853", "vern65", "tsit5"):
        paths[f"compiled {m}"] = [exe, scene, "--method", m]
    err = {p: {t: abs(r_min(c, t) - ref) / ref for t in TOLS} for p, c in paths.items()}
    best: dict[str, dict[float, float]] = {p: {} for p in paths}
    for _ in range(a.rounds):
        for t in TOLS:  # interleaved: every path at this tolerance, then the next tolerance
            for p, c in paths.items():
                if err[p][t] <= a.target * 10:  # only the tolerances near the target matter
                    s = bench.timed(c, t)
                    dt = s.get("time_per_solve_s")
                    if dt is not None:
                        best[p][t] = min(best[p].get(t, dt), dt)
    for mode in ("reliable", "cheapest"):
        rows = []
        for p in paths:
            if mode == "cheapest":
                ok = [(dt, t) for t, dt in best[p].items() if err[p][t] <= a.target]
            else:  # TOLS runs from loose to tight: the first t after the last failure
                bad = [i for i, t in enumerate(TOLS) if err[p][t] > a.target]
                i = bad[-1] + 1 if bad else 0
                ok = [(best[p][TOLS[i]], TOLS[i])] if i < len(TOLS) and TOLS[i] in best[p] else []
            if not ok:
                rows.append((p, None, None, None))
                continue
            dt, t = min(ok)
            rows.append((p, t, err[p][t], dt))
        base = next(r[3] for r in rows if r[0] == "generic rk8pd")
        say()
        say(f"**{mode}**: R_min error <= {a.target:g} ({a.rounds} interleaved rounds, min per "
              f"solve; load {os.getloadavg()[0]:.1f}):")
        say()
        say("| path | rtol = atol | R_min error | time per solve [us] | speed-up vs rk8pd |")
        say("|---|---|---|---|---|")
        for p, t, e, dt in rows:
            if dt is None or base is None:
                say(f"| {p} | – | not reached | – | – |")
            else:
                say(f"| {p} | {t:.2e} | {e:.2e} | {dt * 1e6:.1f} | {base / dt:.2f} |")
    say()
    say("Error against tolerance (rtol = atol), the grid both readings use:")
    say()
    say("| rtol | " + " | ".join(paths) + " |")
    say("|---" * (len(paths) + 1) + "|")
    for t in TOLS:
        say(f"| {t:.2e} | " + " | ".join(f"{err[p][t]:.2e}" for p in paths) + " |")
    if a.doc:
        doc = os.path.join(bench.ROOT, "docs", "run_speed.md")
        with open(doc, "w", encoding="utf-8") as f:
            f.write("# `run` at equal error: compiled solver vs generic rk8pd\n\n")
            f.write("Written by `python3 bench/run_speed.py --doc` (`bench/run --run-speed "
                    "--doc`); do not edit by hand, rerun it. Scene: " + SCENE + " (§4.1, "
                    "neo-Hookean, 100 bar step). \"compiled\" = `hyperbubble compile` output "
                    "(the scene folded into the RHS, src/rk stepper inlined); \"generic\" = "
                    "`hyperbubble run` with GSL's rk8pd.\n\n")
            f.write("\n".join(out) + "\n")
        print(f"wrote {doc}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
