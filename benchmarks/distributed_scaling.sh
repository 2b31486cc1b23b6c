#!/usr/bin/env bash
# Strong scaling of a distributed run (docs/parallel.md, "Speed"): runs SCENE as ranks x
# threads for each combination given, REPEATS times each, alternating, and prints the
# main run's wall time (the `done` line: after the set-up), the time per bond per step
# and the halo bytes per step of the busiest rank.
# usage: benchmarks/distributed_scaling.sh SCENE REPEATS COMBINATION... (e.g. 1x2 2x1 1x1)
# Needs a build with MPI (build/bin/periporo) and mpirun.
set -eu
scene=$1 repeats=$2
shift 2
exe=${PERIPORO:-build/bin/periporo}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Open MPI refuses root and more ranks than cores unless told.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none
echo "scene $scene on $(nproc) cores, $(date -u +%Y-%m-%dT%H:%MZ)"
"$exe" check "$scene" | grep -E "^(points|time step)"
printf "%-8s %-6s %10s %18s %12s\n" ranks*thr run "wall (s)" "ns/bond/step" "halo kB/step"
for ((r = 1; r <= repeats; ++r)); do
  for combination in "$@"; do
    ranks=${combination%x*} threads=${combination#*x}
    out=$work/run_${combination}_$r
    if [ "$ranks" = 1 ]; then
      "$exe" run "$scene" -o "$out" --threads "$threads" > "$work/log" 2>&1
    else
      mpirun -np "$ranks" "$exe" run "$scene" -o "$out" --threads "$threads" > "$work/log" 2>&1
    fi
    wall=$(sed -nE 's/^done +[0-9]+ steps in ([0-9.]+) s.*/\1/p' "$work/log")
    per_bond=$(sed -nE 's/^done .*\(([0-9.]+) ns per bond per step\).*/\1/p' "$work/log")
    halo=$(sed -nE 's/^halo +([0-9.]+) kB.*/\1/p' "$work/log")
    printf "%-8s %-6s %10s %18s %12s\n" "$combination" "$r" "$wall" "$per_bond" "${halo:--}"
    rm -rf "$out"
  done
done
