"""hyperbubble: one spherical bubble in a nonlinear Kelvin–Voigt medium, from Python.

    import numpy as np, hyperbubble as hb
    scene = hb.Scene.load("examples/rayleigh_collapse_neo_hookean.toml")
    r = hb.run(scene, times=np.linspace(0, 3e-7, 1001))
    r.t, r.R, r.summary["R_min_first"], r.events.t_min

A thin layer (ctypes) over the C library libhyperbubble: scenes are validated by the same
code as the CLI's, errors carry its messages, solves run with the GIL released.  docs/python.md.
"""
from ._lib import lib as _clib, decode as _decode
from ._scene import Scene, SceneError
from ._run import Result, Events, run, analyze
from ._models import models, elastic
from ._cli import Sweep, SpecError, CommandError, sweep, verify_spec, fit

__version__ = _decode(_clib.hb_version())

__all__ = ["Scene", "SceneError", "Result", "Events", "run", "analyze", "models", "elastic",
           "Sweep", "SpecError", "CommandError", "sweep", "verify_spec", "fit", "__version__"]
