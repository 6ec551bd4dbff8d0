"""docs/models.md, generated from the shipped specs (never edited by hand)."""

from __future__ import annotations

import sympy as sp

from .elastic import QUADRATURE


def _latex(e) -> str:
    return sp.latex(e).replace("\\lambda", "\\lambda")


def models_markdown(builts) -> str:
    out = ["<!-- GENERATED FILE - DO NOT EDIT: written by `cmake --build build --target regenerate` "
           "from derive/models/*.toml -->",
           "# Constitutive models",
           "",
           "Every model below is derived from its spec file by `derive/` (sympy) and verified before it is",
           "emitted: stress-free reference, E(1) = 0, small strain E ≈ 4ηε, closed form against mpmath",
           "quadrature, oracle, and the double-precision accuracy of the emitted C against mpmath",
           "(`hyperbubble verify SPEC.toml` prints every check). L = R/R0, λ = r/r_o is the hoop stretch,",
           "I1 = λ⁻⁴ + 2λ², I2 = λ⁴ + 2λ⁻². Accuracy is max |E − E_mp| / max(|E_mp|, η|L − 1|) over the",
           "verification grid (parameters at their defaults).",
           "",
           "| model | law | E(L) | accuracy (E, dE/dL) | valid L |",
           "|---|---|---|---|---|"]
    for b in builts:
        r = b.report
        meth = "closed form" if b.term.method == "closed_form" else "numerical"
        out.append(f"| `{b.spec.name}` | {b.spec.law} | {meth} | {r.max_err_E:.1e}, {r.max_err_dE:.1e} | "
                   f"({r.domain[0]:.3g}, {r.domain[1]:.3g}) |")
    out.append("")
    for b in builts:
        s, t, r = b.spec, b.term, b.report
        out += [f"## `{s.name}`", "", s.description, "", f"Reference: {s.reference}  ", f"Spec: `{b.spec_rel}`", ""]
        if s.parameters:
            out += ["| parameter | symbol | unit | default | range |", "|---|---|---|---|---|"]
            for p in s.parameters:
                out.append(f"| `{p.name}` | ${sp.latex(p.symbol)}$ | {p.unit} | {p.default:g} | [{p.lo:g}, {p.hi:g}] |")
            out.append("")
        var = {"strain_energy": "W(I_1, I_2)", "stretch_energy": "W(\\lambda_1, \\lambda_2, \\lambda_3)",
               "stress_difference": "T_{\\theta\\theta} - T_{rr}"}[s.law]
        out += [f"Law: $${var} = {_latex(s.law_expr)}$$", "",
                f"Linear shear modulus: $\\eta = {_latex(s.shear_modulus)}$", "",
                f"Stress difference: $$T_{{\\theta\\theta}} - T_{{rr}} = {_latex(sp.simplify(t.D))}$$", ""]
        if t.E is not None:
            out += [f"Elastic term (closed form): $$E(L) = {_latex(t.E)}$$", ""]
        else:
            out += ["Elastic term: numerical — no closed form "
                    f"({t.note}); E(L) = ∫₁ᴸ g(λ) dλ by adaptive {QUADRATURE['nodes']}-point Gauss–Legendre "
                    "in s = ln λ, with", "",
                    f"$$g(\\lambda) = \\frac{{dE}}{{dL}} = {_latex(t.g)}$$", ""]
        if s.oracle is not None:
            out += [f"Oracle ({s.oracle_source}): $$E = {_latex(s.oracle)}$$", ""]
        out += [f"Verified accuracy in double precision: E {r.max_err_E:.2e} (worst at L = {r.where_E:.6g}), "
                f"dE/dL {r.max_err_dE:.2e} (worst at L = {r.where_dE:.6g}), {r.n_points} stretches; "
                f"valid interval L ∈ ({r.domain[0]:.4g}, {r.domain[1]:.4g}).", ""]
    out += ["## Writing a spec", "",
            "A spec is one TOML file: `name`, `description`, `reference`, `linear_shear_modulus` (an",
            "expression of the parameters), exactly one of `strain_energy` (in `I1`, `I2`),",
            "`stretch_energy` (in `l1`, `l2`, `l3`) or `stress_difference` (in `lam`), then one",
            "`[[parameters]]` table per parameter (`name`, optional `symbol`, `unit`, `default`,",
            "`range = [min, max]`, `description`), and optionally `[oracle]` (`E` in `L`, `source`) and",
            "`[domain]` (`constraint = \"I1 - 3 < Jm\"`), and optionally `closed_form`: absent, E(L) is",
            "found in closed form when the integrand is a Laurent polynomial in the stretch (every W",
            "polynomial in I1, I2) and by the verified quadrature otherwise; `true` also asks sympy's",
            "`integrate` (no time limit: it can take minutes; its answer is used only if it agrees",
            "with mpmath); `false` always uses the quadrature. No clock decides it, so the generated",
            "code is the same on every machine. Put it in a folder, configure with",
            "`cmake -DHB_MODEL_DIRS=/that/folder`, rebuild, and `hyperbubble models` lists it.", ""]
    return "\n".join(out)
