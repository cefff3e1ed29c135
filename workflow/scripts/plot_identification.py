"""Figures 3.10, 3.11 (GFRFs of each identified structure on Fig. 3.5's axes), 3.12 (spectra) and
the order-validation curve; ``snakemake.params.figure`` names the figure."""

import numpy as np

from camless.artifacts import read_artifact
from camless.identification.model_io import read_identified
from camless.plots import identification as plots
from camless.plots import save_figure
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    which = snakemake.params.figure
    science = dict(snakemake.params.science)
    if which in ("3.10", "3.11"):
        structure = "wiener" if which == "3.10" else "hammerstein"
        model = read_identified(snakemake.input.identified)[structure]
        sp, g = science["spectra"], science["gfrf"]
        f = np.linspace(sp["f_min_Hz"], sp["f_max_Hz"], sp["n_frequencies"])
        grid = np.linspace(-g["grid_f_max_Hz"], g["grid_f_max_Hz"], g["n_grid"])
        F1, F2 = np.meshgrid(grid, grid, indexing="ij")
        # SI m^(1-n) -> mm/mm^n as Fig. 3.5
        h1 = model.gfrf(f)
        h2 = model.gfrf(F1, F2) * 1e-3
        h3 = model.gfrf(F1, F2, np.full_like(F1, g["h3_f3_Hz"])) * 1e-6
        log.info("%s: |H1| peak %.4g at %.1f Hz", structure, np.abs(h1).max(),
                 f[np.argmax(np.abs(h1))])
        fig = plots.fig_3_10_11_gfrfs(f, h1, grid, grid, h2, h3, g["h3_f3_Hz"],
                                      structure.capitalize())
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
