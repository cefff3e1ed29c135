"""Valve-timing studies (section 2.4, Figs. 2.12-2.14), the eta sweep (Fig. 2.6) and the
sensitivity of the conclusions to the unstated lift profile."""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from camless.engine.params import EngineModel
from camless.engine.solver import EngineSolverError, SolverOptions, output_grid
from camless.engine.table import VALVE_NAMES
from camless.engine.twozone import TwoZoneResult, simulate_two_zone

__all__ = [
    "CaseSummary",
    "SENSITIVITY_FIELDS",
    "SensitivityGrid",
    "StudyCase",
    "apply_case",
    "common_grid",
    "eta_sweep",
    "run_case",
    "sensitivity_grid",
    "studies_from_config",
    "summarize",
    "with_lift_profile",
]


@dataclass(frozen=True)
class StudyCase:
    """One valve-timing case: a shift of the opening and closing angles of some valves.

    Attributes
    ----------
    study : str
        Study name, e.g. ``"intake_timing"``.
    name : str
        Case name, e.g. ``"retard"``.
    valves : tuple of str
        Valves that move.
    open_shift_cad, close_shift_cad : float
        Shift of their opening / closing angles, positive = retard [CAD].
    """

    study: str
    name: str
    valves: tuple[str, ...] = ()
    open_shift_cad: float = 0.0
    close_shift_cad: float = 0.0

    @property
    def label(self) -> str:
        return f"{self.study}/{self.name}"


def studies_from_config(studies: Mapping[str, Any]) -> dict[str, list[StudyCase]]:
    """Parse ``engine.studies``: ``{study: {cases: {name: {valves, shift_cad |
    open_shift_cad, close_shift_cad}}}}``."""
    out: dict[str, list[StudyCase]] = {}
    for study, spec in studies.items():
        cases = []
        for name, c in (spec.get("cases") or {}).items():
            valves = tuple(c.get("valves", ()))
            unknown = sorted(set(valves) - set(VALVE_NAMES))
            if unknown:
                raise ValueError(f"engine.studies.{study}.cases.{name}.valves: unknown {unknown}")
            shift = float(c.get("shift_cad", 0.0))
            cases.append(StudyCase(study, name, valves,
                                   float(c.get("open_shift_cad", shift)),
                                   float(c.get("close_shift_cad", shift))))
        out[study] = cases
    return out


def apply_case(model: EngineModel, case: StudyCase) -> EngineModel:
    """The model with the case's valve shifts applied."""
    valves = tuple(
        replace(v, open_cad=v.open_cad + case.open_shift_cad,
                close_cad=v.close_cad + case.close_shift_cad) if v.name in case.valves else v
        for v in model.valves)
    return model.with_(valves=valves)


def with_lift_profile(model: EngineModel, max_lift_m: float | None = None,
                      ramp_cad: float | None = None) -> EngineModel:
    """The model with every valve's maximum lift and/or ramp length replaced."""
    valves = tuple(replace(v, max_lift_m=v.max_lift_m if max_lift_m is None else max_lift_m,
                           ramp_cad=v.ramp_cad if ramp_cad is None else ramp_cad)
                   for v in model.valves)
    return model.with_(valves=valves)


@dataclass(frozen=True)
class CaseSummary:
    """Scalar outcomes of one two-zone run.

    Attributes
    ----------
    mixing_degree : float
        m_t(IVC)/m_2(IVO) [-].
    m2_ivo_kg, T2_ivo_K : float
        Residual (unmixed) mass and temperature at IVO.
    m2_ivc_kg, m1_ivc_kg : float
        Unmixed and mixed zone mass at IVC.
    T1_ivc_K, T2_ivc_K : float
        Zone temperatures at IVC.
    ivo_cad, ivc_cad : float
    mixed_zone_onset_cad : float
        First angle after IVO where the mixed zone holds 1 % of the cylinder mass.
    """

    mixing_degree: float
    m2_ivo_kg: float
    T2_ivo_K: float
    m2_ivc_kg: float
    m1_ivc_kg: float
    T1_ivc_K: float
    T2_ivc_K: float
    ivo_cad: float
    ivc_cad: float
    mixed_zone_onset_cad: float


def summarize(r: TwoZoneResult) -> CaseSummary:
    """Scalar outcomes of a two-zone result."""
    return CaseSummary(r.mixing_degree, r.at("m2_kg", r.ivo_cad), r.at("T2_K", r.ivo_cad),
                       r.at("m2_kg", r.ivc_cad), r.at("m1_kg", r.ivc_cad),
                       r.at("T1_K", r.ivc_cad), r.at("T2_K", r.ivc_cad), r.ivo_cad, r.ivc_cad,
                       r.mixed_zone_onset_cad)


