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
        if hit is None:
            hit = compute()
            self._cache[k] = hit
            if len(self._cache) > _CACHE:
                self._cache.popitem(last=False)
        return hit

    def clear(self) -> None:
        """Forget cached values (after the borders change)."""
        self._cache.clear()

    def jacobian_derivatives(self, X: np.ndarray, vectors: list[np.ndarray]) -> list[np.ndarray]:
        """(∂/∂ε) J(X + ε v̂) for each u-vector v (v̂ = [v, 0, 0]): the (N, N + 2) arrays whose
        column j is ∂(F_u v)/∂X_j. Central differences of Jacobians, all in one batched call."""
        ev, N = self.ev, self.N
        vecs = np.array(vectors)  # (k, N)
        eps = self._steps(X, vecs, self._delta)
        d = vecs * eps[:, None]
        cols = np.empty((2 * len(vecs), X.shape[0]))  # X ± d alternately, transposed below
        cols[:] = X
        cols[0::2, :N] += d
        cols[1::2, :N] -= d
        Js = ev.jacobians(cols.T)
        return list((Js[0::2] - Js[1::2]) / (2.0 * eps[:, None, None]))

    def _steps(self, X: np.ndarray, vecs: np.ndarray, delta: float) -> np.ndarray:
        """The step along each row of ``vecs``: ``delta`` relative to the scale of each component."""
        size = (np.abs(vecs) / (np.abs(X[:self.N]) + self.ev.scale[:self.N])).max(axis=1)
        zero = size == 0.0
        return delta / size if not zero.any() else np.where(zero, 1.0, delta / np.where(zero, 1.0, size))

    def second_derivative_product(self, X: np.ndarray, J: np.ndarray, directions: list[np.ndarray],
                                  y: np.ndarray) -> np.ndarray:
        """Σ_c (∂²/∂ε²) A(X + ε ĉ) y over the state vectors c of ``directions`` (A the state block,
        y complex allowed): second differences about A y = J[:n, :n] y of the products A(X ± δ ĉ) y,
        δ = :data:`SECOND_STEP` relative to the scale of each component (for exact Jacobians:
        error O(δ²) + O(ε/δ²)), all products in one call."""
        ev, N, n = self.ev, self.N, self.n
        k = len(directions)
        C = np.array(directions)  # (k, n)
        size = (np.abs(C) / (np.abs(X[:n]) + ev.scale[:n])).max(axis=1)
        eps = np.where(size == 0.0, 1.0, SECOND_STEP / np.where(size == 0.0, 1.0, size))
        d = (C * eps[:, None]).T  # (n, k)
        # columns: per direction X + δc twice, X − δc twice (along Re y, Im y at each point)
        points = np.repeat(X[:, None], 4 * k, axis=1)
        points[:n, 0::4] += d
        points[:n, 1::4] += d
        points[:n, 2::4] -= d
        points[:n, 3::4] -= d
        V = np.zeros((N, 4 * k))
        V[:n, 0::2] = y.real[:, None]
        V[:n, 1::2] = y.imag[:, None]
        P = ev.directional(points, V)[:n]
        P = P[:, 0::2] + 1j * P[:, 1::2]  # (n, 2k): A(X + δc) y, A(X − δc) y for each c
        Ay = J[:n, :n] @ y
        return ((P[:, 0::2] + P[:, 1::2] - 2.0 * Ay[:, None]) / (eps * eps)).sum(axis=1)
