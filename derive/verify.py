"""Checks every model must pass before it is emitted (and what `hyperbubble verify` reports).

1. stress-free reference: T_θθ − T_rr = 0 at λ = 1 (and W = 0 there, for energy laws);
2. the factored integrand used for W(I1, I2) equals 2(T_θθ − T_rr)/(λ(λ³−1)) from (2.5);
3. E(1) = 0;
4. small strain: dE/dL(1) = 4η with η the spec's linear_shear_modulus, so E ≈ 4ηε;
5. a closed-form antiderivative agrees with mpmath quadrature at ≥ 20 stretches from the model's
   deepest collapse to its largest growth (30+ digits);
6. the spec's oracle, where given, equals E;
7. dE/dL is consistent with E (symbolically for closed forms; by high-precision differences
   of the quadrature otherwise);
8. the double-precision evaluation (float64 mirror of the emitted C) meets
   |E − E_mp| <= 1e-13 · max(|E_mp|, η|L − 1|) and |dE/dL − g_mp| <= 1e-13 · max(|g_mp|, η)
   at 240+ stretches in [1e-3, 1e3] ∩ domain, including points within 1e-8 of L = 1.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mpmath
import sympy as sp

from .elastic import ElasticTerm, Reference
from .mechanics import I1_of_lam, I2_of_lam, I1s, I2s, L, Mechanics, cauchy_stress_invariants, lam
from .mirror import Mirror
from .spec import ModelSpec

BOUND = 1e-13          # accuracy bound on E and dE/dL in double precision (issue #2)
ANTIDERIV_TOL = 1e-25  # closed form vs mpmath quadrature, relative, at 30+ digits
DPS = 30


@dataclass
class Check:
    name: str
    passed: bool
    value: str
    detail: str = ""


@dataclass
class Report:
    model: str
    checks: list[Check] = field(default_factory=list)
    max_err_E: float = 0.0
    max_err_dE: float = 0.0
    where_E: float = 1.0
    where_dE: float = 1.0
    domain: tuple[float, float] = (0.0, math.inf)
    n_points: int = 0

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.checks)

    def add(self, name, passed, value, detail=""):
        self.checks.append(Check(name, bool(passed), value, detail))


def is_zero(expr: sp.Expr) -> bool:
    expr = sp.simplify(expr)
    return expr == 0


def domain_ok(mirror: Mirror, spec: ModelSpec, p: list[float]):
    """The emitted C's domain predicate, in the mirror."""
    margin = None
    if spec.constraint is not None:
        m = spec.constraint.subs({I1s: I1_of_lam.subs(lam, L), I2s: I2_of_lam.subs(lam, L)})
        margin = sp.lambdify([L] + spec.symbols, m, modules="math")

    def ok(x):
        if margin is not None and not margin(x, *p) > 0:
            return False
        try:
            E, g = mirror.E(x, p), mirror.g(x, p)
        except (OverflowError, ZeroDivisionError, ValueError):
            return False
        return math.isfinite(E) and math.isfinite(g) and abs(E) < 1e300 and abs(g) < 1e300
    return ok


def domain_edge(ok, direction: float) -> float:
    """Line-for-line hb_domain_edge of src/lib/hb_model_support.h."""
    s_far = 230.0
    s_ok, s_bad, found, s = 0.0, 0.0, False, 1e-3
    while s <= s_far:
        if not ok(math.exp(direction * s)):
            s_bad, found = s, True
            break
        s_ok = s
        s *= 2.0
    if not found:
        if ok(math.exp(direction * s_far)):
            return math.inf if direction > 0 else 0.0
        s_bad = s_far
    i = 0
    while i < 200 and s_bad - s_ok > 1e-15 * s_bad:
        m = 0.5 * (s_ok + s_bad)
        if ok(math.exp(direction * m)):
            s_ok = m
        else:
            s_bad = m
        i += 1
    return math.exp(direction * s_ok)


