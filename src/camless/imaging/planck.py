"""Band radiance of the IR camera, eq. (2.29), and the in-situ Planck function, eq. (2.32).

The camera integrates Planck's law over its band with a detector response kappa(lambda), (2.29):

    U = int_{lambda_1}^{lambda_2} kappa(lambda) epsilon E_b(lambda, T) d lambda,

with E_b the blackbody spectral radiant emittance.  Emissivities are grey (constant over the band,
as the thesis assumes in sec. 2.3.2), so U = epsilon * band_radiance(T).  The in-situ Planck
function (2.32), T = A_1 / ln(A_2 / U + A_3), is the empirical inverse the thesis fits to two
(intensity, temperature) samples; with A_3 = 1 it is the exact inverse of a monochromatic Planck
law U = A_2 / (exp(A_1/T) - 1).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Band", "InSituPlanck", "band_radiance", "blackbody_emittance", "fit_in_situ_planck"]

H_PLANCK = 6.62607015e-34  # J s
C_LIGHT = 2.99792458e8  # m/s
K_BOLTZMANN = 1.380649e-23  # J/K
C2_M_K = H_PLANCK * C_LIGHT / K_BOLTZMANN  # second radiation constant [m K]


def blackbody_emittance(lambda_m, T_K):
    """Planck's law: spectral radiant emittance E_b(lambda, T) [W/(m^2 m)] (sec. 2.3.2).

    Broadcasts ``lambda_m`` [m] against ``T_K`` [K]; zero at T = 0.
    """
    lam = np.asarray(lambda_m, dtype=float)
    T = np.asarray(T_K, dtype=float)
    with np.errstate(over="ignore", divide="ignore"):
        x = C2_M_K / (lam * np.where(T > 0, T, np.nan))
        e = 2.0 * np.pi * H_PLANCK * C_LIGHT**2 / lam**5 / np.expm1(x)
    return np.where(T > 0, e, 0.0)


@dataclass(frozen=True)
class Band:
    """Spectral band [lambda_1, lambda_2] of the camera and its detector response kappa.

    Attributes
    ----------
    lambda_min_um, lambda_max_um : float
        Band edges [um].
    detector : str
        ``"photon"``: kappa(lambda) = lambda / lambda_2 (a photon-counting detector, e.g. InSb:
        responsivity per watt proportional to wavelength); ``"thermal"``: kappa = 1.
    n_quad : int
        Gauss-Legendre points for the band integral (32 is exact to ~1e-12 over 3-5 um).
    """

    lambda_min_um: float = 3.0
    lambda_max_um: float = 5.0
    detector: str = "photon"
    n_quad: int = 32

    def __post_init__(self) -> None:
        if not 0 < self.lambda_min_um < self.lambda_max_um:
            raise ValueError(f"band must satisfy 0 < lambda_min < lambda_max, got "
                             f"[{self.lambda_min_um}, {self.lambda_max_um}] um")
        if self.detector not in ("photon", "thermal"):
            raise ValueError(f"detector must be 'photon' or 'thermal', got {self.detector!r}")

    def nodes(self) -> tuple[np.ndarray, np.ndarray]:
        """Quadrature wavelengths [m] and weights including kappa(lambda) [m]."""
        x, w = np.polynomial.legendre.leggauss(self.n_quad)
        a, b = self.lambda_min_um * 1e-6, self.lambda_max_um * 1e-6
        lam = 0.5 * (b - a) * x + 0.5 * (a + b)
        kappa = lam / b if self.detector == "photon" else np.ones_like(lam)
        return lam, 0.5 * (b - a) * w * kappa


def band_radiance(T_K, band: Band):
    """Camera output of a blackbody, eq. (2.29) with epsilon = 1 [W/m^2, kappa-weighted].

    Parameters
    ----------
    T_K : float or ndarray
        Temperature [K].
    band : Band
    """
    T = np.asarray(T_K, dtype=float)
    lam, w = band.nodes()
    return np.tensordot(blackbody_emittance(lam, T[..., None]), w, axes=([-1], [0]))


@dataclass(frozen=True)
class InSituPlanck:
    """The in-situ Planck function (2.32): T = A_1 / ln(A_2 / U + A_3).

    Attributes
    ----------
    A1_K : float
    A2 : float
        In the unit of the intensities it was fitted to.
    A3 : float
    """

    A1_K: float
    A2: float
    A3: float

    def temperature(self, U):
        """T [K] of a (normalized) gas intensity U, eq. (2.32); nan where U <= 0."""
        U = np.asarray(U, dtype=float)
        with np.errstate(invalid="ignore", divide="ignore"):
            arg = np.log(self.A2 / np.where(U > 0, U, np.nan) + self.A3)
            return np.where(arg > 0, self.A1_K / arg, np.nan)

    def intensity(self, T_K):
        """Inverse of (2.32): U = A_2 / (exp(A_1/T) - A_3)."""
        T = np.asarray(T_K, dtype=float)
        return self.A2 / (np.exp(self.A1_K / T) - self.A3)


def fit_in_situ_planck(U, T_K, A3: float | None = 1.0) -> InSituPlanck:
    """Fit (2.32) to (intensity, temperature) samples ("nonlinear fitting curve", sec. 2.3.2).

    The thesis fits the unmixed zone before inflow (model temperature) and the piston (wall
    temperature): two distinct temperatures, so at most two parameters are identifiable.  With
    ``A3`` given (default 1, the monochromatic Planck form) A_1 and A_2 are fitted; with
    ``A3=None`` all three (needs at least three distinct temperatures).

    Parameters
    ----------
    U : array_like
        Normalized intensities (> 0).
    T_K : array_like
        Their temperatures [K].
    A3 : float or None

    Raises
    ------
    ValueError
        Fewer distinct temperatures than parameters, or non-positive intensities.
    """
    from scipy.optimize import least_squares

    U = np.asarray(U, dtype=float).ravel()
    T = np.asarray(T_K, dtype=float).ravel()
    if U.shape != T.shape or U.size == 0:
        raise ValueError("U and T_K must be non-empty and of equal length")
    if not (np.all(np.isfinite(U)) and np.all(U > 0) and np.all(T > 0)):
        raise ValueError("in-situ Planck fit needs positive finite intensities and temperatures")
    n_par = 2 if A3 is not None else 3
    if np.unique(np.round(T, 6)).size < n_par:
        raise ValueError(f"in-situ Planck fit with {n_par} parameters needs {n_par} distinct "
                         f"temperatures, got {np.unique(T).size}")
    # start: Wien's law through the two extreme samples
    i, j = int(np.argmin(T)), int(np.argmax(T))
    a1 = np.log(U[j] / U[i]) / (1.0 / T[i] - 1.0 / T[j])
    a2 = U[j] * np.exp(a1 / T[j])

    def model(p):
        a3 = p[2] if A3 is None else A3
        return p[0] / np.log(np.exp(p[1]) / U + a3)

    p0 = [a1, np.log(a2)] + ([1.0] if A3 is None else [])
    sol = least_squares(lambda p: (model(p) - T) / T, p0, method="lm", xtol=1e-14, ftol=1e-14)
    a3 = float(sol.x[2]) if A3 is None else float(A3)
    return InSituPlanck(float(sol.x[0]), float(np.exp(sol.x[1])), a3)
