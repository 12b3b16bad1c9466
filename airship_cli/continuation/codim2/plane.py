"""The first Lyapunov coefficient on a Hopf curve from what its Jacobian already computes.

On the curve the columns of V (the bordered solution of :mod:`.bordered`) span the real invariant
plane of the critical pair: A V = V R. The Jacobian of the minimally augmented system
differentiates A along v_j and A v_j (:meth:`.augmented.AugmentedSystem.jacobian_derivatives`),
two vectors spanning that plane, so B(q, ·) for q in the plane is a combination of those
derivatives; C(q, q, q̄) = (C_aa + C_bb) q (q = a + ib, C_aa y = C(a, a, y)) needs second
differences along a and b of the products A(X ± δ·) q, eight Jacobian-vector products in one call
(:meth:`.augmented.AugmentedSystem.second_derivative_product`). The critical
eigenvectors q, p come from the 2×2 restrictions of A and Aᵀ to the planes of V and W
(:func:`plane_eigenvectors`) instead of a separate eigen-solve. Second differences need Jacobians
exact to rounding (analytic or complex-step); with difference Jacobians l1 stays with
:func:`~airship_cli.continuation.normal_form.first_lyapunov`.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.linalg import lapack

_dgesv, _zgesv = lapack.dgesv, lapack.zgesv


def _solve(M: np.ndarray, b: np.ndarray) -> np.ndarray:
    """M⁻¹b by LAPACK directly (numpy's solve costs more than the solve on these sizes)."""
    gesv = _zgesv if np.iscomplexobj(M) else _dgesv
    _, _, x, info = gesv(M, b)
    if info != 0:
        raise np.linalg.LinAlgError("singular matrix")
    return x


def solve2(G: np.ndarray, R: np.ndarray) -> np.ndarray:
    """G⁻¹R for a 2×2 G (Cramer's rule; G is a Gram matrix of two independent vectors)."""
    (g00, g01), (g10, g11) = G.tolist()
    det = g00 * g11 - g01 * g10
    if not abs(det) > 0.0:
        raise np.linalg.LinAlgError("degenerate plane")
    return np.array([[g11, -g01], [-g10, g00]]) @ R / det


def _restriction(V: np.ndarray, AV: np.ndarray) -> tuple[float, float, float, float]:
    """The entries r00, r01, r10, r11 of R = (VᵀV)⁻¹VᵀAV (Cramer's rule on Python floats)."""
    (g00, g01), (g10, g11) = (V.T @ V).tolist()
    (h00, h01), (h10, h11) = (V.T @ AV).tolist()
    det = g00 * g11 - g01 * g10
    if not abs(det) > 0.0:
        raise np.linalg.LinAlgError("degenerate plane")
    return ((g11 * h00 - g01 * h10) / det, (g11 * h01 - g01 * h11) / det,
            (g00 * h10 - g10 * h00) / det, (g00 * h11 - g10 * h01) / det)


def _eigenvector_in_plane(V: np.ndarray, AV: np.ndarray, conjugate: bool):
    """(μ, x): the eigenvalue with Im μ > 0 (its conjugate with ``conjugate``) of the 2×2
    restriction R = (VᵀV)⁻¹VᵀAV and x = V c, R c = μ c; None when R has real eigenvalues."""
    r00, r01, r10, r11 = _restriction(V, AV)
    half = 0.5 * (r00 + r11)
    disc = r00 * r11 - r01 * r10 - half * half
    if not disc > 0.0:
        return None
    mu = complex(half, -math.sqrt(disc) if conjugate else math.sqrt(disc))
    c1, c2 = (r01, mu - r00), (mu - r11, r10)  # the better conditioned null vector of R − μI
    c = c1 if abs(c1[0]) + abs(c1[1]) >= abs(c2[0]) + abs(c2[1]) else c2
    return mu, V[:, 0] * c[0] + V[:, 1] * c[1]


def plane_eigenvectors(A: np.ndarray, V: np.ndarray, W: np.ndarray, AV: np.ndarray | None = None,
                       ATW: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray] | None:
    """(q, p) with A q = iω q, Aᵀ p = −iω p, ⟨q, q⟩ = 1, p̄ᵀq = 1 and aᵀb = 0 for q = a + ib,
    from the invariant planes spanned by V (of A) and W (of Aᵀ) (``AV`` = A V and ``ATW`` = AᵀW
    where known); None when the restriction of A has no complex pair there (off the Hopf set, a
    neutral saddle)."""
    right = _eigenvector_in_plane(V, A @ V if AV is None else AV, False)
    left = _eigenvector_in_plane(W, A.T @ W if ATW is None else ATW, True)
    if right is None or left is None:
        return None
    q, p = right[1], left[1]
    qq = complex(q @ q)  # the phase that makes Re q ⊥ Im q: qᵀq real
    if qq != 0.0:
        q = q * (abs(qq) / qq) ** 0.5
    q = q / math.sqrt(float(np.vdot(q, q).real))
    return q, p / complex(np.vdot(p, q)).conjugate()


def first_lyapunov_in_plane(A: np.ndarray, omega: float, q: np.ndarray, p: np.ndarray, E: np.ndarray,
                            DE: tuple[np.ndarray, np.ndarray], c_qqqbar: np.ndarray) -> float:
    """Kuznetsov's l1 (as :func:`~airship_cli.continuation.normal_form.first_lyapunov`) from
    derivatives of the state block: ``DE[k]`` along the column k of E (two vectors spanning the
    plane of q), so that with q = E c, B(q, y) = (c₀ DE₀ + c₁ DE₁) y; and ``c_qqqbar`` =
    C(q, q, q̄) = (C_aa + C_bb) q (a = Re q, b = Im q, C_aa y = C(a, a, y))."""
    n = A.shape[0]
    c = solve2(E.T @ E, E.T @ q)
    Bq = c[0] * DE[0] + c[1] * DE[1]           # y ↦ B(q, y)
    b_qq = Bq @ q
    b_qqbar = (Bq @ np.conj(q)).real             # B(q, q̄) is real
    h11 = _solve(A, b_qqbar)
    shifted = -A.astype(complex)
    shifted.flat[::n + 1] += 2j * omega
    h20 = _solve(shifted, b_qq)
    pc = np.conj(p)
    pB = pc @ Bq                                 # p̄ᵀB(q, ·), and p̄ᵀB(q̄, ·) = conj(pᵀB(q, ·))
    value = pc @ c_qqqbar - 2.0 * (pB @ h11) + np.conj(p @ Bq) @ h20
    return float(value.real / (2.0 * omega))
