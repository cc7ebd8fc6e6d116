"""SciPy's reverse Cuthill-McKee on a graph file of graph_rs; prints
`scipy-rcm GRAPH bandwidth profile seconds` (median of REPS in-process runs), with the
metrics computed as umesh computes them.
Usage: python3 scipy_rcm.py FILE REPS"""
import sys, time
import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import reverse_cuthill_mckee

path, reps = sys.argv[1], int(sys.argv[2])
raw = open(path, "rb").read()
n, nnz = (int(x) for x in np.frombuffer(raw, dtype="<u8", count=2))
xadj = np.frombuffer(raw, dtype="<u4", count=n + 1, offset=16).astype(np.int64)
adj = np.frombuffer(raw, dtype="<u4", count=nnz, offset=16 + 4 * (n + 1)).astype(np.int64)
a = csr_matrix((np.ones(nnz, dtype=np.int8), adj, xadj), shape=(n, n))
times = []
for _ in range(reps):
    t = time.perf_counter()
    perm = reverse_cuthill_mckee(a, symmetric_mode=True)
    times.append(time.perf_counter() - t)
pos = np.empty(n, dtype=np.int64)
pos[perm] = np.arange(n)
rows = np.repeat(np.arange(n), np.diff(xadj))
span = np.abs(pos[rows] - pos[adj])
band = int(span.max()) if nnz else 0
low = pos.copy()
np.minimum.at(low, rows, pos[adj])
profile = int((pos - low).sum())
name = path.rsplit("/", 1)[-1].rsplit(".", 1)[0]
print(f"scipy-rcm {name} {band} {profile} {sorted(times)[len(times) // 2]:.4f}")
