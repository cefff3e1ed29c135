"""Real-gas isentropic nozzle flow for the Cantera reference engine (stands in for (2.10)-(2.12)).

The mass flux through a valve of a fixed-composition, variable-c_p ideal gas, computed from
Cantera's thermodynamics rather than from the closed-form constant-gamma relations (2.12): from
the upstream stagnation state (T0, p0, entropy s0, enthalpy h0) the gas expands at constant
entropy to the throat pressure p_t = max(p_d, p*), and G = rho_t sqrt(2 (h0 - h_t)); the choking
pressure p* is where the throat velocity equals the throat sound speed (the maximum of G).

:func:`isentropic_mass_flux` and :func:`isentropic_flux_function` evaluate it directly (Cantera
SP solves); :func:`build_nozzle_table` tabulates the dimensionless flux
Psi(T0, r) = G sqrt(R T0) / p0 once per gas for the reactor network's right-hand side
(bicubic splines; choked and unchoked branches apart, the unchoked one as Psi / sqrt(1 - r)).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cantera as ct
import numpy as np
from numba import njit
from scipy.interpolate import CubicSpline
from scipy.optimize import brentq

__all__ = [
    "NOZZLE_T_RANGE_K",
    "NozzleTable",
    "build_nozzle_table",
    "choked_pressure_ratio",
    "isentropic_flux_function",
    "isentropic_mass_flux",
    "psi_eval",
    "specific_gas_constant",
]

#: Default temperature range of the nozzle table [K]: covers manifolds and cylinder of the motored
#: engine with margin.  (Throat states below 300 K use the low-T NASA-7 branch, fitted from 200 K
#: for O2 and 300 K for N2, as the cylinder gas itself does at the intake manifold's 300 K.)
NOZZLE_T_RANGE_K = (250.0, 2500.0)




def specific_gas_constant(gas: ct.Solution) -> float:
    """R = R_u / W of the (fixed-composition) gas [J/(kg K)]."""
    return ct.gas_constant / gas.mean_molecular_weight


def _isentrope(gas: ct.Solution, s0: float, p: float) -> None:
    """Put ``gas`` on the isentrope s = s0 at pressure p (Cantera SP solve + one Newton polish).

    The polish T <- T - (s - s0) T / c_p at fixed p (ds/dT|_p = c_p / T) brings the entropy
    residual of the SP solve to rounding level.
    """
    gas.SP = s0, p
    T = gas.T
    ds = gas.entropy_mass - s0
    if ds != 0.0:
        gas.TP = T - ds * T / gas.cp_mass, p


def _stagnation(gas: ct.Solution, T0: float, p0: float) -> tuple[float, float]:
    gas.TP = T0, p0
    return gas.entropy_mass, gas.enthalpy_mass


def _throat_flux(gas: ct.Solution, s0: float, h0: float, p_t: float) -> float:
    """G = rho_t sqrt(2 (h0 - h_t)) at throat pressure p_t on the isentrope s0 [kg/(m^2 s)]."""
    _isentrope(gas, s0, p_t)
    return gas.density * math.sqrt(2.0 * max(h0 - gas.enthalpy_mass, 0.0))


def _choke_residual(gas: ct.Solution, s0: float, h0: float, p_t: float) -> float:
    """u_t^2 - a_t^2 at throat pressure p_t: zero at the choking pressure (maximum of G).

    Along an isentrope dh = dp / rho and drho/dp = 1/a^2, so dG/dp = u/a^2 - 1/u vanishes where
    u = a.  For the frozen ideal gas a^2 = (dp/drho)_s = (c_p / c_v) p / rho.
    """
    _isentrope(gas, s0, p_t)
    a2 = gas.cp_mass / gas.cv_mass * gas.P / gas.density
    return 2.0 * (h0 - gas.enthalpy_mass) - a2


def choked_pressure_ratio(gas: ct.Solution, T0_K: float, p0_Pa: float = 1e5) -> float:
    """Critical pressure ratio r* = p*/p0 of the real-gas isentropic nozzle.

    Root of u_t = a_t (throat velocity equals throat sound speed), found by Brent's method on
    r in [0.05, 0.95]; this is the maximum of the mass flux G over the throat pressure.  For an
    ideal gas it does not depend on p0.  The state of ``gas`` is restored.

    Parameters
    ----------
    gas : cantera.Solution
        Gas of fixed composition (frozen chemistry).
    T0_K : float
        Upstream stagnation temperature [K].
    p0_Pa : float
        Upstream stagnation pressure [Pa].

    Returns
    -------
    float
    """
    state = gas.state
    try:
        s0, h0 = _stagnation(gas, T0_K, p0_Pa)
        return brentq(lambda r: _choke_residual(gas, s0, h0, r * p0_Pa), 0.05, 0.95,
                      xtol=1e-15, rtol=8.9e-16, maxiter=200)
    finally:
        gas.state = state


def isentropic_mass_flux(gas: ct.Solution, T0_K: float, p0_Pa: float, p_d_Pa: float,
                         r_star: float | None = None) -> float:
    """Mass flux of the real-gas isentropic nozzle, by direct Cantera evaluation [kg/(m^2 s)].

    Replaces the constant-gamma (2.10)-(2.12): the gas expands isentropically (s = s0) from the
    stagnation state (T0, p0) to the throat pressure p_t = max(p_d, p*), and
    G = rho_t sqrt(2 (h0 - h_t)).  No regularization near p_d = p0.  The state of ``gas`` is
    restored.

    Parameters
    ----------
    gas : cantera.Solution
        Gas of fixed composition.
    T0_K, p0_Pa : float
        Upstream stagnation temperature [K] and pressure [Pa].
    p_d_Pa : float
        Downstream pressure [Pa], ``0 <= p_d_Pa <= p0_Pa``.
    r_star : float, optional
        Critical pressure ratio, if already known (:func:`choked_pressure_ratio`).

    Returns
    -------
    float
    """
    if not 0.0 <= p_d_Pa <= p0_Pa:
        raise ValueError("need 0 <= p_d_Pa <= p0_Pa")
    if p_d_Pa == p0_Pa:
        return 0.0
    if r_star is None:
        r_star = choked_pressure_ratio(gas, T0_K, p0_Pa)
    state = gas.state
    try:
        s0, h0 = _stagnation(gas, T0_K, p0_Pa)
        return _throat_flux(gas, s0, h0, max(p_d_Pa, r_star * p0_Pa))
    finally:
        gas.state = state


def isentropic_flux_function(gas: ct.Solution, T0_K: float, r: float,
                             r_star: float | None = None, r_lin: float = 1.0) -> float:
    """Dimensionless flux Psi(T0, r) = G sqrt(R T0) / p0 of the real-gas nozzle, direct Cantera.

    For the constant-gamma gas this is Phi(r) of (2.12); for an ideal gas it is independent of
    p0 (evaluated at 1 bar).  Unregularized.

    Parameters
    ----------
    gas : cantera.Solution
    T0_K : float
        Upstream stagnation temperature [K].
    r : float
        Pressure ratio p_d / p0 in [0, 1].
    r_star : float, optional
        Critical pressure ratio, if already known.
    r_lin : float
        Linear end above this ratio, as in :meth:`NozzleTable.psi` (default: none).

    Returns
    -------
    float
    """
    p0 = 1e5
    if r >= 1.0:
        return 0.0
    if r > r_lin:
        return (isentropic_flux_function(gas, T0_K, r_lin, r_star) * (1.0 - r)
                / (1.0 - r_lin))
    return (isentropic_mass_flux(gas, T0_K, p0, r * p0, r_star)
            * math.sqrt(specific_gas_constant(gas) * T0_K) / p0)


# -- tabulation -----------------------------------------------------------------------------------

# 1D cubic Hermite matrix: f(u) = [1 u u^2 u^3] . _HERMITE . [f0, f1, h f0', h f1']
_HERMITE = np.array([[1.0, 0.0, 0.0, 0.0],
                     [0.0, 0.0, 1.0, 0.0],
                     [-3.0, 3.0, -2.0, -1.0],
                     [2.0, -2.0, 1.0, 1.0]])


@dataclass(frozen=True, eq=False)
class NozzleTable:
    """Tabulated real-gas nozzle flux Psi(T0, r) of one fixed-composition gas.

    Built by :func:`build_nozzle_table`; evaluate with :meth:`psi`.  The unchoked branch is
    stored as F(T0, x) = Psi / sqrt(1 - r) on x = (r - r*(T0)) / (1 - r*(T0)) in [0, 1], so that
    the choke point is a grid line and the sqrt(1 - r) singularity of the slope at r = 1 is
    factored out (F(T0, 1) = sqrt(2) for every gas); the choked branch is the 1D functions
    r*(T0), Psi*(T0).  Both are tensor-product cubic (not-a-knot) splines in piecewise-Hermite
    form, with the T0 splines broken at the NASA-7 mid temperatures where c_p has a kink.

    Attributes
    ----------
    gas_name : str
        Name of the Cantera phase the table was built for.
    R_J_per_kgK : float
        Specific gas constant of that gas [J/(kg K)].
    T_nodes_K : ndarray
        T0 grid [K], shape (nT,).
    x_nodes : ndarray
        Normalized unchoked pressure-ratio grid, shape (nx,), uniform on [0, 1].
    r_star : ndarray
        Critical pressure ratio at the T0 nodes, shape (nT,).
    psi_star : ndarray
        Choked Psi at the T0 nodes, shape (nT,).
    F : ndarray
        Psi / sqrt(1 - r) at the nodes, shape (nT, nx).
    unchoked_coeffs : ndarray
        Bicubic coefficients of F per cell, shape (nT - 1, nx - 1, 4, 4).
    choked_coeffs : ndarray
        Cubic coefficients of r* and Psi* per T0 cell, shape (nT - 1, 2, 4).
    """

    gas_name: str
    R_J_per_kgK: float
    T_nodes_K: np.ndarray
    x_nodes: np.ndarray
    r_star: np.ndarray
    psi_star: np.ndarray
    F: np.ndarray
    unchoked_coeffs: np.ndarray
    choked_coeffs: np.ndarray

    @property
    def T_range_K(self) -> tuple[float, float]:
        """Temperature range covered [K]."""
        return float(self.T_nodes_K[0]), float(self.T_nodes_K[-1])

    def psi(self, T0_K: float, r: float, r_lin: float = 1.0) -> float:
        """Interpolated Psi(T0, r), with the linear end above ``r_lin`` (see module notes).

        Parameters
        ----------
        T0_K : float
            Upstream stagnation temperature [K], inside :attr:`T_range_K`.
        r : float
            Downstream-to-upstream pressure ratio in [0, 1].
        r_lin : float
            Above this ratio Psi is continued linearly to Psi(1) = 0 (``r_lin >= 1``: off).

        Returns
        -------
        float
        """
        psi = psi_eval(float(T0_K), float(r), float(r_lin), self.T_nodes_K,
                        self.unchoked_coeffs, self.choked_coeffs)
        if math.isnan(psi):
            raise ValueError(f"T0 = {T0_K} K outside the nozzle table {self.T_range_K} K")
        return psi


def _thermo_breakpoints(gas: ct.Solution) -> list[float]:
    """Mid temperatures of the NASA-7 fits of the species present (c_p has a kink there) [K]."""
    out = set()
    for k in np.flatnonzero(gas.Y > 0.0):
        thermo = gas.species(int(k)).thermo
        if isinstance(thermo, ct.NasaPoly2):
            out.add(float(thermo.coeffs[0]))
    return sorted(out)


def _segments(T_lo: float, T_hi: float, dT: float, breaks: list[float]) -> list[np.ndarray]:
    """Uniform sub-grids (spacing <= dT, at least 4 nodes) between T_lo, the breaks and T_hi."""
    ends = [T_lo] + [b for b in breaks if T_lo < b < T_hi] + [T_hi]
    return [np.linspace(a, b, max(4, int(math.ceil((b - a) / dT - 1e-9)) + 1))
            for a, b in zip(ends[:-1], ends[1:], strict=True)]


def build_nozzle_table(gas: ct.Solution, T_range_K: tuple[float, float] = NOZZLE_T_RANGE_K,
                       dT_K: float = 20.0, n_x: int = 41) -> NozzleTable:
    """Tabulate the real-gas nozzle flux Psi(T0, r) from direct Cantera evaluations.

    At each T0 node: the critical ratio r* (:func:`choked_pressure_ratio`), the choked flux
    Psi* = Psi(T0, r*) and F = Psi / sqrt(1 - r) at r = r* + x (1 - r*) for the x nodes
    (F = sqrt(2) at x = 1, the incompressible limit G = sqrt(2 rho0 (p0 - p_d))).  Then cubic
    splines along x and along T0 (per segment between NASA-7 mid temperatures) give the nodal
    derivatives of the piecewise-bicubic interpolant.  Interpolation error < 2e-7 relative with
    the defaults (``tests/engine/test_cantera_reference.py`` checks < 1e-6).

    Parameters
    ----------
    gas : cantera.Solution
        Gas of fixed composition; its state is restored.
    T_range_K : tuple of float
        (T_min, T_max) of the table [K].
    dT_K : float
        Largest T0 spacing [K].
    n_x : int
        Number of x nodes on [0, 1].

    Returns
    -------
    NozzleTable
    """
    T_lo, T_hi = map(float, T_range_K)
    if not 0.0 < T_lo < T_hi or not dT_K > 0.0 or n_x < 4:
        raise ValueError("need 0 < T_min < T_max, dT_K > 0 and n_x >= 4")
    segs = _segments(T_lo, T_hi, dT_K, _thermo_breakpoints(gas))
    x = np.linspace(0.0, 1.0, n_x)
    R = specific_gas_constant(gas)
    p0 = 1e5
    state = gas.state
    try:
        seg_data = []
        for T_seg in segs:
            n = T_seg.size
            rs = np.empty(n)
            ps = np.empty(n)
            F = np.empty((n, n_x))
            for i, T0 in enumerate(T_seg):
                rs[i] = choked_pressure_ratio(gas, T0, p0)
                s0, h0 = _stagnation(gas, T0, p0)
                scale = math.sqrt(R * T0) / p0
                for j, xj in enumerate(x):
                    if j == n_x - 1:
                        F[i, j] = math.sqrt(2.0)
                        continue
                    r = rs[i] + xj * (1.0 - rs[i])
                    F[i, j] = _throat_flux(gas, s0, h0, r * p0) * scale / math.sqrt(1.0 - r)
                ps[i] = F[i, 0] * math.sqrt(1.0 - rs[i])
            seg_data.append((T_seg, rs, ps, F))
    finally:
        gas.state = state

    hx = x[1] - x[0]
    T_nodes, r_nodes, p_nodes, F_nodes, unchoked, choked = [], [], [], [], [], []
    for k, (T_seg, rs, ps, F) in enumerate(seg_data):
        F_x = CubicSpline(x, F, axis=1)(x, 1)
        F_T = CubicSpline(T_seg, F, axis=0)(T_seg, 1)
        F_Tx = CubicSpline(T_seg, F_x, axis=0)(T_seg, 1)
        d_rs = CubicSpline(T_seg, rs)(T_seg, 1)
        d_ps = CubicSpline(T_seg, ps)(T_seg, 1)
        for i in range(T_seg.size - 1):
            hT = T_seg[i + 1] - T_seg[i]
            cells = np.empty((n_x - 1, 4, 4))
            for j in range(n_x - 1):
                q = np.array([
                    [F[i, j], F[i, j + 1], hx * F_x[i, j], hx * F_x[i, j + 1]],
                    [F[i + 1, j], F[i + 1, j + 1], hx * F_x[i + 1, j], hx * F_x[i + 1, j + 1]],
                    [hT * F_T[i, j], hT * F_T[i, j + 1], hT * hx * F_Tx[i, j],
                     hT * hx * F_Tx[i, j + 1]],
                    [hT * F_T[i + 1, j], hT * F_T[i + 1, j + 1], hT * hx * F_Tx[i + 1, j],
                     hT * hx * F_Tx[i + 1, j + 1]],
                ])
                cells[j] = _HERMITE @ q @ _HERMITE.T
            unchoked.append(cells)
            choked.append(np.stack([
                _HERMITE @ np.array([rs[i], rs[i + 1], hT * d_rs[i], hT * d_rs[i + 1]]),
                _HERMITE @ np.array([ps[i], ps[i + 1], hT * d_ps[i], hT * d_ps[i + 1]]),
            ]))
        first = 0 if k == 0 else 1  # segment ends are shared nodes
        T_nodes.append(T_seg[first:])
        r_nodes.append(rs[first:])
        p_nodes.append(ps[first:])
        F_nodes.append(F[first:])
    return NozzleTable(gas.name, R, np.concatenate(T_nodes), x, np.concatenate(r_nodes),
                       np.concatenate(p_nodes), np.concatenate(F_nodes),
                       np.ascontiguousarray(unchoked), np.ascontiguousarray(choked))


@njit(cache=True)
def _cubic(c, u):
    return ((c[3] * u + c[2]) * u + c[1]) * u + c[0]


@njit(cache=True)
def psi_eval(T0, r, r_lin, T_nodes, unchoked, choked):
    """Interpolated Psi(T0, r) with the linear end above r_lin (see :meth:`NozzleTable.psi`);
    NaN if T0 is outside the table."""
    n_T = T_nodes.size
    if not (T_nodes[0] <= T0 <= T_nodes[n_T - 1]):
        return math.nan
    if r >= 1.0:
        return 0.0
    i = np.searchsorted(T_nodes, T0, side="right") - 1
    if i > n_T - 2:
        i = n_T - 2
    u = (T0 - T_nodes[i]) / (T_nodes[i + 1] - T_nodes[i])
    r_star = _cubic(choked[i, 0], u)
    if r <= r_star:
        return _cubic(choked[i, 1], u)
    r_eval = r if r <= r_lin else max(r_lin, r_star)
    n_x = unchoked.shape[1] + 1
    xs = (r_eval - r_star) / (1.0 - r_star) * (n_x - 1)
    j = int(xs)
    if j > n_x - 2:
        j = n_x - 2
    v = xs - j
    c = unchoked[i, j]
    F = 0.0
    for a in range(3, -1, -1):
        F = F * u + (((c[a, 3] * v + c[a, 2]) * v + c[a, 1]) * v + c[a, 0])
    psi = F * math.sqrt(1.0 - r_eval)
    if r > r_lin:
        return psi * (1.0 - r) / (1.0 - r_lin)
    return psi


# -- the reactor network --------------------------------------------------------------------------
