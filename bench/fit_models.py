#!/usr/bin/env python3
"""Model selection study for `hyperbubble fit --models` (docs/fitting.md, "Model selection").

    bench/fit_models.py HYPERBUBBLE [--seeds 10] [--generators nh,mr,qkv,fung] [--starts 1]
        [--noise 0.01] [--param GEN:NAME=VALUE ...] [--jobs 1] [--markdown OUT.md]
        [--json OUT.json]

For each generator (the bundled gel scene examples/laser_cavitation_gel.toml with its model
replaced: neo-Hookean G = 2.5 kPa; Mooney-Rivlin eta1 = 2.5 kPa, eta2 = 0.5 eta1; quadratic
Kelvin-Voigt mu = 2.5 kPa, alpha = 0.5; Fung mu = 2.5 kPa, alpha = 0.1; mu = 0.1 Pa s in all)
and each seed 1..N, makes 100 frames with 1 % of R_max Gaussian noise (--noise: another
fraction of R_max; --param mr:shear_modulus_2=25000 changes a generator's parameter)
(tools/fit_synthetic_frames.py), fits the four candidates with
`--models neo_hookean,mooney_rivlin,quadratic_kv,fung --free medium.viscosity` (sigma
estimated) and counts which candidate has the lowest BIC and the lowest AIC.  The criterion of
the study: the generator has the lowest BIC in at least 8 of 10 seeds, for each generator.

Fung's alpha is 0.1, not 0.5: at R_max/R_eq = 6 (I1 - 3 = 69) alpha = 0.5 gives an elastic
energy with exp(34.5), and the solve of the generator itself stops at the step limit in the
first nanosecond; alpha = 0.1 already shortens the first collapse by 2 us.
Exit status 0 when the criterion holds, 1 when it does not, 2 on a failure.

--delta2 instead fits the candidates to each generator's noise-free frames (docs/fitting.md,
"How far apart the candidates are"), twice: sigma estimated, and with a sigma_m column of
--noise R_max; and prints for each rival delta^2 = min RSS / sigma^2 (the lower of the two) and
P(the generator beats it) = Phi(delta/2), or Phi((delta^2 - ln n)/(2 delta)) for a rival with
one key fewer, 1/2 + P(chi2_1 < ln n)/2 for a rival the generator is nested in (exit status
0, or 2 on a failure).
"""
import argparse
import math
import concurrent.futures
import json
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(HERE)
SCENE = os.path.join(SRC, "examples", "laser_cavitation_gel.toml")
GEN = os.path.join(SRC, "tools", "fit_synthetic_frames.py")
CANDIDATES = ["neo_hookean", "mooney_rivlin", "quadratic_kv", "fung"]
GENERATORS = {
    "nh": ("neo_hookean", {"shear_modulus": 2500.0}),
    "mr": ("mooney_rivlin", {"shear_modulus_1": 2500.0, "shear_modulus_2": 1250.0}),
    "qkv": ("quadratic_kv", {"shear_modulus": 2500.0, "alpha": 0.5}),
    "fung": ("fung", {"shear_modulus": 2500.0, "alpha": 0.1}),
}


def generator_scene(model, params):
    """The bundled gel scene with [medium] model and parameters replaced."""
    with open(SCENE) as f:
        text = f.read()
    text = text.replace('model = "neo_hookean"', 'model = "%s"' % model, 1)
    lines = "".join("%s = %r\n" % kv for kv in params.items())
    text, n = re.subn(r"shear_modulus = 2\.5e3[^\n]*\n", lines, text, count=1)
    if n != 1:
        raise RuntimeError("the gel scene's [medium.parameters] line was not found")
    return text


