"""Figures 3.10, 3.11 (GFRFs of each identified structure on Fig. 3.5's axes, read from gfrf.h5),
3.12 (spectra) and the order-validation curve; ``snakemake.params.figure`` names the figure.
Reads artifacts and draws only."""

from camless.artifacts import read_artifact
from camless.plots import identification as plots
from camless.plots import save_figure
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    which = snakemake.params.figure
    if which in ("3.10", "3.11"):
        structure = "wiener" if which == "3.10" else "hammerstein"
        gf = read_artifact(snakemake.input.gfrf, stage="identification_gfrf",
                           require=(f"{structure}/H1", f"{structure}/H2",
                                    f"{structure}/H3_slice"))
        fig = plots.fig_3_10_11_gfrfs(gf["f"], gf[f"{structure}/H1"], gf["grid_f"],
                                      gf["grid_f"], gf[f"{structure}/H2"],
                                      gf[f"{structure}/H3_slice"], float(gf.attrs["h3_f3_Hz"]),
                                      structure.capitalize())
        log.info("%s GFRFs from %s", structure, snakemake.input.gfrf)
    elif which == "3.12":
        spec = read_artifact(snakemake.input.spectra, stage="identification_spectra")
        models = list(spec.attrs["models"])
        Y = {"measured": spec["Y_measured"], **{m: spec[f"Y/{m}"] for m in models}}
        err = {m: spec[f"errors/{m}/held_out"] for m in models}
        fig = plots.fig_3_12_spectra(spec["f"], spec["amplitudes"], spec["amplitude"], Y, err)
    else:
        ident = read_artifact(snakemake.input.identified, stage="identification_fit")
        fig = plots.fig_validation_curve(ident["validation/degree"],
                                         ident["validation/train_rms"],
                                         ident["validation/validation_rms"],
                                         int(ident["validation/chosen"]))
    save_figure(fig, snakemake.output[0])
