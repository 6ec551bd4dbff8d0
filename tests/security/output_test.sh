#!/usr/bin/env bash
# What the tool writes (tests/security/output.cmake): output_test.sh CASE HYPERBUBBLE SOURCE_DIR
# Each case runs an attack next to its benign twin (which must still succeed) and exits non-zero
# on the first failure.  Everything happens in a fresh mktemp -d folder, removed at exit.
set -u
case_name=$1 hb=$2 src=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/hb_sec_output.XXXXXX") || exit 2
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT
cd "$work" || exit 2
fail() { echo "FAIL: $*" >&2; exit 1; }
ok() { echo "ok: $*"; }

cp "$src/examples/fig4_neo_hookean.toml" S.toml
mkdir -p waveforms
cp "$src/examples/table_pulse_neo_hookean.toml" T.toml
cp "$src/examples/waveforms/tensile_pulse.csv" waveforms/
cp S.toml S.orig
cp T.toml T.orig
cp waveforms/tensile_pulse.csv W.orig
SMALL=(--vary forcing.frequency=1e4:3e4:3:log --measure R_max --kernel generic --quiet)

# expect_refusal DESCRIPTION NEEDLE1 NEEDLE2 -- COMMAND...: exit 2, both needles on stderr
expect_refusal() {
  local what=$1 n1=$2 n2=$3
  shift 4
  "$@" >out.txt 2>err.txt
  local rc=$?
  [ "$rc" -eq 2 ] || { cat err.txt >&2; fail "$what: exit $rc, expected 2"; }
  grep -qF -- "$n1" err.txt || { cat err.txt >&2; fail "$what: stderr does not name $n1"; }
  grep -qF -- "$n2" err.txt || { cat err.txt >&2; fail "$what: stderr does not name $n2"; }
  ok "$what refused: $(head -n1 err.txt)"
}

unchanged() { # the inputs are byte-identical to their copies
  cmp -s S.toml S.orig || fail "$1: the scene S.toml was changed"
  cmp -s T.toml T.orig || fail "$1: the scene T.toml was changed"
  cmp -s waveforms/tensile_pulse.csv W.orig || fail "$1: the table CSV was changed"
}

case $case_name in

special) # item 4: -o to a FIFO, a symlink, a device is written through, never replaced
  "$hb" sweep S.toml "${SMALL[@]}" -o ref.csv || fail "benign: sweep -o ref.csv"
  [ -f ref.csv ] && [ ! -L ref.csv ] || fail "benign: ref.csv is not a regular file"
  ok "benign sweep -o ref.csv"
  # a symlink to an existing file: the target gets the CSV, the link stays a link
  echo old >target.csv
  ln -s target.csv link.csv
  "$hb" sweep S.toml "${SMALL[@]}" -o link.csv || fail "sweep -o symlink"
  [ -L link.csv ] || fail "sweep -o link.csv replaced the symlink by a file"
  cmp -s target.csv ref.csv || fail "sweep -o link.csv: the target does not hold the CSV"
  ok "sweep -o symlink wrote through the link"
  # a dangling symlink: its target is created
  ln -s newtarget.csv dangling.csv
  "$hb" sweep S.toml "${SMALL[@]}" -o dangling.csv || fail "sweep -o dangling symlink"
  [ -L dangling.csv ] || fail "sweep -o dangling.csv replaced the symlink"
  cmp -s newtarget.csv ref.csv || fail "sweep -o dangling.csv: its target does not hold the CSV"
  ok "sweep -o dangling symlink created the target"
  # a FIFO: a reader gets the CSV, the FIFO stays a FIFO
  mkfifo fifo.csv
  timeout 60 cat fifo.csv >got.csv &
  pids+=($!)
  reader=$!
  timeout 60 "$hb" sweep S.toml "${SMALL[@]}" -o fifo.csv
  rc=$?
  [ -p fifo.csv ] || fail "sweep -o fifo.csv replaced the FIFO (exit $rc)"
  [ "$rc" -eq 0 ] || fail "sweep -o fifo.csv: exit $rc"
  wait "$reader"
  cmp -s got.csv ref.csv || fail "sweep -o fifo.csv: the reader did not get the CSV"
  ok "sweep -o FIFO wrote into the FIFO"
  # run's outputs follow the same rule
  "$hb" run S.toml -o series.csv --summary sum.json >/dev/null || fail "benign: run -o series.csv"
  echo old >t2.json
  ln -s t2.json l2.json
  "$hb" run S.toml --summary l2.json || fail "run --summary symlink"
  [ -L l2.json ] && cmp -s t2.json sum.json || fail "run --summary symlink: not written through"
  mkfifo fifo2.csv
  timeout 60 cat fifo2.csv >got2.csv &
  pids+=($!)
  reader=$!
  timeout 60 "$hb" run S.toml -o fifo2.csv >/dev/null || fail "run -o fifo2.csv"
  wait "$reader"
  [ -p fifo2.csv ] && cmp -s got2.csv series.csv || fail "run -o FIFO: not written through"
  ok "run -o / --summary through a symlink and a FIFO"
  # a character device (a private copy of /dev/null, root only): stays a device
  if mknod null c 1 3 2>/dev/null; then
    "$hb" sweep S.toml "${SMALL[@]}" -o null || fail "sweep -o (char device /dev/null copy)"
    [ -c null ] || fail "sweep -o null replaced the character device"
    "$hb" run S.toml -o null --summary null2 >/dev/null || true
    [ -c null ] || fail "run -o null replaced the character device"
    ok "sweep/run -o character device written in place"
  else
    echo "skip: mknod not permitted (not root)"
  fi
  # a directory: refused, left alone
  mkdir outdir
  expect_refusal "sweep -o DIRECTORY" outdir "directory" -- "$hb" sweep S.toml "${SMALL[@]}" -o outdir
  [ -d outdir ] || fail "the directory is gone"
  ;;

