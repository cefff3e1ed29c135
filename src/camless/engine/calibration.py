"""Least-squares calibration of the global parameters C_d and alpha (section 2.3.1, Fig. 2.5).

Our single-zone model (constant R and gamma) is fitted to traces of an *independent* reference --
in the pipeline the Cantera engine of :mod:`camless.engine.cantera_reference` with variable gas
properties -- by minimizing the scaled differences in cylinder pressure, temperature and mass.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.optimize import least_squares

from camless.artifacts import read_artifact
from camless.engine.params import EngineModel, model_from_config
from camless.engine.single_zone import simulate_single_zone
from camless.engine.solver import SolverOptions

__all__ = ["CalibratedEngine", "CalibrationResult", "calibrate_cd_alpha",
           "calibrated_engine_from_config", "trace_residuals"]

#: Stage name of the artifact holding the fitted (C_d, alpha).
CALIBRATION_STAGE = "engine_calibration"


@dataclass(frozen=True)
class CalibratedEngine:
    """The engine model with the fitted global parameters, ready for the two-zone studies.

    Attributes
    ----------
    model : EngineModel
        :func:`~camless.engine.params.model_from_config` with C_d and alpha replaced by the fit.
    options : SolverOptions
        Integrator tolerances of ``engine.solver``.
    Cd, alpha : float
        The fitted discharge coefficient of (2.10)-(2.11) and Woschni factor of (2.9).
    calibration_sha256 : str
        ``params_sha256`` of the calibration artifact (provenance for the artifacts built on it).
    """

    model: EngineModel
    options: SolverOptions
    Cd: float
    alpha: float
    calibration_sha256: str


def calibrated_engine_from_config(eng: Mapping[str, Any], calibration_path: str | os.PathLike,
                                  root: str | os.PathLike = ".") -> CalibratedEngine:
    """Build the calibrated engine from the ``engine:`` config section and the calibration
    artifact (``results/engine/calibration.h5``, datasets ``Cd`` and ``alpha``).

    Raises :class:`camless.artifacts.ArtifactError` naming the file when it is not a
    calibration artifact or lacks the fitted values, and
    :class:`camless.config.ConfigError` naming the key for a bad config section.
    """
    cal = read_artifact(calibration_path, stage=CALIBRATION_STAGE, require=["Cd", "alpha"])
    cd, alpha = float(cal["Cd"]), float(cal["alpha"])
    return CalibratedEngine(model_from_config(eng, root).with_(Cd=cd, alpha=alpha),
                            SolverOptions.from_config(eng["solver"]), cd, alpha,
                            str(cal.attrs["params_sha256"]))


@dataclass(frozen=True)
class CalibrationResult:
    """Fitted global parameters and the fit quality.

    Attributes
    ----------
    Cd, alpha : float
        Fitted discharge coefficient and Woschni scale factor.
    Cd_std, alpha_std : float
        Standard errors from the Gauss-Newton covariance at the optimum.  They assume
        independent residuals; against a reference the residuals are model error, smooth and
        correlated, so these understate the uncertainty -- refitting on other windows gives
        the honest spread.
    initial_guess : tuple of float
        (Cd, alpha) the search started from.
    rms_rel : dict of str to float
        RMS difference of p, T, m after the fit, relative to the RMS of the reference.
    rms_rel_initial : dict of str to float
        The same before the fit (at the initial guess).
    n_evaluations : int
        Model evaluations used.
    window_cad : tuple of float
        Crank-angle window of the fit.
    """

    Cd: float
    alpha: float
    Cd_std: float
    alpha_std: float
    initial_guess: tuple[float, float]
    rms_rel: dict[str, float]
    rms_rel_initial: dict[str, float]
    n_evaluations: int
    window_cad: tuple[float, float]


def trace_residuals(model: EngineModel, theta_cad: np.ndarray, p_ref: np.ndarray,
                    T_ref: np.ndarray, m_ref: np.ndarray, mask: np.ndarray,
                    options: SolverOptions | None = None) -> tuple[np.ndarray, dict[str, float]]:
    """Stacked residuals [(p - p_ref)/rms(p_ref), (T - T_ref)/rms(T_ref), (m - m_ref)/rms(m_ref)]
    of the single-zone model on ``theta_cad[mask]``, and their per-signal RMS."""
    sim = simulate_single_zone(model, theta_cad, options, case="calibration")
    parts = {}
    for name, ours, ref in (("p", sim.p_Pa, p_ref), ("T", sim.T_K, T_ref), ("m", sim.m_kg, m_ref)):
        ref_m = ref[mask]
        parts[name] = (ours[mask] - ref_m) / np.sqrt(np.mean(ref_m**2))
    res = np.concatenate([parts["p"], parts["T"], parts["m"]]) / np.sqrt(mask.sum())
    return res, {k: float(np.sqrt(np.mean(v**2))) for k, v in parts.items()}


def calibrate_cd_alpha(model: EngineModel, theta_cad: np.ndarray, p_ref: np.ndarray,
                       T_ref: np.ndarray, m_ref: np.ndarray,
                       window_cad: tuple[float, float] | None = None,
                       initial_guess: tuple[float, float] = (0.6, 1.0),
                       bounds: tuple[tuple[float, float], tuple[float, float]] = ((0.2, 1.2),
                                                                                  (0.0, 10.0)),
                       options: SolverOptions | None = None) -> CalibrationResult:
    """Fit (C_d, alpha) of (2.10)-(2.11) and (2.9) to reference traces by least squares.

    Parameters
    ----------
    model : EngineModel
        Our model; its Cd and alpha are ignored (replaced by the fit).
    theta_cad : ndarray
        Grid of the reference traces, starting at the model's initial angle.
    p_ref, T_ref, m_ref : ndarray
        Reference pressure [Pa], temperature [K] and mass [kg] on ``theta_cad``.
    window_cad : (float, float), optional
        Crank-angle window used in the fit (default: the whole grid).
    initial_guess : (float, float)
        Starting (Cd, alpha).
    bounds : ((Cd_lo, Cd_hi), (alpha_lo, alpha_hi))
    options : SolverOptions, optional
    """
    theta_cad = np.asarray(theta_cad, dtype=float)
    lo, hi = window_cad if window_cad is not None else (theta_cad[0], theta_cad[-1])
    mask = (theta_cad >= lo) & (theta_cad <= hi)
    nev = 0

    def fun(x: np.ndarray) -> np.ndarray:
        nonlocal nev
        nev += 1
        return trace_residuals(model.with_(Cd=x[0], alpha=x[1]), theta_cad, p_ref, T_ref, m_ref,
                               mask, options)[0]

    x0 = np.asarray(initial_guess, dtype=float)
    sol = least_squares(fun, x0, bounds=([bounds[0][0], bounds[1][0]],
                                         [bounds[0][1], bounds[1][1]]),
                        x_scale=np.array([0.1, 1.0]), xtol=1e-10, ftol=1e-12, gtol=1e-12,
                        diff_step=1e-5)
    J = sol.jac
    dof = max(sol.fun.size - 2, 1)
    s2 = 2.0 * sol.cost / dof
    try:
        cov = np.linalg.inv(J.T @ J) * s2
        std = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    except np.linalg.LinAlgError:
        std = np.array([np.nan, np.nan])
    _, rms_fit = trace_residuals(model.with_(Cd=sol.x[0], alpha=sol.x[1]), theta_cad, p_ref,
                                 T_ref, m_ref, mask, options)
    _, rms_0 = trace_residuals(model.with_(Cd=x0[0], alpha=x0[1]), theta_cad, p_ref, T_ref,
                               m_ref, mask, options)
    return CalibrationResult(float(sol.x[0]), float(sol.x[1]), float(std[0]), float(std[1]),
                             (float(x0[0]), float(x0[1])), rms_fit, rms_0, nev,
                             (float(lo), float(hi)))
