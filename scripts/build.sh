#!/usr/bin/env bash
# Configures and builds periporo (Release, -O3) in build/; the program is build/bin/periporo.
# Extra arguments go to the CMake configure step, e.g. -DPERIPORO_NATIVE=ON.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${PERIPORO_BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" > "$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j "$(nproc)"