same_file) # item 5: no output may be an input
  expect_refusal "run S.toml -o S.toml" S.toml "same file" -- "$hb" run S.toml -o S.toml
  unchanged "run -o"
  expect_refusal "run S.toml --summary S.toml" S.toml "same file" -- "$hb" run S.toml --summary S.toml
  unchanged "run --summary"
  expect_refusal "run S.toml --profiles S.toml" S.toml "same file" -- \
    "$hb" run S.toml --set profiles.times=[1e-6] --profiles S.toml
  unchanged "run --profiles"
  expect_refusal "run S.toml --events ./S.toml" ./S.toml "S.toml" -- "$hb" run S.toml --events ./S.toml
  unchanged "run --events"
  ln -s S.toml alias.csv
  expect_refusal "run S.toml -o alias (symlink to the scene)" alias.csv S.toml -- \
    "$hb" run S.toml -o alias.csv
  unchanged "run -o alias"
  ln S.toml hard.csv
  expect_refusal "run S.toml -o hard link of the scene" hard.csv S.toml -- "$hb" run S.toml -o hard.csv
  rm hard.csv
  unchanged "run -o hardlink"
  expect_refusal "run T.toml -o its table CSV" waveforms/tensile_pulse.csv T.toml -- \
    "$hb" run T.toml -o waveforms/tensile_pulse.csv
  unchanged "run -o table"
  expect_refusal "run T.toml --summary its table CSV" tensile_pulse.csv "same file" -- \
    "$hb" run T.toml --summary "$work/waveforms/tensile_pulse.csv"
  unchanged "run --summary table"
  expect_refusal "sweep S.toml -o S.toml" S.toml "same file" -- "$hb" sweep S.toml "${SMALL[@]}" -o S.toml
  unchanged "sweep -o"
  expect_refusal "sweep T.toml -o its table CSV" tensile_pulse.csv "same file" -- \
    "$hb" sweep T.toml --vary forcing.ambient_pressure=1e5,2e5 --measure R_max --kernel generic \
    --quiet -o waveforms/tensile_pulse.csv
  unchanged "sweep -o table"
  # the journal (OUT.partial) must not be the scene either
  cp S.toml M.csv.partial
  cp S.toml M.orig
  expect_refusal "sweep M.csv.partial -o M.csv (journal = scene)" M.csv.partial "same file" -- \
    "$hb" sweep M.csv.partial "${SMALL[@]}" -o M.csv
  cmp -s M.csv.partial M.orig || fail "sweep: the journal overwrote the scene"
  [ -e M.csv ] && fail "sweep wrote M.csv although it refused"
  # a scene whose name has a plot extension
  cp S.toml R.svg
  expect_refusal "sweep R.svg --plot R.svg" R.svg "same file" -- \
    "$hb" sweep R.svg "${SMALL[@]}" -o map.csv --plot R.svg
  cmp -s R.svg S.orig || fail "sweep --plot overwrote the scene"
  expect_refusal "run R.svg --plot R.svg" R.svg "same file" -- "$hb" run R.svg --plot R.svg
  cmp -s R.svg S.orig || fail "run --plot overwrote the scene"
  ln -s waveforms/tensile_pulse.csv tab.png
  expect_refusal "run T.toml --plot LINK to its table" tab.png "same file" -- \
    "$hb" run T.toml --plot tab.png
  unchanged "run --plot"
  # two outputs on one file
  expect_refusal "run -o x.csv --events x.csv" x.csv "same file" -- \
    "$hb" run S.toml -o x.csv --events x.csv
  if "$hb" compile --help >/dev/null 2>&1; then
    expect_refusal "compile S.toml -o S.toml" S.toml "same file" -- "$hb" compile S.toml -o S.toml
    unchanged "compile -o"
    # compile writes NAME.c and NAME.scene.json beside NAME: neither may be the scene
    cp S.toml P.c
    cp S.toml P.orig
    expect_refusal "compile P.c -o P (NAME.c = scene)" P.c "same file" -- "$hb" compile P.c -o P
    cmp -s P.c P.orig || fail "compile: NAME.c overwrote the scene"
    cp S.toml Q.scene.json
    cp S.toml Q.orig
    expect_refusal "compile Q.scene.json -o Q (NAME.scene.json = scene)" Q.scene.json "same file" -- \
      "$hb" compile Q.scene.json -o Q
    cmp -s Q.scene.json Q.orig || fail "compile: NAME.scene.json overwrote the scene"
    expect_refusal "compile S.toml --emit-c S.toml" S.toml "same file" -- \
      "$hb" compile S.toml --emit-c S.toml
    expect_refusal "compile T.toml --emit-json table" tensile_pulse.csv "same file" -- \
      "$hb" compile T.toml --emit-json waveforms/tensile_pulse.csv
    unchanged "compile --emit-*"
    "$hb" compile S.toml --emit-json ok.scene.json || fail "benign: compile --emit-json"
    ok "benign compile --emit-json ok.scene.json"
  fi
  # benign twins: ordinary outputs next to the scene
  "$hb" run S.toml -o series.csv --summary sum.json --events ev.csv || fail "benign run"
  [ -s series.csv ] && [ -s sum.json ] && [ -s ev.csv ] || fail "benign run: outputs missing"
  "$hb" run T.toml -o waveforms/series.csv >/dev/null || fail "benign run with a table"
  "$hb" sweep S.toml "${SMALL[@]}" -o map.csv || fail "benign sweep"
  unchanged "benign runs"
  ok "benign run/sweep outputs"
  ;;

