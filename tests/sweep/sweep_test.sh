#!/usr/bin/env bash
# Sweep tests (tests/c/sweep.cmake): sweep_test.sh CASE HYPERBUBBLE SOURCE_DIR WORK_DIR [extra...]
# Each case prints what it checks and exits non-zero on failure.
set -u
case_name=$1 hb=$2 src=$3 work=$4
shift 4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
fail() { echo "FAIL: $*" >&2; exit 1; }

# A sweep slow enough to be interrupted: 200 points on one thread (~3 s on an idle machine; the
# journal is flushed every 0.5 s, so it must run well past that — 36 points on 2 threads took
# 0.5 s on an idle machine and finished before the test could interrupt it).
SCENE=$src/examples/fig4_neo_hookean.toml
NPTS=200
# at rtol 1e-10 (not the scene's 5e-8), 60 cycles (the scene has 15) and one point at a time
# (--lanes off): 2.6 s on an idle machine, slow enough that a concurrent --resume and the kill
# land while the sweep runs (in SIMD lanes at 15 cycles the 200 points took 0.2 s and finished
# before the test could look at the journal).  The tests are about the journal, not the lanes.
SLOW=(--vary forcing.frequency=1e4:3e4:40:log --vary medium.parameters.shear_modulus=1,10,1e3,1e4,1e5
      --measure amplitude --measure R_max --measure collapse_time -j 1 --quiet --lanes off
      --set solve.cycles=60 --set solve.rtol=1e-10 --set solve.atol=1e-12)


interrupt_and_resume() { # $1 = signal
  "$hb" sweep "$SCENE" "${SLOW[@]}" -o ref.csv || fail "uninterrupted sweep"
  "$hb" sweep "$SCENE" "${SLOW[@]}" -o map.csv &
  pid=$!
  # wait until the journal holds at least 2 completed points, then kill
  for _ in $(seq 1 600); do
    n=$(cat map.csv.partial 2>/dev/null | grep -c '')
    [ "$n" -ge 3 ] && break
    sleep 0.05
  done
  # a second sweep on the same journal while the first runs must be refused
  "$hb" sweep "$SCENE" "${SLOW[@]}" -o map.csv --resume 2>second.err
  src2=$?
  grep -q "in use" second.err || fail "a concurrent --resume was not refused (exit $src2)"
  kill -"$1" "$pid"
  wait "$pid"; rc=$?
  echo "killed with SIG$1: exit $rc, journal lines $(grep -c '' map.csv.partial)"
  [ -f map.csv ] && fail "the interrupted sweep wrote map.csv"
  [ -f map.csv.partial ] || fail "no journal after SIG$1"
  done_rows=$(($(grep -c '' map.csv.partial) - 1))
  [ "$done_rows" -lt "$NPTS" ] || fail "the sweep finished before it was killed ($done_rows rows)"
  if [ "$1" = INT ]; then [ "$rc" -eq 130 ] || fail "SIGINT: exit $rc, expected 130"; fi
  # a row torn by the kill must be dropped, not trusted
  printf '%s,30000,1e5,0.1' "$((NPTS - 1))" >> map.csv.partial
  "$hb" sweep "$SCENE" "${SLOW[@]}" -o map.csv 2>/dev/null && fail "a journal exists: no --resume must refuse"
  "$hb" sweep "$SCENE" "${SLOW[@]}" --measure n_maxima -o map.csv --resume 2>/dev/null \
    && fail "a journal of another sweep was accepted"
  "$hb" sweep "$SCENE" "${SLOW[@]}" -o map.csv --resume || fail "resume"
  cmp ref.csv map.csv || fail "resumed CSV differs from the uninterrupted one"
  [ -f map.csv.partial ] && fail "journal left after a complete sweep"
  echo "resumed after SIG$1 ($done_rows of $NPTS points journaled): byte-identical to the uninterrupted run"
}

