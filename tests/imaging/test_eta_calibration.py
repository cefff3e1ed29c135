"""eta fit against known model curves; the studies' eta source."""

import numpy as np
import pytest

from camless.artifacts import Data, write_artifact
from camless.imaging.eta_calibration import ModelTable, calibrate, study_eta


def _table():
    eta = np.array([0.0, 4.0, 8.0, 16.0, 32.0])
    theta = np.array([40.0, 50.0, 60.0])
    V1 = 0.3 + 0.003 * eta[:, None] + 0.1 * (theta[None, :] - 40) / 20
    T1 = 300 + 1.5 * eta[:, None] + 0 * theta[None, :]
    return ModelTable(eta, theta, T1, np.full_like(T1, 650.0), V1)


def test_fit_recovers_eta_with_interval():
    rng = np.random.default_rng(1)
    m = _table()
    true = 10.0
    theta = np.repeat(m.theta_cad, 20)
    clean = np.repeat(0.3 + 0.003 * true + 0.1 * (m.theta_cad - 40) / 20, 20)
    vals = clean + rng.normal(0, 0.002, clean.size)
    grid = np.arange(0, 32.001, 0.01)
    r = calibrate("area", theta, vals, m, "V1_fraction", grid)
    assert r.eta == pytest.approx(true, abs=0.5)
    assert r.lo <= true <= r.hi and r.hi - r.lo < 2.0
    # a variant 3 higher widens the upper side only
    r2 = calibrate("area", theta, vals, m, "V1_fraction", grid, {"v": vals + 0.009})
    assert r2.hi - r2.eta > 2.9 and r2.eta - r2.lo == pytest.approx(r.eta - r.lo, abs=1e-9)


def test_estimate_at_edge_is_flagged():
    m = _table()
    theta = np.repeat(m.theta_cad, 5)
    vals = np.repeat([400.0, 401.0, 402.0], 5) + np.tile([0, 1, -1, 0.5, -0.5], 3)
    r = calibrate("temperature", theta, vals, m, "T1_K", np.arange(0, 32.001, 0.05))
    assert r.at_edge and r.eta == pytest.approx(32.0)


def test_study_eta_sources(tmp_path):
    assert study_eta({"eta": 8.0, "eta_source": "fixed"}, None) == (
        8.0, "fixed: config engine.twozone.eta")
    path = tmp_path / "eta_calibration.h5"
    write_artifact(path, stage="imaging_eta_calibration", params={},
                   data={"eta": Data(7.5, "1"), "eta_lo": Data(7.0, "1"),
                         "eta_hi": Data(8.1, "1"), "trusted_route": Data("area_partial", "")})
    eta, src = study_eta({"eta": 8.0, "eta_source": "imaging"}, str(path))
    assert eta == 7.5 and "area_partial" in src and str(path) in src
    with pytest.raises(ValueError, match="no eta calibration"):
        study_eta({"eta": 8.0, "eta_source": "imaging"}, None)
