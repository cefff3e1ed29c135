"""Orifice flow (3.30) and (3.26) over spool position and cylinder pressure, and the simulated
working range of the smooth-orifice plant at every input amplitude -> orifice_map.h5 (Fig. 3.8)."""

import numpy as np

from camless.artifacts import Data, read_artifact, write_artifact
from camless.runlog import stage_log
from camless.volterra.orifice import orifice_map, working_ranges
from camless.volterra.plant import actuator_from_config

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    model = actuator_from_config(snakemake.input.table, science["inner_loop"],
                                 science["k_tanh_per_m"])
    omap = orifice_map(model)
    arts = [read_artifact(p, stage="volterra_sweep",
                          require=["amplitude", "valid", "state_min", "state_max"])
            for p in snakemake.input.sweeps]
    wr = working_ranges(np.array([float(a["amplitude"]) for a in arts]),
                        np.stack([a["valid"] for a in arts]),
                        np.stack([a["state_min"] for a in arts]),
                        np.stack([a["state_max"] for a in arts]), model.eq.p_ceq)
    for A, r in zip(wr.amplitude, wr.ranges, strict=True):
        log.info("working range at A = %.2f mm (valid tones): x_s %.3f..%.3f mm, p_c %.3f..%.3f "
                 "MPa", A * 1e3, r[0] * 1e3, r[1] * 1e3, r[2] / 1e6, r[3] / 1e6)
    write_artifact(
        snakemake.output[0], stage=snakemake.rule, params=science,
        code_sha256=snakemake.params.code, attrs={"p_ceq_Pa": model.eq.p_ceq},
        data={
            "x_s": Data(omap.x_s, "m", "spool positions"),
            "p_c": Data(omap.p_c, "Pa", "absolute cylinder pressures (p_r, p_s exclusive)"),
            "q_tanh": Data(omap.q_tanh, "m^3/s", "orifice flow (3.30) [x_s, p_c]"),
            "q_sharp": Data(omap.q_sharp, "m^3/s", "orifice flow (3.26) [x_s, p_c]"),
            "range_amplitude": Data(wr.amplitude, "m", "amplitudes with a valid tone"),
            "ranges": Data(wr.ranges, "SI", "working range over the valid tones [amplitude, "
                           "(x_s min [m], x_s max [m], p_c min [Pa], p_c max [Pa])]"),
        },
    )
