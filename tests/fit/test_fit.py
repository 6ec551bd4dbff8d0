"""`hyperbubble fit` (docs/fitting.md): recovery, covariance, bounds, refusals.

Run by CTest (tests/c/fit.cmake) with HB_CLI = the hyperbubble executable and HB_SOURCE_DIR =
the source tree.  python3 -m unittest tests/fit/test_fit.py -v also works with both set.
"""
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import unittest

CLI = os.environ.get("HB_CLI", "hyperbubble")
SRC = os.environ.get("HB_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SCENE = os.path.join(SRC, "examples", "laser_cavitation_gel.toml")
FRAMES = os.path.join(SRC, "examples", "laser_cavitation_gel_frames.csv")
GEN = os.path.join(SRC, "tools", "fit_synthetic_frames.py")
G = "medium.parameters.shear_modulus"
MU = "medium.viscosity"
TRUTH = {G: 2500.0, MU: 0.1}
# the box of the multi-start: a decade around the gel's values
BOX = ["--free", G + "=1e3:100:3e4", "--free", MU + "=0.05:0.01:1"]


def fit(*args):
    r = subprocess.run([CLI, "fit", SCENE] + list(args), capture_output=True, text=True)
    return r


def slurp(path):
    with open(path) as f:
        return f.read()


def no_matplotlib(stderr):
    """The plot could not be drawn for want of matplotlib (not: the script failed)."""
    return ("hb_fit_plot.py: matplotlib is missing" in stderr or
            "--plot needs Python 3 with matplotlib" in stderr)


def frames(path, *args):
    r = subprocess.run([sys.executable, GEN, CLI, SCENE, path] + list(args),
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError("generator failed: " + r.stderr)


class Recovery(unittest.TestCase):
    def test_bundled_frames_truth_inside_ci(self):
        # 100 frames, 1% of R_max noise, sigma estimated: G and mu inside the reported 95% CI,
        # from a start a factor 2.5 and 2 below the truth
        r = fit("--data", FRAMES, "--free", G + "=1e3", "--free", MU + "=0.05")
        self.assertEqual(r.returncode, 0, r.stderr)
        d = json.loads(r.stdout)
        for key in ("status", "iterations", "rhs_evals", "wall_s", "parameters", "correlation",
                    "chi2", "dof", "reduced_chi2", "aic", "aicc", "bic", "n_points"):
            self.assertIn(key, d)
        self.assertEqual(d["status"], "ok")
        self.assertEqual(d["n_points"], 100)
        self.assertEqual(d["dof"], 98)
        self.assertIsNone(d["reduced_chi2"])  # sigma estimated: 1 by construction
        for key, true in TRUTH.items():
            p = d["parameters"][key]
            lo, hi = p["ci95"]
            self.assertTrue(lo < true < hi, (key, p))
            # log-space interval: symmetric in ln
            self.assertAlmostEqual(math.log(hi / p["value"]), math.log(p["value"] / lo), 12)
        # the estimated sigma is the generator's 2.25 um within its sampling error (~7% at n=98)
        self.assertLess(abs(d["sigma_estimated_m"] / 2.25e-6 - 1.0), 0.25)
        self.assertIn("medium.viscosity", r.stderr)  # the table

    def test_noise_free_exact_from_factor_3(self):
        with tempfile.TemporaryDirectory() as t:
            csv = os.path.join(t, "clean.csv")
            frames(csv, "--noise", "0")
            # within a factor 3 of the truth (above it): converges without --starts
            r = fit("--data", csv, "--free", G + "=7000", "--free", MU + "=0.3")
            self.assertEqual(r.returncode, 0, r.stderr)
            d = json.loads(r.stdout)
            for key, true in TRUTH.items():
                # the solves run at rtol 1e-12: 1e-6 leaves a wide margin
                self.assertLess(abs(d["parameters"][key]["value"] / true - 1.0), 1e-6, d)
            # and from below (a factor 3 in both): the plain LM alone falls into the local
            # minimum G = 2943 Pa, mu = 0.0971 Pa s (docs/fitting.md); the continuation does not
            r = fit("--data", csv, "--free", G + "=833.3", "--free", MU + "=0.0333")
            self.assertEqual(r.returncode, 0, r.stderr)
            d = json.loads(r.stdout)
            for key, true in TRUTH.items():
                self.assertLess(abs(d["parameters"][key]["value"] / true - 1.0), 1e-6, d)
            # the multi-start in a decade box finds it too
            r = fit("--data", csv, "--starts", "4", *BOX)
            self.assertEqual(r.returncode, 0, r.stderr)
            d = json.loads(r.stdout)
            for key, true in TRUTH.items():
                self.assertLess(abs(d["parameters"][key]["value"] / true - 1.0), 1e-6, d)


    def test_noise_free_four_keys_time_shift_and_r_eq(self):
        # G, mu, R_eq = bubble.radius and the camera's time shift, all free
        with tempfile.TemporaryDirectory() as t:
            csv = os.path.join(t, "shifted.csv")
            frames(csv, "--noise", "0", "--t0", "5e-7", "--shift", "3e-7")
            r = fit("--data", csv, "--free", G + "=1e3", "--free", MU + "=0.05",
                    "--free", "bubble.radius=40e-6", "--free", "data.time_shift=0:-2e-6:2e-6")
            self.assertEqual(r.returncode, 0, r.stderr)
            d = json.loads(r.stdout)
            truth = dict(TRUTH)
            truth["bubble.radius"] = 37.5e-6
            for key, true in truth.items():
                self.assertLess(abs(d["parameters"][key]["value"] / true - 1.0), 1e-6, d)
            # the shift is linear: 1e-6 of the 0.5 us frame interval
            self.assertLess(abs(d["parameters"]["data.time_shift"]["value"] - 3e-7), 5e-13)
            self.assertEqual(d["parameters"]["data.time_shift"]["scale"], "linear")

    def test_window_keeps_its_frames(self):
        # frames every 0.5 us from 0: t <= 33 us keeps 67 of them (through the second collapse)
        r = fit("--data", FRAMES, "--window", "0:3.3e-5", "--free", G + "=1e3",
                "--free", MU + "=0.05")
        self.assertEqual(r.returncode, 0, r.stderr)
        d = json.loads(r.stdout)
        self.assertEqual(d["n_points"], 67)
        self.assertEqual(d["dof"], 65)
        self.assertEqual(d["provenance"]["window"], "0:3.3e-5")
        for key, true in TRUTH.items():
            lo, hi = d["parameters"][key]["ci95"]
            self.assertTrue(lo < true < hi, (key, d["parameters"][key]))

    def test_failed_trial_points_do_not_end_the_fit(self):
        # the truth (shift 0) is on the edge of what can be solved: a shift > 0 puts the first
        # frame (t_s = 0) before the model's t = 0, so trial points and difference steps
        # beyond it fail; the trust region shrinks, the Jacobian goes one-sided
        with tempfile.TemporaryDirectory() as t:
            csv = os.path.join(t, "clean.csv")
            frames(csv, "--noise", "0")
            # the one-sided difference columns are what this exercises: --jacobian fd
            free = ["--free", G + "=2000", "--free", MU + "=0.12",
                    "--free", "data.time_shift=-3e-7:-2e-6:2e-6"]
            r = fit("--data", csv, "--jacobian", "fd", *free)
            self.assertEqual(r.returncode, 0, r.stderr)
            d = json.loads(r.stdout)
            self.assertEqual(d["status"], "ok")
            self.assertGreater(d["failed_solves"], 0)
            # stalled at the edge: 1e-4, not the 1e-6 of an interior optimum
            for key, true in TRUTH.items():
                self.assertLess(abs(d["parameters"][key]["value"] / true - 1.0), 1e-4, d)
            self.assertLess(abs(d["parameters"]["data.time_shift"]["value"]), 1e-10)
            # the sensitivities need no step across the edge: the same optimum
            r = fit("--data", csv, "--jacobian", "analytic", *free)
            self.assertEqual(r.returncode, 0, r.stderr)
            d = json.loads(r.stdout)
            self.assertEqual(d["status"], "ok")
            for key, true in TRUTH.items():
                self.assertLess(abs(d["parameters"][key]["value"] / true - 1.0), 1e-4, d)
            self.assertLess(abs(d["parameters"]["data.time_shift"]["value"]), 1e-10)

    def test_identifiability_names_the_combination(self):
        # with p_G0 given, only p0 - p_v enters the equation (p0 also sets the scales, which
        # change nothing physical): ln p_v and ln p0 move together along p_v/p0
        with tempfile.TemporaryDirectory() as t:
            csv = os.path.join(t, "clean.csv")
            frames(csv, "--noise", "0")
            r = fit("--data", csv, "--set", "bubble.gas_pressure=105058.33",
                    "--set", "bubble.vapour_pressure=2000",
                    "--free", "bubble.vapour_pressure=2000:100:2e4",
                    "--free", "forcing.ambient_pressure=1e5:5e4:2e5")
            self.assertEqual(r.returncode, 0, r.stderr)
            d = json.loads(r.stdout)
            ident = d["identifiability"]
            self.assertFalse(ident["identifiable"])
            self.assertGreater(ident["condition_number"], 1e5)
            self.assertIn("not identifiable", ident["message"])
            self.assertIn("ln(bubble.vapour_pressure)", ident["message"])
            self.assertIn("ln(forcing.ambient_pressure)", ident["message"])
            pv = d["parameters"]["bubble.vapour_pressure"]["value"]
            p0 = d["parameters"]["forcing.ambient_pressure"]["value"]
            self.assertAlmostEqual(p0 - pv, 101325.0, delta=1.0)
            w = ident["weakest_direction"]
            self.assertAlmostEqual(w["ln(forcing.ambient_pressure)"] /
                                   w["ln(bubble.vapour_pressure)"], pv / p0, delta=1e-3 * pv / p0)
            self.assertIn("warning: not identifiable", r.stderr)


class Analytic(unittest.TestCase):
    """--jacobian analytic (forward sensitivities, src/lib/hb_sens.c) against --jacobian fd: the
    same optimum (the residuals are the same solves; only the Jacobian differs, and LM stops
    where J^T r = 0 to the solves' resolution), at fewer RHS evaluations."""

    def both(self, *args):
        out = {}
        for jac in ("fd", "analytic"):
            r = fit(*args, "--jacobian", jac)
            self.assertEqual(r.returncode, 0, r.stderr)
            out[jac] = json.loads(r.stdout)
            self.assertEqual(out[jac]["status"], "ok")
            self.assertEqual(out[jac]["jacobian"], jac)
        return out["fd"], out["analytic"]

    def test_bundled_two_keys_same_estimates(self):
        fd, an = self.both("--data", FRAMES, "--free", G + "=1e3", "--free", MU + "=0.05")
        for key in (G, MU):
            a, b = fd["parameters"][key], an["parameters"][key]
            self.assertLess(abs(b["value"] / a["value"] - 1.0), 1e-6, (key, a, b))
            # the covariance is (J^T J)^-1 of the two Jacobians: equal to their difference
            self.assertLess(abs(b["stderr"] / a["stderr"] - 1.0), 1e-4, (key, a, b))
        self.assertGreater(an["sensitivity_rhs_evals"], 0)
        self.assertEqual(fd["sensitivity_rhs_evals"], 0)
        self.assertLess(an["rhs_evals"], fd["rhs_evals"])

    def test_four_keys_same_estimates(self):
        with tempfile.TemporaryDirectory() as t:
            csv = os.path.join(t, "shifted.csv")
            frames(csv, "--noise", "0", "--t0", "5e-7", "--shift", "3e-7")
            fd, an = self.both("--data", csv, "--free", G + "=1e3", "--free", MU + "=0.05",
                               "--free", "bubble.radius=40e-6",
                               "--free", "data.time_shift=0:-2e-6:2e-6")
        for key in (G, MU, "bubble.radius"):
            a, b = fd["parameters"][key]["value"], an["parameters"][key]["value"]
            self.assertLess(abs(b / a - 1.0), 1e-6, key)
        self.assertLess(abs(an["parameters"]["data.time_shift"]["value"] - 3e-7), 5e-13)
        # at four keys the Jacobian of fd costs 8 solves, the sensitivities one: >= 2x cheaper
        self.assertLess(2 * an["rhs_evals"], fd["rhs_evals"])

    def test_auto_is_analytic_where_it_can_be(self):
        r = fit("--data", FRAMES, "--free", G + "=1e3", "--free", MU + "=0.05")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(json.loads(r.stdout)["jacobian"], "analytic")
        # medium.density moves the velocity scale U: no sensitivity, so auto takes fd
        r = fit("--data", FRAMES, "--free", G + "=1e3", "--free", "medium.density=1064:900:1200")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(json.loads(r.stdout)["jacobian"], "fd")


class Determinism(unittest.TestCase):
    def test_multistart_is_reproducible(self):
        # the design is a Halton sequence with a fixed shift: the same report twice (wall_s aside)
        out = []
        for _ in range(2):
            r = fit("--data", FRAMES, "--starts", "3", *BOX)
            self.assertEqual(r.returncode, 0, r.stderr)
            d = json.loads(r.stdout)
            d.pop("wall_s")
            out.append(d)
        self.assertEqual(out[0], out[1])
        self.assertEqual(out[0]["starts"], 3)


class Plot(unittest.TestCase):
    def test_plot_png(self):
        with tempfile.TemporaryDirectory() as t:
            png = os.path.join(t, "fit.png")
            r = fit("--data", FRAMES, "--free", G, "--free", MU, "--plot", png,
                    "-o", os.path.join(t, "fit.json"))
            if r.returncode == 2 and no_matplotlib(r.stderr):
                self.skipTest("no matplotlib")
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(png, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            self.assertEqual(sorted(os.listdir(t)), ["fit.json", "fit.png"])

    def test_plot_bad_extension_refused_first(self):
        with tempfile.TemporaryDirectory() as t:
            r = fit("--data", FRAMES, "--free", MU, "--plot", os.path.join(t, "fit.txt"),
                    "-o", os.path.join(t, "fit.json"))
            self.assertEqual(r.returncode, 2)
            self.assertIn("--plot", r.stderr)
            self.assertEqual(os.listdir(t), [])


class Covariance(unittest.TestCase):
    def direct_jacobian(self, t, csv_rows, g, h=1e-4):
        """dR/dln G at the frames by central differences of `hyperbubble run` series."""
        out = []
        times = "output.times=[" + ",".join(repr(x[0]) for x in csv_rows) + "]"
        for sgn in (1, -1):
            path = os.path.join(t, "s%d.csv" % sgn)
            r = subprocess.run([CLI, "run", SCENE, "-o", path, "--summary", os.devnull,
                                "--set", "solve.method=dop853", "--set", "solve.rtol=1e-13",
                                "--set", "solve.atol=1e-15",
                                "--set", "solve.t_end=%r" % csv_rows[-1][0],
                                "--set", G + "=%r" % (g * math.exp(sgn * h)),
                                "--set", times], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(path) as f:
                rows = [l.split(",") for l in f if l[0].isdigit()]
            out.append([float(x[1]) for x in rows])
        return [(a - b) / (2 * h) for a, b in zip(*out)]

    def read(self, path):
        rows = []
        with open(path) as f:
            for l in f:
                if l[0].isdigit():
                    rows.append([float(x) for x in l.split(",")])
        return rows

    def test_stderr_matches_direct_one_parameter(self):
        # one key, fitted at the truth of noise-free frames: the covariance is (J^T J)^-1 with
        # the weighted J (sigma given) or s^2 (J^T J)^-1 (sigma estimated); compare with J from
        # independent `run` solves
        with tempfile.TemporaryDirectory() as t:
            given = os.path.join(t, "given.csv")
            frames(given, "--sigma-column", "--noise", "0.01", "--seed", "7")
            rows = self.read(given)
            sigma = rows[0][2]
            r = fit("--data", given, "--free", G + "=2400:500:12500")
            self.assertEqual(r.returncode, 0, r.stderr)
            d = json.loads(r.stdout)
            p = d["parameters"][G]
            # J at the estimate from independent `run` solves (step 1e-4 in ln G: its truncation
            # error is ~1e-8 relative, the solves' ~1e-9): the same (J^T J)^-1 to 1e-4
            J = self.direct_jacobian(t, rows, p["value"])
            se_direct = 1.0 / math.sqrt(sum((j / sigma) ** 2 for j in J))
            self.assertLess(abs(p["stderr"] / p["value"] / se_direct - 1.0), 1e-4, (p, se_direct))
            self.assertIsNotNone(d["reduced_chi2"])
            self.assertAlmostEqual(d["aic"], d["chi2"] + 2, 9)
            self.assertAlmostEqual(d["bic"], d["chi2"] + math.log(100), 9)
            # sigma estimated: the same frames without the sigma column
            est = os.path.join(t, "est.csv")
            with open(est, "w") as f:
                f.write("t_s,R_m\n")
                for row in rows:
                    f.write("%r,%r\n" % (row[0], row[1]))
            r = fit("--data", est, "--free", G + "=2400:500:12500")
            self.assertEqual(r.returncode, 0, r.stderr)
            e = json.loads(r.stdout)
            s = e["sigma_estimated_m"]
            se_est = s / math.sqrt(sum(j * j for j in J))
            pe = e["parameters"][G]
            self.assertLess(abs(pe["stderr"] / pe["value"] / se_est - 1.0), 1e-4)
            self.assertAlmostEqual(pe["value"], p["value"], delta=1e-6 * p["value"])
            rss = e["rss_m2"]
            self.assertAlmostEqual(s * s, rss / 99, delta=1e-9 * s * s)
            self.assertAlmostEqual(e["aic"], 100 * math.log(rss / 100) + 4, 6)

    def test_at_bound_reported_without_error_bar(self):
        r = fit("--data", FRAMES, "--free", G + "=2000:1000:2100", "--free", MU)
        self.assertEqual(r.returncode, 0, r.stderr)
        d = json.loads(r.stdout)
        p = d["parameters"][G]
        self.assertEqual(p["at_bound"], "upper")
        self.assertIsNone(p["stderr"])
        self.assertIsNone(p["ci95"])
        self.assertIsNotNone(d["parameters"][MU]["stderr"])
        self.assertIn("upper bound", r.stderr)


class BadInput(unittest.TestCase):
    """Each refusal: exit 2, a message naming what is wrong, no output file."""

    def check(self, args, needle, csv_text=None):
        with tempfile.TemporaryDirectory() as t:
            out = os.path.join(t, "fit.json")
            data = FRAMES
            if csv_text is not None:
                data = os.path.join(t, "frames.csv")
                with open(data, "w") as f:
                    f.write(csv_text)
            r = fit("--data", data, "-o", out, *args)
            self.assertEqual(r.returncode, 2, (args, r.stderr))
            self.assertIn(needle, r.stderr, args)
            self.assertNotIn("Traceback", r.stderr)
            self.assertFalse(os.path.exists(out), args)
            self.assertEqual(os.listdir(t), [] if csv_text is None else ["frames.csv"])

    FREE = ["--free", MU]
    OK = "t_s,R_m\n0,2.25e-4\n1e-6,2.2e-4\n2e-6,2.1e-4\n"

    def test_csv(self):
        c = self.check
        c(self.FREE, "frames.csv:3:6: column 'R_m': expected a positive finite radius in m, got 'nan'",
          "t_s,R_m\n0,2.25e-4\n1e-6,nan\n")
        c(self.FREE, "frames.csv:3:6: column 'R_m'", "t_s,R_m\n0,2.25e-4\n1e-6,-2e-4\n")
        c(self.FREE, "column 'sigma_m': expected a positive finite standard deviation",
          "t_s,R_m,sigma_m\n0,2.25e-4,1e-6\n1e-6,2.2e-4,0\n")
        c(self.FREE, "column 'sigma_m'", "t_s,R_m,sigma_m\n0,2.25e-4,NaN\n")
        c(self.FREE, "frames.csv:4:1: column 't_s': times must increase strictly",
          "t_s,R_m\n0,2.25e-4\n2e-6,2.2e-4\n1e-6,2.1e-4\n")
        c(self.FREE, "a duplicate frame", "t_s,R_m\n0,2.25e-4\n1e-6,2.2e-4\n1e-6,2.1e-4\n")
        c(self.FREE, "header: unknown column 'radius'", "t_s,radius\n0,1e-4\n")
        c(self.FREE, "column 'R_m' is missing", "t_s\n0\n")
        c(self.FREE, "column 't_s': expected a finite time", "# c\nt_s,R_m\nabc,1e-4\n")
        c(self.FREE, "expected 2 comma-separated fields", "t_s,R_m\n0,1e-4,3\n")
        c(self.FREE, "no frames after the header", "# only\nt_s,R_m\n")
        c(["--free", MU, "--free", G, "--free", "bubble.radius"], "3 frames (in the window) for 3 "
          "free keys", self.OK)
        c(self.FREE, "after the scene's solve.t_end", "t_s,R_m\n0,2.25e-4\n1e-6,2e-4\n1,1e-4\n")
        c(["--free", MU + "=0.1:0.01:1", "--free", "data.time_shift=1.5e-6:-1e-5:1e-5"],
          "before t = 0", self.OK)

    def test_window(self):
        self.check(self.FREE + ["--window", "3e-5:1e-5"], "--window 3e-5:1e-5: expected t0:t1 "
                   "with t0 < t1")
        self.check(self.FREE + ["--window", "1e-3:2e-3"], "no frame lies inside the window")
        self.check(self.FREE + ["--window", "abc"], "--window abc: expected t0:t1")

    def test_free_keys(self):
        c = self.check
        c(["--free", "medium.parameters.nope"], "--free medium.parameters.nope: unknown key: model "
          "'neo_hookean' has the parameters: shear_modulus")
        c(["--free", "medium.foo"], "--free medium.foo: unknown key")
        c(["--free", "medium.model"], "--free medium.model: not a numeric key")
        c(["--free", "solve.rtol"], "--free solve.rtol: a numerical setting")
        c(["--free", MU, "--free", MU], "--free medium.viscosity: the key is given twice")
        c(["--free", MU + "=5:0.01:1"], "INIT = 5 must lie strictly inside LO:HI")
        c(["--free", MU + "=0.1:1:0.01"], "expected LO < HI")
        c(["--free", MU + "=0.1:0:1"], "fitted in log space, so LO must be > 0")
        c(["--free", MU + "=abc"], "expected KEY=INIT or KEY=INIT:LO:HI")
        c(["--free", "bubble.initial_velocity=0"], "is not bounded: give --free "
          "bubble.initial_velocity=INIT:LO:HI")
        c([], "nothing to fit")

    def test_output_is_an_input(self):
        with tempfile.TemporaryDirectory() as t:
            data = os.path.join(t, "frames.csv")
            with open(FRAMES) as f, open(data, "w") as g:
                g.write(f.read())
            before = slurp(data)
            r = subprocess.run([CLI, "fit", SCENE, "--data", data, "-o", data] + self.FREE,
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("is the same file as --data", r.stderr)
            self.assertEqual(slurp(data), before)
        self.check(self.FREE + ["--data", FRAMES], "the same frames file as --data")

    def test_not_built(self):
        self.check(self.FREE + ["--free", "medium.density", "--jacobian", "analytic"],
                   "--jacobian analytic: key 'medium.density': no forward sensitivity")
        self.check(self.FREE + ["--jacobian", "exact"], "--jacobian exact: expected fd, analytic or auto")
        self.check(self.FREE + ["--starts", "0"], "--starts 0: expected an integer")

    def test_models(self):
        c = self.check
        c(["--models", "neo_hookean,nosuch"], "--models: unknown model 'nosuch' (registered: ")
        r = fit("--data", FRAMES, "--models", "nosuch")
        self.assertIn("mooney_rivlin", r.stderr)  # the known models are listed
        c(["--models", "neo_hookean,fung,neo_hookean"], "model 'neo_hookean' is given twice")
        c(["--models", "neo_hookean,,fung"], "an entry is empty")
        c(["--models", "neo_hookean", "--models", "fung"], "--models given twice")
        # newtonian has no parameter: with no other --free key there is nothing to fit
        c(["--models", "neo_hookean,newtonian"], "model 'newtonian' has no parameter and no "
          "--free key applies to it: nothing to fit")
        # a parameter that no candidate has (one that only some have applies to those)
        c(["--models", "neo_hookean,fung", "--free", "medium.parameters.shear_modulus_2"],
          "--free medium.parameters.shear_modulus_2: no candidate model has the parameter "
          "'shear_modulus_2'")
        # 3 frames: mooney_rivlin has 2 parameters + the viscosity
        c(["--models", "neo_hookean,mooney_rivlin", "--free", MU],
          "--models mooney_rivlin: 3 frames (in the window) for its 3 free keys", self.OK)
        c(["--models", "neo_hookean", "--free", MU + "=2:0.01:1"], "must lie strictly inside")
        # one experiment only: a second --data (a copy of the frames) or a per-experiment scene
        with tempfile.TemporaryDirectory() as t:
            copy = os.path.join(t, "copy.csv")
            with open(FRAMES) as f, open(copy, "w") as g:
                g.write(f.read())
            c(["--data", copy, "--models", "neo_hookean,fung"],
              "--models with several --data experiments is not supported yet")
        r = subprocess.run([CLI, "fit", SCENE, "--data", FRAMES + ":" + SCENE, "--models",
                            "neo_hookean"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("--models with a per-experiment scene (--data FILE:SCENE) is not supported",
                      r.stderr)


class ModelSelection(unittest.TestCase):
    """--models (docs/fitting.md, "Model selection"); the 4 x 10 seed study is
    bench/fit_models.py."""

    def run_models(self, csv, models, *extra):
        with tempfile.TemporaryDirectory() as t:
            out = os.path.join(t, "fit.json")
            r = fit("--data", csv, "--models", models, "--free", MU, "-o", out, *extra)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("ranked by BIC", r.stderr)
            with open(out) as f:
                return json.load(f)

    def check_ranking(self, d):
        ok = [m for m in d["models"] if m["status"] == "ok"]
        bics = [m["bic"] for m in ok]
        self.assertEqual(bics, sorted(bics))  # ranked by BIC
        self.assertEqual(d["best_bic"], ok[0]["model"])
        self.assertEqual(d["model"], d["best_bic"])
        self.assertEqual(d["best_aic"], min(ok, key=lambda m: m["aic"])["model"])
        # Akaike weights w_i = exp(-D_i/2) / sum_j exp(-D_j/2), D = AIC - min AIC
        amin = min(m["aic"] for m in ok)
        z = sum(math.exp(-(m["aic"] - amin) / 2) for m in ok)
        for m in ok:
            self.assertAlmostEqual(m["akaike_weight"], math.exp(-(m["aic"] - amin) / 2) / z, 12)
            self.assertAlmostEqual(m["delta_aic"], m["aic"] - amin, 9)
        self.assertAlmostEqual(sum(m["akaike_weight"] for m in ok), 1.0, 12)
        # the top-level report is the best model's single fit
        best = ok[0]
        self.assertEqual(d["bic"], best["bic"])
        self.assertEqual(sorted(d["parameters"]), sorted(best["parameters"]))

    def test_noise_free_neo_hookean_is_nested(self):
        # noise-free NH frames: NH wins by BIC; in each nested candidate the extra parameter goes
        # to its neo-Hookean point 0 (reached through the linear box [0, HI]) and the modulus is
        # NH's G, to the fit's accuracy (solves at rtol 1e-12: 1e-5 is generous)
        with tempfile.TemporaryDirectory() as t:
            csv = os.path.join(t, "clean.csv")
            frames(csv, "--noise", "0")
            d = self.run_models(csv, "mooney_rivlin,neo_hookean,quadratic_kv")
        self.check_ranking(d)
        self.assertEqual(d["best_bic"], "neo_hookean")
        m = {x["model"]: x for x in d["models"]}
        self.assertEqual([x["status"] for x in d["models"]], ["ok"] * 3)
        for name, mod, extra in (("mooney_rivlin", "shear_modulus_1", "shear_modulus_2"),
                                 ("quadratic_kv", "shear_modulus", "alpha")):
            p = m[name]["parameters"]
            e = p["medium.parameters." + extra]
            self.assertEqual(e["scale"], "linear", name)
            self.assertEqual(e["bounds"][0], 0.0, name)
            self.assertEqual(e["at_bound"], "lower", name)
            g = p["medium.parameters." + mod]["value"]
            self.assertLess(abs(g / 2500.0 - 1), 1e-5, name)
            self.assertEqual(m[name]["k"], 3)
            # BIC adds ln(n) per key: the extra key costs ln 100 and buys nothing
            self.assertGreater(m[name]["bic"] - m["neo_hookean"]["bic"], 0.0)

    def test_noisy_generator_has_lowest_bic(self):
        # the quick version of bench/fit_models.py (the gel set-up, 1 % noise, sigma
        # estimated): NH frames (seed 1) and quadratic_kv frames (alpha = 0.5, seed 2); each
        # candidate's fit does not depend on the others, so a subset ranks as the full study
        with tempfile.TemporaryDirectory() as t:
            nh = os.path.join(t, "nh.csv")
            frames(nh, "--seed", "1")
            d = self.run_models(nh, "neo_hookean,mooney_rivlin,quadratic_kv")
            self.check_ranking(d)
            self.assertEqual(d["best_bic"], "neo_hookean")
            qscene = os.path.join(t, "qkv.toml")
            with open(SCENE) as f, open(qscene, "w") as g:
                g.write(f.read().replace('model = "neo_hookean"', 'model = "quadratic_kv"')
                        .replace("shear_modulus = 2.5e3", "shear_modulus = 2.5e3\nalpha = 0.5"))
            q = os.path.join(t, "qkv.csv")
            r = subprocess.run([sys.executable, GEN, CLI, qscene, q, "--seed", "2"],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            d = self.run_models(q, "neo_hookean,quadratic_kv")
            self.check_ranking(d)
            self.assertEqual(d["best_bic"], "quadratic_kv")
            # NH cannot mimic the stiffening: far behind (49 in the study), not a coin toss
            self.assertGreater(d["models"][1]["delta_bic"], 10.0)

    def test_ladder_ranks_its_starts_by_rss(self):
        # with sigma estimated every start's chi2 is dof by construction, so the candidate's
        # starts are compared by RSS: noise-free Mooney-Rivlin frames (eta1 = 2.5 kPa,
        # eta2 = 0.5 eta1), where the ladder's rung eta2 = 2500 Pa ends in the pure-I2 minimum
        # (eta1 at its lower bound, RSS 2.2 sigma^2 of 1 % noise) and the plain start at the
        # truth (RSS ~ 0): the truth to the solves' accuracy (1e-5, as above)
        with tempfile.TemporaryDirectory() as t:
            scene = os.path.join(t, "mr.toml")
            with open(SCENE) as f, open(scene, "w") as g:
                g.write(f.read().replace('model = "neo_hookean"', 'model = "mooney_rivlin"')
                        .replace("shear_modulus = 2.5e3", "shear_modulus_1 = 2.5e3\n"
                                 "shear_modulus_2 = 1.25e3"))
            csv = os.path.join(t, "mr.csv")
            r = subprocess.run([sys.executable, GEN, CLI, scene, csv, "--noise", "0"],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            d = self.run_models(csv, "mooney_rivlin")
        p = d["models"][0]["parameters"]
        self.assertEqual(d["models"][0]["full_fits"], 3)
        self.assertLess(abs(p["medium.parameters.shear_modulus_1"]["value"] / 2500.0 - 1), 1e-5)
        self.assertLess(abs(p["medium.parameters.shear_modulus_2"]["value"] / 1250.0 - 1), 1e-5)
        self.assertLess(d["models"][0]["rss_m2"], 1e-6 * (0.01 * 225e-6) ** 2)

    def test_start_of_a_switched_model(self):
        # hb_scene_set_model: Mooney-Rivlin's eta1 starts at the scene's linear shear modulus
        # (no parameter shares a name with neo-Hookean's: the moduli are scaled to it), eta2 at
        # its nested point 0, in a linear box [0, 1000 G] (runtime.test_scene checks the other
        # rules; Fung is left out here: its quadrature makes every scene load slow)
        d = self.run_models(FRAMES, "neo_hookean,mooney_rivlin", "--set", G + "=3000",
                            "--window", "0:1e-5")
        m = {x["model"]: x["parameters"] for x in d["models"]}
        self.assertEqual(m["neo_hookean"][G]["init"], 3000.0)
        # a candidate that fails is reported with its status and the rest are ranked: Gent with
        # J_m = 20 cannot hold R(0)/R0 = 6 (I1 - 3 = 69 > J_m: outside its domain)
        d = self.run_models(FRAMES, "gent,neo_hookean", "--window", "0:1e-5", "--free",
                            "medium.parameters.locking_invariant=20:10:100")
        st = {x["model"]: x for x in d["models"]}
        self.assertEqual(st["gent"]["status"], "init_failed")
        self.assertIn("outside the domain", st["gent"]["message"])
        self.assertIsNone(st["gent"]["akaike_weight"])
        self.assertEqual(st["neo_hookean"]["akaike_weight"], 1.0)
        self.assertEqual([x["model"] for x in d["models"]], ["neo_hookean", "gent"])
        self.assertEqual(d["best_bic"], "neo_hookean")
        mr = m["mooney_rivlin"]
        self.assertAlmostEqual(mr["medium.parameters.shear_modulus_1"]["init"], 3000.0, 9)
        self.assertEqual(mr["medium.parameters.shear_modulus_2"]["bounds"], [0.0, 3e6])
        self.assertEqual(mr["medium.parameters.shear_modulus_2"]["scale"], "linear")


class ModelSelectionFung(unittest.TestCase):
    """Fung frames of bench/fit_models.py (mu = 2.5 kPa, alpha = 0.1, 1 % noise, sigma
    estimated), seeds 1 and 6: the Fung candidate's plain start and plain rungs ended at the
    neo-Hookean-like local minimum (alpha ~ 1e-4, mu = 26 kPa); the profile starts reach the
    truth's basin, and on seed 6 the final stage creeps along a flat valley to the iteration
    limit, which counts as an upper bound of the minimum.  Extended: a Fung fit is a
    quadrature model's (about 30 and 60 s)."""

    def test_profile_start_leaves_the_nested_minimum(self):
        with tempfile.TemporaryDirectory() as t:
            scene = os.path.join(t, "fung.toml")
            with open(SCENE) as f, open(scene, "w") as g:
                g.write(f.read().replace('model = "neo_hookean"', 'model = "fung"')
                        .replace("shear_modulus = 2.5e3", "shear_modulus = 2.5e3\nalpha = 0.1"))
            for seed, at_limit in ((1, False), (6, True)):
                csv = os.path.join(t, "fung.csv")
                r = subprocess.run([sys.executable, GEN, CLI, scene, csv, "--seed", str(seed)],
                                   capture_output=True, text=True)
                self.assertEqual(r.returncode, 0, r.stderr)
                out = os.path.join(t, "fit.json")
                r = fit("--data", csv, "--models", "fung", "--free", MU, "-o", out)
                self.assertEqual(r.returncode, 0, r.stderr)
                with open(out) as f:
                    m = json.load(f)["models"][0]
                a = m["parameters"]["medium.parameters.alpha"]
                # the local minimum has alpha < 1e-3; the truth lies in the 95 % interval
                self.assertLess(a["ci95"][0], 0.1, seed)
                self.assertGreater(a["ci95"][1], 0.1, seed)
                self.assertGreater(a["value"], 0.05, seed)
                self.assertEqual("iteration limit" in m["message"], at_limit, m["message"])


def scene_with(path, **values):
    """The gel scene with some [bubble]/[medium] lines replaced (key = value), written to path."""
    import re
    text = slurp(SCENE)
    for key, value in values.items():
        text, n = re.subn(r"(?m)^%s = [^#\n]*" % key, "%s = %s " % (key, value), text)
        if n != 1:
            raise AssertionError(key)
    with open(path, "w") as f:
        f.write(text)
    return path


def se_ln(d, key):
    p = d["parameters"][key]
    return p["stderr"] / p["value"]


class Multi(unittest.TestCase):
    """Several experiments on one material (--data FILE[:SCENE.toml] repeated): material keys
    shared, bubble.* keys and the time shift per experiment, one residual vector."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        t = cls.tmp.name
        # experiment 1: the gel scene (R_max = 225 um); experiment 2: R_max = 150 um (its own
        # scene), frames every 0.33 us over its shorter collapses; both 1 % of R_max noise with
        # the sigma column, the same G and mu
        cls.s2 = scene_with(os.path.join(t, "rmax150.toml"), initial_radius="150.0e-6")
        cls.a = os.path.join(t, "a.csv")
        cls.b = os.path.join(t, "b.csv")
        frames(cls.a, "--sigma-column", "--seed", "3")
        r = subprocess.run([sys.executable, GEN, CLI, cls.s2, cls.b, "--sigma-column",
                            "--seed", "4", "--dt", "3.3e-7"], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def run_fit(self, *args):
        r = fit(*args)
        self.assertEqual(r.returncode, 0, r.stderr)
        d = json.loads(r.stdout)
        self.assertEqual(d["status"], "ok")
        return d, r.stderr

    def test_joint_fit_information_adds(self):
        free = ["--free", G + "=1e3", "--free", MU + "=0.05"]
        one, _ = self.run_fit("--data", self.a, *free)
        two, _ = self.run_fit("--data", self.b + ":" + self.s2, *free)
        joint, table = self.run_fit("--data", self.a, "--data", self.b + ":" + self.s2, *free)
        self.assertEqual(joint["n_points"], 200)
        self.assertEqual(joint["dof"], 198)
        self.assertEqual(joint["keys"], [G, MU])
        self.assertAlmostEqual(joint["aic"], joint["chi2"] + 4, 9)
        self.assertAlmostEqual(joint["bic"], joint["chi2"] + 2 * math.log(200), 9)
        ex = joint["experiments"]
        self.assertEqual([e["n_points"] for e in ex], [100, 100])
        self.assertEqual(ex[1]["scene"], self.s2)
        self.assertAlmostEqual(ex[0]["chi2"] + ex[1]["chi2"], joint["chi2"], 9)
        self.assertIn("experiment 2: 100 frames", table)
        for key, true in TRUTH.items():
            lo, hi = joint["parameters"][key]["ci95"]
            self.assertTrue(lo < true < hi, (key, joint["parameters"][key]))
            # Fisher information adds: with sigma known the joint information matrix is
            # F1 + F2, and the information on one coordinate, 1/[(F)^-1]_jj = min over x with
            # x_j = 1 of x^T F x, is superadditive: 1/se_J^2 >= 1/se_1^2 + 1/se_2^2 (equality
            # for equal experiments, the 1/sqrt(2)).  2 % for the three Jacobians being taken
            # at three slightly different estimates
            bound = (se_ln(one, key) ** -2 + se_ln(two, key) ** -2) ** -0.5
            self.assertLess(se_ln(joint, key), 1.02 * bound, key)
            self.assertLess(se_ln(joint, key), min(se_ln(one, key), se_ln(two, key)), key)

    def test_equal_experiments_one_over_sqrt2(self):
        # the same frames as two experiments (a copy: the same file twice is refused): the same
        # optimum, chi2 doubled, J^T J doubled, so every stderr is exactly 1/sqrt(2) of the
        # single fit's (to the solves' resolution: 1e-6)
        copy = os.path.join(self.tmp.name, "a_copy.csv")
        with open(copy, "w") as f:
            f.write(slurp(self.a))
        free = ["--free", G + "=1e3", "--free", MU + "=0.05"]
        one, _ = self.run_fit("--data", self.a, *free)
        both, _ = self.run_fit("--data", self.a, "--data", copy, *free)
        self.assertAlmostEqual(both["chi2"] / one["chi2"], 2.0, delta=1e-6)
        for key in TRUTH:
            a, b = one["parameters"][key], both["parameters"][key]
            self.assertLess(abs(b["value"] / a["value"] - 1.0), 1e-6, key)
            self.assertLess(abs(b["stderr"] / a["stderr"] * math.sqrt(2.0) - 1.0), 1e-5, key)

    def test_per_experiment_keys_analytic_equals_fd(self):
        # bubble.initial_radius per experiment, its INIT from each experiment's scene; the
        # analytic Jacobian (one sensitivity solve per experiment) against differences
        free = ["--free", G + "=1e3", "--free", MU + "=0.05", "--free", "bubble.initial_radius"]
        out = {}
        for jac in ("fd", "analytic"):
            d, _ = self.run_fit("--data", self.a, "--data", self.b + ":" + self.s2,
                                "--jacobian", jac, *free)
            self.assertEqual(d["jacobian"], jac)
            out[jac] = d
        fd, an = out["fd"], out["analytic"]
        keys = [G, MU, "bubble.initial_radius[1]", "bubble.initial_radius[2]"]
        self.assertEqual(an["keys"], keys)
        self.assertEqual(an["parameters"]["bubble.initial_radius[1]"]["init"], 225e-6)
        self.assertEqual(an["parameters"]["bubble.initial_radius[2]"]["init"], 150e-6)
        self.assertEqual(an["experiments"][1]["keys"], ["bubble.initial_radius[2]"])
        self.assertEqual(an["dof"], 196)  # k counts every copy
        self.assertAlmostEqual(an["aic"], an["chi2"] + 8, 9)
        for key in keys:
            a, b = fd["parameters"][key], an["parameters"][key]
            self.assertLess(abs(b["value"] / a["value"] - 1.0), 1e-6, (key, a, b))
            self.assertLess(abs(b["stderr"] / a["stderr"] - 1.0), 1e-4, (key, a, b))
        # R(0) of each experiment inside its interval around the truth
        for key, true in (("bubble.initial_radius[1]", 225e-6),
                          ("bubble.initial_radius[2]", 150e-6)):
            lo, hi = an["parameters"][key]["ci95"]
            self.assertTrue(lo < true < hi, (key, an["parameters"][key]))
        self.assertLess(an["rhs_evals"], fd["rhs_evals"])

    def test_time_shifts_recovered(self):
        # noise-free frames, each experiment with its own camera offset (0.3 us and 0.7 us) and
        # frame rate; G, mu, both shifts and both R_eq free
        t = self.tmp.name
        c, d = os.path.join(t, "c.csv"), os.path.join(t, "d.csv")
        frames(c, "--noise", "0", "--t0", "5e-7", "--shift", "3e-7")
        r = subprocess.run([sys.executable, GEN, CLI, self.s2, d, "--noise", "0", "--dt", "3.3e-7",
                            "--t0", "1e-6", "--shift", "7e-7"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        free = ["--free", G + "=1e3", "--free", MU + "=0.05",
                "--free", "data.time_shift=0:-2e-6:2e-6", "--free", "bubble.radius=40e-6"]
        res, _ = self.run_fit("--data", c, "--data", d + ":" + self.s2, *free)
        self.assertEqual(res["jacobian"], "analytic")
        p = res["parameters"]
        for key, true in (("data.time_shift[1]", 3e-7), ("data.time_shift[2]", 7e-7)):
            # 1e-6 of the frame interval
            self.assertLess(abs(p[key]["value"] - true), 5e-13, (key, p[key]))
        truth = dict(TRUTH)
        truth["bubble.radius[1]"] = truth["bubble.radius[2]"] = 37.5e-6
        for key, true in truth.items():
            self.assertLess(abs(p[key]["value"] / true - 1.0), 1e-6, (key, p[key]))

    def test_plot_one_panel_pair_per_experiment(self):
        with tempfile.TemporaryDirectory() as t:
            png = os.path.join(t, "fit.png")
            r = fit("--data", self.a, "--data", self.b + ":" + self.s2, "--free", G, "--free", MU,
                    "--plot", png, "-o", os.path.join(t, "fit.json"))
            if r.returncode == 2 and no_matplotlib(r.stderr):
                self.skipTest("no matplotlib")
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(png, "rb") as f:
                head = f.read(24)
            self.assertEqual(head[:8], b"\x89PNG\r\n\x1a\n")
            # 7 x 6 inches a panel pair at 120 dpi (src/plot/hb_fit_plot.py): two pairs stacked
            self.assertEqual(int.from_bytes(head[16:20], "big"), 840)
            self.assertEqual(int.from_bytes(head[20:24], "big"), 1440)
            self.assertEqual(sorted(os.listdir(t)), ["fit.json", "fit.png"])

    def check(self, args, needle):
        with tempfile.TemporaryDirectory() as t:
            out = os.path.join(t, "fit.json")
            r = fit(*[x.replace("@", t) for x in args], "-o", out)
            self.assertEqual(r.returncode, 2, (args, r.stderr))
            self.assertIn(needle.replace("@", t), r.stderr, args)
            self.assertNotIn("Traceback", r.stderr)
            self.assertFalse(os.path.exists(out), args)

    def test_bad_input(self):
        t = self.tmp.name
        bad = os.path.join(t, "bad.csv")
        with open(bad, "w") as f:
            f.write("t_s,R_m,sigma_m\n0,2.25e-4,1e-6\n1e-6,nan,1e-6\n")
        nosig = os.path.join(t, "nosig.csv")
        with open(nosig, "w") as f:
            f.write("t_s,R_m\n0,2.25e-4\n1e-6,2.2e-4\n2e-6,2.1e-4\n")
        two = os.path.join(t, "two.csv")
        with open(two, "w") as f:
            f.write("t_s,R_m,sigma_m\n0,2.25e-4,1e-6\n1e-6,2.2e-4,1e-6\n")
        two2 = os.path.join(t, "two2.csv")
        with open(two2, "w") as f:
            f.write(slurp(two))
        other = scene_with(os.path.join(t, "le.toml"), model='"linear_elastic"')
        broken = os.path.join(t, "broken.toml")
        with open(broken, "w") as f:
            f.write("schema = 1\n[medium]\ndensity = -3\n")
        c = self.check
        free = ["--free", MU]
        c(["--data", self.a, "--data", bad] + free, bad + ":3:6: column 'R_m'")
        c(["--data", self.a, "--data", self.a + ":" + self.s2] + free,
          "the same frames file as --data " + self.a + " (experiment 1)")
        c(["--data", self.a, "--data", self.b + ":" + os.path.join(t, "none.toml")] + free,
          "--data %s:%s: its scene: %s" % (self.b, os.path.join(t, "none.toml"),
                                           os.path.join(t, "none.toml")))
        c(["--data", self.a, "--data", self.b + ":" + broken] + free, broken + ":")
        c(["--data", self.a, "--data", self.b + ":" + other] + free,
          "key 'medium.model': expected \"neo_hookean\"")
        c(["--data", other.replace(".toml", ".csv") + ":" + "x"] + free,
          "FILE:SCENE names a per-experiment scene only when SCENE ends in .toml")
        c(["--data", self.a, "--data", nosig] + free,
          "either every experiment gives sigma_m or none does")
        # 2 + 2 frames for G, mu and R_eq once per experiment: 4 keys
        c(["--data", two, "--data", two2, "--free", MU, "--free", G, "--free", "bubble.radius"],
          "4 frames (in the window, over every experiment) for 4 free keys")
        c(["--data", self.a, "--data", self.b + ":" + self.s2, "--window", "4e-5:5e-5"] + free,
          "--data %s: --window 4e-5:5e-5: no frame lies inside the window" % self.b)


class RunSensitivities(unittest.TestCase):
    """`hyperbubble run --sensitivities KEY,...`: the dR/dtheta columns of the series against
    central differences of two runs."""
    SOLVE = ["--set", "solve.method=dop853", "--set", "solve.rtol=1e-12",
             "--set", "solve.atol=1e-14", "--set", "output.interval=2.5e-7"]

    def series(self, t, *args):
        path = os.path.join(t, "series.csv")
        r = subprocess.run([CLI, "run", SCENE, "-o", path, "--summary", os.devnull] +
                           self.SOLVE + list(args), capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(path) as f:
            lines = [l.rstrip("\n").split(",") for l in f]
        head = lines[0]
        return {name: [float(row[i]) for row in lines[1:]] for i, name in enumerate(head)}

    def test_columns_equal_central_differences(self):
        with tempfile.TemporaryDirectory() as t:
            keys = {G: 2500.0, "bubble.radius": 37.5e-6}
            got = self.series(t, "--sensitivities", ",".join(keys) + ",bubble.initial_velocity")
            # per theta where the scene's value is not > 0 (initial_velocity = 0)
            self.assertIn("dR_d_bubble.initial_velocity", got)
            self.assertEqual(len(got["t_s"]), 201)  # every 0.25 us over 50 us
            for key, value in keys.items():
                h = 1e-5  # relative step: theta (1 +- h), so (R+ - R-)/(2h) = dR/dln theta
                rp = self.series(t, "--set", "%s=%r" % (key, value * (1 + h)))["R_m"]
                rm = self.series(t, "--set", "%s=%r" % (key, value * (1 - h)))["R_m"]
                fd = [(a - b) / (2 * h) for a, b in zip(rp, rm)]
                an = got["dR_dln_" + key]
                scale = max(abs(x) for x in an)
                err = max(abs(a - b) for a, b in zip(an, fd)) / scale
                # truncation h^2 ~ 1e-10; the solves' error (rtol 1e-12, accumulated over the
                # collapses) divided by the step: ~1e-7 at most; measured ~1e-8
                self.assertLess(err, 1e-6, key)

    def check(self, args, needle):
        with tempfile.TemporaryDirectory() as t:
            out = os.path.join(t, "s.csv")
            r = subprocess.run([CLI, "run", SCENE, "-o", out, "--summary",
                                os.path.join(t, "sum.json")] + args,
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 2, (args, r.stderr))
            self.assertIn(needle, r.stderr, args)
            self.assertEqual(os.listdir(t), [], args)

    def test_bad_keys(self):
        c = self.check
        c(["--sensitivities", "medium.nope"], "--sensitivities medium.nope: unknown key")
        c(["--sensitivities", G + "," + G], "--sensitivities %s: the key is given twice" % G)
        c(["--sensitivities", "medium.model"], "--sensitivities medium.model: not a numeric key")
        c(["--sensitivities", MU + ",,"], "none empty")
        c(["--sensitivities", "medium.density"],
          "--sensitivities: key 'medium.density': no forward sensitivity")
        c(["--sensitivities", MU, "--set", "solve.method=\"bsimp\""],
          "key 'solve.method': \"bsimp\" is not a method of src/rk")
        r = subprocess.run([CLI, "run", SCENE, "--sensitivities", MU], capture_output=True,
                           text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("give -o series.csv", r.stderr)


class Thermal(unittest.TestCase):
    """A thermal scene (docs/thermal.md): the gas temperature field's states have no forward
    sensitivities, so --jacobian auto takes finite differences and analytic is refused."""

    # examples/imrv2_bubtherm.toml (the gel scene with heat transfer, Rayleigh-Plesset) on a
    # coarse grid and to the second collapse, so that each solve is a few ms
    SETS = ["--set", "thermal.bubble_points=12", "--set", "solve.t_end=5e-5",
            "--set", "solve.rtol=1e-7", "--set", "solve.atol=1e-9"]

    def test_recovers_g_and_mu_inside_ci(self):
        scene = os.path.join(SRC, "examples", "imrv2_bubtherm.toml")
        with tempfile.TemporaryDirectory() as t:
            csv = os.path.join(t, "thermal.csv")
            # the frames: the same grid solved tightly (the thermal scenes' default method; the
            # generator's dop853 is not offered for them) at 80 camera times, with 1% of R_max
            # Gaussian noise from random.Random(3)
            series = os.path.join(t, "series.csv")
            times = [k * 5e-7 for k in range(80)]
            r = subprocess.run([CLI, "run", scene, "-o", series, "--summary", os.devnull,
                                "--set", "thermal.bubble_points=12", "--set", "solve.rtol=1e-11",
                                "--set", "solve.atol=1e-13", "--set", "solve.t_end=5e-5",
                                "--set", "output.times=[" + ",".join(map(repr, times)) + "]"],
                               capture_output=True, text=True, timeout=60)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(series) as f:
                rows = [ln.split(",") for ln in f.read().splitlines()[1:] if ln]
            radius = [float(row[1]) for row in rows]
            self.assertEqual(len(radius), 80)
            rng = random.Random(3)
            sd = 0.01 * max(radius)
            with open(csv, "w") as f:
                f.write("t_s,R_m\n")
                for tk, rk in zip(times, radius):
                    f.write(f"{tk!r},{rk + rng.gauss(0.0, sd)!r}\n")
            r = subprocess.run([CLI, "fit", scene, "--data", csv, "--free", G + "=1e3",
                                "--free", MU + "=0.05"] + self.SETS,
                               capture_output=True, text=True, timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr)
            d = json.loads(r.stdout)
            self.assertEqual(d["status"], "ok")
            self.assertEqual(d["jacobian"], "fd")
            # the thermal scenes' default: cvode_tight, or msbdf in a build without SUNDIALS
            self.assertIn(d["method"], ("cvode_tight", "msbdf"))
            print("thermal fit:", {k: (v["value"], v["ci95"]) for k, v in d["parameters"].items()},
                  d["iterations"], "iterations", d["wall_s"], "s", file=sys.stderr)
            for key, true in TRUTH.items():
                lo, hi = d["parameters"][key]["ci95"]
                self.assertTrue(lo < true < hi, (key, d["parameters"][key]))
            r = subprocess.run([CLI, "fit", scene, "--data", csv, "--free", MU + "=0.05",
                                "--jacobian", "analytic"] + self.SETS,
                               capture_output=True, text=True, timeout=60)
            self.assertEqual(r.returncode, 2)
            self.assertIn("imrv2_bubtherm.toml: --jacobian analytic: key 'thermal.gas': "
                          "sensitivities are not supported", r.stderr)


if __name__ == "__main__":
    unittest.main()
