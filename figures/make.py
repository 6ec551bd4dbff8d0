#!/usr/bin/env python3
"""Regenerate figures 3-11 of Gaudron, Warnez & Johnsen (2015) from hyperbubble's own output.

    figures/make.py --hb build/src/hyperbubble [--out figures] [--fig4-grid 100]
                    [--fig5-points 200] [--only 3,4,...] [-j N]

Every curve comes from a `hyperbubble` subcommand (elastic, sweep, run, analyze) on the scenes in
examples/; this script only plots.  It also writes OUT/claims.json: the numbers that
docs/figures.md compares with the paper's text.  Needs matplotlib (apt-get install
python3-matplotlib; Debian's package is for /usr/bin/python3).
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EX = os.path.join(ROOT, "examples")
MODELS4 = ["newtonian", "linear_elastic", "yang_church", "neo_hookean"]
LABEL = {"newtonian": "Newtonian", "linear_elastic": "linear elastic",
         "yang_church": "Yang & Church", "neo_hookean": "neo-Hookean"}
STYLE = {"newtonian": "k-", "linear_elastic": "C2--", "yang_church": "C1-.", "neo_hookean": "C0-"}


def sh(args, **kw):
    r = subprocess.run(args, capture_output=True, text=True, **kw)
    if r.returncode not in (0, 1):
        sys.stderr.write(" ".join(args) + "\n" + r.stderr)
        raise SystemExit("figures/make.py: command failed")
    return r.stdout


def read_csv(path):
    with open(path, newline="") as fp:
        return list(csv.DictReader(fp))


def num(s):
    return float(s) if s not in ("", None) else math.nan


class Maker:
    def __init__(self, hb, out, jobs):
        self.hb, self.out, self.jobs = hb, out, jobs
        self.data = os.path.join(out, "data")
        os.makedirs(self.data, exist_ok=True)
        self.claims = {}
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        self.plt = plt

    def save(self, fig, name):
        path = os.path.join(self.out, name)
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        self.plt.close(fig)
        print("wrote", path)

    def sweep(self, scene, name, args):
        out = os.path.join(self.data, name + ".csv")
        for stale in (out, out + ".partial"):
            if os.path.exists(stale):
                os.remove(stale)
        cmd = [self.hb, "sweep", os.path.join(EX, scene)] + args + ["-o", out, "--quiet"]
        if self.jobs:
            cmd += ["-j", str(self.jobs)]
        t0 = time.time()
        sh(cmd)
        return read_csv(out), time.time() - t0

    def run(self, scene, interval):
        """Solve a bundled scene; the series at a fixed interval (s) from the continuous solution."""
        base = os.path.join(self.data, os.path.splitext(os.path.basename(scene))[0])
        cmd = [self.hb, "run", os.path.join(EX, scene), "-o", base + ".series.csv",
               "--events", base + ".events.csv", "--summary", base + ".summary.json"]
        cmd += ["--set", "output.interval=%.17g" % interval]
        sh(cmd)
        with open(base + ".summary.json") as fp:
            summary = json.load(fp)
        return read_csv(base + ".series.csv"), read_csv(base + ".events.csv"), summary

    def analyze(self, scene):
        return json.loads(sh([self.hb, "analyze", os.path.join(EX, scene)]))

    # ------------------------------------------------------------- fig. 3
    def fig3(self):
        plt = self.plt
        fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
        logL = [10 ** (-2 + 4 * i / 399) for i in range(400)]
        linL = [0.5 + i / 399 for i in range(400)]
        c = {}
        for m in ["neo_hookean", "yang_church", "linear_elastic"]:
            for ax, Ls, log in ((a, logL, True), (b, linL, False)):
                rows = []
                for k in range(0, len(Ls), 64):  # `elastic` takes at most 64 stretches a call
                    args = [self.hb, "elastic", m, "--set", "shear_modulus=1"]
                    for L in Ls[k:k + 64]:
                        args += ["--stretch", "%.17g" % L]
                    got = json.loads(sh(args))
                    rows += got if isinstance(got, list) else [got]
                F = [r["stretch"] ** 2 * r["E"] for r in rows]  # (R/R0)^2 E / eta
                if log:
                    ax.loglog(Ls, [abs(f) for f in F], STYLE[m], label=LABEL[m])
                    c[m] = {"force_at_0.01": F[0], "force_at_100": F[-1]}
                else:
                    ax.plot(Ls, F, STYLE[m], label=LABEL[m])
                    i9 = min(range(len(Ls)), key=lambda i: abs(Ls[i] - 0.9))
                    i11 = min(range(len(Ls)), key=lambda i: abs(Ls[i] - 1.1))
                    c[m].update({"force_at_0.9": F[i9], "force_at_1.1": F[i11]})
        a.set_xlabel("R / R0")
        a.set_ylabel("|(R/R0)² E / η|")
        a.set_title("(a) log–log (negative for R/R0 < 1)")
        b.set_xlabel("R / R0")
        b.set_ylabel("(R/R0)² E / η")
        b.set_title("(b) near R/R0 = 1")
        for ax in (a, b):
            ax.grid(alpha=0.3, which="both")
            ax.legend()
        self.save(fig, "fig3.png")
        self.claims["fig3"] = c

    # ------------------------------------------------------------- fig. 4
    def fig4(self, n):
        plt = self.plt
        import numpy as np
        rows, wall = self.sweep("fig4_neo_hookean.toml", "fig4", [
            "--vary", "medium.parameters.shear_modulus=1:1e7:%d:log" % n,
            "--vary", "forcing.frequency=1e4:1e7:%d:log" % n,
            "--measure", "amplitude", "--measure", "R_max", "--measure", "f_natural"])
        etas = sorted({num(r["medium.parameters.shear_modulus"]) for r in rows})
        fs = sorted({num(r["forcing.frequency"]) for r in rows})
        Z = np.full((len(etas), len(fs)), np.nan)
        ie = {v: i for i, v in enumerate(etas)}
        jf = {v: j for j, v in enumerate(fs)}
        fn = {}
        for r in rows:
            e, f = num(r["medium.parameters.shear_modulus"]), num(r["forcing.frequency"])
            Z[ie[e], jf[f]] = num(r["amplitude"])
            fn[e] = num(r["f_natural_Hz"])

        def edges(v):
            lv = np.log10(v)
            mid = (lv[1:] + lv[:-1]) / 2
            return 10 ** np.concatenate([[2 * lv[0] - mid[0]], mid, [2 * lv[-1] - mid[-1]]])

        ZR = np.full_like(Z, np.nan)
        for r in rows:
            ZR[ie[num(r["medium.parameters.shear_modulus"])], jf[num(r["forcing.frequency"])]] = \
                num(r["R_max_over_R0"])
        for data, name, what in ((Z, "fig4.png", "amplitude  mean (R_max,i − R0)/R0, latter half"),
                                 (ZR, "fig4_R_max.png", "R_max / R0 over the 15 cycles")):
            fig, ax = plt.subplots(figsize=(7.5, 5.5))
            cmap = plt.get_cmap("viridis").copy()
            cmap.set_bad("0.8")
            m = ax.pcolormesh(edges(np.array(fs)) / 1e3, edges(np.array(etas)),
                              np.ma.masked_invalid(data), cmap=cmap, shading="flat")
            ax.plot([fn[e] / 1e3 for e in etas], etas, "w--", lw=1,
                    label="f_n(η), (3.5) with ν = 0")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("driving frequency f (kHz)")
            ax.set_ylabel("shear modulus η (Pa)")
            ax.legend(loc="upper left", fontsize=8)
            fig.colorbar(m, ax=ax, label=what)
            ax.set_title("neo-Hookean, μ = 1 cP, 0.8 bar, R0 = 10 µm, 15 cycles from rest "
                         "(%d × %d)" % (len(etas), len(fs)), fontsize=9)
            self.save(fig, name)
        failed = sum(1 for r in rows if r["status"] != "ok")
        # the main resonance at low eta and at eta = 1e5
        def ridge(e_target):
            e = min(etas, key=lambda v: abs(math.log(v / e_target)))
            i = ie[e]
            band = [j for j, f in enumerate(fs) if 0.5 * fn[e] < f < 2 * fn[e]]
            j = max(band, key=lambda j: Z[i, j] if not np.isnan(Z[i, j]) else -1)
            return {"shear_modulus_Pa": e, "peak_frequency_Hz": fs[j], "f_natural_Hz": fn[e],
                    "peak_amplitude": Z[i, j]}
        self.claims["fig4"] = {"grid": [len(etas), len(fs)], "points": len(rows), "failed": failed,
                               "wall_s": wall, "points_per_s": len(rows) / wall,
                               "jobs": self.jobs or os.cpu_count(),
                               "ridge_low_eta": ridge(1.0), "ridge_eta_1e3": ridge(1e3),
                               "ridge_eta_1e5": ridge(1e5), "ridge_eta_1e6": ridge(1e6)}

    # ------------------------------------------------------------- fig. 5
    def fig5(self, n):
        plt = self.plt
        fig, ax = plt.subplots(figsize=(7.5, 4.8))
        c = {}
        for m in MODELS4:
            rows, _ = self.sweep("fig5_%s.toml" % m, "fig5_" + m, [
                "--vary", "forcing.frequency=1e4:1e7:%d:log" % n,
                "--measure", "amplitude", "--measure", "R_max", "--measure", "f_natural"])
            f = [num(r["forcing.frequency"]) for r in rows]
            A = [num(r["amplitude"]) for r in rows]
            ax.semilogx([x / 1e3 for x in f], A, STYLE[m], label=LABEL[m], lw=1.2)
            fn = num(rows[0]["f_natural_Hz"])
            band = [i for i in range(len(f)) if 150e3 < f[i] < 1.5e6 and not math.isnan(A[i])]
            i = max(band, key=lambda i: A[i])
            c[m] = {"f_natural_Hz": fn, "main_peak_frequency_Hz": f[i], "main_peak_amplitude": A[i],
                    "failed": sum(1 for r in rows if r["status"] != "ok")}
        ax.set_xlabel("driving frequency f (kHz)")
        ax.set_ylabel("amplitude  mean (R_max,i − R0)/R0")
        ax.set_title("η = 100 kPa, 0.8 bar, R0 = 10 µm, 15 cycles from rest", fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend()
        self.save(fig, "fig5.png")
        self.claims["fig5"] = c

    # ------------------------------------------------------------- fig. 6
    def fig6(self):
        plt = self.plt
        rows, _ = self.sweep("fig6_tension.toml", "fig6", [
            "--vary", "medium.parameters.shear_modulus=0,1e5,1e6",
            "--vary", "bubble.radius=1e-8:1e-6:400:log",
            "--measure", "f_peak", "--measure", "omega2_natural"])
        fig, ax = plt.subplots(figsize=(7, 4.8))
        c = {}
        for eta, st in (("0", "k-"), ("1e5", "C0--"), ("1e6", "C1-.")):
            sel = [r for r in rows if r["medium.parameters.shear_modulus"] == eta]
            R = [num(r["bubble.radius"]) for r in sel]
            wp = [2 * math.pi * num(r["f_peak_Hz"]) for r in sel]
            ax.loglog([x * 1e9 for x in R], wp, st, label="η = %s Pa" % eta)
            has_peak = [R[i] for i in range(len(R)) if not math.isnan(wp[i])]
            stable = [R[i] for i in range(len(R)) if num(sel[i]["omega2_natural_rad2_per_s2"]) > 0]
            eq = [R[i] for i in range(len(R)) if sel[i]["status"] == "ok"]
            c[eta] = {"R_min_with_peak_m": min(has_peak) if has_peak else None,
                      "R_max_with_peak_m": max(has_peak) if has_peak else None,
                      "R_min_stable_omega_n2_m": min(stable) if stable else None,
                      "R_max_stable_omega_n2_m": max(stable) if stable else None,
                      "R_max_with_equilibrium_m": max(eq) if eq else None}
        ax.set_xlabel("R_eq = R0 (nm)")
        ax.set_ylabel("peak frequency ω_p (rad/s), (3.5)")
        ax.set_title("k = 1, p_v − p∞ = 1 bar, μ = 1 cP, S = 0.05 N/m", fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend()
        self.save(fig, "fig6.png")
        self.claims["fig6"] = c

    # --------------------------------------------------------- figs 7-8
    def fig78(self):
        plt = self.plt
        rho, R0, dp = 1000.0, 10e-6, 1e7
        tRC = 0.915 * R0 * math.sqrt(rho / dp)
        runs = {m: self.run("rayleigh_collapse_%s.toml" % m, 3e-7 / 6000) for m in MODELS4}
        fig, ax = plt.subplots(figsize=(7.5, 4.5))
        for m, (s, e, sm) in runs.items():
            ax.plot([num(r["t_s"]) / tRC for r in s], [num(r["R_m"]) / R0 for r in s], STYLE[m],
                    label=LABEL[m])
        ax.set_xlabel("t / t_RC   (t_RC = 0.915 R0 √(ρ/Δp) = %.3g s, Δp = 100 bar)" % tRC)
        ax.set_ylabel("R / R0")
        ax.grid(alpha=0.3)
        ax.legend()
        self.save(fig, "fig7.png")
        t1 = min(sm["t_min_first"] for _, _, sm in runs.values()) / tRC
        t2 = max(sm["t_min_first"] for _, _, sm in runs.values()) / tRC
        lo, hi = t1 - 0.04, t2 + 0.04
        fig, (a, b) = plt.subplots(2, 1, figsize=(7.5, 6.5), sharex=True)
        for m, (s, e, sm) in runs.items():
            w = [r for r in s if lo <= num(r["t_s"]) / tRC <= hi]
            t = [num(r["t_s"]) / tRC for r in w]
            a.plot(t, [num(r["R_m"]) / R0 for r in w], STYLE[m], label=LABEL[m])
            b.plot(t, [num(r["Rdot_m_per_s"]) for r in w], STYLE[m], label=LABEL[m])
        a.set_ylabel("R / R0")
        b.set_ylabel("Ṙ (m/s)")
        b.set_xlabel("t / t_RC")
        a.set_title("(a) radius and (b) wall velocity at the first collapse", fontsize=9)
        for ax in (a, b):
            ax.grid(alpha=0.3)
        a.legend()
        self.save(fig, "fig8.png")
        c = {"t_RC_s": tRC}
        for m, (s, e, sm) in runs.items():
            tmin = sm["t_min_first"]
            reb = [num(r["R_m"]) for r in e if r["kind"] == "max" and num(r["t_s"]) > tmin]
            an = self.analyze("rayleigh_collapse_%s.toml" % m)
            c[m] = {"R_min_first_over_R0": sm["R_min_first"] / R0,
                    "collapse_time_over_tRC": tmin / tRC,
                    "Rdot_max_abs_m_per_s": sm["Rdot_max_abs"], "mach_max": sm["mach_max"],
                    "first_rebound_R_over_R0": reb[0] / R0 if reb else None,
                    "rebound_over_R_min": reb[0] / sm["R_min_first"] if reb else None,
                    "R_eq_after_step_over_R0": (an.get("equilibrium_radius_after_step_m") or
                                                math.nan) / R0,
                    "status": sm["status"]}
        c["velocity_ratio_newtonian_over_neo_hookean"] = (
            c["newtonian"]["Rdot_max_abs_m_per_s"] / c["neo_hookean"]["Rdot_max_abs_m_per_s"])
        self.claims["fig7_8"] = c

    # -------------------------------------------------------- figs 9-10
    def fig910(self):
        plt = self.plt
        rho, R0 = 1000.0, 10e-6
        for name, ratio, dp in (("fig9.png", "2", 0.83e5), ("fig10.png", "0p5", 7.24e5)):
            tRC = 0.915 * R0 * math.sqrt(rho / dp)
            fig, ax = plt.subplots(figsize=(7.5, 4.5))
            c = {"t_RC_s": tRC, "dp_Pa": dp}
            for m in MODELS4:
                s, e, sm = self.run("out_of_equilibrium_ratio%s_%s.toml" % (ratio, m), 1e-5 / 4000)
                ax.plot([num(r["t_s"]) / tRC for r in s], [num(r["R_m"]) / R0 for r in s],
                        STYLE[m], label=LABEL[m])
                mx = [num(r["R_m"]) / R0 for r in e if r["kind"] == "max"]
                mn = [num(r["R_m"]) / R0 for r in e if r["kind"] == "min"]
                c[m] = {"R_max_over_R0": sm["R_max"] / R0, "R_min_over_R0": sm["R_min"] / R0,
                        "first_max_over_R0": mx[0] if mx else None,
                        "first_min_over_R0": mn[0] if mn else None, "status": sm["status"]}
            ax.set_xlabel("t / t_RC   (t_RC = 0.915 R0 √(ρ/|Δp|), |Δp| = %.3g bar)" % (dp / 1e5))
            ax.set_ylabel("R / R0")
            ax.set_title("R0 / R_eq^N = %s" % ratio.replace("p", "."), fontsize=9)
            ax.grid(alpha=0.3)
            ax.legend()
            self.save(fig, name)
            self.claims[name[:-4]] = c

    # ----------------------------------------------------------- fig. 11
    def fig11(self):
        plt = self.plt
        R0 = 10e-6
        freqs = [100, 282, 425, 1000, 3000]
        fig, axes = plt.subplots(len(freqs), 1, figsize=(7.5, 12))
        c = {}
        for ax, f, tag in zip(axes, freqs, "abcde"):
            c[f] = {}
            for m in MODELS4:
                s, e, sm = self.run("harmonic_%dkHz_%s.toml" % (f, m), 10 / (f * 1e3) / 4000)
                ax.plot([num(r["t_s"]) * 1e6 for r in s], [num(r["R_m"]) / R0 for r in s],
                        STYLE[m], label=LABEL[m], lw=1)
                c[f][m] = {"R_max_over_R0": sm["R_max"] / R0, "R_min_over_R0": sm["R_min"] / R0,
                           "n_maxima": sm["n_maxima"], "status": sm["status"]}
            ax.set_ylabel("R / R0")
            ax.set_title("(%s) f = %d kHz, 1 MPa, η = 100 kPa" % (tag, f), fontsize=9)
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=8, ncol=4)
        axes[-1].set_xlabel("t (µs)")
        self.save(fig, "fig11.png")
        self.claims["fig11"] = c


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--hb", required=True, help="the hyperbubble executable")
    p.add_argument("--out", default=os.path.join(ROOT, "figures"))
    p.add_argument("--fig4-grid", type=int, default=100, help="fig. 4 points per axis (paper: 100)")
    p.add_argument("--fig5-points", type=int, default=200)
    p.add_argument("--only", default="3,4,5,6,7,9,11", help="figures to make (7 = 7-8, 9 = 9-10)")
    p.add_argument("-j", "--jobs", type=int, default=0, help="sweep threads (0: OpenMP default)")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    mk = Maker(os.path.abspath(a.hb), a.out, a.jobs)
    only = {int(x) for x in a.only.split(",")}
    claims_path = os.path.join(a.out, "claims.json")
    if os.path.exists(claims_path):  # keep figures not remade this time
        with open(claims_path) as fp:
            mk.claims = json.load(fp)
    steps = [(3, mk.fig3), (4, lambda: mk.fig4(a.fig4_grid)), (5, lambda: mk.fig5(a.fig5_points)),
             (6, mk.fig6), (7, mk.fig78), (9, mk.fig910), (11, mk.fig11)]
    for n, fn in steps:
        if n in only:
            t0 = time.time()
            fn()
            print("fig. %d: %.1f s" % (n, time.time() - t0))
    with open(claims_path, "w") as fp:
        json.dump(mk.claims, fp, indent=1, sort_keys=True)
        fp.write("\n")
    print("wrote", claims_path)


if __name__ == "__main__":
    main()
