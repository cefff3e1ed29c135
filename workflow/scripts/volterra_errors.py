"""Model-vs-simulation error of each harmonic, per truncation order, and of the error estimate.

-> volterra_errors.h5 and volterra_errors.csv: at the report amplitude, per simulated orifice,
the median and max over the tones where the order-N series can be summed of |Y_N - Y_sim|/|Y_sim|
for N = 1..max_order; and, against the smooth-orifice plant the series expands, at every
amplitude, how far the simulated error of the chosen-order spectra exceeds the a-posteriori
estimate (``estimate/*``) and the error of the chosen-order spectra (``chosen/*``).
"""

import csv

import numpy as np

from camless.artifacts import Data, atomic_open, read_artifact, write_artifact
from camless.runlog import stage_log
from camless.volterra.compare import SIM_ACCURACY, estimate_exceedance, harmonic_errors

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    spec = read_artifact(snakemake.input.spectra, stage="volterra_spectra",
                         require=["f", "amplitude", "Y", "Y_by_order", "error_estimate",
                                  "converges_by_order", "reported"])
    amps = spec["amplitude"]
    k = int(np.argmin(np.abs(amps - science["report_amplitude_mm"] * 1e-3)))
    n_orders = int(spec.attrs["max_order"])

    def sweep(path):
        sim = read_artifact(path, stage="volterra_sweep", require=["f", "Y", "valid"])
        if not np.allclose(sim["f"], spec["f"]):
            raise ValueError(f"{path}: frequency grid differs from {snakemake.input.spectra}")
        return sim

    data, rows = {}, []
    for orifice, path in zip(science["orifices"], snakemake.input.sweeps, strict=True):
        sim = sweep(path)
        err = harmonic_errors(spec["Y_by_order"][:, k], sim["Y"],
                              spec["converges_by_order"][:, k], sim["valid"], n_orders)
        log.info("%s orifice, A = %.2f mm: tones valid in both per order N = 1..%d: %s",
                 orifice, amps[k] * 1e3, n_orders, err.n_frequencies[:, 0].tolist())
        for n in err.orders:
            log.info("  N = %d: median / max relative error per harmonic %s / %s", n,
                     np.array2string(err.relative_median[n - 1], precision=3),
                     np.array2string(err.relative_max[n - 1], precision=3))
            for m in err.harmonics:
                rows.append([orifice, int(n), int(m), err.relative_median[n - 1, m],
                             err.relative_max[n - 1, m], err.fundamental_median[n - 1, m],
                             err.fundamental_max[n - 1, m], int(err.n_frequencies[n - 1, m])])
        for name, desc in (("relative_median", "median over f of |dY_m| / |Y_m,sim|"),
                           ("relative_max", "max over f of |dY_m| / |Y_m,sim|"),
                           ("fundamental_median", "median over f of |dY_m| / |Y_1,sim|"),
                           ("fundamental_max", "max over f of |dY_m| / |Y_1,sim|")):
            data[f"{orifice}/{name}"] = Data(getattr(err, name), "1",
                                             f"{desc} [order N - 1, harmonic m]; NaN: no tone")
        data[f"{orifice}/n_frequencies"] = Data(err.n_frequencies, "1",
                                                "frequencies valid in both [order, harmonic]")
        # the spectra as Fig. 3.6 draws them: each tone at its chosen order
        ok = spec["reported"][k] & sim["valid"]
        H1 = spec["Y"].shape[-1]
        chosen = np.median(np.abs(spec["Y"][k, ok] - sim["Y"][ok, :H1])
                           / np.abs(sim["Y"][ok, :H1]), axis=0)
        log.info("%s orifice: median relative error per harmonic at the chosen orders %s",
                 orifice, np.array2string(chosen, precision=4))
        data[f"{orifice}/chosen_relative_median"] = Data(
            chosen, "1", "median over the tones reported and valid of |Y - Y_sim| / |Y_sim| at "
            "the orders chosen per tone [harmonic m]")
    data["orders"] = Data(err.orders, "1", "truncation orders N")
    data["harmonics"] = Data(err.harmonics, "1", "harmonics m")
    # the estimate against the plant it estimates (smooth orifice), at every amplitude
    sims = [sweep(p) for p in snakemake.input.smooth_sweeps]
    Ysim = np.stack([s["Y"] for s in sims])
    both = spec["reported"] & np.stack([s["valid"] for s in sims])
    q = estimate_exceedance(spec["Y"], spec["error_estimate"], Ysim, both)
    H1 = spec["Y"].shape[-1]
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where(both[..., None], np.abs(spec["Y"] - Ysim[..., :H1])
                       / np.abs(Ysim[..., :H1]), np.nan)
    n_both = both.sum(axis=1)
    bounded = np.where(n_both[:, None] > 0, np.nansum(q <= 1, axis=1)
                       / np.maximum(n_both, 1)[:, None], np.nan)
    for kk, A in enumerate(amps):
        if n_both[kk]:
            log.info("A = %.2f mm, %d tones: estimate bounds the simulated error on %s of them "
                     "(per harmonic); largest error/estimate %s; largest error of the "
                     "chosen-order spectra %s", A * 1e3, n_both[kk],
                     np.array2string(bounded[kk], precision=3),
                     np.array2string(np.nanmax(q[kk], axis=0), precision=3),
                     np.array2string(np.nanmax(rel[kk], axis=0), precision=3))
    data["estimate/exceedance"] = Data(q, "1", "|Y - Y_sim| / (error_estimate + "
                                       f"{SIM_ACCURACY:g} |Y_1,sim|) at the chosen order, "
                                       "smooth orifice [amplitude, frequency, m]; NaN: not "
                                       "compared")
    data["estimate/bounded_fraction"] = Data(bounded, "1", "share of compared tones with "
                                             "exceedance <= 1 [amplitude, m]")
    data["estimate/n_tones"] = Data(n_both, "1", "tones compared [amplitude]")
    data["chosen/relative_error"] = Data(rel, "1", "|Y - Y_sim| / |Y_sim| at the chosen "
                                         "order, smooth orifice [amplitude, frequency, m]")
    data["amplitude"] = Data(amps, "m", "amplitudes of estimate/* and chosen/*")
    write_artifact(snakemake.output.h5, stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data,
                   attrs={"amplitude_mm": float(amps[k] * 1e3), "sim_accuracy": SIM_ACCURACY,
                          "sim_orifice": science["smooth_orifice"],
                          "target_relative_error": float(spec.attrs["target_relative_error"])})
    with atomic_open(snakemake.output.csv, newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["orifice", "order_N", "harmonic_m", "rel_median", "rel_max",
                    "rel_to_Y1_median", "rel_to_Y1_max", "n_frequencies"])
        for r in rows:
            w.writerow(r[:3] + [f"{v:.4e}" for v in r[3:7]] + [r[7]])
