"""Synthetic block-structured systems with known poles, zeros and static coefficients."""

import numpy as np

from camless.identification.block_models import BlockModel
from camless.identification.harmonics import HarmonicSet
from camless.identification.linear_block import LinearBlock

F_HZ = np.linspace(1.0, 100.0, 100)
AMPS_M = np.array([0.5e-3, 1.25e-3, 1.75e-3])


def true_block() -> LinearBlock:
    """A 25 Hz-class resonance (damping 0.37), a real pole at 150 Hz and a zero at 60 Hz."""
    wn, z = 2 * np.pi * 27.0, 0.37
    wd = wn * np.sqrt(1 - z * z)
    poles = np.array([-z * wn - 1j * wd, -z * wn + 1j * wd, -2 * np.pi * 150.0])
    return LinearBlock(poles=poles, zeros=np.array([-2 * np.pi * 60.0 + 0j]))


def true_model(structure: str) -> BlockModel:
    """Static block ~10 % nonlinear at the largest amplitude, in the structure's own units."""
    blk = true_block()
    g0 = abs(blk(0j))
    # size of the static block's input at the largest amplitude: x = G u (Wiener) or u
    ref = (2 * 1.75e-3 * g0) if structure == "wiener" else 1.75e-3
    c1 = 1.0 / g0                                  # H1(0) = c1 G(0) = 1
    c = c1 * np.array([1.0, 0.10 / ref, -0.05 / ref ** 2, 0.02 / ref ** 3])
    return BlockModel(structure, blk, c)


def harmonic_set(model: BlockModel, noise_rel: float = 0.0, seed: int = 0) -> HarmonicSet:
    """Noise-free (or complex-Gaussian-noised, std ``noise_rel |Y_m|``) harmonics of ``model``."""
    f = np.tile(F_HZ, AMPS_M.size)
    a = np.repeat(AMPS_M, F_HZ.size)
    U = -1j * a
    Y = model.spectra(2 * np.pi * f, U)
    rng = np.random.default_rng(seed)
    sd = noise_rel * np.abs(Y) / np.sqrt(2)
    Y = Y + sd * (rng.standard_normal(Y.shape) + 1j * rng.standard_normal(Y.shape))
    T = f.size
    z = np.zeros((T, 5))
    return HarmonicSet(label=np.array([f"t{i}" for i in range(T)], dtype=object), f_hz=f,
                       amplitude_m=a, U=U, Y=Y, noise=z + noise_rel * np.abs(Y),
                       noise_scatter=z, noise_residual=z, periods=np.full(T, 4),
                       drift=np.zeros(T))
