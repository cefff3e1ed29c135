"""Figures 3.1, 3.5, 3.6, 3.7, 3.8 and the order-error figure of the Volterra strand.

One rule per figure (``snakemake.params.figure``).  Plot-script convention of the strand: read
the artifacts, pass their arrays to one ``camless.plots.volterra`` function, save; no
computing here (Fig. 3.8's data come from the ``volterra_orifice`` stage).
"""

import numpy as np

from camless.artifacts import read_artifact
from camless.plots import save_figure
from camless.plots import volterra as plots
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    which = snakemake.params.figure
    science = dict(snakemake.params.science)
    inp = snakemake.input
    rep = science["report_amplitude_mm"] * 1e-3

    def sweeps(paths):
        arts = [read_artifact(p, stage="volterra_sweep", require=["f", "Y", "valid", "amplitude"])
                for p in paths]
        return (np.array([float(a["amplitude"]) for a in arts]), np.stack([a["Y"] for a in arts]),
                np.stack([a["valid"] for a in arts]))

    if which == "3.1":
        art = read_artifact(inp.sweep, stage="volterra_sweep", require=["f", "Y", "valid"])
        fig = plots.fig_3_1_output_dft(art["f"], art["Y"], art["valid"], float(art["amplitude"]))
    elif which == "3.5":
        g = read_artifact(inp.gfrf, stage="volterra_gfrf",
                          require=["f", "H1", "grid_f", "H2", "H3_slice", "antidiagonal/f",
                                   "antidiagonal/H2"])
        ma = np.abs(g["antidiagonal/H2"])
        fig = plots.fig_3_5_gfrfs(g["f"], g["H1"], g["grid_f"], g["grid_f"], g["H2"],
                                  g["H3_slice"], float(g.attrs["h3_f3_Hz"]),
                                  antidiagonal=(g["antidiagonal/f"], ma / ma.max()))
    elif which in ("3.6", "3.7"):
        spec = read_artifact(inp.spectra, stage="volterra_spectra",
                             require=["f", "amplitude", "Y", "reported", "error_estimate",
                                      "meets_target", "order"])
        amps, Ys, valid = sweeps(inp.sweeps)
        if which == "3.6":
            k = int(np.argmin(np.abs(spec["amplitude"] - rep)))
            j = int(np.argmin(np.abs(amps - rep)))
            alt = None
            if "sharp" in inp.keys():
                alt = read_artifact(inp.sharp, stage="volterra_sweep", require=["Y"])["Y"]
            fig = plots.fig_3_6_spectra(
                spec["f"], spec["Y"][k], spec["reported"][k], Ys[j], valid[j], rep,
                error_estimate=spec["error_estimate"][k], meets_target=spec["meets_target"][k],
                order=spec["order"][k], Y_sim_alt=alt,
                alt_label="simulation, original orifice (3.26), as the thesis",
                target=float(spec.attrs["target_relative_error"]))
        else:
            fig = plots.fig_3_7_fundamental(spec["f"], spec["amplitude"], Ys, valid, spec["Y"],
                                            spec["reported"], spec["error_estimate"],
                                            spec["meets_target"])
    elif which == "3.8":
        o = read_artifact(inp.orifice, stage="volterra_orifice",
                          require=["x_s", "p_c", "q_tanh", "q_sharp", "range_amplitude",
                                   "ranges"])
        ranges = [(f"A = {A * 1e3:.2f} mm (valid tones)", *r)
                  for A, r in zip(o["range_amplitude"], o["ranges"], strict=True)]
        fig = plots.fig_3_8_orifice(o["x_s"], o["p_c"], o["q_tanh"], o["q_sharp"],
                                    float(o.attrs["p_ceq_Pa"]), ranges)
    elif which == "orders":
        e = read_artifact(inp.errors, stage="volterra_errors", require=["orders", "harmonics"])
        o = e.attrs["sim_orifice"]
        fig = plots.fig_order_errors(e["orders"], e["harmonics"], e[f"{o}/relative_median"],
                                     e[f"{o}/relative_max"], e[f"{o}/n_frequencies"],
                                     float(e.attrs["amplitude_mm"]) * 1e-3,
                                     float(e.attrs["target_relative_error"]))
    else:
        raise ValueError(f"unknown figure {which!r}")
    save_figure(fig, snakemake.output[0])
    log.info("Fig. %s written to %s", which, snakemake.output[0])
