"""Adjusted Rand index against a hand-computed case and its defining properties."""

import numpy as np
import pytest

from camless.imaging.metrics import adjusted_rand_index, zone_partition


def test_hand_computed_case():
    # contingency [[2, 1, 0], [0, 1, 2]]: sum C(n_ij, 2) = 2, rows 3 + 3 = 6, columns 1+1+1 = 3,
    # C(6, 2) = 15, expected 6*3/15 = 1.2, max (6 + 3)/2 = 4.5: ARI = 0.8/3.3
    a = [0, 0, 0, 1, 1, 1]
    b = [0, 0, 1, 1, 2, 2]
    assert adjusted_rand_index(a, b) == pytest.approx(0.8 / 3.3, abs=1e-12)
    assert adjusted_rand_index(b, a) == pytest.approx(0.8 / 3.3, abs=1e-12)


def test_renaming_and_independence():
    rng = np.random.default_rng(0)
    a = rng.integers(0, 3, 5000)
    assert adjusted_rand_index(a, (a + 1) % 3 + 7) == pytest.approx(1.0)
    b = rng.integers(0, 3, 5000)
    assert abs(adjusted_rand_index(a, b)) < 0.01


def test_errors_and_partition():
    with pytest.raises(ValueError, match="differ in size"):
        adjusted_rand_index([0, 1], [0, 1, 1])
    assert zone_partition(np.array([0, 1, 2, 3, 1])).tolist() == [0, 1, 0, 0, 1]
