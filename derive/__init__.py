"""derive — build-time symbolic derivation of hyperbubble's constitutive models.

Pipeline (one module per stage):

    spec.py       TOML spec file  -> ModelSpec (validated; errors name file, key, expectation)
    mechanics.py  ModelSpec       -> Cauchy stress of the spherical incompressible deformation,
                                     T_θθ − T_rr as a function of the hoop stretch λ (eqs 2.1–2.5, 2.15)
    elastic.py    mechanics       -> elastic term E(L), dE/dL, d²E/dL² (closed form or quadrature)
    verify.py     elastic         -> the checks every model must pass before it is emitted
    cprinter.py   sympy exprs     -> C99 text (printer subclass; nothing patches emitted text)
    emit.py       verified model  -> generated/hb_model_<name>.h, registry, MANIFEST, docs

Only sympy (and mpmath, which sympy depends on) is used.
"""

__version__ = "0.1.0"
