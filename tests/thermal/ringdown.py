"""Ring-down of a small perturbation against Prosperetti's linear theory (tests/thermal).

    ringdown.py HYPERBUBBLE WORKDIR

For R0 = 1 um, 10 um, 100 um and 1 mm (air in water, Rayleigh-Plesset, neo-Hookean gel with
G = 1 kPa, heat conduction in the gas with the cold-liquid wall), the bubble starts at rest at
R(0) = R0 (1 + 1e-4) holding the gas of the equilibrium at R0 (an isothermal fill at T_inf), and
rings down.  The frequency and the decay rate are read from the located maxima of R(t) - R0
(parabolic interpolation through three series samples; least squares over the maxima of
ln amplitude and of time against the maximum's number) and compared with the complex root of
prosperetti_linear.ringdown, to 1 %: the linear theory of the same homobaric, cold-wall model,
evaluated with K(T_inf).  What is not in the theory and its size: the nonlinearity (x^2 = 1e-8 of
the frequency), K(T)'s variation (dT/T ~ (gamma - 1) 3x = 1e-4), the discretisation (spectral:
below 1e-6 at the scene's bubble_points, see thermal.convergence) and the sampling of the maxima
(the series has 200 samples a period: the interpolated maximum's time is good to ~1e-5 of a
period).  Exit 0 when every radius agrees, 1 otherwise; prints the table.
"""

from __future__ import annotations

import csv
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import prosperetti_linear as lin  # noqa: E402

RHO, MU, S, P0, PV, G = 998.0, 1.0e-3, 0.0725, 101325.0, 0.0, 1.0e3
GAMMA, T_INF = 1.4, 293.15
A_G, B_G = 5.28e-5, 1.165e-2  # K(T) = A T + B of air (the peer references' values)
EPS = 1e-4
TOL = 0.01


def scene(R0: float, t_end: float, dt: float) -> str:
    return f"""schema = 1
[medium]
model = "neo_hookean"
density = {RHO!r}
sound_speed = 1500.0
viscosity = {MU!r}
surface_tension = {S!r}
[medium.parameters]
shear_modulus = {G!r}
[bubble]
radius = {R0!r}
initial_radius = {R0 * (1.0 + EPS)!r}
polytropic_exponent = {GAMMA!r}
vapour_pressure = {PV!r}
[forcing]
type = "constant"
ambient_pressure = {P0!r}
[solve]
equation = "rayleigh_plesset"
t_end = {t_end!r}
rtol = 1e-11
atol = 1e-14
[output]
interval = {dt!r}
[thermal]
gas = "heat_transfer"
ambient_temperature = {T_INF!r}
gamma = {GAMMA!r}
conductivity_a = {A_G!r}
conductivity_b = {B_G!r}
bubble_points = 24
"""


def maxima(t: list[float], x: list[float]) -> list[tuple[float, float]]:
    out = []
    for i in range(1, len(x) - 1):
        if x[i] > x[i - 1] and x[i] >= x[i + 1] and x[i] > 0.0:
            h = t[i + 1] - t[i]
            a, b, c = x[i - 1], x[i], x[i + 1]
            d = a - 2.0 * b + c
            s = 0.5 * (a - c) / d if d != 0.0 else 0.0
            out.append((t[i] + s * h, b - 0.25 * (a - c) * s))
    return out


def fit_line(xs: list[float], ys: list[float]) -> float:
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    return sum((a - mx) * (b - my) for a, b in zip(xs, ys)) / sum((a - mx) ** 2 for a in xs)


def main(argv: list[str]) -> int:
    hb, work = argv[1], argv[2]
    os.makedirs(work, exist_ok=True)
    ok = True
    print("| R0 [m] | f theory [Hz] | f run | rel. | decay theory [1/s] | decay run | rel. |")
    print("|---|---|---|---|---|---|---|")
    for R0 in (1e-6, 1e-5, 1e-4, 1e-3):
        w = lin.ringdown(R0, RHO, MU, S, P0, PV, GAMMA, A_G * T_INF + B_G, T_INF, 4.0 * G)
        period = 2.0 * math.pi / w.real
        n_per = min(12.0, max(4.0, 3.0 * w.real / (2.0 * math.pi * w.imag)))  # to ~e^-3, 4..12
        path = os.path.join(work, f"ringdown_{R0:.0e}.toml")
        with open(path, "w", encoding="utf-8") as f:
            f.write(scene(R0, n_per * period, period / 200.0))
        out = os.path.join(work, f"ringdown_{R0:.0e}.csv")
        r = subprocess.run([hb, "run", path, "-o", out, "--summary", os.devnull],
                           capture_output=True, text=True)
        if r.returncode != 0:
            print(f"R0 = {R0:g}: run failed (exit {r.returncode}): {r.stderr.strip()[-500:]}")
            ok = False
            continue
        with open(out, newline="") as f:
            rows = list(csv.DictReader(f))
        t = [float(row["t_s"]) for row in rows]
        x = [float(row["R_m"]) / R0 - 1.0 for row in rows]
        m = maxima(t, x)[1:]  # the first maximum is the start
        if len(m) < 3:
            print(f"R0 = {R0:g}: only {len(m)} maxima located")
            ok = False
            continue
        T = fit_line(list(range(len(m))), [a for a, _ in m])
        decay = -fit_line([a for a, _ in m], [math.log(b) for _, b in m])
        f_run, f_th = 1.0 / T, w.real / (2.0 * math.pi)
        e_f, e_d = abs(f_run / f_th - 1.0), abs(decay / w.imag - 1.0)
        ok = ok and e_f <= TOL and e_d <= TOL
        print(f"| {R0:.0e} | {f_th:.6g} | {f_run:.6g} | {e_f:.1e} | {w.imag:.6g} | {decay:.6g} "
              f"| {e_d:.1e} |")
    print("ringdown: " + ("every radius within 1 % of the linear theory" if ok else "FAILED"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
