#!/usr/bin/env bash
# The lane path of a sweep kernel (tests/c/sweep_kernel.cmake): lanes_test.sh HYPERBUBBLE SOURCE_DIR WORK_DIR
# Points solved in SIMD lanes (--lanes, src/specialise/hb_compile_lanes.h) agree with the same
# points solved one at a time within 10 rtol per point, and each path writes the same bytes at
# -j 1 and -j 2; a width the kernel lacks, a scene without a lane RHS or no kernel is refused
# under an explicit width (exit 2) and falls back under auto.  Exit 77 (skip) without AVX2.
set -u
hb=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
export HB_KERNEL_CACHE=${HB_KERNEL_CACHE:-$work/cache}
fail() { echo "FAIL: $*" >&2; exit 1; }
SCENE=$src/examples/fig4_neo_hookean.toml
RTOL=5e-8 # the scene's solve.rtol = solve.atol
# the map's corners and middle: violent low-frequency points (G = 1 Pa, 10 kHz), stiff ones
# (G = 10 MPa, 10 MHz) and the resonance band
A=(--vary medium.parameters.shear_modulus=1:1e7:4:log --vary forcing.frequency=1e4:1e7:6:log
   --measure amplitude --measure R_max --measure R_min --measure Rdot_max_abs --measure n_maxima
   --measure rhs_evals --kernel compiled)

"$hb" sweep "$SCENE" "${A[@]}" --lanes off -j 1 -o off1.csv 2>off1.err || fail "scalar sweep: $(cat off1.err)"
grep -q "SIMD lanes" off1.err && fail "--lanes off used lanes: $(cat off1.err)"
"$hb" sweep "$SCENE" "${A[@]}" --lanes off -j 2 -o off2.csv 2>off2.err || fail "scalar -j 2"
cmp off1.csv off2.csv || fail "scalar path: -j 1 and -j 2 differ"
"$hb" sweep "$SCENE" "${A[@]}" -j 1 -o auto1.csv 2>auto1.err || fail "--lanes auto (default): $(cat auto1.err)"
grep -q "points at a time in SIMD lanes" auto1.err || { echo "SKIP: no SIMD lanes on this CPU"; exit 77; }
w=$(sed -n 's/.*sweep: \([48]\) points at a time in SIMD lanes.*/\1/p' auto1.err)
[ -n "$w" ] || fail "no lane width in: $(cat auto1.err)"
"$hb" sweep "$SCENE" "${A[@]}" -j 2 -o auto2.csv 2>auto2.err || fail "--lanes auto -j 2"
cmp auto1.csv auto2.csv || fail "lane path: -j 1 and -j 2 differ"
"$hb" sweep "$SCENE" "${A[@]}" --lanes "$w" -j 2 -o "l$w.csv" 2>"l$w.err" || fail "--lanes $w: $(cat "l$w.err")"
cmp auto1.csv "l$w.csv" || fail "--lanes $w differs from the default"
# the other width: the same bytes, or (AVX2 only) refused with exit 2
o=$((12 - w))
"$hb" sweep "$SCENE" "${A[@]}" --lanes "$o" -o "l$o.csv" 2>"l$o.err"
rc=$?
[ $rc -eq 0 ] || { [ $rc -eq 2 ] && grep -q "no $o-wide lanes" "l$o.err"; } || fail "--lanes $o: exit $rc: $(cat "l$o.err")"
widths=$w
if [ $rc -eq 0 ]; then
  widths="$w $o"
  cmp auto1.csv "l$o.csv" || echo "note: --lanes $o and --lanes $w differ (both are checked against the scalar path)"
fi
for lw in $widths; do
  "${HB_PYTHON:-python3}" - off1.csv "l$lw.csv" "$RTOL" <<'PY' || fail "lanes $lw and scalar disagree"
import csv, sys
a = list(csv.DictReader(open(sys.argv[1])))
b = list(csv.DictReader(open(sys.argv[2])))
tol = 10.0 * float(sys.argv[3])
assert len(a) == len(b) == 24, (len(a), len(b))
worst = 0.0
for x, y in zip(a, b):
    assert x["index"] == y["index"] and x["status"] == y["status"] == "ok", (x, y)
    for k in ("amplitude", "R_max_over_R0", "R_min_over_R0"):  # dimensionless, O(0.01 .. 10)
        d = abs(float(x[k]) - float(y[k])) / max(1.0, abs(float(x[k])))
        worst = max(worst, d)
        assert d <= tol, (x["index"], k, x[k], y[k])
    d = abs(float(x["Rdot_max_abs_m_per_s"]) - float(y["Rdot_max_abs_m_per_s"])) / float(x["Rdot_max_abs_m_per_s"])
    assert d <= tol, (x["index"], "Rdot_max_abs", x["Rdot_max_abs_m_per_s"], y["Rdot_max_abs_m_per_s"])
    assert x["n_maxima"] == y["n_maxima"], (x["index"], x["n_maxima"], y["n_maxima"])
print(f"{sys.argv[2]}: 24 points within 10 rtol of the scalar path (worst {worst:.2e})")
PY
done

# refusals: a bad value, an explicit width without a kernel or without a lane RHS
"$hb" sweep "$SCENE" "${A[@]}" --lanes 3 -o bad.csv 2>bad.err
[ $? -eq 2 ] && grep -q -- "--lanes 3: expected auto, off, 4 or 8" bad.err || fail "--lanes 3: $(cat bad.err)"
B=(--vary forcing.frequency=1e5:2e5:2 --measure amplitude)
"$hb" sweep "$SCENE" "${B[@]}" --kernel generic --lanes "$w" -o gen.csv 2>gen.err
[ $? -eq 2 ] && grep -q -- "--lanes $w: no lane path: no compiled kernel" gen.err || fail "generic + --lanes $w: $(cat gen.err)"
"$hb" sweep "$SCENE" "${B[@]}" --kernel generic -o gen2.csv 2>gen2.err || fail "generic + auto: $(cat gen2.err)"
H=$src/examples/histotripsy_neo_hookean.toml
C=(--vary medium.parameters.shear_modulus=1e3,1e4 --measure R_max --set solve.t_end=2e-6)
"$hb" sweep "$H" "${C[@]}" --lanes "$w" -o h.csv 2>h.err
[ $? -eq 2 ] && grep -q "no lane path: the kernel has no lane path" h.err || fail "histotripsy + --lanes $w: $(cat h.err)"
ls ./*.partial* 2>/dev/null && fail "a refused sweep left its journal behind"
echo "lanes agree with the scalar path; each path is the same at -j 1 and -j 2; refusals exit 2"
