"""Synthetic frames: the mixed zone's extent follows the model; truth apart; determinism."""

import numpy as np
import pytest

from camless.engine.geometry import piston_position
from camless.imaging.optics import ambient_transmissivity


def test_area_follows_model_without_scatter(engine):
    for front in (0.0, 1.0):
        fs, truth = engine.frames(front_mm=front, n_cycles=2, cycle_scatter_rel=0.0)
        assert truth.area_fraction == pytest.approx(truth.V1_fraction, abs=2e-4)
        if front > 0:  # a ramp: some pixels are partly mixed
            f = truth.mixture_fraction.astype(float)
            assert np.any((f > 0.05) & (f < 0.95))


def test_scatter_and_labels(engine, default_run):
    fs, truth = default_run[:2]
    z = engine.zones(8.0)
    n = int(engine.syn["n_cycles"])
    rel = truth.area_fraction.reshape(len(z.theta_cad), n)[1:] / z.V1_fraction[1:, None]
    assert 0.005 < np.std(rel) < 0.08          # ~3 % cycle-to-cycle scatter
    assert np.all(truth.labels[:, ~fs.window_mask] == 0)
    assert np.all(truth.labels[:n] != 1)       # 30 CAD: before inflow, no mixed zone
    assert fs.frames.dtype == np.uint16 and fs.frames.max() <= 2**14 - 1


def test_mixed_zone_gas_is_a_small_part_of_its_signal(default_run):
    # the measured fact behind the temperature route's bias (docs/design.md)
    share = default_run[1].gas_share
    assert np.nanmax(share) < 0.06 and np.nanmin(share) > 0


def test_deterministic(engine):
    a, ta = engine.frames(n_cycles=2, seed=5)
    b, tb = engine.frames(n_cycles=2, seed=5)
    c, _ = engine.frames(n_cycles=2, seed=6)
    assert np.array_equal(a.frames, b.frames) and np.array_equal(ta.labels, tb.labels)
    assert not np.array_equal(a.frames, c.frames)


def test_background_frames_have_no_gas(engine, default_run):
    fs = default_run[0]
    inside = fs.window_mask & ~fs.exclusion_mask
    bg = fs.background[0][inside].astype(float)
    frame30 = fs.frames[0][inside].astype(float)   # residual soot everywhere at 30 CAD
    assert np.median(bg) < 0.25 * np.median(frame30)


def test_ambient_transmissivity_falls_with_piston_travel(engine):
    s = piston_position(engine.angles, engine.model.geometry)
    tau = ambient_transmissivity(s, 20.0, 400.0)
    assert np.all(np.diff(tau) < 0)
