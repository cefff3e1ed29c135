"""Closed-loop run of the robust repetitive controller (4.27) on the simulation plant for one
reference -> results/control/rc_run_simulation_<case>.h5.

The RC acts on the inner-loop plant directly (``u = C(z) e``, the loop whose eigenvalues
control_designs stores), simulated by :func:`camless.control.closed_loop.simulate` (ring-buffer
kernel, same plant integration, ZOH and valid-region checks as the internal-model runs).  Time
traces, errors after the transient (max, RMS), the first period's max error (before the delay
line has learnt anything) and DFT amplitude spectra over the evaluation window.
"""

import numpy as np

from camless.actuator.nonlinear import NonlinearActuator
from camless.artifacts import Data, read_artifact, write_artifact
from camless.control.cases import reference, run_data
from camless.control.closed_loop import simulate
from camless.control.repetitive import repetitive_from_artifact
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    loop, ctl = science["inner_loop"], science["control"]
    case = science["case"]
    model = NonlinearActuator.from_table(snakemake.input.table, loop["k_st_A_per_m"],
                                         loop["x_peq_mm"], science["k_tanh_per_m"], ctl["orifice"])
    art = read_artifact(snakemake.input.rc, stage="control_designs",
                        require=["rc/Phi", "rc/period_samples"])
    rc = repetitive_from_artifact(art)
    ref = reference(ctl, case)
    after = ctl["reference"][case]["evaluate_after_s"]
    res = simulate(model, rc, ref, n_sub=ctl["plant_substeps"][model.orifice]).checked(
        f"repetitive control on the simulation plant, {case} reference,")
    m, f_dft, run = run_data(res, after, ctl["spectra"]["f_max_Hz"])
    first = float(np.max(np.abs(res.e[:rc.period_samples])))
    log.info("RC (L = %d, K_r = %g, m = %d, delta = %d) on simulation, %s: first period max |e| "
             "%.4g mm; after %.3g s max |e| %.4g mm, RMS %.4g mm, max |u| %.4g mm",
             rc.period_samples, rc.gain, rc.q_order, rc.delta, case, first * 1e3, after,
             m.max_error_m * 1e3, m.rms_error_m * 1e3, m.max_input_m * 1e3)
    data = {
        **run,
        "t": Data(res.t, "s", "control sample times"),
        "r": Data(res.r, "m", "reference deviation r - x_peq (4.28)"),
        "frequency": Data(res.frequency_hz, "Hz", "omega_1(t) / (2 pi) of the reference"),
        "first_period_max_error": Data(first, "m", "max |e| over the first period L dt"),
        "dft_f": Data(f_dft, "Hz", "DFT frequencies"),
    }
    write_artifact(snakemake.output[0], stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data,
                   attrs={"plant": "simulation", "case": case, "evaluate_after_s": after,
                          "orifice": model.orifice, "x_peq_m": model.loop.x_peq,
                          "period_samples": rc.period_samples})
