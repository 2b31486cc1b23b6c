#!/usr/bin/env bash
# Quick start, part 1: installs what is missing, builds, runs the tutorial scene
# (an elastic block squeezed between two platens) and plots its loading curve and
# energy balance. Results: results/compression_block/ (VTK series snapshots.pvd for
# ParaView, CSV histories, PNG plots).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install-dependencies.sh"
bash "$root/scripts/build.sh"
out=$root/results/compression_block
"$root/build/bin/periporo" run "$root/examples/tutorial/compression_block.xml" -o "$out" --overwrite
# Debian's interpreter, where python3-matplotlib is installed (not a pyenv/venv python).
/usr/bin/python3 "$root/scripts/plot_histories.py" "$out"
echo "results in $out: open snapshots.pvd in ParaView; plots: $out/*.png"
