"""Compiled finite differences of F for the curves of models without an exact Jacobian (issue 15: a curve
point at most 3× a branch point): the central-difference Jacobians of :class:`.problem.TwoParameterEvaluator`
(the numbers of :meth:`~airship_cli.continuation.problem.Evaluator.jacobians`), the directional stencils of
:class:`.forms.MultilinearForms`, and the first Lyapunov coefficient by differences of F
(:func:`~airship_cli.continuation.normal_form.first_lyapunov`'s stencils, q and p from the bordered planes),
each built and reduced by kernel calls around the model's one batched call. The dense solves they need are
:mod:`.dense`'s."""

from __future__ import annotations

import numpy as np

from ...kernels.loader import kernel
from ...kernels.marks import jitable
from .dense import _second_order_solves


# -- l1 by differences of F (models without exact Jacobians): normal_form.first_lyapunov's stencils --
@jitable
def _size(X, scale, v, n):
    """max_i |v_i| / (|X_i| + scale_i) over the states, 1 for v = 0 (the scaling of the stencils)."""
    size = 0.0
    for i in range(n):
        size = max(size, abs(v[i]) / (abs(X[i]) + scale[i]))
    return 1.0 if size == 0.0 else size


@jitable
def _stencil_step(X, scale, v, n, delta):
    """(step, zero): ``delta`` over :func:`_size` of v, and whether v = 0 (step 1, form 0)."""
    size = 0.0
    for i in range(n):
        size = max(size, abs(v[i]) / (abs(X[i]) + scale[i]))
    if size == 0.0:
        return 1.0, True
    return delta / size, False


@jitable
def _fill(points, col, X, v, factor, n):
    """points[:, col] ← X + factor·v on the states."""
    for i in range(X.shape[0]):
        points[i, col] = X[i]
    for i in range(n):
        points[i, col] += factor * v[i]


@jitable
def _second_stencil(points, start, X, scale, V, n, delta, t, zero):
    """B(v, v) stencil of the columns of V (m of them) at ``start``: X, X + t v (m), X − t v (m)
    (:meth:`normal_form.Forms.second_stencil`); t, zero ← the steps."""
    m = V.shape[1]
    for k in range(m):
        t[k], zero[k] = _stencil_step(X, scale, V[:, k], n, delta)
    _fill(points, start, X, V[:, 0], 0.0, n)
    for k in range(m):
        _fill(points, start + 1 + k, X, V[:, k], t[k], n)
        _fill(points, start + 1 + m + k, X, V[:, k], -t[k], n)


@jitable
def _second_from(vals, start, m, t, zero, out):
    """out[:, k] ← B(v_k, v_k) from the values of :func:`_second_stencil`."""
    n = vals.shape[0]
    for k in range(m):
        for i in range(n):
            if zero[k]:
                out[i, k] = 0.0
            else:
                out[i, k] = (vals[i, start + 1 + k] + vals[i, start + 1 + m + k] - 2.0 * vals[i, start]) / (t[k] * t[k])


@jitable
def _bilinear_directions(X, scale, U, V, n, D, su, sv):
    """The directions [Un + Vn, Un − Vn] (D, 2m columns) of B(u, v) by polarisation of the normalised
    u/su, v/sv (:meth:`normal_form.Forms.bilinear_stencil`)."""
    m = U.shape[1]
    for k in range(m):
        su[k] = _size(X, scale, U[:, k], n)
        sv[k] = _size(X, scale, V[:, k], n)
        for i in range(n):
            a, b = U[i, k] / su[k], V[i, k] / sv[k]
            D[i, k] = a + b
            D[i, m + k] = a - b


@jitable
def _first_stage(X, qp, n):
    """(qa, qb, the third-derivative directions [qa, qb, qa + qb, qa − qb])."""
    qa = np.empty(n)
    qb = np.empty(n)
    for i in range(n):
        qa[i] = qp[0, i].real
        qb[i] = qp[0, i].imag
    T = np.empty((n, 4))
    for i in range(n):
        T[i, 0], T[i, 1], T[i, 2], T[i, 3] = qa[i], qb[i], qa[i] + qb[i], qa[i] - qb[i]
    return qa, qb, T


