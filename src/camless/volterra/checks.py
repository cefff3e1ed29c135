"""Cross-field configuration checks of the ``volterra`` section (run at Snakefile parse time).

Standard library only (see docs/CONTRIBUTING.md).
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

__all__ = ["amplitude_label", "check_volterra_config"]


def amplitude_label(amplitude_mm: float) -> str:
    """Wildcard value of an amplitude in file names: ``1.25`` -> ``"1.25"`` (two decimals)."""
    return f"{amplitude_mm:.2f}"


def check_volterra_config(config: Mapping[str, Any], root: str | Path = ".") -> Iterator[str]:
    """Messages for ``volterra`` settings that are individually valid but jointly infeasible.

    - ``volterra.spectra.f_min_Hz < volterra.spectra.f_max_Hz``;
    - ``volterra.spectra.amplitudes_mm`` strictly increasing, distinct at two decimals (they
      name files), and containing ``volterra.spectra.report_amplitude_mm``;
    - ``volterra.spectra.max_order >= volterra.order``;
    - ``volterra.gfrf.h3_f3_Hz`` inside the grid ``[-grid_f_max_Hz, grid_f_max_Hz]``;
    - the tanh series radius ``pi / (2 k)`` must exceed the DFT's reach: a warning-level
      message is not produced here; tones beyond it are flagged at run time (never summed).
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
