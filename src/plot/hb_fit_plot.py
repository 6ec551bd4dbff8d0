#!/usr/bin/env python3
"""Plot a hyperbubble fit: the frames with error bars and the fitted R(t), residuals below.

Called by `hyperbubble fit --plot FILE.png` as
    hb_fit_plot.py FRAMES.csv CURVE.csv OUT.png TITLE [FRAMES.csv CURVE.csv TITLE]...
FRAMES.csv: t_s,R_m,sigma_m,R_model_m (sigma_m as given, or the estimated common sigma);
CURVE.csv: t_s,R_m (the fitted model, camera time).  Each further triple is one more
experiment of a joint fit: one panel pair per experiment, stacked.
Needs matplotlib (Debian: apt-get install python3-matplotlib).
"""
import csv
import sys

import hb_plot_common  # sibling module (src/plot/, or PREFIX/share/hyperbubble/)


def read(path):
    with open(path, newline="") as fp:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(fp)]


def main(argv):
    if len(argv) < 5 or (len(argv) - 5) % 3 != 0:
        sys.stderr.write(__doc__)
        return 2
    panels = [(argv[1], argv[2], argv[4])]
    panels += [tuple(argv[i:i + 3]) for i in range(5, len(argv), 3)]
    out = argv[3]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.stderr.write("hb_fit_plot.py: matplotlib is missing: apt-get install "
                         "python3-matplotlib\n")
        return 3
    us, um = 1e6, 1e6
    n = len(panels)
    fig, axes = plt.subplots(2 * n, 1, figsize=(7, 6 * n), squeeze=False,
                             gridspec_kw={"height_ratios": [3, 1] * n})
    for k, (frames, curve, title) in enumerate(panels):
        a1, a2 = axes[2 * k][0], axes[2 * k + 1][0]
        a2.sharex(a1)
        f = read(frames)
        c = read(curve)
        a1.plot([r["t_s"] * us for r in c], [r["R_m"] * um for r in c], lw=1.2, label="fit")
        a1.errorbar([r["t_s"] * us for r in f], [r["R_m"] * um for r in f],
                    yerr=[r["sigma_m"] * um for r in f], fmt="o", ms=3, lw=0.8, color="k",
                    label="frames")
        a1.set_ylabel("R (um)")
        a1.legend(loc="upper right")
        a1.set_title(title, fontsize=9)
        a1.tick_params(labelbottom=False)
        a2.axhline(0.0, color="0.5", lw=0.8)
        a2.plot([r["t_s"] * us for r in f],
                [(r["R_m"] - r["R_model_m"]) / r["sigma_m"] for r in f], "o", ms=3, color="k")
        a2.set_ylabel("residual / sigma")
        a2.set_xlabel("t (us, camera time)")
    hb_plot_common.save(fig, out, 120)
    return 0


if __name__ == "__main__":
    hb_plot_common.run(main)
