"""Least-squares calibration of C_d and alpha against the Cantera reference (Fig. 2.5)
-> results/engine/calibration.h5."""

import numpy as np

from camless.artifacts import Data, read_artifact, write_artifact
from camless.engine.calibration import calibrate_cd_alpha
from camless.engine.params import model_from_config
from camless.engine.single_zone import simulate_single_zone
from camless.engine.solver import SolverOptions
from camless.runlog import stage_log

SIGNALS = ("p_Pa", "T_K", "m_kg")
UNITS = {"p_Pa": "Pa", "T_K": "K", "m_kg": "kg"}

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    cal_cfg = science["calibration"]
    ref = science["reference"]
    need = ["theta_cad"] + [f"{p}/{s}" for p in ("variable", "constant") for s in SIGNALS]
    art = read_artifact(snakemake.input.reference, stage="engine_reference", require=need)
    theta = art["theta_cad"]
    model = model_from_config(science["model"])
    opts = SolverOptions.from_config(science["model"]["solver"])

    # cross-method check: with constant properties the reference solves our equations
    same = simulate_single_zone(model.with_(Cd=ref["Cd"], alpha=ref["alpha"]), theta, opts,
                                case="constant-property check")
    dev = {k: float(np.max(np.abs(getattr(same, k) - art[f"constant/{k}"]))
                    / np.max(np.abs(art[f"constant/{k}"]))) for k in SIGNALS}
    log.info("single zone vs constant-property Cantera, max relative difference: %s", dev)

    window = tuple(cal_cfg["window_cad"])
    refs = (art["variable/p_Pa"], art["variable/T_K"], art["variable/m_kg"])
    cal = calibrate_cd_alpha(model, theta, *refs, window_cad=window,
                             initial_guess=(cal_cfg["initial_Cd"], cal_cfg["initial_alpha"]),
                             options=opts)
    log.info("fitted Cd = %.5f +- %.5f, alpha = %.5f +- %.5f (reference %.3f, %.3f), %d evals",
             cal.Cd, cal.Cd_std, cal.alpha, cal.alpha_std, ref["Cd"], ref["alpha"],
             cal.n_evaluations)
    log.info("rms relative misfit before %s after %s", cal.rms_rel_initial, cal.rms_rel)
    # the same fit on the other windows, started from the main one
    fits = [cal] + [calibrate_cd_alpha(model, theta, *refs, window_cad=tuple(w),
                                       initial_guess=(cal.Cd, cal.alpha), options=opts)
                    for w in cal_cfg["other_windows_cad"]]
    for fit in fits[1:]:
        log.info("window %s CAD: Cd = %.5f, alpha = %.5f, rms misfit %s", fit.window_cad,
                 fit.Cd, fit.alpha, fit.rms_rel)
    spread = {name: (min(vals), max(vals), std) for name, vals, std in (
        ("Cd", [f.Cd for f in fits], cal.Cd_std), ("alpha", [f.alpha for f in fits],
                                                   cal.alpha_std))}
    for name, (lo, hi, std) in spread.items():
        # the refit spread is the honest uncertainty; say so where the standard error hides it
        (log.warning if hi - lo > std else log.info)(
            "refit spread of %s over %d windows: %.5f to %.5f (%.2g), Gauss-Newton standard "
            "error %.2g", name, len(fits), lo, hi, hi - lo, std)
    fitted = simulate_single_zone(model.with_(Cd=cal.Cd, alpha=cal.alpha), theta, opts,
                                  case="calibrated")
    initial = simulate_single_zone(model.with_(Cd=cal.initial_guess[0],
                                               alpha=cal.initial_guess[1]), theta, opts,
                                   case="initial guess")
    lifts = np.array([v.lift(theta) for v in model.valves]) * 1e3
    data = {
        "theta_cad": Data(theta, "CAD", "crank angle"),
        "Cd": Data(cal.Cd, "1", "fitted discharge coefficient of (2.10)-(2.11)"),
        "alpha": Data(cal.alpha, "1", "fitted Woschni factor of (2.9)"),
        "Cd_std": Data(cal.Cd_std, "1", "standard error of Cd (Gauss-Newton)"),
        "alpha_std": Data(cal.alpha_std, "1", "standard error of alpha (Gauss-Newton)"),
        "reference_Cd": Data(ref["Cd"], "1", "Cd used by the Cantera reference"),
        "reference_alpha": Data(ref["alpha"], "1", "alpha used by the Cantera reference"),
        "window_cad": Data(np.array(window), "CAD", "crank-angle window of the fit"),
        "windows/window_cad": Data(np.array([f.window_cad for f in fits]), "CAD",
                                   "fit windows (n, 2): the main one, then other_windows_cad"),
        "windows/Cd": Data(np.array([f.Cd for f in fits]), "1", "Cd fitted on each window"),
        "windows/alpha": Data(np.array([f.alpha for f in fits]), "1",
                              "alpha fitted on each window"),
        "valve_names": Data([v.name for v in model.valves], "", "valve names"),
        "lift_mm": Data(lifts, "mm", "valve lift profiles (n_valves, n_theta)"),
    }
    for k in SIGNALS:
        data[f"windows/rms_rel/{k}"] = Data(np.array([f.rms_rel[k[0]] for f in fits]), "1",
                                            "rms misfit / rms reference on each window")
        data[f"rms_rel/{k}"] = Data(cal.rms_rel[k[0]], "1", "rms misfit / rms reference, fit")
        data[f"rms_rel_initial/{k}"] = Data(cal.rms_rel_initial[k[0]], "1",
                                            "rms misfit / rms reference, initial guess")
        data[f"constant_check/{k}"] = Data(dev[k], "1", "max |single zone - constant-property "
                                           "Cantera| / max |Cantera| at the reference Cd, alpha")
        data[f"fitted/{k}"] = Data(getattr(fitted, k), UNITS[k], "single zone, fitted Cd, alpha")
        data[f"initial/{k}"] = Data(getattr(initial, k), UNITS[k], "single zone, initial guess")
        data[f"reference/{k}"] = Data(art[f"variable/{k}"], UNITS[k], "Cantera, variable props")
    science["reference_params_sha256"] = art.attrs["params_sha256"]
    write_artifact(snakemake.output[0], stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data)
