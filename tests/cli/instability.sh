#!/usr/bin/env bash
# usage: instability.sh EXE SOURCE_DIR
# Each kind of instability is triggered on purpose; each must stop the run with exit 1, a
# message naming step, time, point and quantity, and the last good state written (a VTK
# snapshot at the last good time and a checkpoint that a restart accepts).
set -u
exe=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
tutorial=$src/examples/tutorial/compression_block.xml

expect_unstable() {  # NAME PATTERN SCENE ARGS...
  local name=$1 pattern=$2 scene=$3
  shift 3
  local out=$work/$name
  local output
  output=$("$exe" run "$scene" -o "$out" --quiet "$@" 2>&1)
  local status=$?
  echo "$output"
  [ "$status" = 1 ] || fail "$name: exit status $status, expected 1"
  grep -Eq "$pattern" <<<"$output" || fail "$name: message does not match '$pattern'"
  grep -Eq "during step [0-9]+ \(from t = .* s\): point [0-9]+ at reference \(" <<<"$output" ||
    fail "$name: the message does not name step, time, point and position"
  local t
  t=$(grep -Eo "last good state \(step [0-9]+, t = [^ ]+ s\)" <<<"$output" | sed -E 's/.*t = ([^ ]+) s\)/\1/')
  [ -n "$t" ] || fail "$name: no last good state reported"
  [ -f "$out/checkpoint.h5" ] || fail "$name: no checkpoint of the last good state"
  # The message prints t to 6 digits; the collection holds it to 17.
  local last
  last=$(grep -Eo 'timestep="[^"]+"' "$out/snapshots.pvd" | tail -n 1 | sed -E 's/timestep="([^"]+)"/\1/')
  awk -v a="$last" -v b="$t" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-5 * (b > 0 ? b : 1)) }' ||
    fail "$name: the last VTK snapshot (t = $last) is not the last good state at t = $t"
  echo "$name: stopped with its last good state (t = $t s)"
}

expect_unstable inverted "J = det F = .*must be positive and finite" "$tutorial" --set integrator.time_step=0.004
expect_unstable too_fast "moves at .* m/s, above the bound max_speed = 0.01" "$tutorial" --set integrator.max_speed=0.01
expect_unstable non_finite "non-finite velocity or acceleration" "$src/tests/cli/scenes/nonfinite.xml"
expect_unstable deformation_bound "has J = 0.99.* outside \\[0.999.*, 1.001\\] \\(deformation_bound of the integrator\\)" "$tutorial" --set integrator.deformation_bound=1.001
expect_unstable energy_overflow "(kinetic energy is not finite|must be positive and finite)" "$src/tests/cli/scenes/nonfinite.xml" --set "boundary_conditions/boundary[body_force].acceleration=0 -1e300"
