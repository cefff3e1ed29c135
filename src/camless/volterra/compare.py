"""Model-versus-simulation errors of the harmonic spectra (issue item 6, Fig. 3.6)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["HarmonicErrors", "harmonic_errors"]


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
        Tones inside the series' radius of convergence / with a valid simulated steady state.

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
