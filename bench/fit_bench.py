#!/usr/bin/env python3
"""Cost of `hyperbubble fit` (docs/fitting.md): the two-parameter neo-Hookean fit to the bundled
100 frames and a four-key fit (G, mu, R_eq, time shift) to 100 frames with a 0.3 us shift.

    bench/fit_bench.py HYPERBUBBLE [--repeat 3]

Prints, per case and Jacobian (fd: central differences; analytic: forward sensitivities,
src/lib/hb_sens.c): wall time (the minimum over the repeats, the fit's own wall_s), iterations,
solves, RHS evaluations (an augmented RHS of the sensitivity solve counted as one; "sens" says
how many of them were augmented) and the cost of one RHS evaluation: for fd wall/rhs_evals; for
analytic the cost of one augmented evaluation, (wall - ordinary evaluations x the fd row's cost)
/ augmented evaluations, an estimate that charges every overhead to the augmented ones.
"""
import argparse, json, os, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(HERE)
SCENE = os.path.join(SRC, "examples", "laser_cavitation_gel.toml")
FRAMES = os.path.join(SRC, "examples", "laser_cavitation_gel_frames.csv")
GEN = os.path.join(SRC, "tools", "fit_synthetic_frames.py")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hyperbubble")
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as t:
        shifted = os.path.join(t, "shifted.csv")
        subprocess.run([sys.executable, GEN, a.hyperbubble, SCENE, shifted, "--seed", "5",
                        "--t0", "5e-7", "--shift", "3e-7"], check=True)
        cases = [
            ("2 keys (G, mu), start x0.4/x0.5", FRAMES,
             ["--free", "medium.parameters.shear_modulus=1e3", "--free", "medium.viscosity=0.05"]),
            ("2 keys (G, mu), start at the truth", FRAMES,
             ["--free", "medium.parameters.shear_modulus", "--free", "medium.viscosity"]),
            ("4 keys (G, mu, R_eq, shift)", shifted,
             ["--free", "medium.parameters.shear_modulus=1e3", "--free", "medium.viscosity=0.05",
              "--free", "bubble.radius=40e-6", "--free", "data.time_shift=0:-2e-6:2e-6"]),
        ]
        print("%-38s %-9s %8s %6s %7s %10s %9s %10s" % ("case", "jacobian", "wall_s", "iter",
                                                        "solves", "rhs_evals", "sens", "ns/rhs"))
        for name, data, free in cases:
            ns_fd = None
            for jac in ("fd", "analytic"):
                best = None
                for _ in range(a.repeat):
                    r = subprocess.run([a.hyperbubble, "fit", SCENE, "--data", data,
                                        "--jacobian", jac] + free, capture_output=True, text=True)
                    if r.returncode != 0:
                        print(name, jac, "failed:", r.stderr)
                        break
                    d = json.loads(r.stdout)
                    if best is None or d["wall_s"] < best["wall_s"]:
                        best = d
                if best is None:
                    continue
                sens = best.get("sensitivity_rhs_evals", 0)
                if jac == "fd":
                    ns_fd = 1e9 * best["wall_s"] / best["rhs_evals"]
                    ns = ns_fd
                else:
                    plain = best["rhs_evals"] - sens
                    ns = (1e9 * best["wall_s"] - plain * (ns_fd or 0.0)) / max(sens, 1)
                print("%-38s %-9s %8.3f %6d %7d %10d %9d %10.1f" % (
                    name, jac, best["wall_s"], best["iterations"], best["solves"],
                    best["rhs_evals"], sens, ns))

if __name__ == "__main__":
    main()
