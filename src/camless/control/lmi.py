"""Gain scheduling of time-varying internal models by LMIs (sec. 4.4.1, (4.32)-(4.33)).

At each speed ``omega_i`` of a grid, the continuous augmented plant (design model + internal model
frozen at ``omega_i``, :func:`augmented_continuous`) gets a state feedback ``K_i = Y_i Q_i^-1``
from the decay-rate LMI

    A_i Q_i + Q_i A_i^T - B Y_i - Y_i^T B^T + 2 sigma Q_i <= 0,   Q_i >= I,

(``x^T Q_i^-1 x`` decays at least as ``exp(-2 sigma t)`` for the frozen speed), with the gain kept
small by minimizing ``t`` subject to ``[[t, Y_i], [Y_i^T, Q_i]] >= 0`` (``K_i Q_i K_i^T <= t``).
Solved by cvxpy with the Clarabel interior-point solver.  One common ``Q`` for the whole grid
(a quadratic Lyapunov function for arbitrarily fast speed changes) was tried first: it is
infeasible or inaccurate for the high-order internal models over 5..20 Hz at useful decay rates
and takes > 20 s; the reference's speed changes slowly (1 Hz/s against decay rates of ~15 1/s),
which is what frozen-speed (gridded) scheduling relies on.

Online the gains are interpolated linearly in ``omega`` (:meth:`Controller.gains`).  Between grid
points the LMIs say nothing, so :func:`decay_check` evaluates, on a dense grid of speeds and with
the interpolated gains, the frozen-speed decay ``-ln max|z| / dt`` of the sampled-data
state-feedback loop (exact ZOH); the design fails unless it stays above ``check_fraction * sigma``.
It also records the Lyapunov decay ``-max eig(P^-1/2 (A_cl^T P + P A_cl) P^-1/2) / 2`` with ``P``
of the nearer grid point: each LMI is tight at its own speed (minimum gain), so that certificate
does *not* carry over between grid points (it is stored, not required) -- the scheduled loop's
stability between grid points rests on the frozen-speed check and slow variation.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from scipy.linalg import sqrtm

from camless.control.design import Controller, DesignError, augmented, observer_gain
from camless.control.design_model import DesignModel
from camless.control.internal_model import InternalModel

__all__ = ["DecayCheck", "augmented_continuous", "decay_check", "lmi_design", "lmi_gain"]


def augmented_continuous(model: DesignModel, internal_model: InternalModel, omega: float):
    """Continuous augmented plant ``[x; x_im]``: ``x_im' = A_im x_im + B_im e``, ``e = -C x``."""
    Aim, Bim = internal_model.continuous(omega)
    n, m = model.n, Aim.shape[0]
    A = np.zeros((n + m, n + m))
    A[:n, :n] = model.A
    A[n:, :n] = -Bim @ model.C
    A[n:, n:] = Aim
    return A, np.vstack([model.B, np.zeros((m, 1))])


def lmi_gain(A: np.ndarray, B: np.ndarray, sigma_per_s: float, *, solver: str = "CLARABEL"):
    """Decay-rate LMI for one frozen speed; returns ``K`` (n,), ``P = Q^-1``, seconds, status.

    Raises
    ------
    DesignError
        If the LMIs are infeasible, the solver fails, or its solution misses the decay rate.
    """
    import cvxpy as cp

    n = B.shape[0]
    Q = cp.Variable((n, n), symmetric=True)
    Y = cp.Variable((1, n))
    t = cp.Variable()
    M = A @ Q - B @ Y
    g = cp.bmat([[cp.reshape(t, (1, 1), order="C"), Y], [Y.T, Q]])
    cons = [Q >> np.eye(n), M + M.T + 2.0 * sigma_per_s * Q << 0, 0.5 * (g + g.T) >> 0]
    prob = cp.Problem(cp.Minimize(t), cons)
    t0 = time.perf_counter()
    try:
        prob.solve(solver=solver)
    except cp.error.SolverError as exc:
        raise DesignError(f"LMI solver {solver} failed (decay {sigma_per_s} 1/s): {exc}") from exc
    elapsed = time.perf_counter() - t0
    if prob.status not in ("optimal", "optimal_inaccurate") or Q.value is None:
        raise DesignError(f"LMIs are {prob.status} for decay rate {sigma_per_s} 1/s: no "
                          f"stabilizing gain")
    Qv = 0.5 * (Q.value + Q.value.T)
    P = np.linalg.inv(Qv)
    K = (Y.value @ P)[0]
    achieved = -np.max(np.linalg.eigvals(A - B @ K[None, :]).real)
    if not achieved > 0.99 * sigma_per_s:
        raise DesignError(f"LMI solution ({prob.status}) misses the decay rate: closed-loop "
                          f"decay {achieved:.4g} 1/s, requested {sigma_per_s:.4g} 1/s")
    return K, 0.5 * (P + P.T), elapsed, prob.status


