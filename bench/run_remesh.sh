#!/usr/bin/env bash
# Remeshing benchmark: umesh's isotropic remeshing against CGAL's
# (Polygon_mesh_processing::isotropic_remeshing) on the same inputs, edge length and number of
# iterations, in the same run, without and with creases kept (edges sharper than 40 degrees,
# split and collapsed only along themselves by both). The target length is the input's mean
# edge length; five iterations. Every result is measured by remesh_rs: triangles, median
# in-process time of REPS runs, sampled symmetric Hausdorff and RMS errors in % of the
# bounding-box diagonal, the smallest angle, the triangles under 5, 10 and 20 degrees, the mean
# smallest angle, the mean edge length over the target, the lengths' coefficient of variation,
# the share of interior vertices of valence 6, and whether the topology is kept.
# Usage: bench/run_remesh.sh [REPS]   (needs libcgal-dev)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
reps=${1:-3}
work=${UMESH_BENCH_DIR:-/tmp/umesh-bench}
data="$here/../../shared/data/meshes"
mkdir -p "$work/remeshed"
(cd "$here" && cargo build --release --quiet --bins)
cmake -S "$here" -B "$work/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" --target remesh_anchors >/dev/null
rs="$here/target/release/remesh_rs"
cpp="$work/build/remesh_anchors"
printf '%-6s %-6s %-15s %6s %8s %7s %7s %6s %3s %3s %3s %5s %5s %5s %5s %s\n' tool crease mesh \
  tris seconds haus% rms% min "<5" "<10" "<20" mean len cv val6 topology
for mesh in stanford-bunny fandisk rocker-arm cheburashka; do
  file="$data/$mesh.obj"
  length=$("$rs" length "$file")
  for crease in 0 40; do
    # The two take turns, so that a slow spell of the machine falls on both.
    for tool in umesh cgal; do
      out="$work/remeshed/$mesh-$crease-$tool.obj"
      if [ "$tool" = umesh ]; then
        s=$("$rs" run "$file" "$length" 5 "$crease" "$reps" "$out")
      else
        s=$("$cpp" cgal "$file" "$length" 5 "$crease" "$reps" "$out")
      fi
      "$rs" measure "$tool" "$file" "$out" "$length" "$s" | awk -v c="$crease" \
        '{printf "%-6s %-6s %-15s %6d %8.3f %7.4f %7.5f %6.2f %3d %3d %3d %5.1f %5.3f %5.3f %5.3f %s\n",
          $1, c, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14, $15}'
    done
  done
done
