"""Reduction of the max tracking error against the internal model's order N (4.26)/(4.33)
-> results/control/order_sweep.h5.

For each N the high-order design is rebuilt exactly as the stored one (pole placement for the
stationary reference, LMI scheduling for the nonstationary one) and run on the simulation plant
beside the stored low-order design.
"""

import numpy as np

from camless.actuator.nonlinear import NonlinearActuator
from camless.artifacts import Data, read_artifact, write_artifact
from camless.control.cases import design, design_model, metrics, reduction, reference
from camless.control.closed_loop import simulate
from camless.control.design import controller_from_artifact
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    loop, ctl = science["inner_loop"], science["control"]
    model = NonlinearActuator.from_table(snakemake.input.table, loop["k_st_A_per_m"],
                                         loop["x_peq_mm"], science["k_tanh_per_m"], ctl["orifice"])
    low = {c: read_artifact(p, stage="control_designs", require=["controller/K_x"])
           for c, p in (("stationary", snakemake.input.low), ("nonstationary",
                                                                snakemake.input.tv_low))}
    dmodel = design_model(ctl, model, getattr(snakemake.input, "identified", None))
    if dmodel.sha256 != low["stationary"].attrs["design_model_sha256"]:
        raise RuntimeError("the order sweep's design model differs from the stored designs'")
    n_sub = ctl["plant_substeps"][ctl["orifice"]]
    orders = np.arange(1, ctl["order_sweep_n_max"] + 1)
    data = {"N": Data(orders, "1", "internal-model order N")}
    for case, hi_name in (("stationary", "high_order"), ("nonstationary", "tv_high_order")):
        ref = reference(ctl, case)
        after = ctl["reference"][case]["evaluate_after_s"]
        res = simulate(model, controller_from_artifact(low[case]), ref, n_sub=n_sub).checked(
            f"low order, {case}: the plant")
        m_low = metrics(res.t, res.e, res.u, after)
        red, mx, rms = [], [], []
        for N in orders:
            ctrl, _ = design(hi_name, dmodel, ctl, order=int(N))
            res = simulate(model, ctrl, ref, n_sub=n_sub).checked(f"N = {N}, {case}: the plant")
            m = metrics(res.t, res.e, res.u, after)
            red.append(reduction(m_low.max_error_m, m.max_error_m))
            mx.append(m.max_error_m)
            rms.append(m.rms_error_m)
            log.info("%s, N = %d: max |e| %.4g mm (low order %.4g mm), reduction %.1f %%", case,
                     N, m.max_error_m * 1e3, m_low.max_error_m * 1e3, red[-1])
        data.update({
            f"{case}/reduction_max": Data(red, "%", "100 (1 - max_N / max_low) per N"),
            f"{case}/max_error": Data(mx, "m", "max |e| after the transient per N"),
            f"{case}/rms_error": Data(rms, "m", "RMS e after the transient per N"),
            f"{case}/low_max_error": Data(m_low.max_error_m, "m", "low-order max |e|"),
        })
    write_artifact(snakemake.output[0], stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data)
