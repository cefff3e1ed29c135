"""Model-versus-simulation errors of the harmonic spectra per truncation order (Fig. 3.6)."""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

__all__ = ["SIM_ACCURACY", "AmplitudeConvergence", "HarmonicErrors", "amplitude_convergence",
           "estimate_exceedance", "expected_error_power", "harmonic_errors"]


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
                    sim_valid: np.ndarray, n_orders: int | None = None) -> HarmonicErrors:
    """Errors of the spectra truncated at every order 1..N against simulated harmonics.

    Parameters
    ----------
    Y_by_order : ndarray of complex, shape (>= N, F, H)
        Order contributions at one amplitude (harmonics 0..H - 1), e.g.
        :attr:`~camless.volterra.spectra.HarmonicSpectra.Y_by_order` ``[:, k]`` (H = N + 1).
    Y_sim : ndarray of complex, shape (F, >= H)
        Simulated harmonics at the same amplitude and frequencies.
    model_valid : ndarray of bool, shape (F,) or (N, F)
        Tones the series may be summed at, for all orders or per order N (e.g.
        :attr:`~camless.volterra.spectra.AdaptiveSpectra.converges_by_order`).
    sim_valid : ndarray of bool, shape (F,)
        Tones with a valid simulated steady state.
    n_orders : int, optional
        N (default ``Y_by_order.shape[0]``).

    Returns
    -------
    HarmonicErrors
        Harmonics a truncation order cannot produce (m > n) are compared too: their model
        value is 0, so the error is the harmonic itself.  NaN for an order with no tone valid
        in both.
    """
    Yn = np.asarray(Y_by_order)
    N = Yn.shape[0] if n_orders is None else int(n_orders)
    H = Yn.shape[-1]
    mv = np.asarray(model_valid, bool)
    mv = np.broadcast_to(mv, (N,) + mv.shape[-1:]) if mv.ndim == 1 else mv[:N]
    ok = mv & np.asarray(sim_valid, bool)[None]  # (N, F)
    if not ok.any():
        raise ValueError("no frequency is valid in both the model and the simulation")
    sim = np.asarray(Y_sim)[:, :H]
    partial = np.cumsum(Yn[:N], axis=0)  # (N, F, H)
    with np.errstate(divide="ignore", invalid="ignore"):
        err = np.abs(partial - sim[None])
        rel = np.where(ok[..., None], err / np.abs(sim)[None], np.nan)
        fund = np.where(ok[..., None], err / np.abs(sim[:, 1])[None, :, None], np.nan)
    out = {}
    for name, arr in (("relative", rel), ("fundamental", fund)):
        with warnings.catch_warnings():  # an order with no valid tone: NaN
            warnings.simplefilter("ignore", RuntimeWarning)
            out[f"{name}_median"] = np.nanmedian(arr, axis=1)
            out[f"{name}_max"] = np.nanmax(arr, axis=1)
    return HarmonicErrors(
        orders=np.arange(1, N + 1), harmonics=np.arange(H),
        relative_median=out["relative_median"], relative_max=out["relative_max"],
        fundamental_median=out["fundamental_median"], fundamental_max=out["fundamental_max"],
        n_frequencies=np.repeat(ok.sum(axis=1)[:, None], H, axis=1).astype(int))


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


#: accuracy of the simulated harmonics relative to the simulated fundamental (RK4 at 20 kHz
#: and successive periods equal to 1e-9 leave Y1 ~1e-7 off: tests/actuator/test_simulate.py);
#: model errors below it cannot be resolved
SIM_ACCURACY = 1e-6


def estimate_exceedance(Y_model: np.ndarray, error_estimate: np.ndarray, Y_sim: np.ndarray,
                        valid: np.ndarray, sim_accuracy: float = SIM_ACCURACY) -> np.ndarray:
    """How far the simulated error exceeds the a-posteriori error estimate, per harmonic.

    ``|Y_model - Y_sim| / (E + sim_accuracy |Y_sim(jw)|)``: at most 1 where the estimate ``E``
    (:func:`~camless.volterra.spectra.truncation_error_estimate`) bounds the error the
    simulation can resolve.

    Parameters
    ----------
    Y_model, error_estimate : ndarray, shape (..., F, H + 1)
        Spectra at the chosen orders and their estimates [m].
    Y_sim : ndarray of complex, shape (..., F, >= H + 1)
    valid : ndarray of bool, shape (..., F)
        Tones reported by the model and valid in the simulation; NaN elsewhere.
    """
    H1 = np.asarray(Y_model).shape[-1]
    sim = np.asarray(Y_sim)[..., :H1]
    with np.errstate(divide="ignore", invalid="ignore"):
        q = np.abs(np.asarray(Y_model) - sim) / (np.asarray(error_estimate)
                                                 + sim_accuracy * np.abs(sim[..., 1:2]))
    return np.where(np.asarray(valid, bool)[..., None], q, np.nan)
