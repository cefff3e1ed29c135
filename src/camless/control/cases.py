"""The chapter-4 cases from config-style settings: plant, references, designs, evaluation.

Shared by the workflow scripts, the tests and the benchmark so that each builds the same objects.
Settings are the ``control:`` section of config.yaml (units in the key names).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from camless.actuator.linear import linearize
from camless.actuator.nonlinear import NonlinearActuator
from camless.artifacts import Data
from camless.control.design import Controller, pole_placement_design
from camless.control.design_model import DesignModel, analytic_design_model
from camless.control.exosystem import Reference
from camless.control.internal_model import InternalModel
from camless.control.lmi import DecayCheck, lmi_design
from camless.control.repetitive import RepetitiveController, repetitive_design
from camless.spectral import amplitude_spectrum

__all__ = ["DESIGNS", "STATIONARY", "TIME_VARYING", "TrackingMetrics", "design", "design_model",
           "metrics", "run_data",
           "plant_linear", "reduction", "reference", "scheduling_grid", "stft_times"]

#: stored designs: stationary (pole placement at the 10 Hz reference), RC, time varying (LMIs)
STATIONARY = ("low_order", "high_order")
TIME_VARYING = ("tv_low_order", "tv_high_order")
DESIGNS = (*STATIONARY, "repetitive", *TIME_VARYING)


def reference(settings: Mapping[str, Any], case: str) -> Reference:
    """Reference (4.28) of ``case`` (``stationary`` / ``nonstationary``)."""
    r = settings["reference"]
    c = r[case]
    return Reference(offset_m=r["offset_mm"] * 1e-3, amplitude_m=r["amplitude_mm"] * 1e-3,
                     f_start_hz=c["f_start_Hz"], rate_hz_per_s=c["rate_Hz_per_s"],
                     duration_s=c["duration_s"], phase_rad=r["phase_rad"])


def stft_times(settings: Mapping[str, Any]) -> np.ndarray:
    """STFT window centres [s]: ``n_stft_times`` evenly inside the nonstationary evaluation window,
    4 window widths from its ends (clamped to the window if the run is short)."""
    c = settings["reference"]["nonstationary"]
    w = 4.0 * settings["spectra"]["stft_width_s"]
    lo, hi = c["evaluate_after_s"] + w, c["duration_s"] - w
    if lo > hi:
        lo, hi = c["evaluate_after_s"], c["duration_s"]
    n = settings["spectra"]["n_stft_times"]
    return np.linspace(lo, hi, n) if n > 1 else np.array([0.5 * (lo + hi)])


def scheduling_grid(settings: Mapping[str, Any]) -> np.ndarray:
    """LMI grid speeds [rad/s]: ``n_grid`` points over the nonstationary reference's range."""
    ref = reference(settings, "nonstationary")
    f = ref.frequency_hz(np.array([0.0, ref.duration_s]))
    return 2 * np.pi * np.linspace(f.min(), f.max(), settings["scheduling"]["n_grid"])


def design_model(settings: Mapping[str, Any], model: NonlinearActuator,
                 identified_path=None) -> DesignModel:
    """The design model ``settings["design_model"]`` selects.

    ``analytic``: the linearization of ``model``.  ``identified``: ``c_1 G(s)`` of the Wiener
    model in ``identified_path`` (stage ``identification_fit``); both structures share G, and the
    thesis found the Wiener model the better one (sec. 3.4.3).
    """
    if settings["design_model"] == "analytic":
        return analytic_design_model(linearize(model.params, model.loop))
    from camless.artifacts import read_artifact
    from camless.control.design_model import identified_design_model

    if identified_path is None:
        raise ValueError("control.design_model is 'identified' but no identified.h5 was given")
    art = read_artifact(identified_path, stage="identification_fit",
                        require=["wiener/zeros", "wiener/poles", "wiener/c"])
    return identified_design_model(np.atleast_1d(art["wiener/zeros"]),
                                   np.atleast_1d(art["wiener/poles"]),
                                   float(np.atleast_1d(art["wiener/c"])[0]),
                                   f"identified.h5 (Wiener c1 G), params_sha256 "
                                   f"{art.attrs['params_sha256']}")


def plant_linear(model: NonlinearActuator, dt_s: float):
    """ZOH of the plant's own linearization (mm units): where eigenvalues/margins are judged."""
    lin = analytic_design_model(linearize(model.params, model.loop))
    Phi, Gam = lin.discrete(dt_s)
    return Phi, Gam, lin.C


