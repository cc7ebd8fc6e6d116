#!/usr/bin/env bash
# umesh's simplification operators side by side: edge collapse (the default), half-edge
# collapse and vertex removal (both keep input vertices at their input positions; removal
# with each of its hole fills, least error and largest smallest angle), and edge collapse
# under the distance criterion, on every shared mesh to 10 % and 1 %; every result
# measured by simplify_rs as in run_simplify.sh (triangles reached, median in-process seconds,
# sampled symmetric Hausdorff and RMS in % of the bounding-box diagonal, smallest angle,
# triangles facing against the input, topology kept). No anchor: no tool of run_simplify.sh
# removes vertices.
# Usage: bench/run_operators.sh [REPS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
reps=${1:-3}
work=${UMESH_BENCH_DIR:-/tmp/umesh-bench}
data="$here/../../shared/data/meshes"
mkdir -p "$work/operators"
(cd "$here" && cargo build --release --quiet --bins)
rs="$here/target/release/simplify_rs"
printf '%-16s %6s %-20s %7s %9s %10s %8s %6s %4s %s\n' \
  mesh target tool tris seconds Hausdorff% RMS% minang inv topology
for file in "$data"/*.obj; do
  mesh=$(basename "$file" .obj)
  for ratio in 0.1 0.01; do
    "$rs" run umesh,umesh-half,umesh-removal,umesh-removal-angle,umesh-distance "$file" "$ratio" "$reps" \
      "$work/operators/$mesh-$ratio-%.obj" | while read -r tool s; do
      "$rs" measure "$tool" "$file" "$work/operators/$mesh-$ratio-$tool.obj" "$s" |
        awk -v r="$ratio" '{printf "%-16s %6s %-20s %7d %9.4f %10.4f %8.5f %6.2f %4d %s\n",
          $2, (r == 0.1 ? "10%" : "1%"), $1, $4, $5, $6, $7, $8, $9, $10}'
    done
  done
done
