"""Cross-field configuration checks of the engine section (run at Snakefile parse time).

Standard library only: it is imported while the Snakefile is parsed.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from camless.config.budget import over_budget
from camless.engine.table import VALVE_NAMES, TableError, load_table_2_1

__all__ = ["VALVE_NAMES", "check_engine_config", "sensitivity_axes", "size_budget_messages"]

# Measured costs (a loaded 2-core machine, Dec 2026; the budget errs on the slow side):
#: arrays of 8 B held per output grid point and simulated case (states, flows, copies)
_ARRAYS_PER_POINT = 20
#: seconds per simulated cycle (two-zone model, solver tolerances of config.yaml)
_SECONDS_PER_CYCLE = 0.5

_P_RANGE_PA = (1.0e3, 5.0e7)
_T_RANGE_K = (150.0, 4000.0)


def _linspace(lo: float, hi: float, n: int) -> list[float]:
    if n == 1:
        return [float(lo)]
    return [float(lo) + (float(hi) - float(lo)) * i / (n - 1) for i in range(n)]


def sensitivity_axes(sens: Mapping[str, Any]) -> tuple[list[float], list[float]]:
    """Maximum lifts [mm] and ramp lengths [CAD] of ``engine.sensitivity`` (evenly spaced;
    one value when the count is 1: the range start)."""
    return (_linspace(*sens["max_lift_mm_range"], int(sens["n_max_lifts"])),
            _linspace(*sens["ramp_cad_range"], int(sens["n_ramps"])))


def _valve_messages(prefix: str, v: Mapping[str, Any]) -> Iterator[str]:
    try:
        o, c = float(v["open_cad"]), float(v["close_cad"])
        lift, ramp, dia = float(v["max_lift_mm"]), float(v["ramp_cad"]), float(v["diameter_mm"])
    except (KeyError, TypeError, ValueError) as exc:
        yield (f"key '{prefix}': needs numbers open_cad, close_cad, max_lift_mm, ramp_cad, "
               f"diameter_mm ({exc!r})")
        return
    if not o < c:
        yield (f"keys '{prefix}.open_cad' ({o:g}) and '{prefix}.close_cad' ({c:g}): the valve "
               f"must open before it closes (open_cad < close_cad)")
    if not lift > 0:
        yield f"key '{prefix}.max_lift_mm': {lift:g}; allowed: max_lift_mm > 0"
    if not dia > 0:
        yield f"key '{prefix}.diameter_mm': {dia:g}; allowed: diameter_mm > 0"
    if not ramp > 0:
        yield f"key '{prefix}.ramp_cad': {ramp:g}; allowed: ramp_cad > 0"
    elif o < c and 2.0 * ramp > c - o:
        yield (f"keys '{prefix}.ramp_cad' ({ramp:g}), '{prefix}.open_cad' and "
               f"'{prefix}.close_cad': the opening and closing ramps (2 x {ramp:g} CAD) are "
               f"longer than the opening ({c - o:g} CAD); allowed: 2 ramp_cad <= close_cad - "
               f"open_cad")


def _shifted(v: Mapping[str, Any], case: Mapping[str, Any]) -> dict[str, Any]:
    shift = float(case.get("shift_cad", 0.0))
    out = dict(v)
    out["open_cad"] = float(v["open_cad"]) + float(case.get("open_shift_cad", shift))
    out["close_cad"] = float(v["close_cad"]) + float(case.get("close_shift_cad", shift))
    return out


def _table_messages(eng: Mapping[str, Any], table: Mapping[str, float],
                    path: Path) -> Iterator[str]:
    """The operating point and valve diameters in config must be those of Table 2.1."""
    pairs = [("engine.speed_rpm", eng["speed_rpm"], "N", 1.0, "rpm"),
             ("engine.manifold.p_im_Pa", eng["manifold"]["p_im_Pa"], "p_im", 1.0, "Pa"),
             ("engine.manifold.p_em_Pa", eng["manifold"]["p_em_Pa"], "p_em", 1.0, "Pa"),
             ("engine.manifold.T_im_K", eng["manifold"]["T_im_K"], "T_im", 1.0, "K"),
             ("engine.manifold.T_em_K", eng["manifold"]["T_em_K"], "T_em", 1.0, "K"),
             ("engine.manifold.T_wall_K", eng["manifold"]["T_wall_K"], "T_wall", 1.0, "K")]
    pairs += [(f"engine.valves.{n}.diameter_mm", eng["valves"][n].get("diameter_mm"),
               "D_iv" if n.startswith("intake") else "D_ev", 1e3, "mm") for n in VALVE_NAMES]
    for key, value, symbol, scale, unit in pairs:
        try:
            ours = float(value)
        except (TypeError, ValueError):
            continue  # reported by the schema or the valve checks
        theirs = table[symbol] * scale
        if abs(ours - theirs) > 1e-9 * max(abs(theirs), 1.0):
            yield (f"key '{key}': {ours:g} {unit} differs from {symbol} = {theirs:g} {unit} of "
                   f"Table 2.1 in {str(path)!r}; allowed: the table's value (edit both together)")


def size_budget_messages(eng: Mapping[str, Any]) -> Iterator[str]:
    """Memory and time of the largest engine job against one job's budget."""
    try:
        span = float(eng["theta_end_cad"]) - float(eng["initial"]["theta_cad"])
        step = float(eng["output_step_cad"])
    except (KeyError, TypeError, ValueError):
        return
    points = span / step + 1
    cases = [len(eng["eta_sweep"]["etas"]), 4]
    cases += [len(spec["cases"]) for spec in eng["studies"].values()]
    yield from over_budget(
        ["engine.output_step_cad", "engine.theta_end_cad", "engine.initial.theta_cad"],
        stage="engine_eta_sweep or engine_study",
        how=(f"{span:g} CAD / {step:g} CAD = {points:.3g} output points x {max(cases)} cases x "
             f"{_ARRAYS_PER_POINT} arrays x 8 B"),
        memory_bytes=points * max(cases) * _ARRAYS_PER_POINT * 8)
    n_cases = sum(len(spec["cases"]) for spec in eng["studies"].values())
    cycles = int(eng["sensitivity"]["n_ramps"]) * n_cases
    yield from over_budget(
        ["engine.sensitivity.n_ramps", "engine.studies"], stage="engine_sensitivity",
        how=f"{eng['sensitivity']['n_ramps']} ramps x {n_cases} study cases x "
            f"{_SECONDS_PER_CYCLE:g} s per cycle",
        seconds=cycles * _SECONDS_PER_CYCLE)
    yield from over_budget(
        ["engine.eta_sweep.etas"], stage="engine_eta_sweep",
        how=f"{len(eng['eta_sweep']['etas'])} cycles x {_SECONDS_PER_CYCLE:g} s",
        seconds=len(eng["eta_sweep"]["etas"]) * _SECONDS_PER_CYCLE)


