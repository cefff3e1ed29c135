"""N(theta), the in-situ Planck fit (2.32) and eta by the temperature and area routes against
the engine's eta sweep -> results/imaging/eta_calibration.h5."""

import numpy as np

from camless.artifacts import Data, read_artifact, write_artifact
from camless.imaging.chain import ROUTES, StackSegmentation, calibrate_routes
from camless.imaging.eta_calibration import model_table
from camless.imaging.params import calibration_from_config
from camless.imaging.thermometry import normalizing_factor
from camless.runlog import stage_log

SEG = ["crank_angle_cad", "cluster_mean", "cluster_count", "piston_mean", "mixed", "area_labels",
       "area_partial", "mixed_excess"]

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    calib = calibration_from_config(science["calibration"])
    sg = read_artifact(snakemake.input.segmentation, stage="imaging_segmentation", require=SEG)
    sw = read_artifact(snakemake.input.eta_sweep, stage="engine_eta_sweep",
                       require=["theta_cad", "eta", "T1_K", "T2_K", "V1_m3", "V_cyl_m3"])
    theta = sg["crank_angle_cad"]
    variants = {k.split("/", 1)[1]: v for k, v in sg.data.items()
                if k.startswith("area_variants/")}
    seg = StackSegmentation(None, sg["cluster_mean"], sg["cluster_count"], sg["piston_mean"],
                            sg["mixed"].astype(bool), None, None, sg["area_labels"],
                            sg["area_partial"], variants, None, sg["mixed_excess"])
    angles = np.unique(theta)
    model = model_table(sw["theta_cad"], sw["eta"], sw["T1_K"], sw["T2_K"], sw["V1_m3"],
                        sw["V_cyl_m3"], angles)
    # T2 does not depend on eta (sec. 2.3.1); take the sweep's first row
    T2_model = np.interp(theta, sw["theta_cad"], sw["T2_K"][0])
    routes, zi, thermo = calibrate_routes(theta, seg, model, calib, T2_model)
    _, N_ang = normalizing_factor(theta, seg.piston_mean)
    trusted = routes[calib.trusted_route]
    for r in routes.values():
        log.info("%s: eta = %.2f [%.2f, %.2f] (statistical [%.2f, %.2f]; variants %s)%s",
                 r.route, r.eta, r.lo, r.hi, r.stat_lo, r.stat_hi,
                 {k: round(v, 2) for k, v in r.systematic.items()},
                 " AT THE EDGE OF THE SWEEP" if r.at_edge else "")
    log.info("in-situ Planck: A1 = %.1f K, A2 = %.4g, A3 = %.3g", thermo.planck.A1_K,
             thermo.planck.A2, thermo.planck.A3)
    log.info("mixed cluster: mean (U - B)/U = %.4f (what is not the gas-free background)",
             np.nanmean(seg.mixed_excess))
    science["inputs"] = {"segmentation": sg.attrs["params_sha256"],
                         "eta_sweep": sw.attrs["params_sha256"]}
    data = {
        "eta": Data(trusted.eta, "1", "eta of the trusted route (fed to the studies)"),
        "eta_lo": Data(trusted.lo, "1", "lower end of its interval"),
        "eta_hi": Data(trusted.hi, "1", "upper end of its interval"),
        "trusted_route": Data(calib.trusted_route, "", "the trusted route"),
        "routes": Data(list(ROUTES), "", "routes scored"),
        "crank_angle_cad": Data(theta, "CAD", "crank angle of each frame"),
        "N_angles_cad": Data(N_ang[0], "CAD", "angles of N(theta)"),
        "N": Data(N_ang[1], "1", "normalizing factor N(theta) (piston pixels)"),
        "U_mixed": Data(zi.mixed, "counts", "normalized mean intensity, mixed cluster"),
        "U_sparse": Data(zi.sparse, "counts", "normalized mean intensity, sparse-soot cluster"),
        "U_dense": Data(zi.dense, "counts", "normalized mean intensity, dense-soot cluster"),
        "U_unmixed": Data(zi.unmixed, "counts", "normalized mean intensity, unmixed zone"),
        "U_piston": Data(zi.piston, "counts", "normalized mean intensity, piston"),
        "planck_A": Data([thermo.planck.A1_K, thermo.planck.A2, thermo.planck.A3], "",
                         "A1 [K], A2 [counts], A3 [1] of (2.32)"),
        "planck_fit_U": Data(thermo.fit_U, "counts", "intensities the fit used"),
        "planck_fit_T_K": Data(thermo.fit_T_K, "K", "their temperatures"),
        "T1_estimate_K": Data(thermo.T1_K, "K", "mixed-zone temperature, (2.32) of U~_1/2"),
        "T2_estimate_K": Data(thermo.T2_K, "K", "unmixed-zone temperature, (2.32) of U~_2"),
        "mixed_excess": Data(seg.mixed_excess, "1", "mean (U - B)/U over the mixed cluster"),
        "model/eta": Data(model.eta, "1", "eta of the sweep"),
        "model/theta_cad": Data(model.theta_cad, "CAD", "imaged angles"),
        "model/T1_K": Data(model.T1_K, "K", "model T1 (n_eta, n_angles)"),
        "model/T2_K": Data(model.T2_K, "K", "model T2 (n_eta, n_angles)"),
        "model/V1_fraction": Data(model.V1_fraction, "1", "model V1/V (n_eta, n_angles)"),
    }
    for name, r in routes.items():
        g = f"route/{name}"
        data |= {
            f"{g}/eta": Data(r.eta, "1", "best eta"),
            f"{g}/lo": Data(r.lo, "1", "interval, statistical and systematic"),
            f"{g}/hi": Data(r.hi, "1", "interval, statistical and systematic"),
            f"{g}/stat_lo": Data(r.stat_lo, "1", "statistical interval"),
            f"{g}/stat_hi": Data(r.stat_hi, "1", "statistical interval"),
            f"{g}/at_edge": Data(r.at_edge, "", "estimate at an end of the eta sweep"),
            f"{g}/angles_cad": Data(r.angles_cad, "CAD", "angles fitted"),
            f"{g}/mean": Data(r.mean, "K" if name == "temperature" else "1",
                              "per-angle estimate"),
            f"{g}/se": Data(r.se, "K" if name == "temperature" else "1", "its standard error"),
            f"{g}/eta_grid": Data(r.eta_grid, "1", "eta grid of the fit"),
            f"{g}/chi2": Data(r.chi2, "1", "chi^2 on the grid"),
            f"{g}/variant_names": Data(list(r.systematic) or [""], "", "systematic variants"),
            f"{g}/variant_eta": Data(list(r.systematic.values()) or [np.nan], "1",
                                     "eta of each variant"),
        }
    write_artifact(snakemake.output[0], stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data)
