"""Claims of section 3.4.3 computed from the identification artifacts.

- comparisons (Fig. 3.12): on the held-out tones, per harmonic 0..4, which model's predicted
  spectra are closer to the measured ones (normalized errors of ``spectra.h5``);
- recovery: each identified model is taken as a known truth, its harmonics at the measured
  tones are perturbed by complex noise of the measured standard errors, and the same
  identification is run again: how well the truth's H1 comes back.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from camless.identification.harmonics import HarmonicSet
from camless.identification.identify import IdentificationSettings, identify

__all__ = ["comparison_claims", "recovery_error"]


def comparison_claims(errors: dict) -> tuple[dict[str, float], dict[str, bool]]:
    """Values and verdicts of the comparative claims from held-out errors per harmonic.

    Parameters
    ----------
    errors : dict
        ``{"wiener": (5,), "hammerstein": (5,), "analytic": (5,)}`` normalized errors.
    """
    w, h, a = (np.asarray(errors[k]) for k in ("wiener", "hammerstein", "analytic"))
    values, holds = {}, {}
    for name, e in (("wiener", w), ("hammerstein", h)):
        cid = f"{name}_beats_analytic"
        values[cid] = float(np.sum(e < a))
        holds[cid] = bool(np.all(e < a))
    best = min(w[1], h[1])
    values["identified_beats_analytic_fundamental"] = float(best / a[1])
    holds["identified_beats_analytic_fundamental"] = bool(best < a[1])
    others = [0, 1, 2, 4]
    values["wiener_beats_hammerstein_except_3w"] = float(np.sum(w[others] < h[others]))
    holds["wiener_beats_hammerstein_except_3w"] = bool(np.all(w[others] < h[others]))
    values["hammerstein_beats_wiener_at_3w"] = float(w[3] / h[3])
    holds["hammerstein_beats_wiener_at_3w"] = bool(w[3] > h[3])
    return values, holds


def recovery_error(truth, hs: HarmonicSet, settings: IdentificationSettings,
                   rng: np.random.Generator):
    """Re-identify ``truth`` (a BlockModel) from its harmonics at the tones of ``hs`` with the
    measured noise; returns ``(max relative H1 error over the sweep's frequencies, model)``."""
    Y = truth.spectra(hs.omega, hs.U)
    sd = hs.noise[:, :5] / np.sqrt(2)
    Y = Y + sd * (rng.standard_normal(Y.shape) + 1j * rng.standard_normal(Y.shape))
    Yfull = hs.Y.copy()
    Yfull[:, :5] = Y
    res = identify(replace(hs, Y=Yfull), settings)
    model = res.models[truth.structure]
    f = np.unique(hs.f_hz)
    h_true = truth.gfrf(f)
    return float(np.max(np.abs(model.gfrf(f) - h_true)) / np.max(np.abs(h_true))), model
