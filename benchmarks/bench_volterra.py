"""Volterra strand speed: harmonic spectra and the steady-state sine sweep, each beside a baseline.

1. Spectra Y(0)..Y(4jw) for 100 frequencies x 3 amplitudes at N = 4 (target <= 50 ms and
   >= 1000x the literal dense Carleman formula (3.47), which is timed on a few frequencies and
   scaled by frequency count -- its GFRFs do not depend on the amplitude); the pipeline's
   spectra at the orders the error estimate chooses (up to 16, orders to 20 computed; target
   <= 0.5 s); and the tone series at N = 8 beside (3.10) with the harmonic-probing GFRFs.
2. The 300-tone sine sweep (1..100 Hz x 0.50/1.25/1.75 mm; target <= 5 s on 2 cores and >= 20x
   scipy ``solve_ivp`` LSODA with the analytic Jacobian at equal accuracy, 1e-6 relative on Y1;
   LSODA is timed on 10 tones and scaled to 300).  Accuracy of both is measured against RK4 at
   8x the step rate and a 1e-12 steady-state tolerance.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import best_time, report  # noqa: E402

from camless.actuator.nonlinear import NonlinearActuator  # noqa: E402
from camless.actuator.params import InnerLoop, load_table_3_1  # noqa: E402
from camless.actuator.simulate import SweepSettings, sine_sweep, sine_tone_reference  # noqa: E402
from camless.volterra.carleman import carleman  # noqa: E402
from camless.volterra.gfrf import gfrf_carleman  # noqa: E402
from camless.volterra.spectra import adaptive_spectra, harmonic_spectra  # noqa: E402
from camless.volterra.taylor import polynomial_system  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
F_HZ = np.arange(1.0, 101.0)
AMPS = np.array([0.50, 1.25, 1.75]) * 1e-3
MAX_ORDER_SPECTRA = 16  # volterra.spectra.max_order


def _model() -> NonlinearActuator:
    params = load_table_3_1(REPO / "data/actuator/table_3_1.csv")
    return NonlinearActuator(params, InnerLoop(k_st=100.0, x_peq=2e-3), k_tanh=1000.0)


def bench_spectra(model: NonlinearActuator) -> None:
    t0 = time.perf_counter()
    poly = polynomial_system(model, 4)
    t_taylor = time.perf_counter() - t0
    ours = best_time(lambda: harmonic_spectra(poly, F_HZ, AMPS), repeat=5)
    car = carleman(poly)
    few = F_HZ[[4, 24]]
    t0 = time.perf_counter()
    lit = harmonic_spectra(poly, few, AMPS, kernel=lambda t: gfrf_carleman(car, t))
    t_lit = (time.perf_counter() - t0) / few.size * F_HZ.size
    fast = harmonic_spectra(poly, few, AMPS)
    ok = np.isfinite(fast.Y)
    scale = np.broadcast_to(np.abs(fast.Y[:, :, 1:2]), fast.Y.shape)
    agree = np.max(np.abs(lit.Y[ok] - fast.Y[ok]) / scale[ok])
    print(f"(Taylor coefficients A_1..A_4: {t_taylor * 1e3:.2f} ms; literal vs fast spectra "
          f"agree to {agree:.1e} of |Y1|)")
    report("spectra 100 f x 3 A, N = 4 (target <= 50 ms, >= 1000x)", ours,
           "Carleman", t_lit, target=f"{'OK' if ours <= 0.05 else 'OVER 50 ms'}")
    # the pipeline's spectra: every tone to the order its error estimate chooses (4..16),
    # the Taylor expansion and the tone series to order 20 for the estimates
    poly20 = polynomial_system(model, MAX_ORDER_SPECTRA + 4)
    adaptive = best_time(lambda: adaptive_spectra(
        poly20, F_HZ, AMPS, harmonics=4, min_order=4, max_order=MAX_ORDER_SPECTRA,
        target=0.05, max_tail_ratio=0.7), repeat=3)
    spec = adaptive_spectra(poly20, F_HZ, AMPS, harmonics=4, min_order=4,
                            max_order=MAX_ORDER_SPECTRA, target=0.05, max_tail_ratio=0.7)
    used = np.unique(spec.order[spec.reported])
    print(f"spectra 100 f x 3 A at the orders the error estimate chooses ({used.min()}..."
          f"{used.max()}; orders computed to {MAX_ORDER_SPECTRA + 4}): {adaptive:.3f} s "
          f"(target <= 0.5 s: {'OK' if adaptive <= 0.5 else 'OVER'})")
    poly8 = polynomial_system(model, 8)
    tones8 = best_time(lambda: harmonic_spectra(poly8, F_HZ, AMPS, order=8), repeat=3)
    probing8 = best_time(lambda: harmonic_spectra(poly8, F_HZ, AMPS, order=8,
                                                  method="probing"), repeat=1)
    report("spectra 100 f x 3 A, N = 8: tone series vs (3.10) with probing GFRFs", tones8,
           "probing", probing8)


def bench_sweep(model: NonlinearActuator) -> None:
    t0 = time.perf_counter()
    sine_sweep(model, F_HZ[:2], AMPS[:1])
    t_compile = time.perf_counter() - t0
    settings = SweepSettings()
    ours = best_time(lambda: sine_sweep(model, F_HZ, AMPS, settings), repeat=3)
    fast = sine_sweep(model, F_HZ, AMPS, settings)
    truth = sine_sweep(model, F_HZ, AMPS, SweepSettings(min_rate_hz=160e3, steady_tol=1e-12))
    ok = fast.valid & truth.valid
    err_fast = np.abs(fast.Y[..., 1] - truth.Y[..., 1])[ok] / np.abs(truth.Y[..., 1])[ok]
    print(f"(numba compile/cache load: {t_compile:.2f} s; {int(ok.sum())} of {ok.size} tones "
          f"valid, the rest flagged: {sorted(set(int(c) for c in fast.status.ravel()))} codes)")
    subset = F_HZ[4::10]  # 5, 15, ..., 95 Hz at 1.25 mm
    # the baseline gets the looser steady-state test its solver noise allows (1e-6, the target
    # accuracy) and the loosest rtol that reaches 1e-6 on Y1 for every tone
    base_settings = SweepSettings(steady_tol=1e-6, max_time_s=3.0)
    rtol, t_base, err_base = None, None, None
    for rtol in (1e-7, 1e-8, 1e-9):
        t0 = time.perf_counter()
        Y = np.array([sine_tone_reference(model, f, AMPS[1], base_settings, rtol=rtol)[0]
                      for f in subset])
        t_base = (time.perf_counter() - t0) / subset.size * F_HZ.size * AMPS.size
        idx = (subset - 1).astype(int)
        err_base = np.abs(Y[:, 1] - truth.Y[1, idx, 1]) / np.abs(truth.Y[1, idx, 1])
        print(f"  LSODA rtol={rtol:g}: {t_base / (F_HZ.size * AMPS.size):.3f} s per tone, "
              f"max Y1 error {np.max(err_base):.1e}")
        if np.all(err_base <= 1e-6):  # NaN (tone not steady or invalid) fails
            break
    print(f"(accuracy on Y1 vs RK4 at 160 kHz: camless max {err_fast.max():.1e}; "
          f"LSODA rtol={rtol:g} max {err_base.max():.1e} on {subset.size} tones)")
    report("sine sweep 300 tones (target <= 5 s, >= 20x)", ours, "LSODA", t_base,
           target=f"{'OK' if ours <= 5 else 'OVER 5 s'}")


def main() -> None:
    model = _model()
    bench_spectra(model)
    bench_sweep(model)


if __name__ == "__main__":
    main()
