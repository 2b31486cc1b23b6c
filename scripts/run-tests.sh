#!/usr/bin/env bash
# Quick start, part 2: installs what is missing, builds, and runs the test suite (ctest).
# Extra arguments go to ctest, e.g. -L verification.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install-dependencies.sh"
bash "$root/scripts/build.sh"
cd "${PERIPORO_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "$(nproc)" "$@"
