"""Closed-loop runs of the low- and high-order designs on one plant for one reference
-> results/control/run_<plant>_<case>.h5.

Plant ``simulation``: the unperturbed nonlinear actuator (orifice from config).  Plant
``experiment``: the perturbed actuator with the sensor chain of the identification strand's
measurement stand-in.  Time traces, errors after the transient (max, RMS), DFT amplitude spectra
of control input and error over the evaluation window and their Gaussian STFT (4.11).
"""

import numpy as np

from camless.actuator.nonlinear import NonlinearActuator
from camless.artifacts import Data, read_artifact, write_artifact
from camless.control.cases import reduction, reference, run_data, stft_times
from camless.control.closed_loop import simulate
from camless.control.design import controller_from_artifact
from camless.runlog import stage_log
from camless.spectral import amplitude_spectrum, stft

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    loop, ctl = science["inner_loop"], science["control"]
    case, plant_name = science["case"], science["plant"]
    model = NonlinearActuator.from_table(snakemake.input.table, loop["k_st_A_per_m"],
                                         loop["x_peq_mm"], science["k_tanh_per_m"], ctl["orifice"])
    sensor, x_init = None, None
    if plant_name == "experiment":
        from camless.control.experiment_plant import experiment_plant

        model, sensor, x_init = experiment_plant(model, science["experiment"], science["seed"])
        log.info("experiment plant: %s; sensor noise %.3g um, %d bits, LSB %.3g um",
                 model.perturbation, sensor.noise_std_m * 1e6, sensor.bits, sensor.step_m * 1e6)
    ref = reference(ctl, case)
    after = ctl["reference"][case]["evaluate_after_s"]
    sp = ctl["spectra"]
    times = stft_times(ctl)
    data = {}
    mets = {}
    for label, path in (("low", snakemake.input.low), ("high", snakemake.input.high)):
        art = read_artifact(path, stage="control_designs", require=["controller/K_x"])
        ctrl = controller_from_artifact(art)
        res = simulate(model, ctrl, ref, n_sub=ctl["plant_substeps"][model.orifice],
                       sensor=sensor, x_init=x_init).checked(f"{ctrl.name} on the {plant_name} "
                                                             f"plant")
        m, f_dft, run = run_data(res, after, sp["f_max_Hz"], prefix=f"{label}/")
        mets[label] = m
        log.info("%s (%s) on %s, %s: max |e| %.4g mm, RMS %.4g mm, max |u| %.4g mm", label,
                 ctrl.name, plant_name, case, m.max_error_m * 1e3, m.rms_error_m * 1e3,
                 m.max_input_m * 1e3)
        fs = np.linspace(0.0, sp["f_max_Hz"], sp["n_stft_frequencies"])
        data.update(run)
        data.update({
            f"{label}/design": Data(ctrl.name, "", "design artifact name"),
            f"{label}/y_measured": Data(res.y_measured, "m", "output seen by the controller"),
            f"{label}/stft_e": Data(np.abs(stft(res.e, ctrl.dt_s, times, fs,
                                                sp["stft_width_s"])), "m",
                                    "|STFT| (4.11) of e [time, f]"),
            f"{label}/stft_u": Data(np.abs(stft(res.u, ctrl.dt_s, times, fs,
                                                sp["stft_width_s"])), "m",
                                    "|STFT| (4.11) of u [time, f]"),
        })
    f_r, Ur = amplitude_spectrum(res.r[res.t >= after], ctrl.dt_s)
    red = reduction(mets["low"].max_error_m, mets["high"].max_error_m)
    red_rms = reduction(mets["low"].rms_error_m, mets["high"].rms_error_m)
    log.info("reduction of the max error, high vs low order: %.1f %% (RMS %.1f %%)", red, red_rms)
    data.update({
        "t": Data(res.t, "s", "control sample times"),
        "r": Data(res.r, "m", "reference deviation r - x_peq (4.28)"),
        "frequency": Data(res.frequency_hz, "Hz", "omega_1(t) / (2 pi)"),
        "dft_f": Data(f_dft, "Hz", "DFT frequencies"),
        "dft_r": Data(Ur[f_r <= sp["f_max_Hz"]], "m",
                      "DFT amplitude of r - x_peq (evaluation window)"),
        "stft_t": Data(times, "s", "STFT window centres"),
        "stft_f": Data(fs, "Hz", "STFT frequencies"),
        "reduction_max": Data(red, "%", "100 (1 - max_high / max_low)"),
        "reduction_rms": Data(red_rms, "%", "100 (1 - rms_high / rms_low)"),
    })
    write_artifact(snakemake.output[0], stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data,
                   attrs={"plant": plant_name, "case": case, "evaluate_after_s": after,
                          "orifice": model.orifice,
                          "x_peq_m": model.loop.x_peq})
