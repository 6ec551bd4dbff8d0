#!/usr/bin/env bash
# The fig-4 scene's own tolerances keep its map within 1e-5 (max abs amplitude) of the same map
# at rtol = atol = 1e-12 (tests/c/sweep_kernel.cmake, `sweep.fig4_tolerance`):
# tolerance_test.sh HYPERBUBBLE SOURCE_DIR WORK_DIR [EXTRA --set ...]
# The points are the grid points of the 100 x 100 map where the error is largest
# (docs/sweep_performance.md): G = 486 Pa at 43.3 kHz (the worst at 5e-8, 1.9e-6),
# G = 89 kPa at 81.1 kHz (loses a ripple maximum at 7e-8 and 1e-7: 2.3e-5) and
# G = 1.29 kPa at 93.3 kHz (loses one at 3e-7: 3.0e-3), crossed (9 points).
set -u
hb=$1 src=$2 work=$3
shift 3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
fail() { echo "FAIL: $*" >&2; exit 1; }
SCENE=$src/examples/fig4_neo_hookean.toml
V=(--vary medium.parameters.shear_modulus=486.26015800653533,89021.508544503929,1291.5496650148841
   --vary forcing.frequency=43287.612810830615,81113.083078968717,93260.334688321993
   --measure amplitude -j 2 --quiet)
"$hb" sweep "$SCENE" "${V[@]}" "$@" -o scene.csv || fail "sweep at the scene's tolerances"
"$hb" sweep "$SCENE" "${V[@]}" --set solve.rtol=1e-12 --set solve.atol=1e-12 -o ref.csv ||
  fail "reference sweep"
python3 - scene.csv ref.csv <<'PY' || fail "the scene's tolerances miss the map error 1e-5"
import csv, sys
a = list(csv.DictReader(open(sys.argv[1]))); b = list(csv.DictReader(open(sys.argv[2])))
assert len(a) == len(b) == 9, (len(a), len(b))
assert all(r["status"] == "ok" for r in a + b), "a point failed"
err = max(abs(float(x["amplitude"]) - float(y["amplitude"])) for x, y in zip(a, b))
print(f"max abs amplitude error at the scene's tolerances: {err:.3g} (limit 1e-5)")
assert err <= 1e-5, err
PY