def one(cli, tmp, gen, seed, starts, noise):
    model, params = GENERATORS[gen]
    scene = os.path.join(tmp, gen + ".toml")
    csv = os.path.join(tmp, "%s_%d.csv" % (gen, seed))
    r = subprocess.run([sys.executable, GEN, cli, scene, csv, "--seed", str(seed),
                        "--noise", repr(noise)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError("frames of %s seed %d: %s" % (gen, seed, r.stderr))
    out = os.path.join(tmp, "fit_%s_%d.json" % (gen, seed))
    t0 = time.time()
    r = subprocess.run([cli, "fit", SCENE, "--data", csv, "--models", ",".join(CANDIDATES),
                        "--free", "medium.viscosity", "--starts", str(starts), "-o", out],
                       capture_output=True, text=True)
    wall = time.time() - t0
    if r.returncode not in (0, 1):
        raise RuntimeError("fit of %s seed %d: %s" % (gen, seed, r.stderr))
    with open(out) as f:
        d = json.load(f)
    d["_wall"] = wall
    return d


def delta2_one(cli, tmp, gen, noise, with_sigma):
    """The candidates' RSS (m^2) and k on the noise-free frames of gen."""
    scene = os.path.join(tmp, gen + ".toml")
    csv = os.path.join(tmp, "%s_clean.csv" % gen)
    r = subprocess.run([sys.executable, GEN, cli, scene, csv, "--noise", "0"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError("noise-free frames of %s: %s" % (gen, r.stderr))
    rows = [ln for ln in open(csv).read().splitlines()]
    rmax = max(float(ln.split(",")[1]) for ln in rows if ln and ln[0].isdigit())
    sigma = noise * rmax
    if with_sigma:
        csv2 = os.path.join(tmp, "%s_clean_sigma.csv" % gen)
        with open(csv2, "w") as f:
            for ln in rows:
                if ln.startswith("t_s"):
                    ln = "t_s,R_m,sigma_m"
                elif ln and ln[0].isdigit():
                    ln += ",%r" % sigma
                f.write(ln + "\n")
        csv = csv2
    out = os.path.join(tmp, "clean_%s_%d.json" % (gen, with_sigma))
    r = subprocess.run([cli, "fit", SCENE, "--data", csv, "--models", ",".join(CANDIDATES),
                        "--free", "medium.viscosity", "-o", out], capture_output=True, text=True)
    if r.returncode not in (0, 1):
        raise RuntimeError("noise-free fit of %s: %s" % (gen, r.stderr))
    with open(out) as f:
        d = json.load(f)
    res = {}
    for m in d["models"]:
        if m["status"] == "ok":
            # with sigma_m given, chi2 = RSS / sigma^2 (the report's rss_m2 is for sigma estimated)
            rss = m["chi2"] * sigma ** 2 if with_sigma else m["rss_m2"]
            res[m["model"]] = (rss, m["k"])
    return res, sigma, d["models"][0]["n_points"]


def delta2(a, gens):
    phi = lambda x: 0.5 * (1.0 + math.erf(x / math.sqrt(2.0)))
    out = ["| generator | rival | k | delta^2 | P(generator beats it) |", "|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        for g in gens:
            with open(os.path.join(tmp, g + ".toml"), "w") as f:
                f.write(generator_scene(*GENERATORS[g]))
        jobs = [(g, ws) for g in gens for ws in (0, 1)]
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(a.jobs, 1)) as ex:
            futs = {j: ex.submit(delta2_one, a.hyperbubble, tmp, j[0], a.noise, j[1])
                    for j in jobs}
            try:
                res = {j: futs[j].result() for j in jobs}
            except RuntimeError as e:
                print("fit_models: %s" % e, file=sys.stderr)
                return 2
    for g in gens:
        gm = GENERATORS[g][0]
        sigma, n = res[(g, 0)][1], res[(g, 0)][2]
        kg = res[(g, 0)][0][gm][1]
        for c in CANDIDATES:
            if c == gm:
                continue
            rss = [res[(g, ws)][0][c][0] for ws in (0, 1) if c in res[(g, ws)][0]]
            if not rss:
                out.append("| %s | %s | - | failed | - |" % (gm, c))
                continue
            k = [res[(g, ws)][0][c][1] for ws in (0, 1) if c in res[(g, ws)][0]][0]
            d2 = min(rss) / sigma ** 2
            d = math.sqrt(d2)
            if d2 > 1e-3:  # below: the rival reproduces the generator (nested)
                p = phi((d2 - (kg - k) * math.log(n)) / (2 * d))
            else:  # nested: BIC charges ln n for LR ~ chi2_0/2 + chi2_1/2
                p = 0.5 + 0.5 * math.erf(math.sqrt(0.5 * math.log(n)))
            out.append("| %s | %s | %d | %.4g | %.3f |" % (gm, c, k, d2, p))
    text = "\n".join(out) + "\n"
    sys.stdout.write(text)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(text)
    return 0


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("hyperbubble")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--generators", default="nh,mr,qkv,fung")
    ap.add_argument("--starts", type=int, default=1)
    ap.add_argument("--noise", type=float, default=0.01,
                    help="Gaussian noise sd as a fraction of R_max")
    ap.add_argument("--param", action="append", default=[],
                    help="GEN:NAME=VALUE, a generator's parameter")
    ap.add_argument("--delta2", action="store_true",
                    help="the noise-free distances delta^2 instead of the seeds")
    ap.add_argument("--markdown")
    ap.add_argument("--json")
    ap.add_argument("--jobs", type=int, default=1, help="fits run at once")
    a = ap.parse_args(argv)
    gens = a.generators.split(",")
    for spec in a.param:
        g, _, kv = spec.partition(":")
        name, _, value = kv.partition("=")
        try:
            val = float(value)
        except ValueError:
            val = None
        if g not in GENERATORS or name not in GENERATORS[g][1] or val is None:
            print("fit_models: --param %s: expected GEN:NAME=VALUE with a generator's parameter"
                  % spec, file=sys.stderr)
            return 2
        GENERATORS[g][1][name] = val
    for g in gens:
        if g not in GENERATORS:
            print("fit_models: unknown generator %s (%s)" % (g, ", ".join(GENERATORS)),
                  file=sys.stderr)
            return 2
    if a.delta2:
        return delta2(a, gens)
    rows, raw = [], {}
    ok_all = True
    with tempfile.TemporaryDirectory() as tmp:
        for g in gens:
            with open(os.path.join(tmp, g + ".toml"), "w") as f:
                f.write(generator_scene(*GENERATORS[g]))
        jobs = [(g, seed) for g in gens for seed in range(1, a.seeds + 1)]
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(a.jobs, 1)) as ex:
            futs = {job: ex.submit(one, a.hyperbubble, tmp, job[0], job[1], a.starts, a.noise)
                    for job in jobs}
            results = {}
            for job in jobs:
                try:
                    results[job] = futs[job].result()
                except RuntimeError as e:
                    print("fit_models: %s" % e, file=sys.stderr)
                    return 2
                d = results[job]
                print("%s seed %d: lowest BIC %s, lowest AIC %s (%.1f s)" % (
                    job[0], job[1], d["best_bic"], d["best_aic"], d["_wall"]), file=sys.stderr)
        for g in gens:
            bic = {c: 0 for c in CANDIDATES}
            aic = {c: 0 for c in CANDIDATES}
            failed = {c: 0 for c in CANDIDATES}
            walls, wgen = [], []
            raw[g] = []
            for seed in range(1, a.seeds + 1):
                d = results[(g, seed)]
                if d["best_bic"] is not None:
                    bic[d["best_bic"]] += 1
                if d["best_aic"] is not None:
                    aic[d["best_aic"]] += 1
                for m in d["models"]:
                    if m["status"] != "ok":
                        failed[m["model"]] += 1
                    if m["model"] == GENERATORS[g][0] and m["akaike_weight"] is not None:
                        wgen.append(m["akaike_weight"])
                walls.append(d["_wall"])
                raw[g].append({"seed": seed, "best_bic": d["best_bic"], "best_aic": d["best_aic"],
                               "models": [{k: m[k] for k in ("model", "status", "message", "k",
                                                             "aic", "bic", "rss_m2",
                                                             "akaike_weight", "full_fits",
                                                             "wall_s", "parameters")}
                                          for m in d["models"]]})
            gen_model = GENERATORS[g][0]
            met = bic[gen_model] >= 0.8 * a.seeds
            ok_all &= met
            rows.append((g, gen_model, bic, aic, failed, sum(wgen) / max(len(wgen), 1),
                         sum(walls) / len(walls), met))
    head = ("| generator | lowest BIC: " + " / ".join(CANDIDATES) + " | lowest AIC: "
            + " / ".join(CANDIDATES) + " | failed fits | mean Akaike weight of the generator "
            "| wall per 4-model fit | criterion |")
    out = [head, "|" + "---|" * 7]
    for g, gm, bic, aic, failed, w, wall, met in rows:
        params = ", ".join("%s = %g" % kv for kv in GENERATORS[g][1].items())
        out.append("| %s (%s) | %s | %s | %s | %.2f | %.1f s | %s |" % (
            gm, params, " / ".join(str(bic[c]) for c in CANDIDATES),
            " / ".join(str(aic[c]) for c in CANDIDATES),
            sum(failed.values()) and ", ".join("%s %d" % kv for kv in failed.items() if kv[1])
            or "0", w, wall, ("met (%d of %d)" if met else "NOT met (%d of %d)") % (
                bic[gm], a.seeds)))
    text = "\n".join(out) + "\n"
    sys.stdout.write(text)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(text)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(raw, f, indent=1)
    return 0 if ok_all else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
