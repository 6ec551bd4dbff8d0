"""Ring-down of a small perturbation against Prosperetti's linear theory (tests/thermal).

    ringdown.py HYPERBUBBLE WORKDIR

For R0 = 1 um, 10 um, 100 um and 1 mm (air in water, Rayleigh-Plesset, neo-Hookean gel with
G = 1 kPa, heat conduction in the gas with the cold-liquid wall), the bubble starts at rest at
R(0) = R0 (1 + 1e-4) holding the gas of the equilibrium at R0 (an isothermal fill at T_inf), and
rings down.  The complex frequency is read from the series by the matrix-pencil method (Hua &
Sarkar 1990): x(t) = R/R0 - 1 sampled uniformly is a sum of damped exponentials, the oscillating
pair of largest amplitude is the bubble's mode.  Reading maxima instead is biased by the gas's
non-oscillating thermal modes, which the start excites: at 1 mm the slowest decays at
D pi^2/R0^2 = 224 1/s, slower than the oscillation (268 1/s), and shifts the maxima for the whole
record.  It is compared with the complex root of prosperetti_linear.ringdown, to 0.1 % (the
goal is 1 %; measured: 4e-5 at worst, 1 mm): the linear
theory of the same homobaric, cold-wall model, evaluated with K(T_inf).  What is not in the
theory and its size: the nonlinearity (x^2 = 1e-8 of the frequency), K(T)'s variation
(dT/T ~ 3 (gamma - 1) x = 1e-4), the discretisation (spectral in bubble_points, thermal.convergence).
Needs numpy.  Exit 0 when every radius agrees, 1 otherwise; prints the table.
"""

from __future__ import annotations

import csv
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402

import prosperetti_linear as lin  # noqa: E402

RHO, MU, S, P0, PV, G = 998.0, 1.0e-3, 0.0725, 101325.0, 0.0, 1.0e3
GAMMA, T_INF = 1.4, 293.15
A_G, B_G = 5.28e-5, 1.165e-2  # K(T) = A T + B of air (the peer references' values)
EPS = 1e-4
TOL = 1e-3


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


def pencil(x: "np.ndarray", dt: float) -> complex:
    """The complex frequency s (x ~ e^{s t}, Im s > 0) of the oscillating pair of largest
    amplitude in the uniformly sampled x (matrix pencil, model order from the singular values)."""
    n = len(x)
    L = n // 3
    Y = np.array([x[i:i + L + 1] for i in range(n - L)])
    _, sv, vh = np.linalg.svd(Y, full_matrices=False)
    m = min(12, int(np.sum(sv > 1e-9 * sv[0])))
    V = vh[:m].conj().T
    z = np.linalg.eigvals(np.linalg.pinv(V[:-1]) @ V[1:]).astype(complex)
    s = np.log(z) / dt
    amp = np.linalg.lstsq(np.vander(z, n, increasing=True).T, x.astype(complex), rcond=None)[0]
    osc = np.abs(s.imag) > 0.05 * np.abs(s)
    k = int(np.argmax(np.abs(amp) * osc))
    return complex(s[k].real, abs(s[k].imag))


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
        t = np.array([float(row["t_s"]) for row in rows])
        x = np.array([float(row["R_m"]) for row in rows]) / R0 - 1.0
        dec = 10  # 20 samples a period for the pencil
        sp = pencil(x[::dec], t[dec] - t[0])
        decay = -sp.real
        T = 2.0 * math.pi / sp.imag
        f_run, f_th = 1.0 / T, w.real / (2.0 * math.pi)
        e_f, e_d = abs(f_run / f_th - 1.0), abs(decay / w.imag - 1.0)
        ok = ok and e_f <= TOL and e_d <= TOL
        print(f"| {R0:.0e} | {f_th:.6g} | {f_run:.6g} | {e_f:.1e} | {w.imag:.6g} | {decay:.6g} "
              f"| {e_d:.1e} |")
    print("ringdown: " + ("every radius within 0.1 % of the linear theory" if ok else "FAILED"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
