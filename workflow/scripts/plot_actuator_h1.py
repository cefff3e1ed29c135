"""Fig. 3.5a from results/actuator/h1.h5."""

from camless.artifacts import read_artifact
from camless.plots import save_figure
from camless.plots.actuator import plot_h1
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule):
    art = read_artifact(snakemake.input.h1, stage="actuator_h1",
                        require=["f", "H1", "resonance_frequency"])
    fig = plot_h1(art["f"], art["H1"], float(art["resonance_frequency"]))
    save_figure(fig, snakemake.output[0])
