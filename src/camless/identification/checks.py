"""Cross-field configuration checks of the ``identification`` section (Snakefile parse time).

Standard library only (see docs/CONTRIBUTING.md).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

__all__ = ["check_identification_config"]


def check_identification_config(config: Mapping[str, Any],
                                root: str | Path = ".") -> Iterator[str]:
    """Messages for ``identification`` settings that are individually valid but jointly not.

    - ``experiment.f_min_Hz < experiment.f_max_Hz``; amplitudes strictly increasing;
    - the DAQ rate resolves every fitted harmonic of the highest tone:
      ``sample_rate_Hz > 2 x n_fit_harmonics x f_max_Hz``;
    - enough training frequencies after the hold-out for the largest order tried;
    - with ``records.source: user`` the file ``records.user_path`` exists.
    """
    idc = config["identification"]
    ex = idc["experiment"]
    if not ex["f_min_Hz"] < ex["f_max_Hz"]:
        yield (f"keys 'identification.experiment.f_min_Hz' ({ex['f_min_Hz']}) and "
               f"'identification.experiment.f_max_Hz' ({ex['f_max_Hz']}): f_min_Hz must be "
               "below f_max_Hz")
    amps = list(ex["amplitudes_mm"])
    if any(b <= a for a, b in zip(amps, amps[1:], strict=False)):
        yield (f"key 'identification.experiment.amplitudes_mm' ({amps}): amplitudes must "
               "strictly increase")
    fs = ex["sensor"]["sample_rate_Hz"]
    need = 2 * idc["harmonics"]["n_fit_harmonics"] * ex["f_max_Hz"]
    if not fs > need:
        yield (f"key 'identification.experiment.sensor.sample_rate_Hz' ({fs}): must exceed "
               f"2 x identification.harmonics.n_fit_harmonics x "
               f"identification.experiment.f_max_Hz ({need:g} Hz) so that no fitted harmonic "
               "aliases")
    fit = idc["fit"]
    n = ex["n_frequencies"]
    train = n - len(range(fit["holdout_every"] // 2, n, fit["holdout_every"]))
    if train < fit["max_degree"] + 1:
        yield (f"keys 'identification.experiment.n_frequencies' ({n}), "
               f"'identification.fit.holdout_every' ({fit['holdout_every']}) and "
               f"'identification.fit.max_degree' ({fit['max_degree']}): {train} training "
               f"frequencies cannot fit order {fit['max_degree']}; need at least "
               f"max_degree + 1")
    rec = idc["records"]
    if rec["source"] == "user" and not (Path(root) / rec["user_path"]).is_file():
        yield (f"key 'identification.records.user_path' ({rec['user_path']!r}): file does not "
               "exist (records.source is 'user')")
