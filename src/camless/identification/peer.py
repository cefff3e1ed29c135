"""Peer method for the linear block: nonlinear least squares on the phase (3.66).

``scipy.optimize.least_squares`` over the real coefficients ``P = [a_0..a_{n-1}, b_0..b_{m-1}]``
(``b_m = 1``) of (3.48), minimizing the wrapped phase error (modulo pi, as T = exp(2 j phi)
sees it), in the scaled variable ``s / omega_0`` (``omega_0`` the geometric mean of the lowest
and highest frequency; the SK fit scales by the highest).  The thesis notes that this
"needs a good initial guess as a general nonlinear least squares problem"; the benchmark starts
it from a generic guess (all poles and zeros at ``-omega_0``) and compares it with SK.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import least_squares

from camless.identification.linear_block import LinearBlock

__all__ = ["phase_least_squares"]


def phase_least_squares(omega, phi, n: int, m: int, *, omega_scale: float | None = None,
                        x0=None) -> tuple[LinearBlock, object]:
    """Fit ``G = B / A`` of orders ``(n, m)`` to the phase ``phi`` (3.66); returns the block
    (poles and zeros as found, not reassigned) and scipy's result."""
    w = np.asarray(omega, dtype=float)
    phi = np.asarray(phi, dtype=float)
    w0 = float(np.sqrt(w.min() * w.max())) if omega_scale is None else float(omega_scale)
    s = 1j * w / w0

    def unpack(x):
        a = np.append(x[:n], 1.0)               # ascending, monic
        b = np.append(x[n:], 1.0)
        return a, b

    def resid(x):
        a, b = unpack(x)
        G = np.polyval(b[::-1], s) / np.polyval(a[::-1], s)
        return 0.5 * np.angle(np.exp(2j * (np.angle(G) - phi)))

    if x0 is None:   # generic start: every root at -omega_0, i.e. (s + 1)^k
        x0 = np.concatenate([np.poly(-np.ones(n))[::-1][:-1], np.poly(-np.ones(m))[::-1][:-1]])
    sol = least_squares(resid, x0, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15,
                        max_nfev=20000)
    a, b = unpack(sol.x)
    return LinearBlock(poles=np.roots(a[::-1]) * w0, zeros=np.roots(b[::-1]) * w0), sol
