"""The small dense algebra of a Hopf-curve point, compiled (issue 15: a curve point at most 3× a branch
point): the bordered solves of :mod:`.bordered`, the rows of the system's Jacobian from the
derivatives of the model's Jacobian (:mod:`.hopf`) and the first Lyapunov coefficient in the critical
plane (:mod:`.plane`), each one kernel call instead of tens of numpy calls on 10×10 arrays.

The formulas are those of the numpy functions they replace (which stay the reference and the path of
the general cases); the LU factorisations are Doolittle with partial pivoting as LAPACK's ``getrf``,
so the numbers agree with LAPACK's to rounding. Generic linear algebra: nothing of the model.

Packed layouts (n states, N unknowns):

- ``VW`` (n + 2, 8), from :func:`hopf_bordered`: ``VW[:n, :2]`` = V, ``VW[:n, 2:4]`` = W,
  ``VW[n:, :2]`` = G, ``VW[n, 2]`` = max |A² + κI|, ``VW[n + 1, 2]`` = 1 where the bordered matrix
  is singular (0 otherwise); ``VW[:n, 4:6]`` and ``VW[:n, 6:8]`` orthonormal bases of W and V
  (:func:`.bordered.orthonormal`; ``VW[n + 1, 3]`` = 1 where it must take its QR instead);
- ``qp`` (2, n) complex: the critical eigenvectors q and p of :func:`critical_pair`.
"""

from __future__ import annotations

import math

import numpy as np

from ...kernels.loader import kernel
from ...kernels.marks import jitable


@jitable
def _lu(M, piv):
    """M = P L U in place (unit lower L below the diagonal, U on and above; ``piv[k]`` the row swapped
    with k at step k, as LAPACK's getrf); False where a pivot is exactly 0."""
    m = M.shape[0]
    for k in range(m):
        p = k
        big = abs(M[k, k])
        for i in range(k + 1, m):
            if abs(M[i, k]) > big:
                big = abs(M[i, k])
                p = i
        piv[k] = p
        if big == 0.0:
            return False
        if p != k:
            for c in range(m):
                t = M[k, c]
                M[k, c] = M[p, c]
                M[p, c] = t
        inv = 1.0 / M[k, k]
        for i in range(k + 1, m):
            f = M[i, k] * inv
            M[i, k] = f
            for c in range(k + 1, m):
                M[i, c] -= f * M[k, c]
    return True


@jitable
def _lu_solve(LU, piv, b):
    """b ← M⁻¹b from the factors of :func:`_lu`."""
    m = LU.shape[0]
    for k in range(m):
        p = piv[k]
        if p != k:
            t = b[k]
            b[k] = b[p]
            b[p] = t
    for i in range(m):
        s = b[i]
        for c in range(i):
            s -= LU[i, c] * b[c]
        b[i] = s
    for i in range(m - 1, -1, -1):
        s = b[i]
        for c in range(i + 1, m):
            s -= LU[i, c] * b[c]
        b[i] = s / LU[i, i]


@jitable
def _lu_solve_transposed(LU, piv, b):
    """b ← M⁻ᵀb from the factors of :func:`_lu` (Mᵀ = Uᵀ Lᵀ P)."""
    m = LU.shape[0]
    for i in range(m):
        s = b[i]
        for c in range(i):
            s -= LU[c, i] * b[c]
        b[i] = s / LU[i, i]
    for i in range(m - 1, -1, -1):
        s = b[i]
        for c in range(i + 1, m):
            s -= LU[c, i] * b[c]
        b[i] = s
    for k in range(m - 1, -1, -1):
        p = piv[k]
        if p != k:
            t = b[k]
            b[k] = b[p]
            b[p] = t


