"""Identification strand speed and accuracy, each beside a baseline, in one run.

1. Linear block from phase alone: SK iteration on T(jw) (3.74)-(3.75) against scipy
   ``least_squares`` on the phase (3.66) from a generic start (all roots at -omega_0), on a
   synthetic (n, m) = (3, 1) system from 100 tones x 3 amplitudes, noise-free and with 1 %
   noise: time and largest relative error of the poles and zeros, side by side.
2. Identification of both structures (order selection n + m = 1..6, SK, both static blocks)
   from 100 tones x 3 amplitudes: target <= 1 s.
3. The perturbed 300-tone experiment (friction, leakage, parameter error, sensor chain; 1..100
   Hz x 0.50/1.25/1.75 mm, 4 recorded periods): target <= 5 s on 2 cores, beside the
   unperturbed steady-state sweep of the Volterra strand; and the harmonic extraction of its
   records.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "tests" / "identification"))
from _timing import best_time, report  # noqa: E402
from ident_systems import harmonic_set, true_model  # noqa: E402

from camless.actuator.experiment import Friction, Perturbation, SensorChain  # noqa: E402
from camless.actuator.nonlinear import NonlinearActuator  # noqa: E402
from camless.actuator.params import InnerLoop, load_table_3_1  # noqa: E402
from camless.actuator.simulate import sine_sweep  # noqa: E402
from camless.identification.harmonics import extract_harmonics  # noqa: E402
from camless.identification.identify import identify  # noqa: E402
from camless.identification.linear_block import fit_linear_block  # noqa: E402
from camless.identification.peer import phase_least_squares  # noqa: E402
from camless.identification.synthetic import ExperimentSettings, synthetic_sweep  # noqa: E402

REPO = HERE.parent
F_HZ = np.linspace(1.0, 100.0, 100)
AMPS = np.array([0.50, 1.25, 1.75]) * 1e-3


def _root_error(block, truth) -> float:
    def rel(a, b):
        a, b = np.sort_complex(a), np.sort_complex(b)
        if a.size != b.size:
            return np.inf
        return float(np.max(np.abs(a - b) / np.abs(b))) if b.size else 0.0
    return max(rel(block.poles, truth.poles), rel(block.zeros, truth.zeros))


def bench_linear_block() -> None:
    truth = true_model("wiener")
    seeds = range(4)
    for noise in (0.0, 1e-2):
        sets = [harmonic_set(truth, noise, seed=s) for s in seeds]
        errs = {"SK": [], "SK+polish": [], "least_squares": []}
        for hs in sets:
            w, phi = hs.omega, hs.phase
            errs["SK"].append(_root_error(fit_linear_block(w, phi, 4)[0], truth.block))
            errs["SK+polish"].append(_root_error(fit_linear_block(w, phi, 4, polish=True)[0],
                                                 truth.block))
            errs["least_squares"].append(_root_error(phase_least_squares(w, phi, 3, 1)[0],
                                                     truth.block))
        w, phi = sets[0].omega, sets[0].phase
        t_sk = best_time(lambda w=w, phi=phi: fit_linear_block(w, phi, 4), repeat=5)
        t_pol = best_time(lambda w=w, phi=phi: fit_linear_block(w, phi, 4, polish=True),
                          repeat=3)
        t_ls = best_time(lambda w=w, phi=phi: phase_least_squares(w, phi, 3, 1), repeat=3)
        print(f"noise {noise:.0%}, largest relative pole/zero error per seed "
              "(least_squares from the generic start; >= 1: converged elsewhere):")
        for name, e in errs.items():
            print(f"  {name:<14}" + "  ".join(f"{x:9.2e}" for x in e))
        print(f"  SK+polish time: {t_pol * 1e3:.3f} ms")
        report(f"linear block (3, 1) from 300 phases, noise {noise:.0%}", t_sk,
               "least_sq", t_ls, "SK faster; no less accurate")


def bench_identify() -> None:
    hs = harmonic_set(true_model("wiener"), 1e-3, seed=2)
    t = best_time(lambda: identify(hs), repeat=5)
    print(f"both structures from 100 tones x 3 amplitudes (orders 1..6 validated): "
          f"{t * 1e3:.1f} ms   (target <= 1000 ms)")


def bench_experiment() -> None:
    params = load_table_3_1(REPO / "data/actuator/table_3_1.csv")
    nominal = NonlinearActuator(params, InnerLoop(k_st=100.0, x_peq=2e-3), 1000.0, "sharp")
    plant = Perturbation(Friction(1.5, 2.0, 5e-3), Friction(0.05, 1.0, 5e-3), 5e-14,
                         (("C_d", 0.1), ("V_co", 0.1), ("beta", -0.2))).apply(nominal)
    chain = SensorChain(1e-6, 16, 10e-3, 1e4)
    settings = ExperimentSettings()

    def run():
        return synthetic_sweep(plant, chain, F_HZ, AMPS, settings, np.random.default_rng(0))

    recs, invalid, _ = run()
    t_exp = best_time(run, repeat=2)
    t_sweep = best_time(lambda: sine_sweep(nominal.with_orifice("tanh"), F_HZ, AMPS), repeat=3)
    print(f"{len(recs)} records, {len(invalid)} invalid tones")
    report("perturbed 300-tone experiment (target <= 5 s)", t_exp,
           "unpert.sw", t_sweep, "slower than the sweep: 2-4 s simulated per tone")
    t0 = time.perf_counter()
    extract_harmonics(recs)
    print(f"harmonic extraction of the {len(recs)} records: {time.perf_counter() - t0:.3f} s")


def main() -> None:
    bench_linear_block()
    bench_identify()
    bench_experiment()


if __name__ == "__main__":
    main()
