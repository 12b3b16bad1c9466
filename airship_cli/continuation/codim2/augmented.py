"""What the fold and Hopf systems share: the engine Problem they present, a small cache of the
per-point linear algebra, and the derivative of a Jacobian along a direction.

A minimally augmented system is an ordinary one-parameter :class:`~airship_cli.continuation.Problem`
in the unknowns U = [u, p1, (κ)] and the parameter p2, so the engine's continuation loop (step
control, events, stop reasons) runs it unchanged. Its first n rows and columns are those of F, so
the engine's eigenvalues of the state block are the system's own.
"""

from __future__ import annotations

from collections import OrderedDict

import numpy as np

from ..problem import FD_CENTRAL_STEP, Problem
from .problem import TwoParameterEvaluator

_CACHE = 16
SECOND_STEP = np.finfo(float).eps ** 0.25  # second differences of exact Jacobians


class AugmentedSystem:
    """Base of :class:`.fold.FoldSystem` and :class:`.hopf.HopfSystem`."""

    extra_names: tuple[str, ...] = ()
    extra_scales: tuple[float, ...] = ()

    def __init__(self, ev: TwoParameterEvaluator) -> None:
        self.ev = ev
        self.N, self.n = ev.N, ev.n
        self._cache: OrderedDict[bytes, object] = OrderedDict()
        analytic = ev.problem.jacobian is not None
        self._delta = FD_CENTRAL_STEP if analytic else 1e-4

    # -- the engine's view ---------------------------------------------------------------
    def engine_problem(self) -> Problem:
        p = self.ev.problem
        scale = self.ev.scale
        return Problem(residual=self.residual, n_unknowns=self.N + 1 + len(self.extra_names),
                       n_states=self.n, jacobian=self.jacobian, batched=False,
                       unknown_names=(*p.unknown_names, p.parameter_names[0], *self.extra_names),
                       parameter_name=p.parameter_names[1], parameter_text=p.parameter_texts[1],
                       unknown_scales=(*scale[:self.N + 1], *self.extra_scales),
                       parameter_scale=float(scale[self.N + 1]))

    def residual(self, U: np.ndarray, p2: float) -> np.ndarray:
        raise NotImplementedError

    def jacobian(self, U: np.ndarray, p2: float) -> np.ndarray:
        raise NotImplementedError

    # -- shared pieces -------------------------------------------------------------------
    def cached(self, key: np.ndarray | bytes, compute):
        """compute() memoised on ``key`` or its bytes (the last few points)."""
        k = key if isinstance(key, bytes) else key.tobytes()
        hit = self._cache.get(k)
        return self.store(k, compute()) if hit is None else hit

    def store(self, key, value):
        """``value`` memoised on ``key`` (the last few points); returns it."""
        self._cache[key] = value
        if len(self._cache) > _CACHE:
            self._cache.popitem(last=False)
        return value

    def clear(self) -> None:
        """Forget cached values (after the borders change)."""
        self._cache.clear()

    def jacobian_derivatives(self, X: np.ndarray, vectors) -> np.ndarray:
        """(∂/∂ε) J(X + ε v̂) for each u-vector v (v̂ = [v, 0, 0]; ``vectors`` (k, N)): the
        (k, N, N + 2) array whose [r, :, j] is ∂(F_u v_r)/∂X_j. Central differences of Jacobians,
        all in one batched call."""
        N = self.N
        vecs = np.asarray(vectors, dtype=float)  # (k, N)
        eps = self._steps(X, vecs, self._delta)
        d = vecs * eps[:, None]
        cols = np.empty((2 * len(vecs), X.shape[0]))  # X ± d alternately, transposed below
        cols[:] = X
        cols[0::2, :N] += d
        cols[1::2, :N] -= d
        Js = self.ev.jacobians(cols.T)
        return (Js[0::2] - Js[1::2]) / (2.0 * eps[:, None, None])

    def _steps(self, X: np.ndarray, vecs: np.ndarray, delta: float) -> np.ndarray:
        """The step along each row of ``vecs``: ``delta`` relative to the scale of each component
        (1 for a zero row)."""
        weight = np.abs(X[:vecs.shape[1]])
        weight += self.ev.scale[:vecs.shape[1]]
        size = (np.abs(vecs) / weight).max(axis=1)
        zero = size == 0.0
        return delta / size if not zero.any() else np.where(zero, 1.0, delta / np.where(zero, 1.0, size))

    def second_derivative_product(self, X: np.ndarray, J: np.ndarray, directions, y: np.ndarray) -> np.ndarray:
        """Σ_c (∂²/∂ε²) A(X + ε ĉ) y over the state vectors c of ``directions`` (A the state block,
        y complex allowed): second differences about A y = J[:n, :n] y of the products A(X ± δ ĉ) y,
        δ = :data:`SECOND_STEP` relative to the scale of each component (for exact Jacobians:
        error O(δ²) + O(ε/δ²)), all products in one call."""
        N, n = self.N, self.n
        k = len(directions)
        C = np.array(directions)  # (k, n)
        eps = self._steps(X, C, SECOND_STEP)
        d = C * eps[:, None]  # (k, n)
        # columns: per direction X + δc twice, X − δc twice (along Re y, Im y at each point)
        points = np.empty((4 * k, X.shape[0]))
        points[:] = X
        for r, sign in enumerate((1.0, 1.0, -1.0, -1.0)):
            points[r::4, :n] += sign * d
        V = np.zeros((4 * k, N))
        V[0::2, :n] = y.real
        V[1::2, :n] = y.imag
        P = self.ev.directional(points.T, V.T)[:n]
        P = P[:, 0::2] + 1j * P[:, 1::2]  # (n, 2k): A(X + δc) y, A(X − δc) y for each c
        Ay = J[:n, :n] @ y
        return ((P[:, 0::2] + P[:, 1::2] - 2.0 * Ay[:, None]) / (eps * eps)).sum(axis=1)