@kernel
def hopf_bordered(A, kappa, B, C, out):
    """``out`` ← ``VW`` (see the module; (n + 2, 8)): M = [[A² + κI, B], [Cᵀ, 0]], M [V; G] = [0; I₂],
    Mᵀ [W; H] = [0; I₂]. (Outputs go to arrays the caller made: a new array returned by a compiled
    kernel costs microseconds to box.)"""
    n = A.shape[0]
    m = n + 2
    M = np.zeros((m, m))
    big = 0.0
    for i in range(n):
        for k in range(n):
            s = 0.0
            for a in range(n):
                s += A[i, a] * A[a, k]
            M[i, k] = s
        M[i, i] += kappa
        for k in range(n):
            big = max(big, abs(M[i, k]))
        M[i, n] = B[i, 0]
        M[i, n + 1] = B[i, 1]
        M[n, i] = C[i, 0]
        M[n + 1, i] = C[i, 1]
    out[:, :] = 0.0
    out[n, 2] = big
    piv = np.empty(m, dtype=np.int64)
    if not _lu(M, piv):
        out[n + 1, 2] = 1.0
        return
    b = np.empty(m)
    for col in range(2):
        for transposed in range(2):
            b[:] = 0.0
            b[n + col] = 1.0
            if transposed:
                _lu_solve_transposed(M, piv, b)
                for i in range(n):
                    out[i, 2 + col] = b[i]
            else:
                _lu_solve(M, piv, b)
                for i in range(m):
                    out[i, col] = b[i]
    if not (_gram_schmidt(out, 2, 4, n) and _gram_schmidt(out, 0, 6, n)):
        out[n + 1, 3] = 1.0


@jitable
def _gram_schmidt(out, src, dst, n):
    """out[:n, dst:dst + 2] ← the Q of out[:n, src:src + 2] = QR with a positive diagonal, by
    Gram–Schmidt with one reorthogonalisation (:func:`.bordered.orthonormal`); False where the
    columns are zero or dependent."""
    na = 0.0
    nb = 0.0
    for i in range(n):
        na += out[i, src] * out[i, src]
        nb += out[i, src + 1] * out[i, src + 1]
    na = math.sqrt(na)
    if not na > 0.0:
        return False
    d = 0.0
    for i in range(n):
        out[i, dst] = out[i, src] / na
        d += out[i, dst] * out[i, src + 1]
    for i in range(n):
        out[i, dst + 1] = out[i, src + 1] - d * out[i, dst]
    d = 0.0
    for i in range(n):
        d += out[i, dst] * out[i, dst + 1]
    nr = 0.0
    for i in range(n):
        out[i, dst + 1] -= d * out[i, dst]
        nr += out[i, dst + 1] * out[i, dst + 1]
    nr = math.sqrt(nr)
    if not (nr > 1e-12 * math.sqrt(nb) and math.isfinite(nr)):
        return False
    for i in range(n):
        out[i, dst + 1] /= nr
    return True


@jitable
def _step_along(X, scale, v, n, delta):
    """``delta`` relative to the scale of each component of the state vector v (1 for v = 0)."""
    size = 0.0
    for i in range(n):
        size = max(size, abs(v[i]) / (abs(X[i]) + scale[i]))
    return 1.0 if size == 0.0 else delta / size


@kernel
def derivative_points(X, A, VW, j, scale, delta, cols, eps):
    """The four points X ± ε v_j, X ± ε' A v_j (columns of ``cols`` (N + 2, 4)) whose Jacobians give
    the derivatives along v_j and A v_j; ``eps`` (2,) = ε, ε' (:meth:`.augmented.AugmentedSystem._steps`)."""
    n = A.shape[0]
    v = np.empty(n)
    av = np.empty(n)
    for i in range(n):
        v[i] = VW[i, j]
    for i in range(n):
        s = 0.0
        for a in range(n):
            s += A[i, a] * v[a]
        av[i] = s
    eps[0] = _step_along(X, scale, v, n, delta)
    eps[1] = _step_along(X, scale, av, n, delta)
    for r in range(4):
        for i in range(X.shape[0]):
            cols[i, r] = X[i]
    for i in range(n):
        cols[i, 0] += v[i] * eps[0]
        cols[i, 1] -= v[i] * eps[0]
        cols[i, 2] += av[i] * eps[1]
        cols[i, 3] -= av[i] * eps[1]


