#!/usr/bin/env bash
# usage: memory_limit.sh EXE SCENE
# Under a 300 MB address-space limit a scene of about 1 GiB is refused before its bonds
# are allocated, with the estimate and the limit, exit 2 (not an uncaught bad_alloc).
# Skipped where the program cannot start under such a limit (AddressSanitizer reserves
# terabytes of address space).
set -u
exe=$1 scene=$2
if ! (ulimit -v 300000 && "$exe" --version > /dev/null 2>&1); then
  echo "skipped: the program does not start under ulimit -v (a sanitizer build?)"
  exit 0
fi
output=$(ulimit -v 300000 && "$exe" check "$scene" 2>&1)
status=$?
echo "$output"
[ "$status" = 2 ] || { echo "FAIL: exit status $status, expected 2"; exit 1; }
grep -Eq "<discretization>: the model needs about [0-9.]+ GiB .* more than the 0.28[0-9]* GiB available to this process" <<<"$output" ||
  { echo "FAIL: no memory estimate in the message"; exit 1; }
echo "memory estimate: refused before allocating"
