"""Figs. 2.8, 2.10 and 2.11 from the imaging artifacts."""

import numpy as np

from camless.artifacts import read_artifact
from camless.imaging.eta_calibration import ModelTable
from camless.plots import save_figure
from camless.plots.imaging import plot_intensities, plot_segmentation, plot_temperatures
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    fr = read_artifact(snakemake.input.frames, stage=("imaging_frames", "imaging_import"),
                       require=["frames", "crank_angle_cad", "cycle"])
    sg = read_artifact(snakemake.input.segmentation, stage="imaging_segmentation",
                       require=["labels"])
    ec = read_artifact(snakemake.input.eta_calibration, stage="imaging_eta_calibration",
                       require=["crank_angle_cad", "U_mixed", "U_sparse", "U_dense", "U_piston",
                                "N", "N_angles_cad", "T1_estimate_K", "T2_estimate_K",
                                "trusted_route", "routes"])
    true_eta = (float(read_artifact(snakemake.input.truth, stage="imaging_frames",
                                    require=["true_eta"])["true_eta"])
                if "truth" in snakemake.input.keys() else None)
    theta, cycle = fr["crank_angle_cad"], fr["cycle"]
    first = int(cycle.min())
    picks = []
    for a in snakemake.params.angles_cad:
        hit = np.flatnonzero((theta == a) & (cycle == first))
        if hit.size:
            picks.append(int(hit[0]))
    if not picks:  # user frames at other angles: the first cycle's frames, up to four
        picks = list(np.flatnonzero(cycle == first)[:4])
    fig = plot_segmentation([theta[i] for i in picks], [fr["frames"][i] for i in picks],
                            [sg["labels"][i] for i in picks])
    save_figure(fig, snakemake.output.fig_2_8)
    U = {k: ec[f"U_{k}"] for k in ("dense", "sparse", "mixed", "piston")}
    save_figure(plot_intensities(ec["crank_angle_cad"], U, ec["N_angles_cad"], ec["N"]),
                snakemake.output.fig_2_10)
    model = ModelTable(ec["model/eta"], ec["model/theta_cad"], ec["model/T1_K"],
                       ec["model/T2_K"], ec["model/V1_fraction"])
    routes = {str(r): (float(ec[f"route/{r}/eta"]), float(ec[f"route/{r}/lo"]),
                       float(ec[f"route/{r}/hi"])) for r in ec["routes"]}
    eta_t = routes["temperature"][0]
    trusted = str(ec["trusted_route"])
    eta_a = routes[trusted][0]
    T1 = model.curves("T1_K", np.array([eta_t, eta_a]))
    fig = plot_temperatures(ec["crank_angle_cad"], ec["T1_estimate_K"], ec["T2_estimate_K"],
                            model.theta_cad, T1[0], model.T2_K[0], eta_t, T1[1], eta_a, routes,
                            true_eta)
    save_figure(fig, snakemake.output.fig_2_11)
    log.info("routes: %s (true eta %s)", routes, true_eta)
