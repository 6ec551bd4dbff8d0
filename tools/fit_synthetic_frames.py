#!/usr/bin/env python3
"""Synthetic camera frames for `hyperbubble fit` (docs/fitting.md), made by the tool itself.

    tools/fit_synthetic_frames.py HYPERBUBBLE SCENE.toml OUT.csv [--frames 100] [--dt 5e-7]
        [--t0 0] [--noise 0.01] [--seed 1] [--sigma-column] [--shift 0] [--set K=V ...]

Solves SCENE (with the --set overrides) with `hyperbubble run`, samples R at the camera times
t_k = t0 + k dt (model time t_k - shift, as data.time_shift in the fit), adds
Gaussian noise of standard deviation noise * R_max (R_max = the largest noise-free frame radius)
from Python's random.Random(seed) (Mersenne Twister: the same file for the same seed on every
platform), and writes t_s,R_m[,sigma_m] with comment lines saying how the file was made.
--noise 0 writes the noise-free model.  Exit status 2 on a bad argument or a failed solve.
"""
import argparse
import csv
import os
import random
import subprocess
import sys
import tempfile


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("hyperbubble")
    ap.add_argument("scene")
    ap.add_argument("out")
    ap.add_argument("--frames", type=int, default=100)
    ap.add_argument("--dt", type=float, default=5e-7)
    ap.add_argument("--t0", type=float, default=0.0)
    ap.add_argument("--noise", type=float, default=0.01)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--shift", type=float, default=0.0,
                    help="camera time = model time + shift")
    ap.add_argument("--sigma-column", action="store_true")
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args(argv)
    if a.frames < 1 or not a.dt > 0 or a.noise < 0:
        print("fit_synthetic_frames: --frames >= 1, --dt > 0, --noise >= 0", file=sys.stderr)
        return 2
    cam = [a.t0 + k * a.dt for k in range(a.frames)]
    model_t = [t - a.shift for t in cam]
    if model_t[0] < 0:
        print("fit_synthetic_frames: a frame lies before the model's t = 0", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as d:
        series = os.path.join(d, "series.csv")
        times = "output.times=[" + ",".join(repr(t) for t in model_t) + "]"
        cmd = [a.hyperbubble, "run", a.scene, "-o", series, "--summary", os.devnull,
               "--set", "solve.method=dop853", "--set", "solve.rtol=1e-13",
               "--set", "solve.atol=1e-15", "--set", "solve.t_end=%r" % model_t[-1]]
        for s in a.set:
            cmd += ["--set", s]
        cmd += ["--set", times]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            print("fit_synthetic_frames: hyperbubble run failed:\n" + r.stderr, file=sys.stderr)
            return 2
        with open(series, newline="") as f:
            rows = [row for row in csv.reader(f) if row and not row[0].startswith("#")]
        R = [float(row[1]) for row in rows[1:]]
    if len(R) != a.frames:
        print("fit_synthetic_frames: got %d of %d frames" % (len(R), a.frames), file=sys.stderr)
        return 2
    sigma = a.noise * max(R)
    rng = random.Random(a.seed)
    noisy = [x + rng.gauss(0.0, sigma) if sigma > 0 else x for x in R]
    if min(noisy) <= 0:
        print("fit_synthetic_frames: the noise made a radius <= 0 (seed %d)" % a.seed,
              file=sys.stderr)
        return 2
    with open(a.out, "w") as f:
        f.write("# Synthetic frames made by hyperbubble itself (tools/fit_synthetic_frames.py),\n")
        f.write("# not a measurement: scene %s%s\n" % (
            os.path.basename(a.scene), "".join(" --set " + s for s in a.set)))
        f.write("# %d frames every %g s from %g s, camera time = model time + %g s;\n" % (
            a.frames, a.dt, a.t0, a.shift))
        f.write("# Gaussian noise sd %.6g m (%g of R_max), random.Random(%d).gauss\n" % (
            sigma, a.noise, a.seed))
        f.write("t_s,R_m,sigma_m\n" if a.sigma_column else "t_s,R_m\n")
        for t, x in zip(cam, noisy):
            if a.sigma_column:
                f.write("%.17g,%.17g,%.6g\n" % (t, x, sigma))
            else:
                f.write("%.17g,%.17g\n" % (t, x))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
