#!/usr/bin/env bash
# usage: output_failures.sh EXE SOURCE_DIR
# What happens to the files of a run when writing fails or the run is cut short:
# 1. A full disk (a 300 kB tmpfs; needs root, else this part is skipped): exit 1 with one
#    "No space left on device" line naming the file, the .pvd still a whole collection
#    listing only whole pieces.
# 2. A restart whose .pvd was lost numbers its new pieces after the existing ones: no
#    snapshot of the run before the checkpoint is overwritten.
# 3. A CSV cut in the middle of a row and stripped of its header by a crash: the restart
#    restores the header and drops the broken row, every row then has the header's fields.
# 4. SIGHUP stops a run like SIGTERM (exit 129, checkpoint written, restartable); a signal
#    during a stage says that no checkpoint exists.
# 5. One run per folder: --overwrite or --restart on a folder that a running run holds is
#    refused; a restart into a folder that is not its run's is refused; --overwrite removes
#    the earlier run's files and keeps a file of the user's.
set -u
exe=$1 src=$2
work=$(mktemp -d)
cleanup() { mountpoint -q "$work/full" 2>/dev/null && umount "$work/full"; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
scene=$src/tests/cli/scenes/restartable.xml

# 1. Disk full.
mkdir -p "$work/full"
if [ "$(id -u)" = 0 ] && mount -t tmpfs -o size=300k tmpfs "$work/full" 2>/dev/null; then
  output=$("$exe" run "$src/examples/tutorial/compression_block.xml" -o "$work/full/run" --quiet 2>&1)
  status=$?
  echo "$output"
  [ "$status" = 1 ] || fail "a full disk gave exit status $status, expected 1"
  grep -Eq "could not write .*: No space left on device" <<<"$output" || fail "no clear disk-full message"
  [ "$(wc -l <<<"$output")" -le 2 ] || fail "more than the one message line: $output"
  pvd=$work/full/run/snapshots.pvd
  tail -n 1 "$pvd" | grep -q "</VTKFile>" || fail "the collection was left incomplete"
  for f in $(grep -o 'file="[^"]*"' "$pvd" | cut -d'"' -f2); do
    tail -c 20 "$work/full/run/$f" | grep -q "</VTKFile>" || fail "the collection lists a cut-short piece $f"
  done
  echo "disk full: exit 1, one line, the collection whole"
  umount "$work/full"
else
  echo "disk full: skipped (needs root to mount a small tmpfs)"
fi

# 2. A lost collection, then a restart.
PERIPORO_TEST_STOP_AFTER_STEPS=200 "$exe" run "$scene" -o "$work/B" --quiet
[ $? = 143 ] || fail "the interruption of B"
mkdir "$work/before" && cp "$work/B/snapshots/"* "$work/before/"
: > "$work/B/snapshots.pvd"
"$exe" run "$scene" --restart "$work/B/checkpoint.h5" --quiet || fail "restart with a lost collection"
for f in "$work/before/"*; do
  cmp -s "$f" "$work/B/snapshots/$(basename "$f")" || fail "the restart overwrote $(basename "$f")"
done
[ "$(ls "$work/B/snapshots" | wc -l)" -gt "$(ls "$work/before" | wc -l)" ] || fail "the restart wrote no new piece"
echo "lost collection: the $(ls "$work/before" | wc -l) earlier pieces kept, new ones numbered after them"

# 3. A crash that cut a CSV mid-row and lost its header.
PERIPORO_TEST_STOP_AFTER_STEPS=200 "$exe" run "$scene" -o "$work/C" --quiet
[ $? = 143 ] || fail "the interruption of C"
csv=$work/C/energy.csv
header=$(head -n 1 "$csv")
tail -n +2 "$csv" | head -c -40 > "$work/cut.csv" && mv "$work/cut.csv" "$csv"  # no header, last row cut
"$exe" run "$scene" --restart "$work/C/checkpoint.h5" --quiet || fail "restart with a cut CSV"
[ "$(head -n 1 "$csv")" = "$header" ] || fail "the header was not restored"
[ "$(grep -c "^step," "$csv")" = 1 ] || fail "the header appears more than once"
fields=$(awk -F, 'NR == 1 { n = NF; next } NF != n { bad++ } END { print bad + 0 }' "$csv")
[ "$fields" = 0 ] || fail "$fields rows of $csv do not have the header's fields"
echo "cut CSV: header restored, broken row dropped"

# 4. SIGHUP, and a signal during a stage.
PERIPORO_TEST_STOP_AFTER_STEPS=100 PERIPORO_TEST_STOP_SIGNAL=1 "$exe" run "$scene" -o "$work/D" --quiet
status=$?
[ "$status" = 129 ] || fail "SIGHUP gave exit status $status, expected 129"
[ -f "$work/D/checkpoint.h5" ] || fail "no checkpoint after SIGHUP"
"$exe" run "$scene" --restart "$work/D/checkpoint.h5" --quiet || fail "restart after SIGHUP"
echo "SIGHUP: exit 129, checkpoint, restart"
output=$(PERIPORO_TEST_STOP_AFTER_STEPS=stage:10 "$exe" run "$src/tests/cli/scenes/staged.xml" -o "$work/E" --quiet 2>&1)
[ $? = 143 ] || fail "a signal during a stage: exit status"
grep -q "during stage 'settle'.*no checkpoint is written" <<<"$output" || fail "unclear message: $output"
[ ! -e "$work/E/checkpoint.h5" ] || fail "a checkpoint during a stage"
echo "signal during a stage: says that no checkpoint exists"
# 5. The folder lock.
tutorial=$src/examples/tutorial/compression_block.xml
"$exe" run "$tutorial" -o "$work/G" --quiet --set integrator.end_time=20 &
pid=$!
for _ in $(seq 200); do [ -f "$work/G/.periporo.lock" ] && break; sleep 0.05; done
output=$("$exe" run "$tutorial" -o "$work/G" --overwrite --set integrator.end_time=0.01 2>&1)
status=$?
kill -TERM $pid; wait $pid
[ "$status" = 2 ] || fail "--overwrite of a folder in use gave exit status $status, expected 2"
grep -q "is in use by another periporo run (process $pid)" <<<"$output" || fail "unclear message: $output"
[ -f "$work/G/checkpoint.h5" ] || fail "the running run lost its folder"
output=$("$exe" run "$tutorial" --set integrator.end_time=20 --restart "$work/G/checkpoint.h5" -o "$work/elsewhere" 2>&1)
[ $? = 2 ] || fail "a restart into another folder was not refused"
grep -q "is not the folder of the checkpoint's run" <<<"$output" || fail "unclear message: $output"
[ ! -e "$work/elsewhere" ] || fail "the refused restart created a folder"
echo "notes" > "$work/G/my_notes.txt"
output=$("$exe" run "$tutorial" -o "$work/G" --overwrite --quiet --set integrator.end_time=0.01 2>&1) ||
  fail "--overwrite of a finished run: $output"
[ -f "$work/G/my_notes.txt" ] || fail "--overwrite removed a file that no run wrote"
grep -q "kept 1 file(s) that no run wrote in .*: my_notes.txt" <<<"$output" || fail "no note of the kept file: $output"
[ ! -e "$work/G/checkpoint.h5" ] || fail "--overwrite left the earlier run's checkpoint"
echo "folder lock: a running run's folder refused, a foreign folder refused, a user's file kept"
echo "output failures: ok"