# MPI resume after SIGKILL (sweep.mpi_kill).  Open MPI 4 puts each rank in its own process group,
# so `kill -9` of mpirun's group leaves the ranks running (orphans, until they notice mpirun is
# gone, about a second, journaling meanwhile): the test kills mpirun's group, checks that the
# orphans still hold their journals' locks, then SIGKILLs them by pid (the whole job dies, as
# under the OOM killer or a scheduler), resumes under mpirun -np 2 and compares with a serial
# uninterrupted run.
MPI_NPTS=400
# 120 cycles (the scene has 15), one point at a time (--lanes off): about 26 ms a point on an
# idle machine (10 s serial), so that a rank is still computing when the test has found both
# journals filling, walked mpirun's tree and killed it (at 20 ms a point an idle machine once
# let rank 0 finish its share meanwhile and drop its journal lock; SIMD lanes at 60 cycles
# take 7 ms a point)
MPI_SLOW=(--vary forcing.frequency=1e4:3e4:80:log --vary medium.parameters.shear_modulus=1,10,1e3,1e4,1e5
          --measure amplitude --measure R_max --measure collapse_time -j 1 --set solve.cycles=120
          --lanes off --set solve.rtol=1e-10 --set solve.atol=1e-12)
descendants() { # pids of all descendants of $1
  local kids k
  kids=$(ps -o pid= --ppid "$1" 2>/dev/null)
  for k in $kids; do echo "$k"; descendants "$k"; done
}
complete_rows() { # newline-terminated rows after the journal's first line (a torn row is not one)
  local n
  n=$(tr -cd '\n' < "$1" | wc -c)
  echo $((n > 0 ? n - 1 : 0))
}
wait_gone() { # $1 = seconds, then pids: wait until none of them is alive
  local t=$1 p alive
  shift
  for _ in $(seq 1 $((t * 20))); do
    alive=0
    for p in "$@"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && return 0
    sleep 0.05
  done
  return 1
}
running() { [ -r "/proc/$1/stat" ] && [ "$(cut -d' ' -f3 "/proc/$1/stat" 2>/dev/null)" != Z ]; }
lock_probe() { # "locked" or "free" for each file: is a POSIX record lock held on it?
  "$(command -v /usr/bin/python3 || command -v python3)" - "$@" <<'PY'
import fcntl, sys
out = []
for p in sys.argv[1:]:
    with open(p, "r+") as f:
        try:
            fcntl.lockf(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
            out.append("free")
        except OSError:
            out.append("locked")
print(" ".join(out))
PY
}
mpi_kill_resume() { # $1 = mpiexec, $2 = hyperbubble-mpi
  local mpiexec=$1 hbmpi=$2 r0 r1 t
  local MPIRUN=("$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$hbmpi" sweep "$SCENE")
  timeout 300 "$hb" sweep "$SCENE" "${MPI_SLOW[@]}" --quiet -o ref.csv || fail "serial sweep"
  # mpirun in its own session and process group, so that kill -- -PGID reaches it
  setsid "${MPIRUN[@]}" "${MPI_SLOW[@]}" --quiet -o map.csv >mpirun.log 2>&1 &
  mpirun_pid=$!
  kill_on_exit="-$mpirun_pid"
  trap 'kill -9 -- $kill_on_exit 2>/dev/null' EXIT
  [ "$(ps -o pgid= "$mpirun_pid" | tr -d ' ')" = "$mpirun_pid" ] || fail "mpirun is not a group leader"
  # wait (at most 120 s) until both ranks' journals hold >= 3 complete rows
  for t in $(seq 1 2400); do
    r0=$(complete_rows map.csv.partial.0 2>/dev/null || echo 0)
    r1=$(complete_rows map.csv.partial.1 2>/dev/null || echo 0)
    [ "$r0" -ge 3 ] && [ "$r1" -ge 3 ] && break
    kill -0 "$mpirun_pid" 2>/dev/null || { cat mpirun.log; fail "mpirun exited before it was killed"; }
    sleep 0.05
  done
  [ "$r0" -ge 3 ] && [ "$r1" -ge 3 ] || fail "journals did not fill in 120 s ($r0, $r1 rows)"
  ranks=$(descendants "$mpirun_pid" | while read -r p; do
    [ "$(readlink "/proc/$p/exe" 2>/dev/null)" = "$(readlink -f "$hbmpi")" ] && echo "$p"; done)
  kill_on_exit="-$mpirun_pid $ranks"
  [ "$(echo "$ranks" | wc -w)" -eq 2 ] || fail "expected 2 ranks under mpirun, found: $ranks"
  kill -9 -- "-$mpirun_pid"
  wait "$mpirun_pid" 2>/dev/null
  # the orphans hold their journals' record locks (so a --resume now is refused "in use", as
  # sweep.kill checks); probed at once, since they exit within about a second.  (SIGSTOP cannot
  # keep them: the kernel sends SIGHUP + SIGCONT to an orphaned process group with a stopped
  # member.)
  locks=$(lock_probe map.csv.partial.0 map.csv.partial.1)
  alive=0
  for p in $ranks; do running "$p" && alive=$((alive + 1)); done
  echo "kill -9 of mpirun's process group at $r0 + $r1 journaled rows; ranks $(echo $ranks)," \
       "$alive still running after the lock probe; journals: $locks"
  if [ "$alive" -eq 2 ]; then
    [ "$locks" = "locked locked" ] || fail "live orphaned ranks do not hold their journals ($locks)"
  fi
  kill -9 $ranks 2>/dev/null
  wait_gone 30 $ranks || fail "orphaned ranks survived SIGKILL for 30 s"
  [ -f map.csv ] && fail "the killed sweep wrote map.csv"
  [ -f map.csv.partial.0 ] && [ -f map.csv.partial.1 ] || fail "no journals after kill -9"
  r0=$(complete_rows map.csv.partial.0) r1=$(complete_rows map.csv.partial.1)
  [ $((r0 + r1)) -lt "$MPI_NPTS" ] || fail "the sweep finished before it was killed ($r0 + $r1 rows)"
  # a row torn by the kill (index 399: rank 1's) must be dropped, not trusted
  [ "$(tail -c 1 map.csv.partial.1 | od -An -c | tr -d ' ')" = '\n' ] \
    && printf '%s,30000,1e5,0.1' "$((MPI_NPTS - 1))" >> map.csv.partial.1
  "${MPIRUN[@]}" "${MPI_SLOW[@]}" -o map.csv >/dev/null 2>&1 && fail "journals exist: no --resume must refuse"
  "${MPIRUN[@]}" "${MPI_SLOW[@]}" --measure n_maxima -o map.csv --resume >/dev/null 2>&1 \
    && fail "journals of another sweep were accepted"
  # a copy with one journaled row per rank marked: the resume must keep journaled rows, not redo them
  mkdir -p marked && cp map.csv.partial.0 map.csv.partial.1 marked/ || fail "copy"
  # (each journal row ends in a tab and its checksum, FNV-1a 64 of the fingerprint, 0xff and the
  # row: the mark is sealed with a new one, or the resume would rightly recompute the row)
  for k in 0 1; do
    python3 - "marked/map.csv.partial.$k" <<'PY' || fail "cannot mark journal $k"
import sys
path = sys.argv[1]
lines = open(path, "rb").read().split(b"\n")
fp = lines[0].split()[5]
row = lines[1].rsplit(b"\t", 1)[0]
assert row.endswith(b',""')
row = row[:-3] + b',"from the journal"'
h = 14695981039346656037
for c in fp + b"\xff" + row:
    h = ((h ^ c) * 1099511628211) % (1 << 64)
lines[1] = row + b"\t" + b"%016x" % h
open(path, "wb").write(b"\n".join(lines))
PY
  done
  timeout 300 "${MPIRUN[@]}" "${MPI_SLOW[@]}" -o map.csv --resume 2>resume.err || { cat resume.err; fail "resume under mpirun -np 2"; }
  cat resume.err
  # rank 0 reports its own journal's rows, or (summed over the ranks) all of them
  grep -q -e "resuming: $r0 of $((MPI_NPTS / 2)) points from map.csv.partial.0" \
    -e "resuming: $((r0 + r1)) of $MPI_NPTS points from map.csv.partial" resume.err \
    || fail "the resume did not report resuming the $r0 + $r1 journaled points"
  cmp ref.csv map.csv || fail "resumed MPI CSV differs from the serial uninterrupted one"
  ls map.csv.partial* 2>/dev/null && fail "journals left after a complete sweep"
  (cd marked && timeout 300 "${MPIRUN[@]}" "${MPI_SLOW[@]}" --quiet -o map.csv --resume) \
    || fail "resume of the marked copy"
  [ "$(grep -c '"from the journal"$' marked/map.csv)" -eq 2 ] \
    || fail "a journaled row was recomputed on resume (marks in the CSV: $(grep -c 'from the journal' marked/map.csv))"
  sed 's/,"from the journal"$/,""/' marked/map.csv | cmp - ref.csv || fail "marked resume differs beyond the marks"
  trap - EXIT
  echo "mpirun -np 2 killed with SIGKILL ($r0 + $r1 of $MPI_NPTS points journaled), resumed under" \
       "mpirun -np 2: byte-identical to the serial run; journaled rows reused on both ranks"
}

# Rank journals and another process count (sweep.mpi_np): after kill -9 of a 2-rank sweep, a
# 1-process --resume and an `mpirun -np 3 --resume` must be refused and leave nothing behind; the
# -np 2 resume then finishes it, identical to the serial run, with no journal left.
mpi_np_mismatch() { # $1 = mpiexec, $2 = hyperbubble-mpi
  local mpiexec=$1 hbmpi=$2 r0 r1 rc
  local MPIRUN=("$mpiexec" --allow-run-as-root --oversubscribe)
  timeout 300 "$hb" sweep "$SCENE" "${MPI_SLOW[@]}" --quiet -o ref.csv || fail "serial sweep"
  setsid "${MPIRUN[@]}" -np 2 "$hbmpi" sweep "$SCENE" "${MPI_SLOW[@]}" --quiet -o map.csv >mpirun.log 2>&1 &
  mpirun_pid=$!
  kill_on_exit="-$mpirun_pid"
  trap 'kill -9 -- $kill_on_exit 2>/dev/null' EXIT
  for _ in $(seq 1 2400); do
    r0=$(complete_rows map.csv.partial.0 2>/dev/null || echo 0)
    r1=$(complete_rows map.csv.partial.1 2>/dev/null || echo 0)
    [ "$r0" -ge 1 ] && [ "$r1" -ge 1 ] && break
    kill -0 "$mpirun_pid" 2>/dev/null || { cat mpirun.log; fail "mpirun exited before it was killed"; }
    sleep 0.05
  done
  ranks=$(descendants "$mpirun_pid" | while read -r p; do
    [ "$(readlink "/proc/$p/exe" 2>/dev/null)" = "$(readlink -f "$hbmpi")" ] && echo "$p"; done)
  kill_on_exit="-$mpirun_pid $ranks"
  kill -9 -- "-$mpirun_pid" $ranks
  wait "$mpirun_pid" 2>/dev/null
  wait_gone 30 $ranks || fail "ranks survived SIGKILL for 30 s"
  [ -f map.csv.partial.0 ] && [ -f map.csv.partial.1 ] && [ ! -f map.csv ] || fail "no 2-rank journals"
  echo "2-rank journals after kill -9: $(complete_rows map.csv.partial.0) + $(complete_rows map.csv.partial.1) rows"
  timeout 300 "$hb" sweep "$SCENE" "${MPI_SLOW[@]}" --quiet -o map.csv --resume 2>one.err
  rc=$?
  ls map.csv.partial map.csv 2>/dev/null
  [ "$rc" -eq 2 ] && [ ! -f map.csv ] && [ ! -f map.csv.partial ] \
    || fail "a 1-process --resume beside 2-rank journals was not refused (exit $rc; it recomputes every point and leaves the rank journals)"
  cat one.err
  timeout 300 "${MPIRUN[@]}" -np 3 "$hbmpi" sweep "$SCENE" "${MPI_SLOW[@]}" --quiet -o map.csv --resume \
    >three.err 2>&1
  rc=$?
  [ "$rc" -ne 0 ] && [ ! -f map.csv ] || fail "mpirun -np 3 --resume of 2-rank journals: exit $rc"
  [ -f map.csv.partial.2 ] && fail "a refused mpirun -np 3 --resume left map.csv.partial.2 behind"
  timeout 300 "${MPIRUN[@]}" -np 2 "$hbmpi" sweep "$SCENE" "${MPI_SLOW[@]}" --quiet -o map.csv --resume \
    || fail "mpirun -np 2 --resume"
  cmp ref.csv map.csv || fail "resumed CSV differs from the serial one"
  ls map.csv.partial* 2>/dev/null && fail "journals left after a complete sweep"
  trap - EXIT
  echo "1-process and 3-rank resumes of 2-rank journals refused, nothing left behind; -np 2 resume identical"
}

# CSVs for the reader tests (sweep.csv_pandas, sweep.csv_matlab; tests/sweep/check_csv.py):
# a sweep with ok points, a max_steps point and unknown-model points (a message with a comma and
# quotes), the series and events of a run, and the series of a run that fails (max_steps).
make_reader_csvs() {
  "$hb" sweep "$SCENE" --vary solve.max_steps=20,1000000 --vary medium.model=neo_hookean,no_such_model \
    --vary forcing.frequency=1e5,3e5 --measure amplitude --measure R_max --measure collapse_time \
    --measure f_peak --measure steps -o sweep.csv --quiet 2>sweep.err
  rc=$?
  [ "$rc" -eq 1 ] || { cat sweep.err; fail "sweep with failed points: exit $rc, expected 1"; }
  grep -q 'unknown model ""no_such_model"" (registered: [a-z_]*, ' sweep.csv \
    || fail "no failed row whose message has a comma and a quote"
  "$hb" run "$SCENE" --set output.emitted_pressure_distance=1e-3 -o series.csv --events events.csv \
    --summary run.json || fail "run"
  "$hb" run "$src/examples/rayleigh_collapse_neo_hookean.toml" --set solve.max_steps=40 -o failed.csv \
    --summary failed.json 2>/dev/null
  rc=$?
  [ "$rc" -eq 1 ] || fail "run with max_steps = 40: exit $rc, expected 1"
}

case $case_name in
kill) interrupt_and_resume KILL ;;
sigint) interrupt_and_resume INT ;;
threads)
  A=(--vary forcing.frequency=2e5:6e5:9 --vary medium.parameters.shear_modulus=1,1e5
     --measure amplitude --measure Rdot_max_abs --measure steps --quiet)
  "$hb" sweep "$SCENE" "${A[@]}" -o j1.csv -j 1 || fail "-j 1"
  "$hb" sweep "$SCENE" "${A[@]}" -o j2.csv -j 2 || fail "-j 2"
  "$hb" sweep "$SCENE" "${A[@]}" -o j3.csv -j 3 || fail "-j 3"
  cmp j1.csv j2.csv && cmp j1.csv j3.csv || fail "thread count changes the CSV"
  [ "$(grep -c '' j1.csv)" -eq 19 ] || fail "expected a header and 18 rows"
  head -1 j1.csv | grep -qx 'index,forcing.frequency,medium.parameters.shear_modulus,amplitude,Rdot_max_abs_m_per_s,steps,status,message' \
    || fail "header: $(head -1 j1.csv)"
  # grid order: the last --vary fastest
  sed -n 2,3p j1.csv | cut -d, -f1-3 | tr '\n' ' ' | grep -qx '0,200000,1 1,200000,1e5 ' || fail "grid order"
  echo "-j 1, 2, 3 give byte-identical CSVs in grid order" ;;
