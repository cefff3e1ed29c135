"""Harmonic output spectra (3.10)-(3.11) of single tones at every amplitude -> volterra_spectra.h5.

Each tone is summed to the smallest order N (volterra.order..spectra.max_order) whose
a-posteriori error estimate puts every harmonic 0..volterra.order within the target; the estimate
is stored beside each harmonic.  Tones where no order can be summed (beyond the radius of
convergence, a tail that does not shrink, or a predicted trajectory outside the valid region) are
logged with the reason and stored as not reported (NaN spectra), never summed.
"""

import numpy as np

from camless.artifacts import Data, write_artifact
from camless.runlog import stage_log
from camless.volterra.plant import actuator_from_config
from camless.volterra.spectra import adaptive_spectra
from camless.volterra.taylor import polynomial_system

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    vol = science["volterra"]
    model = actuator_from_config(snakemake.input.table, science["inner_loop"],
                                 vol["k_tanh_per_m"])
    sp = vol["spectra"]
    f = np.linspace(sp["f_min_Hz"], sp["f_max_Hz"], sp["n_frequencies"])
    amps = np.asarray(sp["amplitudes_mm"]) * 1e-3
    H = vol["order"]
    # order max_order + 4: the error estimate of the order-N sum needs the orders up to N + 4
    spec = adaptive_spectra(polynomial_system(model, sp["max_order"] + 4), f, amps, harmonics=H,
                            min_order=H, max_order=sp["max_order"],
                            target=sp["target_relative_error"],
                            max_tail_ratio=sp["max_tail_ratio"])
    for k, A in enumerate(amps):
        rep = spec.reported[k]
        log.info("A = %.2f mm: %d of %d tones reported, orders used %s; %d harmonics beyond "
                 "the %g target by their estimate", A * 1e3, int(rep.sum()), f.size,
                 np.unique(spec.order[k][rep]).tolist(),
                 int((~spec.meets_target[k][rep]).sum()), sp["target_relative_error"])
    problems = spec.problems()
    for line in problems:
        log.warning(line)
    by = "[amplitude, frequency]"
    write_artifact(
        snakemake.output[0], stage=snakemake.rule, params=science,
        code_sha256=snakemake.params.code,
        attrs={"order": H, "min_order": spec.min_order, "max_order": spec.max_order,
               "target_relative_error": spec.target, "max_tail_ratio": spec.max_tail_ratio},
        data={
            "f": Data(f, "Hz", "input frequencies"),
            "amplitude": Data(amps, "m", "input amplitudes A of u = A sin(2 pi f t)"),
            "Y": Data(spec.Y, "m", "Y(j m w), m = 0..H [amplitude, frequency, m], (3.10)-(3.11), "
                      "summed to the tone's order; Y(0) is twice the mean; NaN where not "
                      "reported"),
            "order": Data(spec.order, "1", f"truncation order N chosen per tone {by}"),
            "error_estimate": Data(spec.error_estimate, "m", "a-posteriori truncation error of "
                                   "each harmonic at the chosen order [amplitude, frequency, m]; "
                                   "NaN where not reported"),
            "meets_target": Data(spec.meets_target, "", "error_estimate <= target x |Y| "
                                 "[amplitude, frequency, m]"),
            "Y_by_order": Data(spec.Y_by_order, "m", "contribution of order n = 1..max_order + 4 "
                               "[n - 1, amplitude, frequency, m]; not masked"),
            "error_by_order": Data(spec.error_by_order, "m", "error estimate of the order-N sum "
                                   "[N - 1, amplitude, frequency, m], N = 1..max_order"),
            "tail_by_order": Data(spec.tail_by_order, "1", "tail ratio of the order-N series "
                                  "[N - 1, amplitude, frequency]"),
            "converges_by_order": Data(spec.converges_by_order, "", "order-N sum reportable: "
                                       "radius, tail at N, valid region [N - 1, amplitude, "
                                       "frequency]"),
            "radius_ratio": Data(spec.radius_ratio, "1", f"linear excursion / radius of "
                                 f"convergence {by}"),
            "tail_ratio": Data(spec.tail_ratio, "1", f"largest tail ratio at orders "
                               f"order..N {by}"),
            "min_x_p": Data(spec.min_x_p_m, "m", f"smallest piston position the chosen-order "
                            f"series predicts {by}"),
            "in_valid_region": Data(spec.in_valid_region, "", f"predicted trajectory inside "
                                    f"p_r < p_c < p_s, x_p > 0 {by}"),
            "converges": Data(spec.converges, "", f"radius_ratio < 1 and tail_ratio < "
                              f"max_tail_ratio {by}"),
            "reported": Data(spec.reported, "", f"converges and in_valid_region: Y summed {by}"),
            "problems": Data(problems or ["none"], "", "tones not summed and harmonics beyond "
                             "the target, one line each, with the reason"),
        },
    )
