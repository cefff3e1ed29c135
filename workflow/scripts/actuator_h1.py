"""First-order GFRF H1 over the configured grid -> results/actuator/h1.h5."""

import numpy as np

from camless.actuator.linear import LinearModel, frequency_response, resonance
from camless.artifacts import Data, read_artifact, write_artifact
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    cfg = science["h1"]
    lin = read_artifact(snakemake.input.linearization, stage="actuator_linearization",
                        require=["linear/A", "linear/B", "linear/C", "linear/D"])
    model = LinearModel(A=lin["linear/A"], B=lin["linear/B"], C=lin["linear/C"],
                        D=lin["linear/D"])
    f = np.linspace(cfg["f_min_Hz"], cfg["f_max_Hz"], cfg["n_frequencies"])
    h1 = frequency_response(model, f)
    f_res, peak = resonance(model, cfg["f_min_Hz"], cfg["f_max_Hz"])
    log.info("resonance of |H1|: %.4f Hz, peak %.4f (DC gain %.4f)", f_res, peak, abs(h1[0]))
    science["linearization_params_sha256"] = lin.attrs["params_sha256"]
    write_artifact(
        snakemake.output[0],
        stage=snakemake.rule,
        params=science,
        code_sha256=snakemake.params.code,
        data={
            "f": Data(f, "Hz", "frequency grid"),
            "H1": Data(h1, "m/m", "H1(j 2 pi f) = C (jwI - A)^-1 B, eq. (3.44)"),
            "resonance_frequency": Data(f_res, "Hz", "argmax |H1|, refined by bounded search"),
            "resonance_peak": Data(peak, "m/m", "max |H1|"),
        },
    )
