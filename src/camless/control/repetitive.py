"""Robust repetitive control (4.27) with a ZPETC-type ``M`` and a zero-phase low-pass ``Q``.

    C(z^-1) = K_r M(z^-1) Q(z^-1) z^delta z^-L / (1 - Q(z^-1) z^-L),   L = period / dt.

``M`` is the zero-phase-error tracking inverse of the design model's ZOH
``G(z) = g z^-d B_a B_u / A`` (Tomizuka's ZPETC): the acceptable zeros ``B_a`` (inside the unit
circle with positive real part) are cancelled, the others ``B_u`` replaced by their reflection,
so that ``M G = |B_u(e^{j theta})|^2 / B_u(1)^2`` is real and at most 1 -- zero phase.  ``z^delta``
absorbs the non-causal part of ``M Q`` (``delta`` is at most ``L``).  ``Q`` is the zero-phase
binomial filter ``((z + 2 + z^-1) / 4)^m``, ``m`` set by the -6 dB cutoff.

With ``Q = 1`` the controller has infinite gain at every harmonic of ``1/(L dt)``; with the
low-pass ``Q`` the peaks shrink with frequency (Fig. 4.3).  Because the inner-loop plant ``G`` is
stable, the loop is stable if ``max_theta |Q (1 - K_r M G_true)| < 1`` (small gain on the
delay-line loop), evaluated against the plant the controller is judged on.  Only the frequency
response is formed; the controller is analysed, not simulated (its ~10^3 delay states are not
part of the compiled loop).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eig

from camless.control.design_model import DesignModel

__all__ = ["RepetitiveController", "binomial_order", "discrete_zeros", "repetitive_design"]


def discrete_zeros(Phi, Gamma, C) -> np.ndarray:
    """Finite transmission zeros of ``(Phi, Gamma, C, 0)`` (generalized eigenvalues)."""
    n = Phi.shape[0]
    a = np.block([[Phi, Gamma], [C, np.zeros((1, 1))]])
    b = np.zeros((n + 1, n + 1))
    b[:n, :n] = np.eye(n)
    w = eig(a, b, right=False)
    return w[np.isfinite(w)]


def binomial_order(cutoff_hz: float, dt_s: float) -> int:
    """``m`` with ``cos(pi f dt)^(2m) = 1/2`` at ``f = cutoff_hz`` (rounded up)."""
    c = np.cos(np.pi * cutoff_hz * dt_s)
    return int(np.ceil(np.log(0.5) / (2.0 * np.log(c))))


@dataclass(frozen=True)
class RepetitiveController:
    """Robust RC (4.27), kept as its ingredients (frequency responses are formed on demand).

    Attributes
    ----------
    dt_s, period_samples, gain, q_order, delta : as in (4.27)
    zeros_cancelled, zeros_reflected : ndarray
        Acceptable / unacceptable zeros of the design model's ZOH.
    Phi, Gamma, C : ndarray
        The design model's ZOH.
    design_model : str
    """

    dt_s: float
    period_samples: int
    gain: float
    q_order: int
    delta: int
    zeros_cancelled: np.ndarray
    zeros_reflected: np.ndarray
    Phi: np.ndarray
    Gamma: np.ndarray
    C: np.ndarray
    design_model: str

    def _z(self, f_hz):
        return np.exp(2j * np.pi * np.asarray(f_hz, float) * self.dt_s)

    def plant(self, f_hz) -> np.ndarray:
        """Design model's ``G(e^{j theta})``."""
        z = self._z(f_hz)
        n = self.Phi.shape[0]
        X = np.linalg.solve(z[:, None, None] * np.eye(n) - self.Phi,
                            np.broadcast_to(self.Gamma, (z.size,) + self.Gamma.shape))
        return (self.C @ X)[:, 0, 0]

    def q(self, f_hz) -> np.ndarray:
        """``Q(e^{j theta}) = cos(theta/2)^(2m)`` (real, zero phase)."""
        return np.cos(np.pi * np.asarray(f_hz, float) * self.dt_s) ** (2 * self.q_order)

    def mg(self, f_hz) -> np.ndarray:
        """``M G`` of the ZPETC on the design model: ``prod |e^{jt} - z_u|^2 / |1 - z_u|^2``."""
        z = self._z(f_hz)
        out = np.ones(z.shape)
        for zu in self.zeros_reflected:
            out = out * np.abs(z - zu) ** 2 / abs(1.0 - zu) ** 2
        return out

    def m(self, f_hz) -> np.ndarray:
        """``M(e^{j theta})`` including ``z^delta`` (i.e. ``M G / G``)."""
        return self.mg(f_hz) / self.plant(f_hz)

    def frequency_response(self, f_hz) -> np.ndarray:
        """``C(e^{j theta})`` of (4.27)."""
        z = self._z(f_hz)
        qz = self.q(f_hz) * z ** (-self.period_samples)
        return self.gain * self.m(f_hz) * qz / (1.0 - qz)

    def small_gain_index(self, f_hz, g_true) -> float:
        """``max |Q (1 - K_r M G_true)|``; below 1 proves closed-loop stability."""
        return float(np.max(np.abs(self.q(f_hz) * (1.0 - self.gain * self.m(f_hz) * g_true))))


def repetitive_design(model: DesignModel, dt_s: float, period_s: float, gain: float,
                      q_cutoff_hz: float) -> RepetitiveController:
    """RC (4.27) for a reference of period ``period_s`` on the design model's ZOH."""
    from camless.control.design import DesignError

    L = int(round(period_s / dt_s))
    if abs(L * dt_s - period_s) > 1e-9 * period_s:
        raise DesignError(f"repetitive control: period {period_s} s is not a whole number of "
                          f"samples of {dt_s} s")
    if not 0 < gain < 2:
        raise DesignError(f"repetitive control gain K_r must lie in (0, 2), got {gain}")
    Phi, Gamma = model.discrete(dt_s)
    zs = discrete_zeros(Phi, Gamma, model.C)
    ok = (np.abs(zs) < 1.0) & (zs.real > 0)
    m = binomial_order(q_cutoff_hz, dt_s)
    n_zeros = zs.size
    delta = model.n - n_zeros + int(np.sum(~ok)) + m  # causality: relative degree + B_u + Q
    if delta > L:
        raise DesignError(f"repetitive control: z^delta with delta = {delta} exceeds the period "
                          f"L = {L}; raise q_cutoff_hz")
    return RepetitiveController(dt_s=dt_s, period_samples=L, gain=gain, q_order=m, delta=delta,
                                zeros_cancelled=zs[ok], zeros_reflected=zs[~ok], Phi=Phi,
                                Gamma=Gamma, C=model.C,
                                design_model=f"{model.name}:{model.sha256}")
