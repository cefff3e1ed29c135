"""The linear design model of the inner-loop-stabilized actuator (input ``u = r - x_peq``, output
``y = x_p - x_peq``, both in mm) on which the tracking controllers are designed.

Two sources (config ``control.design_model``):

- ``analytic``: the linearization A_1, B_0, C_1 of (3.31)-(3.36) (:mod:`camless.actuator.linear`),
  in scaled states (mm, 0.1 m/s, MPa, mm, 0.1 m/s);
- ``identified``: ``c_1 G(s)`` of the identified Wiener/Hammerstein model (3.48)-(3.51), whose
  first-order GFRF is ``H_1 = c_1 G`` for both structures, realized from its poles and zeros as a
  real modal (block-diagonal) state space -- no characteristic polynomial.

The design model is never the only plant a controller is judged on (see
:mod:`camless.control.closed_loop`).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

__all__ = ["DesignModel", "analytic_design_model", "identified_design_model", "resolvent",
           "siso_response", "zoh"]

#: scaled plant coordinates of the analytic model: mm, 0.1 m/s, MPa, mm, 0.1 m/s
STATE_SCALE = (1e-3, 0.1, 1e6, 1e-3, 0.1)


@dataclass(frozen=True)
class DesignModel:
    """Continuous ``x' = A x + B u``, ``y = C x`` (u, y in mm).

    Attributes
    ----------
    A, B, C : ndarray
    name : str
        ``"analytic"`` or ``"identified"``.
    source : str
        What it was made from (parameters / artifact hash).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    name: str
    source: str

    @property
    def n(self) -> int:
        return self.A.shape[0]

    @property
    def sha256(self) -> str:
        """Hash of the matrices (identity of the design model in each controller artifact)."""
        h = hashlib.sha256()
        for M in (self.A, self.B, self.C):
            h.update(np.ascontiguousarray(M, dtype=np.float64).tobytes())
        h.update(self.name.encode())
        return h.hexdigest()

    def frequency_response(self, f_hz) -> np.ndarray:
        """``C (j 2 pi f I - A)^-1 B`` [mm/mm]."""
        f = np.atleast_1d(np.asarray(f_hz, dtype=float))
        return siso_response(self.A, self.B, self.C, 2j * np.pi * f)

    def discrete(self, dt_s: float) -> tuple[np.ndarray, np.ndarray]:
        """Exact zero-order-hold ``Phi``, ``Gamma`` at sample time ``dt_s``."""
        return zoh(self.A, self.B, dt_s)


def resolvent(A: np.ndarray, B: np.ndarray, s: np.ndarray) -> np.ndarray:
    """``(s_i I - A)^-1 B`` at every point ``s_i`` (``s = j omega`` of a continuous model or
    ``z = e^{j omega dt}`` of a discrete one), shape ``(F, n, m)``."""
    s = np.asarray(s)
    return np.linalg.solve(s[:, None, None] * np.eye(A.shape[0]) - A,
                           np.broadcast_to(B, (s.size,) + B.shape))


def siso_response(A: np.ndarray, B: np.ndarray, C: np.ndarray, s: np.ndarray) -> np.ndarray:
    """``C (s_i I - A)^-1 B`` of a single-input single-output model, shape ``(F,)``."""
    return (C @ resolvent(A, B, s))[:, 0, 0]


def zoh(A: np.ndarray, B: np.ndarray, dt_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact zero-order hold ``expm([[A, B], [0, 0]] dt)`` -> ``Phi``, ``Gamma``."""
    n, m = A.shape[0], B.shape[1]
    M = np.zeros((n + m, n + m))
    M[:n, :n] = A
    M[:n, n:] = B
    E = expm(M * dt_s)
    return E[:n, :n], E[:n, n:]


def analytic_design_model(linear_model) -> DesignModel:
    """Design model from :func:`camless.actuator.linear.linearize` (SI), scaled to mm."""
    s = linear_model.scaled(STATE_SCALE, input_scale=1e-3, output_scale=1e-3)
    return DesignModel(A=np.array(s.A), B=np.array(s.B), C=np.array(s.C), name="analytic",
                       source="linearization A_1, B_0, C_1 of (3.31)-(3.36)")


def identified_design_model(zeros, poles, gain: float, source: str) -> DesignModel:
    """Design model ``gain * prod(s - z) / prod(s - p)`` (the identified ``c_1 G(s)``, monic
    numerator), realized in real modal form: one block per real pole or complex pair, then the
    zeros through the output row by solving the residues.

    Parameters
    ----------
    zeros, poles : array_like of complex
        Closed under conjugation; poles in the open left half-plane; ``len(zeros) <= len(poles)``.
    gain : float
        ``c_1`` (the numerator is monic).
    source : str
    """
    z = np.asarray(zeros, dtype=complex)
    p = np.asarray(poles, dtype=complex)
    if z.size > p.size:
        raise ValueError("identified model is improper (more zeros than poles)")
    if np.any(p.real >= 0):
        raise ValueError(f"identified model has poles outside the open left half-plane: {p}")
    if z.size == p.size:
        raise ValueError("identified model has a direct feedthrough; expected strictly proper")
    # residues r_i of the partial-fraction expansion (distinct poles)
    res = np.array([gain * np.prod(pi - z) / np.prod(np.delete(pi - p, i)) for i, pi in
                    enumerate(p)])
    blocks, Bs, Cs = [], [], []
    used = np.zeros(p.size, dtype=bool)
    for i, pi in enumerate(p):
        if used[i]:
            continue
        used[i] = True
        if abs(pi.imag) < 1e-9 * max(1.0, abs(pi)):
            blocks.append(np.array([[pi.real]]))
            Bs.append(np.array([[1.0]]))
            Cs.append(np.array([[res[i].real]]))
            continue
        j = int(np.argmin(np.abs(p - np.conj(pi)) + used * 1e300))
        used[j] = True
        a, b = pi.real, abs(pi.imag)
        r = res[i] if pi.imag > 0 else res[j]
        # r/(s-p) + conj(r)/(s-conj p) with p = a + jb: state [x1, x2], x' = [[a, b], [-b, a]] x
        # + [0, 1]^T u and y = c x with c = [ -2 Im r ... ] solved from the residue
        blocks.append(np.array([[a, b], [-b, a]]))
        Bs.append(np.array([[0.0], [1.0]]))
        # transfer of that block: [1, 0] -> b/((s-a)^2+b^2), [0, 1] -> (s-a)/((s-a)^2+b^2);
        # 2 Re(r/(s-p)) = (2 Re r (s-a) - 2 Im r b)/((s-a)^2 + b^2)
        Cs.append(np.array([[-2.0 * r.imag, 2.0 * r.real]]))
    n = sum(bk.shape[0] for bk in blocks)
    A = np.zeros((n, n))
    k = 0
    for bk in blocks:
        m = bk.shape[0]
        A[k:k + m, k:k + m] = bk
        k += m
    return DesignModel(A=A, B=np.vstack(Bs), C=np.hstack(Cs), name="identified", source=source)
