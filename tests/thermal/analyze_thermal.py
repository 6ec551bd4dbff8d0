"""`hyperbubble analyze` on thermal scenes against Prosperetti's (1977) linear theory.

The C port in src/lib/hb_analyze.c (complex.h) must give the root of the oracle
tests/thermal/prosperetti_linear.py (the one thermal.ringdown checks the solver against) for
air bubbles in water from 1 um to 1 mm (the isothermal-to-adiabatic range), under a neo-Hookean
gel (dE/dL(1) = 4G) and a Newtonian liquid: frequency, decay rate, effective polytropic
exponent Re Phi/3 and Peclet number to 1e-8 relative (both stop Newton at steps below 1e-9 of
|w|, so they agree far better; a wrong sign or factor in Phi is O(1)).  A polytropic scene's
output must not gain the thermal block.

    python3 analyze_thermal.py HYPERBUBBLE WORKDIR
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import prosperetti_linear as pl  # noqa: E402

SCENE = """schema = 1
[medium]
model = "{model}"
density = 1000.0
sound_speed = 1500.0
viscosity = 1.0e-3
surface_tension = 0.0725
{params}
[bubble]
radius = {R0!r}
initial_radius = {R0!r}
polytropic_exponent = 1.4
[forcing]
type = "constant"
ambient_pressure = 101325.0
[solve]
equation = "rayleigh_plesset"
t_end = 1.0e-6
{thermal}"""
THERMAL = """[thermal]
gas = "heat_transfer"
ambient_temperature = 293.15
conductivity_a = 5.28e-5
conductivity_b = 1.165e-2
gamma = 1.4
"""


def analyze(cli: str, path: str) -> dict:
    r = subprocess.run([cli, "analyze", path], capture_output=True, text=True, timeout=60)
    if r.returncode != 0:
        raise SystemExit(f"analyze {path}: rc {r.returncode}\n{r.stderr}")
    return json.loads(r.stdout)


def main() -> int:
    cli, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    worst = 0.0
    for model, params, G in (("neo_hookean", "[medium.parameters]\nshear_modulus = 1.0e3", 1e3),
                             ("newtonian", "", 0.0)):
        for R0 in (1e-6, 1e-5, 1e-4, 1e-3):
            path = os.path.join(work, f"th_{model}_{R0:.0e}.toml")
            with open(path, "w", encoding="utf-8") as f:
                f.write(SCENE.format(model=model, params=params, R0=R0, thermal=THERMAL))
            a = analyze(cli, path)["thermal_linear_theory"]
            K = 5.28e-5 * 293.15 + 1.165e-2
            w = pl.ringdown(R0, 1000.0, 1e-3, 0.0725, 101325.0, 0.0, 1.4, K, 293.15, 4.0 * G)
            pB0 = 101325.0 + 2 * 0.0725 / R0
            D = K * 0.4 * 293.15 / (1.4 * pB0)
            ph = pl.phi(w.real, R0, D, 1.4)
            want = {"natural_frequency_Hz": w.real / (2 * math.pi), "decay_rate_per_s": w.imag,
                    "effective_polytropic_exponent": ph.real / 3.0,
                    "peclet_number": w.real * R0 * R0 / D, "thermal_diffusivity_m2_per_s": D}
            for key, v in want.items():
                e = abs(a[key] / v - 1.0)
                worst = max(worst, e)
                if e > 1e-8:
                    print(f"FAIL {model} R0 = {R0:g}: {key} = {a[key]!r}, oracle {v!r} ({e:.1e})")
                    return 1
            print(f"{model:12s} R0 = {R0:.0e} m: f = {a['natural_frequency_Hz']:.6g} Hz, decay "
                  f"{a['decay_rate_per_s']:.6g} 1/s, k_eff = "
                  f"{a['effective_polytropic_exponent']:.4f}, Pe = {a['peclet_number']:.3g}")
    path = os.path.join(work, "polytropic.toml")
    with open(path, "w", encoding="utf-8") as f:
        f.write(SCENE.format(model="newtonian", params="", R0=1e-5, thermal=""))
    if "thermal_linear_theory" in analyze(cli, path):
        print("FAIL: a polytropic scene printed thermal_linear_theory")
        return 1
    print(f"max relative deviation from the oracle: {worst:.1e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
