"""fast-simplification (PyPI) on an OBJ file, as a simplification benchmark anchor:
python3 fast_simplify.py MESH RATIO REPS OUT -- writes the result (OBJ) and prints the median
in-process time of REPS runs (arrays in, arrays out)."""
import sys, time
import numpy as np
import fast_simplification

path, ratio, reps, out = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
verts, faces = [], []
for line in open(path):
    if line.startswith("v "):
        verts.append([float(x) for x in line.split()[1:4]])
    elif line.startswith("f "):
        idx = [int(tok.split("/")[0]) for tok in line.split()[1:]]
        idx = [i - 1 if i > 0 else len(verts) + i for i in idx]
        for k in range(1, len(idx) - 1):
            faces.append([idx[0], idx[k], idx[k + 1]])
points = np.asarray(verts, dtype=np.float64)
tris = np.asarray(faces, dtype=np.int64)
times = []
for _ in range(reps):
    t = time.perf_counter()
    p2, t2 = fast_simplification.simplify(points, tris, target_reduction=1.0 - ratio)
    times.append(time.perf_counter() - t)
with open(out, "w") as f:
    for v in p2:
        f.write(f"v {float(v[0])!r} {float(v[1])!r} {float(v[2])!r}\n")
    for t in t2:
        f.write(f"f {t[0] + 1} {t[1] + 1} {t[2] + 1}\n")
print(f"{sorted(times)[len(times) // 2]:.6f}")
