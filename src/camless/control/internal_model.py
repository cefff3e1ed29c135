"""Internal models (4.26), (4.33) as block-diagonal 2x2 rotations with an exact ZOH per block.

A low-order internal model contains the exosystem's poles ``{0, +-j omega_1}`` (sec. 4.3.3); the
high-order one has a pole at every n-fold sum ``omega_k1 + ... + omega_kn`` of the reference
frequencies ``{0, +-omega_1}`` for ``n <= N`` (4.26), i.e. at ``0, +-j omega_1, ...,
+-j N omega_1``.
Each harmonic ``k`` is one rotation block

    A_k = [[0, k w], [-k w, 0]],  B_k = [0, k w]^T,

(the input scaled by ``k w`` so that every block's state is in the error's unit, which keeps the
LMIs of :mod:`camless.control.lmi` well conditioned), and the DC pole is an integrator
``x' = w_dc e``.  Discretization is exact per block (zero-order hold)::

    Phi_k = [[cos kwT, sin kwT], [-sin kwT, cos kwT]],
    Gam_k = [1 - cos kwT, sin kwT]^T,

so the discrete poles are exactly ``exp(+-j k w T)`` on the unit circle.  The internal model is
never formed as one characteristic polynomial: at 10 kHz and high order its roots are
ill-conditioned and leave the unit circle.  For the time-varying internal model (4.33) ``w`` is
the measured ``omega_1(t)``, frozen over each sample.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["InternalModel", "nfold_sum_multiples"]


def nfold_sum_multiples(reference_harmonics, order: int) -> tuple[int, ...]:
    """Non-negative multiples of ``omega_1`` reached by n-fold sums, ``n = 1..order`` (4.26).

    Parameters
    ----------
    reference_harmonics : iterable of int
        Harmonics ``k`` of the reference (4.4) (``(1,)`` for (4.28)); 0 is always included.
    order : int
        Volterra order ``N`` of (4.26).

    Returns
    -------
    tuple of int
        Sorted multiples, ``(0, 1, ..., N)`` for ``reference_harmonics = (1,)``.
    """
    if order < 1:
        raise ValueError(f"internal-model order N must be >= 1, got {order}")
    base = {0} | {int(k) for k in reference_harmonics} | {-int(k) for k in reference_harmonics}
    reach = set(base)
    sums = set(base)
    for _ in range(order - 1):
        sums = {a + b for a in sums for b in base}
        reach |= sums
    return tuple(sorted(k for k in reach if k >= 0))


@dataclass(frozen=True)
class InternalModel:
    """Internal model with an integrator and one rotation block per harmonic multiple.

    Attributes
    ----------
    multiples : tuple of int
        Harmonic multiples ``k`` of ``omega_1`` (0 = integrator), e.g. ``(0, 1)`` (low order)
        or ``(0, 1, ..., N)`` (high order, (4.26)).
    dc_gain_per_s : float
        Input gain ``w_dc`` of the integrator [1/s] (a state scaling, no effect on the poles).
    """

    multiples: tuple[int, ...]
    dc_gain_per_s: float = 2 * math.pi * 10.0

    def __post_init__(self) -> None:
        m = tuple(int(k) for k in self.multiples)
        if len(set(m)) != len(m) or any(k < 0 for k in m) or not m:
            raise ValueError(f"internal-model multiples must be distinct and >= 0, got {m}")
        object.__setattr__(self, "multiples", tuple(sorted(m)))

    @classmethod
    def low_order(cls, **kw) -> InternalModel:
        """The exosystem's own poles ``{0, +-j omega_1}`` (sec. 4.3.3)."""
        return cls((0, 1), **kw)

    @classmethod
    def high_order(cls, order: int, **kw) -> InternalModel:
        """Poles at every n-fold sum of ``{0, +-omega_1}``, ``n <= order`` (4.26)."""
        return cls(nfold_sum_multiples((1,), order), **kw)

    @property
    def has_integrator(self) -> bool:
        return self.multiples[0] == 0

    @property
    def rotations(self) -> tuple[int, ...]:
        return tuple(k for k in self.multiples if k > 0)

    @property
    def n_states(self) -> int:
        return int(self.has_integrator) + 2 * len(self.rotations)

    def continuous(self, omega_rad_s: float) -> tuple[np.ndarray, np.ndarray]:
        """``A_im``, ``B_im`` of the continuous internal model frozen at ``omega_1``."""
        n = self.n_states
        A = np.zeros((n, n))
        B = np.zeros((n, 1))
        j = 0
        if self.has_integrator:
            B[0, 0] = self.dc_gain_per_s
            j = 1
        for k in self.rotations:
            w = k * omega_rad_s
            A[j, j + 1] = w
            A[j + 1, j] = -w
            B[j + 1, 0] = w
            j += 2
        return A, B

    def discrete(self, omega_rad_s: float, dt_s: float) -> tuple[np.ndarray, np.ndarray]:
        """``Phi_im``, ``Gam_im``: exact zero-order hold of each block at sample time ``dt_s``."""
        n = self.n_states
        Phi = np.zeros((n, n))
        Gam = np.zeros((n, 1))
        j = 0
        if self.has_integrator:
            Phi[0, 0] = 1.0
            Gam[0, 0] = self.dc_gain_per_s * dt_s
            j = 1
        for k in self.rotations:
            w = k * omega_rad_s
            c, s = math.cos(w * dt_s), math.sin(w * dt_s)
            Phi[j:j + 2, j:j + 2] = [[c, s], [-s, c]]
            Gam[j, 0] = 1.0 - c
            Gam[j + 1, 0] = s
            j += 2
        return Phi, Gam

    def poles(self, omega_rad_s: float) -> np.ndarray:
        """Continuous poles ``0, +-j k omega_1`` [1/s]."""
        p = [0.0] if self.has_integrator else []
        for k in self.rotations:
            p += [1j * k * omega_rad_s, -1j * k * omega_rad_s]
        return np.array(p, dtype=complex)