failed)
  "$hb" sweep "$SCENE" --vary bubble.polytropic_exponent=0.5,1 --vary forcing.frequency=3e5 \
    --measure amplitude --measure collapse_time -o f.csv --quiet
  rc=$?
  cat f.csv
  [ "$rc" -eq 1 ] || fail "exit $rc with a failed point, expected 1"
  sed -n 2p f.csv | grep -q '^0,0.5,3e5,,,scene_error,".*polytropic_exponent.*"$' || fail "failed row"
  sed -n 3p f.csv | grep -q '^1,1,3e5,[0-9.e+-]*,[0-9.e+-]*,ok,""$' || fail "ok row"
  grep -qi nan f.csv && fail "NaN in the CSV"
  "$hb" sweep "$SCENE" --vary no_such.key=1,2 --measure amplitude -o g.csv --quiet 2>/dev/null
  [ $? -eq 2 ] || fail "a misspelt key must be a usage error"
  echo "a failed point keeps its status and message; the sweep goes on" ;;
resonance)
  # small amplitude, Rayleigh-Plesset: the peak of the 1-D sweep vs (3.5) from `analyze`
  S=$src/examples/sweep_resonance_linear.toml
  "$hb" sweep "$S" --vary forcing.frequency=3.6e5:4.9e5:66 --measure amplitude -o r.csv --quiet \
    || fail "sweep"
  "$hb" analyze "$S" > a.json || fail "analyze"
  python3 - <<'PY' || exit 1