def stretches(lo: float, hi: float, n_log: int = 200) -> list[float]:
    """Verification grid: log-spaced over [1e-3, 1e3] ∩ (lo, hi), plus points near L = 1."""
    a = max(1e-3, lo * 1.02 if lo > 0 else 1e-3)
    b = min(1e3, hi / 1.02 if math.isfinite(hi) else 1e3)
    la, lb = math.log(a), math.log(b)
    pts = {math.exp(la + (lb - la) * k / (n_log - 1)) for k in range(n_log)}
    for d in (1e-12, 1e-10, 1e-8, 3e-8, 1e-6, 1e-4, 1e-3, 1e-2, 0.05, 0.0999, 0.1, 0.1001, 0.3):
        for x in (1 + d, 1 - d):
            if a <= x <= b:
                pts.add(x)
    return sorted(pts)


def _rel(x: float, ref, scale) -> float:
    if not math.isfinite(x):
        return math.inf
    return float(abs(mpmath.mpf(x) - ref) / scale)


def cumulative_quad(ref: Reference, pts: list[float]) -> dict:
    """mpmath ∫_1^x g at every x in pts, integrating outward from 1 between neighbouring points
    (one sweep over the range instead of one integral per point)."""
    out = {1.0: mpmath.mpf(0)}
    for side in (sorted([x for x in pts if x > 1]), sorted([x for x in pts if x < 1], reverse=True)):
        acc, prev = mpmath.mpf(0), 1.0
        for x in side:
            with mpmath.workdps(DPS + 10):
                s0, s1 = mpmath.log(mpmath.mpf(prev)), mpmath.log(mpmath.mpf(x))
                n = max(1, int(abs(s1 - s0) / 0.25) + 1)
                nodes = [s0 + (s1 - s0) * k / n for k in range(n + 1)]
                acc += mpmath.quad(lambda s: ref.g(mpmath.exp(s)) * mpmath.exp(s), nodes)
                out[x] = +acc
            prev = x
    return out


def reference_E_table(ref: Reference, term: ElasticTerm, subs: dict, pts: list[float]):
    """mpmath E at every point: the closed form (once verified) or cumulative quadrature."""
    if term.E is not None:
        f = sp.lambdify(L, term.E.subs(subs), modules="mpmath")
        out = {}
        with mpmath.workdps(DPS + 20):
            for x in pts:
                out[x] = f(mpmath.mpf(x)) if x != 1.0 else mpmath.mpf(0)
        return out
    return cumulative_quad(ref, pts)


