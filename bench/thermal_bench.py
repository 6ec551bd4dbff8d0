"""Thermal against polytropic laser cavitation at equal error (docs/thermal_performance.md).

The scene is examples/imrv2_bubtherm.toml (225 um -> 37.5 um gel bubble, Rayleigh-Plesset,
120 us, three collapses) with heat transfer in the gas at thermal.bubble_points = 25 (and the
shipped 32), against the same scene without its [thermal] table (the polytropic law (2.13),
k = 1.4).  Error = max over 200 fixed times (output.interval = 0.6 us) of |R - R_ref|/R_max,
each model against its OWN tight reference (the same model and grid at rtol = atol = 1e-12 with
the same method family), so it measures the time integration, not the model or grid error.
Time = minimum per solve of `hyperbubble run --repeat` with the series at those 200 times
(written with -o), and of a summary-only run.  Thermal methods: cvode (SUNDIALS CVODE's BDF with its own
settings), cvode_tight (the same, its Newton iteration to 0.003 of the error
weights and the Jacobian at most 10 steps old: the default for thermal scenes), the Rosenbrock
methods rodas4 and rodas5p (hb_ros.c) and GSL's msbdf, rk4imp, bsimp, rk2imp; the
thermal reference is msbdf's for all of them.  The cost at a target error is the cheapest
tolerance on the grid whose error is at most the target; the ratio thermal/polytropic at equal
error is the issue's speed criterion (at most 10).

    python3 bench/thermal_bench.py [--doc] [--cli PATH] [--no-build] [--methods m1,m2] [--rounds K]
(also bench/run --thermal ...).  Builds build-bench/ (Release) like bench/run unless --cli or
--no-build; --doc writes docs/thermal_performance.md.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench  # noqa: E402  (build(), ROOT, CLI)

SCENE = "examples/imrv2_bubtherm.toml"
TOLS = [10.0 ** (-e / 2) for e in range(8, 21)]  # 1e-4 ... 1e-10
SLOW = 3.0  # s per solve: a configuration stops tightening past this
REF_TOL = 1e-12
TARGETS = [1e-3, 1e-4, 1e-5, 1e-6]
INTERVAL = 0.6e-6
BUDGET = 0.4  # s of repeated solves per configuration


def polytropic_scene(src: str, dst: str) -> None:
    """The scene without its [thermal] table (comments and keys up to the next table)."""
    out, skip = [], False
    with open(src, encoding="utf-8") as f:
        for line in f:
            s = line.strip()
            if s.startswith("["):
                skip = s == "[thermal]"
            if not skip:
                out.append(line)
    with open(dst, "w", encoding="utf-8") as f:
        f.writelines(out)


def run(cli: str, scene: str, sets: list[str], series: str | None, repeat: int = 1) -> dict:
    cmd = [cli, "run", scene]
    for s in sets:
        cmd += ["--set", s]
    if series is not None:
        cmd += ["-o", series]
    if repeat > 1:
        cmd += ["--repeat", str(repeat)]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: rc {r.returncode}\n{r.stderr}")
    return json.loads(r.stdout)


def radii(path: str) -> list[float]:
    with open(path, encoding="utf-8") as f:
        return [float(row["R_m"]) for row in csv.DictReader(f)]


def timed(cli: str, scene: str, sets: list[str], series: str | None) -> tuple[float, dict]:
    t0 = time.perf_counter()
    s = run(cli, scene, sets, series, 2)
    dt = s.get("time_per_solve_s", time.perf_counter() - t0)
    rep = max(3, min(5000, int(BUDGET / max(dt, 1e-7))))
    s = run(cli, scene, sets, series, rep)
    return s["time_per_solve_s"], s


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", help="hyperbubble to use (default: build-bench/, built Release)")
    ap.add_argument("--no-build", action="store_true")
    ap.add_argument("--methods", default="cvode,cvode_tight,msbdf,rk4imp,bsimp,rk2imp",
                    help="methods for the thermal runs (cvode: SUNDIALS CVODE, "
                    "cvode_tight: its tight Newton variant, the default for thermal scenes; "
                    "rodas5p, rodas4: the Rosenbrock stepper of hb_ros.c; the others GSL's)")
    ap.add_argument("--points", default="25,32", help="thermal.bubble_points values")
    ap.add_argument("--baseline-cli", help="another hyperbubble (e.g. an older build) whose "
                    "thermal msbdf runs join the table, labelled 'baseline'")
    ap.add_argument("--rounds", type=int, default=1, help="time every point this many times, "
                    "round after round over all configurations, and keep each minimum (on a "
                    "shared machine the load drifts over minutes: a single pass can time one "
                    "configuration in a busy minute and its comparison in a quiet one)")
    ap.add_argument("--doc", action="store_true", help="write docs/thermal_performance.md")
    a = ap.parse_args()
    cli = a.cli or bench.CLI
    if a.cli is None and not a.no_build:
        bench.build()
    tmp = tempfile.mkdtemp(prefix="hb_thermal_bench_")
    therm = os.path.join(bench.ROOT, SCENE)
    poly = os.path.join(tmp, "bubtherm_polytropic.toml")
    polytropic_scene(therm, poly)
    ser = os.path.join(tmp, "series.csv")
    base = [f"output.interval={INTERVAL!r}"]
    rmax = 225e-6

    # configurations: label -> (scene, fixed sets)
    confs: dict[str, tuple[str, list[str], str]] = {}
    for m in ("rk8pd", "msbdf"):
        confs[f"polytropic {m}"] = (poly, base + [f"solve.method={m}"], cli)
    for n in [int(x) for x in a.points.split(",")]:
        if a.baseline_cli:
            confs[f"baseline thermal N={n} msbdf"] = (
                therm, base + ["solve.method=msbdf", f"thermal.bubble_points={n}"], a.baseline_cli)
        for m in a.methods.split(","):
            confs[f"thermal N={n} {m}"] = (therm, base + [f"solve.method={m}",
                                                          f"thermal.bubble_points={n}"], cli)
    rows: dict[str, list[tuple[float, float, float, float, int]]] = {}
    for lab, (scene, sets, exe) in confs.items():
        # the reference: rk8pd for the polytropic runs; for the thermal grid, msbdf (the
        # explicit methods are not offered) at the tight tolerance
        ref_m = "rk8pd" if lab.startswith("polytropic") else "msbdf"
        rs = [s for s in sets if not s.startswith("solve.method")] + [
            f"solve.method={ref_m}", f"solve.rtol={REF_TOL!r}", f"solve.atol={REF_TOL!r}"]
        run(exe, scene, rs, ser)
        ref = radii(ser)
        rows[lab] = []
        for t in TOLS:
            ts = sets + [f"solve.rtol={t!r}", f"solve.atol={t!r}"]
            try:
                run(exe, scene, ts, ser)
            except RuntimeError as exc:
                print(f"{lab} rtol {t:.1e}: failed ({str(exc).splitlines()[-1]})", flush=True)
                continue
            r = radii(ser)
            err = max(abs(x - y) for x, y in zip(r, ref)) / rmax if len(r) == len(ref) else 1.0
            dt, s = timed(exe, scene, ts, ser)
            dt0, _ = timed(exe, scene, ts, None)
            rows[lab].append((t, err, dt, dt0, int(s.get("rhs_evals", 0))))
            print(f"{lab:28s} rtol {t:.1e}  err {err:.2e}  {dt * 1e3:9.3f} ms  "
                  f"(summary only {dt0 * 1e3:9.3f} ms)  steps {s.get('steps')}", flush=True)
            if dt > SLOW:
                break

    for rnd in range(2, a.rounds + 1):
        for lab, (scene, sets, exe) in confs.items():
            for k, (t, err, dt, dt0, nf) in enumerate(rows[lab]):
                ts = sets + [f"solve.rtol={t!r}", f"solve.atol={t!r}"]
                dt = min(dt, timed(exe, scene, ts, ser)[0])
                dt0 = min(dt0, timed(exe, scene, ts, None)[0])
                rows[lab][k] = (t, err, dt, dt0, nf)
        print(f"round {rnd} of {a.rounds} done", flush=True)

    out: list[str] = []

    def say(line: str = "") -> None:
        print(line)
        out.append(line)

    say(f"hyperbubble: `{os.path.relpath(cli, bench.ROOT) if a.cli is None else 'given by --cli'}`"
        + (" with a baseline build (`--baseline-cli`)" if a.baseline_cli else "")
        + f". Machine load {os.getloadavg()[0]:.1f} (2 shared cores); times are minima per solve"
        + (f", over {a.rounds} rounds of every point." if a.rounds > 1 else "."))
    say()
    say("**Cost at equal error** (the cheapest tolerance whose error meets the target; time "
        "with the 200-point series, and in brackets summary only; ratio = thermal / "
        "polytropic rk8pd):")
    say()
    say("| configuration | " + " | ".join(f"err <= {e:g}" for e in TARGETS) + " |")
    say("|---" * (len(TARGETS) + 1) + "|")

    def cheapest(lab: str, e: float) -> tuple[float, float] | None:
        ok = [(dt, dt0) for t, err, dt, dt0, _ in rows[lab] if err <= e]
        return min(ok) if ok else None

    polyref = {e: cheapest("polytropic rk8pd", e) for e in TARGETS}
    for lab in rows:
        cells = []
        for e in TARGETS:
            c = cheapest(lab, e)
            if c is None:
                cells.append("not reached")
                continue
            cell = f"{c[0] * 1e3:.3g} ms ({c[1] * 1e3:.3g})"
            if not lab.startswith("polytropic rk8pd") and polyref[e] is not None:
                cell += f", **{c[0] / polyref[e][0]:.0f}x** ({c[1] / polyref[e][1]:.0f}x)"
            cells.append(cell)
        say(f"| {lab} | " + " | ".join(cells) + " |")
    say()
    say("Work-precision data (error = max |R - R_ref|/R_max at 200 times):")
    say()
    say("| configuration | rtol = atol | error | ms per solve (series) | ms (summary) | RHS evals |")
    say("|---|---|---|---|---|---|")
    for lab, rr in rows.items():
        for t, err, dt, dt0, nf in rr:
            say(f"| {lab} | {t:.1e} | {err:.2e} | {dt * 1e3:.4g} | {dt0 * 1e3:.4g} | {nf} |")
    if a.doc:
        doc = os.path.join(bench.ROOT, "docs", "thermal_performance.md")
        with open(doc, "w", encoding="utf-8") as f:
            f.write("# Thermal against polytropic runs at equal error\n\n")
            f.write("Written by `python3 bench/thermal_bench.py --doc` (`bench/run --thermal "
                    "--doc`); do not edit by hand, rerun it. " + __doc__.split("\n\n")[1]
                    .replace("\n", " ") + "\n\n")
            f.write("\n".join(out) + "\n")
        print(f"wrote {doc}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
