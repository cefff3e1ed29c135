"""The thesis's claims of secs. 4.3.2-4.4.2 computed from the control strand's arrays."""

from __future__ import annotations

import numpy as np

__all__ = ["harmonic_peaks", "sweep_grows"]


def harmonic_peaks(f_hz, magnitude, f0_hz: float, n: int, half_width_hz: float) -> np.ndarray:
    """For harmonics ``m = 0..n-1`` of ``f0_hz``: whether ``magnitude`` has its largest value
    within ``+-half_width_hz`` of ``m f0`` at an interior local maximum that stands above the
    midpoints between harmonics (a resonance peak, Fig. 4.3)."""
    f = np.asarray(f_hz, float)
    mag = np.asarray(magnitude, float)
    out = np.zeros(n, dtype=bool)
    for m in range(n):
        sel = np.abs(f - m * f0_hz) <= half_width_hz
        if not sel.any():
            continue
        i = np.flatnonzero(sel)[np.argmax(mag[sel])]
        mid = np.interp((m + 0.5) * f0_hz, f, mag)
        interior = 0 < i < f.size - 1 and mag[i] >= mag[i - 1] and mag[i] >= mag[i + 1]
        out[m] = bool((interior or m == 0) and mag[i] > 2.0 * mid)
    return out


def sweep_grows(reductions, tol_percent: float = 0.5) -> tuple[bool, float]:
    """Whether the reduction never falls by more than ``tol_percent`` from one N to the next;
    returns (holds, last minus first reduction [%])."""
    r = np.asarray(reductions, float)
    return bool(np.all(np.diff(r) >= -tol_percent)), float(r[-1] - r[0])
