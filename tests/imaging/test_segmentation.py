"""K-means of (2.30): numba against plain NumPy, the mixed-zone decision, accuracy (ARI)."""

import numpy as np
import pytest

from camless.imaging.metrics import adjusted_rand_index, zone_partition
from camless.imaging.segmentation import (
    MIXED,
    kmeans_thesis,
    kmeans_thesis_reference,
    median_filter,
    mixed_zone_present,
    mixture_fraction_map,
    piston_mask,
    segment_frame,
)


def test_numba_and_numpy_iterations_agree():
    rng = np.random.default_rng(3)
    n = 4000
    u = np.concatenate([rng.normal(m, 0.05, n) for m in (0.1, 0.45, 0.9)])
    px, py = rng.uniform(-1, 1, 3 * n), rng.uniform(-1, 1, 3 * n)
    init = np.array([0.2, 0.5, 0.7])
    for beta in (1.0, 0.99, 0.9):
        lab, mu, it = kmeans_thesis(u, px, py, 3, beta, 100, init)
        lab_r, mu_r, it_r = kmeans_thesis_reference(u, px, py, init, beta, 100)
        assert np.array_equal(lab, lab_r) and it == it_r
        assert mu == pytest.approx(mu_r, abs=1e-12)
    truth = np.repeat([0, 1, 2], n)
    assert adjusted_rand_index(truth, kmeans_thesis(u, px, py, 3, 1.0, 100, init)[0]) > 0.99


def test_median_filter_removes_hot_pixels():
    img = np.full((20, 20), 100, np.uint16)
    img[5, 5], img[10, 10] = 16383, 0
    assert np.all(median_filter(img, 5) == 100)


def test_mixed_zone_decision():
    dark, bright = np.full(1000, 150.0), np.full(1000, 1500.0)
    assert not mixed_zone_present(bright, 180.0, 3.0, 0.01)
    assert mixed_zone_present(np.concatenate([bright, dark[:50]]), 180.0, 3.0, 0.01)
    assert not mixed_zone_present(np.concatenate([bright, dark[:5]]), 180.0, 3.0, 0.01)
    assert not mixed_zone_present(np.array([]), 180.0, 3.0, 0.01)


def test_decision_on_rendered_frames(engine, default_run):
    fs, truth, seg = default_run[:3]
    has_mixed = (truth.labels == MIXED).reshape(len(truth.labels), -1).mean(axis=1) > 0.01
    assert np.array_equal(seg.mixed, has_mixed)


def test_ari_at_50_to_70_cad(default_run):
    fs, truth, seg = default_run[:3]
    late = np.flatnonzero(fs.crank_angle_cad >= 50.0)
    scored = fs.window_mask & ~fs.exclusion_mask
    ari = [adjusted_rand_index(zone_partition(truth.labels[k][scored]),
                               zone_partition(seg.labels[k][scored])) for k in late]
    assert min(ari) >= 0.9


def test_ari_with_a_1mm_front(engine):
    fs, truth = engine.frames(front_mm=1.0, n_cycles=2, seed=4)
    scored = fs.window_mask & ~fs.exclusion_mask
    piston = piston_mask(fs.window_mask, engine.proc.piston_margin_px)
    for k in np.flatnonzero(fs.crank_angle_cad >= 50.0):
        seg = segment_frame(fs.frames[k], fs.window_mask, fs.exclusion_mask, engine.proc, piston)
        assert adjusted_rand_index(zone_partition(truth.labels[k][scored]),
                                   zone_partition(seg.labels[scored])) >= 0.9


def test_partial_fractions_follow_a_linear_ramp():
    # a vertical ramp from the mixed level 100 to the unmixed level 1100 over 10 px
    h, w = 40, 60
    x = np.arange(w)
    f_true = np.clip((30 - x) / 10.0 + 0.5, 0, 1)
    U = np.tile(100 * f_true + 1100 * (1 - f_true), (h, 1))
    labels = np.tile(np.where(f_true >= 0.5, 1, 2), (h, 1)).astype(np.int8)
    f = mixture_fraction_map(U, labels, np.full((h, w), 100.0), band_px=6, radius_px=10)
    assert np.mean(f[5:-5]) == pytest.approx(np.mean(f_true), abs=0.01)
    assert f[20, 30] == pytest.approx(0.5, abs=0.01)