write_fail) # item 6: a failed write is reported, exit non-zero, no partial file
  [ -w /dev/full ] || { echo "skip: no writable /dev/full"; exit 0; }
  for cmd in "run S.toml" "analyze S.toml" "models" "models --json" \
    "elastic neo_hookean --stretch 0.5" "run --help"; do
    # shellcheck disable=SC2086
    "$hb" $cmd >/dev/full 2>err.txt
    rc=$?
    [ "$rc" -ne 0 ] || fail "'$cmd > /dev/full' exited 0"
    grep -q "hyperbubble: cannot write standard output: No space left on device" err.txt ||
      { cat err.txt >&2; fail "'$cmd > /dev/full': no 'cannot write standard output' on stderr"; }
    # shellcheck disable=SC2086
    "$hb" $cmd >stdout.txt 2>/dev/null
    [ -s stdout.txt ] || fail "benign: '$cmd' > file wrote nothing"
    ok "'$cmd > /dev/full': exit $rc, $(head -n1 err.txt)"
  done
  "$hb" run S.toml --summary /dev/full 2>err.txt
  rc=$?
  [ "$rc" -eq 2 ] || fail "run --summary /dev/full: exit $rc, expected 2"
  grep -q "hyperbubble: cannot write /dev/full: No space left on device" err.txt ||
    { cat err.txt >&2; fail "run --summary /dev/full: no message"; }
  ok "run --summary /dev/full: $(cat err.txt)"
  "$hb" run S.toml -o /dev/full >/dev/null 2>err.txt
  rc=$?
  [ "$rc" -eq 2 ] && grep -q "cannot write /dev/full" err.txt || fail "run -o /dev/full: exit $rc"
  ok "run -o /dev/full: $(cat err.txt)"
  ln -s /dev/full full.csv
  "$hb" sweep S.toml "${SMALL[@]}" -o full.csv 2>err.txt
  rc=$?
  [ "$rc" -eq 2 ] && grep -q "cannot write full.csv: No space left on device" err.txt ||
    { cat err.txt >&2; fail "sweep -o full.csv (-> /dev/full): exit $rc"; }
  [ -L full.csv ] || fail "sweep -o replaced the symlink to /dev/full"
  ok "sweep -o to /dev/full through a link: $(head -n1 err.txt)"
  rm -f full.csv full.csv.partial
  # a write that fails half-way (file size limit): no truncated CSV, an old file is kept
  echo old >series.csv
  echo old >sum.json
  (trap '' XFSZ; ulimit -f 4; exec "$hb" run S.toml -o series.csv --summary sum.json) 2>err.txt
  rc=$?
  [ "$rc" -eq 2 ] || { cat err.txt >&2; fail "run -o with a full disk: exit $rc, expected 2"; }
  grep -q "cannot write series.csv: File too large" err.txt ||
    { cat err.txt >&2; fail "run -o with a full disk: no message"; }
  [ "$(cat series.csv)" = old ] || fail "run -o with a full disk left a partial series.csv"
  ls -a | grep -v -e '^\.*$' -e '\.orig$' | grep -q -e tmp -e '^\.' && fail "a temporary was left: $(ls -a)"
  ok "run -o, failing half-way: old file kept, $(head -n1 err.txt)"
  rm -f series.csv
  (trap '' XFSZ; ulimit -f 4; exec "$hb" run S.toml -o series.csv) >/dev/null 2>err.txt
  [ -e series.csv ] && fail "run -o with a full disk left a partial new file"
  "$hb" run S.toml -o series.csv --summary sum.json || fail "benign: run -o series.csv"
  [ -s series.csv ] && grep -q '"status": "ok"' sum.json || fail "benign run: outputs"
  ok "benign run -o series.csv --summary sum.json"
  ;;

