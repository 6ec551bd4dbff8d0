"""The Python package against the library and the CLI: every function, identical numbers to
`hyperbubble run/analyze/models/elastic/sweep/verify`, thread safety, bad inputs."""
import gc
import json
import math
import os
import subprocess
import sys
import threading
import tomllib
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import hyperbubble as hb
from conftest import ROOT, EXAMPLES, cli, run_cli, cli_json

SCENES = sorted(EXAMPLES.glob("*.toml"))


def read_csv(text):
    lines = text.strip().splitlines()
    head = lines[0].split(",")
    rows = [ln.split(",") for ln in lines[1:]]
    return head, rows


# ------------------------------------------------------------------ loading and GSL


def test_version_and_library_paths():
    assert hb.__version__ == run_cli("--version").stdout.split()[-1]
    assert os.path.exists(hb._paths.LIBRARY) and os.path.exists(hb._paths.CLI)


def _gsl_probe(handler_off):
    # a GSL error reported through gsl_error: the default handler aborts the process
    code = ("import ctypes, sys\n"
            + ("import hyperbubble as hb; lib = hb._lib.lib\n" if handler_off else
               f"lib = ctypes.CDLL({hb._paths.LIBRARY!r})\n")
            + "lib.gsl_error(b'probe', b'probe.c', 1, 4)\n"  # GSL_EINVAL
              "print('alive')\n")
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)


def test_gsl_error_handler_is_off_after_import():
    p = _gsl_probe(True)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() == "alive"
    # the probe can fail: the same call without the package's import aborts
    assert _gsl_probe(False).returncode == -6  # SIGABRT


# ------------------------------------------------------------------ run vs the CLI


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.stem)
def test_run_summary_equals_cli_for_every_bundled_scene(path):
    expect = cli_json("run", path)
    s = hb.Scene.load(str(path))
    bare = hb.run(s, series=False, events=False)
    assert bare.summary == expect
    assert bare.status == expect["status"]
    full = hb.run(s)  # recording the series and events changes no number
    assert full.summary == expect
    assert len(full.events) == expect["n_minima"] + expect["n_maxima"]
    assert int((full.events.kind == -1).sum()) == expect["n_minima"]


def test_series_events_at_steps_equal_cli(tmp_path, cheap):
    run_cli("run", cheap, "-o", tmp_path / "s.csv", "--events", tmp_path / "e.csv")
    head, rows = read_csv((tmp_path / "s.csv").read_text())
    want = np.array(rows, dtype=float)
    r = hb.run(hb.Scene.load(cheap))
    got = np.column_stack([r.t, r.R, r.Rdot, r.Rddot, r.pB, r.pinf, r.E])
    assert head[:7] == ["t_s", "R_m", "Rdot_m_per_s", "Rddot_m_per_s2", "pB_Pa", "pinf_Pa",
                        "E_Pa"]
    np.testing.assert_array_equal(got, want[:, :7])  # %.17g round-trips: identical doubles
    _, erows = read_csv((tmp_path / "e.csv").read_text())
    np.testing.assert_array_equal(r.events.t, [float(e[0]) for e in erows])
    np.testing.assert_array_equal(r.events.R, [float(e[1]) for e in erows])
    np.testing.assert_array_equal(r.events.kind, [-1 if e[2] == "min" else 1 for e in erows])
    np.testing.assert_array_equal(r.events.t_min, r.events.t[r.events.kind == -1])
    np.testing.assert_array_equal(r.events.R_max, r.events.R[r.events.kind == 1])


def test_times_from_dense_output_equal_cli_output_times(tmp_path, collapse):
    times = np.linspace(0.0, 3e-7, 41)
    lit = "[" + ",".join(repr(float(t)) for t in times) + "]"
    run_cli("run", collapse, "--set", f"output.times={lit}", "-o", tmp_path / "s.csv")
    _, rows = read_csv((tmp_path / "s.csv").read_text())
    want = np.array(rows, dtype=float)
    scene = hb.Scene.load(collapse)
    r = hb.run(scene, times=times)
    np.testing.assert_array_equal(r.t, times)
    np.testing.assert_array_equal(np.column_stack([r.t, r.R, r.Rdot, r.pB, r.pinf]),
                                  want[:, [0, 1, 2, 4, 5]])
    assert r.R[0] == 10e-6  # R(0) = R0 of the scene
    assert r.pinf[-1] == 1e5 + 1e7  # p0 + the step amplitude
    # the times belong to this call only: the scene and other runs are untouched
    assert len(hb.run(scene).t) == hb.run(scene).summary["steps"] + 1
    # a list or a tuple is as good as an array
    np.testing.assert_array_equal(hb.run(scene, times=list(times)).R, r.R)


