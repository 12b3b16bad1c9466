"""Small pure helpers: eigenvalues, stability counts and the test functions of special points.

Test functions (each changes sign at its special point):

- fold (LP): the λ component of the oriented unit tangent;
- branch point (BP): the determinant of the augmented Jacobian [F_u F_λ; tᵀ], whose sign we get
  from its LU factors;
- Hopf (H): the bialternate-product determinant of A = ∂f/∂x, det(A ⊙ I) = ∏_{i<j} (μ_i + μ_j),
  whose sign we get from the eigenvalues. It also vanishes at a neutral saddle (real μ, −μ), and
  two pairs crossing in one step leave its sign (and, in opposite directions, the unstable count)
  unchanged, so Hopf points are detected by matching the complex eigenvalues of the two points
  one to one and keeping the pairs whose real part changed sign (:func:`pair_crossings`).

A real part exactly 0 counts as stable everywhere (as in the unstable count), so that a Hopf
pair sitting exactly on the imaginary axis at a stored point is reported once.
"""

from __future__ import annotations

import math

import numpy as np

from ..kernels.lapack import lapack  # scipy.linalg.lapack's routines, without importing scipy.linalg

_dgeev = lapack.dgeev
_count_nonzero = np.count_nonzero
_isfinite = np.isfinite


def eigen_sorted(a: np.ndarray, finite: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Real and imaginary parts of the eigenvalues of ``a``, by descending real part.

    A complex pair keeps LAPACK's order, +ω before −ω (the sort is stable and the pair's real
    parts are identical). ``finite``: the caller has checked that ``a`` is finite.
    """
    if not finite and not _isfinite(a).all():  # LAPACK would print "DGEBAL parameter number 3 had an illegal value"
        raise np.linalg.LinAlgError("eigenvalue computation failed: the Jacobian has NaN or inf entries")
    wr, wi, _, _, info = _dgeev(a, compute_vl=0, compute_vr=0)
    if info != 0:
        raise np.linalg.LinAlgError(f"eigenvalue computation failed (dgeev info={info})")
    order = (-wr).argsort(kind="stable")
    return wr[order], wi[order]


def eigenvalues(a: np.ndarray) -> np.ndarray:
    """Eigenvalues of ``a`` as a complex array, by descending real part."""
    wr, wi = eigen_sorted(a)
    return wr + 1j * wi


def count_unstable(wr: np.ndarray) -> int:
    """Number of eigenvalues with a positive real part."""
    return int(np.count_nonzero(wr > 0.0))


def hopf_signature(wr: np.ndarray, wi: np.ndarray) -> tuple[int, int]:
    """(sign of the bialternate-product determinant, number of unstable complex eigenvalues).

    For conjugate pairs α ± iω the factor is 2α; factors mixing two pairs or a pair and a real
    eigenvalue are squared moduli (positive); pairs of real eigenvalues give r_i + r_j. A pair
    with α = 0 counts as stable (a negative factor), as in :func:`count_unstable`.
    """
    upper = wr[wi > 0.0]
    n_up = upper.size
    n_complex_unstable = 2 * np.count_nonzero(upper > 0.0)
    negative = n_up - n_complex_unstable // 2
    if 2 * n_up < wr.size:
        real = wr[wi == 0.0]
        sums = real[:, None] + real
        negative += (np.count_nonzero(sums < 0.0) - np.count_nonzero(real < 0.0)) // 2
    return (-1 if negative % 2 else 1), int(n_complex_unstable)


def upper_eigenvalues(eig: np.ndarray) -> list[complex]:
    """The eigenvalues with ω > 0 (one of each complex pair), as Python complex, in their order."""
    return [z for z in eig.tolist() if z.imag > 0.0]


def match_nearest(a: list[complex], b: list[complex]) -> list[tuple[int, int]]:
    """One-to-one pairs (j, k) of a[j] and b[k], greedy on distance: the closest pair first, then
    the closest of the others, and so on; what is left over on the longer side is unmatched.

    When every b[k] has a different nearest a[j], that is the greedy matching (the closest pair
    overall is mutually nearest, and removing it changes no other nearest), found in O(mn).
    """
    dist = [[abs(zb - za) for za in a] for zb in b]
    nearest = [row.index(min(row)) for row in dist]
    if len(set(nearest)) == len(nearest):
        return [(j, k) for k, j in enumerate(nearest)]
    order = sorted((d, j, k) for k, row in enumerate(dist) for j, d in enumerate(row))
    used_a, used_b, out = set(), set(), []
    for _, j, k in order:
        if j not in used_a and k not in used_b:
            used_a.add(j)
            used_b.add(k)
            out.append((j, k))
    return out


def pair_crossings(up_a: list[complex], up_b: list[complex]) -> list[tuple[complex, complex]]:
    """Complex pairs that crossed the imaginary axis between two points, as (μ_a, μ_b).

    ``up_a`` and ``up_b`` are the eigenvalues with ω > 0 at the two points, matched one to one by
    :func:`match_nearest`; the matched pairs whose real parts lie on different sides of zero
    (zero counts as stable) are returned. A pair without a partner (a real pair turned complex
    in the step) is not a crossing.
    """
    if not up_a or not up_b:
        return []
    return [(up_a[j], up_b[k]) for j, k in match_nearest(up_a, up_b)
            if (up_a[j].real > 0.0) != (up_b[k].real > 0.0)]


def hopf_crossings(wr_a, wi_a, wr_b, wi_b) -> list[tuple[complex, complex]]:
    """:func:`pair_crossings` from the real and imaginary parts of the eigenvalues."""
    return pair_crossings(upper_eigenvalues(wr_a + 1j * wi_a), upper_eigenvalues(wr_b + 1j * wi_b))


UnstableSpectrum = tuple[list[complex], list[float]]
"""The eigenvalues with ω > 0 and a positive real part at a point, by descending real part, and
for each, half the smallest gap between its real part and those of its neighbours among all the
eigenvalues with ω > 0 (a lower bound of half its distance to any other of them)."""


def unstable_spectrum(eig: np.ndarray, n_unstable: int) -> UnstableSpectrum:
    """:data:`UnstableSpectrum` of eigenvalues sorted by descending real part (:func:`eigen_sorted`),
    of which the first ``n_unstable`` have a positive real part. (Kept lean, with shortcuts for a
    single unstable pair: it runs at every point of a branch with unstable eigenvalues.)"""
    values = eig.tolist()
    if n_unstable == 2 and values[0].imag > 0.0:
        unstable = [values[0]]
    else:
        unstable = [z for z in values[:n_unstable] if z.imag > 0.0]
        if not unstable:
            return unstable, []
    below = -math.inf  # real part of the first stable eigenvalue with ω > 0
    if n_unstable < len(values) and values[n_unstable].imag > 0.0:
        below = values[n_unstable].real
    else:
        for z in values[n_unstable:]:
            if z.imag > 0.0:
                below = z.real
                break
    if len(unstable) == 1:
        return unstable, [0.5 * (unstable[0].real - below)]
    half, gap_above = [], math.inf
    for k, z in enumerate(unstable):
        gap = z.real - (unstable[k + 1].real if k + 1 < len(unstable) else below)
        half.append(0.5 * (gap if gap < gap_above else gap_above))
        gap_above = gap
    return unstable, half


def unstable_pairs_kept(a: UnstableSpectrum, b: UnstableSpectrum) -> bool:
    """True when :func:`pair_crossings` of the two points is provably empty, from their unstable
    complex eigenvalues alone (O(k) where the matching is O(m²)).

    It is when both points have as many, and each a[k] is closer to b[k] than the half gaps of
    both: then a[k] and b[k] are each other's strictly nearest, every other distance from either
    of them is longer, and the greedy matching pairs them. No unstable eigenvalue is then left
    for a stable one (the others are stable at both points), so no pair crossed.
    """
    (ua, ha), (ub, hb) = a, b
    if len(ua) != len(ub):
        return False
    if len(ua) == 1:  # the usual case, without the loop
        g, h = ha[0], hb[0]
        return abs(ua[0] - ub[0]) < (g if g < h else h)
    for x, y, g, h in zip(ua, ub, ha, hb, strict=True):
        if not abs(x - y) < (g if g < h else h):
            return False
    return True


def tracked_real_part(wr: np.ndarray, wi: np.ndarray, reference: complex) -> tuple[float, complex]:
    """Real part of the eigenvalue with ω > 0 nearest to ``reference`` (and that eigenvalue)."""
    idx = np.flatnonzero(wi > 0.0)
    if idx.size == 0:
        # the pair has become real: continue with the eigenvalue nearest to it
        idx = np.arange(wr.size)
    mu = wr[idx] + 1j * wi[idx]
    k = int(np.argmin(np.abs(mu - reference)))
    return float(mu[k].real), complex(mu[k])


def lu_det_sign(lu: np.ndarray, piv: np.ndarray, arange: np.ndarray) -> int:
    """Sign of det from ``dgetrf`` factors (0-based pivots)."""
    # no zero pivots: factor_bordered returns None for singular matrices. The parity of
    # #(negative pivots) + #(row swaps) is that of #(i where exactly one of the two holds).
    negative = _count_nonzero((lu.diagonal() < 0.0) != (piv != arange))
    return -1 if negative % 2 else 1


def lu_log_abs_det(lu: np.ndarray) -> float:
    d = np.abs(lu.diagonal())
    with np.errstate(divide="ignore"):
        return float(np.sum(np.log(d)))


def changed_sign(a: float, b: float) -> bool:
    """True when a and b lie on different sides of zero (zero counts as positive, so that a test
    function vanishing exactly at a point is reported once)."""
    return (a < 0.0) != (b < 0.0)


def curvature(t_new: np.ndarray, t_old: np.ndarray, h: float) -> np.ndarray:
    """Change of the unit tangent per unit step, made orthogonal to ``t_new`` so that the
    second-order predictor stays on the corrector's hyperplane."""
    k = (t_new - t_old) / h
    return k - float(k @ t_new) * t_new


