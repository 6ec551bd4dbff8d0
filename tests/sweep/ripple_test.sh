#!/usr/bin/env bash
# A maximum and a minimum of R inside one step (tests/c/sweep_kernel.cmake, `events.ripple`):
# ripple_test.sh HYPERBUBBLE SOURCE_DIR WORK_DIR
# The fig-4 scene at G = 100 kPa, f = 82.86 kHz has, over 15 cycles, 37 local maxima of R: every
# method (rk8pd, dop853, vern65, tsit5, dopri5, rkck, rkf45, msbdf) at rtol 1e-6 ... 1e-12 and a
# 7-probe dense search agree.  Two of them sit 2e-8 R0 above a ripple minimum and were stepped
# over with their minimum (36 maxima at rtol 1e-12, amplitude of §3.2 off by 0.0058) until the
# events split a step at the extremum of Rdot (hb_solver.c ripple(), hb_compile_loop.h).
set -u
hb=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
export HB_KERNEL_CACHE=$work/cache
fail() { echo "FAIL: $*" >&2; exit 1; }
SCENE=$src/examples/fig4_neo_hookean.toml
P=(--set forcing.frequency=82864.27728546843 --set medium.parameters.shear_modulus=1e5)
for m in rk8pd dop853 vern65; do
  for rt in 1e-7 1e-12; do
    "$hb" run "$SCENE" "${P[@]}" --set solve.method=$m --set solve.rtol=$rt --set solve.atol=1e-14 \
      --summary s_${m}_$rt.json >/dev/null || fail "run $m $rt"
    n=$(python3 -c "import json; print(json.load(open('s_${m}_$rt.json'))['n_maxima'])")
    [ "$n" = 37 ] || fail "$m at rtol $rt: $n maxima, expected 37"
  done
done
echo "runtime: 37 maxima with rk8pd, dop853, vern65 at rtol 1e-7 and 1e-12"
# the same point through a compiled sweep kernel, at both tolerances; the amplitude must not
# depend on the tolerance beyond 1e-5 (it moved by 0.0058 when a maximum was lost)
for rt in 1e-7 1e-12; do
  "$hb" sweep "$SCENE" --set medium.parameters.shear_modulus=1e5 --set solve.rtol=$rt \
    --set solve.atol=1e-14 --vary forcing.frequency=82864.27728546843 --measure amplitude \
    --measure n_maxima --kernel compiled --quiet -o k_$rt.csv || fail "kernel sweep $rt"
done
python3 - k_1e-7.csv k_1e-12.csv <<'PY' || fail "kernel rows"
import csv, sys
a, b = (list(csv.DictReader(open(p)))[0] for p in sys.argv[1:])
assert a["n_maxima"] == b["n_maxima"] == "37", (a, b)
d = abs(float(a["amplitude"]) - float(b["amplitude"]))
assert d <= 1e-5, d
print(f"compiled kernel: 37 maxima at rtol 1e-7 and 1e-12, amplitude differs by {d:.2g}")
PY
