"""The measurement stand-in: the actuator with what the analytic model leaves out, section 3.4.

We have no prototype, so the "experiment" of section 3.4.3 is the nonlinear actuator (3.31)-(3.33)
with terms the Volterra model of section 3.3 does not contain, each configurable and zero by
default:

- :class:`Friction` on piston and spool: Coulomb friction smoothed by ``tanh(v / v_c)`` plus an
  extra viscous part, ``F = F_c tanh(v / v_c) + b v``.  The smoothing velocity ``v_c`` keeps the
  right-hand side smooth, so fixed-step RK4 keeps its order; its slope at rest ``F_c / (m v_c)``
  must stay well inside RK4's stability region at the step used (checked by
  :meth:`PerturbedActuator.max_friction_rate`).  No Stribeck peak: the thesis gives no friction
  data, and a static-friction peak adds a stiff negative slope at low velocity without changing
  what the identification is tested against (a smooth, unmodelled dissipation).
- internal leakage across the piston ``q_l = C_l (p_c - p_r)`` out of the control volume;
- relative errors on chosen Table 3.1 entries (the true plant differs from the table);
- the sensor chain of Table 3.2 (:class:`SensorChain`): position-sensor noise, a 16-bit DAQ
  (PCI-DAS1602-16) quantizing over the sensor's range, the real-time sample rate.

A :class:`Perturbation` of all zeros gives the analytic plant exactly
(:meth:`PerturbedActuator.kernel_parameters` equals ``NonlinearActuator.kernel_parameters``).

API for closed-loop simulations (stable)::

    plant = Perturbation(...).apply(nominal)          # PerturbedActuator
    prm = plant.kernel_parameters()                    # for camless.actuator.simulate._rhs
    x_rest = plant.rest_state()                        # shifted state at u = 0
    y_meas = SensorChain(...).measure(x_p_absolute, rng)   # x_p = x_peq + x0, in m
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

import numpy as np
from scipy.optimize import brentq

from camless.actuator import simulate as sim
from camless.actuator.equilibrium import Equilibrium
from camless.actuator.nonlinear import NonlinearActuator
from camless.actuator.params import ActuatorParams, InnerLoop

__all__ = ["Friction", "PerturbedActuator", "Perturbation", "SensorChain"]


@dataclass(frozen=True)
class Friction:
    """Smoothed Coulomb plus viscous friction ``F = F_c tanh(v / v_c) + b v``.

    Attributes
    ----------
    coulomb_N : float
        Coulomb level ``F_c`` [N], >= 0.
    viscous_N_s_per_m : float
        Extra viscous coefficient ``b`` [N s/m] on top of Table 3.1's damping, >= 0.
    velocity_scale_m_per_s : float
        Smoothing velocity ``v_c`` [m/s], > 0: the force reaches 76 % of ``F_c`` at ``v = v_c``.
    """

    coulomb_N: float = 0.0
    viscous_N_s_per_m: float = 0.0
    velocity_scale_m_per_s: float = 1e-3

    def __post_init__(self) -> None:
        if not (self.coulomb_N >= 0 and self.viscous_N_s_per_m >= 0
                and math.isfinite(self.coulomb_N) and math.isfinite(self.viscous_N_s_per_m)):
            raise ValueError(f"friction levels must be finite and >= 0, got {self}")
        if not (math.isfinite(self.velocity_scale_m_per_s) and self.velocity_scale_m_per_s > 0):
            raise ValueError(f"friction velocity scale must be positive, got "
                             f"{self.velocity_scale_m_per_s!r} m/s")

    def force(self, v) -> np.ndarray:
        """Friction force [N] at velocity ``v`` [m/s]."""
        v = np.asarray(v, dtype=float)
        return (self.coulomb_N * np.tanh(v / self.velocity_scale_m_per_s)
                + self.viscous_N_s_per_m * v)


@dataclass(frozen=True)
class Perturbation:
    """What the measured plant has and the analytic model (3.31)-(3.33) does not.

    Attributes
    ----------
    piston_friction, spool_friction : Friction
    leakage_m3_per_s_Pa : float
        Internal leakage conductance ``C_l`` across the piston [m^3/(s Pa)], >= 0.
    parameter_errors : tuple of (str, float)
        Relative errors ``(symbol, e)`` on Table 3.1 entries: the true value is
        ``(1 + e) * table value``; ``e > -1``.
    """

    piston_friction: Friction = field(default_factory=Friction)
    spool_friction: Friction = field(default_factory=Friction)
    leakage_m3_per_s_Pa: float = 0.0
    parameter_errors: tuple[tuple[str, float], ...] = ()

    def __post_init__(self) -> None:
        if not (math.isfinite(self.leakage_m3_per_s_Pa) and self.leakage_m3_per_s_Pa >= 0):
            raise ValueError(f"leakage must be finite and >= 0, got {self.leakage_m3_per_s_Pa!r}")
        names = {f.name for f in fields(ActuatorParams)}
        seen = set()
        for sym, err in self.parameter_errors:
            if sym not in names:
                raise ValueError(f"parameter error on unknown Table 3.1 symbol {sym!r}; "
                                 f"known: {sorted(names)}")
            if sym in seen:
                raise ValueError(f"parameter error on {sym!r} given twice")
            seen.add(sym)
            if not (math.isfinite(err) and err > -1):
                raise ValueError(f"relative error of {sym} must be > -1, got {err!r}")

    @classmethod
    def from_config(cls, section) -> Perturbation:
        """Build from a config mapping (keys as in config.yaml ``identification.experiment``)."""
        def fr(d):
            return Friction(float(d["coulomb_N"]), float(d["viscous_N_s_per_m"]),
                            float(d["velocity_scale_m_per_s"]))
        return cls(piston_friction=fr(section["piston_friction"]),
                   spool_friction=fr(section["spool_friction"]),
                   leakage_m3_per_s_Pa=float(section["leakage_m3_per_s_Pa"]),
                   parameter_errors=tuple((str(k), float(v)) for k, v in
                                          sorted(section["parameter_errors"].items())))

    @property
    def is_zero(self) -> bool:
        return self == Perturbation()

    def perturbed_params(self, params: ActuatorParams) -> ActuatorParams:
        """Table 3.1 with the relative errors applied."""
        return replace(params, **{s: (1.0 + e) * getattr(params, s)
                                  for s, e in self.parameter_errors})

    def apply(self, model: NonlinearActuator) -> PerturbedActuator:
        """The perturbed plant built on ``model`` (same loop, orifice and tanh sharpness)."""
        return PerturbedActuator(model, self)


@dataclass(frozen=True)
class PerturbedActuator:
    """The measurement stand-in: ``nominal`` with ``perturbation`` applied.

    Duck-types :class:`NonlinearActuator` where the simulators need it (``params``, ``loop``,
    ``eq``, ``orifice``, ``kernel_parameters``), so :func:`camless.actuator.simulate.sine_sweep`
    and :func:`~camless.actuator.simulate.sine_records` accept it.

    Attributes
    ----------
    nominal : NonlinearActuator
        The analytic model (Table 3.1 as printed).
    perturbation : Perturbation
    plant : NonlinearActuator
        The analytic model with the perturbed Table 3.1 (no losses); derived.
    """

    nominal: NonlinearActuator
    perturbation: Perturbation
    plant: NonlinearActuator = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        n = self.nominal
        object.__setattr__(self, "plant", NonlinearActuator(
            self.perturbation.perturbed_params(n.params), n.loop, n.k_tanh, n.orifice))

    # the NonlinearActuator interface the simulators use
    @property
    def params(self) -> ActuatorParams:
        return self.plant.params

    @property
    def loop(self) -> InnerLoop:
        return self.plant.loop

    @property
    def eq(self) -> Equilibrium:
        return self.plant.eq

    @property
    def orifice(self) -> str:
        return self.plant.orifice

    def kernel_parameters(self) -> np.ndarray:
        """Parameter vector for :func:`camless.actuator.simulate._rhs` with the losses filled in.

        Friction enters as accelerations (force / mass of the perturbed table), leakage as the
        conductance ``C_l``; see the ``P_*`` constants of :mod:`camless.actuator.simulate`.
        """
        prm = self.plant.kernel_parameters()
        p, pb = self.params, self.perturbation
        for fr, mass, (i_c, i_v, i_b) in (
                (pb.piston_friction, p.m_p, (sim.P_FC_P, sim.P_VS_P, sim.P_BV_P)),
                (pb.spool_friction, p.m_s, (sim.P_FC_S, sim.P_VS_S, sim.P_BV_S))):
            if fr.coulomb_N > 0:
                prm[i_c] = fr.coulomb_N / mass
                prm[i_v] = fr.velocity_scale_m_per_s
            prm[i_b] = fr.viscous_N_s_per_m / mass
        prm[sim.P_LEAK] = pb.leakage_m3_per_s_Pa
        return prm

    def max_friction_rate(self) -> float:
        """Largest friction slope at rest ``(F_c / v_c + b) / m`` [1/s] (RK4 needs ``h`` times
        this well below 2.8)."""
        p, pb = self.params, self.perturbation
        return max((fr.coulomb_N / fr.velocity_scale_m_per_s + fr.viscous_N_s_per_m) / m
                   for fr, m in ((pb.piston_friction, p.m_p), (pb.spool_friction, p.m_s)))

    def rest_state(self) -> np.ndarray:
        """Shifted state (3.34) at rest for ``u = 0``, shape (5,).

        Without leakage it is zero.  With leakage the orifice must feed ``q_l``, so the spool
        sits open at ``x_s = -(a51 / a54) x_p_bar`` and the piston a little below ``x_peq``;
        the force balances give ``p_c_bar = (a21 / a23) x_p_bar``.  Friction vanishes at rest.
        """
        C_l = self.perturbation.leakage_m3_per_s_Pa
        if C_l == 0.0:
            return np.zeros(5)
        a = self.plant.coefficients
        p_req = self.eq.p_req

        def residual(xp):
            pc = a["a21"] / a["a23"] * xp
            xs = -a["a51"] / a["a54"] * xp
            return float(self.plant.flow(xs, pc)) - C_l * (p_req + pc)

        lo = -0.5 * self.loop.x_peq
        if residual(lo) <= 0:
            raise ValueError(f"leakage C_l = {C_l:.3g} m^3/(s Pa) cannot be fed by the orifice "
                             f"with the piston above {0.5 * self.loop.x_peq * 1e3:.3g} mm")
        xp = brentq(residual, lo, 0.0, xtol=1e-18, rtol=1e-15)
        return np.array([xp, 0.0, a["a21"] / a["a23"] * xp, -a["a51"] / a["a54"] * xp, 0.0])


@dataclass(frozen=True)
class SensorChain:
    """Position measurement of Table 3.2: sensor noise, DAQ quantization, real-time rate.

    Attributes
    ----------
    noise_std_m : float
        Standard deviation of white position-sensor noise [m], >= 0.
    adc_bits : int
        DAQ resolution (16 for the PCI-DAS1602-16 of Table 3.2).
    range_m : float
        Sensor span mapped onto the ADC's full scale [m]: absolute positions ``0..range_m``.
    sample_rate_hz : float
        Real-time sample rate [Hz] (the records are taken at this rate).
    """

    noise_std_m: float
    adc_bits: int
    range_m: float
    sample_rate_hz: float

    def __post_init__(self) -> None:
        if not (math.isfinite(self.noise_std_m) and self.noise_std_m >= 0):
            raise ValueError(f"sensor noise must be >= 0, got {self.noise_std_m!r} m")
        if not (isinstance(self.adc_bits, int) and 1 <= self.adc_bits <= 32):
            raise ValueError(f"ADC bits must be an integer in 1..32, got {self.adc_bits!r}")
        if not (self.range_m > 0 and self.sample_rate_hz > 0):
            raise ValueError("ADC range and sample rate must be positive")

    @property
    def lsb_m(self) -> float:
        """Quantization step [m]."""
        return self.range_m / (2 ** self.adc_bits - 1)

    def saturates(self, x_p) -> bool:
        """Whether any absolute position is outside the sensor's span (clipped by the ADC)."""
        x = np.asarray(x_p, dtype=float)
        return bool(np.any(x < 0) or np.any(x > self.range_m))

    def measure(self, x_p, rng: np.random.Generator) -> np.ndarray:
        """Measured absolute piston position [m]: add noise, then quantize and clip to the span.

        Parameters
        ----------
        x_p : array_like
            True absolute piston position ``x_peq + x0`` [m], already sampled at
            ``sample_rate_hz``.
        rng : numpy.random.Generator
            Seeded generator (reproducible records).
        """
        x = np.asarray(x_p, dtype=float)
        noisy = x + self.noise_std_m * rng.standard_normal(x.shape)
        code = np.clip(np.round(noisy / self.lsb_m), 0, 2 ** self.adc_bits - 1)
        return code * self.lsb_m
