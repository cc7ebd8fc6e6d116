#!/usr/bin/env bash
# Ordering and partitioning benchmark: umesh against SciPy RCM, Boost.Graph RCM and Sloan,
# METIS NodeND (profile reference), METIS k-way and recursive, and Scotch (one thread), on the
# same graph files in the same run: 2D quality meshes of 1e5 and 1e6 triangles and shared
# surface meshes, vertex and dual graphs, generator and shuffled numbering.
# Usage: bench/run_graph.sh [REPS]    (needs cmake, libmetis-dev, libscotch-dev, libboost-dev;
# pip installs numpy and scipy when missing)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
reps=${1:-3}
work=${UMESH_BENCH_DIR:-/tmp/umesh-bench}
mkdir -p "$work"
python3 -c "import numpy, scipy" 2>/dev/null || pip install -q numpy scipy
(cd "$here" && cargo build --release --quiet --bins)
cmake -S "$here" -B "$work/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" --target graph_anchors >/dev/null
rs="$here/target/release/graph_rs"
anchors="$work/build/graph_anchors"
"$rs" gen "$work/graphs" "$here/../../shared/data/meshes" 2>/dev/null
orders="$work/orders.txt"
parts="$work/parts.txt"
: > "$orders"
: > "$parts"
for f in "$work"/graphs/*.g; do
  for m in rcm sloan; do "$rs" order "$f" $m "$reps" >> "$orders"; done
  for t in boost-rcm boost-sloan metis-nd; do "$anchors" order $t "$f" "$reps" >> "$orders"; done
  python3 "$here/scipy_rcm.py" "$f" "$reps" >> "$orders"
  case "$f" in *-dual*)
    for k in 8 64; do
      "$rs" part "$f" $k multilevel "$reps" >> "$parts"
      "$rs" part "$f" $k rcb "$reps" >> "$parts"
      for t in metis-kway metis-rb scotch; do "$anchors" part $t "$f" $k "$reps" >> "$parts"; done
    done;;
  esac
done
python3 - "$orders" "$parts" <<'PY'
import sys
rows = [l.split() for l in open(sys.argv[1]) if l.strip()]
graphs = list(dict.fromkeys(r[1] for r in rows))
print("Orderings: bandwidth, profile, seconds; ratios are umesh / anchor (below 1: umesh better)")
print(f"{'graph':34} {'umesh-rcm':>16} {'scipy':>16} {'boost-rcm':>16}  band/best  time/scipy | {'umesh-sloan prof':>16} {'boost-sloan':>14} {'metis-nd':>12}  prof/boost  speed-up")
for g in graphs:
    by = {r[0]: r for r in rows if r[1] == g}
    u, s, b = by["umesh-rcm"], by["scipy-rcm"], by["boost-rcm"]
    best = min(int(s[2]), int(b[2]))
    us, bs, nd = by["umesh-sloan"], by["boost-sloan"], by["metis-nd"]
    print(f"{g:34} {u[2]:>6} {float(u[4]):8.4f}s {s[2]:>6} {float(s[4]):8.4f}s {b[2]:>6} {float(b[4]):8.4f}s"
          f"  {int(u[2]) / best:8.3f}  {float(u[4]) / float(s[4]):9.2f} | {us[3]:>16} {bs[3]:>14} {nd[3]:>12}"
          f"  {int(us[3]) / int(bs[3]):9.3f}  {float(bs[4]) / max(float(us[4]), 1e-9):7.1f}x")
prow = [l.split() for l in open(sys.argv[2]) if l.strip()]
print("\nPartitions: edge cut (seconds); ratios umesh multilevel / anchor")
print(f"{'graph':34} {'k':>3} {'umesh':>14} {'rcb':>7} {'metis-kway':>16} {'metis-rb':>16} {'scotch':>16}  cut/metis  cut/scotch  time/metis  rounds/Δ")
for g in dict.fromkeys(r[1] for r in prow):
    for k in ("8", "64"):
        by = {r[0]: r for r in prow if r[1] == g and r[2] == k}
        if not by:
            continue
        u, c, mk, mr, sc = by["umesh-multilevel"], by["umesh-rcb"], by["metis-kway"], by["metis-rb"], by["scotch"]
        print(f"{g:34} {k:>3} {u[3]:>6} {float(u[6]):6.3f}s {c[3]:>7} {mk[3]:>7} {float(mk[6]):7.3f}s {mr[3]:>7} {float(mr[6]):7.3f}s"
              f" {sc[3]:>7} {float(sc[6]):7.3f}s  {int(u[3]) / max(int(mk[3]), 1):8.3f}  {int(u[3]) / max(int(sc[3]), 1):9.3f}"
              f"  {float(u[6]) / float(mk[6]):9.2f}  {u[7]:>4}/{u[8]}")
PY
