"""Internal-model controllers: observer-based stabilizer + internal model, sampled at ``dt``.

Structure (Fig. 4.1, outer loop; the inner loop is part of the plant).  With the design model's
exact zero-order hold ``Phi, Gamma, C`` and the internal model's ``Phi_im(w), Gam_im(w)``
(:mod:`camless.control.internal_model`), the controller is driven by the tracking error
``e = r - y`` only (unity feedback, so that ``C(z)`` of (4.19)-(4.21) is defined)::

    x_im[k+1] = Phi_im(w_k) x_im[k] + Gam_im(w_k) e[k]                 (internal model, 4.26/4.33)
    xh[k+1]   = Phi xh[k] + Gamma u[k] + L (-e[k] - C xh[k])            (observer of the plant)
    u[k]      = -K_x(w_k) xh[k] - K_im(w_k) x_im[k]                     (stabilizer, 4.25/4.32)

The gains make ``[[Phi, 0], [-Gam_im C, Phi_im]] - [Gamma; 0] [K_x, K_im]`` stable (pole placement
with :func:`scipy.signal.place_poles`, or LMIs in :mod:`camless.control.lmi`) and ``L`` makes
``Phi - L C`` stable; by separation the closed loop's eigenvalues are the union.  The controller
is strictly proper (``u[k]`` depends on states at ``k``), so it is realizable at 10 kHz.

Analysis on a linear plant (:func:`closed_loop_eigenvalues`, :func:`loop_response`,
:func:`margins`): the sampled-data loop's eigenvalues (discrete time), gain and phase margins of
``L(z) = C(z) G(z)`` and the peak of ``|F_1| = |1 / (1 + L)|`` (4.21).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.signal import place_poles

from camless.control.design_model import DesignModel, siso_response
from camless.control.internal_model import InternalModel

__all__ = ["Controller", "DesignError", "Margins", "analyse", "analyse_repetitive", "augmented",
           "closed_loop_eigenvalues",
           "closed_loop_matrix",
           "loop_response", "margins", "observer_gain", "pole_placement_design"]


class DesignError(RuntimeError):
    """A design is infeasible or its closed loop is not stable; no artifact may be written."""


@dataclass(frozen=True)
class Controller:
    """A (possibly speed-scheduled) internal-model controller.

    Attributes
    ----------
    name : str
    internal_model : InternalModel
    dt_s : float
        Sample time [s].
    omega_grid : ndarray, shape (G,)
        Speeds ``omega_1`` [rad/s] at which the gains are given (G = 1: time invariant).
    K_x : ndarray, shape (G, n)
        State-feedback gains on the observer state [mm per scaled state].
    K_im : ndarray, shape (G, n_im)
    L : ndarray, shape (n,)
        Observer gain.
    Phi, Gamma, C : ndarray
        The design model's zero-order hold used by the observer.
    design_model : str
        Name and sha256 of the design model.
    parameters : dict
        Design parameters (poles, decay rates, ...).
    """

    name: str
    internal_model: InternalModel
    dt_s: float
    omega_grid: np.ndarray
    K_x: np.ndarray
    K_im: np.ndarray
    L: np.ndarray
    Phi: np.ndarray
    Gamma: np.ndarray
    C: np.ndarray
    design_model: str
    parameters: dict = field(default_factory=dict)

    @property
    def scheduled(self) -> bool:
        return self.omega_grid.size > 1

    def gains(self, omega: float) -> tuple[np.ndarray, np.ndarray]:
        """``K_x``, ``K_im`` at ``omega`` by linear interpolation on the grid (clamped)."""
        g = self.omega_grid
        if g.size == 1:
            return self.K_x[0], self.K_im[0]
        w = float(np.clip(omega, g[0], g[-1]))
        i = int(np.clip(np.searchsorted(g, w) - 1, 0, g.size - 2))
        t = (w - g[i]) / (g[i + 1] - g[i])
        return ((1 - t) * self.K_x[i] + t * self.K_x[i + 1],
                (1 - t) * self.K_im[i] + t * self.K_im[i + 1])

    def matrices(self, omega: float) -> tuple[np.ndarray, ...]:
        """Frozen discrete realization ``(A_c, B_c, C_c, D_c)`` from ``e`` [mm] to ``u`` [mm]."""
        Kx, Kim = self.gains(omega)
        Pim, Gim = self.internal_model.discrete(omega, self.dt_s)
        n, m = self.Phi.shape[0], Pim.shape[0]
        G = self.Gamma[:, 0]
        Ac = np.zeros((m + n, m + n))
        Ac[:m, :m] = Pim
        Ac[m:, :m] = -np.outer(G, Kim)
        Ac[m:, m:] = self.Phi - np.outer(G, Kx) - np.outer(self.L, self.C[0])
        Bc = np.concatenate([Gim[:, 0], -self.L])[:, None]
        Cc = -np.concatenate([Kim, Kx])[None, :]
        return Ac, Bc, Cc, np.zeros((1, 1))

    def frequency_response(self, omega: float, f_hz) -> np.ndarray:
        """``C(e^{j 2 pi f dt})`` of the frozen controller, from e [mm] to u [mm]."""
        Ac, Bc, Cc, _ = self.matrices(omega)
        z = np.exp(2j * np.pi * np.atleast_1d(np.asarray(f_hz, float)) * self.dt_s)
        return siso_response(Ac, Bc, Cc, z)


def augmented(Phi, Gamma, C, internal_model: InternalModel, omega: float, dt_s: float):
    """Discrete augmented plant ``[x; x_im]`` driven by ``u`` (the IM sees ``e = -C x``)."""
    Pim, Gim = internal_model.discrete(omega, dt_s)
    n, m = Phi.shape[0], Pim.shape[0]
    Aa = np.zeros((n + m, n + m))
    Aa[:n, :n] = Phi
    Aa[n:, :n] = -Gim @ C
    Aa[n:, n:] = Pim
    Ba = np.vstack([Gamma, np.zeros((m, 1))])
    return Aa, Ba


def observer_gain(model: DesignModel, dt_s: float, min_decay_per_s: float) -> tuple[np.ndarray,
                                                                                      np.ndarray]:
    """Observer gain ``L`` by pole placement: the plant's poles with real parts moved to at most
    ``-min_decay_per_s`` (imaginary parts kept), mapped by ``z = exp(s dt)``.

    Returns ``L`` (n,) and the continuous observer poles.
    """
    p = np.linalg.eigvals(model.A)
    p_obs = np.minimum(p.real, -min_decay_per_s) + 1j * p.imag
    Phi, _ = model.discrete(dt_s)
    res = place_poles(Phi.T, model.C.T, np.exp(p_obs * dt_s))
    return res.gain_matrix[0], p_obs


def pole_placement_design(model: DesignModel, internal_model: InternalModel, omega: float,
                          dt_s: float, im_decay_per_s: float, observer_decay_per_s: float,
                          name: str) -> Controller:
    """Time-invariant controller: internal model at ``omega`` + pole-placement stabilizer.

    Closed-loop poles (continuous, mapped by ``exp(s dt)``): the design model's own poles (the
    stabilizer leaves the inner loop's dynamics where they are) and, for each internal-model
    pole ``j k omega``, ``-im_decay_per_s + j k omega`` (the integrator goes to
    ``-im_decay_per_s``).  Observer: :func:`observer_gain`.

    Raises
    ------
    DesignError
        If pole placement fails or the closed loop is not stable.
    """
    Phi, Gamma = model.discrete(dt_s)
    Aa, Ba = augmented(Phi, Gamma, model.C, internal_model, omega, dt_s)
    p_plant = np.linalg.eigvals(model.A)
    p_im = -im_decay_per_s + internal_model.poles(omega)
    desired = np.exp(np.concatenate([p_plant, p_im]) * dt_s)
    try:
        res = place_poles(Aa, Ba, desired, method="YT", maxiter=100)
    except (ValueError, np.linalg.LinAlgError) as exc:
        raise DesignError(f"{name}: pole placement failed: {exc}") from exc
    K = res.gain_matrix[0]
    placed = np.linalg.eigvals(Aa - Ba @ K[None, :])
    err = np.max(np.abs(np.sort_complex(placed) - np.sort_complex(desired)))
    if not np.all(np.abs(placed) < 1.0) or err > 1e-6:
        raise DesignError(f"{name}: pole placement did not reach the requested poles "
                          f"(max |placed - requested| = {err:.3g}, max |z| = "
                          f"{np.max(np.abs(placed)):.9f})")
    L, p_obs = observer_gain(model, dt_s, observer_decay_per_s)
    n = Phi.shape[0]
    ctrl = Controller(
        name=name, internal_model=internal_model, dt_s=dt_s, omega_grid=np.array([omega]),
        K_x=K[None, :n], K_im=K[None, n:], L=L, Phi=Phi, Gamma=Gamma, C=model.C,
        design_model=f"{model.name}:{model.sha256}",
        parameters={"method": "pole placement (scipy.signal.place_poles, YT)",
                    "im_decay_per_s": im_decay_per_s,
                    "observer_decay_per_s": observer_decay_per_s,
                    "state_feedback_poles_continuous": np.concatenate([p_plant, p_im]),
                    "observer_poles_continuous": p_obs})
    return ctrl


def closed_loop_matrix(ctrl: Controller, omega: float, Phi_p: np.ndarray, Gamma_p: np.ndarray,
                       C_p: np.ndarray) -> np.ndarray:
    """System matrix of the sampled-data loop, state ``[x_plant, x_c]``: plant
    ``(Phi_p, Gamma_p, C_p)`` (ZOH, mm units), the frozen controller at ``omega`` acting on it
    directly, ``u = C_c x_c + D_c e``, unity feedback ``e = r - y`` (no other loop).

    ``ctrl`` is anything with ``matrices(omega) -> (A_c, B_c, C_c, D_c)``: a :class:`Controller`
    or a :class:`camless.control.repetitive.RepetitiveController` (whose ``D_c`` may be nonzero).
    This is the loop :func:`camless.control.closed_loop.simulate` runs on the nonlinear plant.
    """
    Ac, Bc, Cc, Dc = ctrl.matrices(omega)
    n, m = Phi_p.shape[0], Ac.shape[0]
    A = np.zeros((n + m, n + m))
    A[:n, :n] = Phi_p - Gamma_p @ Dc @ C_p
    A[:n, n:] = Gamma_p @ Cc
    A[n:, :n] = -Bc @ C_p
    A[n:, n:] = Ac
    return A


def closed_loop_eigenvalues(ctrl: Controller, omega: float, Phi_p: np.ndarray,
                            Gamma_p: np.ndarray, C_p: np.ndarray) -> np.ndarray:
    """Eigenvalues of the sampled-data loop :func:`closed_loop_matrix`."""
    return np.linalg.eigvals(closed_loop_matrix(ctrl, omega, Phi_p, Gamma_p, C_p))


def loop_response(ctrl: Controller, omega: float, Phi_p, Gamma_p, C_p, f_hz) -> np.ndarray:
    """Loop transfer ``L = C(z) G(z)`` on ``z = exp(j 2 pi f dt)`` (discrete plant)."""
    z = np.exp(2j * np.pi * np.asarray(f_hz, float) * ctrl.dt_s)
    return ctrl.frequency_response(omega, f_hz) * siso_response(Phi_p, Gamma_p, C_p, z)


@dataclass(frozen=True)
class Margins:
    """Classical margins of a loop ``L`` sampled on a frequency grid.

    Attributes
    ----------
    gain_margin_db : float
        ``-20 log10 |L|`` of smallest magnitude where the phase of L crosses -180 deg (inf if
        never); negative where the loop tolerates a gain reduction only (conditionally stable).
    gain_margin_hz : float
    phase_margin_deg : float
        Smallest rotation (either way) that takes L to -1 where ``|L|`` crosses 1.
    phase_margin_hz : float
    peak_f1 : float
        ``max |1 / (1 + L)|`` (4.21), the peak of the sensitivity; ``1 / peak_f1`` is the
        smallest distance of L to -1.
    peak_f1_hz : float
    """

    gain_margin_db: float
    gain_margin_hz: float
    phase_margin_deg: float
    phase_margin_hz: float
    peak_f1: float
    peak_f1_hz: float


def margins(f_hz, L) -> Margins:
    """Gain/phase margins and peak |F1| of a loop response (crossings interpolated linearly)."""
    f = np.asarray(f_hz, float)
    L = np.asarray(L)
    mag = np.abs(L)
    S = np.abs(1.0 / (1.0 + L))
    i = int(np.argmax(S))
    # phase crossings of -180 deg: Im L changes sign with Re L < 0
    gm, gm_f = np.inf, np.nan
    im = L.imag
    for k in np.flatnonzero(np.sign(im[:-1]) * np.sign(im[1:]) < 0):
        t = im[k] / (im[k] - im[k + 1])
        Lc = L[k] + t * (L[k + 1] - L[k])
        if Lc.real < 0:
            g = -20 * np.log10(abs(Lc.real))
            if abs(g) < abs(gm):
                gm, gm_f = g, f[k] + t * (f[k + 1] - f[k])
    pm, pm_f = np.inf, np.nan
    lm = np.log(mag)
    for k in np.flatnonzero(np.sign(lm[:-1]) * np.sign(lm[1:]) < 0):
        t = lm[k] / (lm[k] - lm[k + 1])
        Lc = L[k] + t * (L[k + 1] - L[k])
        ph = 180.0 + np.degrees(np.angle(Lc))
        ph = abs((ph + 180.0) % 360.0 - 180.0)  # rotation to -1, either way
        if ph < pm:
            pm, pm_f = ph, f[k] + t * (f[k + 1] - f[k])
    return Margins(float(gm), float(gm_f), float(pm), float(pm_f), float(S[i]), float(f[i]))


#: design parameters kept out of artifacts: wall times would make them non-deterministic
NOT_STORED = ("lmi_solve_s",)


def controller_data(ctrl: Controller, prefix: str = "controller/") -> dict:
    """The controller's matrices as :class:`camless.artifacts.Data` (``prefix`` + name)."""
    from camless.artifacts import Data

    im = ctrl.internal_model
    d = {
        "name": Data(ctrl.name, "", "design name"),
        "dt": Data(ctrl.dt_s, "s", "controller sample time"),
        "omega_grid": Data(ctrl.omega_grid, "rad/s", "speeds of the gains (1: time invariant)"),
        "K_x": Data(ctrl.K_x, "mm per scaled state", "state feedback on the observer state"),
        "K_im": Data(ctrl.K_im, "1", "state feedback on the internal-model state"),
        "L": Data(ctrl.L, "scaled state per mm", "observer gain"),
        "Phi": Data(ctrl.Phi, "1", "design model ZOH Phi (observer)"),
        "Gamma": Data(ctrl.Gamma, "scaled state per mm", "design model ZOH Gamma"),
        "C": Data(ctrl.C, "mm per scaled state", "design model output row"),
        "im_multiples": Data(np.array(im.multiples), "1",
                             "internal-model harmonics k of omega_1 (0: integrator), (4.26)"),
        "im_dc_gain": Data(im.dc_gain_per_s, "1/s", "integrator input gain"),
        "design_model": Data(ctrl.design_model, "", "design model name:sha256"),
    }
    for k, v in ctrl.parameters.items():
        if k in NOT_STORED:
            continue
        arr = np.asarray(v)
        d[f"parameters/{k}"] = Data(v if arr.dtype.kind in "biufcUS" else str(v),
                                    "1/s" if "per_s" in k or "poles" in k else "", k)
    return {prefix + k: v for k, v in d.items()}


