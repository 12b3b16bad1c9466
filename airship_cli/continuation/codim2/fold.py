"""The minimally augmented fold system: [F(u, p1, p2); g(u, p1, p2)] = 0 in U = [u, p1], p2."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .augmented import AugmentedSystem
from .bordered import FoldSolution, fold_borders, fold_solve
from .forms import MultilinearForms
from .problem import TwoParameterEvaluator


@dataclass
class FoldPoint:
    """X, F, J and the bordered solution at one X, the unit null vectors q = v/|v|, p = w/|w|;
    the derivative along v when first needed."""

    X: np.ndarray
    F: np.ndarray
    J: np.ndarray
    sol: FoldSolution
    q: np.ndarray
    p: np.ndarray
    v_norm: float
    D_v: np.ndarray | None = None




class FoldSystem(AugmentedSystem):
    """Fold points of F(·, p1, p2) (singular N×N F_u) continued in (p1, p2).

    The borders b, c start as the singular vectors of F_u at the start point and are replaced by
    the normalised w, v at every accepted point (:meth:`adapt`); the zero set of g, the curve,
    does not depend on them.
    """

    def __init__(self, ev: TwoParameterEvaluator, X0: np.ndarray) -> None:
        super().__init__(ev)
        J = ev.jacobian(np.asarray(X0, dtype=float))
        self.b, self.c = fold_borders(J[:, :self.N])

    def point(self, X: np.ndarray) -> tuple[np.ndarray, FoldSolution]:
        """(J(X), the bordered solution) at X = [u, p1, p2], cached."""
        pt = self._at(X)
        return pt.J, pt.sol

    def _at(self, X: np.ndarray) -> FoldPoint:
        """F(X), J(X) (from one call where the problem allows), the bordered solution and the unit
        null vectors, cached (on U's bytes and p2)."""
        pt = self._cache.get((X[:-1].tobytes(), float(X[-1])))
        return self._compute(X.copy()) if pt is None else pt

    def _at_U(self, U: np.ndarray, p2: float) -> FoldPoint:
        """:meth:`_at` of X = [U, p2]."""
        pt = self._cache.get((U.tobytes(), float(p2)))
        if pt is None:
            X = np.empty(U.shape[0] + 1)
            X[:-1], X[-1] = U, p2
            pt = self._compute(X)
        return pt

    def _compute(self, X: np.ndarray) -> FoldPoint:
        F, J = self.ev.f_and_jacobian(X)
        sol = fold_solve(J[:, :self.N], self.b, self.c)
        v_norm, w_norm = math.sqrt(sol.v.dot(sol.v)), math.sqrt(sol.w.dot(sol.w))
        pt = FoldPoint(X, F, J, sol, sol.v / v_norm, sol.w / w_norm, v_norm)
        return self.store((X[:-1].tobytes(), float(X[-1])), pt)

    def residual(self, U: np.ndarray, p2: float) -> np.ndarray:
        pt = self._at_U(U, p2)
        out = np.empty(self.N + 1)
        out[:self.N], out[self.N] = pt.F, pt.sol.g
        return out

    def jacobian(self, U: np.ndarray, p2: float) -> np.ndarray:
        pt = self._at_U(U, p2)
        out = np.empty((self.N + 1, self.N + 2))
        out[:self.N] = pt.J
        out[self.N] = -(pt.sol.w @ self._derivative(pt.X, pt))
        return out

    def _derivative(self, X: np.ndarray, pt: FoldPoint) -> np.ndarray:
        """(∂/∂ε) J(X + ε v̂) along the null vector v (cached with the point)."""
        if pt.D_v is None:
            (pt.D_v,) = self.jacobian_derivatives(X, [pt.sol.v])
        return pt.D_v

    def adapt(self, U: np.ndarray, p2: float) -> None:
        pt = self._at_U(U, p2)
        self.b, self.c = pt.p, pt.q
        self.clear()

    # -- codimension-2 test functions and coefficients -------------------------------------
    def null_vectors(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(q, p): unit right and left null vectors of F_u (orientation follows the borders)."""
        pt = self._at(X)
        return pt.q, pt.p

    def cusp_test(self, U: np.ndarray, p2: float) -> float:
        """pᵀ B(q, q): the quadratic coefficient of the fold, zero at a cusp. With Jacobians exact
        to rounding and no analytic derivatives, B(q, q) = D_v q/|v| from the derivative the
        system's Jacobian already took along v (no call of its own)."""
        pt = self._at_U(U, p2)
        q, p = pt.q, pt.p
        if self.ev.exact_jacobian and self.ev.problem.derivative is None:
            return float(p @ (self._derivative(pt.X, pt)[:, :self.N] @ q)) / pt.v_norm
        return float(np.real(p @ MultilinearForms(self.ev, pt.X)(q, q)))

    def bt_test(self, U: np.ndarray, p2: float) -> float:
        """pᵀq: zero where the null vector is also in the range (a Jordan block, BT)."""
        pt = self._at_U(U, p2)
        return float(pt.p @ pt.q)
