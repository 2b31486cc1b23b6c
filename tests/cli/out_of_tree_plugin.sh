#!/usr/bin/env bash
# usage: out_of_tree_plugin.sh BUILD_DIR SOURCE_DIR
# Installs periporo from BUILD_DIR into a temporary prefix, builds the out-of-tree
# material of examples/custom_material against it with find_package(periporo), and
# checks that the installed program loads it: `list` shows it, a scene runs with it,
# and its stress at a point matches the closed form.
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$source/examples/custom_material" -B "$work/plugin" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/plugin" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
export PERIPORO_PLUGIN_PATH="$work/plugin"
exe="$work/prefix/bin/periporo"
listing=$("$exe" list)
grep -q "neo_hookean  (plugin neo_hookean)" <<<"$listing" || { echo "FAIL: list does not show neo_hookean"; exit 1; }
grep -q "drucker_prager  (plugin drucker_prager)" <<<"$listing" || { echo "FAIL: installed plugins missing"; exit 1; }
"$exe" run "$source/examples/custom_material/neo_hookean_block.xml" -o "$work/run" --quiet
test -f "$work/run/snapshots.pvd" || { echo "FAIL: no VTK output"; exit 1; }
"$exe" drive "$source/examples/custom_material/uniaxial_stretch.xml" -o "$work/point.csv" --quiet
# Column 11 is tau_xx; expected mu (1.2^2 - 1) + lambda ln 1.2 with mu = 3e5, lambda = 8e5.
tail -n 1 "$work/point.csv" | awk -F, '{ e = 3e5 * (1.44 - 1) + 8e5 * log(1.2);
  d = $11 - e; if (d < 0) d = -d; if (d > 1e-9 * e) { print "FAIL: tau_xx " $11 " expected " e; exit 1 }
  print "tau_xx " $11 " matches " e }'
echo "out-of-tree plugin: built against the installed package, loaded and verified"
