#!/usr/bin/env bash
# Meshing benchmark: umesh against Triangle (through the `triangle` package) and CGAL
# (Constrained_Delaunay_triangulation_2, Mesh_2) on the same domains in the same run. Each
# (tool, case) runs in its own process: the median in-process time of REPS runs from the graph
# in memory to the mesh, that process's peak resident memory, the triangle count and the
# smallest and mean smallest angle.
# Cases: cdt (a disc with a wavy rim and 100 circular holes, 1e6 boundary points), q30 / q33 /
# q34 (the same with 1e5 boundary points, refined to that angle, no area bound), f30 (umesh's
# frontal placement at 30), graded (30 degrees and the sizing of Triangle's built-in -u test,
# on that domain ten times larger).
# Usage: bench/run_mesh.sh [REPS]     (needs libcgal-dev, cmake, python3; pip installs numpy
# and triangle when missing). CGAL runs that take over 300 s are reported as not finished.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
reps=${1:-3}
work=${UMESH_BENCH_DIR:-/tmp/umesh-bench}
mkdir -p "$work"
python3 -c "import numpy, triangle" 2>/dev/null || pip install -q numpy triangle
(cd "$here" && cargo build --release --quiet --bins)
cmake -S "$here" -B "$work/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" --target cgal_mesh >/dev/null
"$here/target/release/gen_pslg" "$work/pslg"
results="$work/mesh.txt"
: > "$results"
run() { # tool mode set
  local f="$work/pslg/$3.poly"
  case $1 in
    umesh) "$here/target/release/mesh_rs" "$2" "$f" "$reps" >> "$results" ;;
    triangle) python3 "$here/triangle_mesh.py" "$2" "$f" "$reps" >> "$results" ;;
    cgal) timeout 300 "$work/build/cgal_mesh" "$2" "$f" "$reps" >> "$results" ||
      echo "cgal $2 $3 - - - - -" >> "$results" ;;
  esac
}
for tool in umesh triangle cgal; do run $tool cdt cdt-1e6; done
for mode in q30 q33 q34; do
  for tool in umesh triangle cgal; do run $tool $mode quality-1e5; done
done
run umesh f30 quality-1e5
for tool in umesh triangle; do run $tool graded graded-1e5; done
python3 - "$results" <<'PY'
import sys
rows = [l.split() for l in open(sys.argv[1]) if l.strip()]
by = {(r[0], r[1]): r for r in rows}
print(f"{'case':7} {'tool':9} {'seconds':>8} {'peak MiB':>9} {'triangles':>10} {'min':>7} {'mean':>7}  umesh speed-up | umesh/Triangle triangles")
for mode in dict.fromkeys(r[1] for r in rows):
    u = by.get(("umesh", mode))
    for tool in ("umesh", "triangle", "cgal"):
        r = by.get((tool, mode))
        if r is None:
            continue
        if r[3] == "-":
            print(f"{mode:7} {tool:9} {'did not finish in 300 s':>38}")
            continue
        extra = ""
        if tool != "umesh" and u is not None:
            extra = f"  {float(r[3]) / float(u[3]):6.2f}x"
            if tool == "triangle":
                extra += f" | {int(u[5]) / int(r[5]):.3f}x"
        print(f"{mode:7} {tool:9} {float(r[3]):8.3f} {float(r[4]):9.1f} {int(r[5]):10d} {float(r[6]):7.2f} {float(r[7]):7.2f}{extra}")
PY
