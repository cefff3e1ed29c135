"""Wiener and Hammerstein models: spectra, static block, GFRFs, (3.49)-(3.62), (3.76)-(3.78).

Both structures share the linear block ``G`` (:class:`~camless.identification.linear_block.
LinearBlock`) and a static polynomial ``f(x) = c_1 x + ... + c_4 x^4`` (3.49), ``N = 4``:

- Wiener (Fig. 3.9a): ``y = f(G u)``, GFRFs ``H_n = c_n G(jw_1) ... G(jw_n)`` (3.50);
- Hammerstein (Fig. 3.9b): ``y = G f(u)``, GFRFs ``H_n = c_n G(jw_1 + ... + jw_n)`` (3.51).

For ``u = A sin(w t)`` (``U = -j A``, convention (3.10): ``Y_0`` twice the mean) the harmonics
0..4 are linear in ``c``: ``Pi(w) = Xi(w) c`` with the 5 x 4 regressor of (3.53)-(3.57) (Wiener)
or (3.58)-(3.62) (Hammerstein).  :func:`fit_static` solves (3.78) by linear least squares over
the real and imaginary parts of all tones, with the columns scaled to unit norm first (their
sizes differ by ``|G U|^3``) and unscaled after.

Units: ``u``, ``y`` in m; ``G`` with s in rad/s and monic numerator, so ``x = G u`` has no
physical unit of its own and ``c_n`` absorbs its scale; the GFRFs ``H_n`` are in m^(1-n).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from camless.identification.linear_block import LinearBlock

__all__ = ["STRUCTURES", "BlockModel", "GfrfGrids", "fit_static", "gfrf_grids", "regressor"]

STRUCTURES = ("wiener", "hammerstein")


def regressor(structure: str, block: LinearBlock, omega, U) -> np.ndarray:
    """``Xi(w_k)`` of (3.76)/(3.77), shape (K, 5, 4): rows Y(0)..Y(4j w), columns c_1..c_4.

    Parameters
    ----------
    structure : {"wiener", "hammerstein"}
    block : LinearBlock
    omega : array_like, shape (K,)
        Input frequencies [rad/s].
    U : array_like of complex, shape (K,)
        Input fundamental (``-j A`` for ``A sin(w t)``) [m].
    """
    w = np.asarray(omega, dtype=float)
    U = np.asarray(U, dtype=complex)
    a2 = np.abs(U) ** 2
    Xi = np.zeros((w.size, 5, 4), dtype=complex)
    if structure == "wiener":
        G = block(1j * w)
        g2 = np.abs(G) ** 2
        X = G * U
        Xi[:, 0, 1] = g2 * a2                                   # (3.53)
        Xi[:, 0, 3] = 0.75 * g2 ** 2 * a2 ** 2
        Xi[:, 1, 0] = X                                         # (3.54)
        Xi[:, 1, 2] = 0.75 * g2 * a2 * X
        Xi[:, 2, 1] = 0.5 * X ** 2                              # (3.55)
        Xi[:, 2, 3] = 0.5 * g2 * a2 * X ** 2
        Xi[:, 3, 2] = 0.25 * X ** 3                             # (3.56)
        Xi[:, 4, 3] = 0.125 * X ** 4                            # (3.57)
    elif structure == "hammerstein":
        G0 = block(np.zeros(w.size, dtype=complex))
        G1, G2, G3, G4 = (block(k * 1j * w) for k in (1, 2, 3, 4))
        Xi[:, 0, 1] = G0 * a2                                   # (3.58)
        Xi[:, 0, 3] = 0.75 * G0 * a2 ** 2
        Xi[:, 1, 0] = G1 * U                                    # (3.59)
        Xi[:, 1, 2] = 0.75 * G1 * a2 * U
        Xi[:, 2, 1] = 0.5 * G2 * U ** 2                         # (3.60)
        Xi[:, 2, 3] = 0.5 * G2 * a2 * U ** 2
        Xi[:, 3, 2] = 0.25 * G3 * U ** 3                        # (3.61)
        Xi[:, 4, 3] = 0.125 * G4 * U ** 4                       # (3.62)
    else:
        raise ValueError(f"structure must be one of {STRUCTURES}, got {structure!r}")
    return Xi


def fit_static(structure: str, block: LinearBlock, omega, U, Y) -> np.ndarray:
    """``c_1..c_4`` minimizing (3.78) ``sum_k ||Xi(w_k) c - Pi(w_k)||^2``, shape (4,).

    Parameters
    ----------
    Y : array_like of complex, shape (K, 5)
        Measured harmonics 0..4 [m] (same time origin as ``U``).
    """
    Xi = regressor(structure, block, omega, U)
    Pi = np.asarray(Y, dtype=complex)[:, :5]
    M = Xi.reshape(-1, 4)
    rhs = Pi.reshape(-1)
    Mr = np.vstack([M.real, M.imag])
    scale = np.linalg.norm(Mr, axis=0)
    if np.any(scale == 0):
        raise ValueError("a static coefficient has an all-zero regressor column")
    x, *_ = np.linalg.lstsq(Mr / scale, np.concatenate([rhs.real, rhs.imag]), rcond=None)
    return x / scale


@dataclass(frozen=True)
class BlockModel:
    """A Wiener or Hammerstein model: shared linear block and static coefficients.

    Attributes
    ----------
    structure : {"wiener", "hammerstein"}
    block : LinearBlock
    c : ndarray, shape (4,)
        ``c_1..c_4`` of (3.49).
    """

    structure: str
    block: LinearBlock
    c: np.ndarray

    def __post_init__(self) -> None:
        if self.structure not in STRUCTURES:
            raise ValueError(f"structure must be one of {STRUCTURES}, got {self.structure!r}")

    @classmethod
    def fit(cls, structure: str, block: LinearBlock, omega, U, Y) -> BlockModel:
        return cls(structure, block, fit_static(structure, block, omega, U, Y))

    def spectra(self, omega, U) -> np.ndarray:
        """Harmonics 0..4 (3.53)-(3.62), shape (K, 5) [m]."""
        return regressor(self.structure, self.block, omega, U) @ self.c

    def gfrf(self, *f_hz) -> np.ndarray:
        """``H_n(jw_1, ..., jw_n)`` (3.50)/(3.51) [m^(1-n)], broadcast over the arguments [Hz]."""
        n = len(f_hz)
        if not 1 <= n <= 4:
            raise ValueError("GFRF order must be 1..4")
        s = [2j * np.pi * np.asarray(f, dtype=float) for f in f_hz]
        if self.structure == "wiener":
            H = self.c[n - 1] * np.ones(np.broadcast(*s).shape, dtype=complex)
            for si in s:
                H = H * self.block(si)
            return H
        return self.c[n - 1] * self.block(sum(s))


@dataclass(frozen=True)
class GfrfGrids:
    """GFRFs of one identified model on the axes of Fig. 3.5 (Figs. 3.10/3.11).

    Attributes
    ----------
    f : ndarray, shape (K,)
        Input frequencies of ``H1`` [Hz].
    H1 : ndarray of complex, shape (K,)
        ``H_1(j 2 pi f)`` [m/m].
    grid_f : ndarray, shape (M,)
        Axis of the ``H2`` and ``H3`` grids, both arguments [Hz].
    H2 : ndarray of complex, shape (M, M)
        ``H_2(j 2 pi f1, j 2 pi f2)``, ``[f1 index, f2 index]`` [1/m].
    H3_slice : ndarray of complex, shape (M, M)
        ``H_3(j 2 pi f1, j 2 pi f2, j 2 pi f3)`` at the fixed ``f3`` [1/m^2].
    f3_hz : float
        The fixed third argument of the ``H3`` slice [Hz].
    """

    f: np.ndarray
    H1: np.ndarray
    grid_f: np.ndarray
    H2: np.ndarray
    H3_slice: np.ndarray
    f3_hz: float


def gfrf_grids(model: BlockModel, f_hz, grid_f_hz, f3_hz: float) -> GfrfGrids:
    """``H1`` on a line, ``H2`` on a square grid and an ``H3`` slice, (3.50)/(3.51).

    Parameters
    ----------
    model : BlockModel
        An identified Wiener or Hammerstein model.
    f_hz : array_like, shape (K,)
        Frequencies of ``H1`` [Hz].
    grid_f_hz : array_like, shape (M,)
        Axis of the ``H2`` / ``H3`` grids (both arguments) [Hz].
    f3_hz : float
        Third argument of the ``H3`` slice [Hz].

    Returns
    -------
    GfrfGrids
        In SI units, ``m^(1-n)``.
    """
    f = np.asarray(f_hz, dtype=float)
    grid = np.asarray(grid_f_hz, dtype=float)
    F1, F2 = np.meshgrid(grid, grid, indexing="ij")
    return GfrfGrids(f=f, H1=model.gfrf(f), grid_f=grid, H2=model.gfrf(F1, F2),
                     H3_slice=model.gfrf(F1, F2, np.full_like(F1, float(f3_hz))),
                     f3_hz=float(f3_hz))