import csv, json
fp = json.load(open("a.json"))["peak_frequency_Hz"]
rows = list(csv.DictReader(open("r.csv")))
best = max(rows, key=lambda r: float(r["amplitude"]))
f = float(best["forcing.frequency"])
print("sweep peak %.6g Hz, linear peak frequency (3.5) %.6g Hz, relative %.2e" % (f, fp, f / fp - 1))
assert abs(f / fp - 1) < 0.02, "peak off by more than 2 %"
PY
  ;;
plot)
  py=$1
  [ -n "$py" ] || { echo "no matplotlib: skipped"; exit 0; }
  "$hb" sweep "$SCENE" --vary medium.parameters.shear_modulus=1:1e6:3:log \
    --vary forcing.frequency=1e5:1e6:4:log --measure amplitude -o p.csv --plot p.png --quiet || fail "2-D plot"
  "$hb" sweep "$SCENE" --vary forcing.frequency=1e5:1e6:4:log --measure R_max -o q.csv \
    --plot q.png --quiet || fail "1-D plot"
  [ -s p.png ] && [ -s q.png ] || fail "no PNG"
  head -c 8 p.png | od -c | grep -q 'P   N   G' || fail "not a PNG"
  echo "heat map and curve written" ;;
mpi)
  mpiexec=$1 hbmpi=$2
  A=(--vary forcing.frequency=2e5:6e5:7 --vary medium.parameters.shear_modulus=1,1e5
     --measure amplitude --measure R_min --quiet -j 1)
  "$hb" sweep "$SCENE" "${A[@]}" -o serial.csv || fail "serial"
  "$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$hbmpi" sweep "$SCENE" "${A[@]}" -o mpi.csv \
    || fail "mpirun -np 2"
  cmp serial.csv mpi.csv || fail "MPI CSV differs from the serial one"
  ls mpi.csv.partial* 2>/dev/null && fail "journals left"
  # the same for the scalar path (the default takes SIMD lanes where the CPU has them)
  "$hb" sweep "$SCENE" "${A[@]}" --lanes off -o serial_off.csv || fail "serial --lanes off"
  "$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$hbmpi" sweep "$SCENE" "${A[@]}" \
    --lanes off -o mpi_off.csv || fail "mpirun -np 2 --lanes off"
  cmp serial_off.csv mpi_off.csv || fail "MPI CSV differs from the serial one (--lanes off)"
  echo "2-rank MPI sweep: byte-identical to the serial CSV (default and --lanes off)" ;;
