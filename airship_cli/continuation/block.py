"""Block steps: several consecutive points predicted and corrected together.

Python overhead per point dominates on small systems, so for batched models the engine predicts
K points at once, X_j = X_k + s_j t_k + ½ s_j² κ_k with s_j = j·h, on the hyperplanes
t_kᵀ(X − X_k) = s_j, and corrects them with one chord iteration on all columns (one batched
residual call and one multi-right-hand-side solve per iteration). Tangents, determinant signs and
eigenvalues of the accepted points are then computed with stacked LAPACK calls. The accepted
points are the longest converged prefix whose successive tangents turn less than
``max_turn_angle``; when nothing is accepted the engine falls back to a single step.
"""

from __future__ import annotations

import numpy as np

from ..kernels.lapack import lapack  # scipy.linalg.lapack's routines, without importing scipy.linalg
from .locate import Locator, PointRecord
from .newton import SAFETY, factor_bordered
from .problem import Evaluator
from .settings import ContinuationSettings
from .testfunctions import curvature

_dgetrs = lapack.dgetrs


def _correct_block(ev: Evaluator, prev: PointRecord, h: float, K: int, st: ContinuationSettings,
                   factors):
    """Chord iteration on K columns; returns the X columns of the converged prefix and the number
    of iterations the first column needed (comparable with a single step, for step control)."""
    N = ev.N
    X0, t0 = prev.X, prev.t
    S = h * np.arange(1.0, K + 1.0)
    Xs = X0[:, None] + t0[:, None] * S
    if prev.curvature is not None:
        Xs += (0.5 * prev.curvature)[:, None] * (S * S)
    cs = float(t0 @ X0) + S
    w = ev.weights(X0)[:, None]
    G = np.empty((N + 1, K))
    tol = st.newton_tol
    last = None
    lu, piv = factors
    m = 0
    first = st.newton_max_iter  # iterations the first column needed (drives the step size)
    for it in range(1, st.newton_max_iter + 1):
        G[:N] = ev.f_batch(Xs)
        with np.errstate(invalid="ignore", over="ignore"):
            G[N] = t0 @ Xs - cs
            D, _ = _dgetrs(lu, piv, G)
            # the factors' last row may be an older tangent: make the solve exact in the
            # hyperplane rows with the multiple of the null vector t0 that meets them
            D += t0[:, None] * (G[N] - t0 @ D)
        Xs -= D
        Dw = D * w
        nrm = np.sqrt(np.einsum("ij,ij->j", Dw, Dw))
        bad = ~np.isfinite(nrm)
        # judged afresh at every iteration: a column that looked converged and then stalls
        # (the chord matrix is poor far along the block, e.g. near a fold) is not accepted
        if last is None:
            converged = nrm <= tol
            theta = None
        else:
            with np.errstate(divide="ignore", invalid="ignore"):
                # a column's own rate can look better than it is: use the worst rate so far
                # among it and the columns before it (later columns are harder)
                theta = np.maximum.accumulate(np.nan_to_num(nrm / last, nan=np.inf))
                estimate_ok = (theta < 1.0) & (theta * nrm <= SAFETY * tol * (1.0 - theta))
            converged = (nrm <= tol) | estimate_ok
        converged &= ~bad
        if converged[0]:
            first = min(first, it)
        m = K if converged.all() else int(np.argmin(converged))
        if m == K:
            break
        if bad[m] or (theta is not None and theta[m] >= 1.0):
            break  # the first unconverged column diverges: keep the converged prefix
        last = nrm
    ev.n_newton_iterations += it * K
    m = K if converged.all() else int(np.argmin(converged))
    return Xs[:, :m], first


def block_step(ev: Evaluator, loc: Locator, prev: PointRecord, h: float, K: int,
               st: ContinuationSettings, cos_max: float) -> tuple[list[PointRecord], int]:
    """Up to K new points after ``prev``, as analysed records (possibly none), and the number of
    chord iterations the first of them needed."""
    N, n = ev.N, ev.n
    factors = prev.factors  # any bordered LU at prev with null vector prev.t
    if factors is None:
        factors = prev.factors = factor_bordered(prev.J, prev.t)
        if factors is None:
            return [], 0
    Xc, it = _correct_block(ev, prev, h, K, st, factors)
    m = Xc.shape[1]
    if m == 0:
        return [], it
    Js = ev.jacobians(Xc)
    A = np.empty((m, N + 1, N + 1))
    A[:, :N] = Js
    A[:, N] = prev.t
    try:
        Z = np.linalg.solve(A, np.broadcast_to(loc.e_last, (m, N + 1))[..., None])[..., 0]
        signs = np.linalg.slogdet(A)[0]
    except np.linalg.LinAlgError:
        return [], it
    T = Z / np.sqrt(np.einsum("ij,ij->i", Z, Z))[:, None]
    cos = np.einsum("ij,ij->i", T, np.vstack([prev.t[None, :], T[:-1]]))
    ok = cos >= cos_max
    if not ok.all():
        m = int(np.argmin(ok))
        if m == 0:
            return [], it
    W = np.linalg.eigvals(Js[:m, :n, :n])
    order = np.argsort(-W.real, axis=1, kind="stable")
    W = np.take_along_axis(W, order, axis=1)
    WR, WI = np.ascontiguousarray(W.real), np.ascontiguousarray(np.imag(W))
    nus = np.count_nonzero(WR > 0.0, axis=1).tolist()
    bps = signs[:m].astype(int).tolist()
    records = []
    t_before = prev.t
    for j in range(m):
        X = Xc[:, j].copy()
        rec = loc.evaluate(PointRecord(X, T[j], Js[j], None, WR[j], WI[j], nus[j], h, it, det_sign=bps[j]))
        rec.curvature = rec.turn_rate = curvature(T[j], t_before, h)
        t_before = T[j]
        records.append(rec)
    last = records[-1]
    last.factors = factor_bordered(last.J, last.t)
    return records, it


def block_size_after(K: int, accepted: int, requested: int, limit: int) -> int:
    """Next block size: double after a full block, shrink to what was accepted otherwise."""
    if accepted >= requested:
        return min(2 * K, limit)
    return max(1, accepted)

