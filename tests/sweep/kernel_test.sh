#!/usr/bin/env bash
# Compiled sweep kernels (tests/c/sweep_kernel.cmake): kernel_test.sh HYPERBUBBLE SOURCE_DIR WORK_DIR
# `hyperbubble sweep` compiles the scene with the varied keys left free and solves the points
# with that kernel (src/cli/cli_sweep_kernel.c).  Checks: the kernel is used and cached; its rows
# agree with the generic runtime's to the tolerance; every case without a kernel falls back
# with a reason (or fails under --kernel compiled); a journal is resumed only by its own solver.
set -u
hb=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
export HB_KERNEL_CACHE=$work/cache
fail() { echo "FAIL: $*" >&2; exit 1; }
SCENE=$src/examples/fig4_neo_hookean.toml
A=(--vary forcing.frequency=1e5:6e5:6:log --vary medium.parameters.shear_modulus=1,1e5
   --measure amplitude --measure R_max --measure R_min --measure Rdot_max_abs
   --measure collapse_time --measure n_maxima -j 2 --set solve.rtol=1e-10 --set solve.atol=1e-12)

"$hb" sweep "$SCENE" "${A[@]}" --kernel generic -o generic.csv 2>generic.err || fail "generic sweep"
grep -q "kernel" generic.err && fail "--kernel generic mentioned a kernel: $(cat generic.err)"
"$hb" sweep "$SCENE" "${A[@]}" --kernel compiled -o k1.csv 2>k1.err || fail "compiled sweep: $(cat k1.err)"
grep -q "compiled kernel for .*free: forcing.frequency,medium.parameters.shear_modulus (built now" k1.err ||
  fail "no 'compiled kernel ... (built now' line: $(cat k1.err)"
"$hb" sweep "$SCENE" "${A[@]}" -o k2.csv 2>k2.err || fail "second compiled sweep"
grep -q "compiled kernel for .* (from the cache" k2.err || fail "the kernel was not reused: $(cat k2.err)"
cmp k1.csv k2.csv || fail "the cached kernel gave other rows"
echo "kernel built once, reused from the cache, same bytes"

# The cache key is made of the kernel's inputs (src/cli/kernel_key.h): a hit runs neither Python
# nor the compiler; another compiler, interpreter or folded value is a miss.
cat >py <<PYW
#!/bin/sh
echo ran >>"$work/py.log"
exec "${HB_PYTHON:-python3}" "\$@"
PYW
cat >cc <<CCW
#!/bin/sh
echo "ran \$*" >>"$work/cc.log"
exec "${CC:-cc}" "\$@"
CCW
chmod +x py cc
B=(--vary forcing.frequency=1e5:2e5:2 --measure amplitude)
HB_PYTHON=$work/py CC=$work/cc "$hb" sweep "$SCENE" "${B[@]}" -o c1.csv 2>c1.err || fail "sweep with wrappers"
grep -q "(built now" c1.err || fail "new python/cc did not rebuild: $(cat c1.err)"
[ "$(wc -l <py.log)" -eq 1 ] && [ "$(wc -l <cc.log)" -eq 1 ] || fail "python/cc ran $(cat py.log cc.log | wc -l) times"
# a kernel instantiates only its own stepper (dop853, index 3 of HB_RK_METHOD_NAMES)
grep -q -- "-DHBS_ONLY=3 " cc.log || fail "the kernel was compiled with every stepper: $(cat cc.log)"
HB_PYTHON=$work/py CC=$work/cc "$hb" sweep "$SCENE" "${B[@]}" -o c2.csv 2>c2.err || fail "second sweep"
grep -q "(from the cache" c2.err || fail "not reused: $(cat c2.err)"
[ "$(wc -l <py.log)" -eq 1 ] && [ "$(wc -l <cc.log)" -eq 1 ] || fail "a cache hit ran python or cc"
cmp c1.csv c2.csv || fail "the cached kernel gave other rows"
HB_PYTHON=$work/py CC=$work/cc "$hb" sweep "$SCENE" "${B[@]}" --set forcing.amplitude=7e4 -o c3.csv 2>c3.err ||
  fail "sweep with another folded amplitude"
grep -q "(built now" c3.err || fail "another folded value reused a kernel: $(cat c3.err)"
# solve.rtol is read by the kernel at run time: another tolerance reuses the kernel, and its
# rows equal those of a kernel built fresh for that tolerance
HB_PYTHON=$work/py CC=$work/cc "$hb" sweep "$SCENE" "${B[@]}" --set solve.rtol=1e-9 -o c4.csv 2>c4.err ||
  fail "sweep at rtol 1e-9"
grep -q "(from the cache" c4.err || fail "another solve.rtol rebuilt the kernel: $(cat c4.err)"
HB_KERNEL_CACHE=$work/cache2 "$hb" sweep "$SCENE" "${B[@]}" --set solve.rtol=1e-9 -o c5.csv 2>c5.err ||
  fail "sweep at rtol 1e-9, fresh cache"
grep -q "(built now" c5.err || fail "fresh cache did not build: $(cat c5.err)"
cmp c4.csv c5.csv || fail "the reused kernel's rows at rtol 1e-9 differ from a fresh kernel's"
echo "cache key: a hit runs no python and no cc; a new folded value rebuilds; a new rtol reuses"

