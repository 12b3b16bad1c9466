"""The minimally augmented fold system: [F(u, p1, p2); g(u, p1, p2)] = 0 in U = [u, p1], p2."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .augmented import AugmentedSystem
from .bordered import FoldSolution, fold_borders, fold_solve
from .forms import MultilinearForms
from .problem import TwoParameterEvaluator


@dataclass
class FoldPoint:
    """F, J and the bordered solution at one X; the derivative along v when first needed."""

    F: np.ndarray
    J: np.ndarray
    sol: FoldSolution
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
        """F(X), J(X) (from one call where the problem allows) and the bordered solution, cached."""
        def compute():
            F, J = self.ev.f_and_jacobian(X)
            return FoldPoint(F, J, fold_solve(J[:, :self.N], self.b, self.c))
        return self.cached(X, compute)

    def residual(self, U: np.ndarray, p2: float) -> np.ndarray:
        pt = self._at(np.append(U, p2))
        return np.append(pt.F, pt.sol.g)

    def jacobian(self, U: np.ndarray, p2: float) -> np.ndarray:
        X = np.append(U, p2)
        pt = self._at(X)
        return np.vstack([pt.J, -(pt.sol.w @ self._derivative(X, pt))])

    def _derivative(self, X: np.ndarray, pt: FoldPoint) -> np.ndarray:
        """(∂/∂ε) J(X + ε v̂) along the null vector v (cached with the point)."""
        if pt.D_v is None:
            (pt.D_v,) = self.jacobian_derivatives(X, [pt.sol.v])
        return pt.D_v

    def adapt(self, U: np.ndarray, p2: float) -> None:
        _, sol = self.point(np.append(U, p2))
        self.b = sol.w / np.linalg.norm(sol.w)
        self.c = sol.v / np.linalg.norm(sol.v)
        self.clear()

    # -- codimension-2 test functions and coefficients -------------------------------------
    def null_vectors(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(q, p): unit right and left null vectors of F_u (orientation follows the borders)."""
        _, sol = self.point(X)
        return sol.v / np.linalg.norm(sol.v), sol.w / np.linalg.norm(sol.w)

    def cusp_test(self, U: np.ndarray, p2: float) -> float:
        """pᵀ B(q, q): the quadratic coefficient of the fold, zero at a cusp. With Jacobians exact
        to rounding and no analytic derivatives, B(q, q) = D_v q/|v| from the derivative the
        system's Jacobian already took along v (no call of its own)."""
        X = np.append(U, p2)
        q, p = self.null_vectors(X)
        if self.ev.exact_jacobian and self.ev.problem.derivative is None:
            pt = self._at(X)
            v_norm = float(np.linalg.norm(pt.sol.v))
            return float(p @ (self._derivative(X, pt)[:, :self.N] @ q)) / v_norm
        return float(np.real(p @ MultilinearForms(self.ev, X)(q, q)))

    def bt_test(self, U: np.ndarray, p2: float) -> float:
        """pᵀq: zero where the null vector is also in the range (a Jordan block, BT)."""
        q, p = self.null_vectors(np.append(U, p2))
        return float(p @ q)