@kernel
def lyapunov_points_first(X, qp, scale, d2, d3, points):
    """``points`` (N + 2, 26): the stencils of B(qa, qa), B(qb, qb) (5), B(qa, qb) (5) and C(v, v, v)
    of v = qa, qb, qa ± qb (16) of :func:`~airship_cli.continuation.normal_form.first_lyapunov`."""
    n = qp.shape[1]
    qa, qb, T = _first_stage(X, qp, n)
    t = np.empty(4)
    zero = np.empty(4, dtype=np.bool_)
    S = np.empty((n, 2))
    S[:, 0], S[:, 1] = qa, qb
    _second_stencil(points, 0, X, scale, S, n, d2, t, zero)
    D = np.empty((n, 2))
    su, sv = np.empty(1), np.empty(1)
    _bilinear_directions(X, scale, S[:, :1], S[:, 1:], n, D, su, sv)
    _second_stencil(points, 5, X, scale, D, n, d2, t, zero)
    for k in range(4):
        t[k], zero[k] = _stencil_step(X, scale, T[:, k], n, d3)
        tv = np.empty(n)
        for i in range(n):
            tv[i] = T[i, k] * t[k]
        _fill(points, 10 + k, X, tv, 2.0, n)
        _fill(points, 14 + k, X, tv, 1.0, n)
        _fill(points, 18 + k, X, tv, -1.0, n)
        _fill(points, 22 + k, X, tv, -2.0, n)


@kernel
def lyapunov_points_second(X, qp, scale, d2, d3, A, omega, vals, work, points):
    """From the values ``vals`` (n, 26) at :func:`lyapunov_points_first`'s points: ``work`` (3, n) ←
    C(q, q, q̄), h11 = A⁻¹B(q, q̄), h20 = (2iωI − A)⁻¹B(q, q), and ``points`` (N + 2, 25) ← the stencil of
    the six B(u, v) of B(q, h11), B(q̄, h20). False where A or 2iωI − A is singular."""
    n = qp.shape[1]
    qa, qb, T = _first_stage(X, qp, n)
    t = np.empty(12)
    zero = np.empty(12, dtype=np.bool_)
    S = np.empty((n, 2))
    S[:, 0], S[:, 1] = qa, qb
    for k in range(2):
        t[k], zero[k] = _stencil_step(X, scale, S[:, k], n, d2)
    b2 = np.empty((n, 2))
    _second_from(vals, 0, 2, t, zero, b2)
    D = np.empty((n, 2))
    su, sv = np.empty(1), np.empty(1)
    _bilinear_directions(X, scale, S[:, :1], S[:, 1:], n, D, su, sv)
    for k in range(2):
        t[k], zero[k] = _stencil_step(X, scale, D[:, k], n, d2)
    bp = np.empty((n, 2))
    _second_from(vals, 5, 2, t, zero, bp)
    c3 = np.empty((n, 4))
    for k in range(4):
        t[k], zero[k] = _stencil_step(X, scale, T[:, k], n, d3)
        for i in range(n):
            c3[i, k] = 0.0 if zero[k] else (vals[i, 10 + k] - 2.0 * vals[i, 14 + k] + 2.0 * vals[i, 18 + k]
                                            - vals[i, 22 + k]) / (2.0 * t[k] ** 3)
    b_qqbar = np.empty(n)
    b_qq = np.empty(n, dtype=np.complex128)
    for i in range(n):
        b_ab = (bp[i, 0] - bp[i, 1]) * (su[0] * sv[0] / 4.0)
        c_aab = (c3[i, 2] - c3[i, 3] - 2.0 * c3[i, 1]) / 6.0
        c_abb = (c3[i, 2] + c3[i, 3] - 2.0 * c3[i, 0]) / 6.0
        b_qqbar[i] = b2[i, 0] + b2[i, 1]
        b_qq[i] = complex(b2[i, 0] - b2[i, 1], 2.0 * b_ab)
        work[0, i] = complex(c3[i, 0] + c_abb, c_aab + c3[i, 1])
    if not _second_order_solves(A, omega, b_qqbar, b_qq):
        return False
    for i in range(n):
        work[1, i] = b_qqbar[i]
        work[2, i] = b_qq[i]
    U, V = _second_pairs(qa, qb, work, n)
    D2 = np.empty((n, 12))
    su6, sv6 = np.empty(6), np.empty(6)
    _bilinear_directions(X, scale, U, V, n, D2, su6, sv6)
    _second_stencil(points, 0, X, scale, D2, n, d2, t, zero)
    return True


@jitable
def _second_pairs(qa, qb, work, n):
    """U = [qa, qb, qa, qb, qa, qb], V = [h11, h11, hc, hd, hd, hc] (h20 = hc + i hd)."""
    U = np.empty((n, 6))
    V = np.empty((n, 6))
    for i in range(n):
        h11, hc, hd = work[1, i].real, work[2, i].real, work[2, i].imag
        U[i, 0], U[i, 1], U[i, 2], U[i, 3], U[i, 4], U[i, 5] = qa[i], qb[i], qa[i], qb[i], qa[i], qb[i]
        V[i, 0], V[i, 1], V[i, 2], V[i, 3], V[i, 4], V[i, 5] = h11, h11, hc, hd, hd, hc
    return U, V


