#!/usr/bin/python3
"""Times scikit-learn's normalized-cuts equivalent on an affinity matrix, the
reference photic's strokes_ncut benchmark is measured against (SPEC 4.3).

Usage: scripts/sklearn-ncut.py W_5000.txt [more files ...]

Each file: first line n, then one "i j w" line per entry of W, both
directions (what photic-bench writes with PHOTIC_WRITE_AFFINITY=<dir>).
Runs SpectralClustering(n_clusters=90, affinity='precomputed',
eigen_solver='arpack', assign_labels='discretize', random_state=0) three
times and prints the median wall time in seconds.
"""
import statistics
import sys
import time

import numpy as np
import scipy.sparse
from sklearn.cluster import SpectralClustering


def read_affinity(path):
    with open(path) as f:
        n = int(f.readline())
        data = np.loadtxt(f, ndmin=2)
    rows, cols, weights = data[:, 0].astype(int), data[:, 1].astype(int), data[:, 2]
    return scipy.sparse.csr_matrix((weights, (rows, cols)), shape=(n, n))


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for path in sys.argv[1:]:
        W = read_affinity(path)
        times = []
        for _ in range(3):
            model = SpectralClustering(n_clusters=90, affinity="precomputed", eigen_solver="arpack",
                                       assign_labels="discretize", random_state=0)
            start = time.perf_counter()
            labels = model.fit_predict(W)
            times.append(time.perf_counter() - start)
        print(f"{path}: n={W.shape[0]} entries={W.nnz} clusters={len(set(labels))} "
              f"median {statistics.median(times):.3f} s (runs: {', '.join(f'{t:.3f}' for t in times)})")


if __name__ == "__main__":
    main()