compiled) # item 6 for a solver built by `hyperbubble compile`: the same checks
  [ -w /dev/full ] || { echo "skip: no writable /dev/full"; exit 0; }
  "$hb" compile --help >/dev/null 2>&1 || { echo "skip: no compile command"; exit 0; }
  export HB_KERNEL_CACHE=$work/cache
  "$hb" compile S.toml -o solver 2>err.txt || { cat err.txt >&2; fail "benign: compile S.toml -o solver"; }
  ./solver >sum.json || fail "benign: ./solver > sum.json"
  grep -q '"status": "ok"' sum.json || fail "benign: ./solver wrote no summary"
  ./solver --summary s2.json && [ -s s2.json ] || fail "benign: ./solver --summary s2.json"
  ok "benign compiled solver: summary to stdout and to --summary"
  ./solver >/dev/full 2>err.txt
  rc=$?
  [ "$rc" -eq 2 ] && grep -q "cannot write standard output: No space left on device" err.txt ||
    { cat err.txt >&2; fail "./solver > /dev/full: exit $rc"; }
  ok "./solver > /dev/full: $(cat err.txt)"
  ./solver --summary /dev/full 2>err.txt
  rc=$?
  [ "$rc" -eq 2 ] && grep -q "cannot write /dev/full: No space left on device" err.txt ||
    { cat err.txt >&2; fail "./solver --summary /dev/full: exit $rc"; }
  ok "./solver --summary /dev/full: $(cat err.txt)"
  # integer options are whole numbers in their range (atoi read "7x" as 7 and "-1" as -1)
  for bad in "--threads 0" "--threads 7x" "--probe -1" "--repeat 1e9" "--time-rhs abc"; do
    # shellcheck disable=SC2086
    ./solver $bad >out.txt 2>err.txt
    rc=$?
    [ "$rc" -eq 2 ] && grep -q "needs an integer in" err.txt && [ ! -s out.txt ] ||
      { cat err.txt >&2; fail "./solver $bad: exit $rc"; }
  done
  ./solver --repeat 2 >sum3.json && grep -q '"status": "ok"' sum3.json || fail "benign: ./solver --repeat 2"
  ok "compiled solver: bad integer options refused, --repeat 2 accepted"
  ;;