def test_series_times_are_the_requested_times_exactly(tmp_path, collapse):
    # t = (t / t*) t* is off by one ulp for this t: the series must carry the requested time
    t = 2.421438694241114e-08
    r = hb.run(hb.Scene.load(collapse), times=[0.0, t, 3e-7])
    assert r.t.tolist() == [0.0, t, 3e-7]
    run_cli("run", collapse, "--set", f"output.times=[{t!r}]", "-o", tmp_path / "s.csv")
    _, rows = read_csv((tmp_path / "s.csv").read_text())
    assert float(rows[0][0]) == t


def test_arrays_are_read_only_views_that_keep_the_solver(collapse):
    r = hb.run(hb.Scene.load(collapse), times=np.linspace(0, 3e-7, 1001))
    R, t = r.R, r.t
    assert not R.flags.writeable and not R.flags.owndata
    keep = R.copy()
    del r
    gc.collect()
    np.testing.assert_array_equal(R, keep)  # still valid: the view owns the solver
    assert t.shape == (1001,)
    with pytest.raises(ValueError):
        R[0] = 1.0


def test_failed_solve_returns_its_status(collapse):
    s = hb.Scene.load(collapse).set("solve.max_steps", 5)
    r = hb.run(s)
    assert r.status == "max_steps" and not r.ok
    assert r.summary == cli_json("run", collapse, "--set", "solve.max_steps=5")
    assert r.message


# ------------------------------------------------------------------ Scene


def test_scene_set_equals_cli_set(collapse):
    s = hb.Scene.load(collapse)
    before = hb.run(s).summary
    assert s.set("forcing.amplitude", 5e6) is s
    got = hb.run(s).summary
    want = cli_json("run", collapse, "--set", "forcing.amplitude=5e6")
    assert got["provenance"]["overrides"] == ["forcing.amplitude=5000000.0"]
    for d in (got, want):
        d["provenance"].pop("overrides")
    assert got == want and got["R_min_first"] != before["R_min_first"]
    assert s.overrides == ["forcing.amplitude=5000000.0"]
    assert s.name == collapse and len(s.sha256) == 64


def test_scene_set_bad_value_raises_at_once_and_keeps_scene(collapse):
    s = hb.Scene.load(collapse)
    before = hb.run(s).summary
    with pytest.raises(hb.SceneError) as e:
        s.set("medium.density", -1.0)
    p = run_cli("run", collapse, "--set", "medium.density=-1.0", check=False)
    assert p.returncode == 2
    assert p.stderr.strip() == "hyperbubble: " + str(e.value)
    with pytest.raises(hb.SceneError, match="--set forcing.amplitud: unknown key"):
        s.set("forcing.amplitud", 1.0)
    with pytest.raises(hb.SceneError):
        s.set("medium.density", float("nan"))
    assert hb.run(s).summary == before and s.overrides == []


