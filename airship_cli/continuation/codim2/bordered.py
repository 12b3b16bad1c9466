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

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import lapack

_dgetrf, _dgetrs, _dgetri = lapack.dgetrf, lapack.dgetrs, lapack.dgetri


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
    """V, G from the last two columns and W from the last two rows of M⁻¹ (one LU and one
    inversion of the (n+2)² matrix: fewer LAPACK calls than four solves, the same numbers to
    rounding)."""
    n = A.shape[0]
    A2 = np.einsum("ij,jk->ik", A, A)  # not BLAS: threaded gemm on an 8×8 costs ms under load
    A2.flat[::n + 1] += kappa
    M = np.empty((n + 2, n + 2))
    M[:n, :n], M[:n, n:], M[n:, :n], M[n:, n:] = A2, B, C.T, 0.0
    lu, piv = _factor(M)
    inv, info = _dgetri(lu, piv)
    if info != 0:
        raise np.linalg.LinAlgError("singular bordered matrix")
    return HopfSolution(inv[:n, n:], inv[n:, :n].T, inv[n:, n:], A2)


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
    """An orthonormal basis of the two columns of V (n×2), keeping their orientation: the Q of
    V = QR with a positive diagonal, by Gram–Schmidt with one reorthogonalisation (a few vector
    operations instead of a Householder QR; that one where a column is zero or they are dependent)."""
    a, b = V[:, 0], V[:, 1]
    na = math.sqrt(a.dot(a))
    if na > 0.0:
        q0 = a / na
        r = b - q0.dot(b) * q0
        r -= q0.dot(r) * q0  # twice is enough (Kahan): orthogonal to rounding however close a and b
        nr = math.sqrt(r.dot(r))
        if nr > 1e-12 * math.sqrt(b.dot(b)) and math.isfinite(nr):
            Q = np.empty((V.shape[0], 2))
            Q[:, 0] = q0
            Q[:, 1] = r / nr
            return Q
    Q, R = np.linalg.qr(V)
    return Q * np.sign(np.where(np.diag(R) == 0.0, 1.0, np.diag(R)))
