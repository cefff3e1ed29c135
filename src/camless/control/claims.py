"""The thesis's claims of secs. 4.3.2-4.4.2 computed from the control strand's arrays."""

from __future__ import annotations

import numpy as np

from camless.control.cases import reduction

__all__ = ["RC_GAP_PERCENT", "harmonic_peaks", "rc_against_internal_models", "sweep_grows"]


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


#: how far (percentage points) the RC's stationary max-error reduction may fall short of the
#: high-order internal model's and still count as "a high-order internal model approach"
#: (sec. 4.3.3): the 10 points the reduction claims accept (data/control/thesis_claims.csv)
RC_GAP_PERCENT = 10.0


def rc_against_internal_models(rc_stationary_m: float, low_m: float, high_m: float,
                               rc_nonstationary_m: float, tv_low_m: float,
                               gap_percent: float = RC_GAP_PERCENT) -> dict:
    """The robust RC's claims from max errors after the transient [m] on one plant.

    Returns ``{claim: (value, holds)}``:

    - ``rc_stationary_reduces_error``: reduction of the stationary max error by the RC against
      the low-order IM, ``100 (1 - rc / low)`` [%]; holds if positive;
    - ``rc_stationary_like_high_order``: RC reduction minus the high-order IM's [percentage
      points]; holds if at least ``-gap_percent``;
    - ``rc_fails_nonstationary``: RC's nonstationary max error over the low-order time-varying
      IM's [1]; holds if above 1 (the fixed period ``L`` cannot follow the sweep).
    """
    red_rc = reduction(low_m, rc_stationary_m)
    gap = red_rc - reduction(low_m, high_m)
    ratio = rc_nonstationary_m / tv_low_m
    return {"rc_stationary_reduces_error": (red_rc, red_rc > 0),
            "rc_stationary_like_high_order": (gap, gap >= -gap_percent),
            "rc_fails_nonstationary": (ratio, ratio > 1.0)}
