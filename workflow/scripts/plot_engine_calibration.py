"""Fig. 2.5 from results/engine/calibration.h5."""

from camless.artifacts import read_artifact
from camless.plots import save_figure
from camless.plots.engine import plot_calibration
from camless.runlog import stage_log

SIGNALS = ("p_Pa", "T_K", "m_kg")

with stage_log(snakemake.log[0], snakemake.rule):
    need = ["theta_cad", "lift_mm", "valve_names", "Cd", "alpha", "window_cad"] + [
        f"{g}/{s}" for g in ("fitted", "initial", "reference") for s in SIGNALS]
    art = read_artifact(snakemake.input.calibration, stage="engine_calibration", require=need)
    pick = {g: {s: art[f"{g}/{s}"] for s in SIGNALS} for g in ("fitted", "initial", "reference")}
    labels = {"ref": f"Cantera reference (Cd {float(art['reference_Cd']):.2f}, alpha "
                     f"{float(art['reference_alpha']):.2f})",
              "fitted": f"ours, fitted (Cd {float(art['Cd']):.3f}, alpha "
                        f"{float(art['alpha']):.3f})",
              "initial": "ours, initial guess"}
    fig = plot_calibration(art["theta_cad"], art["lift_mm"], list(art["valve_names"]),
                           pick["reference"], pick["fitted"], pick["initial"], labels,
                           tuple(art["window_cad"]))
    save_figure(fig, snakemake.output[0])
