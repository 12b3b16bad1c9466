"""The two-parameter problem F(u, p1, p2) = 0 and its evaluator.

As for one-parameter branches, u = [n states, extra unknowns] and F[:n] is the vector field:
stability and Hopf points are those of the n×n state block ∂F[:n]/∂u[:n], folds those of the full
N×N ∂F/∂u (for a constrained maneuver the extra unknowns are the freed controls).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ..problem import Evaluator
from .bordered import _dense

Residual2 = Callable[[np.ndarray, float, float], np.ndarray]
Jacobian2 = Callable[[np.ndarray, float, float], np.ndarray]
Derivative = Callable[[np.ndarray, float, float, Sequence[np.ndarray]], np.ndarray]
ValueAndJacobian2 = Callable[[np.ndarray, float, float], tuple[np.ndarray, np.ndarray]]
Directional2 = Callable[[np.ndarray, np.ndarray, np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True, eq=False)
class TwoParameterProblem:
    """F(u, p1, p2) = 0 in the N unknowns u, with two parameters.

    ``residual(u, p1, p2)`` maps ``(N,)`` and two floats to ``(N,)`` (with ``batched=True`` also
    ``(N, k)``, ``(k,)``, ``(k,)`` to ``(N, k)``). ``jacobian(u, p1, p2)``, if given, returns the
    ``(N, N + 2)`` array ``[∂F/∂u | ∂F/∂p1 | ∂F/∂p2]``; with ``batched_jacobian=True`` it also maps
    ``(N, k)``, ``(k,)``, ``(k,)`` to ``(k, N, N + 2)`` (the Jacobians of several points in one call).
    ``derivative(u, p1, p2, vectors)``, if
    given, returns the k-th derivative of F with respect to u applied to the k = len(vectors)
    vectors (complex allowed, 2 ≤ k ≤ 5) as an ``(N,)`` array: the normal-form coefficients (cusp
    coefficient, second Lyapunov coefficient) are then exact to rounding; else they come from
    finite differences (as MATCONT, which wants symbolic derivatives for them).
    ``unknown_scales``/``parameter_scales`` are typical magnitudes (finite-difference steps and
    convergence weights, as :class:`~airship_cli.continuation.Problem`).
    ``value_and_jacobian(u, p1, p2)``, if given, returns ``(F, [∂F/∂u | ∂F/∂p1 | ∂F/∂p2])`` at one
    point from one call (e.g. the value and a compiled complex-step Jacobian): the curves need both
    at every corrector iterate. ``directional(u, p1, p2, v)``, if given, returns the products
    ∂F/∂u · v of columns, ``(N, k)`` from ``(N, k)``, ``(k,)``, ``(k,)``, ``(N, k)`` (real v; e.g.
    complex steps of the residual), exact to rounding like the Jacobian; without it they come
    from the Jacobians.
    """

    residual: Residual2
    n_unknowns: int
    n_states: int | None = None
    jacobian: Jacobian2 | None = None
    derivative: Derivative | None = None
    batched: bool = False
    batched_jacobian: bool = False
    unknown_names: tuple[str, ...] | None = None
    parameter_names: tuple[str, str] = ("p1", "p2")
    unknown_scales: tuple[float, ...] | None = None
    parameter_scales: tuple[float, float] = (1.0, 1.0)
    parameter_texts: tuple[Callable[[float], str] | None, Callable[[float], str] | None] = (None, None)
    value_and_jacobian: ValueAndJacobian2 | None = None
    directional: Directional2 | None = None

    def __post_init__(self) -> None:
        for name in ("residual", "jacobian", "derivative", "value_and_jacobian", "directional"):
            value = getattr(self, name)
            if (value is not None or name == "residual") and not callable(value):
                raise ValueError(f"TwoParameterProblem.{name} must be callable")
        if not isinstance(self.n_unknowns, int | np.integer) or self.n_unknowns < 1:
            raise ValueError(f"TwoParameterProblem.n_unknowns must be a positive integer, got {self.n_unknowns!r}")
        n = self.n_unknowns if self.n_states is None else self.n_states
        if not isinstance(n, int | np.integer) or not 1 <= n <= self.n_unknowns:
            raise ValueError(f"TwoParameterProblem.n_states must be in [1, {self.n_unknowns}], got {n!r}")
        object.__setattr__(self, "n_states", int(n))
        names = self.unknown_names or tuple(f"u{i}" for i in range(self.n_unknowns))
        names = tuple(str(s) for s in names)
        if len(names) != self.n_unknowns or len(set(names)) != len(names):
            raise ValueError("TwoParameterProblem.unknown_names must be n_unknowns distinct names")
        object.__setattr__(self, "unknown_names", names)
        pnames = tuple(str(s) for s in self.parameter_names)
        if len(pnames) != 2 or pnames[0] == pnames[1] or set(pnames) & set(names):
            raise ValueError("TwoParameterProblem.parameter_names must be two distinct names, not unknowns")
        object.__setattr__(self, "parameter_names", pnames)
        scales = self.unknown_scales or (1.0,) * self.n_unknowns
        all_scales = tuple(float(s) for s in (*scales, *self.parameter_scales))
        if len(all_scales) != self.n_unknowns + 2 or not all(np.isfinite(s) and s > 0 for s in all_scales):
            raise ValueError("TwoParameterProblem scales must be n_unknowns + 2 positive finite numbers")

    def scale_vector(self) -> np.ndarray:
        """Typical magnitudes of X = [u, p1, p2] (length N + 2)."""
        scales = self.unknown_scales or (1.0,) * self.n_unknowns
        return np.array([*scales, *self.parameter_scales], dtype=float)


class TwoParameterEvaluator(Evaluator):
    """:class:`~airship_cli.continuation.problem.Evaluator` on X = [u, p1, p2]: F(X), batched
    columns and ``(N, N + 2)`` Jacobians (analytic, else the engine's finite differences)."""

    def __init__(self, problem: TwoParameterProblem, *, central_differences: bool = True,
                 fd_step: float | None = None) -> None:
        super().__init__(problem, central_differences=central_differences, fd_step=fd_step)  # duck-typed
        N, residual, jacobian = self.N, problem.residual, problem.jacobian
        self._residual = lambda ue, p2: residual(ue[:N], ue[N], p2)
        self._jacobian = None if jacobian is None else (lambda ue, p2: jacobian(ue[:N], ue[N], p2))

    def jacobians(self, Xs: np.ndarray) -> np.ndarray:
        """Jacobians at the columns of ``Xs`` as ``(k, N, N + 2)``, in one call when the problem's
        analytic Jacobian is batched."""
        p = self.problem
        if p.jacobian is None and self.central:
            self.n_jacobian_evals += Xs.shape[1]
            return self._differences(Xs, False)[1]
        if p.jacobian is None or not p.batched_jacobian:
            return super().jacobians(Xs)
        self.n_jacobian_evals += Xs.shape[1]
        N = self.N
        return np.asarray(p.jacobian(Xs[:N], Xs[N], Xs[N + 1]), dtype=float)

    @property
    def exact_jacobian(self) -> bool:
        """Whether Jacobians are analytic or complex-step (exact to rounding), not differences."""
        return self.problem.jacobian is not None

    def f_and_jacobian(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(F(X), its ``(N, N + 2)`` Jacobian) with as few calls as the problem allows: one with
        ``value_and_jacobian``, one batched call of the central differences and X, else two."""
        p = self.problem
        if p.value_and_jacobian is not None:
            self.n_function_evals += 1
            self.n_jacobian_evals += 1
            F, J = p.value_and_jacobian(X[:self.N], X[self.N], X[self.N + 1])
            return np.asarray(F, dtype=float), np.asarray(J, dtype=float)
        if p.jacobian is not None or not self.central:
            F = self.f(X)
            return F, self.jacobian(X, F)
        self.n_jacobian_evals += 1
        values, J = self._differences(X[:, None], True)  # the same columns as fd_jacobian's, and X
        return values[:, 2 * X.shape[0]].copy(), J[0]

    def _differences(self, Xs: np.ndarray, with_points: bool) -> tuple[np.ndarray, np.ndarray]:
        """(F at the columns, the (k, N, N + 2) central-difference Jacobians at the k columns of
        ``Xs``): the columns of :meth:`Evaluator.jacobians` (and, ``with_points``, the points
        themselves after them) in one batched call of F, built and differenced by two compiled calls
        (the same numbers)."""
        dense = _dense()
        m, k = Xs.shape
        Xs = np.asarray(Xs, dtype=float)
        cols = np.empty((m, k * (2 * m + with_points)))
        dense.difference_columns(Xs, self.scale, float(self.fd_step), cols)
        values = self.f_batch(cols)
        J = np.empty((k, self.N, m))
        dense.difference_jacobians(values, Xs, self.scale, float(self.fd_step), J)
        return values, J

    def directional(self, Xs: np.ndarray, Vs: np.ndarray) -> np.ndarray:
        """∂F/∂u(X_k) · v_k for the columns X_k of ``Xs`` (N + 2, k) and v_k of ``Vs`` (N, k)."""
        p, N = self.problem, self.N
        if p.directional is not None:
            self.n_function_evals += Xs.shape[1]
            return np.asarray(p.directional(Xs[:N], Xs[N], Xs[N + 1], Vs), dtype=float)
        return np.einsum("kij,jk->ik", self.jacobians(Xs)[:, :, :N], Vs)

    def derivative(self, X: np.ndarray, vectors: Sequence[np.ndarray]) -> np.ndarray | None:
        """The analytic k-th derivative of F in u along ``vectors`` at X, or None."""
        d = self.problem.derivative
        if d is None:
            return None
        return np.asarray(d(X[:self.N], X[self.N], X[self.N + 1], list(vectors)))
