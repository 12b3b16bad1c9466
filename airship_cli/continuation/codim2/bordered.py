"""Bordered systems of the minimally augmented fold and Hopf systems (Govaerts).

Fold: [[F_u, b], [cᵀ, 0]] [v; g] = [0; 1] and the transposed system for w; g vanishes exactly
where F_u is singular, v and w are then its right and left null vectors, and
∂g/∂z = −wᵀ (∂F_u/∂z) v.

Hopf (MATCONT's bialternate-free system): M = [[A² + κ I, B], [Cᵀ, 0]] with n×2 borders,
M [V; G] = [0; I₂] and Mᵀ [W; H] = [0; I₂]; the 2×2 G vanishes exactly where A² + κI has rank
n − 2, i.e. where A has eigenvalues ±i√κ (κ > 0: a Hopf pair; κ < 0: a neutral saddle ±√−κ).
∂g_ij/∂z = −w_iᵀ (A_z A + A A_z) v_j and ∂g_ij/∂κ = −w_iᵀ v_j.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
from scipy.linalg import lapack

_dgetrf, _dgetrs = lapack.dgetrf, lapack.dgetrs


@dataclass
class FoldSolution:
    v: np.ndarray
    w: np.ndarray
    g: float


@dataclass
class HopfSolution:
    V: np.ndarray  # (n, 2)
    W: np.ndarray  # (n, 2)
    G: np.ndarray  # (2, 2)
    A2: np.ndarray  # A² + κ I


def fold_solve(Fu: np.ndarray, b: np.ndarray, c: np.ndarray) -> FoldSolution:
    N = Fu.shape[0]
    M = np.zeros((N + 1, N + 1))
    M[:N, :N], M[:N, N], M[N, :N] = Fu, b, c
    lu, piv = _factor(M)
    rhs = np.zeros(N + 1)
    rhs[N] = 1.0
    x = _dgetrs(lu, piv, rhs)[0]
    y = _dgetrs(lu, piv, rhs, trans=1)[0]
    return FoldSolution(x[:N], y[:N], float(x[N]))


def hopf_solve(A: np.ndarray, kappa: float, B: np.ndarray, C: np.ndarray) -> HopfSolution:
    n = A.shape[0]
    A2 = np.einsum("ij,jk->ik", A, A)  # not BLAS: threaded gemm on an 8×8 costs ms under load
    A2.flat[::n + 1] += kappa
    M = np.zeros((n + 2, n + 2))
    M[:n, :n], M[:n, n:], M[n:, :n] = A2, B, C.T
    lu, piv = _factor(M)
    e = _units(n + 2)
    # one right-hand side at a time: a multi-column solve goes through threaded BLAS-3
    x = np.empty((n + 2, 2))
    y = np.empty((n, 2))
    for k in range(2):
        x[:, k] = _dgetrs(lu, piv, e[n + k])[0]
        y[:, k] = _dgetrs(lu, piv, e[n + k], trans=1)[0][:n]
    return HopfSolution(x[:n], y, x[n:], A2)


@cache
def _units(m: int) -> np.ndarray:
    """The unit vectors of length m (rows of the identity), read-only."""
    e = np.eye(m)
    e.flags.writeable = False
    return e


def _factor(M: np.ndarray):
    """LU factors by LAPACK directly (scipy's wrappers cost milliseconds on small systems when
    BLAS threads contend); a singular bordered matrix raises LinAlgError."""
    lu, piv, info = _dgetrf(M)
    if info > 0:
        raise np.linalg.LinAlgError("singular bordered matrix")
    return lu, piv


def fold_borders(Fu: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(b, c): the left and right singular vectors of the smallest singular value of F_u."""
    U, _, Vt = np.linalg.svd(Fu)
    return U[:, -1].copy(), Vt[-1].copy()


def hopf_borders(A: np.ndarray, kappa: float) -> tuple[np.ndarray, np.ndarray]:
    """(B, C): the left and right singular vectors of the two smallest singular values of A² + κI."""
    U, _, Vt = np.linalg.svd(A @ A + kappa * np.eye(A.shape[0]))
    return U[:, -2:].copy(), Vt[-2:].T.copy()


def orthonormal(V: np.ndarray) -> np.ndarray:
    """An orthonormal basis of the columns of V (n×2), keeping their orientation (QR with a
    positive diagonal)."""
    Q, R = np.linalg.qr(V)
    return Q * np.sign(np.where(np.diag(R) == 0.0, 1.0, np.diag(R)))
