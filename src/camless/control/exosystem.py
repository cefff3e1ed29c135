"""Reference signals (4.28) and their exosystems (4.5)-(4.10).

The valve reference is ``r(t) = gamma_0 + gamma_1 cos(theta(t) + psi_1)`` with the phase
``theta(t) = int_0^t omega_1(tau) d tau`` (4.3), (4.28); the fundamental ``omega_1`` is either fixed
(stationary, sec. 4.3.3) or rises linearly (nonstationary, sec. 4.4.2).  The plant input and output
are deviations from the operating point ``x_peq`` (3.35)-(3.36), so the controller tracks
``r(t) - x_peq``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["Reference", "exosystem_matrices"]


@dataclass(frozen=True)
class Reference:
    """Reference (4.28) with a linearly varying fundamental.

    Attributes
    ----------
    offset_m : float
        ``gamma_0`` [m], absolute valve lift about which the cosine swings.
    amplitude_m : float
        ``gamma_1`` [m].
    f_start_hz : float
        ``omega_1(0) / (2 pi)`` [Hz].
    rate_hz_per_s : float
        ``d omega_1 / dt / (2 pi)`` [Hz/s]; 0 for the stationary reference.
    duration_s : float
        Length of the run [s].
    phase_rad : float
        ``psi_1`` [rad].
    """

    offset_m: float
    amplitude_m: float
    f_start_hz: float
    rate_hz_per_s: float
    duration_s: float
    phase_rad: float = 0.0

    def __post_init__(self) -> None:
        for name in ("offset_m", "amplitude_m", "f_start_hz", "duration_s"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"reference {name} must be positive and finite, got {v!r}")
        if not math.isfinite(self.rate_hz_per_s):
            raise ValueError(f"reference rate_hz_per_s must be finite, got {self.rate_hz_per_s!r}")
        if self.frequency_hz(self.duration_s) <= 0:
            raise ValueError("reference frequency must stay positive over the run")

    @property
    def stationary(self) -> bool:
        return self.rate_hz_per_s == 0.0

    def frequency_hz(self, t):
        """Instantaneous fundamental ``omega_1(t) / (2 pi)`` [Hz]."""
        return self.f_start_hz + self.rate_hz_per_s * np.asarray(t, dtype=float)

    def omega(self, t):
        """``omega_1(t)`` [rad/s]."""
        return 2.0 * np.pi * self.frequency_hz(t)

    def theta(self, t):
        """Phase ``int_0^t omega_1 d tau`` [rad], eq. (4.3) with ``theta_0 = 0``."""
        t = np.asarray(t, dtype=float)
        return 2.0 * np.pi * (self.f_start_hz * t + 0.5 * self.rate_hz_per_s * t**2)

    def value(self, t):
        """Absolute reference ``r(t)`` [m], eq. (4.28)."""
        return self.offset_m + self.amplitude_m * np.cos(self.theta(t) + self.phase_rad)

    def deviation(self, t, x_peq_m: float):
        """Plant input/output coordinates: ``r(t) - x_peq`` [m], (3.35)."""
        return self.value(t) - x_peq_m


def exosystem_matrices(omega_rad_s: float, harmonics=(1,)) -> tuple[np.ndarray, np.ndarray]:
    """Exosystem ``A_r``, ``C_r`` of (4.7)-(4.10) frozen at ``omega_1``.

    ``A_r = diag(0, A_r1, ..., A_rp)`` with ``A_rk = [[0, w_k], [-w_k, 0]]``, ``w_k = k omega_1``;
    ``C_r = [1, 1, 0, 1, 0, ...]``.

    Returns
    -------
    A_r : ndarray, shape (1 + 2 p, 1 + 2 p)
    C_r : ndarray, shape (1, 1 + 2 p)
    """
    ks = list(harmonics)
    n = 1 + 2 * len(ks)
    A = np.zeros((n, n))
    C = np.zeros((1, n))
    C[0, 0] = 1.0
    for i, k in enumerate(ks):
        j = 1 + 2 * i
        w = k * omega_rad_s
        A[j, j + 1] = w
        A[j + 1, j] = -w
        C[0, j] = 1.0
    return A, C