@dataclass(frozen=True)
class DecayCheck:
    """Decay of the scheduled state-feedback loop on a dense speed grid.

    Attributes
    ----------
    omega : ndarray
        Speeds [rad/s] (grid points and points between them).
    lyapunov_decay_per_s : ndarray
        Continuous decay of ``sqrt(x^T P x)`` certified by the nearer grid point's ``P`` [1/s].
    sampled_decay_per_s : ndarray
        ``-ln max|z| / dt`` of the sampled-data (ZOH) state-feedback loop [1/s].
    bound_per_s : float
        ``check_fraction * sigma``; the sampled decay must stay above it.
    holds : bool
    """

    omega: np.ndarray
    lyapunov_decay_per_s: np.ndarray
    sampled_decay_per_s: np.ndarray
    bound_per_s: float
    holds: bool


def decay_check(ctrl: Controller, model: DesignModel, P_list, n_between: int,
                check_fraction: float, sigma_per_s: float) -> DecayCheck:
    """Decay at the grid and ``n_between`` speeds inside each interval (interpolated gains)."""
    g = ctrl.omega_grid
    pts = [g[0]]
    for a, b in zip(g[:-1], g[1:], strict=True):
        pts.extend(np.linspace(a, b, n_between + 2)[1:])
    w = np.array(pts)
    roots = [np.real(sqrtm(P)) for P in P_list]
    lyap = np.empty(w.size)
    sampled = np.empty(w.size)
    for i, wi in enumerate(w):
        Kx, Kim = ctrl.gains(wi)
        K = np.concatenate([Kx, Kim])[None, :]
        A, B = augmented_continuous(model, ctrl.internal_model, wi)
        Acl = A - B @ K
        j = int(np.argmin(np.abs(g - wi)))
        Si = np.linalg.inv(roots[j])
        H = Si @ (Acl.T @ P_list[j] + P_list[j] @ Acl) @ Si
        lyap[i] = -0.5 * np.max(np.linalg.eigvalsh(0.5 * (H + H.T)))
        Ad, Bd = augmented(ctrl.Phi, ctrl.Gamma, ctrl.C, ctrl.internal_model, wi, ctrl.dt_s)
        sampled[i] = -np.log(np.max(np.abs(np.linalg.eigvals(Ad - Bd @ K)))) / ctrl.dt_s
    bound = check_fraction * sigma_per_s
    return DecayCheck(omega=w, lyapunov_decay_per_s=lyap, sampled_decay_per_s=sampled,
                      bound_per_s=bound,
                      holds=bool(np.all(sampled >= bound)))


def lmi_design(model: DesignModel, internal_model: InternalModel, omega_grid, dt_s: float,
               sigma_per_s: float, observer_decay_per_s: float, name: str, *,
               n_between: int = 4, check_fraction: float = 0.5) -> tuple[Controller, DecayCheck]:
    """Scheduled controller: LMI gains on ``omega_grid`` [rad/s] with decay ``sigma_per_s``.

    Raises
    ------
    DesignError
        Infeasible LMIs at a grid point, or the decay bound fails between grid points.
    """
    g = np.asarray(omega_grid, dtype=float)
    if g.size < 2 or np.any(np.diff(g) <= 0):
        raise ValueError("omega_grid must have >= 2 strictly increasing speeds")
    Ks, Ps, times, stats = [], [], [], []
    for w in g:
        A, B = augmented_continuous(model, internal_model, w)
        try:
            K, P, el, st = lmi_gain(A, B, sigma_per_s)
        except DesignError as exc:
            raise DesignError(f"{name} at {w / (2 * np.pi):.3f} Hz: {exc}") from None
        Ks.append(K)
        Ps.append(P)
        times.append(el)
        stats.append(st)
    K = np.vstack(Ks)
    Phi, Gamma = model.discrete(dt_s)
    L, p_obs = observer_gain(model, dt_s, observer_decay_per_s)
    n = Phi.shape[0]
    ctrl = Controller(
        name=name, internal_model=internal_model, dt_s=dt_s, omega_grid=g, K_x=K[:, :n],
        K_im=K[:, n:], L=L, Phi=Phi, Gamma=Gamma, C=model.C,
        design_model=f"{model.name}:{model.sha256}",
        parameters={"method": "LMI gain scheduling per grid speed (cvxpy + Clarabel)",
                    "sigma_per_s": sigma_per_s, "observer_decay_per_s": observer_decay_per_s,
                    "observer_poles_continuous": p_obs, "lmi_solve_s": np.array(times),
                    "lmi_status": ",".join(stats), "check_fraction": check_fraction})
    chk = decay_check(ctrl, model, Ps, n_between, check_fraction, sigma_per_s)
    if not chk.holds:
        worst = chk.sampled_decay_per_s
        i = int(np.argmin(worst))
        raise DesignError(f"{name}: decay bound fails between grid points: "
                          f"{worst[i]:.4g} 1/s < {chk.bound_per_s:.4g} 1/s at "
                          f"{chk.omega[i] / (2 * np.pi):.3f} Hz; refine the speed grid")
    return ctrl, chk
