"""The analytic Volterra model (section 3.3, camless.volterra) on the measured tones.

The thesis compares the identified GFRFs with the analytic ones on the same measurements
(sec. 3.4.3): the analytic harmonic spectra (3.10)-(3.11) are evaluated at every measured tone's
frequency and commanded amplitude, with the same reporting rule as the Volterra strand (radius
of convergence, a shrinking tail, a predicted trajectory in the valid region); tones where the
series cannot be summed are NaN and left out of the comparison.
"""

from __future__ import annotations

import numpy as np

from camless.actuator.nonlinear import NonlinearActuator
from camless.volterra.spectra import harmonic_spectra
from camless.volterra.taylor import polynomial_system

__all__ = ["analytic_spectra"]


def analytic_spectra(model: NonlinearActuator, f_hz, amplitude_m, *, order: int = 4,
                     max_tail_ratio: float = 0.5) -> np.ndarray:
    """Order-``order`` Volterra harmonics 0..4 at paired tones, shape (T, 5) [m]; NaN where
    not reported.  The tones are grouped by amplitude (one spectra call each)."""
    f = np.asarray(f_hz, dtype=float)
    a = np.asarray(amplitude_m, dtype=float)
    if order < 4:
        raise ValueError("the comparison needs harmonics 0..4: order >= 4")
    poly = polynomial_system(model, order + 2)
    Y = np.full((f.size, 5), np.nan + 0j)
    for amp in np.unique(a):
        sel = np.flatnonzero(a == amp)
        fu, inv = np.unique(f[sel], return_inverse=True)
        sp = harmonic_spectra(poly, fu, [amp], order=order, tail_check=True,
                              max_tail_ratio=max_tail_ratio)
        Y[sel] = sp.Y[0, inv, :5]
    return Y
