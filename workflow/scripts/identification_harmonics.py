"""Records (synthetic or the user's) -> harmonics.h5: DC and harmonics 1..4 with noise estimates.

A user's harmonics export (camless.identification.harmonic_export) is checked and taken as is.

Every record is checked (NaN/inf, lengths, whole periods, sample rate, periodic steadiness,
sweep size); the first problem stops the stage with one error naming file, tone and problem,
and nothing is written.
"""

import numpy as np

from camless.artifacts import Data, write_artifact
from camless.identification.harmonic_export import is_harmonic_export, read_harmonic_export
from camless.identification.harmonics import ExtractionSettings, extract_harmonics
from camless.identification.records import read_invalid, read_records
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    path = snakemake.input.records
    if is_harmonic_export(path):      # the user gave harmonics with their standard errors
        hs = read_harmonic_export(path)
        log.info("%s: harmonics export, taken as given (no time records to check)", path)
    else:
        hs_cfg = science["harmonics"]
        settings = ExtractionSettings(n_harmonics=4, n_fit_harmonics=hs_cfg["n_fit_harmonics"],
                                      steady_rel_tol=hs_cfg["steady_rel_tol"],
                                      steady_sigma=hs_cfg["steady_sigma"])
        hs = extract_harmonics(read_records(path), settings, source=str(path))
    invalid = read_invalid(path)
    log.info("%s: %d tones, %d distinct frequencies, %d amplitudes; %d tones listed invalid",
             path, hs.f_hz.size, np.unique(hs.f_hz).size, np.unique(hs.amplitude_m).size,
             len(invalid))
    log.info("largest first-to-last-period drift %.3g of |Y1|; median noise of Y1 %.3g m "
             "(%.3g of |Y1|)", hs.drift.max(), np.median(hs.noise[:, 1]),
             np.median(hs.noise[:, 1] / np.abs(hs.Y[:, 1])))
    write_artifact(
        snakemake.output[0], stage=snakemake.rule, params=science,
        code_sha256=snakemake.params.code,
        attrs={"records": str(path), "convention": "u = |U| sin(w t), U = -j|U|; "
               "y = Y0/2 + sum Re(Ym e^{jmwt}) (3.10)"},
        data={
            "label": Data(list(hs.label), "", "record label of each tone"),
            "f": Data(hs.f_hz, "Hz", "tone frequency"),
            "amplitude": Data(hs.amplitude_m, "m", "commanded amplitude"),
            "U": Data(hs.U, "m", "measured input fundamental (-j|U|)"),
            "Y": Data(hs.Y, "m", "output harmonics m = 0..4 [tone, m]; Y0 twice the mean"),
            "noise": Data(hs.noise, "m", "standard error of each harmonic [tone, m]: "
                          "period-to-period scatter (>= 3 periods) else off-harmonic residual"),
            "noise_scatter": Data(hs.noise_scatter, "m", "period-to-period scatter estimate"),
            "noise_residual": Data(hs.noise_residual, "m", "off-harmonic residual estimate"),
            "periods": Data(hs.periods, "1", "whole periods used"),
            "drift": Data(hs.drift, "1", "largest first-to-last-period change over |Y1|"),
            "invalid/f": Data(np.array([t[0] for t in invalid], dtype=float), "Hz",
                              "tones without a record (from the record file)"),
            "invalid/amplitude": Data(np.array([t[1] for t in invalid], dtype=float), "m", ""),
            "invalid/reason": Data([t[2] for t in invalid] or [""], "", "why"),
        },
    )