def turn_curvature(t_new: np.ndarray, t_old: np.ndarray, cos_turn: float, h: float) -> np.ndarray:
    """:func:`curvature` when cos_turn = t_oldᵀt_new is known (unit tangents): with
    k = (t_new − t_old)/h, k − (kᵀt_new)·t_new = (cos_turn·t_new − t_old)/h."""
    k = (cos_turn / h) * t_new
    k -= t_old * (1.0 / h)
    return k


def extrapolated_curvature(k: np.ndarray, k_prev: np.ndarray, t: np.ndarray, h: float,
                           h_prev: float) -> np.ndarray:
    """Predictor curvature for a next step of about ``h``, from the turn rates of the last two
    steps (``k`` over the step h that ended at the point, ``k_prev`` over the step h_prev before).

    Each turn rate is the curvature d²X/ds² at the middle of its step, so their difference over
    the distance (h + h_prev)/2 between the middles estimates κ' = d³X/ds³. The curvature at the
    point is k + (h/2)·κ', and the cubic term h³/6·κ' of the next step adds (h/3)·κ' to the
    h²/2 factor: k + (5/6)·h·κ'. Orthogonal to ``t`` (the predictor stays on the hyperplane).
    """
    d = k - k_prev
    d -= float(d @ t) * t
    d *= (5.0 / 3.0) * h / (h + h_prev)
    d += k
    return d
