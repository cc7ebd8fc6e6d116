#!/usr/bin/env bash
# Farthest-point Delaunay benchmark: umesh against CGAL's convex_hull_3 of the lifted points,
# on 1e6 points on a circle stretched by 5% (all in convex position) and 1e6 uniform points, each tool in its own process (median of
# REPS, peak memory); then the sharpest angle of an n-gon at n = 1e5 and 1e6.
# Usage: bench/run_farthest.sh [REPS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
reps=${1:-3}
work=${UMESH_BENCH_DIR:-/tmp/umesh-bench}
mkdir -p "$work"
(cd "$here" && cargo build --release --quiet --bins)
cmake -S "$here" -B "$work/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
"$here/target/release/gen_points" "$work/points"
for set in circle-1e6 uniform-1e6; do
  u=$("$here/target/release/farthest_rs" fdt "$work/points/$set.bin" "$reps")
  c=$("$work/build/cgal_farthest" "$work/points/$set.bin" "$reps")
  python3 - "$u" "$c" <<'PY'
import sys
u, c = sys.argv[1].split(), sys.argv[2].split()
print(f"{u[1]:14} umesh {float(u[2]):7.3f} s {float(u[3]):7.1f} MiB {u[4]:>8} triangles | "
      f"cgal {float(c[2]):7.3f} s {float(c[3]):7.1f} MiB {c[4]:>8} triangles | umesh speed-up {float(c[2]) / float(u[2]):.1f}x")
PY
done
for n in 100000 1000000; do
  "$here/target/release/farthest_rs" sharpest "$n" "$reps"
done