def controller_from_artifact(art, prefix: str = "controller/") -> Controller:
    """Rebuild a :class:`Controller` from an artifact written with :func:`controller_data`."""
    g = lambda k: art[prefix + k]  # noqa: E731
    im = InternalModel(tuple(int(k) for k in np.atleast_1d(g("im_multiples"))),
                       float(g("im_dc_gain")))
    name = g("name")
    return Controller(
        name=name.decode() if isinstance(name, bytes) else str(name), internal_model=im,
        dt_s=float(g("dt")), omega_grid=np.atleast_1d(g("omega_grid")).astype(float),
        K_x=np.atleast_2d(g("K_x")), K_im=np.atleast_2d(g("K_im")), L=np.asarray(g("L")),
        Phi=np.asarray(g("Phi")), Gamma=np.asarray(g("Gamma")), C=np.asarray(g("C")),
        design_model=str(g("design_model")))


def analyse(ctrl: Controller, Phi_p, Gamma_p, C_p, f_hz) -> dict:
    """Closed-loop eigenvalues, margins and ``|F1|`` at every grid speed on a linear plant.

    Returns a dict of arrays: ``eigenvalues`` (G, n), ``spectral_radius`` (G,),
    ``gain_margin_db``, ``phase_margin_deg``, ``peak_f1``, ``peak_f1_hz`` (G,), ``F1`` (G, F).

    Raises
    ------
    DesignError
        If the sampled-data loop is not stable at some grid speed.
    """
    out: dict[str, list] = {k: [] for k in ("eigenvalues", "spectral_radius", "gain_margin_db",
                                            "gain_margin_hz", "phase_margin_deg",
                                            "phase_margin_hz", "peak_f1", "peak_f1_hz", "F1")}
    for w in ctrl.omega_grid:
        ev = closed_loop_eigenvalues(ctrl, w, Phi_p, Gamma_p, C_p)
        rho = float(np.max(np.abs(ev)))
        if not rho < 1.0:
            raise DesignError(f"{ctrl.name}: sampled-data closed loop unstable at "
                              f"{w / (2 * np.pi):.3f} Hz (spectral radius {rho:.9f})")
        with np.errstate(divide="ignore"):
            L = loop_response(ctrl, w, Phi_p, Gamma_p, C_p, f_hz)
            mg = margins(f_hz, L)
        out["eigenvalues"].append(ev[np.argsort(-np.abs(ev))])
        out["spectral_radius"].append(rho)
        for k in ("gain_margin_db", "gain_margin_hz", "phase_margin_deg", "phase_margin_hz",
                  "peak_f1", "peak_f1_hz"):
            out[k].append(getattr(mg, k))
        out["F1"].append(1.0 / (1.0 + L))
    return {k: np.array(v) for k, v in out.items()}