# The kernel (dop853 for the default rk8pd) and the runtime (rk8pd) are different 8th-order
# pairs at rtol = 1e-10: their rows differ by the global error of each, which the tolerance
# proportionality study (docs/robustness.md) bounds by < 1000 rtol relative for R_min (max 470
# over 298 scenes).  Compare every measure at 1e3 * rtol relative (n_maxima exactly); the
# statuses and the messages must be identical.
python3 - generic.csv k1.csv <<'PY' || fail "compiled and generic rows disagree"
import csv, sys
g = list(csv.DictReader(open(sys.argv[1]))); k = list(csv.DictReader(open(sys.argv[2])))
assert len(g) == len(k) == 12, (len(g), len(k))
worst = 0.0
for a, b in zip(g, k):
    assert a["status"] == b["status"] == "ok" and a["message"] == b["message"], (a, b)
    assert a["n_maxima"] == b["n_maxima"], (a, b)
    for col in ("amplitude", "R_max_over_R0", "R_min_over_R0", "Rdot_max_abs_m_per_s",
                "collapse_time_s"):
        x, y = float(a[col]), float(b[col])
        scale = 1.0 if col == "amplitude" else abs(x)
        err = abs(x - y) / scale
        worst = max(worst, err / 1e-10)
        assert err <= 1e3 * 1e-10, (col, x, y, err)
print(f"compiled vs generic: worst difference {worst:.3g} rtol (limit 1000)")
PY

# no kernel: a key that sets the scales, an implicit stepper; auto falls back, compiled fails
"$hb" sweep "$SCENE" --vary bubble.radius=5e-6,1e-5 --measure R_max -o r_auto.csv 2>r_auto.err ||
  fail "auto sweep over bubble.radius"
grep -q "generic runtime (compiling the scene with --free bubble.radius failed" r_auto.err ||
  fail "no fallback reason for bubble.radius: $(cat r_auto.err)"
"$hb" sweep "$SCENE" --vary bubble.radius=5e-6,1e-5 --measure R_max -o r_gen.csv --kernel generic ||
  fail "generic sweep over bubble.radius"
cmp r_auto.csv r_gen.csv || fail "the fallback differs from --kernel generic"
"$hb" sweep "$SCENE" --vary bubble.radius=5e-6,1e-5 --measure R_max -o r_c.csv --kernel compiled \
  2>r_c.err && fail "--kernel compiled over bubble.radius succeeded"
[ $? -eq 2 ] || fail "--kernel compiled without a kernel: exit status is not 2"
grep -q "no compiled kernel" r_c.err || fail "no reason for --kernel compiled: $(cat r_c.err)"
[ -f r_c.csv ] && fail "--kernel compiled without a kernel wrote a CSV"
"$hb" sweep "$SCENE" --set solve.method=msbdf --vary forcing.frequency=2e5,3e5 --measure R_max \
  -o m.csv 2>m.err || fail "msbdf sweep"
grep -q "generic runtime (solve.method = msbdf has no compiled kernel" m.err ||
  fail "no fallback reason for msbdf: $(cat m.err)"
"$hb" sweep "$SCENE" --vary forcing.frequency=2e5,3e5 --measure f_natural -o an.csv 2>an.err ||
  fail "analysis-only sweep"
grep -q "generic runtime (the measures need no solve)" an.err || fail "analysis sweep: $(cat an.err)"
"$hb" sweep "$SCENE" --kernel fast --vary forcing.frequency=2e5,3e5 --measure R_max -o x.csv \
  2>x.err && fail "--kernel fast accepted"
grep -q "expected auto, compiled or generic" x.err || fail "bad --kernel: $(cat x.err)"
echo "fallbacks: bubble.radius, msbdf, analysis-only; --kernel compiled fails with exit 2"

# a folded constant changed by --set is another kernel; solve.* keys are run-time values
"$hb" sweep "$SCENE" --set medium.viscosity=2e-3 "${A[@]}" -o v.csv 2>v.err || fail "viscosity 2 cP"
grep -q "compiled kernel for .* (built now" v.err || fail "a changed folded constant reused a kernel"
"$hb" sweep "$SCENE" --vary solve.rtol=1e-8,1e-9 --vary forcing.frequency=2e5,3e5 --measure R_max \
  -o t.csv 2>t.err || fail "sweep over solve.rtol"
grep -q "compiled kernel for .*free: forcing.frequency (" t.err || fail "solve.rtol was made free: $(cat t.err)"
echo "kernels are keyed by the folded constants; solve.* stays a run-time value"

# a journal is resumed by the solver that wrote it: a generic journal is refused by the kernel
# (make one: interrupt a generic sweep once it has journaled a point; 200 points of about 10 ms,
# since the journal is flushed every 0.5 s and 40 points could finish before the first flush)
"$hb" sweep "$SCENE" --vary forcing.frequency=1e4:3e4:200:log --measure amplitude -j 1 --quiet \
  --kernel generic -o r.csv &
pid=$!
for _ in $(seq 1 600); do
  [ "$(cat r.csv.partial 2>/dev/null | grep -c '')" -ge 2 ] && break
  sleep 0.05
done
kill -INT "$pid"; wait "$pid"
[ -f r.csv.partial ] || fail "no journal after SIGINT"
"$hb" sweep "$SCENE" --vary forcing.frequency=1e4:3e4:200:log --measure amplitude -j 1 --quiet \
  -o r.csv --resume 2>rr.err && fail "a generic journal was resumed by the compiled kernel"
grep -q "belongs to a different sweep" rr.err || fail "resume refusal: $(cat rr.err)"
"$hb" sweep "$SCENE" --vary forcing.frequency=1e4:3e4:200:log --measure amplitude -j 1 --quiet \
  --kernel generic -o r.csv --resume || fail "generic resume"
echo "a journal is resumed only by the solver that wrote it"
