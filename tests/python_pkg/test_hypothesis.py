"""Random bad and good inputs (python3-hypothesis; skipped where it is not installed): the
package either answers or raises SceneError/TypeError/ValueError, never crashes the process."""
import math
import tomllib

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings, HealthCheck, strategies as st  # noqa: E402

import hyperbubble as hb  # noqa: E402
from conftest import EXAMPLES  # noqa: E402

COLLAPSE = EXAMPLES / "rayleigh_collapse_neo_hookean.toml"
T_END = 3e-7
with open(COLLAPSE, "rb") as f:
    BASE = tomllib.load(f)
SCENE = hb.Scene.load(str(COLLAPSE))
FAST = settings(max_examples=60, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])

scalars = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**20, 10**20),
                    st.booleans(), st.text(max_size=8), st.none(), st.lists(st.floats(), max_size=3))
keys = st.sampled_from(["medium.density", "medium.viscosity", "bubble.radius",
                        "forcing.amplitude", "solve.t_end", "solve.rtol", "medium.model",
                        "forcing.type", "solve.method", "bubble.nope", "nope.x", "medium"])


@FAST
@given(keys, scalars)
def test_set_any_value(key, value):
    s = hb.Scene.load(str(COLLAPSE))
    # an accepted value may make the run long (solve.t_end = 1e19 s runs to max_steps: 50 s);
    # the test is about the status, so it caps the steps (the scene needs 1402)
    s.set("solve.max_steps", 20000)
    before = s.overrides
    try:
        s.set(key, value)
    except (hb.SceneError, TypeError):
        assert s.overrides == before
        return
    assert len(s.overrides) == len(before) + 1 and isinstance(hb.run(s, series=False).status, str)


@FAST
@given(st.sampled_from(["medium", "bubble", "forcing", "solve", "extra"]),
       st.text("abcdefghijklmnopqrstuvwxyz_", min_size=1, max_size=12), scalars)
def test_from_dict_extra_keys(table, key, value):
    d = {k: dict(v) if isinstance(v, dict) else v for k, v in BASE.items()}
    d.setdefault(table, {})
    if not isinstance(d[table], dict):
        return
    d[table] = dict(d[table], **{key: value})
    try:
        s = hb.Scene.from_dict(d)
    except hb.SceneError as e:
        assert str(e).startswith("<dict>: ")
        return
    except TypeError as e:
        assert str(e).startswith(f"{table}.{key}")
        return
    assert hb.run(s, series=False).status in ("ok", "max_steps", "step_size_underflow",
                                              "left_model_domain", "nonfinite")


@FAST
@given(st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=40))
def test_times_any_list(ts):
    good = len(ts) > 0 and all(math.isfinite(t) and 0 <= t <= T_END * (1 + 1e-12) for t in ts) \
        and all(b >= a for a, b in zip(ts, ts[1:]))
    try:
        r = hb.run(SCENE, times=ts)
    except ValueError as e:
        assert not good and str(e).startswith("times: ")
        return
    assert good
    np.testing.assert_array_equal(r.t, ts)


@FAST
@given(st.lists(st.floats(0.0, T_END), min_size=1, max_size=30).map(sorted))
def test_times_on_the_dense_output_of_one_run(ts):
    r = hb.run(SCENE, times=ts)
    np.testing.assert_array_equal(r.t, ts)
    # the same trajectory; only rhs_evals grows (GSL's dense output re-steps, counted as RHS calls)
    a, b = dict(r.summary), dict(hb.run(SCENE, series=False, events=False).summary)
    assert a.pop("rhs_evals") >= b.pop("rhs_evals") and a == b
    assert np.all(r.R >= r.summary["R_min"]) and np.all(r.R <= r.summary["R_max"])


@FAST
@given(st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=50),
       st.one_of(st.floats(-1e6, 1e11), st.just(math.nan)))
def test_elastic_any_input(L, mu):
    try:
        E, dE = hb.elastic("neo_hookean", L, shear_modulus=mu)
    except ValueError as e:
        assert not (0 <= mu <= 1e10) and str(e).startswith("parameter 'shear_modulus'")
        return
    a = np.asarray(L, dtype=float)
    assert E.shape == a.shape
    inside = np.isfinite(a) & (a > 1e-50) & (a < 1e70)
    assert np.all(np.isfinite(E[inside])) and np.all(np.isnan(E[~np.isfinite(a)]))
