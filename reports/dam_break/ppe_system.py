#!/usr/bin/python3
"""What a dumped PPE system says (`--set solver.dump_time=T`: ppe_A.mtx, ppe_b.mtx of one step): its size, the
connected blocks of its graph, how strongly each block is tied to p = 0 (the sum of its row sums: the coefficients to
free-surface particles and the compressibility term, which the block's rows keep while the couplings inside it cancel),
its smallest eigenvalues, and the direct solution (scipy spsolve): the largest |p| and the block it is in.

    reports/dam_break/ppe_system.py RUN_FOLDER [RUN_FOLDER ...]
"""
import json
import os
import sys

import numpy as np
import scipy.io
import scipy.sparse as sp
import scipy.sparse.csgraph as csg
import scipy.sparse.linalg as spl


def report(folder):
    A = sp.csr_matrix(scipy.io.mmread(os.path.join(folder, "ppe_A.mtx")))
    b = np.asarray(scipy.io.mmread(os.path.join(folder, "ppe_b.mtx"))).ravel()
    n = A.shape[0]
    off = A - sp.diags(A.diagonal())
    count, label = csg.connected_components(off != 0, directed=False)
    rowsum = np.asarray(A.sum(axis=1)).ravel()
    x = spl.spsolve(A.tocsc(), b)
    build = json.load(open(os.path.join(folder, "summary.json"))).get("build", {}).get("git_revision", "?")
    print("## PPE system of %s (build %s)" % (os.path.normpath(folder), build))
    print()
    print("%d unknowns, %d nonzeros; |b| max %.3g; diagonal median %.3g" % (
        n, A.nnz, np.abs(b).max(), np.median(A.diagonal())))
    sym = abs(A - A.T).max() / abs(A).max()
    print("asymmetry max|A - A^T| / max|A| = %.2g" % sym)
    try:
        vals = spl.eigsh(A if sym < 1e-12 else (A + A.T) / 2, k=3, sigma=0, which="LM", return_eigenvectors=False)
        print("smallest eigenvalues (of the symmetric part): %s; largest diagonal / smallest eigenvalue %.3g" % (
            ", ".join("%.3g" % v for v in sorted(vals)), A.diagonal().max() / min(abs(vals))))
    except Exception as e:  # noqa: BLE001
        print("eigenvalues: %s" % e)
    print("direct solution: |p| max %.4g (row %d), median %.4g; relative residual %.2g" % (
        np.abs(x).max(), int(np.argmax(np.abs(x))), np.median(np.abs(x)), np.linalg.norm(A @ x - b) / np.linalg.norm(b)))
    print()
    print("| block | rows | sum of row sums (tie to p = 0) | its share of the block's diagonal | |p| max in the block |")
    print("|---|---|---|---|---|")
    blocks = sorted(range(count), key=lambda c: -np.sum(label == c))
    for c in blocks[:8]:
        rows = label == c
        tie = rowsum[rows].sum()
        print("| %d | %d | %.4g | %.3g | %.4g |" % (c, rows.sum(), tie, tie / A.diagonal()[rows].sum(),
                                                   np.abs(x[rows]).max()))
    if count > 8:
        print("| (%d more blocks) | %d | | | |" % (count - 8, sum(np.sum(label == c) for c in blocks[8:])))
    print()


if __name__ == "__main__":
    for f in sys.argv[1:]:
        report(f)
