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
from types import SimpleNamespace

import numpy as np
from scipy.linalg import lapack

_dgetrf, _dgetrs = lapack.dgetrf, lapack.dgetrs


@dataclass
class FoldSolution:
    v: np.ndarray
    w: np.ndarray
    g: float


class HopfSolution:
    """V (n, 2) and G (2, 2) of M [V; G] = [0; I₂], W (n, 2) of Mᵀ [W; H] = [0; I₂] and
    ``a2_max`` = max |A² + κI|: views of the packed ``VW`` of :func:`.dense.hopf_bordered`."""

    __slots__ = ("V", "W", "G", "a2_max", "VW", "n")

    def __init__(self, VW: np.ndarray, n: int) -> None:
        self.VW, self.n = VW, n
        self.V, self.W, self.G, self.a2_max = VW[:n, :2], VW[:n, 2:4], VW[n:, :2], float(VW[n, 2])

    def orthonormal_borders(self) -> tuple[np.ndarray, np.ndarray]:
        """(:func:`orthonormal` of W, of V): the next borders B, C."""
        VW, n = self.VW, self.n
        if VW[n + 1, 3] != 0.0:
            return orthonormal(self.W), orthonormal(self.V)
        return VW[:n, 4:6].copy(), VW[:n, 6:8].copy()


def fold_solve(Fu: np.ndarray, b: np.ndarray, c: np.ndarray) -> FoldSolution:
    """v, w and g of the bordered F_u by one compiled call (:func:`.dense.fold_bordered`: LU with
    partial pivoting, LAPACK's numbers to rounding); LinAlgError where singular."""
    N = Fu.shape[0]
    out = np.empty((N + 2, 2))
    (_DENSE or _dense()).fold_bordered(Fu, b, c, out)
    if out[N + 1, 0] != 0.0:
        raise np.linalg.LinAlgError("singular bordered matrix")
    return FoldSolution(out[:N, 0], out[:N, 1], float(out[N, 0]))


def hopf_solve(A: np.ndarray, kappa: float, B: np.ndarray, C: np.ndarray) -> HopfSolution:
    """V, G and W of the bordered A² + κI by one compiled call (LU with partial pivoting: LAPACK's
    numbers to rounding, without tens of small numpy and LAPACK calls); LinAlgError where singular."""
    n = A.shape[0]
    VW = np.empty((n + 2, 8))
    (_DENSE or _dense()).hopf_bordered(A, float(kappa), B, C, VW)
    if VW[n + 1, 2] != 0.0:
        raise np.linalg.LinAlgError("singular bordered matrix")
    return HopfSolution(VW, n)


_DENSE = None
_KERNELS = ("hopf_bordered", "derivative_points", "hopf_rows", "critical_pair", "first_lyapunov_plane",
            "lyapunov_points_first", "lyapunov_points_second", "lyapunov_from_points", "fold_bordered",
            "difference_columns", "difference_jacobians", "directional_points", "directional_from")


def _dense():
    """The kernels of :mod:`.dense` (imported with the first curve: compiled or loaded then) as their
    compiled variants themselves, without the check of the arrays' types (``loader.exact``): the
    callers build every argument as float64 or complex128 arrays, and the arrays that compiled kernels
    return carry float64 dtypes that are not numpy's own object, which would send each call through
    the loader's slow table lookup (~5 µs)."""
    global _DENSE
    if _DENSE is None:
        from ...kernels.loader import exact
        from . import dense, differences

        _DENSE = SimpleNamespace(**{name: exact(getattr(dense, name, None) or getattr(differences, name))
                                    for name in _KERNELS})
    return _DENSE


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
