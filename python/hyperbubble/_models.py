"""hb.models and hb.elastic: the registered constitutive models."""
import ctypes
import numbers

import numpy as np

from ._lib import lib, errbuf, decode, ERRLEN, MODEL_ABI_VERSION, MAX_PARAMS, c_double_p


def _model_dict(m):
    params = [m.params[k] for k in range(m.n_params)]
    p = (ctypes.c_double * MAX_PARAMS)(*[q.default_value for q in params])
    lo, hi = ctypes.c_double(), ctypes.c_double()
    m.domain(p, ctypes.byref(lo), ctypes.byref(hi))
    return {
        "name": decode(m.name),
        "description": decode(m.description),
        "reference": decode(m.reference),
        "law": decode(m.law),
        "method": decode(m.method),
        "verified_rel_error": m.verified_rel_error,
        "domain": (lo.value, hi.value),
        "shear_modulus": m.shear_modulus(p),
        "parameters": [{"name": decode(q.name), "unit": decode(q.unit),
                        "description": decode(q.description), "default": q.default_value,
                        "range": (q.min_value, q.max_value)} for q in params],
    }


def models():
    """The registered models, as `hyperbubble models --json` lists them: name, description,
    reference, law, method, verified_rel_error, the domain (L_min, L_max) and shear modulus
    at the default parameters, and the parameters (name, unit, description, default, range)."""
    out = []
    for i in range(lib.hb_model_count()):
        m = lib.hb_model_at(i).contents
        if m.abi_version != MODEL_ABI_VERSION:
            raise ImportError(f"model {decode(m.name)}: ABI {m.abi_version}, this package "
                              f"reads {MODEL_ABI_VERSION}")
        out.append(_model_dict(m))
    return out


def _find(model):
    if not isinstance(model, str):
        raise TypeError(f"model: expected a model name (str), got {type(model).__name__}")
    mp = lib.hb_model_find(model.encode())
    if not mp:
        names = [decode(lib.hb_model_at(i).contents.name) for i in range(lib.hb_model_count())]
        raise ValueError(f"model: unknown model '{model}'; expected one of {', '.join(names)}")
    return mp


def elastic(model, L, **params):
    """E(L) and dE/dL (Pa) of `model` at the stretches L = R/R0 (any shape), with the model's
    default parameters overridden by keyword (elastic("gent", L, locking_invariant=3)).
    Returns (E, dE_dL), arrays shaped like L; NaN where L is outside the model's domain.
    A parameter outside its declared range raises ValueError naming it."""
    mp = _find(model)
    m = mp.contents
    names = [decode(m.params[k].name) for k in range(m.n_params)]
    p = (ctypes.c_double * MAX_PARAMS)(*[m.params[k].default_value for k in range(m.n_params)])
    for k, v in params.items():
        if k not in names:
            raise ValueError(f"{k}: model '{model}' has no parameter '{k}'; expected one of "
                             f"{', '.join(names) if names else '(none)'}")
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
            raise TypeError(f"{k}: expected a number, got {type(v).__name__}")
        p[names.index(k)] = float(v)
    try:
        a = np.asarray(L, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"L: expected an array of numbers, got {type(L).__name__}") from None
    if not a.flags.c_contiguous:
        a = a.copy(order="C")  # else L itself when it is C-contiguous float64
    E = np.empty_like(a)
    dE = np.empty_like(a)
    err = errbuf()
    rc = lib.hb_elastic_eval(mp, p, a.size, a.ctypes.data_as(c_double_p),
                             E.ctypes.data_as(c_double_p), dE.ctypes.data_as(c_double_p),
                             err, ERRLEN)
    if rc != 0:
        raise ValueError(decode(err.value))
    return E, dE