def analyse_repetitive(rc, Phi_p, Gamma_p, C_p, f_hz) -> dict:
    """:func:`analyse` for the robust RC (4.27) (time invariant: one "grid speed"), plus the
    small-gain index ``max |Q (1 - K_r M G)|`` on the plant ``(Phi_p, Gamma_p, C_p)``.

    The eigenvalues are those of the RC's ``L + m + n_M``-state realization in the sampled-data
    loop.  Returns the keys of :func:`analyse` (leading axis of length 1) and
    ``small_gain_index``.

    Raises
    ------
    DesignError
        If the small-gain index is not below 1 (stability not shown) or the loop is unstable.
    """
    z = np.exp(2j * np.pi * np.asarray(f_hz, float) * rc.dt_s)
    g_true = siso_response(Phi_p, Gamma_p, C_p, z)
    sgi = rc.small_gain_index(f_hz, g_true)
    if not sgi < 1:
        raise DesignError(f"repetitive: small-gain index {sgi:.4g} >= 1 on the plant's "
                          "linearization: stability not shown")
    ev = closed_loop_eigenvalues(rc, None, Phi_p, Gamma_p, C_p)
    rho = float(np.max(np.abs(ev)))
    if not rho < 1.0:
        raise DesignError(f"repetitive: sampled-data closed loop unstable (spectral "
                          f"radius {rho:.9f}) although the small-gain index is {sgi:.4g}")
    with np.errstate(divide="ignore"):
        L = rc.frequency_response(f_hz) * g_true
        mg = margins(f_hz, L)
    out = {"small_gain_index": sgi, "eigenvalues": ev[np.argsort(-np.abs(ev))][None, :],
           "spectral_radius": np.array([rho]), "F1": (1 / (1 + L))[None, :]}
    for k in ("gain_margin_db", "gain_margin_hz", "phase_margin_deg", "phase_margin_hz",
              "peak_f1", "peak_f1_hz"):
        out[k] = np.array([getattr(mg, k)])
    return out
