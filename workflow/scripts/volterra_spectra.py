"""Harmonic output spectra (3.10)-(3.11) of single tones at every amplitude -> volterra_spectra.h5.

Tones beyond the series' radius of convergence are logged and stored as not converged (NaN
spectra), never summed.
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
    spec = harmonic_spectra(polynomial_system(model, vol["order"]), f, amps)
    problems = []
    for k, A in enumerate(amps):
        bad = ~spec.converges[k]
        log.info("A = %.2f mm: %d of %d tones inside the radius of convergence (max ratio %.3g)",
                 A * 1e3, int((~bad).sum()), f.size, spec.radius_ratio[k].max())
        if bad.any():
            msg = (f"A = {A * 1e3:.2f} mm: order-{vol['order']} series not summed at "
                   f"{bad.sum()} tone(s), {f[bad].min():g}-{f[bad].max():g} Hz: linear spool/"
                   f"pressure excursion beyond the radius of convergence (ratio up to "
                   f"{spec.radius_ratio[k, bad].max():.3g})")
            log.warning(msg)
            problems.append(msg)
    write_artifact(
        snakemake.output[0], stage=snakemake.rule, params=science,
        code_sha256=snakemake.params.code,
        attrs={"order": vol["order"]},
        data={
            "f": Data(f, "Hz", "input frequencies"),
            "amplitude": Data(amps, "m", "input amplitudes A of u = A sin(2 pi f t)"),
            "Y": Data(spec.Y, "m", "Y(j m w), m = 0..N [amplitude, frequency, m], (3.10)-(3.11); "
                      "Y(0) is twice the mean; NaN where not converged"),
            "Y_by_order": Data(spec.Y_by_order, "m", "contribution of order n = 1..N "
                               "[n - 1, amplitude, frequency, m]"),
            "radius_ratio": Data(spec.radius_ratio, "1", "linear excursion / radius of "
                                 "convergence [amplitude, frequency]"),
            "converges": Data(spec.converges, "", "series summed (radius_ratio < 1)"),
            "problems": Data(problems or ["none"], "", "tones not summed, one line per amplitude"),
        },
    )
