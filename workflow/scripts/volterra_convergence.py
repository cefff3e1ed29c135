"""Truncation error against amplitude at small amplitudes: the slope of every (order N, harmonic
m, frequency) beside the power the series predicts -> volterra_convergence.h5 and .csv."""

import csv

import numpy as np

from camless.actuator.simulate import SweepSettings, sine_sweep
from camless.artifacts import Data, atomic_open, write_artifact
from camless.parallel import use_threads
from camless.runlog import stage_log
from camless.volterra.compare import amplitude_convergence
from camless.volterra.plant import actuator_from_config
from camless.volterra.spectra import harmonic_spectra
from camless.volterra.taylor import polynomial_system

with stage_log(snakemake.log[0], snakemake.rule) as log:
    log.info("numba threads: %d", use_threads(snakemake.threads))
    science = dict(snakemake.params.science)
    vol = science["volterra"]
    cv = vol["convergence"]
    model = actuator_from_config(snakemake.input.table, science["inner_loop"],
                                 vol["k_tanh_per_m"], "tanh")
    f = np.asarray(cv["frequencies_Hz"], dtype=float)
    amps = np.asarray(cv["amplitudes_mm"], dtype=float) * 1e-3
    N = vol["order"]
    sim = sine_sweep(model, f, amps, SweepSettings(min_rate_hz=cv["min_rate_Hz"],
                                                   n_harmonics=N, steady_tol=cv["steady_tol"]))
    if not sim.valid.all():
        raise RuntimeError("convergence study: simulation invalid at small amplitude: "
                           + "; ".join(sim.problems()))
    spec = harmonic_spectra(polynomial_system(model, N + 2), f, amps, order=N, tail_check=True)
    if not spec.reported.all():
        raise RuntimeError("convergence study: " + "; ".join(spec.problems())
                           + " (choose smaller volterra.convergence amplitudes)")
    conv = amplitude_convergence(spec.Y_by_order, sim.Y, amps)
    rows = []
    for n in conv.orders:
        for m in conv.harmonics:
            s = conv.slope[n - 1, m]
            log.info("N = %d, harmonic %d: error ~ A^%s (predicted %d)", n, m,
                     np.array2string(s, precision=3), conv.expected[n - 1, m])
            rows += [[int(n), int(m), float(fi), float(si), int(conv.expected[n - 1, m])]
                     for fi, si in zip(f, s, strict=True)]
    log.info("largest deviation of a slope from its prediction: %.3g (allowed %g)",
             conv.max_deviation, cv["max_slope_deviation"])
    if not conv.max_deviation <= cv["max_slope_deviation"]:
        n, m, i = np.unravel_index(np.argmax(np.abs(conv.slope - conv.expected[..., None])),
                                   conv.slope.shape)
        raise RuntimeError(
            f"convergence study: the order-{n + 1} error of harmonic {m} at {f[i]:g} Hz shrinks "
            f"as A^{conv.slope[n, m, i]:.3f}, not A^{conv.expected[n, m]} (deviation "
            f"{conv.max_deviation:.3g} > volterra.convergence.max_slope_deviation "
            f"{cv['max_slope_deviation']:g}); the series or the simulation is not accurate enough")
    write_artifact(
        snakemake.output.h5, stage=snakemake.rule, params=science,
        code_sha256=snakemake.params.code,
        data={
            "f": Data(f, "Hz", "input frequencies"),
            "amplitude": Data(amps, "m", "input amplitudes"),
            "orders": Data(conv.orders, "1", "truncation orders N"),
            "harmonics": Data(conv.harmonics, "1", "harmonics m"),
            "slope": Data(conv.slope, "1", "d log|error| / d log A [N - 1, m, frequency]"),
            "expected": Data(conv.expected, "1", "first omitted order of m's parity [N - 1, m]"),
            "error": Data(conv.error, "m", "|Y_model,N - Y_sim| [N - 1, m, amplitude, "
                          "frequency]"),
            "max_deviation": Data(conv.max_deviation, "1", "max |slope - expected| (the stage "
                                  "fails above max_slope_deviation)"),
        },
    )
    with atomic_open(snakemake.output.csv, newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["order_N", "harmonic_m", "f_Hz", "slope", "predicted_power"])
        for r in rows:
            w.writerow(r[:3] + [f"{r[3]:.4f}", r[4]])
