"""Thesis claims of the actuator strand computed from its artifacts."""

from __future__ import annotations

import numpy as np

__all__ = ["h1_resonance_claims"]


def h1_resonance_claims(f_hz: np.ndarray, h1: np.ndarray) -> dict[str, float]:
    """Claims on the first-order GFRF (Fig. 3.5a).

    ``h1_resonance_frequency``: frequency [Hz] of the largest ``|H1|`` on the stored grid,
    refined by a parabola through the three points around the grid maximum (in log-magnitude).
    """
    mag = np.abs(np.asarray(h1))
    f = np.asarray(f_hz, dtype=float)
    i = int(np.argmax(mag))
    if 0 < i < mag.size - 1:
        y0, y1, y2 = np.log(mag[i - 1 : i + 2])
        denom = y0 - 2 * y1 + y2
        shift = 0.5 * (y0 - y2) / denom if denom != 0 else 0.0
        f_peak = f[i] + shift * (f[i + 1] - f[i - 1]) / 2
    else:
        f_peak = f[i]
    return {"h1_resonance_frequency": float(f_peak)}
