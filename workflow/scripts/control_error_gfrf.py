"""Predicted tracking-error spectrum from the error GFRFs F1..F3 (4.21)-(4.24), (4.16)-(4.17),
beside the simulated error's harmonics, low- and high-order designs, stationary reference
-> results/control/error_gfrf.h5.

The plant GFRFs H1..H3 are those of the smooth-orifice actuator (camless.volterra).  They are
checked against closed-loop runs of that same smooth-orifice plant (simulated here), and set
beside the stationary run on the simulation plant (whose orifice may be the sharp one, which the
series does not describe).
"""

import numpy as np

from camless.actuator.nonlinear import NonlinearActuator
from camless.artifacts import Data, read_artifact, write_artifact
from camless.control.cases import plant_linear, reference
from camless.control.closed_loop import simulate
from camless.control.design import controller_from_artifact
from camless.control.error_gfrf import ErrorGFRF, predicted_error_spectrum
from camless.runlog import stage_log
from camless.spectral import harmonics
from camless.volterra.taylor import polynomial_system

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    loop, ctl, eg = science["inner_loop"], science["control"], science["control"]["error_gfrf"]
    model = NonlinearActuator.from_table(snakemake.input.table, loop["k_st_A_per_m"],
                                         loop["x_peq_mm"], science["k_tanh_per_m"], "tanh")
    poly = polynomial_system(model, max(eg["order"], 1))
    run = read_artifact(snakemake.input.run, stage="control_run",
                        require=["t", "r", "low/e", "high/e"])
    if run.attrs["plant"] != "simulation" or run.attrs["case"] != "stationary":
        raise RuntimeError(f"{snakemake.input.run}: needs the stationary simulation run")
    ref = ctl["reference"]
    f1 = ref["stationary"]["f_start_Hz"]
    psi = ref["phase_rad"]
    g1 = ref["amplitude_mm"]
    A = {-1: g1 * np.exp(-1j * psi), 0: 2.0 * (ref["offset_mm"] - loop["x_peq_mm"]),
         1: g1 * np.exp(1j * psi)}
    t = run["t"]
    dt = float(t[1] - t[0])
    after = float(run.attrs["evaluate_after_s"])
    n_per = int(round(1.0 / (f1 * dt)))
    i0 = int(np.searchsorted(t, after))
    n_win = ((t.size - i0) // n_per) * n_per
    H = eg["n_harmonics"]
    data = {"harmonic": Data(np.arange(H + 1), "1", "harmonic m of the 10 Hz reference"),
            "f": Data(f1 * np.arange(H + 1), "Hz", "harmonic frequencies")}
    Pp = plant_linear(model, dt)
    for label, path in (("low", snakemake.input.low), ("high", snakemake.input.high)):
        ctrl = controller_from_artifact(read_artifact(path, stage="control_designs",
                                                      require=["controller/K_x"]))
        egf = ErrorGFRF(ctrl, 2 * np.pi * f1, poly, *Pp)
        E = predicted_error_spectrum(egf, f1, A, H, eg["order"])
        pred = E.sum(axis=0)
        pred[0] *= 0.5  # mean = E(0) / 2 in the convention of (4.13)
        sim = harmonics(run[f"{label}/e"][i0:i0 + n_win] * 1e3, dt, f1, H, t0_s=t[i0])
        res = simulate(model, ctrl, reference(ctl, "stationary"),
                       n_sub=ctl["plant_substeps"]["tanh"], duration_s=float(t[-1] + dt))
        if res.status != 0:
            raise RuntimeError(f"{label}: smooth-orifice closed loop left its valid region")
        sim_tanh = harmonics(res.e[i0:i0 + n_win] * 1e3, dt, f1, H, t0_s=t[i0])
        fgrid = np.linspace(0.0, H * f1, 20 * H + 1)
        data.update({
            f"{label}/predicted": Data(pred, "mm", "error amplitude at m f1 from F1..F_order"),
            f"{label}/predicted_by_order": Data(E, "mm", "E_n(j m w1) of (4.16) [n - 1, m]"),
            f"{label}/simulated": Data(sim_tanh, "mm", "error harmonics, smooth-orifice run"),
            f"{label}/simulated_plant": Data(sim, "mm", "error harmonics of the stationary run "
                                             "on the simulation plant"),
            f"{label}/F1_f": Data(fgrid, "Hz", "axis of |F1|"),
            f"{label}/F1": Data(egf.F1(fgrid), "1", "F1 (4.21), ZOH-held controller"),
        })
        for m in range(H + 1):
            log.info("%s, harmonic %d: predicted %.4g mm, smooth-orifice run %.4g mm, "
                     "simulation plant (%s orifice) %.4g mm", label, m, abs(pred[m]),
                     abs(sim_tanh[m]), run.attrs["orifice"], abs(sim[m]))
    write_artifact(snakemake.output[0], stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data,
                   attrs={"order": eg["order"], "window_periods": n_win // n_per,
                          "plant_orifice": run.attrs["orifice"]})
