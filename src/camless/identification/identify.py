"""Identification of both block structures from a sweep's harmonics, section 3.4.2.

1. Held-out tones: every ``holdout_every``-th frequency (at every amplitude) is kept out of all
   fitting and used only to choose the order and to score the models.
2. Linear block: ``n + m`` chosen by the held-out phase error
   (:func:`~camless.identification.linear_block.select_orders`), then ``T = exp(2 j phi)``
   fitted by SK iteration on the training tones and split into a stable, minimum-phase ``G``
   with monic numerator (3.65)-(3.75).  Both structures share it.
3. Static block ``c_1..c_4`` of each structure by linear least squares (3.76)-(3.78) on the
   training tones.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from camless.identification.block_models import STRUCTURES, BlockModel
from camless.identification.harmonics import HarmonicSet
from camless.identification.linear_block import (
    LinearBlock,
    OrderSelection,
    PhaseSplitError,
    SKResult,
    fit_linear_block,
    select_orders,
)

__all__ = ["IdentificationError", "IdentificationResult", "IdentificationSettings", "holdout_mask",
           "identify", "spectra_errors"]


class IdentificationError(ValueError):
    """The sweep cannot identify the models (too few tones, no assignable order)."""


@dataclass(frozen=True)
class IdentificationSettings:
    """Settings of :func:`identify`.

    Attributes
    ----------
    max_degree : int
        Largest ``n + m`` tried.
    holdout_every : int
        Every this-many-th frequency is held out (>= 2).
    parsimony : float
        Smallest degree within ``(1 + parsimony)`` of the best held-out phase error is chosen.
    sk_max_iter : int
    sk_tol : float
        SK stopping rule (see camless.identification.linear_block).
    polish : bool
        Refine SK's result by Gauss-Newton on (3.75) before the pole/zero assignment.
    """

    max_degree: int = 6
    holdout_every: int = 4
    parsimony: float = 0.05
    sk_max_iter: int = 100
    sk_tol: float = 1e-12
    polish: bool = False

    def __post_init__(self) -> None:
        if self.max_degree < 1 or self.holdout_every < 2 or self.sk_max_iter < 1:
            raise ValueError("need max_degree >= 1, holdout_every >= 2, sk_max_iter >= 1")
        if not (self.parsimony >= 0 and self.sk_tol > 0):
            raise ValueError("parsimony must be >= 0 and sk_tol > 0")


def holdout_mask(f_hz, every: int) -> np.ndarray:
    """True for tones whose frequency is every ``every``-th of the sorted distinct frequencies
    (starting with the ``every // 2``-th, so that neither band edge is held out)."""
    f = np.asarray(f_hz, dtype=float)
    uniq = np.unique(f)
    held = uniq[(np.arange(uniq.size) % every) == every // 2]
    return np.isin(f, held)


@dataclass(frozen=True)
class IdentificationResult:
    """Both identified models and how they were obtained.

    Attributes
    ----------
    selection : OrderSelection
    block : LinearBlock
    sk : SKResult
    models : dict of str to BlockModel
    held_out : ndarray of bool, shape (T,)
    """

    selection: OrderSelection
    block: LinearBlock
    sk: SKResult
    models: dict
    held_out: np.ndarray


def identify(hs: HarmonicSet, settings: IdentificationSettings | None = None,
             source: str = "") -> IdentificationResult:
    """Identify the shared linear block and both static blocks (module docstring).

    Raises
    ------
    IdentificationError
        Too few training or held-out frequencies, or no order gives an assignable ``G``.
    """
    st = IdentificationSettings() if settings is None else settings
    where = f"{source}: " if source else ""
    hold = holdout_mask(hs.f_hz, st.holdout_every)
    n_train_f = np.unique(hs.f_hz[~hold]).size
    if not hold.any() or n_train_f < st.max_degree + 1:
        raise IdentificationError(
            f"{where}{np.unique(hs.f_hz).size} distinct frequencies: need at least "
            f"{st.max_degree + 1} for fitting (max_degree = {st.max_degree}) plus held-out ones "
            f"(every {st.holdout_every}-th)")
    w, phi = hs.omega, hs.phase
    try:
        sel = select_orders(w[~hold], phi[~hold], w[hold], phi[hold], st.max_degree,
                            parsimony=st.parsimony, max_iter=st.sk_max_iter, tol=st.sk_tol,
                            polish=st.polish)
        block, sk = fit_linear_block(w[~hold], phi[~hold], int(sel.degree[sel.chosen]),
                                     max_iter=st.sk_max_iter, tol=st.sk_tol, polish=st.polish)
    except PhaseSplitError as exc:
        raise IdentificationError(f"{where}{exc}") from None
    models = {s: BlockModel.fit(s, block, w[~hold], hs.U[~hold], hs.Y[~hold, :5])
              for s in STRUCTURES}
    return IdentificationResult(selection=sel, block=block, sk=sk, models=models, held_out=hold)


def spectra_errors(Y_model, Y_meas, mask) -> np.ndarray:
    """Normalized error per harmonic over the tones in ``mask``, shape (H,):
    ``sqrt(sum_k |Y_model - Y_meas|^2 / sum_k |Y_meas|^2)``; NaN if ``mask`` is empty."""
    m = np.asarray(mask, dtype=bool)
    if not m.any():
        return np.full(np.shape(Y_meas)[-1], np.nan)
    d = np.abs(np.asarray(Y_model)[m] - np.asarray(Y_meas)[m]) ** 2
    return np.sqrt(d.sum(axis=0) / (np.abs(np.asarray(Y_meas)[m]) ** 2).sum(axis=0))
