"""Normal-form quantities from the residual alone: the first Lyapunov coefficient at a Hopf
point and the direction of the second branch at a branch point.

Multilinear forms are taken by central finite differences along each direction, with steps
relative to the scale of each component (``δ / max_j |v_j| / (|x_j| + scale_j)``), all stencil
points of a stage in one batched residual call.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from ..kernels.lapack import lapack  # scipy.linalg.lapack's routines, without importing scipy.linalg
from .problem import Evaluator

_EPS = np.finfo(float).eps
_D2 = _EPS ** 0.25  # second differences: error O(δ²) + O(ε/δ²)
_D3 = _EPS ** 0.2  # third differences: error O(δ²) + O(ε/δ³)

BatchFunction = Callable[[np.ndarray], np.ndarray]

_zgetrf, _zgetrs = lapack.zgetrf, lapack.zgetrs
_START: dict[int, np.ndarray] = {}


def _start_vector(n: int) -> np.ndarray:
    """A fixed pseudo-random start for inverse iteration (deterministic results)."""
    _START[n] = np.random.default_rng(12345).standard_normal(n) + 0j
    return _START[n]


class Forms:
    """Second and third derivatives of ``fun`` at ``x`` along the columns of real arrays.

    Each form has a ``*_stencil`` half (the points to evaluate) and a ``*_from`` half (the form
    from their values), so that stencils of several forms can share one batched call
    (:meth:`batch`); :meth:`second`, :meth:`bilinear` and :meth:`third` are one call each.
    """

    def __init__(self, fun: BatchFunction, x: np.ndarray, scale: np.ndarray) -> None:
        self.fun, self.x = fun, x[:, None]
        self.inv_w = (np.abs(x) + scale)[:, None]

    def _steps(self, V: np.ndarray, delta: float) -> tuple[np.ndarray, np.ndarray]:
        size = np.max(np.abs(V) / self.inv_w, axis=0)
        zero = size == 0.0
        return np.where(zero, 1.0, delta / np.where(zero, 1.0, size)), zero

    def batch(self, stencils: list[tuple[np.ndarray, Callable]]) -> list[np.ndarray]:
        """Evaluate the (points, finish) stencils in one call; finish(values) for each."""
        vals = self.fun(np.concatenate([pts for pts, _ in stencils], axis=1))
        out, start = [], 0
        for pts, finish in stencils:
            out.append(finish(vals[:, start:start + pts.shape[1]]))
            start += pts.shape[1]
        return out

    def second_stencil(self, V: np.ndarray) -> tuple[np.ndarray, Callable]:
        """B(v, v) for each column v of V (result: one column each)."""
        t, zero = self._steps(V, _D2)
        tv = V * t
        m = V.shape[1]

        def finish(vals: np.ndarray) -> np.ndarray:
            out = (vals[:, 1:m + 1] + vals[:, m + 1:] - 2.0 * vals[:, :1]) / (t * t)
            out[:, zero] = 0.0
            return out

        return np.concatenate([self.x, self.x + tv, self.x - tv], axis=1), finish

    def bilinear_stencil(self, U: np.ndarray, V: np.ndarray) -> tuple[np.ndarray, Callable]:
        """B(u, v) for each pair of columns, by polarization of normalised directions."""
        su = np.max(np.abs(U) / self.inv_w, axis=0)
        sv = np.max(np.abs(V) / self.inv_w, axis=0)
        su, sv = np.where(su == 0.0, 1.0, su), np.where(sv == 0.0, 1.0, sv)
        Un, Vn = U / su, V / sv
        pts, second = self.second_stencil(np.concatenate([Un + Vn, Un - Vn], axis=1))
        m = U.shape[1]

        def finish(vals: np.ndarray) -> np.ndarray:
            b2 = second(vals)
            return (b2[:, :m] - b2[:, m:]) * (su * sv / 4.0)

        return pts, finish

    def third_stencil(self, V: np.ndarray) -> tuple[np.ndarray, Callable]:
        """C(v, v, v) for each column v of V."""
        t, zero = self._steps(V, _D3)
        tv = V * t
        x = self.x
        m = V.shape[1]

        def finish(vals: np.ndarray) -> np.ndarray:
            v = [vals[:, k * m:(k + 1) * m] for k in range(4)]
            out = (v[0] - 2.0 * v[1] + 2.0 * v[2] - v[3]) / (2.0 * t ** 3)
            out[:, zero] = 0.0
            return out

        return np.concatenate([x + 2.0 * tv, x + tv, x - tv, x - 2.0 * tv], axis=1), finish

    def second(self, V: np.ndarray) -> np.ndarray:
        return self.batch([self.second_stencil(V)])[0]

    def bilinear(self, U: np.ndarray, V: np.ndarray) -> np.ndarray:
        return self.batch([self.bilinear_stencil(U, V)])[0]

    def third(self, V: np.ndarray) -> np.ndarray:
        return self.batch([self.third_stencil(V)])[0]


def state_function(ev: Evaluator, X: np.ndarray) -> BatchFunction:
    """x ↦ F[:n]([x, u[n:]], λ) on columns, with the extra unknowns and λ frozen at X."""
    n, rest = ev.n, X[ev.n:]

    def fun(xs: np.ndarray) -> np.ndarray:
        cols = np.empty((X.shape[0], xs.shape[1]))
        cols[:n] = xs
        cols[n:] = rest[:, None]
        return ev.f_batch(cols)[:n]

    return fun


def hopf_eigenvectors(a: np.ndarray, omega: float) -> tuple[np.ndarray, np.ndarray, float]:
    """q, p with A q = iω q, Aᵀ p = −iω p, ⟨q, q⟩ = 1, ⟨p, q⟩ = p̄ᵀq = 1, and the ω used.

    Two steps of inverse iteration with one complex LU of A − iωI (q from it, p from its
    conjugate transpose); a full eigendecomposition if that fails.
    """
    n = a.shape[0]
    omega = abs(omega)
    q = p = _START[n] if n in _START else _start_vector(n)
    with np.errstate(all="ignore"):
        lu, piv, _ = _zgetrf(a - 1j * omega * np.eye(n))
        for _ in range(2):
            q = _zgetrs(lu, piv, q)[0]
            q = q / np.sqrt(np.vdot(q, q).real)
            p = _zgetrs(lu, piv, p, trans=2)[0]
            p = p / np.sqrt(np.vdot(p, p).real)
        c = np.vdot(p, q)
    residual = np.linalg.norm(a @ q - 1j * omega * q) if np.all(np.isfinite(q)) else np.inf
    if not (np.all(np.isfinite(p)) and abs(c) > 1e-12 and residual <= 1e-6 * max(1.0, omega)):
        import scipy.linalg as sla  # the rare fallback only: scipy.linalg takes 0.25-0.5 s to import

        w, vl, vr = sla.eig(a, left=True, right=True, check_finite=False)
        k = int(np.argmin(np.abs(w - 1j * omega)))
        q = vr[:, k] / np.linalg.norm(vr[:, k])
        p = vl[:, k]
        c = np.vdot(p, q)
        omega = float(abs(w[k].imag))
    return q, p / np.conj(c), omega


def first_lyapunov(ev: Evaluator, X: np.ndarray, a: np.ndarray, omega: float) -> float:
    """First Lyapunov coefficient of x' = F[:n]([x, u[n:]], λ) at the Hopf point X.

    Kuznetsov's formula (Elements of Applied Bifurcation Theory, (3.20)), with ⟨q, q⟩ = 1:
    l1 = Re[⟨p, C(q,q,q̄)⟩ − 2⟨p, B(q, A⁻¹B(q,q̄))⟩ + ⟨p, B(q̄, (2iωI − A)⁻¹B(q,q))⟩] / (2ω).
    Negative: supercritical (stable cycles); positive: subcritical. NaN (undefined) where A has no
    pair ±iω: its eigenvalues next to iω are real (a Hopf curve's point next to a Bogdanov–Takens
    point, where κ = ω² > 0 but rounding splits the pair into two real eigenvalues), so 1/(2ω) is 1/0.
    """
    n = ev.n
    q, p, omega = hopf_eigenvectors(a, omega)
    if not omega > 0.0:
        return math.nan
    forms = Forms(state_function(ev, X), X[:n].copy(), ev.scale[:n])
    qa, qb = q.real.copy(), q.imag.copy()
    b2, b_ab, c3 = forms.batch([forms.second_stencil(np.column_stack([qa, qb])),
                                forms.bilinear_stencil(qa[:, None], qb[:, None]),
                                forms.third_stencil(np.column_stack([qa, qb, qa + qb, qa - qb]))])
    b_aa, b_bb = b2.T
    b_ab = b_ab[:, 0]
    c_a, c_b, c_p, c_m = c3.T
    c_aab = (c_p - c_m - 2.0 * c_b) / 6.0
    c_abb = (c_p + c_m - 2.0 * c_a) / 6.0
    b_qqbar = b_aa + b_bb
    b_qq = b_aa - b_bb + 2j * b_ab
    c_qqqbar = c_a + c_abb + 1j * (c_aab + c_b)
    h11 = np.linalg.solve(a, b_qqbar)
    h20 = np.linalg.solve(2j * omega * np.eye(n) - a, b_qq)
    hc, hd = h20.real.copy(), h20.imag.copy()
    U = np.column_stack([qa, qb, qa, qb, qa, qb])
    V = np.column_stack([h11, h11, hc, hd, hd, hc])
    b_ah, b_bh, b_ac, b_bd, b_ad, b_bc = forms.bilinear(U, V).T
    b_q_h11 = b_ah + 1j * b_bh
    b_qbar_h20 = b_ac + b_bd + 1j * (b_ad - b_bc)
    value = np.vdot(p, c_qqqbar) - 2.0 * np.vdot(p, b_q_h11) + np.vdot(p, b_qbar_h20)
    return float(value.real / (2.0 * omega))


def second_branch_tangent(ev: Evaluator, X: np.ndarray, J: np.ndarray,
                          tangent: np.ndarray) -> np.ndarray:
    """Unit tangent of the other branch through the branch point X.

    With φ1 the current tangent and φ2 its complement in the (two-dimensional) null space of
    [F_u F_λ], and ψ the left null vector, the algebraic bifurcation equation
    a11 α² + 2 a12 αβ + a22 β² = 0, a_ij = ψᵀ F_XX[φi, φj], has the current branch (α, β) ≈ (1, 0)
    as one root; the other root is returned. A degenerate equation falls back to φ2.
    """
    u, _, vt = np.linalg.svd(J)
    null = vt[-2:]
    psi = u[:, -1]
    phi1 = null.T @ (null @ tangent)
    nrm = np.linalg.norm(phi1)
    phi1 = phi1 / nrm if nrm > 1e-8 else null[0]
    phi2 = null[0] - (null[0] @ phi1) * phi1
    if np.linalg.norm(phi2) < 1e-6:
        phi2 = null[1] - (null[1] @ phi1) * phi1
    phi2 /= np.linalg.norm(phi2)
    forms = Forms(ev.f_batch, X.copy(), ev.scale)
    b11, b22 = forms.second(np.column_stack([phi1, phi2])).T
    b12 = forms.bilinear(phi1[:, None], phi2[:, None])[:, 0]
    a11, a12, a22 = float(psi @ b11), float(psi @ b12), float(psi @ b22)
    disc = a12 * a12 - a11 * a22
    best = (0.0, 1.0)
    if disc >= 0.0 and max(abs(a11), abs(a12), abs(a22)) > 0.0:
        root = math.sqrt(disc)
        candidates = [(a22, -a12 + root), (a22, -a12 - root), (-a12 + root, a11), (-a12 - root, a11)]
        scored = []
        for alpha, beta in candidates:
            size = math.hypot(alpha, beta)
            if size > 1e-12 * max(abs(a11), abs(a12), abs(a22)):
                scored.append((abs(alpha) / size, (alpha / size, beta / size)))
        if scored:
            best = min(scored)[1]
    t = best[0] * phi1 + best[1] * phi2
    return t / np.linalg.norm(t)
