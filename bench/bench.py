"""Work-precision benchmark of hyperbubble.  Run through bench/run.

Every number is measured here, in one run: the reference solutions, the errors, the times per
solve (the minimum over repeats inside one process, `--repeat`), RHS counts and costs, and the
fig-4 map.  Outputs: bench/results.csv, bench/rhs_cost.csv, bench/fig4.csv,
bench/work_precision.png (if matplotlib is available) and docs/performance.md.
"""

from __future__ import annotations

import csv
import json
import math
import os
import platform
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.path.join(ROOT, "build-bench")
OUT = os.path.join(BUILD, "bench")
CLI = os.path.join(BUILD, "src", "hyperbubble")
QUICK = "--quick" in sys.argv

SCENES = [  # (label, scene file)
    ("rayleigh_neo_hookean", "examples/rayleigh_collapse_neo_hookean.toml"),
    ("rayleigh_newtonian", "examples/rayleigh_collapse_newtonian.toml"),
    ("rayleigh_linear_elastic", "examples/rayleigh_collapse_linear_elastic.toml"),
    ("rayleigh_yang_church", "examples/rayleigh_collapse_yang_church.toml"),
    ("harmonic_282kHz_neo_hookean", "examples/harmonic_282kHz_neo_hookean.toml"),
]
GSL = ["rkf45", "rkck", "rk8pd", "msbdf"]
OURS = ["dopri5", "tsit5", "vern65", "dop853"]
if QUICK:
    TOLS = [1e-3, 1e-6, 1e-9, 1e-12]
else:
    TOLS = [10.0 ** (-e / 2) for e in range(6, 27)]  # 1e-3, 3.2e-4, ..., 1e-13
TIME_BUDGET = 0.05 if QUICK else 0.12  # s of repeated solves per configuration
TARGETS = [1e-6, 1e-9]


def sh(cmd: list[str], **kw) -> str:
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=120, **kw)
    except subprocess.TimeoutExpired as exc:
        raise RuntimeError(f"{' '.join(cmd)}: timed out") from exc
    if r.returncode not in (0, 1):
        raise RuntimeError(f"{' '.join(cmd)}: rc {r.returncode}\n{r.stderr}")
    return r.stdout