mpi_kill) mpi_kill_resume "$1" "$2" ;;
mpi_np) mpi_np_mismatch "$1" "$2" ;;
csv_pandas)
  py=$1
  [ -n "$py" ] && "$py" -c "import pandas" 2>/dev/null || { echo "no Python with pandas: skipped"; exit 77; }
  make_reader_csvs
  "$py" "$src/tests/sweep/check_csv.py" pandas sweep.csv series.csv failed.csv events.csv ;;
csv_matlab)
  make_reader_csvs
  "$1" "$src/tests/sweep/check_csv.py" matlab sweep.csv:medium.model,status,message series.csv: \
    failed.csv: events.csv:kind ;;
figures)
  py=$1
  "$py" "$src/figures/make.py" --hb "$hb" --out "$work/figures" --fig4-grid 10 --fig5-points 40 \
    || fail "figures/make.py"
  for n in 3 4 4_R_max 5 6 7 8 9 10 11; do [ -s "figures/fig$n.png" ] || fail "no fig$n.png"; done
  "$py" - "$work/figures/claims.json" <<'PY' || exit 1
import json, sys
c = json.load(open(sys.argv[1]))
fn0 = c["fig5"]["newtonian"]["f_natural_Hz"]
fn1 = c["fig5"]["neo_hookean"]["f_natural_Hz"]
print("f_n = %.1f kHz (paper 282), %.1f kHz at eta = 100 kPa (paper 425)" % (fn0 / 1e3, fn1 / 1e3))
assert abs(fn0 / 282e3 - 1) < 0.005 and abs(fn1 / 425e3 - 1) < 0.005
for m in ("newtonian", "linear_elastic", "yang_church", "neo_hookean"):
    assert c["fig7_8"][m]["status"] == "ok"
PY
  echo "figures 3-11 regenerated (coarse)" ;;
*) fail "unknown case $case_name" ;;
esac
