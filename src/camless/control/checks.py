"""Cross-field configuration checks of the ``control`` section (run at Snakefile parse time).

Standard library only (see docs/CONTRIBUTING.md).
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

__all__ = ["check_control_config"]


def check_control_config(config: Mapping[str, Any], root: str | Path = ".") -> Iterator[str]:
    """Messages for ``control`` settings that are individually valid but jointly infeasible.

    - each case's ``evaluate_after_s`` below its ``duration_s``, and its frequency positive over
      the run;
    - ``control.reference.offset_mm - amplitude_mm > 0`` (the valve never below its seat);
    - ``control.analysis.f_max_Hz`` below the Nyquist frequency ``sample_rate_Hz / 2``;
    - the stationary period a whole number of control samples (repetitive control's ``L``).
    """
    c = config["control"]
    ref = c["reference"]
    for case in ("stationary", "nonstationary"):
        k = ref[case]
        if not k["evaluate_after_s"] < k["duration_s"]:
            yield (f"keys 'control.reference.{case}.evaluate_after_s' ({k['evaluate_after_s']}) "
                   f"and '.duration_s' ({k['duration_s']}): evaluation must start before the end")
        if k["f_start_Hz"] + k["rate_Hz_per_s"] * k["duration_s"] <= 0:
            yield f"key 'control.reference.{case}': the frequency must stay positive over the run"
    if ref["stationary"]["rate_Hz_per_s"] != 0:
        yield "key 'control.reference.stationary.rate_Hz_per_s' must be 0 (stationary reference)"
    if not ref["offset_mm"] - ref["amplitude_mm"] > 0:
        yield (f"keys 'control.reference.offset_mm' ({ref['offset_mm']}) and 'amplitude_mm' "
               f"({ref['amplitude_mm']}): offset - amplitude must be > 0 (valve above its seat)")
    if not c["analysis"]["f_max_Hz"] < c["sample_rate_Hz"] / 2:
        yield (f"key 'control.analysis.f_max_Hz' ({c['analysis']['f_max_Hz']}) must be below the "
               f"Nyquist frequency {c['sample_rate_Hz'] / 2} Hz of 'control.sample_rate_Hz'")
    L = c["sample_rate_Hz"] / ref["stationary"]["f_start_Hz"]
    if not math.isclose(L, round(L), rel_tol=0, abs_tol=1e-9):
        yield (f"keys 'control.sample_rate_Hz' and 'control.reference.stationary.f_start_Hz': the "
               f"period must be a whole number of samples for repetitive control (got {L})")
