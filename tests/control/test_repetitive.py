"""Robust RC (4.27): zero-phase ZPETC, peaks at the harmonics, small-gain stability."""

import numpy as np

from camless.control.claims import harmonic_peaks


def test_zpetc_is_zero_phase_and_rc_peaks_at_harmonics(designs):
    rc = designs["repetitive"]
    assert rc.period_samples == 1000
    f = np.linspace(0.01, 60.0, 6000)
    mg = rc.mg(f)
    np.testing.assert_allclose(np.imag(rc.m(f) * rc.plant(f)), 0.0, atol=1e-9)
    assert np.all(mg <= 1 + 1e-12) and abs(rc.mg([0.0])[0] - 1) < 1e-12
    peaks = harmonic_peaks(f, np.abs(rc.frequency_response(f)), 10.0, 5, 2.5)
    assert peaks.all()
    # the low-order IMP peaks only at 0 and 10 Hz
    low = designs["low_order"]
    p2 = harmonic_peaks(f, np.abs(low.frequency_response(low.omega_grid[0], f)), 10.0, 5, 2.5)
    assert p2[:2].all() and not p2[2:].any()
    assert rc.small_gain_index(f, rc.plant(f)) < 1
