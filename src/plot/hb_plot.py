#!/usr/bin/env python3
"""Plot a hyperbubble run: R/R0 and Rdot/U against t/t*, with the located extrema.

Called by `hyperbubble run --plot FILE.png` as
    hb_plot.py SERIES.csv EVENTS.csv OUT.png T_SCALE_S R0_M U_M_PER_S TITLE
Needs matplotlib (Debian: apt-get install python3-matplotlib).
"""
import csv
import sys

import hb_plot_common  # sibling module (src/, or PREFIX/share/hyperbubble/)


def read(path):
    with open(path, newline="") as fp:
        rows = list(csv.DictReader(fp))
    return rows


def main(argv):
    if len(argv) != 8:
        sys.stderr.write(__doc__)
        return 2
    series, events, out, ts, r0, u, title = argv[1:]
    ts, r0, u = float(ts), float(r0), float(u)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.stderr.write("hb_plot.py: matplotlib is missing: apt-get install python3-matplotlib\n")
        return 3
    s = read(series)
    e = read(events)
    t = [float(r["t_s"]) / ts for r in s]
    fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    a1.plot(t, [float(r["R_m"]) / r0 for r in s], lw=1.2)
    a2.plot(t, [float(r["Rdot_m_per_s"]) / u for r in s], lw=1.2, color="C1")
    for kind, mark in (("min", "v"), ("max", "^")):
        pts = [r for r in e if r["kind"] == kind]
        a1.plot([float(r["t_s"]) / ts for r in pts], [float(r["R_m"]) / r0 for r in pts],
                mark, color="C3", ms=5, label="located " + kind + "ima")
    a1.set_ylabel("R / R0")
    a2.set_ylabel("Rdot / U")
    a2.set_xlabel("t / t*   (t* = R0/U = %.3g s, U = sqrt(p0/rho) = %.3g m/s)" % (ts, u))
    a1.set_title(title, fontsize=9)
    if e:
        a1.legend(fontsize=8)
    for a in (a1, a2):
        a.grid(alpha=0.3)
    hb_plot_common.save(fig, out, 120)
    return 0


if __name__ == "__main__":
    hb_plot_common.run(main)