@kernel
def lyapunov_from_points(X, qp, scale, d2, omega, work, vals):
    """l1 from the values ``vals`` (n, 25) at the points of :func:`lyapunov_points_second`:
    Re[p̄ᵀC(q, q, q̄) − 2p̄ᵀB(q, h11) + p̄ᵀB(q̄, h20)] / (2ω)."""
    n = qp.shape[1]
    qa = np.empty(n)
    qb = np.empty(n)
    for i in range(n):
        qa[i] = qp[0, i].real
        qb[i] = qp[0, i].imag
    U, V = _second_pairs(qa, qb, work, n)
    D = np.empty((n, 12))
    su, sv = np.empty(6), np.empty(6)
    _bilinear_directions(X, scale, U, V, n, D, su, sv)
    t = np.empty(12)
    zero = np.empty(12, dtype=np.bool_)
    for k in range(12):
        t[k], zero[k] = _stencil_step(X, scale, D[:, k], n, d2)
    b2 = np.empty((n, 12))
    _second_from(vals, 0, 12, t, zero, b2)
    value = 0j
    for i in range(n):
        b = np.empty(6)
        for k in range(6):
            b[k] = (b2[i, k] - b2[i, 6 + k]) * (su[k] * sv[k] / 4.0)
        b_q_h11 = complex(b[0], b[1])
        b_qbar_h20 = complex(b[2] + b[3], b[4] - b[5])
        pc = qp[1, i].conjugate()
        value += pc * work[0, i] - 2.0 * pc * b_q_h11 + pc * b_qbar_h20
    return value.real / (2.0 * omega)


# -- finite differences of F (models without a Jacobian) ---------------------------------------------
@kernel
def difference_columns(Xs, scale, step, cols):
    """The central-difference columns of the Jacobians at the columns of ``Xs`` (m, k), steps
    h = step·(|X| + scale) (:meth:`~airship_cli.continuation.problem.Evaluator.jacobians`): ``cols``
    (m, k·2m) ← X + h_d e_d (d < m), X − h_d e_d, point after point; with k·(2m + 1) columns the k
    points themselves follow."""
    m, k = Xs.shape
    for j in range(k):
        for d in range(2 * m):
            c = j * 2 * m + d
            for i in range(m):
                cols[i, c] = Xs[i, j]
            x = Xs[d % m, j]
            h = step * (abs(x) + scale[d % m])
            cols[d % m, c] = x + h if d < m else x - h
    if cols.shape[1] > 2 * m * k:
        for j in range(k):
            for i in range(m):
                cols[i, 2 * m * k + j] = Xs[i, j]


@kernel
def difference_jacobians(values, Xs, scale, step, J):
    """``J`` (k, N, m) ← (F(X + h_d e_d) − F(X − h_d e_d)) / ((X + h_d) − (X − h_d)) from the ``values``
    (N, ≥ k·2m) at the columns of :func:`difference_columns`."""
    m, k = Xs.shape
    N = values.shape[0]
    for j in range(k):
        for d in range(m):
            x = Xs[d, j]
            h = step * (abs(x) + scale[d])
            width = (x + h) - (x - h)
            for i in range(N):
                J[j, i, d] = (values[i, j * 2 * m + d] - values[i, j * 2 * m + m + d]) / width


@kernel
def directional_points(X, D, scale, delta, offsets, cols, h):
    """The stencil columns of k-th derivatives of t ↦ F(u + t d) along the columns d of ``D`` (N, m)
    (:meth:`.forms.MultilinearForms.directional`): ``h`` (m,) ← δ / max_i |d_i| / (|X_i| + scale_i)
    (1 for d = 0), ``cols`` (N + 2, L·m) ← X + offsets[o]·h_j·d_j, offset-major."""
    N, m = D.shape
    for j in range(m):
        size = 0.0
        for i in range(N):
            size = max(size, abs(D[i, j]) / (abs(X[i]) + scale[i]))
        h[j] = delta if size == 0.0 else delta / size
    for o in range(offsets.shape[0]):
        for j in range(m):
            c = o * m + j
            s = offsets[o] * h[j]
            for i in range(X.shape[0]):
                cols[i, c] = X[i]
            for i in range(N):
                cols[i, c] += D[i, j] * s


@kernel
def directional_from(values, weights, h, order, D, out):
    """``out`` (N, m) ← Σ_o weights[o]·values[:, o·m + j] / h_j^order (0 for d_j = 0) from the values at
    the columns of :func:`directional_points`."""
    N, m = out.shape
    for j in range(m):
        zero = True
        for i in range(D.shape[0]):
            if D[i, j] != 0.0:
                zero = False
        scale = h[j] ** order
        for i in range(N):
            s = 0.0
            for o in range(weights.shape[0]):
                s += values[i, o * m + j] * weights[o]
            out[i, j] = 0.0 if zero else s / scale