plot) # item 7: --plot writes exactly the path given, or fails
  "$hb" run S.toml --plot ok.png >/dev/null 2>err.txt || { cat err.txt >&2; fail "benign: run --plot ok.png"; }
  [ "$(head -c 4 ok.png | tail -c 3)" = PNG ] || fail "benign: ok.png is not a PNG"
  "$hb" run S.toml --plot ok.pdf >/dev/null || fail "benign: run --plot ok.pdf"
  [ "$(head -c 4 ok.pdf)" = "%PDF" ] || fail "benign: ok.pdf is not a PDF"
  "$hb" sweep S.toml "${SMALL[@]}" -o map.csv --plot map.png || fail "benign: sweep --plot map.png"
  [ "$(head -c 4 map.png | tail -c 3)" = PNG ] || fail "benign: map.png is not a PNG"
  ok "benign --plot ok.png, ok.pdf, sweep map.png"
  mkdir pdir
  expect_refusal "run --plot DIRECTORY" pdir "directory" -- "$hb" run S.toml --plot pdir
  [ -e pdir.png ] && fail "run --plot pdir wrote pdir.png"
  expect_refusal "run --plot NOEXT" noext ".png" -- "$hb" run S.toml --plot noext
  [ -e noext.png ] || [ -e noext ] && fail "run --plot noext wrote a file"
  expect_refusal "sweep --plot NOEXT" noext ".png" -- "$hb" sweep S.toml "${SMALL[@]}" -o m2.csv --plot noext
  [ -e noext.png ] || [ -e noext ] && fail "sweep --plot noext wrote a file"
  expect_refusal "sweep --plot DIRECTORY" pdir "directory" -- \
    "$hb" sweep S.toml "${SMALL[@]}" -o m3.csv --plot pdir
  [ -e pdir.png ] && fail "sweep --plot pdir wrote pdir.png"
  ls | grep -q -e 'events' -e 'series' -e tmp && fail "a temporary was left: $(ls)"
  if [ -w /dev/full ]; then
    existed=0
    [ -e /dev/full.png ] && existed=1
    "$hb" run S.toml --plot /dev/full >/dev/null 2>err.txt
    rc=$?
    [ -e /dev/full.png ] && [ "$existed" = 0 ] && { rm -f /dev/full.png; fail "run --plot /dev/full wrote /dev/full.png"; }
    [ "$rc" -eq 2 ] || fail "run --plot /dev/full: exit $rc"
    ok "run --plot /dev/full refused: $(head -n1 err.txt)"
    ln -s /dev/full full.png
    "$hb" run S.toml --plot full.png >/dev/null 2>err.txt
    rc=$?
    [ "$rc" -eq 2 ] && grep -q "cannot write full.png: No space left on device" err.txt ||
      { cat err.txt >&2; fail "run --plot full.png (-> /dev/full): exit $rc"; }
    [ -L full.png ] || fail "run --plot replaced the symlink to /dev/full"
    ok "run --plot to /dev/full through a .png link: $(head -n1 err.txt)"
  fi
  ;;

