"""Fig. 2.6 from results/engine/eta_sweep.h5."""

from camless.artifacts import read_artifact
from camless.plots import save_figure
from camless.plots.engine import plot_eta_sweep
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule):
    art = read_artifact(snakemake.input.eta_sweep, stage="engine_eta_sweep",
                        require=["theta_cad", "eta", "mixing_degree", "T1_K", "T2_K", "ivo_cad",
                                 "ivc_cad"])
    fig = plot_eta_sweep(art["theta_cad"], art["eta"], art["mixing_degree"], art["T1_K"],
                         art["T2_K"], (float(art["ivo_cad"]) - 10.0, float(art["ivc_cad"]) + 10))
    save_figure(fig, snakemake.output[0])