def build() -> None:
    print("bench: configuring and building (Release) in build-bench/", flush=True)
    subprocess.run(["cmake", "-S", ROOT, "-B", BUILD, "-DCMAKE_BUILD_TYPE=Release",
                    "-DHB_BUILD_TESTS=OFF"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", BUILD, "--target", "hyperbubble", "-j", "2"], check=True,
                   stdout=subprocess.DEVNULL)
    os.makedirs(OUT, exist_ok=True)


def compile_solver(scene: str, name: str, free: str | None = None) -> str:
    exe = os.path.join(OUT, name)
    cmd = [CLI, "compile", os.path.join(ROOT, scene), "-o", exe]
    if free:
        cmd += ["--free", free]
    subprocess.run(cmd, check=True)
    return exe


def run_summary(cmd: list[str]) -> dict:
    return json.loads(sh(cmd))


def solve(exe_cmd: list[str], rtol: float, repeat: int) -> dict:
    sets = ["--set", f"solve.rtol={rtol!r}", "--set", f"solve.atol={rtol!r}"]
    return run_summary(exe_cmd + sets + ["--repeat", str(repeat)])


def timed(exe_cmd: list[str], rtol: float) -> dict:
    """Probe once, then repeat for about TIME_BUDGET seconds; time = min over the repeats."""
    t0 = time.perf_counter()
    probe = solve(exe_cmd, rtol, 2)
    dt = probe.get("time_per_solve_s", time.perf_counter() - t0)
    rep = max(3, min(20000, int(TIME_BUDGET / max(dt, 1e-7))))
    if dt > 2.0:
        return probe
    return solve(exe_cmd, rtol, rep)


def rel(a: float | None, b: float) -> float:
    if a is None:
        return math.inf
    return abs(a - b) / abs(b)


def reference(label: str, scene: str, exe: str) -> dict:
    """rk8pd (GSL) at rtol = atol = 1e-14 and dop853 (ours, specialised) at the same: the
    reference is rk8pd's; the agreement of the two states its verified digits."""
    a = run_summary([CLI, "run", scene, "--set", "solve.method=rk8pd", "--set", "solve.rtol=1e-14",
                     "--set", "solve.atol=1e-14"])
    b = run_summary([exe, scene, "--method", "dop853", "--set", "solve.rtol=1e-14", "--set",
                     "solve.atol=1e-14"])
    c = run_summary([CLI, "run", scene, "--set", "solve.method=vern65", "--set",
                     "solve.rtol=1e-14", "--set", "solve.atol=1e-14"])
    d = max(rel(b["R_min"], a["R_min"]), rel(b["R_final"], a["R_final"]),
            rel(c["R_min"], a["R_min"]), rel(c["R_final"], a["R_final"]))
    return {"label": label, "R_min": a["R_min"], "R_final": a["R_final"], "agreement": d,
            "digits": -math.log10(max(d, 1e-17))}


def work_precision(rows: list[dict], refs: dict, rhs_cost: dict) -> None:
    for label, scene in SCENES:
        sp = os.path.join(ROOT, scene)
        exe = os.path.join(OUT, "solver_" + label)
        configs = [("generic", m, [CLI, "run", sp, "--set", f"solve.method={m}"]) for m in GSL + OURS]
        configs += [("specialised", m, [exe, sp, "--method", m]) for m in OURS]
        for path, m, cmd in configs:
            for tol in TOLS:
                try:
                    s = timed(cmd, tol)
                except (RuntimeError, json.JSONDecodeError) as exc:
                    print(f"bench: {label} {path} {m} {tol:g}: {exc}", file=sys.stderr)
                    continue
                ref = refs[label]
                er_min, er_fin = rel(s.get("R_min"), ref["R_min"]), rel(s.get("R_final"), ref["R_final"])
                t = s.get("time_per_solve_s", math.nan)
                rows.append({"scene": label, "path": path, "method": m, "rtol": tol, "atol": tol,
                             "status": s["status"], "time_per_solve_s": t, "rhs_evals": s["rhs_evals"],
                             "steps": s["steps"], "rejected_steps": s["rejected_steps"],
                             "ns_per_rhs_incl_stepper": 1e9 * t / max(s["rhs_evals"], 1),
                             "err_R_min": er_min, "err_R_final": er_fin,
                             "error": max(er_min, er_fin) if s["status"] == "ok" else math.inf})
            print(f"bench: {label:28s} {path:11s} {m:7s} done", flush=True)


def cheapest(rows, scene, path, method, target, key="time_per_solve_s"):
    """Smallest `key` among the sweep's runs of this method with error <= target (None if
    none reaches it): the cost of reaching that error at the tolerances tried."""
    c = [r[key] for r in rows if r["scene"] == scene and r["path"] == path and r["method"] == method
         and r["error"] <= target and r["status"] == "ok"]
    return min(c) if c else None


def interleaved(rows: list[dict]) -> list[dict]:
    """The headline ratios again, robust to a loaded machine: for each scene and target error,
    the cheapest GSL configuration and the cheapest specialised one (method and tolerance from
    the sweep) are re-timed alternately, 5 rounds, and each keeps its minimum."""
    out = []
    for label, scene in SCENES:
        sp = os.path.join(ROOT, scene)
        exe = os.path.join(OUT, "solver_" + label)
        for target in TARGETS:
            def best(path, methods):
                c = [r for r in rows if r["scene"] == label and r["path"] == path and
                     r["method"] in methods and r["status"] == "ok" and r["error"] <= target]
                return min(c, key=lambda r: r["time_per_solve_s"]) if c else None
            g = best("generic", GSL)
            sb = best("specialised", OURS)
            sd = best("specialised", ["dop853"])
            ob = best("generic", OURS)
            if not (g and sb):
                continue
            cfgs = {"gsl": ([CLI, "run", sp, "--set", f"solve.method={g['method']}"], g),
                    "spec": ([exe, sp, "--method", sb["method"]], sb),
                    "spec_dop853": ([exe, sp, "--method", "dop853"], sd),
                    "ours_generic": ([CLI, "run", sp, "--set", f"solve.method={ob['method']}"], ob)}
            tmin = {k: math.inf for k in cfgs}
            for _ in range(5):
                for k, (cmd, r) in cfgs.items():
                    if r is None:
                        continue
                    rep = max(3, min(20000, int(0.1 / max(r["time_per_solve_s"], 1e-7))))
                    t = solve(cmd, r["rtol"], rep).get("time_per_solve_s", math.inf)
                    tmin[k] = min(tmin[k], t)
            out.append({"scene": label, "target": target,
                        "gsl_method": g["method"], "gsl_rtol": g["rtol"], "gsl_s": tmin["gsl"],
                        "spec_method": sb["method"], "spec_rtol": sb["rtol"], "spec_s": tmin["spec"],
                        "spec_rhs": sb["rhs_evals"],
                        "dop853_rtol": sd["rtol"] if sd else None, "dop853_s": tmin["spec_dop853"],
                        "ours_method": ob["method"] if ob else None, "ours_s": tmin["ours_generic"]})
            print(f"bench: interleaved {label} {target:g}: GSL {g['method']} {tmin['gsl'] * 1e6:.1f} us, "
                  f"spec {sb['method']} {tmin['spec'] * 1e6:.1f} us", flush=True)
    return out


def fig4(exe: str) -> dict:
    """Errors on a 50 x 50 map (same ranges) against rtol 1e-12; the full 100 x 100 map timed
    for the cheapest configuration that reaches error <= 1e-5 there."""
    n = 10 if QUICK else 50
    fig_scene = os.path.join(ROOT, "bench", "fig4.toml")

    def axes(k):
        return ["--map", f"forcing.frequency=1e4:1e7:{k}", "--map",
                f"medium.parameters.shear_modulus=1:1e7:{k}", "--threads", "2"]

    def amap(method, tol, out, k=n):
        r = json.loads(sh([exe, fig_scene, "--method", method, "--set", f"solve.rtol={tol!r}",
                           "--set", f"solve.atol={tol!r}", "--map-out", out] + axes(k)))
        with open(out, newline="") as fp:
            amp = [float(row["amplitude"]) for row in csv.DictReader(fp)]
        return r, amp

    ref_r, ref = amap("dop853", 1e-12, os.path.join(OUT, "fig4_ref.csv"))
    chk_r, chk = amap("vern65", 1e-12, os.path.join(OUT, "fig4_chk.csv"))
    ref_agree = max(abs(a - b) for a, b in zip(ref, chk))
    res = {"n": n, "ref_wall_s": ref_r["wall_s"], "ref_agreement": ref_agree, "maps": []}
    tols = [1e-5, 1e-6, 1e-7] if not QUICK else [1e-6]
    for m in ["dopri5", "vern65", "dop853"]:
        for tol in tols:
            r, amp = amap(m, tol, os.path.join(OUT, f"fig4_{m}_{tol:g}.csv"))
            err = max(abs(a - b) for a, b in zip(amp, ref))
            res["maps"].append({"method": m, "rtol": tol, "wall_s": r["wall_s"], "failed": r["failed"],
                                "max_abs_err": err, "points": n * n})
            print(f"bench: fig4 {n}x{n} {m} {tol:g}: {r['wall_s']:.3f} s, err {err:.2e}", flush=True)
    ok = [m for m in res["maps"] if m["max_abs_err"] <= 1e-5 and m["failed"] == 0]
    best = min(ok, key=lambda m: m["wall_s"]) if ok else min(res["maps"], key=lambda m: m["max_abs_err"])
    full_n = 20 if QUICK else 100
    r, _ = amap(best["method"], best["rtol"], os.path.join(OUT, "fig4_full.csv"), full_n)
    res["full"] = {"method": best["method"], "rtol": best["rtol"], "points": full_n * full_n,
                   "wall_s": r["wall_s"], "failed": r["failed"], "err_on_50x50": best["max_abs_err"]}
    print(f"bench: fig4 {full_n}x{full_n} {best['method']} {best['rtol']:g}: {r['wall_s']:.3f} s", flush=True)
    # generic runtime: a coarse 10 x 10 subset of the same grid, through the CLI (time per solve
    # measured inside each process with --repeat), extrapolated to the full map on 2 cores
    sub = 10
    tol = 1e-7
    totals = {"generic rk8pd": 0.0, "specialised dop853": 0.0, "specialised dopri5": 0.0}
    for i in range(sub):
        f = 1e4 * (1e3) ** (i / (sub - 1))
        for j in range(sub):
            eta = 1.0 * (1e7) ** (j / (sub - 1))
            sets = ["--set", f"forcing.frequency={f!r}", "--set",
                    f"medium.parameters.shear_modulus={eta!r}", "--set", f"solve.rtol={tol!r}",
                    "--set", f"solve.atol={tol!r}", "--repeat", "3"]
            totals["generic rk8pd"] += run_summary([CLI, "run", fig_scene, "--set", "solve.method=rk8pd"]
                                                   + sets)["time_per_solve_s"]
            for m in ("dop853", "dopri5"):
                totals[f"specialised {m}"] += run_summary([exe, fig_scene, "--method", m]
                                                          + sets)["time_per_solve_s"]
    # the runtime's own sweep command (OpenMP), when this build has it: the full generic map
    res["sweep"] = []
    if "sweep" in sh([CLI, "--help"]):
        for m in ("rk8pd", "dop853"):
            t0 = time.perf_counter()
            r = subprocess.run([CLI, "sweep", fig_scene, "--vary", "forcing.frequency=1e4:1e7:100:log",
                                "--vary", "medium.parameters.shear_modulus=1:1e7:100:log",
                                "--measure", "amplitude", "-o", os.path.join(OUT, f"sweep_{m}.csv"),
                                "--set", f"solve.method={m}", "--set", f"solve.rtol={tol!r}",
                                "--set", f"solve.atol={tol!r}", "-j", "2", "--quiet"],
                               capture_output=True, text=True)
            wall = time.perf_counter() - t0
            res["sweep"].append({"method": m, "rtol": tol, "wall_s": wall, "rc": r.returncode})
            print(f"bench: hyperbubble sweep 100x100 {m} {tol:g}: {wall:.2f} s (rc {r.returncode})", flush=True)
    res["subset"] = {"rtol": tol, "points": sub * sub, "cpu_s": totals,
                     "extrapolated_wall_s_2cores": {k: v * 100 / 2 for k, v in totals.items()}}
    return res


def plot(rows: list[dict]) -> str:
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("bench: matplotlib not found (apt-get install python3-matplotlib): no plot")
        return ""
    fig, axs = plt.subplots(2, 3, figsize=(16, 9.5))
    styles = {"generic": "--", "specialised": "-"}
    colors = {"rkf45": "tab:gray", "rkck": "tab:brown", "rk8pd": "tab:red", "msbdf": "tab:pink",
              "dopri5": "tab:blue", "tsit5": "tab:cyan", "vern65": "tab:green", "dop853": "tab:purple"}
    for ax, (label, _) in zip(axs.flat, SCENES):
        for path in ("generic", "specialised"):
            for m in GSL + OURS:
                pts = sorted((r["error"], r["time_per_solve_s"]) for r in rows
                             if r["scene"] == label and r["path"] == path and r["method"] == m
                             and r["status"] == "ok" and r["error"] > 0 and math.isfinite(r["error"]))
                if pts:
                    ax.loglog([p[0] for p in pts], [p[1] for p in pts], styles[path], marker=".",
                              color=colors[m], label=f"{m} ({path})")
        ax.set_title(label)
        ax.set_xlabel("error = max rel. err of R_min, R(t_end)")
        ax.set_ylabel("time per solve [s]")
        ax.grid(True, which="both", alpha=0.3)
    axs.flat[0].legend(fontsize=7, ncol=2)
    axs.flat[-1].axis("off")
    fig.suptitle("hyperbubble work-precision (dashed: generic runtime, solid: specialised)")
    fig.tight_layout()
    out = os.path.join(ROOT, "bench", "work_precision.png")
    fig.savefig(out, dpi=90)
    return out


def fmt(x, d=3):
    if x is None:
        return "–"
    if isinstance(x, float):
        return f"{x:.{d}g}"
    return str(x)


def write_doc(rows, refs, costs, f4, png, elapsed, inter=None):
    L = []
    w = L.append
    w("# Performance\n")
    w("Written by `bench/run` (bench/bench.py) — do not edit by hand; rerun it. "
      f"Machine: {platform.machine()}, {os.cpu_count()} cores, {platform.platform()}; "
      f"compiler flags -O3 (Release); total benchmark time {elapsed:.0f} s. "
      "All ratios below come from this one run; the machine is shared and noisy, so each time is "
      "the minimum over repeats inside one process (`--repeat`).\n")
    w("## Method\n")
    w("Error = max(relative error of R_min (the located minimum, not a step-point sample), "
      "relative error of R(t_end)) against a reference the benchmark computes itself: GSL rk8pd at "
      "rtol = atol = 1e-14, checked against our dop853 (specialised) and vern65 (generic) at the "
      "same tolerance. Tolerances swept: rtol = atol from 1e-3 to 1e-13 "
      f"({len(TOLS)} values). \"generic\" = `hyperbubble run` (RHS through a function pointer, GSL "
      "or src/rk library steppers); \"specialised\" = `hyperbubble compile` output (RHS folded and "
      "inlined into hb_rk_inline.h, dim 2).\n")
    w("| scene | R_min (ref) | R(t_end) (ref) | reference agreement | verified digits |")
    w("|---|---|---|---|---|")
    for label, _ in SCENES:
        r = refs[label]
        w(f"| {label} | {r['R_min']:.15g} | {r['R_final']:.15g} | {r['agreement']:.1e} | {r['digits']:.1f} |")
    w("")
    w("Errors below about 10× the agreement are not resolved by the reference.\n")
    w("## Cost of one RHS evaluation\n")
    w("`--time-rhs`: the generic `hb_rhs` through a function pointer vs the specialised one, over "
      "1024 states, min of 5 passes. The last columns are whole solves: time per solve / RHS "
      "evaluations (stepper work included), dop853 at rtol 1e-9.\n")
    w("| scene | generic RHS [ns] | specialised RHS [ns] | ratio | generic dop853 solve [ns/RHS] | specialised dop853 solve [ns/RHS] | GSL rk8pd solve [ns/RHS] |")
    w("|---|---|---|---|---|---|---|")
    for label, _ in SCENES:
        c = costs[label]

        def per(path, m):
            rr = [r for r in rows if r["scene"] == label and r["path"] == path and r["method"] == m
                  and abs(math.log10(r["rtol"]) + 9) < 1e-9]
            return rr[0]["ns_per_rhs_incl_stepper"] if rr else None
        w(f"| {label} | {c['ns_generic']:.3g} | {c['ns_specialised']:.3g} | "
          f"{c['ns_generic'] / c['ns_specialised']:.2f} | {fmt(per('generic', 'dop853'))} | "
          f"{fmt(per('specialised', 'dop853'))} | {fmt(per('generic', 'rk8pd'))} |")
    w("")
    w("## Time to reach an error\n")
    w("Cheapest run of each method in the sweep whose error is ≤ the target (µs per solve; – = "
      "never reached, or failed). Because tolerances are half a decade apart, each entry is "
      "within a factor ~1.5 of the method's continuous work-precision curve.\n")
    ratios = []
    for target in TARGETS:
        w(f"### error ≤ {target:g}\n")
        hdr = ["scene"] + [f"{m} (GSL)" for m in GSL] + [f"{m} (generic)" for m in OURS] + \
              [f"{m} (spec.)" for m in OURS]
        w("| " + " | ".join(hdr) + " |")
        w("|" + "---|" * len(hdr))
        for label, _ in SCENES:
            cells = [label]
            for path, ms in (("generic", GSL), ("generic", OURS), ("specialised", OURS)):
                for m in ms:
                    t = cheapest(rows, label, path, m, target)
                    cells.append(fmt(t * 1e6 if t else None))
            w("| " + " | ".join(cells) + " |")
            g = {m: cheapest(rows, label, "generic", m, target) for m in GSL}
            gbest = min((v, k) for k, v in g.items() if v) if any(g.values()) else (None, None)
            s = {m: cheapest(rows, label, "specialised", m, target) for m in OURS}
            sbest = min((v, k) for k, v in s.items() if v) if any(s.values()) else (None, None)
            nrhs = [cheapest(rows, label, p, m, target, "rhs_evals") for p in ("generic", "specialised")
                    for m in OURS]
            nrhs = [n for n in nrhs if n]
            floor = min(nrhs) * costs[label]["ns_specialised"] * 1e-9 if nrhs else None
            ratios.append({"scene": label, "target": target, "gsl_best": gbest, "spec_best": sbest,
                           "spec_dop853": s.get("dop853"), "floor": floor,
                           "floor_rhs": min(nrhs) if nrhs else None})
        w("")
    w("## Ratios against the targets\n")
    w("Speed-up = (best GSL stepper's time, generic runtime) / (specialised solver's time), at equal "
      "error; floor = (fewest RHS evaluations any of our methods needed to reach the error) × "
      "(specialised RHS cost); target: speed-up ≥ 2, specialised ≤ 1.3 × floor.\n")
    w("| scene | error ≤ | best GSL (µs) | best specialised (µs) | speed-up | specialised dop853 (µs) | speed-up dop853 | floor (µs) | best spec. / floor |")
    w("|---|---|---|---|---|---|---|---|---|")
    for r in ratios:
        gb, sb = r["gsl_best"], r["spec_best"]
        sd = r["spec_dop853"]
        su = gb[0] / sb[0] if gb[0] and sb[0] else None
        sud = gb[0] / sd if gb[0] and sd else None
        fl = sb[0] / r["floor"] if sb[0] and r["floor"] else None
        w(f"| {r['scene']} | {r['target']:g} | {fmt(gb[0] * 1e6 if gb[0] else None)} ({gb[1]}) | "
          f"{fmt(sb[0] * 1e6 if sb[0] else None)} ({sb[1]}) | {fmt(su)} | {fmt(sd * 1e6 if sd else None)} | "
          f"{fmt(sud)} | {fmt(r['floor'] * 1e6 if r['floor'] else None)} | {fmt(fl)} |")
    w("")
    if inter:
        w("### The same ratios, re-timed interleaved\n")
        w("The sweep's timings are taken minutes apart on a shared machine. Here the chosen "
          "configurations (the cheapest per path that reached the error in the sweep) are "
          "re-timed alternately, 5 rounds, minimum kept. These are the headline ratios.\n")
        w("| scene | error ≤ | GSL best (method, rtol) | µs | specialised best (method, rtol) | µs | speed-up | specialised dop853 µs | speed-up dop853 | floor µs | spec. / floor |")
        w("|---|---|---|---|---|---|---|---|---|---|---|")
        for r in inter:
            nr = [x for x in ratios if x["scene"] == r["scene"] and x["target"] == r["target"]]
            fl = nr[0]["floor"] if nr and nr[0]["floor"] else None
            w(f"| {r['scene']} | {r['target']:g} | {r['gsl_method']}, {r['gsl_rtol']:.2g} | {r['gsl_s'] * 1e6:.3g} | "
              f"{r['spec_method']}, {r['spec_rtol']:.2g} | {r['spec_s'] * 1e6:.3g} | {r['gsl_s'] / r['spec_s']:.2f} | "
              f"{fmt(r['dop853_s'] * 1e6 if math.isfinite(r['dop853_s']) else None)} | "
              f"{fmt(r['gsl_s'] / r['dop853_s'] if math.isfinite(r['dop853_s']) else None)} | "
              f"{fmt(fl * 1e6 if fl else None)} | {fmt(r['spec_s'] / fl if fl else None)} |")
        w("")
    w("## Generic runtime: our steppers against GSL's best at equal error\n")
    w("(time of GSL's best stepper / time of ours, both through `hyperbubble run`; > 1: ours faster.) "
      "These are the numbers for the \"Measured:\" lines of src/rk/hb_rk.h.\n")
    w("| scene | error ≤ | " + " | ".join(OURS) + " |")
    w("|---|---|" + "---|" * len(OURS))
    for target in TARGETS:
        for label, _ in SCENES:
            g = [cheapest(rows, label, "generic", m, target) for m in GSL]
            g = [x for x in g if x]
            cells = []
            for m in OURS:
                t = cheapest(rows, label, "generic", m, target)
                cells.append(fmt(min(g) / t if g and t else None))
            w(f"| {label} | {target:g} | " + " | ".join(cells) + " |")
    w("")
    w("## Default method for `hyperbubble run`\n")
    dflt = [r for r in rows if r["path"] == "generic" and r["method"] == "rk8pd" and
            abs(math.log10(r["rtol"]) + 10) < 1e-9]
    w("Current default (docs/design.md): rk8pd, rtol 1e-10, atol 1e-12. Closest sweep point "
      "(rk8pd, rtol = atol = 1e-10):\n")
    w("| scene | error | time per solve (µs) |")
    w("|---|---|---|")
    for r in dflt:
        w(f"| {r['scene']} | {r['error']:.2e} | {r['time_per_solve_s'] * 1e6:.3g} |")
    w("")
    w("Recommendation: see the summary at the end of this file.\n")
    if f4:
        w("## Fig. 4 frequency-response map\n")
        w("\nThe `hyperbubble sweep` command of the bundled scene against the hand-written baseline "
          "(wall, cold and warm cache, -j 1 and -j 2, map error, scaling, tolerance study) is in "
          "[sweep_performance.md](sweep_performance.md) (`bench/run --sweep --doc`); `run` at equal "
          "error, the compiled solver against generic rk8pd, in [run_speed.md](run_speed.md) "
          "(`bench/run --run-speed --doc`); thread and MPI scaling in "
          "[sweep_scaling.md](sweep_scaling.md) (`bench/sweep_scaling.py --doc`).\n\n")
        w(f"{f4['n']} × {f4['n']} log-spaced points, f = 10 kHz … 10 MHz, η = 1 Pa … 10 MPa; "
          "neo-Hookean, R0 = 10 µm, k = 1, μ = 1 cP, S = 0.05 N/m, p_v = 2300 Pa, c = 1500 m/s, "
          "p0 = 1 bar, driving amplitude 0.8 bar, Keller–Miksis, 15 cycles from rest "
          "(bench/fig4.toml). Amplitude = mean over the forcing periods of the latter half of "
          "(R_max − R0)/R0, R_max the largest located maximum in that period (so that a small ripple "
          "maximum, found or not depending on the tolerance, does not move the mean). One specialised solver compiled with `--free forcing.frequency,"
          "medium.parameters.shear_modulus`, run with `--map … --threads 2` (all points in one "
          "process, wall time measured inside it). Error = largest absolute amplitude difference "
          "against the same map with dop853 at rtol 1e-12 "
          f"(computed in {f4['ref_wall_s']:.2f} s; it agrees with vern65 at 1e-12 to {f4['ref_agreement']:.1e}).\n")
        w(f"Errors are measured on a {f4['n']} × {f4['n']} map over the same ranges (its reference costs "
          "as much as many full maps); the full 100 × 100 map is then timed for the cheapest "
          "configuration that reached error ≤ 1e-5 there. Extrema are found on the dense output "
          "at 7 interior points of every step (`--probe 7`): without that, a long step of an "
          "8th-order method steps over a maximum–minimum pair of a fast ripple and the amplitude is "
          "off by up to 2·10⁻², and with 3 points dop853 at rtol 1e-7 still missed one pair (the runtime has that limit too, docs/design.md, Known limits).\n")
        w(f"| method | rtol = atol | wall [s] for {f4['n']}×{f4['n']}, 2 threads | max abs error | failed points |")
        w("|---|---|---|---|---|")
        for m in f4["maps"]:
            w(f"| {m['method']} | {m['rtol']:g} | {m['wall_s']:.3f} | {m['max_abs_err']:.2e} | {m['failed']} |")
        w("")
        fu = f4["full"]
        w(f"**Full map, measured:** {fu['points']} points with {fu['method']} at rtol {fu['rtol']:g}: "
          f"**{fu['wall_s']:.2f} s wall on 2 threads** (error {fu['err_on_50x50']:.1e} on the 50 × 50 "
          f"check; target ≤ 1 s at ≤ 1e-5).\n")
        sb = f4["subset"]
        w(f"**Generic runtime vs specialised, per solve (EXTRAPOLATED):** a 10 × 10 subset of the same "
          f"grid (same ranges, so the same share of expensive low-frequency points), each point "
          f"timed inside its own process with `--repeat 3` (minimum), rtol = atol = {sb['rtol']:g}, "
          "events as in `hyperbubble run` (no probes). Sum of the 100 solve times, and ×100/2 for the "
          "100 × 100 map on 2 cores assuming perfect parallelism (which `--map` shows is close):\n")
        for sw in f4.get("sweep", []):
            w(f"**Generic runtime, measured:** `hyperbubble sweep` (the runtime's OpenMP grid command) "
              f"over the full 100 × 100 grid, {sw['method']}, rtol = atol = {sw['rtol']:g}, `-j 2`: "
              f"**{sw['wall_s']:.2f} s wall** (exit {sw['rc']}; its amplitude is the mean over *all* "
              "maxima of the latter half, so its error is not comparable with the column above).\n")
        w("| path | 100 solves [s] | extrapolated 100×100 on 2 cores [s] |")
        w("|---|---|---|")
        for k, v in sb["cpu_s"].items():
            w(f"| {k} | {v:.3f} | {sb['extrapolated_wall_s_2cores'][k]:.1f} |")
        w("")
    if png:
        w("## Work-precision plot\n")
        w("![work-precision](../bench/work_precision.png)\n")
    w("## Files\n")
    w("`bench/results.csv` (every run), `bench/rhs_cost.csv`, `bench/fig4.csv` (maps), "
      "`bench/work_precision.png`.\n")
    return L


def finish(rows, refs, costs, fig_exe, t_start):
    for label, scene in SCENES:  # RHS costs again, next to the interleaved timings
        c = json.loads(sh([os.path.join(OUT, "solver_" + label), os.path.join(ROOT, scene),
                           "--time-rhs", "2000000"]))
        for k in ("ns_generic", "ns_specialised"):
            costs[label][k] = min(costs[label][k], c[k])
    with open(os.path.join(ROOT, "bench", "rhs_cost.csv"), "w", newline="") as fp:
        wr = csv.writer(fp)
        wr.writerow(["scene", "ns_generic", "ns_specialised", "ref_R_min", "ref_R_final", "ref_agreement"])
        for label, _ in SCENES:
            wr.writerow([label, costs[label]["ns_generic"], costs[label]["ns_specialised"],
                         repr(refs[label]["R_min"]), repr(refs[label]["R_final"]), refs[label]["agreement"]])
    inter = interleaved(rows)
    with open(os.path.join(ROOT, "bench", "ratios.csv"), "w", newline="") as fp:
        if inter:
            wr = csv.DictWriter(fp, fieldnames=list(inter[0].keys()))
            wr.writeheader()
            wr.writerows(inter)
    f4 = fig4(fig_exe) if "--no-fig4" not in sys.argv else None
    if f4:
        with open(os.path.join(ROOT, "bench", "fig4.csv"), "w", newline="") as fp:
            wr = csv.writer(fp)
            wr.writerow(["method", "rtol", "wall_s_2threads", "max_abs_err", "failed", "points"])
            for m in f4["maps"]:
                wr.writerow([m["method"], m["rtol"], m["wall_s"], m["max_abs_err"], m["failed"], f4["n"] ** 2])
            fu = f4["full"]
            wr.writerow([fu["method"] + "_full", fu["rtol"], fu["wall_s"], fu["err_on_50x50"], fu["failed"], fu["points"]])
            for k, v in f4["subset"]["extrapolated_wall_s_2cores"].items():
                wr.writerow([k.replace(" ", "_") + "_extrapolated_from_10x10", f4["subset"]["rtol"], v, "", "", 10000])
    png = plot(rows)
    doc = write_doc(rows, refs, costs, f4, png, time.perf_counter() - t_start, inter)
    extra = os.path.join(ROOT, "bench", "performance_notes.md")
    if os.path.exists(extra):
        with open(extra, encoding="utf-8") as fp:
            doc.append(fp.read())
    with open(os.path.join(ROOT, "docs", "performance.md"), "w", encoding="utf-8") as fp:
        fp.write("\n".join(doc) + "\n")


def resume(fig_exe, t_start):
    with open(os.path.join(ROOT, "bench", "results.csv"), newline="") as fp:
        rows = []
        for r in csv.DictReader(fp):
            for k in ("rtol", "atol", "time_per_solve_s", "ns_per_rhs_incl_stepper", "err_R_min",
                      "err_R_final", "error"):
                r[k] = float(r[k])
            for k in ("rhs_evals", "steps", "rejected_steps"):
                r[k] = int(r[k])
            rows.append(r)
    refs, costs = {}, {}
    with open(os.path.join(ROOT, "bench", "rhs_cost.csv"), newline="") as fp:
        for r in csv.DictReader(fp):
            a = float(r["ref_agreement"])
            refs[r["scene"]] = {"R_min": float(r["ref_R_min"]), "R_final": float(r["ref_R_final"]),
                                "agreement": a, "digits": -math.log10(max(a, 1e-17))}
            costs[r["scene"]] = {"ns_generic": float(r["ns_generic"]),
                                 "ns_specialised": float(r["ns_specialised"])}
    finish(rows, refs, costs, fig_exe, t_start)
    return 0


def main() -> int:
    t_start = time.perf_counter()
    build()
    exes = {}
    for label, scene in SCENES:
        exes[label] = compile_solver(scene, "solver_" + label)
    fig_exe = compile_solver("bench/fig4.toml", "solver_fig4",
                             "forcing.frequency,medium.parameters.shear_modulus")
    refs, costs = {}, {}
    if "--resume" in sys.argv:  # reuse the sweep of bench/results.csv; redo the rest
        return resume(fig_exe, t_start)
    for label, scene in SCENES:
        refs[label] = reference(label, os.path.join(ROOT, scene), exes[label])
        costs[label] = json.loads(sh([exes[label], os.path.join(ROOT, scene), "--time-rhs",
                                      "200000" if QUICK else "2000000"]))
        print(f"bench: reference {label}: {refs[label]['digits']:.1f} digits; RHS "
              f"{costs[label]['ns_generic']:.3g} / {costs[label]['ns_specialised']:.3g} ns", flush=True)
    rows: list[dict] = []
    work_precision(rows, refs, costs)
    keys = list(rows[0].keys())
    with open(os.path.join(ROOT, "bench", "results.csv"), "w", newline="") as fp:
        wr = csv.DictWriter(fp, fieldnames=keys)
        wr.writeheader()
        wr.writerows(rows)
    with open(os.path.join(ROOT, "bench", "rhs_cost.csv"), "w", newline="") as fp:
        wr = csv.writer(fp)
        wr.writerow(["scene", "ns_generic", "ns_specialised", "ref_R_min", "ref_R_final", "ref_agreement"])
        for label, _ in SCENES:
            wr.writerow([label, costs[label]["ns_generic"], costs[label]["ns_specialised"],
                         repr(refs[label]["R_min"]), repr(refs[label]["R_final"]), refs[label]["agreement"]])
    finish(rows, refs, costs, fig_exe, t_start)
    print(f"bench: wrote bench/results.csv, docs/performance.md ({time.perf_counter() - t_start:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
