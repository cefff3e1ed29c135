"""Model-vs-simulation error of each harmonic at the report amplitude, per truncation order.

-> volterra_errors.h5 and volterra_errors.csv (issue item 6: median and max over the
frequencies, and how they change with N), one table per simulated orifice.
"""

import csv

import numpy as np

from camless.artifacts import Data, atomic_open, read_artifact, write_artifact
from camless.runlog import stage_log
from camless.volterra.compare import harmonic_errors

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    spec = read_artifact(snakemake.input.spectra, stage="volterra_spectra",
                         require=["f", "amplitude", "Y_by_order", "reported"])
    k = int(np.argmin(np.abs(spec["amplitude"] - science["report_amplitude_mm"] * 1e-3)))
    data, rows = {}, []
    for orifice, path in zip(science["orifices"], snakemake.input.sweeps, strict=True):
        sim = read_artifact(path, stage="volterra_sweep", require=["f", "Y", "valid"])
        if not np.allclose(sim["f"], spec["f"]):
            raise ValueError(f"{path}: frequency grid differs from {snakemake.input.spectra}")
        err = harmonic_errors(spec["Y_by_order"][:, k], sim["Y"], spec["reported"][k],
                              sim["valid"])
        log.info("%s orifice, A = %.2f mm, %d frequencies valid in both", orifice,
                 spec["amplitude"][k] * 1e3, err.n_frequencies[0, 0])
        for n in err.orders:
            log.info("  N = %d: median relative error per harmonic %s", n,
                     np.array2string(err.relative_median[n - 1], precision=2))
            for m in err.harmonics:
                rows.append([orifice, int(n), int(m), err.relative_median[n - 1, m],
                             err.relative_max[n - 1, m], err.fundamental_median[n - 1, m],
                             err.fundamental_max[n - 1, m], int(err.n_frequencies[n - 1, m])])
        for name, desc in (("relative_median", "median over f of |dY_m| / |Y_m,sim|"),
                           ("relative_max", "max over f of |dY_m| / |Y_m,sim|"),
                           ("fundamental_median", "median over f of |dY_m| / |Y_1,sim|"),
                           ("fundamental_max", "max over f of |dY_m| / |Y_1,sim|")):
            data[f"{orifice}/{name}"] = Data(getattr(err, name), "1",
                                             f"{desc} [order N - 1, harmonic m]")
        data[f"{orifice}/n_frequencies"] = Data(err.n_frequencies, "1",
                                                "frequencies valid in both [order, harmonic]")
    data["orders"] = Data(err.orders, "1", "truncation orders N")
    data["harmonics"] = Data(err.harmonics, "1", "harmonics m")
    write_artifact(snakemake.output.h5, stage=snakemake.rule, params=science,
                   code_sha256=snakemake.params.code, data=data,
                   attrs={"amplitude_mm": float(spec["amplitude"][k] * 1e3)})
    with atomic_open(snakemake.output.csv, newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["orifice", "order_N", "harmonic_m", "rel_median", "rel_max",
                    "rel_to_Y1_median", "rel_to_Y1_max", "n_frequencies"])
        for r in rows:
            w.writerow(r[:3] + [f"{v:.4e}" for v in r[3:7]] + [r[7]])
