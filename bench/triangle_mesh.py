"""Times Shewchuk's Triangle (through the `triangle` package) on one .poly file of the meshing
benchmark: `python3 triangle_mesh.py MODE FILE.poly REPS`, MODE as for mesh_rs (cdt: -p, q30:
-pq30, q33: -pq33, q34: -pq34, graded: -pq30u with Triangle's built-in sizing test). Prints the
same line as mesh_rs: the median time from arrays in memory to the mesh."""
import resource
import sys
import time

import numpy as np
import triangle

mode, path, reps = sys.argv[1], sys.argv[2], int(sys.argv[3])
switches = {"cdt": "p", "q30": "pq30", "q33": "pq33", "q34": "pq34", "graded": "pq30u"}[mode]


def read_poly(path):
    rows = [l.split("#")[0].split() for l in open(path)]
    rows = [r for r in rows if r]
    n = int(rows[0][0])
    pts = np.array([[float(r[1]), float(r[2])] for r in rows[1 : 1 + n]])
    m = int(rows[1 + n][0])
    segs = np.array([[int(r[1]), int(r[2])] for r in rows[2 + n : 2 + n + m]], dtype=np.int32)
    k = int(rows[2 + n + m][0])
    holes = np.array([[float(r[1]), float(r[2])] for r in rows[3 + n + m : 3 + n + m + k]])
    return pts, segs, holes


pts, segs, holes = read_poly(path)
domain = {"vertices": pts, "segments": segs, "holes": holes}
times = []
for _ in range(reps):
    t0 = time.perf_counter()
    out = triangle.triangulate(domain, switches + "zQ")  # zero-based, quiet
    times.append(time.perf_counter() - t0)
times.sort()
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
xy, tri = out["vertices"], out["triangles"]
a, b, c = xy[tri[:, 0]], xy[tri[:, 1]], xy[tri[:, 2]]
la = np.hypot(*(b - c).T)
lb = np.hypot(*(c - a).T)
lc = np.hypot(*(a - b).T)
L = np.sort(np.stack([la, lb, lc]), axis=0)
cos = np.clip((L[1] ** 2 + L[2] ** 2 - L[0] ** 2) / (2 * L[1] * L[2]), -1, 1)
ang = np.degrees(np.arccos(cos))
name = path.rsplit("/", 1)[-1].rsplit(".", 1)[0]
print(f"triangle {mode} {name} {times[len(times) // 2]:.4f} {peak:.1f} {len(tri)} {ang.min():.3f} {ang.mean():.3f}")