@kernel
def hopf_rows(J, Js, eps, VW, j, out, DE):
    """The Hopf system's Jacobian ``out`` (N + 2, N + 3) over [u, p1, κ | p2] with the equations
    g_0j, g_1j, from J (N, N + 2) and the Jacobians ``Js`` (4, N, N + 2) at the points of
    :func:`derivative_points`; ``DE`` (2, n, n) ← the state block's derivatives along v_j and A v_j.
    ∂g_ij/∂z = −[w_iᵀ A_z (A v_j) + (Aᵀw_i)ᵀ A_z v_j], ∂g_ij/∂κ = −w_iᵀ v_j."""
    N = J.shape[0]
    n = DE.shape[1]
    width = J.shape[1]                      # N + 2: [u, p1, p2]
    atw = np.zeros((n, 2))
    for r in range(2):
        for a in range(n):
            s = 0.0
            for i in range(n):
                s += J[i, a] * VW[i, 2 + r]
            atw[a, r] = s
    out[:, :] = 0.0
    for i in range(N):
        for z in range(N + 1):
            out[i, z] = J[i, z]
        out[i, N + 2] = J[i, N + 1]
    h0, h1 = 0.5 / eps[0], 0.5 / eps[1]
    rows = np.zeros((2, width))
    for a in range(n):
        for z in range(width):
            d_v = (Js[0, a, z] - Js[1, a, z]) * h0
            d_av = (Js[2, a, z] - Js[3, a, z]) * h1
            if z < n:
                DE[0, a, z] = d_v
                DE[1, a, z] = d_av
            for r in range(2):
                rows[r, z] -= VW[a, 2 + r] * d_av + atw[a, r] * d_v
    for r in range(2):
        dk = 0.0
        for a in range(n):
            dk -= VW[a, 2 + r] * VW[a, j]
        for z in range(N + 1):
            out[N + r, z] = rows[r, z]
        out[N + r, N + 1] = dk
        out[N + r, N + 2] = rows[r, N + 1]


@jitable
def _plane_vector(V, AV, c0, c1, conjugate, x):
    """x ← the eigenvector in the plane of the columns c0, c1 of V of the 2×2 restriction
    R = (VᵀV)⁻¹VᵀAV (eigenvalue with Im > 0, its conjugate with ``conjugate``); False where R has
    real eigenvalues (:func:`.plane._eigenvector_in_plane`)."""
    n = x.shape[0]
    g00 = g01 = g11 = h00 = h01 = h10 = h11 = 0.0
    for i in range(n):
        a, b = V[i, c0], V[i, c1]
        g00 += a * a
        g01 += a * b
        g11 += b * b
        h00 += a * AV[i, 0]
        h01 += a * AV[i, 1]
        h10 += b * AV[i, 0]
        h11 += b * AV[i, 1]
    g10 = g01
    det = g00 * g11 - g01 * g10
    if not abs(det) > 0.0:
        return False
    r00 = (g11 * h00 - g01 * h10) / det
    r01 = (g11 * h01 - g01 * h11) / det
    r10 = (g00 * h10 - g10 * h00) / det
    r11 = (g00 * h11 - g10 * h01) / det
    half = 0.5 * (r00 + r11)
    disc = r00 * r11 - r01 * r10 - half * half
    if not disc > 0.0:
        return False
    mu = complex(half, -math.sqrt(disc) if conjugate else math.sqrt(disc))
    a1, b1 = complex(r01, 0.0), mu - r00
    a2, b2 = mu - r11, complex(r10, 0.0)
    if abs(a1) + abs(b1) >= abs(a2) + abs(b2):
        ca, cb = a1, b1
    else:
        ca, cb = a2, b2
    for i in range(n):
        x[i] = V[i, c0] * ca + V[i, c1] * cb
    return True


