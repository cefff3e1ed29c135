"""The "experiment" plant of chapter 4: the identification strand's measurement stand-in.

:class:`camless.actuator.experiment.Perturbation` (friction, leakage, Table 3.1 errors) applied to
the nominal actuator, started from its rest state, with the sensor chain of Table 3.2 (noise,
16-bit ADC over the sensor span) in the loop: the controller sees the quantized, noisy
position, at the control rate.  Built from the ``identification.experiment`` config section, so
that the controllers are judged on the same stand-in the models were identified from.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from camless.actuator.nonlinear import NonlinearActuator
from camless.control.closed_loop import Sensor

__all__ = ["experiment_plant"]


def experiment_plant(nominal: NonlinearActuator, section: Mapping[str, Any], seed: int):
    """Perturbed plant, its :class:`Sensor` and its rest state.

    Parameters
    ----------
    nominal : NonlinearActuator
        Table 3.1 and the operating point (its orifice is replaced by ``section["orifice"]``).
    section : mapping
        ``identification.experiment`` of config.yaml.
    seed : int
        Seed of the sensor noise.

    Returns
    -------
    plant : camless.actuator.experiment.PerturbedActuator
    sensor : Sensor
        Noise ``noise_std_um``, ``adc_bits`` over absolute positions ``0..range_mm`` (i.e.
        deviations ``-x_peq .. range - x_peq``), as ``SensorChain.measure`` quantizes.
    x_rest : ndarray, shape (5,)
    """
    from camless.actuator.experiment import Perturbation

    base = nominal.with_orifice(section.get("orifice", nominal.orifice))
    plant = Perturbation.from_config(section).apply(base)
    s = section["sensor"]
    x_peq = nominal.loop.x_peq
    sensor = Sensor(noise_std_m=float(s["noise_std_um"]) * 1e-6, bits=int(s["adc_bits"]),
                    low_m=-x_peq, high_m=float(s["range_mm"]) * 1e-3 - x_peq, seed=int(seed))
    return plant, sensor, plant.rest_state()
