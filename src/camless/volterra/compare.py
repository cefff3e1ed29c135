"""Model-versus-simulation errors of the harmonic spectra (issue item 6, Fig. 3.6)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["AmplitudeConvergence", "HarmonicErrors", "amplitude_convergence",
           "expected_error_power", "harmonic_errors"]


@dataclass(frozen=True)
class HarmonicErrors:
    """Error of each harmonic of the order-N Volterra model against a simulation, per order.

    Attributes
    ----------
    orders : ndarray, shape (N,)
        Truncation orders 1..N.
    harmonics : ndarray, shape (H,)
        Harmonics 0..N.
    relative_median, relative_max : ndarray, shape (N, H)
        Median / max over frequency of ``|Y_model - Y_sim| / |Y_sim|`` for that harmonic.
    fundamental_median, fundamental_max : ndarray, shape (N, H)
        Same with the error normalized by the simulated fundamental ``|Y_sim(j w)|``.
    n_frequencies : ndarray of int, shape (N, H)
        Frequencies compared (tones valid in both model and simulation).
    """

    orders: np.ndarray
    harmonics: np.ndarray
    relative_median: np.ndarray
    relative_max: np.ndarray
    fundamental_median: np.ndarray
    fundamental_max: np.ndarray
    n_frequencies: np.ndarray


def harmonic_errors(Y_by_order: np.ndarray, Y_sim: np.ndarray, model_valid: np.ndarray,
                    sim_valid: np.ndarray) -> HarmonicErrors:
    """Errors of the spectra truncated at every order 1..N against simulated harmonics.

    Parameters
    ----------
    Y_by_order : ndarray of complex, shape (N, F, N + 1)
        Order contributions of :class:`~camless.volterra.spectra.HarmonicSpectra` at one
        amplitude.
    Y_sim : ndarray of complex, shape (F, >= N + 1)
        Simulated harmonics at the same amplitude and frequencies.
    model_valid, sim_valid : ndarray of bool, shape (F,)
        Tones the series may be summed at (``HarmonicSpectra.reported``) / with a valid
        simulated steady state.

    Returns
    -------
    HarmonicErrors
        Harmonics a truncation order cannot produce (m > n) are compared too: their model
        value is 0, so the error is the harmonic itself.
    """
    Yn = np.asarray(Y_by_order)
    N = Yn.shape[0]
    H = N + 1
    ok = np.asarray(model_valid, bool) & np.asarray(sim_valid, bool)
    if not ok.any():
        raise ValueError("no frequency is valid in both the model and the simulation")
    sim = np.asarray(Y_sim)[ok, :H]
    partial = np.cumsum(Yn[:, ok, :], axis=0)  # (N, F_ok, H)
    err = np.abs(partial - sim[None])
    rel = err / np.abs(sim)[None]
    fund = err / np.abs(sim[:, 1])[None, :, None]
    return HarmonicErrors(
        orders=np.arange(1, N + 1), harmonics=np.arange(H),
        relative_median=np.median(rel, axis=1), relative_max=rel.max(axis=1),
        fundamental_median=np.median(fund, axis=1), fundamental_max=fund.max(axis=1),
        n_frequencies=np.full((N, H), int(ok.sum())))


def expected_error_power(order: int, harmonic: int) -> int:
    """Power of the amplitude with which the order-N truncation error of harmonic m shrinks:
    the smallest omitted order n > N that contributes to m (n >= m, n - m even, (3.10))."""
    n = order + 1
    while (n - harmonic) % 2 or n < harmonic:
        n += 1
    return n


@dataclass(frozen=True)
class AmplitudeConvergence:
    """Log-log slopes of the truncation error against the input amplitude (issue item 6).

    Attributes
    ----------
    orders : ndarray, shape (N,)
    harmonics : ndarray, shape (N + 1,)
    slope : ndarray, shape (N, N + 1, F)
        Least-squares slope of ``log |Y_model,N(jmw) - Y_sim(jmw)|`` against ``log A``.
    expected : ndarray of int, shape (N, N + 1)
        :func:`expected_error_power` of each (N, m).
    error : ndarray, shape (N, N + 1, K, F)
        The errors fitted [units of Y].
    """

    orders: np.ndarray
    harmonics: np.ndarray
    slope: np.ndarray
    expected: np.ndarray
    error: np.ndarray

    @property
    def max_deviation(self) -> float:
        """Largest ``|slope - expected|`` over orders, harmonics and frequencies."""
        return float(np.max(np.abs(self.slope - self.expected[..., None])))


def amplitude_convergence(Y_by_order: np.ndarray, Y_sim: np.ndarray,
                          amplitude: np.ndarray) -> AmplitudeConvergence:
    """Slopes of the truncation error of every order and harmonic over small amplitudes.

    Parameters
    ----------
    Y_by_order : ndarray of complex, shape (N, K, F, N + 1)
        Order contributions of :class:`~camless.volterra.spectra.HarmonicSpectra`.
    Y_sim : ndarray of complex, shape (K, F, >= N + 1)
        Simulated harmonics on the same amplitudes and frequencies (all valid).
    amplitude : ndarray, shape (K,)
        Input amplitudes [m], at least two, distinct.
    """
    Yn = np.asarray(Y_by_order)
    N = Yn.shape[0]
    amp = np.asarray(amplitude, dtype=float)
    if amp.size < 2 or np.unique(amp).size != amp.size:
        raise ValueError("need at least two distinct amplitudes")
    sim = np.asarray(Y_sim)[..., :N + 1]
    if not np.all(np.isfinite(sim)):
        raise ValueError("the simulated harmonics must all be valid")
    partial = np.cumsum(Yn, axis=0)  # (N, K, F, H)
    err = np.abs(partial - sim[None])  # (N, K, F, H)
    err = np.moveaxis(err, -1, 1)  # (N, H, K, F)
    x = np.log(amp) - np.log(amp).mean()
    ly = np.log(err)
    slope = np.einsum("k,nhkf->nhf", x, ly - ly.mean(axis=2, keepdims=True)) / (x @ x)
    expected = np.array([[expected_error_power(n, m) for m in range(N + 1)]
                         for n in range(1, N + 1)])
    return AmplitudeConvergence(orders=np.arange(1, N + 1), harmonics=np.arange(N + 1),
                                slope=slope, expected=expected, error=err)
