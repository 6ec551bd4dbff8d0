#!/usr/bin/env python3
"""Coverage of the 95% intervals of `hyperbubble fit` over noise seeds (docs/fitting.md).

    bench/fit_coverage.py HYPERBUBBLE [--seeds N] [--first S]

For each seed: 100 synthetic frames of examples/laser_cavitation_gel.toml with 1% of R_max
Gaussian noise (tools/fit_synthetic_frames.py, sigma not given), fitted for the shear modulus and
the viscosity (--four: R_eq and the time shift too) with --starts in a box; counts the seeds whose interval holds the truth
and the bias mean ln(theta_hat/theta) against 2 sd/sqrt(N).
"""
import argparse, json, math, os, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(HERE)
SCENE = os.path.join(SRC, "examples", "laser_cavitation_gel.toml")
GEN = os.path.join(SRC, "tools", "fit_synthetic_frames.py")
TRUTH = {"medium.parameters.shear_modulus": 2500.0, "medium.viscosity": 0.1}
BOX = ["--free", "medium.parameters.shear_modulus=1e3:100:3e4",
       "--free", "medium.viscosity=0.05:0.01:1"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hyperbubble")
    ap.add_argument("--seeds", type=int, default=100)
    ap.add_argument("--first", type=int, default=1)
    ap.add_argument("--starts", type=int, default=12)
    ap.add_argument("--four", action="store_true",
                    help="R_eq and the time shift free as well (frames shifted by 0.3 us)")
    a = ap.parse_args()
    truth = dict(TRUTH)
    box = list(BOX)
    gen_extra = []
    if a.four:
        truth["bubble.radius"] = 37.5e-6
        truth["data.time_shift"] = 3e-7
        box += ["--free", "bubble.radius=40e-6:20e-6:80e-6",
                "--free", "data.time_shift=0:-2e-6:2e-6"]
        gen_extra = ["--t0", "5e-7", "--shift", "3e-7"]
    inside = {k: 0 for k in truth}
    logs = {k: [] for k in truth}
    done = 0
    with tempfile.TemporaryDirectory() as t:
        for seed in range(a.first, a.first + a.seeds):
            csv = os.path.join(t, "f.csv")
            r = subprocess.run([sys.executable, GEN, a.hyperbubble, SCENE, csv, "--seed",
                                str(seed)] + gen_extra, capture_output=True, text=True)
            if r.returncode != 0:
                print("seed %d: generator: %s" % (seed, r.stderr.strip()))
                continue
            r = subprocess.run([a.hyperbubble, "fit", SCENE, "--data", csv, "--starts", str(a.starts)]
                               + box, capture_output=True, text=True)
            if r.returncode != 0:
                print("seed %d: fit failed: %s" % (seed, r.stderr.strip()[-300:]))
                continue
            d = json.loads(r.stdout)
            done += 1
            line = []
            for k, v in truth.items():
                p = d["parameters"][k]
                ok = p["ci95"] is not None and p["ci95"][0] < v < p["ci95"][1]
                inside[k] += ok
                # the bias in ln theta (log keys) or in theta (the shift, in s)
                logs[k].append(math.log(p["value"] / v) if p["scale"] == "log"
                               else p["value"] - v)
                line.append("%s %.5g %s" % (k.split(".")[-1], p["value"], "in" if ok else "OUT"))
            print("seed %d: %s" % (seed, ", ".join(line)), flush=True)
    print("fits: %d" % done)
    for k in truth:
        x = logs[k]
        if len(x) < 2:
            continue
        m = sum(x) / len(x)
        sd = math.sqrt(sum((y - m) ** 2 for y in x) / (len(x) - 1))
        print("%s: inside the 95%% CI in %d of %d; mean bias %.4g, 2 sd/sqrt(N) %.4g"
              % (k, inside[k], len(x), m, 2 * sd / math.sqrt(len(x))))


if __name__ == "__main__":
    main()
