"""The synthetic sine-sweep experiment: records of the measurement stand-in, section 3.4.3.

Each tone ``u = A sin(2 pi f t)`` (3.52) drives the perturbed plant
(:class:`camless.actuator.experiment.PerturbedActuator`) from its rest state plus the linear
periodic state; RK4 runs on the DAQ clock (:func:`camless.actuator.simulate.sine_records`); after
the transient (``max(settle_min_s, settle_periods / f)``) ``record_periods`` whole periods (rounded
up to whole samples) are recorded, measured by the sensor chain (noise, 16-bit quantization over
the sensor's span) and referred to the measured rest position, as an experimenter zeroes the
sensor with the actuator at rest (u = 0).  Tones the plant cannot follow (piston on its seat,
pressure at a supply limit, sensor span exceeded) are returned separately with the reason; they
have no record.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from camless.actuator.experiment import PerturbedActuator, SensorChain
from camless.actuator.nonlinear import VIOLATIONS
from camless.actuator.simulate import linear_state_per_tone, sine_records
from camless.identification.records import ToneRecord

__all__ = ["ExperimentSettings", "InvalidTone", "synthetic_sweep", "tone_label"]


@dataclass(frozen=True)
class ExperimentSettings:
    """Timing of the synthetic experiment.

    Attributes
    ----------
    substeps : int
        RK4 steps per DAQ sample.
    settle_min_s : float
        Shortest transient discarded [s].
    settle_periods : float
        Transient discarded in input periods (the longer of the two is used).
    record_periods : int
        Whole periods recorded per tone (>= 2).
    rest_record_s : float
        Length of the rest (u = 0) record whose mean is the sensor zero [s].
    """

    substeps: int = 2
    settle_min_s: float = 0.3
    settle_periods: float = 2.0
    record_periods: int = 4
    rest_record_s: float = 0.5

    def __post_init__(self) -> None:
        if self.substeps < 1 or self.record_periods < 2:
            raise ValueError("substeps must be >= 1 and record_periods >= 2")
        if not (self.settle_min_s >= 0 and self.settle_periods >= 0 and self.rest_record_s > 0):
            raise ValueError("settling times must be >= 0 and the rest record positive")


@dataclass(frozen=True)
class InvalidTone:
    """A tone without a usable record."""

    f_hz: float
    amplitude_m: float
    reason: str


def tone_label(amplitude_m: float, f_hz: float) -> str:
    """Record label ``A1.25mm_f025.0Hz`` (sorts by amplitude, then frequency)."""
    return f"A{amplitude_m * 1e3:.2f}mm_f{f_hz:07.2f}Hz"


def synthetic_sweep(plant: PerturbedActuator, chain: SensorChain, f_hz, amplitudes_m,
                    settings: ExperimentSettings, rng: np.random.Generator):
    """Records of every (amplitude, frequency) tone; returns ``(records, invalid, rest_m)``.

    ``rest_m`` is the measured rest position (absolute, m) the records are referred to.
    """
    f = np.asarray(f_hz, dtype=float)
    amps = np.asarray(amplitudes_m, dtype=float)
    ff = np.tile(f, amps.size)
    aa = np.repeat(amps, f.size)
    fs = chain.sample_rate_hz
    n = np.ceil(settings.record_periods * fs / ff - 1e-9).astype(np.int64)
    settle = np.maximum(settings.settle_min_s, settings.settle_periods / ff)
    rest = plant.rest_state()
    x0 = rest[None, :] + linear_state_per_tone(plant, ff, aa)
    rec = sine_records(plant, ff, aa, sample_rate_hz=fs, substeps=settings.substeps,
                       settle_s=settle, n_samples=n, x_init=x0)
    x_peq = plant.loop.x_peq
    n_rest = int(math.ceil(settings.rest_record_s * fs))
    rest_m = float(np.mean(chain.measure(np.full(n_rest, x_peq + rest[0]), rng)))
    records, invalid = [], []
    for i in range(ff.size):
        if rec.status[i] != 0:
            invalid.append(InvalidTone(ff[i], aa[i], VIOLATIONS[int(rec.status[i])]))
            continue
        x_p = x_peq + rec.y[i]
        if chain.saturates(x_p):
            invalid.append(InvalidTone(ff[i], aa[i], "piston position outside the sensor span "
                                       f"0..{chain.range_m * 1e3:.3g} mm"))
            continue
        y = chain.measure(x_p, rng) - rest_m
        records.append(ToneRecord(tone_label(aa[i], ff[i]), float(ff[i]), float(aa[i]), fs,
                                  rec.u(i), y))
    return records, invalid, rest_m
