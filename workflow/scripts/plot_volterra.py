"""Figures 3.1, 3.5, 3.6, 3.7, 3.8 of the analytic Volterra model (one rule per figure).

``snakemake.params.figure`` names the figure; all data come from the artifacts (and, for
Fig. 3.8, the orifice law evaluated by the library).
"""

import numpy as np

from camless.actuator.nonlinear import NonlinearActuator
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
                np.stack([a["valid"] for a in arts]), arts)

    if which == "3.1":
        art = read_artifact(inp.sweep, stage="volterra_sweep", require=["f", "Y", "valid"])
        fig = plots.fig_3_1_output_dft(art["f"], art["Y"], art["valid"], float(art["amplitude"]))
    elif which == "3.5":
        g = read_artifact(inp.gfrf, stage="volterra_gfrf",
                          require=["f", "H1", "grid_f", "H2", "H3_slice"])
        fig = plots.fig_3_5_gfrfs(g["f"], g["H1"], g["grid_f"], g["grid_f"], g["H2"],
                                  g["H3_slice"], float(g.attrs["h3_f3_Hz"]))
    elif which in ("3.6", "3.7"):
        spec = read_artifact(inp.spectra, stage="volterra_spectra",
                             require=["f", "amplitude", "Y", "reported"])
        amps, Ys, valid, arts = sweeps(inp.sweeps)
        if which == "3.6":
            k = int(np.argmin(np.abs(spec["amplitude"] - rep)))
            j = int(np.argmin(np.abs(amps - rep)))
            alt = None
            if "sharp" in inp.keys():
                alt = read_artifact(inp.sharp, stage="volterra_sweep", require=["Y"])["Y"]
            fig = plots.fig_3_6_spectra(spec["f"], spec["Y"][k], spec["reported"][k], Ys[j],
                                        valid[j], rep, Y_sim_alt=alt,
                                        alt_label="simulation, orifice (3.26)")
        else:
            fig = plots.fig_3_7_fundamental(spec["f"], spec["amplitude"], Ys, valid, spec["Y"],
                                            spec["reported"])
    elif which == "3.8":
        loop = science["inner_loop"]
        model = NonlinearActuator.from_table(inp.table, loop["k_st_A_per_m"], loop["x_peq_mm"],
                                             science["k_tanh_per_m"])
        eq = model.eq
        xs = np.linspace(-1.5e-3, 1.5e-3, 241)
        pc = np.linspace(model.params.p_r, model.params.p_s, 201)[1:-1]
        X, P = np.meshgrid(xs, pc - eq.p_ceq, indexing="ij")
        q_tanh = model.flow(X, P)
        q_sharp = model.with_orifice("sharp").flow(X, P)
        amps, Ys, valid, arts = sweeps(inp.sweeps)
        ranges = []
        for A, a in zip(amps, arts, strict=True):
            ok = a["valid"]
            if not ok.any():
                continue
            lo, hi = a["state_min"][ok], a["state_max"][ok]
            ranges.append((f"A = {A * 1e3:.2f} mm (valid tones)", lo[:, 3].min(), hi[:, 3].max(),
                           eq.p_ceq + lo[:, 2].min(), eq.p_ceq + hi[:, 2].max()))
            log.info("working range at A = %.2f mm: x_s %.3f..%.3f mm, p_c %.3f..%.3f MPa",
                     A * 1e3, ranges[-1][1] * 1e3, ranges[-1][2] * 1e3, ranges[-1][3] / 1e6,
                     ranges[-1][4] / 1e6)
        fig = plots.fig_3_8_orifice(xs, pc, q_tanh, q_sharp, eq.p_ceq, ranges)
    else:
        raise ValueError(f"unknown figure {which!r}")
    save_figure(fig, snakemake.output[0])
    log.info("Fig. %s written to %s", which, snakemake.output[0])
