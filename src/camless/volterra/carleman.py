"""Carleman bilinearization (3.39)-(3.43) of a polynomial system (3.37)-(3.38).

The augmented state ``x_c = [z^(1); z^(2); ...; z^(N)]`` has dimension ``n + n^2 + ... + n^N``
(780 for n = 5, N = 4) and obeys the bilinear system ``dx_c/dt = A x_c + D x_c v + B v``,
``w = C x_c``.  Dense matrices: this is the literal reference, not the fast path.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from camless.volterra.taylor import PolynomialSystem

__all__ = ["CarlemanSystem", "carleman", "kronecker_sum"]


@dataclass(frozen=True)
class CarlemanSystem:
    """Bilinear system (3.42)-(3.43).

    Attributes
    ----------
    A, D : ndarray, shape (m, m)
    B : ndarray, shape (m,)
    C : ndarray, shape (m,)
    blocks : tuple of slice
        Rows of ``z^(j)`` in the augmented state, j = 1..N.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    blocks: tuple[slice, ...]

    @property
    def dim(self) -> int:
        return self.A.shape[0]


def kronecker_sum(M: np.ndarray, n: int, j: int) -> np.ndarray:
    """``sum_{i=0}^{j-1} I_n^(i) (x) M (x) I_n^(j-1-i)``, the operator of (3.40)/(3.41).

    ``M`` has shape ``(n, c)``; the result has shape ``(n^j, c n^(j-1))``.
    """
    M = np.atleast_2d(M)
    out = np.zeros((n**j, M.shape[1] * n ** (j - 1)))
    for i in range(j):
        out += np.kron(np.kron(np.eye(n**i), M), np.eye(n ** (j - 1 - i)))
    return out


def carleman(poly: PolynomialSystem, order: int | None = None) -> CarlemanSystem:
    """Carleman matrices A, B, C, D of (3.42)-(3.43) at truncation order N.

    ``A`` is block upper triangular with blocks ``A_{j,k}`` (3.40) at block position
    ``(j, j + k - 1)``; ``D`` has ``B_{j,0}`` (3.41) on its first block subdiagonal.
    """
    N = poly.order if order is None else order
    if not 1 <= N <= poly.order:
        raise ValueError(f"Carleman order must be in 1..{poly.order}, got {N}")
    n = poly.n
    sizes = [n**j for j in range(1, N + 1)]
    offsets = np.concatenate([[0], np.cumsum(sizes)])
    blocks = tuple(slice(int(offsets[j]), int(offsets[j + 1])) for j in range(N))
    m = int(offsets[-1])
    A = np.zeros((m, m))
    D = np.zeros((m, m))
    for j in range(1, N + 1):
        for k in range(1, N - j + 2):
            A[blocks[j - 1], blocks[j + k - 2]] = kronecker_sum(poly.A[k - 1], n, j)
        if j >= 2:
            D[blocks[j - 1], blocks[j - 2]] = kronecker_sum(poly.B[:, None], n, j)
    B = np.zeros(m)
    B[blocks[0]] = poly.B
    C = np.zeros(m)
    C[blocks[0]] = poly.C
    return CarlemanSystem(A=A, B=B, C=C, D=D, blocks=blocks)