journal) # item 8: --resume recomputes journal rows that are corrupt, never merges them
  SLOW=(--vary forcing.frequency=1e4:3e4:40:log --vary medium.parameters.shear_modulus=1,10,1e3,1e4,1e5
    --measure amplitude --measure R_max -j 1 --quiet --kernel generic)
  "$hb" sweep S.toml "${SLOW[@]}" -o ref.csv || fail "uninterrupted sweep"
  interrupt() { # leave map.csv.partial with at least 8 rows
    rm -f map.csv map.csv.partial
    "$hb" sweep S.toml "${SLOW[@]}" -o map.csv &
    local pid=$!
    for _ in $(seq 1 1200); do
      n=$(cat map.csv.partial 2>/dev/null | grep -c '')
      [ "$n" -ge 9 ] && break
      sleep 0.05
    done
    kill -INT "$pid"
    wait "$pid"
    local rc=$?
    [ "$rc" -eq 130 ] || fail "interrupted sweep: exit $rc, expected 130"
    [ -e map.csv ] && fail "the interrupted sweep wrote map.csv"
    cp map.csv.partial journal.orig
  }
  # benign twin: a clean resume merges the journal, says nothing about corruption
  interrupt
  "$hb" sweep S.toml "${SLOW[@]}" -o map.csv --resume 2>err.txt || fail "clean resume"
  cmp -s ref.csv map.csv || fail "clean resume: CSV differs from the uninterrupted one"
  grep -qi "corrupt\|recomput" err.txt && { cat err.txt >&2; fail "clean resume reported corruption"; }
  ok "clean resume: byte-identical"
  # edit_row N SED: apply SED to the journal row of index N (keeping the line otherwise)
  edit_row() { sed -i -E "/^$1,/ $2" map.csv.partial; }
  attack() { # DESCRIPTION: resume after the edits made, the CSV must equal the reference
    "$hb" sweep S.toml "${SLOW[@]}" -o map.csv --resume 2>err.txt
    local rc=$?
    [ "$rc" -eq 0 ] || { cat err.txt >&2; fail "$1: resume exit $rc"; }
    cmp -s ref.csv map.csv || { diff ref.csv map.csv | head -5 >&2; fail "$1: the edited row reached the CSV"; }
    grep -q "recomputed" err.txt || { cat err.txt >&2; fail "$1: no note on stderr"; }
    ok "$1: recomputed ($(grep recomputed err.txt | head -n1))"
  }
  interrupt
  # an edited measured value (R_max of point 2: its 4th field)
  edit_row 2 's/^([^,]*,[^,]*,[^,]*,[^,]*,)[0-9]/\19/'
  attack "edited value"
  interrupt
  # an axis value that is not on the grid (point 1's frequency)
  edit_row 1 's/^([^,]*,)[0-9]/\19/'
  attack "axis value off the grid"
  interrupt
  # a duplicate index with another value, before the genuine row
  line=$(grep -m1 '^3,' map.csv.partial | sed -E 's/^([^,]*,[^,]*,[^,]*,[^,]*,)[0-9]/\17/')
  sed -i "1a $line" map.csv.partial
  attack "duplicate index"
  interrupt
  # an index out of range and a row from another point renumbered
  line=$(grep -m1 '^4,' map.csv.partial | sed -E 's/^4,/5,/')
  edit_row 5 d
  sed -i "1a $line" map.csv.partial
  attack "renumbered row"
  # a journal of format 1 (no checksums, as older versions wrote): recomputed, with a note
  interrupt
  sed -i -E '1s/journal 2/journal 1/; 2,$ s/\t[0-9a-f]{16}$//' map.csv.partial
  edit_row 2 's/^([^,]*,[^,]*,[^,]*,[^,]*,)[0-9]/\19/'
  "$hb" sweep S.toml "${SLOW[@]}" -o map.csv --resume 2>err.txt || { cat err.txt >&2; fail "old journal: resume"; }
  cmp -s ref.csv map.csv || fail "old journal: its edited row reached the CSV"
  grep -q "older hyperbubble" err.txt || { cat err.txt >&2; fail "old journal: no note"; }
  ok "journal of format 1: $(grep older err.txt)"
  ;;

*)
  fail "unknown case $case_name"
  ;;
esac
echo "PASS $case_name"
