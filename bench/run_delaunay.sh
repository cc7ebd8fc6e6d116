#!/usr/bin/env bash
# Delaunay and Voronoi benchmark: umesh against CGAL, Triangle, spade and delaunator on the same
# point files in the same run. Each (tool, set) runs in its own process: median in-process time of REPS runs
# (coordinates in, index triples out), and that process's peak resident memory.
# Usage: bench/run_delaunay.sh [REPS]     (needs libcgal-dev, cmake, python3; pip installs
# numpy and triangle when missing)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
reps=${1:-3}
work=${UMESH_BENCH_DIR:-/tmp/umesh-bench}
mkdir -p "$work"
python3 -c "import numpy, triangle" 2>/dev/null || pip install -q numpy triangle
(cd "$here" && cargo build --release --quiet --bins)
cmake -S "$here" -B "$work/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
"$here/target/release/gen_points" "$work/points"
results="$work/delaunay.txt"
: > "$results"
for set in uniform-1e5 uniform-1e6 uniform-4e6 clusters-1e6 grid-1000 duplicates-1e6; do
  f="$work/points/$set.bin"
  for tool in umesh umesh-dc spade delaunator; do
    "$here/target/release/delaunay_rs" "$tool" "$f" "$reps" >> "$results"
  done
  "$work/build/cgal_delaunay" "$f" "$reps" >> "$results"
  python3 "$here/triangle_delaunay.py" "$f" "$reps" >> "$results"
done
vresults="$work/voronoi.txt"
: > "$vresults"
for set in uniform-1e5 uniform-1e6; do
  f="$work/points/$set.bin"
  "$here/target/release/voronoi_rs" "$f" "$reps" >> "$vresults"
  "$work/build/cgal_voronoi" "$f" "$reps" >> "$vresults"
done
python3 - "$results" <<'PY'
import sys
rows = [l.split() for l in open(sys.argv[1]) if l.strip()]
sets = list(dict.fromkeys(r[1] for r in rows))
tools = ["umesh", "umesh-dc", "cgal", "triangle", "spade", "delaunator"]
print(f"{'set':16} {'tool':11} {'seconds':>8} {'peak MiB':>9} {'triangles':>10}  umesh speed-up")
for s in sets:
    by = {r[0]: r for r in rows if r[1] == s}
    u = float(by["umesh"][2])
    for t in tools:
        if t in by:
            sec, mib, tri = float(by[t][2]), float(by[t][3]), by[t][4]
            ratio = "" if t.startswith("umesh") else f"{sec / u:6.2f}x"
            print(f"{s:16} {t:11} {sec:8.3f} {mib:9.1f} {tri:>10}  {ratio}")
    fastest = min((float(by[t][2]), t) for t in tools if t in by and not t.startswith("umesh"))
    print(f"{s:16} umesh vs fastest anchor ({fastest[1]}): {fastest[0] / u:.2f}x\n")
PY
echo "Voronoi diagram (vertices, edges with rays, cells), umesh against CGAL's dual of its Delaunay"
python3 - "$vresults" <<'PY'
import sys
rows = [l.split() for l in open(sys.argv[1]) if l.strip()]
for s in dict.fromkeys(r[1] for r in rows):
    by = {r[0]: r for r in rows if r[1] == s}
    u, c = float(by["umesh"][2]), float(by["cgal"][2])
    print(f"{s:16} umesh {u:7.3f} s {float(by['umesh'][3]):7.1f} MiB | cgal {c:7.3f} s {float(by['cgal'][3]):7.1f} MiB | umesh speed-up {c / u:.2f}x")
PY
