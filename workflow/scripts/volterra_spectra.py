"""Harmonic output spectra (3.10)-(3.11) of single tones at every amplitude -> volterra_spectra.h5.

Tones where the series cannot be summed (beyond the radius of convergence, a tail that does not
shrink, or a predicted trajectory outside the valid region) are logged with the reason and
stored as not reported (NaN spectra), never summed.
"""

import numpy as np

from camless.actuator.nonlinear import NonlinearActuator
from camless.artifacts import Data, write_artifact
from camless.runlog import stage_log
from camless.volterra.spectra import harmonic_spectra
from camless.volterra.taylor import polynomial_system

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    loop, vol = science["inner_loop"], science["volterra"]
    model = NonlinearActuator.from_table(snakemake.input.table, loop["k_st_A_per_m"],
                                         loop["x_peq_mm"], vol["k_tanh_per_m"])
    sp = vol["spectra"]
    f = np.linspace(sp["f_min_Hz"], sp["f_max_Hz"], sp["n_frequencies"])
    amps = np.asarray(sp["amplitudes_mm"]) * 1e-3
    N = vol["order"]
    # order N + 2 so that the tail check sees the two orders after the truncation
    spec = harmonic_spectra(polynomial_system(model, N + 2), f, amps, order=N, tail_check=True,
                            max_tail_ratio=sp["max_tail_ratio"])
    for k, A in enumerate(amps):
        log.info("A = %.2f mm: %d of %d tones reported (max radius ratio %.3g, max tail ratio "
                 "%.3g)", A * 1e3, int(spec.reported[k].sum()), f.size,
                 spec.radius_ratio[k].max(), np.nanmax(spec.tail_ratio[k]))
    problems = spec.problems()
    for line in problems:
        log.warning(line)
    write_artifact(
        snakemake.output[0], stage=snakemake.rule, params=science,
        code_sha256=snakemake.params.code,
        attrs={"order": vol["order"]},
        data={
            "f": Data(f, "Hz", "input frequencies"),
            "amplitude": Data(amps, "m", "input amplitudes A of u = A sin(2 pi f t)"),
            "Y": Data(spec.Y, "m", "Y(j m w), m = 0..N [amplitude, frequency, m], (3.10)-(3.11); "
                      "Y(0) is twice the mean; NaN where not reported"),
            "Y_by_order": Data(spec.Y_by_order, "m", "contribution of order n = 1..N "
                               "[n - 1, amplitude, frequency, m]"),
            "radius_ratio": Data(spec.radius_ratio, "1", "linear excursion / radius of "
                                 "convergence [amplitude, frequency]"),
            "tail_ratio": Data(spec.tail_ratio, "1", "size of orders N+1, N+2 over orders N-1, N "
                               "[amplitude, frequency]"),
            "min_x_p": Data(spec.min_x_p_m, "m", "smallest piston position the order-N series "
                            "predicts [amplitude, frequency]"),
            "in_valid_region": Data(spec.in_valid_region, "", "predicted trajectory inside "
                                    "p_r < p_c < p_s, x_p > 0 [amplitude, frequency]"),
            "converges": Data(spec.converges, "", "radius_ratio < 1 and tail_ratio < "
                              "max_tail_ratio [amplitude, frequency]"),
            "reported": Data(spec.reported, "", "converges and in_valid_region: Y summed "
                             "[amplitude, frequency]"),
            "problems": Data(problems or ["none"], "", "tones not summed, one line per tone, with "
                             "the reason"),
        },
    )
