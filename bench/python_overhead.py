#!/usr/bin/env python3
"""Overhead of the Python package over the C library (docs/python.md, "Overhead").

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [SCENE] [N]

1. hb.run on SCENE (default: the §4.1 collapse, examples/rayleigh_collapse_neo_hookean.toml)
   against the C solve time of `hyperbubble run SCENE --repeat N` (time_per_solve_s, the
   minimum over N solves of one solver): per call, minimum and median over N calls, for
   hb.run(scene, series=False, events=False) (what the CLI records: the summary) and for the
   default hb.run(scene) (series at the steps and the events, read-only views).
2. hb.elastic("neo_hookean", L) over 10^6 stretches (best of 7).
Prints one JSON object.  Timings depend on the machine and its load: run on an idle one.
"""
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np

import hyperbubble as hb

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def per_call(fn, n):
    ts = []
    for _ in range(n):
        t0 = time.perf_counter_ns()
        fn()
        ts.append(time.perf_counter_ns() - t0)
    return min(ts) * 1e-9, statistics.median(ts) * 1e-9


def main():
    scene_path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        ROOT, "examples", "rayleigh_collapse_neo_hookean.toml")
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 2000
    cli = hb._paths.CLI
    c_times = []
    for _ in range(3):  # the CLI's minimum, best of three processes
        out = subprocess.run([cli, "run", scene_path, "--repeat", str(n)], capture_output=True,
                             text=True, check=True).stdout
        c_times.append(json.loads(out)["time_per_solve_s"])
    c_min = min(c_times)
    scene = hb.Scene.load(scene_path)
    for _ in range(200):  # warm up
        hb.run(scene, series=False, events=False)
    bare_min, bare_med = per_call(lambda: hb.run(scene, series=False, events=False), n)
    full_min, full_med = per_call(lambda: hb.run(scene), n)
    summ_min, summ_med = per_call(lambda: hb.run(scene, series=False, events=False).summary, n)

    L = np.geomspace(0.1, 10.0, 1_000_000)
    best = min(per_call(lambda: hb.elastic("neo_hookean", L), 7))
    res = {
        "scene": os.path.relpath(scene_path, ROOT),
        "n": n,
        "c_time_per_solve_s": c_min,
        "py_run_bare_min_s": bare_min, "py_run_bare_median_s": bare_med,
        "py_run_bare_overhead_us": (bare_min - c_min) * 1e6,
        "py_run_default_min_s": full_min, "py_run_default_median_s": full_med,
        "py_run_default_overhead_us": (full_min - c_min) * 1e6,
        "py_run_with_summary_dict_min_s": summ_min,
        "elastic_1e6_neo_hookean_s": best,
    }
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