@kernel
def critical_pair(A, VW, X, scale, step, qp, points, dirs, eps):
    """q, p (``qp``) with A q = iω q, Aᵀ p = −iω p, ⟨q, q⟩ = 1, p̄ᵀq = 1, Re q ⊥ Im q from the planes
    of V and W (:func:`.plane.plane_eigenvectors`), and the points and directions of the eight
    products A(X ± δc) y (c = Re q, Im q; y = Re q, Im q) of :meth:`.augmented.AugmentedSystem.
    second_derivative_product` (``points`` (N + 2, 8), ``dirs`` (N, 8), ``eps`` (2,) = δ); False
    where the restriction of A has no complex pair (nothing else written then)."""
    n = A.shape[0]
    AV = np.zeros((n, 2))
    ATW = np.zeros((n, 2))
    for i in range(n):
        for c in range(2):
            s = 0.0
            t = 0.0
            for a in range(n):
                s += A[i, a] * VW[a, c]
                t += A[a, i] * VW[a, 2 + c]
            AV[i, c] = s
            ATW[i, c] = t
    q = np.empty(n, dtype=np.complex128)
    p = np.empty(n, dtype=np.complex128)
    if not _plane_vector(VW, AV, 0, 1, False, q) or not _plane_vector(VW, ATW, 2, 3, True, p):
        return False
    qq = 0j
    for i in range(n):
        qq += q[i] * q[i]
    if qq != 0.0:
        phase = (abs(qq) / qq) ** 0.5
        for i in range(n):
            q[i] *= phase
    norm = 0.0
    for i in range(n):
        norm += q[i].real * q[i].real + q[i].imag * q[i].imag
    norm = math.sqrt(norm)
    pq = 0j
    for i in range(n):
        q[i] /= norm
    for i in range(n):
        pq += p[i].conjugate() * q[i]
    pq = pq.conjugate()
    for i in range(n):
        qp[0, i] = q[i]
        qp[1, i] = p[i] / pq
    re = np.empty(n)
    im = np.empty(n)
    for i in range(n):
        re[i] = qp[0, i].real
        im[i] = qp[0, i].imag
    eps[0] = _step_along(X, scale, re, n, step)
    eps[1] = _step_along(X, scale, im, n, step)
    for k in range(8):
        for i in range(X.shape[0]):
            points[i, k] = X[i]
        for i in range(dirs.shape[0]):
            dirs[i, k] = 0.0
    for c in range(2):
        d = re if c == 0 else im
        for i in range(n):
            shift = d[i] * eps[c]
            points[i, 4 * c] += shift
            points[i, 4 * c + 1] += shift
            points[i, 4 * c + 2] -= shift
            points[i, 4 * c + 3] -= shift
        for i in range(n):
            dirs[i, 4 * c] = re[i]
            dirs[i, 4 * c + 2] = re[i]
            dirs[i, 4 * c + 1] = im[i]
            dirs[i, 4 * c + 3] = im[i]
    return True


@jitable
def _second_order_solves(A, omega, h11, h20):
    """The second-order terms of the Hopf normal form in place: A h11 = h11 (the right-hand side B(q, q̄))
    and (2iω I − A) h20 = h20 (B(q, q)); False where either matrix is singular."""
    n = A.shape[0]
    M = np.empty((n, n))
    M[:, :] = A
    piv = np.empty(n, dtype=np.int64)
    if not _lu(M, piv):
        return False
    _lu_solve(M, piv, h11)
    S = np.empty((n, n), dtype=np.complex128)
    for i in range(n):
        for a in range(n):
            S[i, a] = -A[i, a]
        S[i, i] += 2j * omega
    if not _lu(S, piv):
        return False
    _lu_solve(S, piv, h20)
    return True


