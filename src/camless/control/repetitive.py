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
delay-line loop), evaluated against the plant the controller is judged on.

:meth:`RepetitiveController.matrices` realizes (4.27) as a discrete state-space system (a shift
register of ``L + m`` past values of the delay-line signal ``w = e + Q z^-L w``, the binomial FIR
taps of ``Q``, and the causal ``M_c = z^-(delta - m) M`` from its polynomials), so that the
sampled-data loop's eigenvalues follow from :func:`camless.control.design.closed_loop_eigenvalues`
like those of the other designs.  The realization is built from the poles/zeros and the first
Markov parameter, independently of the transfer-function evaluation
:meth:`RepetitiveController.frequency_response` it must agree with.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eig
from scipy.signal import tf2ss
from scipy.stats import binom

from camless.control.design_model import DesignModel, siso_response

__all__ = ["RepetitiveController", "binomial_order", "discrete_zeros", "repetitive_data",
           "repetitive_design", "repetitive_from_artifact"]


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
        return siso_response(self.Phi, self.Gamma, self.C, self._z(f_hz))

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

    def q_taps(self) -> np.ndarray:
        """Taps of the causal ``Q_c = (1 + z^-1)^(2m) / 4^m = z^-m Q``, lags ``0..2m`` (binomial
        weights, computed without overflow)."""
        m = self.q_order
        return binom.pmf(np.arange(2 * m + 1), 2 * m, 0.5)

    def m_causal_tf(self) -> tuple[np.ndarray, np.ndarray]:
        """``M_c(z) = z^-(delta - m) M(z)`` as ``(num, den)`` in descending powers of ``z``.

        With ``G(z) = g prod_i (z - z_i) / det(zI - Phi)`` (``g = C Phi^(r-1) Gamma``, ``r`` the
        relative degree), ``M = det(zI - Phi) prod_u (z^-1 - conj z_u) / (g prod_a (z - z_a)
        prod_u |1 - z_u|^2)``; ``num`` and ``den`` have equal degree ``n + n_u`` (biproper).
        """
        n = self.Phi.shape[0]
        zu, za = self.zeros_reflected, self.zeros_cancelled
        r = n - zu.size - za.size
        g = float((self.C @ np.linalg.matrix_power(self.Phi, r - 1) @ self.Gamma)[0, 0])
        num = np.poly(self.Phi).astype(complex)
        for z0 in zu:
            num = np.convolve(num, [-np.conj(z0), 1.0])  # 1 - conj(z_u) z
        den = g * np.prod(np.abs(1.0 - zu) ** 2) * np.atleast_1d(np.poly(za)).astype(complex)
        den = np.concatenate([den, np.zeros(self.delta - self.q_order + zu.size)])
        if np.max(np.abs(num.imag)) > 1e-9 * np.max(np.abs(num)) or \
                np.max(np.abs(den.imag)) > 1e-9 * np.max(np.abs(den)):
            raise ValueError("M_c: zeros not closed under conjugation")
        return num.real, den.real

    def matrices(self, omega: float | None = None) -> tuple[np.ndarray, ...]:
        """Discrete realization ``(A_c, B_c, C_c, D_c)`` of (4.27) from ``e`` [mm] to ``u`` [mm].

        State ``[w_{k-1}, ..., w_{k-L-m}, x_M]``: the delay line's signal ``w = e + Q z^-L w``
        (``Q z^-L = z^-(L-m) (1 + z^-1)^(2m) / 4^m``, causal) and the states of ``M_c``;
        ``u = K_r M_c Q_c z^-(L - delta) w`` with ``Q_c = (1 + z^-1)^(2m) / 4^m``.  ``omega`` is
        ignored (time invariant; the signature matches
        :meth:`camless.control.design.Controller.matrices`).
        """
        L, m, d = self.period_samples, self.q_order, self.delta
        if L - m < 1:
            raise ValueError(f"RC realization needs L - m >= 1, got L = {L}, m = {m}")
        q = self.q_taps()
        N = L + m  # register length: largest lag of w is L - m + 2m
        h_v = np.zeros(N)
        h_v[L - m - 1:L + m] = q  # w_k = e_k + h_v . X_k (lags L-m .. L+m)
        c_r = np.zeros(N)  # r_k = Q_c z^-(L-delta) w: lags L-delta .. L-delta+2m
        d_r = 0.0
        for j, qj in enumerate(q):
            lag = L - d + j
            if lag == 0:
                d_r = qj
            else:
                c_r[lag - 1] += qj
        c_r = c_r + d_r * h_v  # r_k = c_r . X_k + d_r e_k
        a, b, c, dm = tf2ss(*self.m_causal_tf())
        nm = a.shape[0]
        A = np.zeros((N + nm, N + nm))
        A[1:N, :N - 1] = np.eye(N - 1)
        A[0, :N] = h_v
        A[N:, :N] = np.outer(b[:, 0], c_r)
        A[N:, N:] = a
        B = np.zeros((N + nm, 1))
        B[0, 0] = 1.0
        B[N:, 0] = b[:, 0] * d_r
        Cc = self.gain * np.concatenate([dm[0, 0] * c_r, c[0]])[None, :]
        D = np.array([[self.gain * dm[0, 0] * d_r]])
        return A, B, Cc, D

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


def repetitive_data(rc: RepetitiveController, prefix: str = "rc/") -> dict:
    """The RC's ingredients as :class:`camless.artifacts.Data` (``prefix`` + name), enough for
    :func:`repetitive_from_artifact` to rebuild it."""
    from camless.artifacts import Data

    d = {
        "dt": Data(rc.dt_s, "s", "controller sample time"),
        "period_samples": Data(rc.period_samples, "1", "L of (4.27)"),
        "gain": Data(rc.gain, "1", "K_r of (4.27)"),
        "q_order": Data(rc.q_order, "1", "Q = cos(theta/2)^(2m), m"),
        "delta": Data(rc.delta, "1", "z^delta of (4.27)"),
        "zeros_reflected": Data(rc.zeros_reflected, "1", "ZOH zeros not cancelled (ZPETC)"),
        "zeros_cancelled": Data(rc.zeros_cancelled, "1", "ZOH zeros cancelled"),
        "Phi": Data(rc.Phi, "1", "design model ZOH Phi"),
        "Gamma": Data(rc.Gamma, "scaled state per mm", "design model ZOH Gamma"),
        "C": Data(rc.C, "mm per scaled state", "design model output row"),
        "design_model": Data(rc.design_model, "", "design model name:sha256"),
    }
    return {prefix + k: v for k, v in d.items()}


def repetitive_from_artifact(art, prefix: str = "rc/") -> RepetitiveController:
    """Rebuild a :class:`RepetitiveController` from an artifact written with
    :func:`repetitive_data`."""
    g = lambda k: art[prefix + k]  # noqa: E731
    dm = g("design_model")
    return RepetitiveController(
        dt_s=float(g("dt")), period_samples=int(g("period_samples")), gain=float(g("gain")),
        q_order=int(g("q_order")), delta=int(g("delta")),
        zeros_cancelled=np.atleast_1d(np.asarray(g("zeros_cancelled"))).astype(complex),
        zeros_reflected=np.atleast_1d(np.asarray(g("zeros_reflected"))).astype(complex),
        Phi=np.atleast_2d(g("Phi")), Gamma=np.asarray(g("Gamma")).reshape(-1, 1),
        C=np.asarray(g("C")).reshape(1, -1),
        design_model=dm.decode() if isinstance(dm, bytes) else str(dm))