def run_case(model: EngineModel, case: StudyCase, eta: float,
             options: SolverOptions | None = None, flows: bool = True,
             theta_out: np.ndarray | None = None) -> TwoZoneResult:
    """Two-zone run of one case; solver failures name ``case.label``.

    ``theta_out`` must contain the case's valve events (see :func:`common_grid`).
    """
    return simulate_two_zone(apply_case(model, case), eta, theta_out=theta_out, options=options,
                             case=case.label, flows=flows)


def common_grid(model: EngineModel, cases: Iterable[StudyCase], step_cad: float) -> np.ndarray:
    """One output grid holding every case's valve events, so that case traces align [CAD]."""
    return np.unique(np.concatenate([output_grid(apply_case(model, c), step_cad)
                                     for c in cases]))


def eta_sweep(model: EngineModel, etas: Iterable[float], options: SolverOptions | None = None,
              theta_out: np.ndarray | None = None) -> list[TwoZoneResult]:
    """Two-zone runs for several mixing parameters (Fig. 2.6)."""
    return [simulate_two_zone(model, float(e), theta_out=theta_out, options=options,
                              case=f"eta_sweep/eta={e:g}", flows=False) for e in etas]


@dataclass(frozen=True)
class SensitivityGrid:
    """Scalar outcomes of every study case for every lift profile (max lift, ramp).

    Attributes
    ----------
    max_lift_m : ndarray (n_lifts,)
    ramp_cad : ndarray (n_ramps,)
    labels : list of str
        Case labels ``"<study>/<case>"`` (n_cases).
    feasible : ndarray of bool (n_lifts, n_ramps)
        The ramps fit into every valve opening of every case.
    status : list of list of str (n_lifts x n_ramps)
        ``"ok"``, ``"infeasible: <reason>"`` or the solver errors of the failed cases.
    values : dict of str to ndarray (n_lifts, n_ramps, n_cases)
        :class:`CaseSummary` fields (:data:`SENSITIVITY_FIELDS`); nan where infeasible or failed.
    """

    max_lift_m: np.ndarray
    ramp_cad: np.ndarray
    labels: list[str]
    feasible: np.ndarray
    status: list[list[str]]
    values: dict[str, np.ndarray]


#: The summary fields the valve-timing conclusions of sec. 2.4 (and the onset of sec. 2.3.1)
#: are read from.
SENSITIVITY_FIELDS = ("mixing_degree", "m2_ivo_kg", "T2_ivo_K", "m2_ivc_kg", "mixed_zone_onset_cad")


def sensitivity_grid(model: EngineModel, cases: Sequence[StudyCase], eta: float,
                     max_lifts_m: Sequence[float], ramps_cad: Sequence[float],
                     options: SolverOptions | None = None) -> SensitivityGrid:
    """Summaries of every study case for every (max lift, ramp) applied to all valves.

    Profiles whose ramps do not fit into some valve's opening are marked infeasible; a case
    whose integration fails leaves nan and its error (case and crank angle) in ``status``.
    """
    lifts = np.asarray(max_lifts_m, dtype=float)
    ramps = np.asarray(ramps_cad, dtype=float)
    labels = [c.label for c in cases]
    values = {k: np.full((lifts.size, ramps.size, len(cases)), np.nan)
              for k in SENSITIVITY_FIELDS}
    feasible = np.zeros((lifts.size, ramps.size), dtype=bool)
    status: list[list[str]] = []
    for i, lift in enumerate(lifts):
        row = []
        for j, ramp in enumerate(ramps):
            try:
                base = with_lift_profile(model, float(lift), float(ramp))
                models = [apply_case(base, c) for c in cases]
            except ValueError as exc:
                row.append(f"infeasible: {exc}")
                continue
            feasible[i, j] = True
            problems = []
            for k, (c, m) in enumerate(zip(cases, models, strict=True)):
                tag = f"sensitivity/lift={lift * 1e3:g}mm/ramp={ramp:g}CAD/{c.label}"
                try:
                    summ = summarize(simulate_two_zone(m, eta, options=options, case=tag,
                                                       flows=False))
                except EngineSolverError as exc:
                    problems.append(str(exc))
                    continue
                for f in SENSITIVITY_FIELDS:
                    values[f][i, j, k] = getattr(summ, f)
            row.append("ok" if not problems else "; ".join(problems))
        status.append(row)
    return SensitivityGrid(lifts, ramps, labels, feasible, status, values)
