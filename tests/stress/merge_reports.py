#!/usr/bin/env python3
"""Sum hb_stress reports of consecutive chunks (--first k*N --count N, same seed and
budget) into one report: scenes depend only on (seed, index), so the chunks of a run
add up to the same counts as one run over all of them.

    python3 tests/stress/merge_reports.py OUT.json CHUNK.json ...
"""
import json
import sys


def add_counts(dst, src):
    for k, v in src.items():
        if isinstance(v, dict):
            add_counts(dst.setdefault(k, {}), v)
        else:
            dst[k] = dst.get(k, 0) + v


def main(out, paths):
    reps = [json.load(open(p)) for p in paths]
    m = {"seed": reps[0]["seed"], "first": min(r["first"] for r in reps),
         "count": sum(r["count"] for r in reps), "budget_steps": reps[0]["budget_steps"],
         "jobs": reps[0]["jobs"], "chunks": len(reps),
         "wall_s": round(sum(r["wall_s"] for r in reps), 1)}
    for key in ("accepted_steps_total", "rhs_evals_total", "violations"):
        m[key] = sum(r[key] for r in reps)
    for key in ("outcomes", "status", "violations_by_property", "by_model", "by_forcing",
                "by_method", "cpu_s_by_model", "cpu_s_by_method"):
        acc = {}
        for r in reps:
            add_counts(acc, r[key])
        m[key] = acc
    m["cpu_s_total"] = round(sum(m["cpu_s_by_model"].values()), 1)
    for key in ("violation_list", "failures", "slowest"):
        m[key] = [x for r in reps for x in r[key]]
    m["slowest"] = sorted(m["slowest"], key=lambda x: -x["cpu_s"])[:20]
    rej = {}
    for r in reps:
        for c in r["rejections"]:
            e = rej.setdefault(c["class"], {"count": 0, "example": c["example"]})
            e["count"] += c["count"]
    m["rejections"] = [{"class": k, **v} for k, v in sorted(rej.items(), key=lambda kv: -kv[1]["count"])]
    q = sorted(x for r in reps for x in r["tolerance"]["q_values"])
    tol = {"tried": sum(r["tolerance"]["tried"] for r in reps),
           "compared": len(q),
           "tight_run_not_ok": sum(r["tolerance"]["tight_run_not_ok"] for r in reps)}
    if q:
        tol["quantiles"] = {p: q[int(f * (len(q) - 1))] for p, f in
                            (("p50", 0.5), ("p90", 0.9), ("p99", 0.99))}
        tol["quantiles"]["max"] = q[-1]
    edges = [1, 10, 100, 1000, 1e4]
    names = ["<1", "1-10", "10-100", "100-1000", "1000-1e4", ">1e4"]
    hist = {n: 0 for n in names}
    for x in q:
        i = sum(x >= e for e in edges)
        hist[names[i]] += 1
    tol["histogram"] = hist
    tol["above_1000"] = [x for r in reps for x in r["tolerance"]["above_1000"]]
    m["tolerance"] = tol
    json.dump(m, open(out, "w"), indent=1)
    summary = {k: m[k] for k in ("count", "wall_s", "cpu_s_total", "outcomes", "status",
                                 "violations")}
    summary["tolerance"] = {k: tol[k] for k in tol if k != "above_1000"}
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
