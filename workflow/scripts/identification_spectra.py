"""Identified models and the analytic Volterra model against the measured harmonics -> spectra.h5.

Predicted harmonics 0..4 of the Wiener and Hammerstein models (3.53)-(3.62) and of the analytic
GFRFs (3.10)-(3.11) at every measured tone; normalized errors per harmonic and per model on the
held-out tones and on all tones, over the tones all three models report (Fig. 3.12).
"""

import numpy as np

from camless.actuator.nonlinear import NonlinearActuator
from camless.artifacts import Data, read_artifact, write_artifact
from camless.identification.analytic import analytic_spectra
from camless.identification.harmonics import HarmonicSet
from camless.identification.identify import holdout_mask, spectra_errors
from camless.identification.model_io import read_identified
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    hs = HarmonicSet.from_artifact(read_artifact(snakemake.input.harmonics,
                                                 stage="identification_harmonics"))
    ident = read_artifact(snakemake.input.identified, stage="identification_fit",
                          require=("held_out_f",))
    models = read_identified(snakemake.input.identified)
    held = np.isin(hs.f_hz, np.atleast_1d(ident["held_out_f"]))
    if not np.array_equal(held, holdout_mask(hs.f_hz, science["holdout_every"])):
        raise RuntimeError("held-out tones of identified.h5 differ from the configured rule")
    loop, vol = science["inner_loop"], science["volterra"]
    nominal = NonlinearActuator.from_table(snakemake.input.table, loop["k_st_A_per_m"],
                                           loop["x_peq_mm"], vol["k_tanh_per_m"])
    Ya = analytic_spectra(nominal, hs.f_hz, hs.amplitude_m, order=vol["order"],
                          max_tail_ratio=vol["max_tail_ratio"])
    reported = np.all(np.isfinite(Ya), axis=1)
    log.info("analytic series reported at %d of %d measured tones", reported.sum(), hs.f_hz.size)
    preds = {s: m.spectra(hs.omega, hs.U) for s, m in models.items()}
    preds["analytic"] = Ya
    Ym = hs.Y[:, :5]
    amps = np.unique(hs.amplitude_m)
    data = {
        "f": Data(hs.f_hz, "Hz", "tone frequency"),
        "amplitude": Data(hs.amplitude_m, "m", "commanded amplitude"),
        "amplitudes": Data(amps, "m", "distinct amplitudes (rows of by_amplitude)"),
        "U": Data(hs.U, "m", "measured input fundamental"),
        "Y_measured": Data(Ym, "m", "measured harmonics 0..4 [tone, m]"),
        "noise": Data(hs.noise[:, :5], "m", "standard error of the measured harmonics"),
        "held_out": Data(held, "", "tone held out of every fit"),
        "analytic_reported": Data(reported, "", "the analytic series is summed at this tone"),
    }
    for name, Y in preds.items():
        data[f"Y/{name}"] = Data(Y, "m", f"{name} model harmonics 0..4 [tone, m]")
        for scope, mask in (("held_out", held & reported), ("all", reported)):
            e = spectra_errors(Y, Ym, mask)
            data[f"errors/{name}/{scope}"] = Data(e, "1", "sqrt(sum |Y_model - Y|^2 / sum |Y|^2)"
                                                  f" per harmonic 0..4, {scope} tones the "
                                                  "analytic series reports")
            log.info("%s, %s tones: errors per harmonic %s", name, scope, np.round(e, 4))
        data[f"errors/{name}/by_amplitude"] = Data(
            np.array([spectra_errors(Y, Ym, reported & (hs.amplitude_m == a)) for a in amps]),
            "1", "errors per harmonic [amplitude, m], all reported tones")
    write_artifact(snakemake.output[0], stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code,
                   attrs={"models": list(preds)}, data=data)
