"""Every controller of chapter 4 -> results/control/design_<name>.h5 (one artifact per design).

Low/high-order internal models with pole placement (4.25)-(4.26), robust RC (4.27), and the
LMI-scheduled time-varying internal models (4.32)-(4.33).  Each design's sampled-data closed loop
is analysed on the plant's own linearization (eigenvalues, margins, peak |F1| (4.21)).  All designs
are built and checked before any artifact is written: an infeasible LMI or an unstable loop stops
the stage with the reason and leaves no design artifact.
"""

import numpy as np

from camless.actuator.nonlinear import NonlinearActuator
from camless.artifacts import Data, write_artifact
from camless.control.cases import DESIGNS, design, design_model, plant_linear
from camless.control.design import analyse, analyse_repetitive, controller_data
from camless.control.repetitive import repetitive_data
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    loop, ctl = science["inner_loop"], science["control"]
    model = NonlinearActuator.from_table(snakemake.input.table, loop["k_st_A_per_m"],
                                         loop["x_peq_mm"], science["k_tanh_per_m"], ctl["orifice"])
    dmodel = design_model(ctl, model, getattr(snakemake.input, "identified", None))
    log.info("design model %s (%s), sha256 %s", dmodel.name, dmodel.source, dmodel.sha256[:12])
    dt = 1.0 / ctl["sample_rate_Hz"]
    Phi_p, Gam_p, C_p = plant_linear(model, dt)
    an = ctl["analysis"]
    f = np.linspace(an["f_max_Hz"] / an["n_frequencies"], an["f_max_Hz"], an["n_frequencies"])
    fb = np.linspace(an["bode_f_max_Hz"] / an["bode_n_frequencies"], an["bode_f_max_Hz"],
                     an["bode_n_frequencies"])
    out = {}
    for name in DESIGNS:
        ctrl, chk = design(name, dmodel, ctl)
        if name == "repetitive":
            res = analyse_repetitive(ctrl, Phi_p, Gam_p, C_p, f)
            sgi, ev, rho = res["small_gain_index"], res["eigenvalues"], res["spectral_radius"][0]
            data = {
                **repetitive_data(ctrl),
                "analysis/small_gain_index": Data(sgi, "1",
                                                  "max |Q (1 - K_r M G)| (< 1: stable)"),
                "bode/f": Data(fb, "Hz", "Bode axis of Fig. 4.3"),
                "bode/C": Data(ctrl.frequency_response(fb), "mm/mm", "C(e^{j w dt}) of (4.27)"),
            }
            log.info("repetitive: L = %d, m = %d, delta = %d, small gain %.3f, %d closed-loop "
                     "states, spectral radius %.7f (rho^L = %.4f), GM %.2f dB, PM %.1f deg, peak "
                     "|F1| %.3f", ctrl.period_samples, ctrl.q_order, ctrl.delta, sgi, ev.size, rho,
                     rho**ctrl.period_samples, res["gain_margin_db"][0],
                     res["phase_margin_deg"][0], res["peak_f1"][0])
        else:
            res = analyse(ctrl, Phi_p, Gam_p, C_p, f)
            data = controller_data(ctrl)
            if name == "low_order":
                data["bode/f"] = Data(fb, "Hz", "Bode axis of Fig. 4.3")
                data["bode/C"] = Data(ctrl.frequency_response(ctrl.omega_grid[0], fb), "mm/mm",
                                      "C(e^{j w dt}) of the low-order IMP controller")
            if chk is not None:
                log.info("%s: LMI solves took %.2f s in all (%s)", name,
                         float(np.sum(ctrl.parameters["lmi_solve_s"])),
                         ctrl.parameters["lmi_status"])
                data.update({
                    "decay/omega": Data(chk.omega, "rad/s", "grid and between-grid speeds"),
                    "decay/sampled_per_s": Data(chk.sampled_decay_per_s, "1/s",
                                                "frozen sampled-data decay (required)"),
                    "decay/lyapunov_per_s": Data(chk.lyapunov_decay_per_s, "1/s",
                                                 "decay certified by the nearer grid P "
                                                 "(recorded, not required)"),
                    "decay/bound_per_s": Data(chk.bound_per_s, "1/s", "required decay"),
                })
            log.info("%s: spectral radius %s, GM %s dB, PM %s deg, peak |F1| %s", name,
                     np.array2string(res["spectral_radius"], precision=7),
                     np.array2string(res["gain_margin_db"], precision=2),
                     np.array2string(res["phase_margin_deg"], precision=1),
                     np.array2string(res["peak_f1"], precision=3))
        data.update({  # the RC is time invariant: one "grid speed"
            "analysis/f": Data(f, "Hz", "margin grid"),
            "analysis/eigenvalues": Data(res["eigenvalues"], "1",
                                         "discrete closed-loop eigenvalues [grid speed, i]"),
            "analysis/spectral_radius": Data(res["spectral_radius"], "1", "max |z|"),
            "analysis/gain_margin_db": Data(res["gain_margin_db"], "dB", "per grid speed"),
            "analysis/phase_margin_deg": Data(res["phase_margin_deg"], "deg", "per speed"),
            "analysis/peak_f1": Data(res["peak_f1"], "1", "max |F1| (4.21) per speed"),
            "analysis/peak_f1_hz": Data(res["peak_f1_hz"], "Hz", "where |F1| peaks"),
            "analysis/F1": Data(res["F1"], "1", "F1 (4.21) [grid speed, f]"),
        })
        out[name] = data
    for name, path in zip(DESIGNS, snakemake.output, strict=True):
        write_artifact(path, stage=snakemake.rule,
                       params={"design": name, "design_model": f"{dmodel.name}:{dmodel.sha256}",
                               **science},
                       code_sha256=snakemake.params.code, data=out[name],
                       attrs={"design": name, "design_model": dmodel.name,
                              "design_model_sha256": dmodel.sha256})
