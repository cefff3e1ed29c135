"""Tracking-error GFRFs of the nonlinear feedback loop, (4.20)-(4.24), and the error spectrum they
predict at the reference's harmonics, (4.16)-(4.17).

With the controller ``C`` and the plant GFRFs ``H_n`` (:func:`camless.volterra.gfrf.gfrf`),
``P_n = prod_i C(j w_i) H_n`` (4.20).  At an internal-model frequency ``C`` is infinite and
``F_1 = 0``, so the products are regrouped around the finite closed-loop quantities
``F_1 = 1 / (1 + C H_1)`` and ``U_1 = C F_1 = 1 / (1/C + H_1)``::

    F_2(w1, w2) = -F_1(w1 + w2) H_2(w1, w2) U_1(w1) U_1(w2)                       (4.22)-(4.23)
    U_2(w1, w2) = C(w1 + w2) F_2(w1, w2) = -U_1(w1 + w2) H_2(w1, w2) U_1(w1) U_1(w2)
    F_3 = -F_1(w1+w2+w3) [U_1 U_1 U_1 H_3 + 2/3 sum_i U_1(w_i) U_2(w_j, w_k) H_2(w_i, w_j + w_k)]
                                                                                          (4.24)

which equal (4.21)-(4.24) wherever ``C`` is finite.  ``1/C`` comes from the stable sampled-data
closed loop (``1/C = F_1d / U_1d`` of the discrete loop, exactly 0 at the internal-model poles);
the sampled controller acts on the continuous plant through the zero-order hold, so
``C(jw) = C(e^{jw dt}) (1 - e^{-jw dt}) / (jw dt)`` (the fundamental of the held output; images
at ``w +- 2 pi k / dt`` are neglected).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from camless.control.design import Controller, closed_loop_matrix
from camless.control.design_model import resolvent

__all__ = ["ErrorGFRF", "inverse_controller", "predicted_error_spectrum"]


def inverse_controller(ctrl: Controller, omega: float, Phi_p, Gamma_p, C_p, f_hz) -> np.ndarray:
    """``1 / C(jw)`` of the held controller (ZOH factor included), finite everywhere."""
    Ac, Bc, Cc, _ = ctrl.matrices(omega)  # D_c = 0 for an internal-model design
    n, m = Phi_p.shape[0], Ac.shape[0]
    A = closed_loop_matrix(ctrl, omega, Phi_p, Gamma_p, C_p)
    B = np.concatenate([np.zeros(n), Bc[:, 0]])[:, None]     # r enters through e = r - y
    Ce = np.concatenate([-C_p[0], np.zeros(m)])              # e = r - C_p x (+ r)
    Cu = np.concatenate([np.zeros(n), Cc[0]])
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    z = np.exp(2j * np.pi * f * ctrl.dt_s)
    X = resolvent(A, B, z)[..., 0]
    F1d = 1.0 + X @ Ce
    U1d = X @ Cu
    wdt = 2 * np.pi * f * ctrl.dt_s
    with np.errstate(invalid="ignore", divide="ignore"):
        zoh = np.where(wdt == 0, 1.0, (1 - np.exp(-1j * wdt)) / (1j * wdt))
    return F1d / U1d / zoh


@dataclass(frozen=True)
class ErrorGFRF:
    """Error GFRFs of one controller on one plant (plant GFRFs from a polynomial system).

    Attributes
    ----------
    ctrl : Controller
    omega : float
        Speed at which the controller is frozen [rad/s].
    poly : camless.volterra.taylor.PolynomialSystem
        Plant (input, output in mm).
    Phi_p, Gamma_p, C_p : ndarray
        ZOH of the plant's linearization (for ``1/C``).
    """

    ctrl: Controller
    omega: float
    poly: object
    Phi_p: np.ndarray
    Gamma_p: np.ndarray
    C_p: np.ndarray

    def _h(self, *f):
        from camless.volterra.gfrf import gfrf

        return gfrf(self.poly, np.stack(np.broadcast_arrays(*[np.asarray(x, float) for x in f]),
                                        axis=-1))

    def _inv_c(self, f):
        f = np.asarray(f, dtype=float)
        # 1/C is Hermitian: evaluate at |f| and conjugate for negative frequencies
        v = inverse_controller(self.ctrl, self.omega, self.Phi_p, self.Gamma_p, self.C_p,
                               np.abs(f).ravel()).reshape(f.shape)
        return np.where(f < 0, np.conj(v), v)

    def F1(self, f):
        """``F_1 = 1 / (1 + C H_1)`` (4.21)."""
        ic = self._inv_c(f)
        return ic / (ic + self._h(f))

    def U1(self, f):
        """``U_1 = C F_1`` (reference to control input)."""
        return 1.0 / (self._inv_c(f) + self._h(f))

    def F2(self, f1, f2):
        """(4.22)-(4.23)."""
        return -self.F1(np.add(f1, f2)) * self._h(f1, f2) * self.U1(f1) * self.U1(f2)

    def U2(self, f1, f2):
        return -self.U1(np.add(f1, f2)) * self._h(f1, f2) * self.U1(f1) * self.U1(f2)

    def F3(self, f1, f2, f3):
        """(4.22), (4.24)."""
        s = np.add(np.add(f1, f2), f3)
        q = self.U1(f1) * self.U1(f2) * self.U1(f3) * self._h(f1, f2, f3)
        for a, b, c in ((f1, f2, f3), (f2, f1, f3), (f3, f1, f2)):
            q = q + 2.0 / 3.0 * self.U1(a) * self.U2(b, c) * self._h(a, np.add(b, c))
        return -self.F1(s) * q

    def F(self, n: int, *f):
        return (self.F1, self.F2, self.F3)[n - 1](*f)


def predicted_error_spectrum(egfrf: ErrorGFRF, f1_hz: float, A: dict, n_harmonics: int,
                             order: int) -> np.ndarray:
    """``E_n(j m w_1)`` of (4.16) for ``m = 0..n_harmonics`` and ``n = 1..order``.

    Parameters
    ----------
    A : dict
        Reference components ``{k: A_k}`` of ``r = 1/2 sum_k A_k e^{j k w_1 t}`` (4.13), ``k`` in
        ``-p..p`` (conjugate pairs).

    Returns
    -------
    ndarray of complex, shape (order, n_harmonics + 1)
        ``E[n - 1, m]``; the error's complex amplitude at harmonic ``m >= 1`` is
        ``sum_n E[n-1, m]`` and its mean ``sum_n E[n-1, 0] / 2``.
    """
    ks = sorted(A)
    E = np.zeros((order, n_harmonics + 1), dtype=complex)
    for n in range(1, order + 1):
        for tup in itertools.product(ks, repeat=n):
            m = sum(tup)
            if not 0 <= m <= n_harmonics:
                continue
            amp = np.prod([A[k] for k in tup])
            if amp == 0:
                continue
            f = [np.array(k * f1_hz, dtype=float) for k in tup]
            E[n - 1, m] += egfrf.F(n, *f) * amp / 2 ** (n - 1)
    return E
