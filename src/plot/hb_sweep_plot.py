#!/usr/bin/env python3
"""Plot a hyperbubble sweep CSV: a heat map for two varied keys, a curve for one.

Called by `hyperbubble sweep ... --plot FILE.png` as
    hb_sweep_plot.py SWEEP.csv OUT.png COLUMN|UNIT KEY1|SCALE|UNIT [KEY2|SCALE|UNIT]
SCALE is lin, log or list.  Points whose value is empty (failed or undefined) are left blank
(grey in a map).  Needs matplotlib (Debian: apt-get install python3-matplotlib).
"""
import csv
import math
import sys

import hb_plot_common  # sibling module (src/, or PREFIX/share/hyperbubble/)

LABELS = {
    "forcing.frequency": "driving frequency f",
    "forcing.amplitude": "driving amplitude",
    "medium.parameters.shear_modulus": "shear modulus η",
    "bubble.radius": "R0",
    "medium.viscosity": "viscosity μ",
    "amplitude": "amplitude (R_max − R0)/R0",
    "R_max_over_R0": "R_max / R0",
    "R_min_over_R0": "R_min / R0",
}


def label(name, unit):
    text = LABELS.get(name, name)
    return "%s (%s)" % (text, unit) if unit and unit != "1" else text


def value(s):
    try:
        return float(s)
    except ValueError:
        return s


def main(argv):
    if len(argv) not in (5, 6):
        sys.stderr.write(__doc__)
        return 2
    path, out, measure = argv[1], argv[2], argv[3].split("|")
    axes = [a.split("|") for a in argv[4:]]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib import colors
    except ImportError:
        sys.stderr.write("hb_sweep_plot.py: matplotlib is missing: apt-get install python3-matplotlib\n")
        return 3
    with open(path, newline="") as fp:
        rows = list(csv.DictReader(fp))
    col, munit = measure[0], measure[1] if len(measure) > 1 else ""
    z = [float(r[col]) if r[col] != "" else math.nan for r in rows]
    fig, ax = plt.subplots(figsize=(7, 5))
    if len(axes) == 1:
        key, scale, unit = axes[0]
        xs = [value(r[key]) for r in rows]
        if scale == "list" and any(isinstance(x, str) for x in xs):
            ax.plot(range(len(xs)), z, "o-")
            ax.set_xticks(range(len(xs)))
            ax.set_xticklabels(xs, rotation=30)
        else:
            ax.plot(xs, z, "-", lw=1.4)
            ax.plot(xs, z, ".", ms=3)
            if scale == "log":
                ax.set_xscale("log")
        ax.set_xlabel(label(key, unit))
        ax.set_ylabel(label(col, munit))
        ax.grid(alpha=0.3)
    else:
        (k1, s1, u1), (k2, s2, u2) = axes
        # first key = rows (slow), second = columns (fast): x = second key, y = first key
        ys = sorted({value(r[k1]) for r in rows}, key=lambda v: (isinstance(v, str), v))
        xs = sorted({value(r[k2]) for r in rows}, key=lambda v: (isinstance(v, str), v))
        iy = {v: i for i, v in enumerate(ys)}
        ix = {v: i for i, v in enumerate(xs)}
        grid = [[math.nan] * len(xs) for _ in ys]
        for r, v in zip(rows, z):
            grid[iy[value(r[k1])]][ix[value(r[k2])]] = v

        def edges(vs, scale):
            if scale == "list" or len(vs) < 2 or any(isinstance(v, str) for v in vs):
                return [i - 0.5 for i in range(len(vs) + 1)], False
            if scale == "log":
                lv = [math.log10(v) for v in vs]
                e = [(a + b) / 2 for a, b in zip(lv, lv[1:])]
                e = [2 * lv[0] - e[0]] + e + [2 * lv[-1] - e[-1]]
                return [10 ** v for v in e], True
            e = [(a + b) / 2 for a, b in zip(vs, vs[1:])]
            return [2 * vs[0] - e[0]] + e + [2 * vs[-1] - e[-1]], True

        ex, numx = edges(xs, s2)
        ey, numy = edges(ys, s1)
        import numpy as np
        data = np.ma.masked_invalid(np.array(grid, dtype=float))
        cmap = plt.get_cmap("viridis").copy()
        cmap.set_bad("0.8")
        m = ax.pcolormesh(ex, ey, data, cmap=cmap, shading="flat")
        if s2 == "log" and numx:
            ax.set_xscale("log")
        if s1 == "log" and numy:
            ax.set_yscale("log")
        if not numx:
            ax.set_xticks(range(len(xs)))
            ax.set_xticklabels([str(v) for v in xs], rotation=30)
        if not numy:
            ax.set_yticks(range(len(ys)))
            ax.set_yticklabels([str(v) for v in ys])
        ax.set_xlabel(label(k2, u2))
        ax.set_ylabel(label(k1, u1))
        fig.colorbar(m, ax=ax, label=label(col, munit))
    ax.set_title(path, fontsize=8)
    hb_plot_common.save(fig, out, 130)
    return 0


if __name__ == "__main__":
    hb_plot_common.run(main)
