"""Times Shewchuk's Triangle (divide and conquer, through the `triangle` package) on one binary
point file: `python3 triangle_delaunay.py FILE REPS`. Prints the same line as delaunay_rs."""
import resource
import sys
import time

import numpy as np
import triangle

path, reps = sys.argv[1], int(sys.argv[2])
with open(path, "rb") as f:
    n = int(np.frombuffer(f.read(8), dtype="<u8")[0])
    xy = np.frombuffer(f.read(16 * n), dtype="<f8").reshape(n, 2).copy()
times, tris = [], 0
for _ in range(reps):
    t0 = time.perf_counter()
    out = triangle.triangulate({"vertices": xy}, "Qz")  # quiet, zero-based; no switches beyond
    tris = len(out["triangles"])
    times.append(time.perf_counter() - t0)
times.sort()
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
name = path.rsplit("/", 1)[-1].rsplit(".", 1)[0]
print(f"triangle {name} {times[len(times) // 2]:.4f} {peak:.1f} {tris}")
