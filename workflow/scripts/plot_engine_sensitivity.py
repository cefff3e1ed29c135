"""The lift-profile sensitivity map from results/engine/sensitivity.h5."""

from camless.artifacts import read_artifact
from camless.plots import save_figure
from camless.plots.engine import plot_sensitivity
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule):
    art = read_artifact(snakemake.input.table, stage="engine_sensitivity_table",
                        require=["max_lift_mm", "ramp_cad", "claim", "quantity", "unit", "holds",
                                 "value", "verdict_changed", "value_change_rel",
                                 "expected"])
    fig = plot_sensitivity(art["max_lift_mm"], art["ramp_cad"], list(art["claim"]),
                           art["holds"], art["value"], list(art["quantity"]), list(art["unit"]),
                           changed=art["verdict_changed"], value_change=art["value_change_rel"],
                           expected=list(art["expected"]))
    save_figure(fig, snakemake.output[0])