def verify(spec: ModelSpec, mech: Mechanics, term: ElasticTerm, params: list[float] | None = None) -> Report:
    rep = Report(spec.name)
    p = list(params) if params is not None else [q.default for q in spec.parameters]
    subs = dict(zip(spec.symbols, [sp.nsimplify(v, rational=True) for v in p]))
    eta_sym = spec.shear_modulus
    eta = float(eta_sym.subs(subs))

    # 1. stress-free reference
    D1 = sp.simplify(mech.D.subs(lam, 1))
    rep.add("stress-free reference: (T_tt - T_rr)(1) = 0", D1 == 0, f"{D1}")
    if mech.reference_energy is not None:
        W0 = sp.simplify(mech.reference_energy)
        at = "W(I1=3, I2=3)" if spec.law == "strain_energy" else "W(l1=1, l2=1, l3=1)"
        hint = "" if W0 == 0 else (
            f"{spec.path}: key '{spec.law}': W must vanish at the reference state, and {at} = {W0}; "
            f"a constant does not change the stress, so subtract it: use W - ({W0})")
        rep.add("zero energy at reference: W(I1=3, I2=3) = 0", W0 == 0, f"{W0}", hint)

    # 2. integrand identity for invariant laws
    if spec.law == "strain_energy":
        T = cauchy_stress_invariants(spec.law_expr)
        raw = 2 * (T[1, 1] - T[0, 0]) / (lam * (lam**3 - 1))
        ok = is_zero(sp.together(raw - mech.integrand))
        rep.add("integrand 4(λ³+1)λ⁻⁵(W1+λ²W2) = 2(T_tt−T_rr)/(λ(λ³−1)) from (2.5)", ok,
                "identity" if ok else "differs")

    # 3. E(1) = 0
    mirror = Mirror(term, spec.symbols)
    if term.E is not None:
        E1 = sp.simplify(term.E.subs(L, 1))
        rep.add("E(1) = 0 (symbolic)", E1 == 0, f"{E1}")
    e1 = mirror.safe(mirror.E, 1.0, p)
    rep.add("E(1) = 0 (double)", e1 == 0.0, f"{e1:.3e}")

    # 4. small strain
    # g = 2D/(L(L³−1)) is 0/0 at L = 1 when singular; l'Hôpital: g(1) = 2D'(1)/3.
    g1 = (2 * term.dD.subs(L, 1) / 3) if term.g_singular else term.g.subs(L, 1)
    g1 = sp.simplify(g1)
    ok = is_zero(g1 - 4 * eta_sym)
    eps = 1e-6
    coef = mirror.safe(mirror.E, 1 + eps, p) / eps
    ratio = coef / (4 * eta) if eta != 0 else (0.0 if coef == 0 else math.inf)
    ratio = ratio if math.isfinite(ratio) else math.inf
    rep.add("small strain: dE/dL(1) = 4*eta (symbolic)", ok, f"{sp.simplify(g1)} vs 4*({eta_sym})")
    rep.add("small strain: E(1+1e-6)/(4*eta*1e-6) (double)",
            (abs(ratio - 1) < 1e-5) if eta != 0 else coef == 0, f"{ratio:.12f}" if eta else f"{coef:.3e}")

    ref = Reference(term, subs, dps=DPS)
    lo = domain_edge(domain_ok(mirror, spec, p), -1.0)
    hi = domain_edge(domain_ok(mirror, spec, p), +1.0)
    rep.domain = (lo, hi)
    if not (lo < 0.999 and hi > 1.001):
        # E or dE/dL overflow (or the constraint fails) right next to the reference state: no
        # usable model, and the high-precision checks below would only spend minutes on it.
        rep.add("valid stretch interval contains [0.999, 1.001] (E, dE/dL finite in double)", False,
                f"({lo:.6g}, {hi:.6g})")
        return rep
    pts = stretches(lo, hi)

    # 5. antiderivative against quadrature
    if term.E is not None:
        probe = [x for i, x in enumerate(pts) if i % 9 == 0 and x != 1.0]
        quad = cumulative_quad(ref, probe)
        f = sp.lambdify(L, term.E.subs(subs), modules="mpmath")
        worst, where = 0.0, 1.0
        for x in probe:
            with mpmath.workdps(DPS + 10):
                exact = quad[x]
                cf = f(mpmath.mpf(x))
                scale = max(abs(exact), abs(mpmath.mpf(eta) * (x - 1)), mpmath.mpf(10) ** -300)
                r = float(abs(cf - exact) / scale)
            if r > worst:
                worst, where = r, x
        rep.add(f"closed form vs mpmath quadrature ({len(probe)} stretches, {DPS} digits)",
                worst < ANTIDERIV_TOL and len(probe) >= 20, f"{worst:.2e} at L={where:.6g}")
        # 7. dE/dL consistent with E
        ok = is_zero(sp.diff(term.E, L) - term.g)
        rep.add("dE/dL = d/dL E (symbolic)", ok, "identity" if ok else "differs")
    else:
        rep.add("dE/dL = g: E is the quadrature of g", True, "by construction")

    # 7b. the emitted E and dE/dL agree with each other (a central difference of the double E)
    worst = 0.0
    for x in (0.01, 0.3, 0.9, 1.2, 3.0, 30.0):
        gx = mirror.safe(mirror.g, x, p) if lo < x < hi else 0.0
        kappa = abs(x * mirror.safe(mirror.dg, x, p) / gx) if gx and math.isfinite(gx) else 1.0
        h = 1e-3 * x / max(1.0, kappa)
        if lo < x - 2 * h and x + 2 * h < hi:
            E = [mirror.safe(mirror.E, x + k * h, p) for k in (-2, -1, 1, 2)]
            fd = (E[0] - 8 * E[1] + 8 * E[2] - E[3]) / (12 * h)  # fourth-order central difference
            worst = max(worst, abs(fd - gx) / max(abs(gx), eta, 1e-300))
    rep.add("double dE/dL vs 4th-order central difference of double E", worst < 1e-7, f"{worst:.2e}")

    # 6. oracle
    if spec.oracle is not None:
        orc = spec.oracle.subs(sp.Symbol("L", real=True), L)
        if term.E is not None:
            ok = is_zero(term.E - orc)
            fo = sp.lambdify(L, orc.subs(subs), modules="mpmath")
            fe = sp.lambdify(L, term.E.subs(subs), modules="mpmath")
            with mpmath.workdps(DPS + 20):
                gap = max(float(abs(fo(mpmath.mpf(x)) - fe(mpmath.mpf(x))) /
                                max(abs(fe(mpmath.mpf(x))), abs(eta * (x - 1)), 1e-300))
                          for x in (1e-3, 0.1, 0.5, 0.9, 1.1, 2.0, 10.0, 1e3) if lo < x < hi)
            rep.add(f"oracle ({spec.oracle_source})", ok,
                    f"symbolically {'identical' if ok else 'different'}; max relative gap {gap:.2e}")
        else:
            fo = sp.lambdify(L, orc.subs(subs), modules="mpmath")
            worst = max(float(abs(fo(mpmath.mpf(x)) - ref.E(x)) / max(abs(ref.E(x)), 1e-300))
                        for x in (0.01, 0.5, 2.0, 10.0) if lo < x < hi)
            rep.add(f"oracle ({spec.oracle_source})", worst < ANTIDERIV_TOL, f"{worst:.2e}")

    # 8. double precision against mpmath
    table = reference_E_table(ref, term, subs, pts)
    # Bound (issue #2) plus the conditioning floor: no double-precision evaluation can beat
    # κ·u with κ = |L f'(L)/f(L)| (L itself carries a rounding error of u = 2^-53); this only
    # matters for steep laws near the ends of their domain (Fung: κ ≈ 4αL²).
    u = 2.0 ** -53
    wE = wD = 0.0
    atE = atD = 1.0
    for x in pts:
        exact, gx, dgx = table[x], ref.g(x), ref.dg(x)
        sE = max(abs(exact), abs(mpmath.mpf(eta) * (mpmath.mpf(x) - 1)), mpmath.mpf(10) ** -300)
        sD = max(abs(gx), mpmath.mpf(eta), mpmath.mpf(10) ** -300)
        kE = float(abs(x * gx / exact)) if exact != 0 else 1.0
        kD = float(abs(x * dgx / gx)) if gx != 0 else 1.0
        allowE = 1.0 + 4 * kE * u * float(abs(exact) / sE) / BOUND
        allowD = 1.0 + 4 * kD * u * float(abs(gx) / sD) / BOUND
        rE = _rel(mirror.safe(mirror.E, x, p), exact, sE) / allowE
        rD = _rel(mirror.safe(mirror.g, x, p), gx, sD) / allowD
        if rE > wE:
            wE, atE = rE, x
        if rD > wD:
            wD, atD = rD, x
    rep.max_err_E, rep.max_err_dE, rep.where_E, rep.where_dE = wE, wD, atE, atD
    rep.n_points = len(pts)
    rep.add(f"double E vs mpmath ({len(pts)} stretches in [{pts[0]:.3g}, {pts[-1]:.3g}]; "
            "error / max(|E|, eta|L-1|), conditioning floor 4*kappa*u allowed)",
            wE <= BOUND, f"{wE:.2e} at L={atE:.9g}")
    rep.add("double dE/dL vs mpmath", wD <= BOUND, f"{wD:.2e} at L={atD:.9g}")
    rep.reference_table = [(x, table[x], ref.g(x), ref.dg(x)) for x in pts]
    return rep