def test_scene_load_error_is_the_library_message(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('schema = 1\n[medium]\nmodel = "neo_hookean"\nfoo = 1\n')
    with pytest.raises(hb.SceneError) as e:
        hb.Scene.load(bad)
    p = run_cli("run", bad, check=False)
    assert p.stderr.strip() == "hyperbubble: " + str(e.value)
    assert str(e.value) == f"{bad}:4:1: key 'medium.foo': unknown key (see docs/scene-format.md)"
    with pytest.raises(hb.SceneError, match="missing.toml"):
        hb.Scene.load(tmp_path / "missing.toml")


def _dict(path):
    with open(path, "rb") as f:
        return tomllib.load(f)


def test_from_dict_is_validated_by_the_same_code(collapse):
    d = _dict(collapse)
    got = hb.run(hb.Scene.from_dict(d)).summary
    want = hb.run(hb.Scene.load(collapse)).summary
    assert got["provenance"].pop("scene") == "<dict>"
    for k in ("scene", "scene_sha256"):
        want["provenance"].pop(k)
    got["provenance"].pop("scene_sha256")
    assert got == want
    d["medium"]["foo"] = 1
    with pytest.raises(hb.SceneError) as e:
        hb.Scene.from_dict(d)
    assert str(e.value) == "<dict>: key 'medium.foo': unknown key (see docs/scene-format.md)"
    d = _dict(collapse)
    d["extra"] = {"x": 1, "y": {"z": 2}}
    with pytest.raises(hb.SceneError, match=r"^<dict>: key 'extra\.x': unknown key"):
        hb.Scene.from_dict(d)
    d = _dict(collapse)
    d["medium"]["density"] = float("nan")
    with pytest.raises(hb.SceneError, match=r"^<dict>: key 'medium\.density': "):
        hb.Scene.from_dict(d)
    d = _dict(collapse)
    d["medium"]["density"] = "heavy"
    with pytest.raises(hb.SceneError, match=r"^<dict>: key 'medium\.density': "):
        hb.Scene.from_dict(d)


def test_from_dict_numpy_values_and_to_toml_round_trip(collapse):
    d = _dict(collapse)
    d["medium"]["density"] = np.float64(998.0)
    d["output"] = {"times": np.linspace(0, 3e-7, 7)}
    s = hb.Scene.from_dict(d)
    s.set("forcing.amplitude", np.float32(2e6)).set("solve.max_steps", np.int64(100000))
    text = s.to_toml()
    back = tomllib.loads(text)
    assert back["medium"]["density"] == 998.0 and back["forcing"]["amplitude"] == 2e6
    assert back["solve"]["max_steps"] == 100000 and len(back["output"]["times"]) == 7
    a, b = hb.run(s).summary, hb.run(hb.Scene.from_dict(back)).summary
    for x in (a, b):
        x["provenance"].pop("scene_sha256"), x["provenance"].pop("overrides")
    assert a == b
    f = hb.Scene.load(collapse).set("forcing.amplitude", 3e6)
    assert tomllib.loads(f.to_toml())["forcing"]["amplitude"] == 3e6
    assert tomllib.loads(f.to_toml())["medium"] == _dict(collapse)["medium"]


def test_bad_argument_types_name_the_argument(collapse):
    with pytest.raises(TypeError, match="^path:"):
        hb.Scene.load(3)
    with pytest.raises(TypeError, match="^d:"):
        hb.Scene.from_dict([("medium", {})])
    d = _dict(collapse)
    d["medium"]["density"] = object()
    with pytest.raises(TypeError, match=r"^medium\.density:"):
        hb.Scene.from_dict(d)
    d = _dict(collapse)
    d["medium"][3] = 1.0
    with pytest.raises(TypeError, match="^medium: table keys must be strings"):
        hb.Scene.from_dict(d)
    with pytest.raises(TypeError):
        hb.Scene()
    s = hb.Scene.load(collapse)
    with pytest.raises(TypeError, match="^key:"):
        s.set(3, 1.0)
    with pytest.raises(ValueError, match="^key:"):
        s.set("forcing.amplitude=3", 1.0)
    with pytest.raises(TypeError, match=r"^forcing\.amplitude:"):
        s.set("forcing.amplitude", {1, 2})
    with pytest.raises(TypeError, match="^scene:"):
        hb.run(collapse)
    with pytest.raises(TypeError, match="^scene:"):
        hb.analyze(None)


@pytest.mark.parametrize("times,exc,msg", [
    (1e-7, ValueError, r"^times: expected a 1-d array, got shape \(\)"),
    (np.zeros((2, 3)), ValueError, r"^times: expected a 1-d array, got shape \(2, 3\)"),
    ([], ValueError, "^times: must not be empty"),
    ([0.0, float("nan")], ValueError, r"^times: element 1 = nan is outside \[0, t_end"),
    ([0.0, 1.0], ValueError, r"^times: element 1 = 1 is outside \[0, t_end = 3e-07\]"),
    ([-1e-9], ValueError, r"^times: element 0 = -1e-09 is outside"),
    ([2e-7, 1e-7], ValueError, r"^times: must be in increasing order \(element 1\)"),
    (["a", "b"], TypeError, "^times: expected a 1-d array of numbers"),
    ([[0.0], [1e-7, 2e-7]], TypeError, "^times: expected a 1-d array of numbers"),
])
def test_bad_times(collapse, times, exc, msg):
    with pytest.raises(exc, match=msg):
        hb.run(hb.Scene.load(collapse), times=times)


# ------------------------------------------------------------------ threads


def test_threads_same_scene_equal_serial(cheap):
    scene = hb.Scene.load(cheap)
    times = np.linspace(0.0, 1e-5, 200)
    ref = hb.run(scene, times=times)
    ref_summary, ref_R = ref.summary, ref.R.copy()

    def work(_):
        out = []
        for _ in range(100):
            r = hb.run(scene, times=times)
            out.append((r.summary == ref_summary, np.array_equal(r.R, ref_R)))
        return out

    with ThreadPoolExecutor(4) as ex:
        results = [x for chunk in ex.map(work, range(4)) for x in chunk]
    assert len(results) == 400 and all(a and b for a, b in results)


def test_set_while_other_threads_run(cheap):
    scene = hb.Scene.load(cheap)
    a = hb.run(scene).summary
    b = hb.run(hb.Scene.load(cheap).set("medium.viscosity", 0.01)).summary
    seen, stop = [], threading.Event()

    def runner():
        while not stop.is_set():
            seen.append(hb.run(scene, series=False).summary["R_final"])

    ts = [threading.Thread(target=runner) for _ in range(2)]
    for t in ts:
        t.start()
    mu = _dict(cheap)["medium"]["viscosity"]
    for i in range(20):
        scene.set("medium.viscosity", 0.01 if i % 2 == 0 else mu)
    stop.set()
    for t in ts:
        t.join()
    assert seen and set(seen) <= {a["R_final"], b["R_final"]}


# ------------------------------------------------------------------ analyze, models, elastic


@pytest.mark.parametrize("name", ["rayleigh_collapse_neo_hookean", "fig5_yang_church",
                                  "harmonic_282kHz_linear_elastic"])
def test_analyze_equals_cli(name):
    path = str(EXAMPLES / f"{name}.toml")
    assert hb.analyze(hb.Scene.load(path)) == cli_json("analyze", path)


def test_models_equal_cli():
    want = cli_json("models", "--json")
    got = hb.models()
    assert [m["name"] for m in got] == [m["name"] for m in want]
    for g, w in zip(got, want):
        assert g["method"] == w["method"] and g["description"] == w["description"]
        assert g["verified_rel_error"] == w["verified_rel_error"]
        lo, hi = w["domain"]
        assert g["domain"] == (lo, math.inf if hi is None else hi)
        assert [(p["name"], p["unit"], p["default"], list(p["range"])) for p in g["parameters"]] \
            == [(p["name"], p["unit"], p["default"], p["range"]) for p in w["parameters"]]
        assert g["law"] and g["reference"] is not None and g["shear_modulus"] >= 0


def test_elastic_neo_hookean_closed_form_and_cli():
    L = np.geomspace(0.05, 20.0, 1001)
    E, dE = hb.elastic("neo_hookean", L, shear_modulus=2e5)
    eta = 2e5
    # Gaudron et al. (2015) eq. (2.18): E = eta/2 (5 - 4/L - 1/L^4) = eta (L-1)(5L^3+L^2+L+1)/(2L^4)
    np.testing.assert_allclose(E, eta / 2 * (5 - 4 / L - 1 / L**4), rtol=1e-13, atol=1e-9)
    np.testing.assert_allclose(dE, eta / 2 * (4 / L**2 + 4 / L**5), rtol=1e-13)
    for x in (0.5, 1.0, 3.0):
        w = cli_json("elastic", "neo_hookean", "--set", "shear_modulus=2e5", "--stretch", x)
        e, d = hb.elastic("neo_hookean", x, shear_modulus=2e5)
        assert e.shape == () and math.isclose(float(e), w["E"], rel_tol=1e-15, abs_tol=1e-20)
        assert math.isclose(float(d), w["dE_dL"], rel_tol=1e-15)


def test_elastic_shapes_domain_and_bad_arguments():
    L = np.linspace(0.6, 2.4, 12).reshape(3, 4)[:, ::2]  # non-contiguous: copied, same values
    E, dE = hb.elastic("gent", L, locking_invariant=10)
    assert E.shape == dE.shape == (3, 2)
    E2, _ = hb.elastic("gent", L.copy(), locking_invariant=10)
    np.testing.assert_array_equal(E, E2)
    lo, hi = next(m for m in hb.models() if m["name"] == "gent")["domain"]
    e, d = hb.elastic("gent", [lo / 2, 1.0, hi * 2])
    assert math.isnan(e[0]) and e[1] == 0.0 and math.isnan(e[2]) and d[1] == pytest.approx(4e5)
    assert hb.elastic("newtonian", [0.5, 2.0])[0].tolist() == [0.0, 0.0]
    with pytest.raises(ValueError, match="^model: unknown model 'nope'; expected one of"):
        hb.elastic("nope", 1.0)
    with pytest.raises(TypeError, match="^model:"):
        hb.elastic(None, 1.0)
    with pytest.raises(ValueError, match="^alpha: model 'neo_hookean' has no parameter 'alpha'"):
        hb.elastic("neo_hookean", 1.0, alpha=1)
    with pytest.raises(ValueError, match=r"^parameter 'shear_modulus' = -1: expected a finite"):
        hb.elastic("neo_hookean", 1.0, shear_modulus=-1)
    with pytest.raises(ValueError, match="^parameter 'shear_modulus' = nan"):
        hb.elastic("neo_hookean", 1.0, shear_modulus=float("nan"))
    with pytest.raises(TypeError, match="^shear_modulus: expected a number"):
        hb.elastic("neo_hookean", 1.0, shear_modulus="1e5")
    with pytest.raises(TypeError, match="^L:"):
        hb.elastic("neo_hookean", ["a"])
    assert hb.elastic("neo_hookean", np.empty((0, 3)))[0].shape == (0, 3)


# ------------------------------------------------------------------ sweep, verify, fit


def test_sweep_grid_equals_runs(collapse):
    s = hb.Scene.load(str(EXAMPLES / "sweep_resonance_linear.toml"))
    f = np.geomspace(1e5, 1e6, 3)
    a = [1e3, 2e3]
    sw = hb.sweep(s, vary={"forcing.frequency": f, "forcing.amplitude": a},
                  measure=["R_max", "steps"], jobs=2, kernel="generic")
    assert sw.shape == (3, 2) and np.asarray(sw).shape == (3, 2)
    assert list(sw.measures) == ["R_max_over_R0", "steps"]
    assert (sw.status == "ok").all()
    for i, fi in enumerate(f):
        for j, aj in enumerate(a):
            p = hb.Scene.load(str(EXAMPLES / "sweep_resonance_linear.toml"))
            r = hb.run(p.set("forcing.frequency", fi).set("forcing.amplitude", aj),
                       series=False).summary
            assert sw.values[i, j] == r["R_max"] / p_R0(p)
            assert sw.measures["steps"][i, j] == r["steps"]
    if sw.frame is not None:
        assert list(sw.frame.columns[:3]) == ["index", "forcing.frequency", "forcing.amplitude"]
        assert len(sw.frame) == 6
    # a scene made from a dict, with an override, sweeps the same
    d = hb.Scene.from_dict(_dict(EXAMPLES / "sweep_resonance_linear.toml"))
    d.set("forcing.amplitude", 1e3)
    sw2 = hb.sweep(d, vary={"forcing.frequency": f}, measure="R_max", kernel="generic")
    np.testing.assert_array_equal(sw2.values, sw.values[:, 0])


def p_R0(scene):
    return tomllib.loads(scene.to_toml())["bubble"]["radius"]


def test_sweep_bad_arguments(collapse):
    s = hb.Scene.load(collapse)
    with pytest.raises(TypeError, match="^scene:"):
        hb.sweep(collapse, vary={"forcing.amplitude": [1e6]})
    with pytest.raises(TypeError, match="^vary:"):
        hb.sweep(s, vary=[1, 2])
    with pytest.raises(ValueError, match=r"^vary\['forcing.amplitude'\]: must not be empty"):
        hb.sweep(s, vary={"forcing.amplitude": []})
    with pytest.raises(ValueError, match=r"^vary\['forcing.amplitude'\]\[1\]: expected a finite"):
        hb.sweep(s, vary={"forcing.amplitude": [1e6, float("nan")]})
    with pytest.raises(ValueError, match=r"^vary\['forcing.amplitude'\]: expected a 1-d"):
        hb.sweep(s, vary={"forcing.amplitude": np.ones((2, 2))})
    with pytest.raises(ValueError, match="^jobs:"):
        hb.sweep(s, vary={"forcing.amplitude": [1e6]}, jobs=0)
    with pytest.raises(ValueError, match="^kernel:"):
        hb.sweep(s, vary={"forcing.amplitude": [1e6]}, kernel="fast")
    with pytest.raises(ValueError, match="measure"):
        hb.sweep(s, vary={"forcing.amplitude": [1e6]}, measure="nope", kernel="generic")
    with pytest.raises(hb.SceneError, match="forcing.amplitud"):
        hb.sweep(s, vary={"forcing.amplitud": [1e6]}, kernel="generic")


def test_verify_spec():
    rep = hb.verify_spec(ROOT / "derive" / "models" / "neo_hookean.toml")
    assert rep["model"] == "neo_hookean" and rep["passed"] is True
    assert rep["method"] == "closed_form" and len(rep["checks"]) >= 10
    assert all(c["passed"] for c in rep["checks"])
    assert rep["E"] == "eta*(L - 1)*(5*L**3 + L**2 + L + 1)/(2*L**4)"


def test_verify_spec_errors(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[medium]\nmodel = "neo_hookean"\n')
    with pytest.raises(hb.SpecError, match=r"bad\.toml: key 'medium': unknown key"):
        hb.verify_spec(bad)
    with pytest.raises(TypeError, match="^path:"):
        hb.verify_spec(1)
    with pytest.raises(TypeError, match="^shear_modulus:"):
        hb.verify_spec(bad, shear_modulus="x")


LASER = EXAMPLES / "laser_cavitation_gel.toml"
FRAMES = EXAMPLES / "laser_cavitation_gel_frames.csv"
FREE = ["medium.parameters.shear_modulus=1000.0", "medium.viscosity=0.05"]


def _numbers(report):
    """The report without what differs between two runs of the same fit (time)."""
    return {k: v for k, v in report.items() if k not in ("wall_s",)}


def test_fit_equals_cli_fit(tmp_path):
    out = tmp_path / "cli.json"
    run_cli("fit", LASER, "--data", FRAMES, "--free", FREE[0], "--free", FREE[1], "-o", out)
    want = json.loads(out.read_text())
    got = hb.fit(hb.Scene.load(str(LASER)), str(FRAMES),
                 [("medium.parameters.shear_modulus", 1000.0), ("medium.viscosity", 0.05)])
    assert got["status"] == "ok"
    assert _numbers(got) == _numbers(want)
    g = got["parameters"]["medium.parameters.shear_modulus"]
    lo, hi = g["ci95"]
    assert lo < 2500.0 < hi  # the frames were made with G = 2.5 kPa (tools/fit_synthetic_frames.py)


def test_fit_from_arrays_equals_fit_from_file():
    rows = [ln.split(",") for ln in FRAMES.read_text().splitlines()
            if ln and not ln.startswith("#")]
    head, body = rows[0], np.array(rows[1:], dtype=float)
    t, R = body[:, head.index("t_s")], body[:, head.index("R_m")]
    scene = hb.Scene.load(str(LASER))
    a = hb.fit(scene, (t, R), ["medium.parameters.shear_modulus", "medium.viscosity"])
    b = hb.fit(scene, str(FRAMES), ["medium.parameters.shear_modulus", "medium.viscosity"])
    assert a["parameters"] == b["parameters"]


def test_fit_several_experiments(tmp_path):
    # the bundled frames twice (a copy, with the scene given as the experiment's own): one
    # optimum, chi2 doubled; sigma estimated in common, so each stderr is the single fit's times
    # sqrt((n - k)/(2n - k)) = sqrt(98/198) exactly (J^T J doubles, s^2 = 2 RSS/(2n - k))
    copy = tmp_path / "frames_copy.csv"
    copy.write_text(FRAMES.read_text())
    scene = hb.Scene.load(str(LASER))
    free = [("medium.parameters.shear_modulus", 1000.0), ("medium.viscosity", 0.05)]
    one = hb.fit(scene, str(FRAMES), free)
    both = hb.fit(scene, [str(FRAMES), (str(copy), hb.Scene.load(str(LASER)))], free)
    assert both["status"] == "ok" and both["n_points"] == 200
    assert [e["n_points"] for e in both["experiments"]] == [100, 100]
    for key in ("medium.parameters.shear_modulus", "medium.viscosity"):
        a, b = one["parameters"][key], both["parameters"][key]
        assert abs(b["value"] / a["value"] - 1) < 1e-6
        assert abs(b["stderr"] / a["stderr"] / (98 / 198) ** 0.5 - 1) < 1e-5


def test_fit_models_equals_cli_fit_models(tmp_path):
    # models= is `--models` (docs/fitting.md, "Model selection"): the same ranking and report
    out = tmp_path / "cli.json"
    run_cli("fit", LASER, "--data", FRAMES, "--models", "neo_hookean,linear_elastic",
            "--free", "medium.viscosity", "-o", out)
    want = json.loads(out.read_text())
    got = hb.fit(hb.Scene.load(str(LASER)), str(FRAMES), ["medium.viscosity"],
                 models=["neo_hookean", "linear_elastic"])
    assert [m["model"] for m in got["models"]] == [m["model"] for m in want["models"]]
    assert got["best_bic"] == want["best_bic"] and got["model"] == got["best_bic"]
    assert _numbers(got)["parameters"] == _numbers(want)["parameters"]
    with pytest.raises(TypeError, match="models"):
        hb.fit(hb.Scene.load(str(LASER)), str(FRAMES), models=["neo_hookean,fung"])


def test_fit_bad_arguments():
    scene = hb.Scene.load(str(LASER))
    with pytest.raises(TypeError, match="scene"):
        hb.fit("x.toml", str(FRAMES), ["medium.viscosity"])
    with pytest.raises(TypeError, match="free"):
        hb.fit(scene, str(FRAMES), [3.0])
    with pytest.raises(ValueError, match="free"):
        hb.fit(scene, str(FRAMES), [("medium.viscosity", float("nan"))])
    with pytest.raises(ValueError, match="data"):
        hb.fit(scene, (np.zeros((2, 2)), np.zeros(2)), ["medium.viscosity"])
    with pytest.raises(TypeError, match="data"):
        hb.fit(scene, 42, ["medium.viscosity"])
    with pytest.raises(ValueError, match="nosuch"):
        hb.fit(scene, str(FRAMES), ["medium.nosuch"])


def test_sweep_compiled_kernel_matches_runtime():
    # the CLI's compiled kernel (cached like the CLI's): the same solution as the runtime to the
    # solver's tolerance (rtol 1e-10 per step; the amplitude averages maxima: 1e-7 is generous)
    s = hb.Scene.load(str(EXAMPLES / "fig4_neo_hookean.toml"))
    s.set("solve.rtol", 1e-10)  # the scene's own 5e-8 is chosen for the map's cost
    s.set("solve.atol", 1e-12)
    f = np.geomspace(1e5, 3e6, 4)
    k = hb.sweep(s, vary={"forcing.frequency": f}, measure="amplitude", kernel="compiled")
    g = hb.sweep(s, vary={"forcing.frequency": f}, measure="amplitude", kernel="generic")
    assert k.returncode == 0 and (k.status == "ok").all()
    np.testing.assert_allclose(k.values, g.values, rtol=1e-7)
    assert k.values[1] > 10 * k.values[3]  # near resonance (283 kHz) vs far above it
