"""Linear theory of a gas bubble with heat conduction in the gas (the oracle of the ring-down test).

Prosperetti (1977, JASA 61, 17) and Prosperetti, Crum & Commander (1988, JASA 83, 502, eqs. 13-16):
for R = R0 (1 + x e^{i w t}) with |x| << 1, a spatially uniform gas pressure and a liquid that
stays at T_inf at the wall (the cold-liquid approximation), the gas pressure perturbation is

    dp_B = -p_B0 Phi(w) x,   Phi = 3 gamma / (1 - 3 (gamma - 1) i chi [ sqrt(i/chi) coth sqrt(i/chi) - 1 ]),
    chi = D / (w R0^2),      D = K (gamma - 1) T_inf / (gamma p_B0)   (the gas's thermal diffusivity:
                                                                       rho_g c_p = gamma p / ((gamma - 1) T))

so that Phi -> 3 (isothermal, k = 1) as chi -> inf and Phi -> 3 gamma (adiabatic, k = gamma) as
chi -> 0; Re(Phi)/3 is the effective polytropic exponent and Im(Phi) > 0 the thermal damping.
Linearising the Rayleigh-Plesset wall equation of this project (docs/design.md; p_a = p_B - 2S/R -
4 mu Rdot/R - E, E(1) = 0, dE/dL(1) = k_el, 4G for neo-Hookean) gives the free oscillation

    -rho R0^2 w^2 + 4 i mu w + p_B0 Phi(w) - 2 S / R0 + k_el = 0,

solved here for the complex w (Newton's method in complex arithmetic from the adiabatic
undamped guess): a ring-down x ~ exp(-Im(w) t) cos(Re(w) t).  p_B0 = p0 + 2S/R0 - p_v is the
equilibrium gas pressure (the stress-free radius is the equilibrium radius).  Standard library
only (cmath).
"""

from __future__ import annotations

import cmath
import math


def phi(w: complex, R0: float, D: float, gamma: float) -> complex:
    """Prosperetti's Phi(w) (complex w allowed: the ring-down's frequency is complex)."""
    chi = D / (w * R0 * R0)
    z = cmath.sqrt(1j / chi)
    if abs(z) < 1e-3:  # z coth z - 1 = z^2/3 - z^4/45 + ...: no cancellation
        g = z * z / 3.0 - z ** 4 / 45.0
    elif z.real > 350.0:  # coth z = 1 to double precision
        g = z - 1.0
    else:
        g = z / cmath.tanh(z) - 1.0
    return 3.0 * gamma / (1.0 - 3.0 * (gamma - 1.0) * 1j * chi * g)


def ringdown(R0: float, rho: float, mu: float, S: float, p0: float, pv: float, gamma: float,
             K: float, T_inf: float, k_el: float = 0.0) -> complex:
    """The complex angular frequency w of the free linear oscillation: Re(w) rad/s, Im(w) 1/s."""
    pB0 = p0 + 2.0 * S / R0 - pv
    D = K * (gamma - 1.0) * T_inf / (gamma * pB0)

    def f(w: complex) -> complex:
        return -rho * R0 * R0 * w * w + 4j * mu * w + pB0 * phi(w, R0, D, gamma) - 2.0 * S / R0 + k_el

    w = complex(math.sqrt(max(3.0 * gamma * pB0 - 2.0 * S / R0 + k_el, 1e-300) / (rho * R0 * R0)), 0.0)
    for _ in range(100):
        h = 1e-7 * abs(w)
        df = (f(w + h) - f(w - h)) / (2.0 * h)  # f is analytic: a real step gives f'
        step = f(w) / df
        w -= step
        if abs(step) <= 1e-9 * abs(w):  # Phi is evaluated to ~1e-10 where chi is huge
            return w
    raise RuntimeError(f"ringdown: Newton did not converge for R0 = {R0}")


def _self_check() -> None:
    # limits of Phi: isothermal (D large) and adiabatic (D small), to the series' next term
    for gamma in (1.4, 5.0 / 3.0):
        assert abs(phi(1.0, 1.0, 1e6, gamma) - 3.0) < 1e-5
        assert abs(phi(1.0, 1.0, 1e-12, gamma) - 3.0 * gamma) < 1e-4
    # without conduction's damping (D -> 0) and viscosity the root is Minnaert's frequency
    w = ringdown(1e-3, 1000.0, 0.0, 0.0, 1e5, 0.0, 1.4, 1e-12, 293.15)
    minnaert = math.sqrt(3 * 1.4 * 1e5 / 1000.0) / 1e-3
    assert abs(w.real / minnaert - 1.0) < 1e-6 and abs(w.imag) < 1e-6 * minnaert, w
    # viscous damping alone (isothermal): Im w = 2 mu / (rho R0^2) exactly
    w = ringdown(1e-4, 1000.0, 1e-3, 0.0, 1e5, 0.0, 1.4, 1e10, 293.15)
    assert abs(w.imag / (2e-3 / (1000.0 * 1e-8)) - 1.0) < 1e-6, w


if __name__ == "__main__":
    _self_check()
    # air in water, the table of Prosperetti (1977)'s regime: k_eff and thermal damping vs R0
    for R0 in (1e-6, 1e-5, 1e-4, 1e-3):
        w = ringdown(R0, 1000.0, 1e-3, 0.0725, 101325.0, 0.0, 1.4, 2.6e-2, 293.15)
        pB0 = 101325.0 + 2 * 0.0725 / R0
        D = 2.6e-2 * 0.4 * 293.15 / (1.4 * pB0)
        k_eff = phi(w.real, R0, D, 1.4).real / 3.0
        print(f"R0 = {R0:.0e} m: f = {w.real / (2 * math.pi):.6g} Hz, decay rate {w.imag:.6g} 1/s,"
              f" k_eff = {k_eff:.4f}, Pe = R0^2 w / D = {R0 * R0 * w.real / D:.3g}")
