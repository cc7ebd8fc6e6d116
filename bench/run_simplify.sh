#!/usr/bin/env bash
# Simplification benchmark: umesh against meshoptimizer (meshopt crate), CGAL
# Surface_mesh_simplification (Garland-Heckbert plane quadrics, Lindstrom-Turk) and OpenMesh's
# quadric Decimater, on the same inputs and targets in the same run; every result is measured
# by simplify_rs (sampled symmetric Hausdorff and RMS in % of the bounding-box diagonal,
# smallest angle, triangles facing against the input, topology kept).
# Inputs: the bunny, fandisk, rocker-arm, and bunny-loop2 (the bunny Loop-subdivided twice,
# 1.1 million triangles, made here; one run of each anchor there, CGAL takes half a minute on
# it).
# Usage: bench/run_simplify.sh [REPS]   (needs libcgal-dev, libeigen3-dev, libopenmesh-dev;
# pip installs numpy and fast-simplification when missing)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
reps=${1:-3}
work=${UMESH_BENCH_DIR:-/tmp/umesh-bench}
data="$here/../../shared/data/meshes"
mkdir -p "$work/simplified"
python3 -c "import numpy, fast_simplification" 2>/dev/null || pip install -q numpy fast-simplification
(cd "$here" && cargo build --release --quiet --bins)
cmake -S "$here" -B "$work/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" --target simplify_anchors >/dev/null
rs="$here/target/release/simplify_rs"
cpp="$work/build/simplify_anchors"
results="$work/simplify.txt"
: > "$results"
big="$work/bunny-loop2.obj"
[ -f "$big" ] || "$rs" big-bunny "$data/stanford-bunny.obj" "$big"
for mesh in stanford-bunny fandisk rocker-arm bunny-loop2; do
  file="$data/$mesh.obj"
  n=$reps
  if [ "$mesh" = bunny-loop2 ]; then file="$big"; n=1; fi
  for ratio in 0.1 0.01; do
    # umesh and meshoptimizer take REPS runs everywhere (a few seconds on bunny-loop2), so that
    # neither ratio counts a first call's fresh pages: run once, the first umesh run after the
    # big anchors took a fifth longer than alone.
    # The six take turns run by run (see simplify_rs), so that their time ratios do not hang
    # on when each ran: on this machine one tool's median alone moved by a fifth between runs.
    "$rs" run umesh,umesh-single,umesh-noshape,umesh-features,umesh-area,meshopt "$file" "$ratio" "$reps" \
      "$work/simplified/$mesh-$ratio-%.obj" | while read -r tool s; do
      "$rs" measure "$tool" "$file" "$work/simplified/$mesh-$ratio-$tool.obj" "$s" >> "$results"
    done
    out="$work/simplified/$mesh-$ratio-fast-simplification.obj"
    s=$(python3 "$here/fast_simplify.py" "$file" "$ratio" "$n" "$out")
    "$rs" measure fast-simplification "$file" "$out" "$s" >> "$results"
    for tool in cgal-gh cgal-lt openmesh; do
      out="$work/simplified/$mesh-$ratio-$tool.obj"
      s=$("$cpp" "$tool" "$file" "$ratio" "$n" "$out" | tail -1)
      "$rs" measure "$tool" "$file" "$out" "$s" >> "$results"
    done
  done
done
python3 - "$results" <<'PY'
import sys
rows = [l.split() for l in open(sys.argv[1]) if l.strip()]
print(f"{'mesh':16} {'target':>6} {'tool':15} {'tris':>7} {'seconds':>9} {'Hausdorff%':>10} {'RMS%':>8} {'minang':>6} {'inv':>4} {'topology':8} new<5deg")
groups = {}
for r in rows:
    groups.setdefault((r[1], round(float(r[2]), 2) if float(r[2]) > 0.05 else 0.01), []).append(r)
for (mesh, _), rs in groups.items():
    target = "10%" if float(rs[0][2]) > 0.05 else "1%"
    by = {r[0]: r for r in rs}
    for r in rs:
        print(f"{mesh:16} {target:>6} {r[0]:15} {r[3]:>7} {float(r[4]):9.5f} {float(r[5]):10.4f} {float(r[6]):8.5f} {float(r[7]):6.2f} {r[8]:>4} {r[9]:8} {r[10]}")
    # umesh-features holds creases above 40 degrees, so it may stop short of the target: its
    # triangle count is printed with its ratios.
    for name in ["umesh", "umesh-single", "umesh-noshape", "umesh-features", "umesh-area"]:
        u = by[name]
        print(f"{mesh:16} {target:>6} {name}: Hausdorff / CGAL-GH {float(u[5]) / float(by['cgal-gh'][5]):.2f}, "
              f"RMS / CGAL-LT {float(u[6]) / float(by['cgal-lt'][6]):.2f}, time / meshopt {float(u[4]) / float(by['meshopt'][4]):.1f}, "
              f"{u[3]} triangles")
    print()
PY
