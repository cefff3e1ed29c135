"""Figs. 2.12-2.14 from results/engine/study_<study>.h5."""

from camless.artifacts import read_artifact
from camless.plots import save_figure
from camless.plots.engine import plot_valve_study
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule):
    art = read_artifact(snakemake.input.study, stage="engine_study",
                        require=["theta_cad", "case", "valve_names", "lift_mm", "m1_kg", "m2_kg",
                                 "T1_K", "T2_K", "summary/mixing_degree", "summary/ivo_cad"])
    ivo = float(min(art["summary/ivo_cad"]))
    fig = plot_valve_study(art["theta_cad"], list(art["case"]), list(art["valve_names"]),
                           art["lift_mm"], art["m1_kg"], art["m2_kg"], art["T1_K"], art["T2_K"],
                           art["summary/mixing_degree"], snakemake.params.title,
                           (ivo - 10.0, 200.0), lift_panels=snakemake.params.lift_panels)
    save_figure(fig, snakemake.output[0])
