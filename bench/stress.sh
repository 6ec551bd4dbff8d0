#!/usr/bin/env bash
# Bench-level robustness runs (results in docs/robustness.md):
#   bench/stress.sh [BUILD_DIR]          10^5 random scenes (10 chunks of 10^4, seed 20261213)
#   bench/stress.sh [BUILD_DIR] fuzz     10^6 executions of each libFuzzer target (build-fuzz)
# The stress chunks go to bench/stress_1e5/chunk_K.json and are summed into
# bench/stress_1e5/summary.json; a chunk that exists is not rerun (resumable).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
mode=${2:-stress}
if [ "$mode" = fuzz ]; then
  for t in scene csv; do
    rm -rf "build-fuzz/bench_corpus_$t" && cp -r "tests/fuzz/corpus/$t" "build-fuzz/bench_corpus_$t"
    dict=""; [ "$t" = scene ] && dict="-dict=tests/fuzz/scene.dict"
    /usr/bin/time -f "fuzz_$t: %e s" "./build-fuzz/tests/fuzz_$t" -runs=1000000 -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=build-fuzz/ $dict \
      "build-fuzz/bench_corpus_$t" >"build-fuzz/bench_fuzz_$t.log" 2>&1
    grep -E "^stat::|^Done" "build-fuzz/bench_fuzz_$t.log"
  done
  exit 0
fi
mkdir -p bench/stress_1e5
for k in 0 1 2 3 4 5 6 7 8 9; do
  out=bench/stress_1e5/chunk_$k.json
  [ -s "$out" ] && continue
  "./$build/tests/hb_stress" --seed 20261213 --first $((k * 10000)) --count 10000 \
    --budget-steps 400 --jobs "$(nproc)" --tol-sample 500 --wall 180 --out "$out.tmp" || true
  mv "$out.tmp" "$out"
done
python3 tests/stress/merge_reports.py bench/stress_1e5/summary.json bench/stress_1e5/chunk_*.json
