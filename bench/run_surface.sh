#!/usr/bin/env bash
# Surface benchmark: reading an OBJ and building half-edge connectivity, building it from
# arrays, and welding a binary STL soup into a half-edge mesh; umesh against OpenMesh and CGAL
# Surface_mesh on the same files in the same run. Each measurement runs in a process of its own,
# so its peak resident memory is its own. Inputs: the bunny (69k triangles) and bunny-loop2 (the
# bunny Loop-subdivided twice, 1.1 million triangles, made here), each also as an STL soup.
# Usage: bench/run_surface.sh [REPS]  (the bunny runs 5 x REPS times)   (needs libcgal-dev, libopenmesh-dev)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
reps=${1:-3}
work=${UMESH_BENCH_DIR:-/tmp/umesh-bench}
data="$here/../../shared/data/meshes"
mkdir -p "$work"
(cd "$here" && cargo build --release --quiet --bins)
cmake -S "$here" -B "$work/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" --target surface_anchors >/dev/null
rs="$here/target/release/surface_rs"
cpp="$work/build/surface_anchors"
big="$work/bunny-loop2.obj"
[ -f "$big" ] || "$here/target/release/simplify_rs" big-bunny "$data/stanford-bunny.obj" "$big"
cp "$data/stanford-bunny.obj" "$work/bunny.obj"
for m in bunny bunny-loop2; do
  [ -f "$work/$m.stl" ] || "$rs" soup "$work/$m.obj" "$work/$m.stl"
done
printf '%-12s %-10s %10s %10s %10s %9s %9s %9s %8s %8s %8s\n' mesh task umesh_s openmesh_s cgal_s \
  "OM/umesh" "CGAL/um" "umB/tri" "OMB/tri" "CGB/tri" faces
for m in bunny bunny-loop2; do
  # The bunny's runs take milliseconds: five times the repetitions, for every tool alike, keep
  # their medians clear of the first, cold runs.
  n=$reps
  [ "$m" = bunny ] && n=$((5 * reps))
  for task in read-build arrays weld; do
    f="$work/$m.obj"
    [ "$task" = weld ] && f="$work/$m.stl"
    read -r ut um un < <("$rs" "$task" "$f" "$n")
    read -r ot om on < <("$cpp" openmesh "$task" "$f" "$n" 2>/dev/null | tail -1)
    read -r ct cm cn < <("$cpp" cgal "$task" "$f" "$n" | tail -1)
    python3 - "$m" "$task" "$ut" "$um" "$un" "$ot" "$om" "$on" "$ct" "$cm" "$cn" <<'PY'
import sys
m, task, ut, um, un, ot, om, on, ct, cm, cn = sys.argv[1:]
ut, um, ot, om, ct, cm = map(float, (ut, um, ot, om, ct, cm))
n = int(un)
per = lambda mib: mib * 1048576 / n
print(f"{m:12} {task:10} {ut:10.4f} {ot:10.4f} {ct:10.4f} {ot/ut:9.2f} {ct/ut:9.2f} {per(um):9.0f} {per(om):8.0f} {per(cm):8.0f} {un}/{on}/{cn}")
PY
  done
done
echo "(ratios: anchor time / umesh time; B/tri: peak resident bytes per triangle of the whole process)"