@kernel
def first_lyapunov_plane(A, omega, qp, VW, j, DE, P, eps):
    """Kuznetsov's l1 from the derivatives ``DE`` of the state block along v_j and A v_j
    (:func:`.plane.first_lyapunov_in_plane`) and C(q, q, q̄) from the products ``P`` (n, 8) at the
    points of :func:`critical_pair`; NaN where A or 2iωI − A is singular."""
    n = A.shape[0]
    q = qp[0]
    p = qp[1]
    # C(q, q, q̄) = Σ_c [A(X + δc) q + A(X − δc) q − 2 A q] / δ²
    cq = np.zeros(n, dtype=np.complex128)
    for i in range(n):
        aq = 0j
        for a in range(n):
            aq += A[i, a] * q[a]
        for c in range(2):
            plus = complex(P[i, 4 * c], P[i, 4 * c + 1])
            minus = complex(P[i, 4 * c + 2], P[i, 4 * c + 3])
            cq[i] += (plus + minus - 2.0 * aq) / (eps[c] * eps[c])
    # q = E c with E = [v_j, A v_j]: c = (EᵀE)⁻¹Eᵀq
    e0 = np.empty(n)
    e1 = np.empty(n)
    for i in range(n):
        e0[i] = VW[i, j]
        s = 0.0
        for a in range(n):
            s += A[i, a] * VW[a, j]
        e1[i] = s
    g00 = g01 = g11 = 0.0
    r0 = r1 = 0j
    for i in range(n):
        g00 += e0[i] * e0[i]
        g01 += e0[i] * e1[i]
        g11 += e1[i] * e1[i]
        r0 += e0[i] * q[i]
        r1 += e1[i] * q[i]
    det = g00 * g11 - g01 * g01
    if not abs(det) > 0.0:
        return math.nan
    c0 = (g11 * r0 - g01 * r1) / det
    c1 = (g00 * r1 - g01 * r0) / det
    Bq = np.empty((n, n), dtype=np.complex128)   # y ↦ B(q, y)
    for i in range(n):
        for a in range(n):
            Bq[i, a] = c0 * DE[0, i, a] + c1 * DE[1, i, a]
    b_qq = np.zeros(n, dtype=np.complex128)
    h11 = np.zeros(n)
    for i in range(n):
        s = 0j
        t = 0j
        for a in range(n):
            s += Bq[i, a] * q[a]
            t += Bq[i, a] * q[a].conjugate()
        b_qq[i] = s
        h11[i] = t.real
    if not _second_order_solves(A, omega, h11, b_qq):   # b_qq becomes h20
        return math.nan
    value = 0j
    for a in range(n):
        pB = 0j                                   # p̄ᵀB(q, ·) and conj(pᵀB(q, ·)) at column a
        pBc = 0j
        for i in range(n):
            pB += p[i].conjugate() * Bq[i, a]
            pBc += p[i] * Bq[i, a]
        value += p[a].conjugate() * cq[a] - 2.0 * pB * h11[a] + pBc.conjugate() * b_qq[a]
    return value.real / (2.0 * omega)


@kernel
def fold_bordered(Fu, b, c, out):
    """``out`` (N + 2, 2) ← column 0 = [v; g] of [[F_u, b], [cᵀ, 0]] [v; g] = [0; 1], column 1 = [w; h]
    of the transposed system (:func:`.bordered.fold_solve`), ``out[N + 1, 0]`` = 1 where the bordered
    matrix is singular (0 otherwise)."""
    N = Fu.shape[0]
    M = np.zeros((N + 1, N + 1))
    for i in range(N):
        for k in range(N):
            M[i, k] = Fu[i, k]
        M[i, N] = b[i]
        M[N, i] = c[i]
    out[:, :] = 0.0
    piv = np.empty(N + 1, dtype=np.int64)
    if not _lu(M, piv):
        out[N + 1, 0] = 1.0
        return
    x = np.zeros(N + 1)
    y = np.zeros(N + 1)
    x[N] = y[N] = 1.0
    _lu_solve(M, piv, x)
    _lu_solve_transposed(M, piv, y)
    for i in range(N + 1):
        out[i, 0] = x[i]
        out[i, 1] = y[i]
