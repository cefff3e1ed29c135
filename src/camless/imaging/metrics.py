"""Agreement of a segmentation with the ground truth: the adjusted Rand index.

Hubert and Arabie (1985), "Comparing partitions", J. Classification 2, 193-218:

    ARI = (sum_ij C(n_ij, 2) - [sum_i C(a_i, 2) sum_j C(b_j, 2)] / C(n, 2))
          / (0.5 [sum_i C(a_i, 2) + sum_j C(b_j, 2)] - [sum_i C(a_i, 2) sum_j C(b_j, 2)] / C(n, 2))

with n_ij the contingency table of the two labelings, a_i, b_j its row and column sums.  1 for
identical partitions (up to renaming), about 0 for independent ones.
"""

from __future__ import annotations

import numpy as np

__all__ = ["adjusted_rand_index", "zone_partition"]


def _comb2(x):
    x = np.asarray(x, dtype=np.float64)
    return x * (x - 1.0) / 2.0


def adjusted_rand_index(labels_a, labels_b) -> float:
    """Adjusted Rand index of two labelings of the same items (any integer labels).

    Returns 1.0 when both labelings put every item into one cluster (identical partitions).
    """
    a = np.asarray(labels_a).ravel()
    b = np.asarray(labels_b).ravel()
    if a.shape != b.shape:
        raise ValueError(f"labelings differ in size: {a.size} vs {b.size}")
    n = a.size
    if n < 2:
        return 1.0
    _, ia = np.unique(a, return_inverse=True)
    _, ib = np.unique(b, return_inverse=True)
    table = np.zeros((ia.max() + 1, ib.max() + 1), dtype=np.int64)
    np.add.at(table, (ia, ib), 1)
    s_ij = _comb2(table).sum()
    s_a = _comb2(table.sum(axis=1)).sum()
    s_b = _comb2(table.sum(axis=0)).sum()
    expected = s_a * s_b / _comb2(n)
    top = 0.5 * (s_a + s_b) - expected
    if top == 0.0:
        return 1.0
    return float((s_ij - expected) / top)


def zone_partition(labels: np.ndarray, mixed_code: int = 1) -> np.ndarray:
    """Mixed (1) vs unmixed (0): the two-zone partition the eta calibration uses."""
    return (np.asarray(labels) == mixed_code).astype(np.int8)
