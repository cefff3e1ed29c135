"""Cross-field configuration checks of the ``volterra`` section (run at Snakefile parse time).

Standard library only (see docs/CONTRIBUTING.md).
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from camless.config.budget import over_budget

__all__ = ["amplitude_label", "check_volterra_config", "size_budget_messages"]

# Measured costs (a loaded 2-core machine, Dec 2026; the budget errs on the slow side):
#: bytes per grid point of the H3 slice by harmonic probing (the H2 grid needs less)
_GFRF_BYTES_PER_POINT = 2400.0
#: seconds per grid point of H2 plus the H3 slice
_GFRF_SECONDS_PER_POINT = 5.0e-5
#: seconds per literal Carleman check tuple (order 4 dominates: ~1 s)
_CHECK_SECONDS_PER_TUPLE = 1.5
#: seconds per (tone, amplitude) of the spectra stage at order 4 (doubles per extra order)
_SPECTRA_SECONDS_PER_TONE = 0.03
#: seconds per simulated tone of one sine-sweep job (to the periodic steady state)
_SWEEP_SECONDS_PER_TONE = 0.3


def amplitude_label(amplitude_mm: float) -> str:
    """Wildcard value of an amplitude in file names: ``1.25`` -> ``"1.25"`` (two decimals)."""
    return f"{amplitude_mm:.2f}"


def size_budget_messages(vol: Mapping[str, Any]) -> Iterator[str]:
    """Memory and time of the largest job of each volterra stage against one job's budget."""
    g, sp = vol["gfrf"], vol["spectra"]
    points = g["n_grid"] ** 2
    yield from over_budget(
        ["volterra.gfrf.n_grid", "volterra.gfrf.n_check_tuples"], stage="volterra_gfrf",
        how=(f"{g['n_grid']}^2 grid points x {_GFRF_BYTES_PER_POINT:g} B and "
             f"x {_GFRF_SECONDS_PER_POINT * 1e6:g} us, plus {g['n_check_tuples']} x 4 literal "
             f"checks x {_CHECK_SECONDS_PER_TUPLE:g} s"),
        memory_bytes=points * _GFRF_BYTES_PER_POINT,
        seconds=points * _GFRF_SECONDS_PER_POINT
        + 4 * g["n_check_tuples"] * _CHECK_SECONDS_PER_TUPLE)
    n_amp = len(sp["amplitudes_mm"])
    tones = sp["n_frequencies"] * n_amp
    per_tone = _SPECTRA_SECONDS_PER_TONE * 2.0 ** (vol["order"] - 4)
    yield from over_budget(
        ["volterra.spectra.n_frequencies", "volterra.spectra.amplitudes_mm", "volterra.order"],
        stage="volterra_spectra",
        how=(f"{sp['n_frequencies']} tones x {n_amp} amplitudes x {per_tone:g} s at order "
             f"{vol['order']}"),
        seconds=tones * per_tone)
    yield from over_budget(
        ["volterra.spectra.n_frequencies"], stage="volterra_sweep",
        how=(f"{sp['n_frequencies']} simulated tones per orifice and amplitude x "
             f"{_SWEEP_SECONDS_PER_TONE:g} s"),
        seconds=sp["n_frequencies"] * _SWEEP_SECONDS_PER_TONE)


def check_volterra_config(config: Mapping[str, Any], root: str | Path = ".") -> Iterator[str]:
    """Messages for ``volterra`` settings that are individually valid but jointly infeasible.

    - ``volterra.spectra.f_min_Hz < volterra.spectra.f_max_Hz``;
    - ``volterra.spectra.amplitudes_mm`` strictly increasing, distinct at two decimals (they
      name files), and containing ``volterra.spectra.report_amplitude_mm``;
    - ``volterra.spectra.max_order >= volterra.order``;
    - ``volterra.gfrf.h3_f3_Hz`` inside the grid ``[-grid_f_max_Hz, grid_f_max_Hz]``;
    - the tanh series radius ``pi / (2 k)`` must exceed the DFT's reach: a warning-level
      message is not produced here; tones beyond it are flagged at run time (never summed);
    - every stage's largest job fits one job's memory and time (:func:`size_budget_messages`).
    """
    vol = config["volterra"]
    sp = vol["spectra"]
    if not sp["f_min_Hz"] < sp["f_max_Hz"]:
        yield (f"keys 'volterra.spectra.f_min_Hz' ({sp['f_min_Hz']}) and "
               f"'volterra.spectra.f_max_Hz' ({sp['f_max_Hz']}): f_min_Hz must be below f_max_Hz")
    amps = list(sp["amplitudes_mm"])
    if any(b <= a for a, b in zip(amps, amps[1:], strict=False)):
        yield f"key 'volterra.spectra.amplitudes_mm' ({amps}): amplitudes must strictly increase"
    labels = [amplitude_label(a) for a in amps]
    if len(set(labels)) != len(labels):
        yield (f"key 'volterra.spectra.amplitudes_mm' ({amps}): amplitudes must differ at two "
               f"decimals (they name the sweep files)")
    rep = sp["report_amplitude_mm"]
    if not any(math.isclose(rep, a, abs_tol=5e-3) for a in amps):
        yield (f"key 'volterra.spectra.report_amplitude_mm' ({rep}): must be one of "
               f"'volterra.spectra.amplitudes_mm' {amps}")
    if not sp["max_order"] >= vol["order"]:
        yield (f"key 'volterra.spectra.max_order' ({sp['max_order']}): must be at least "
               f"'volterra.order' ({vol['order']}), the smallest order of the spectra")
    g = vol["gfrf"]
    if not abs(g["h3_f3_Hz"]) <= g["grid_f_max_Hz"]:
        yield (f"key 'volterra.gfrf.h3_f3_Hz' ({g['h3_f3_Hz']}): must lie within "
               f"+-'volterra.gfrf.grid_f_max_Hz' ({g['grid_f_max_Hz']})")
    sw = vol["sweep"]
    for orifice, rate in sw["min_rate_Hz"].items():
        if not rate >= 2 * sp["f_max_Hz"] * sw["n_harmonics"]:
            yield (f"key 'volterra.sweep.min_rate_Hz.{orifice}' ({rate}): must be at least "
                   f"2 x volterra.spectra.f_max_Hz x volterra.sweep.n_harmonics "
                   f"({2 * sp['f_max_Hz'] * sw['n_harmonics']:g} Hz) so that no harmonic aliases")
    yield from size_budget_messages(vol)
