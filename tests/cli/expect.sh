#!/usr/bin/env bash
# usage: expect.sh EXE CODE REGEX -- ARGS...
# Runs EXE ARGS, checks the exit code and that the output matches REGEX (extended).
# @OUT@ in ARGS becomes a fresh output folder that must stay absent when CODE is 2;
# @FULL@ becomes a folder that already holds a file (which must survive);
# @EMPTY@ becomes an empty argument (CMake drops ""); "@DIFF@ FILE" compares `EXE list --markdown` with FILE.
set -u
exe=$1 code=$2 regex=$3
shift 4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=()
for a in "$@"; do
  case $a in
    @OUT@) args+=("$work/out") ;;
    @EMPTY@) args+=("") ;;
    @FULL@) mkdir -p "$work/full" && echo earlier > "$work/full/keep.txt" && args+=("$work/full") ;;
    *) args+=("$a") ;;
  esac
done
if [ "${args[0]}" = "@DIFF@" ]; then
  "$exe" list --markdown > "$work/reference.md" || exit 1
  diff -u "${args[1]}" "$work/reference.md" || { echo "docs/xml-reference.md is stale: regenerate with 'periporo list --markdown > docs/xml-reference.md'"; exit 1; }
  exit 0
fi
output=$("$exe" "${args[@]}" 2>&1)
status=$?
echo "$output"
if [ "$status" != "$code" ]; then echo "FAIL: exit code $status, expected $code"; exit 1; fi
if ! grep -Eq -- "$regex" <<<"$output"; then echo "FAIL: output does not match: $regex"; exit 1; fi
if [ "$code" = 2 ] && [ -e "$work/out" ]; then echo "FAIL: bad input created the output folder"; exit 1; fi
if [ -d "$work/full" ] && [ "$(ls "$work/full")" != "keep.txt" ]; then echo "FAIL: the earlier run's folder was changed"; exit 1; fi
exit 0
