"""The headline ratios of bench/run for two builds, in one run: did a change slow anything down?

    bench/compare_builds.py REF        (REF: a commit, e.g. the main a change started from)

Builds REF (a detached git worktree in build-compare/ref-src) and the working tree, both
Release, in build-compare/{ref,head}.  For each scene of bench/bench.py and each target error
(1e-6, 1e-9) it takes the configurations bench/run chose (bench/results.csv: the cheapest GSL
stepper of the generic runtime and the cheapest specialised solver that reached the target),
and times the four of them -- GSL and specialised, REF and HEAD -- alternately, 7 rounds, each
keeping its minimum (`--repeat` inside one process).  The speed-up is GSL time / specialised
time, as in docs/performance.md; the table gives it for both builds and their relative
difference.  Writes bench/compare_builds.md.  About 5 minutes on 2 cores after the builds.
"""

from __future__ import annotations

import csv
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORK = os.path.join(ROOT, "build-compare")
ROUNDS = 7
TARGETS = [1e-6, 1e-9]


def scenes() -> list[tuple[str, str]]:
    # the scene list of bench/bench.py, so that the two never differ
    import bench  # noqa: E402  (bench/bench.py; importing it runs nothing)
    return bench.SCENES


def run(cmd: list[str], **kw) -> str:
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode not in (0, 1):
        raise RuntimeError(f"{' '.join(cmd)}: rc {r.returncode}\n{r.stderr[-2000:]}")
    return r.stdout


def build(src: str, bdir: str) -> str:
    print(f"compare: building {src} in {bdir}", flush=True)
    subprocess.run(["cmake", "-S", src, "-B", bdir, "-DCMAKE_BUILD_TYPE=Release",
                    "-DHB_BUILD_TESTS=OFF"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", bdir, "--target", "hyperbubble", "-j", "2"], check=True,
                   stdout=subprocess.DEVNULL)
    return os.path.join(bdir, "src", "hyperbubble")


def chosen(rows: list[dict], label: str, target: float) -> tuple[dict, dict] | None:
    def best(path: str, methods: set[str]) -> dict | None:
        c = [r for r in rows if r["scene"] == label and r["path"] == path and r["method"] in methods
             and r["status"] == "ok" and float(r["error"]) <= target]
        return min(c, key=lambda r: float(r["time_per_solve_s"])) if c else None
    g = best("generic", {"rkf45", "rkck", "rk8pd", "msbdf"})
    s = best("specialised", {"dopri5", "tsit5", "vern65", "dop853"})
    return (g, s) if g and s else None


def solve_time(cmd: list[str], rtol: float, guess: float) -> float:
    rep = max(3, min(20000, int(0.1 / max(guess, 1e-7))))
    out = run(cmd + ["--set", f"solve.rtol={rtol!r}", "--set", f"solve.atol={rtol!r}",
                     "--repeat", str(rep)])
    return float(json.loads(out).get("time_per_solve_s", math.inf))


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    ref = sys.argv[1]
    os.makedirs(WORK, exist_ok=True)
    ref_src = os.path.join(WORK, "ref-src")
    if os.path.isdir(ref_src):
        subprocess.run(["git", "-C", ROOT, "worktree", "remove", "--force", ref_src], check=True)
    subprocess.run(["git", "-C", ROOT, "worktree", "add", "--detach", ref_src, ref], check=True,
                   stdout=subprocess.DEVNULL)
    sha = run(["git", "-C", ref_src, "rev-parse", "--short", "HEAD"]).strip()
    head = run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"]).strip()
    clis = {"ref": build(ref_src, os.path.join(WORK, "ref")),
            "head": build(ROOT, os.path.join(WORK, "head"))}
    # each CLI compiles from its own source tree (a CLI older than `python3 -P` imports the
    # derive/ of its working directory)
    srcs = {"ref": ref_src, "head": ROOT}
    with open(os.path.join(ROOT, "bench", "results.csv"), newline="") as fp:
        rows = list(csv.DictReader(fp))
    table = []
    for label, scene in scenes():
        sp = os.path.join(ROOT, scene)
        exes = {}
        for b, cli in clis.items():
            exes[b] = os.path.join(WORK, b, f"solver_{label}")
            subprocess.run([cli, "compile", sp, "-o", exes[b]], check=True, cwd=srcs[b],
                           stdout=subprocess.DEVNULL)
        for target in TARGETS:
            pick = chosen(rows, label, target)
            if pick is None:
                continue
            g, s = pick
            cfgs = {}
            for b in clis:
                cfgs[(b, "gsl")] = ([clis[b], "run", sp, "--set", f"solve.method={g['method']}"],
                                    float(g["rtol"]), float(g["time_per_solve_s"]))
                cfgs[(b, "spec")] = ([exes[b], sp, "--method", s["method"]], float(s["rtol"]),
                                     float(s["time_per_solve_s"]))
            tmin = {k: math.inf for k in cfgs}
            for _ in range(ROUNDS):
                for k, (cmd, rtol, guess) in cfgs.items():
                    tmin[k] = min(tmin[k], solve_time(cmd, rtol, guess))
            sp_ref = tmin[("ref", "gsl")] / tmin[("ref", "spec")]
            sp_head = tmin[("head", "gsl")] / tmin[("head", "spec")]
            row = {"scene": label, "target": target, "gsl": f"{g['method']} {float(g['rtol']):.3g}",
                   "spec": f"{s['method']} {float(s['rtol']):.3g}", "ref": sp_ref, "head": sp_head,
                   "diff": sp_head / sp_ref - 1.0,
                   "spec_us": (1e6 * tmin[("ref", "spec")], 1e6 * tmin[("head", "spec")]),
                   "gsl_us": (1e6 * tmin[("ref", "gsl")], 1e6 * tmin[("head", "gsl")])}
            table.append(row)
            print(f"compare: {label} {target:g}: speed-up {sp_ref:.3f} ({sha}) -> {sp_head:.3f} "
                  f"(HEAD {head}), {100 * row['diff']:+.1f}%", flush=True)
    out = os.path.join(ROOT, "bench", "compare_builds.md")
    with open(out, "w") as fp:
        fp.write(f"# bench/compare_builds.py {ref}: {sha} against HEAD {head}\n\n")
        fp.write("Written by bench/compare_builds.py, one run; speed-up = generic GSL time / "
                 f"specialised time at the configurations of bench/results.csv, minimum of "
                 f"{ROUNDS} interleaved rounds.\n\n")
        fp.write("| scene | target | GSL | specialised | GSL µs ref / head | spec µs ref / head "
                 "| speed-up ref | speed-up head | difference |\n|---|---|---|---|---|---|---|---|---|\n")
        for r in table:
            fp.write(f"| {r['scene']} | {r['target']:g} | {r['gsl']} | {r['spec']} | "
                     f"{r['gsl_us'][0]:.1f} / {r['gsl_us'][1]:.1f} | "
                     f"{r['spec_us'][0]:.1f} / {r['spec_us'][1]:.1f} | {r['ref']:.3f} | "
                     f"{r['head']:.3f} | {100 * r['diff']:+.1f}% |\n")
        worst = min((r["diff"] for r in table), default=math.nan)
        fp.write(f"\nLargest slowdown of the speed-up: {100 * worst:+.1f}%.\n")
    print(f"compare: wrote {out}")
    subprocess.run(["git", "-C", ROOT, "worktree", "remove", "--force", ref_src], check=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
