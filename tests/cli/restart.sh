#!/usr/bin/env bash
# usage: restart.sh EXE SCENE
# 1. An uninterrupted run (A).
# 2. The same run stopped by SIGTERM after step 37 (exit 143, checkpoint written), then
#    restarted: every output file and the final state are bitwise those of A.
# 3. A restart whose next checkpoint is killed (SIGKILL) between writing and renaming:
#    the previous checkpoint stays readable and a second restart still reproduces A.
# 4. A restart with a changed scene is refused (exit 2).
set -u
exe=$1 scene=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
same_outputs() {  # compare every file of two run folders except run_info.txt and checkpoints
  (cd "$1" && find . -type f ! -name 'run_info.txt' ! -name 'checkpoint.h5*' | sort) > "$work/list1"
  (cd "$2" && find . -type f ! -name 'run_info.txt' ! -name 'checkpoint.h5*' | sort) > "$work/list2"
  diff -q "$work/list1" "$work/list2" > /dev/null || { diff "$work/list1" "$work/list2"; fail "$2 has other files than $1"; }
  while read -r f; do cmp -s "$1/$f" "$2/$f" || fail "$f differs between $1 and $2"; done < "$work/list1"
}

"$exe" run "$scene" -o "$work/A" --quiet || fail "uninterrupted run"

PERIPORO_TEST_STOP_AFTER_STEPS=37 "$exe" run "$scene" -o "$work/B" --quiet
status=$?
[ "$status" = 143 ] || fail "SIGTERM gave exit status $status, expected 143"
[ -f "$work/B/checkpoint.h5" ] || fail "no checkpoint after SIGTERM"
"$exe" run "$scene" --restart "$work/B/checkpoint.h5" --quiet || fail "restart after SIGTERM"
same_outputs "$work/A" "$work/B"
echo "SIGTERM at step 37 and restart: outputs bitwise identical to the uninterrupted run"
# The restart's summary counts (and times per bond) the steps it took, not the run's.
all=$(sed -nE 's/^done +([0-9]+) steps.*/\1/p' "$work/A/run_info.txt")
resumed=$(sed -nE 's/^done +([0-9]+) steps.*restarted at step 37$/\1/p' "$work/B/run_info.txt")
[ -n "$all" ] && [ "$resumed" = $((all - 37)) ] || fail "the restart's summary: '$resumed' steps, expected $all - 37"

PERIPORO_TEST_STOP_AFTER_STEPS=20 "$exe" run "$scene" -o "$work/C" --quiet
[ $? = 143 ] || fail "first interruption of C"
cp "$work/C/checkpoint.h5" "$work/first.h5"
PERIPORO_TEST_STOP_AFTER_STEPS=60 PERIPORO_TEST_KILL_BEFORE_RENAME=1 "$exe" run "$scene" --restart "$work/C/checkpoint.h5" --quiet
status=$?
[ "$status" = 137 ] || fail "the crash during the checkpoint write gave status $status, expected 137 (SIGKILL)"
[ -f "$work/C/checkpoint.h5.tmp" ] || fail "no half-written checkpoint left by the crash"
cmp -s "$work/first.h5" "$work/C/checkpoint.h5" || fail "the crash changed the previous checkpoint"
"$exe" run "$scene" --restart "$work/C/checkpoint.h5" --quiet || fail "restart after the crash"
same_outputs "$work/A" "$work/C"
echo "SIGKILL between checkpoint write and rename: previous checkpoint intact, restart bitwise identical"

output=$("$exe" run "$scene" --restart "$work/C/checkpoint.h5" --set integrator.end_time=0.4 2>&1)
[ $? = 2 ] || fail "restart with a changed scene was not refused"
grep -q "belongs to a different scene" <<<"$output" || fail "unclear message: $output"
echo "restart with a changed scene refused"
