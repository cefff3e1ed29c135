"""Steady-state sine sweep at one amplitude and orifice -> sweep/<orifice>_A<amp>mm.h5.

Tones that leave the valid region (p_c reaching p_s or p_r, piston below its seat) or do not
become periodic are logged and stored with their status code, never silently simulated on.
"""

import numpy as np

from camless.actuator.nonlinear import VIOLATIONS
from camless.actuator.simulate import SweepSettings, sine_sweep
from camless.artifacts import Data, write_artifact
from camless.parallel import use_threads
from camless.runlog import stage_log
from camless.volterra.plant import actuator_from_config

with stage_log(snakemake.log[0], snakemake.rule) as log:
    log.info("numba threads: %d", use_threads(snakemake.threads))
    science = dict(snakemake.params.science)
    vol = science["volterra"]
    orifice, amp_mm = science["orifice"], science["amplitude_mm"]
    model = actuator_from_config(snakemake.input.table, science["inner_loop"],
                                 vol["k_tanh_per_m"], orifice)
    sp, sw = vol["spectra"], vol["sweep"]
    f = np.linspace(sp["f_min_Hz"], sp["f_max_Hz"], sp["n_frequencies"])
    settings = SweepSettings(min_rate_hz=sw["min_rate_Hz"][orifice], n_harmonics=sw["n_harmonics"],
                             steady_tol=sw["steady_tol"], min_periods=sw["min_periods"],
                             max_time_s=sw["max_time_s"])
    res = sine_sweep(model, f, [amp_mm * 1e-3], settings)
    log.info("%s orifice, A = %.2f mm: %d of %d tones reached a valid periodic steady state "
             "(successive periods within %.1e)", orifice, amp_mm, int(res.valid.sum()), f.size,
             settings.steady_tol)
    problems = res.problems()
    for line in problems:
        log.warning("invalid tone: %s", line)
    write_artifact(
        snakemake.output[0], stage=snakemake.rule, params=science,
        code_sha256=snakemake.params.code,
        attrs={"orifice": orifice, "amplitude_mm": amp_mm,
               "status_codes": "; ".join(f"{k}: {v}" for k, v in VIOLATIONS.items())},
        data={
            "f": Data(f, "Hz", "input frequencies"),
            "amplitude": Data(amp_mm * 1e-3, "m", "input amplitude A"),
            "Y": Data(res.Y[0], "m", "DFT harmonics m = 0..H of the last period [frequency, m]; "
                      "Y(0) twice the mean; NaN where invalid"),
            "status": Data(res.status[0], "", "0 valid, else code of attribute status_codes"),
            "valid": Data(res.valid[0], "", "tone reached a valid periodic steady state"),
            "periods": Data(res.periods[0], "1", "input periods integrated"),
            "steady_error": Data(res.steady_error[0], "1", "relative difference of the last "
                                 "two periods"),
            "steps_per_period": Data(res.steps_per_period, "1", "RK4 steps per input period"),
            "state_min": Data(res.state_min[0], "SI", "min of the shifted state over the last "
                              "period (m, m/s, Pa, m, m/s)"),
            "state_max": Data(res.state_max[0], "SI", "max of the shifted state over the last "
                              "period"),
            "problems": Data(problems or ["none"], "", "invalid tones, one line each"),
        },
    )