def design(name: str, dmodel: DesignModel, settings: Mapping[str, Any], *,
           order: int | None = None) -> tuple[Controller | RepetitiveController,
                                              DecayCheck | None]:
    """Build one design of :data:`DESIGNS` (``order`` overrides ``high_order_N``).

    Raises
    ------
    camless.control.design.DesignError
        Infeasible LMIs / failed pole placement / bad RC settings.
    """
    dt = 1.0 / settings["sample_rate_Hz"]
    N = settings["high_order_N"] if order is None else order
    st = settings["stabilizer"]
    w_stat = 2 * np.pi * settings["reference"]["stationary"]["f_start_Hz"]
    im = InternalModel.low_order() if name.endswith("low_order") else InternalModel.high_order(N)
    if name in STATIONARY:
        return pole_placement_design(dmodel, im, w_stat, dt, st["im_decay_per_s"],
                                     st["observer_decay_per_s"], name), None
    if name == "repetitive":
        rc = settings["repetitive"]
        return repetitive_design(dmodel, dt, 2 * np.pi / w_stat, rc["gain"],
                                 rc["q_cutoff_Hz"]), None
    if name in TIME_VARYING:
        sc = settings["scheduling"]
        return lmi_design(dmodel, im, scheduling_grid(settings), dt, sc["sigma_per_s"],
                          st["observer_decay_per_s"], name, n_between=sc["n_between"],
                          check_fraction=sc["check_fraction"])
    raise ValueError(f"unknown design {name!r}; known: {DESIGNS}")


@dataclass(frozen=True)
class TrackingMetrics:
    """Tracking error after the transient.

    Attributes
    ----------
    max_error_m, rms_error_m : float
        ``max |e|`` and ``sqrt(mean e^2)`` for ``t >= evaluate_after_s`` [m].
    max_input_m : float
        ``max |u|`` over the same window [m].
    """

    max_error_m: float
    rms_error_m: float
    max_input_m: float


def metrics(t, e, u, evaluate_after_s: float) -> TrackingMetrics:
    """:class:`TrackingMetrics` over ``t >= evaluate_after_s``."""
    sel = np.asarray(t) >= evaluate_after_s
    e = np.asarray(e)[sel]
    return TrackingMetrics(float(np.max(np.abs(e))), float(np.sqrt(np.mean(e**2))),
                           float(np.max(np.abs(np.asarray(u)[sel]))))


def run_data(res, evaluate_after_s: float, f_max_hz: float, prefix: str = ""):
    """What every stored closed-loop run keeps of a :class:`~camless.control.closed_loop.
    ClosedLoopResult`: output, error and input traces, :func:`metrics` after the transient, the
    plant state's range and the DFT amplitudes of ``e`` and ``u`` over the evaluation window up
    to ``f_max_hz``.

    Returns ``(metrics, dft_f, data)``: the :class:`TrackingMetrics`, the kept DFT frequencies
    [Hz] and a dict of :class:`camless.artifacts.Data` named ``prefix + name``.
    """
    m = metrics(res.t, res.e, res.u, evaluate_after_s)
    sel = res.t >= evaluate_after_s
    dt = float(res.t[1] - res.t[0])
    f, Ue = amplitude_spectrum(res.e[sel], dt)
    _, Uu = amplitude_spectrum(res.u[sel], dt)
    keep = f <= f_max_hz
    data = {
        "y": Data(res.y, "m", "plant output x_p - x_peq (true)"),
        "e": Data(res.e, "m", "tracking error r - y (true)"),
        "u": Data(res.u, "m", "control input u = r_inner - x_peq"),
        "max_error": Data(m.max_error_m, "m", "max |e| after the transient"),
        "rms_error": Data(m.rms_error_m, "m", "RMS e after the transient"),
        "max_input": Data(m.max_input_m, "m", "max |u| after the transient"),
        "state_min": Data(res.state_min, "SI", "min of the plant state"),
        "state_max": Data(res.state_max, "SI", "max of the plant state"),
        "dft_e": Data(Ue[keep], "m", "DFT amplitude of e (evaluation window)"),
        "dft_u": Data(Uu[keep], "m", "DFT amplitude of u (evaluation window)"),
    }
    return m, f[keep], {prefix + k: v for k, v in data.items()}


def reduction(low: float, high: float) -> float:
    """Reduction of an error measure by the high-order design [%]: ``100 (1 - high / low)``."""
    return 100.0 * (1.0 - high / low)