def check_engine_config(config: Mapping[str, Any], root: str | Path = ".") -> Iterator[str]:
    """Messages for engine settings that are individually valid but jointly infeasible.

    - ``engine.table`` must exist and be a valid Table 2.1, and the speed, manifold and wall
      conditions and the valve diameters must equal the table's;
    - every valve: ``open_cad < close_cad`` (IVO before IVC, EVO before EVC), both ramps fit in
      the opening, positive lift, ramp and diameter -- also after each study case's shift and
      for every lift profile of the sensitivity grid;
    - the first intake opening precedes the last intake closing, likewise for the exhaust;
    - pressures and temperatures physical; the simulated window contains every valve event;
    - every calibration window lies inside the simulated window;
    - the largest job fits one job's memory and time (:func:`size_budget_messages`).
    """
    eng = config["engine"]
    table = Path(root) / eng["table"]
    if not table.is_file():
        yield f"key 'engine.table': file {str(table)!r} does not exist"
    else:
        try:
            yield from _table_messages(eng, load_table_2_1(table), table)
        except TableError as exc:
            yield f"key 'engine.table': {exc}"
    valves = eng["valves"]
    for name in VALVE_NAMES:
        yield from _valve_messages(f"engine.valves.{name}", valves[name])
    for kind, (evo, evc) in (("intake", ("IVO", "IVC")), ("exhaust", ("EVO", "EVC"))):
        names = [n for n in VALVE_NAMES if n.startswith(kind)]
        try:
            first = min(float(valves[n]["open_cad"]) for n in names)
            last = max(float(valves[n]["close_cad"]) for n in names)
        except (KeyError, TypeError, ValueError):
            continue
        if not first < last:
            yield (f"keys 'engine.valves.{kind}_*.open_cad' and '.close_cad': {evo} ({first:g}) "
                   f"must precede {evc} ({last:g})")
    th0 = float(eng["initial"]["theta_cad"])
    th1 = float(eng["theta_end_cad"])
    if not th0 < th1:
        yield (f"keys 'engine.initial.theta_cad' ({th0:g}) and 'engine.theta_end_cad' "
               f"({th1:g}): the window must start before it ends")
    # every valve (also in every study case) must open and close inside the window
    cases = [("", {})]
    for study, spec in eng["studies"].items():
        for cname, case in spec["cases"].items():
            cases.append((f"engine.studies.{study}.cases.{cname}", case))
    for where, case in cases:
        moved = set(case.get("valves", ()))
        unknown = sorted(moved - set(VALVE_NAMES))
        if unknown:
            yield f"key '{where}.valves': unknown valves {unknown}; allowed: {list(VALVE_NAMES)}"
        for name in VALVE_NAMES:
            v = valves[name]
            try:
                vv = _shifted(v, case) if name in moved else v
                o, c = float(vv["open_cad"]), float(vv["close_cad"])
            except (KeyError, TypeError, ValueError):
                continue
            if where and name in moved and not any(
                    True for _ in _valve_messages(f"engine.valves.{name}", v)):
                for msg in _valve_messages(f"engine.valves.{name}", vv):
                    yield f"{msg} (after the shift of '{where}')"
            if not (th0 < o and c < th1):
                tag = f" (after the shift of '{where}')" if where and name in moved else ""
                yield (f"keys 'engine.valves.{name}' and 'engine.initial.theta_cad' / "
                       f"'engine.theta_end_cad': the valve event {o:g}..{c:g} CAD{tag} must lie "
                       f"inside the window ({th0:g}, {th1:g}) CAD")
    sens = eng["sensitivity"]
    for key in ("max_lift_mm_range", "ramp_cad_range"):
        lo, hi = sens[key]
        if not float(lo) <= float(hi):
            yield f"key 'engine.sensitivity.{key}': [{lo}, {hi}] must be [smallest, largest]"
    _, ramps = sensitivity_axes(sens)
    try:
        shortest = min(float(valves[n]["close_cad"]) - float(valves[n]["open_cad"])
                       for n in VALVE_NAMES)
    except (KeyError, TypeError, ValueError):
        shortest = float("nan")
    if shortest > 0 and not 2 * max(ramps) <= shortest:
        yield (f"key 'engine.sensitivity.ramp_cad_range': the longest ramp {max(ramps):g} CAD; "
               f"allowed: 2 ramp <= the shortest valve opening ({shortest:g} CAD)")
    for where, val in (("engine.initial.p_Pa", eng["initial"]["p_Pa"]),
                       ("engine.manifold.p_im_Pa", eng["manifold"]["p_im_Pa"]),
                       ("engine.manifold.p_em_Pa", eng["manifold"]["p_em_Pa"])):
        if not _P_RANGE_PA[0] <= float(val) <= _P_RANGE_PA[1]:
            yield (f"key '{where}': {val} Pa is not a physical pressure; allowed: "
                   f"{_P_RANGE_PA[0]:g} .. {_P_RANGE_PA[1]:g} Pa")
    for where, val in (("engine.initial.T_K", eng["initial"]["T_K"]),
                       ("engine.manifold.T_im_K", eng["manifold"]["T_im_K"]),
                       ("engine.manifold.T_em_K", eng["manifold"]["T_em_K"]),
                       ("engine.manifold.T_wall_K", eng["manifold"]["T_wall_K"])):
        if not _T_RANGE_K[0] <= float(val) <= _T_RANGE_K[1]:
            yield (f"key '{where}': {val} K is not a physical temperature; allowed: "
                   f"{_T_RANGE_K[0]:g} .. {_T_RANGE_K[1]:g} K")
    windows = [("engine.calibration.window_cad", eng["calibration"]["window_cad"])]
    windows += [(f"engine.calibration.other_windows_cad[{i}]", w)
                for i, w in enumerate(eng["calibration"].get("other_windows_cad", ()))]
    for key, window in windows:
        lo, hi = (float(x) for x in window)
        if not th0 <= lo < hi <= th1:
            yield (f"key '{key}': [{lo:g}, {hi:g}] must be increasing and inside the simulated "
                   f"window [{th0:g}, {th1:g}] CAD")
    yield from size_budget_messages(eng)
