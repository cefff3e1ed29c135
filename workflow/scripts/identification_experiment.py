"""Synthetic sine-sweep experiment on the measurement stand-in -> records.h5 + experiment_truth.h5.

The records are stored as a measurement would be (sampled input and output over whole periods
after the transient, sample rate, amplitude); what the stand-in's perturbation was goes to a
separate truth artifact that no identification stage reads.
"""

import numpy as np

from camless.actuator.experiment import Perturbation, SensorChain
from camless.actuator.nonlinear import NonlinearActuator
from camless.artifacts import Data, write_artifact
from camless.identification.records import records_data
from camless.identification.synthetic import ExperimentSettings, synthetic_sweep
from camless.parallel import use_threads
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    log.info("numba threads: %d", use_threads(snakemake.threads))
    science = dict(snakemake.params.science)
    loop, ex = science["inner_loop"], science["experiment"]
    nominal = NonlinearActuator.from_table(snakemake.input.table, loop["k_st_A_per_m"],
                                           loop["x_peq_mm"], science["k_tanh_per_m"],
                                           ex["orifice"])
    plant = Perturbation.from_config(ex).apply(nominal)
    sn = ex["sensor"]
    chain = SensorChain(noise_std_m=sn["noise_std_um"] * 1e-6, adc_bits=int(sn["adc_bits"]),
                        range_m=sn["range_mm"] * 1e-3, sample_rate_hz=sn["sample_rate_Hz"])
    settings = ExperimentSettings(substeps=ex["substeps"], settle_min_s=ex["settle_min_s"],
                                  settle_periods=ex["settle_periods"],
                                  record_periods=ex["n_record_periods"],
                                  rest_record_s=ex["rest_record_s"])
    h = 1.0 / (chain.sample_rate_hz * settings.substeps)
    rate = plant.max_friction_rate()
    log.info("RK4 step %.3g s; friction slope at rest %.4g 1/s (h x slope = %.3g)", h, rate,
             h * rate)
    if h * rate > 1.0:
        raise ValueError(f"friction slope at rest F_c/(m v_c) + b/m = {rate:.4g} 1/s times the "
                         f"RK4 step {h:.3g} s exceeds 1: raise identification.experiment."
                         "substeps or the friction velocity scale")
    f = np.linspace(ex["f_min_Hz"], ex["f_max_Hz"], ex["n_frequencies"])
    amps = np.asarray(ex["amplitudes_mm"]) * 1e-3
    records, invalid, rest_m = synthetic_sweep(plant, chain, f, amps, settings,
                                               np.random.default_rng(science["seed"]))
    log.info("%d tones recorded, %d invalid; sensor zero at %.6g mm", len(records), len(invalid),
             rest_m * 1e3)
    for t in invalid:
        log.warning("invalid tone: A = %.2f mm, f = %.4g Hz: %s", t.amplitude_m * 1e3, t.f_hz,
                    t.reason)
    write_artifact(
        snakemake.output.records, stage=snakemake.rule, params=science,
        code_sha256=snakemake.params.code,
        attrs={"format": "camless tone records (docs/artifacts.md)"},
        data={**records_data(records, invalid),
              "rest_position": Data(rest_m, "m", "measured absolute rest position the outputs "
                                    "are referred to")},
    )
    pb = plant.perturbation
    write_artifact(
        snakemake.output.truth, stage=snakemake.rule, params=science,
        code_sha256=snakemake.params.code,
        attrs={"orifice": plant.orifice,
               "note": "truth of the synthetic experiment: never read by identification"},
        data={
            "table_symbols": Data(list(nominal.params.as_dict()), "", "Table 3.1 symbols"),
            "table_nominal": Data(np.array(list(nominal.params.as_dict().values())), "SI",
                                  "Table 3.1 as printed (units of data/actuator/table_3_1.csv)"),
            "table_true": Data(np.array(list(plant.params.as_dict().values())), "SI",
                               "the stand-in's Table 3.1 (parameter errors applied)"),
            "kernel_parameters": Data(plant.kernel_parameters(), "SI",
                                      "packed vector of camless.actuator.simulate (P_* slots)"),
            "rest_state": Data(plant.rest_state(), "SI", "shifted state at rest, u = 0 "
                               "(m, m/s, Pa, m, m/s)"),
            "rest_position_true": Data(plant.loop.x_peq + plant.rest_state()[0], "m",
                                       "true absolute rest position"),
            "friction/piston": Data([pb.piston_friction.coulomb_N,
                                     pb.piston_friction.viscous_N_s_per_m,
                                     pb.piston_friction.velocity_scale_m_per_s], "N, N s/m, m/s",
                                    "F_c, b, v_c"),
            "friction/spool": Data([pb.spool_friction.coulomb_N,
                                    pb.spool_friction.viscous_N_s_per_m,
                                    pb.spool_friction.velocity_scale_m_per_s], "N, N s/m, m/s",
                                   "F_c, b, v_c"),
            "leakage": Data(pb.leakage_m3_per_s_Pa, "m^3/(s Pa)", "internal leakage C_l"),
            "sensor": Data([chain.noise_std_m, chain.adc_bits, chain.range_m,
                            chain.sample_rate_hz], "m, bits, m, Hz",
                           "noise std, ADC bits, span, sample rate"),
        },
    )
