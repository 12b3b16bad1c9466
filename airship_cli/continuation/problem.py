"""The problem protocol: F(u, λ) = 0 with u = [n states, extra unknowns], and its evaluator.

:class:`Problem` describes the user's system and nothing else. :class:`Evaluator` is the engine's
view of it: residuals and Jacobians on the extended vector X = [u, λ], function-evaluation counts,
and finite-difference Jacobians whose steps are relative to each unknown's scale.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

Residual = Callable[[np.ndarray, float], np.ndarray]
Jacobian = Callable[[np.ndarray, float], np.ndarray]

_EPS = np.finfo(float).eps
FD_CENTRAL_STEP = _EPS ** (1.0 / 3.0)
FD_FORWARD_STEP = _EPS ** 0.5


@dataclass(frozen=True, eq=False)
class Problem:
    """A continuation problem F(u, λ) = 0 in the N unknowns u and the parameter λ.

    ``u[:n_states]`` are the states x and ``F[:n_states]`` is the vector field f(x, ...), so that
    stability is judged from the eigenvalues of ∂F[:n]/∂u[:n] only; the remaining unknowns (for an
    airship, the freed controls) have the remaining equations (the constraints).

    ``residual(u, lam)`` maps ``(N,)`` and a float to ``(N,)``. With ``batched=True`` it must also
    map ``(N, k)`` and ``(k,)`` to ``(N, k)`` (broadcast over the trailing axis); finite-difference
    Jacobians then cost one call. The arrays handed to ``residual`` are the engine's own, reused (a
    Newton iterate, a stencil's columns): it must not keep them. ``jacobian(u, lam)``, if given,
    returns the ``(N, N+1)`` array ``[∂F/∂u | ∂F/∂λ]``. ``unknown_scales`` are typical magnitudes of
    the unknowns (default 1): they set finite-difference steps ``δ·(|u_j| + scale_j)`` and the weights
    of the convergence norm ``max_j |Δu_j| / (|u_j| + scale_j)``, so that no single component
    dominates a tolerance.
    """

    residual: Residual
    n_unknowns: int
    n_states: int | None = None
    jacobian: Jacobian | None = None
    batched: bool = False
    unknown_names: tuple[str, ...] | None = None
    parameter_name: str = "lambda"
    unknown_scales: tuple[float, ...] | None = None
    parameter_scale: float = 1.0
    # how people read a value of the parameter in messages ("5 deg" for 0.0873 rad); None: "%g" of the value
    parameter_text: Callable[[float], str] | None = None

    def describe_parameter(self, value: float, spec: str = "g") -> str:
        """A parameter value as the messages write it (``parameter_text``, else formatted by ``spec``)."""
        return self.parameter_text(value) if self.parameter_text is not None else format(float(value), spec)

    def __post_init__(self) -> None:
        if not callable(self.residual):
            raise ValueError("Problem.residual must be callable as residual(u, lam)")
        if self.jacobian is not None and not callable(self.jacobian):
            raise ValueError("Problem.jacobian must be None or callable as jacobian(u, lam)")
        if not isinstance(self.n_unknowns, int | np.integer) or self.n_unknowns < 1:
            raise ValueError(f"Problem.n_unknowns must be a positive integer, got {self.n_unknowns!r}")
        n_states = self.n_unknowns if self.n_states is None else self.n_states
        if not isinstance(n_states, int | np.integer) or not 1 <= n_states <= self.n_unknowns:
            raise ValueError(f"Problem.n_states must be an integer in [1, n_unknowns={self.n_unknowns}],"
                             f" got {self.n_states!r}")
        object.__setattr__(self, "n_states", int(n_states))
        names = self.unknown_names
        if names is None:
            names = tuple(f"u{i}" for i in range(self.n_unknowns))
        names = tuple(str(s) for s in names)
        if len(names) != self.n_unknowns:
            raise ValueError(f"Problem.unknown_names has {len(names)} names for {self.n_unknowns} unknowns")
        if len(set(names)) != len(names):
            raise ValueError("Problem.unknown_names must be distinct")
        object.__setattr__(self, "unknown_names", names)
        if self.unknown_scales is not None:
            scales = tuple(float(s) for s in self.unknown_scales)
            if len(scales) != self.n_unknowns or not all(np.isfinite(s) and s > 0 for s in scales):
                raise ValueError("Problem.unknown_scales must hold n_unknowns positive finite numbers")
            object.__setattr__(self, "unknown_scales", scales)
        if not (np.isfinite(self.parameter_scale) and self.parameter_scale > 0):
            raise ValueError("Problem.parameter_scale must be a positive finite number")

    def scale_vector(self) -> np.ndarray:
        """Typical magnitudes of X = [u, λ] (length N + 1)."""
        scales = self.unknown_scales or (1.0,) * self.n_unknowns
        return np.array([*scales, self.parameter_scale], dtype=float)


class _Stencil:
    """A finite-difference stencil's columns (``(m, width)``, each X with one entry moved), the views the
    residual is called on, and the flat positions of the entries X_j + h_j and (central) X_j − h_j."""

    __slots__ = ("columns", "flat", "states", "parameters", "diagonal", "second")

    def __init__(self, m: int, width: int) -> None:
        self.columns = np.empty((m, width))
        self.flat = self.columns.reshape(-1)   # a view of the same memory
        self.states, self.parameters = self.columns[:-1], self.columns[-1]
        self.diagonal = np.arange(m) * (width + 1)
        self.second = self.diagonal + m


class Evaluator:
    """Counts evaluations and provides F(X), F on a batch of columns, and the Jacobian at X.

    X is the extended vector [u, λ]; ``jacobian(X)`` returns ``(N, N+1)``.
    """

    def __init__(self, problem: Problem, *, central_differences: bool = True,
                 fd_step: float | None = None) -> None:
        self.problem = problem
        self.N = problem.n_unknowns
        self.n = problem.n_states
        self.scale = problem.scale_vector()
        self.central = central_differences
        self.fd_step = fd_step if fd_step is not None else (
            FD_CENTRAL_STEP if central_differences else FD_FORWARD_STEP)
        self.n_function_evals = 0
        self.n_jacobian_evals = 0
        self.n_newton_iterations = 0
        self._residual = problem.residual
        self._jacobian = problem.jacobian
        self._stencils: dict[int, _Stencil] = {}

    # -- residuals -------------------------------------------------------------------------
    def f(self, X: np.ndarray) -> np.ndarray:
        self.n_function_evals += 1
        return np.asarray(self._residual(X[:-1], X[-1]), dtype=float)

    def f_checked(self, X: np.ndarray) -> np.ndarray:
        """F(X) with a shape check, for the first evaluation of a run."""
        out = self.f(X)
        if out.shape != (self.N,):
            raise ValueError(f"the residual returned shape {out.shape}, expected ({self.N},)")
        return out

    def f_batch(self, Xs: np.ndarray) -> np.ndarray:
        """F at the columns of ``Xs`` (shape ``(N+1, k)``), in one call when the model is batched."""
        return self._f_columns(Xs[:-1], Xs[-1], Xs.shape[1])

    def _f_columns(self, U: np.ndarray, lam: np.ndarray, k: int) -> np.ndarray:
        """F at the k columns of ``U`` (``(N, k)``) with the parameters ``lam`` (``(k,)``)."""
        self.n_function_evals += k
        if self.problem.batched:
            out = np.asarray(self._residual(U, lam), dtype=float)
            if out.shape != (self.N, k):
                raise ValueError(f"the batched residual returned shape {out.shape}, expected ({self.N}, {k})")
            return out
        out = np.empty((self.N, k))
        for j in range(k):
            out[:, j] = self._residual(U[:, j], lam[j])
        return out

    # -- Jacobians -------------------------------------------------------------------------
    def jacobian(self, X: np.ndarray, f0: np.ndarray | None = None) -> np.ndarray:
        """``[∂F/∂u | ∂F/∂λ]`` at X: analytic when the problem has one, else finite differences."""
        self.n_jacobian_evals += 1
        if self._jacobian is not None:
            return np.asarray(self._jacobian(X[:-1], X[-1]), dtype=float)
        return self.fd_jacobian(X, f0)

    def jacobians(self, Xs: np.ndarray) -> np.ndarray:
        """Jacobians at the columns of ``Xs`` as ``(k, N, N+1)``; finite differences of all
        columns take one batched call."""
        k = Xs.shape[1]
        self.n_jacobian_evals += k
        if self._jacobian is not None:
            jac = self._jacobian
            return np.array([jac(Xs[:-1, j], Xs[-1, j]) for j in range(k)], dtype=float)
        m = Xs.shape[0]
        h = self.fd_step * (np.abs(Xs) + self.scale[:, None])  # (m, k)
        plus, minus = Xs + h, Xs - h
        n_side = m if self.central else 0
        cols = np.empty((m, k, m + n_side))
        cols[:] = Xs[:, :, None]
        idx = np.arange(m)
        cols[idx, :, idx] = plus
        if self.central:
            cols[idx, :, m + idx] = minus
        values = self.f_batch(cols.reshape(m, -1)).reshape(self.N, k, m + n_side)
        if self.central:
            diff = (values[:, :, :m] - values[:, :, m:]) / (plus - minus).T[None, :, :]
        else:
            base = self.f_batch(Xs)
            diff = (values - base[:, :, None]) / (plus - Xs).T[None, :, :]
        return np.ascontiguousarray(diff.transpose(1, 0, 2))

    def fd_jacobian(self, X: np.ndarray, f0: np.ndarray | None = None) -> np.ndarray:
        """Finite-difference Jacobian, steps ``δ·(|X_j| + scale_j)`` (central unless configured).

        The stencil's columns live in a buffer of this evaluator, refilled at each call (the residual
        must not keep its input: the engine's corrector also hands it views it later overwrites)."""
        m = X.shape[0]
        stencil = self._stencils.get(m) or self._stencil(m)
        h = np.add(np.abs(X), self.scale)
        h *= self.fd_step        # δ·(|X_j| + scale_j), the same bits as fd_step * (abs(X) + scale)
        plus = X + h
        stencil.columns[:] = X[:, None]
        stencil.flat[stencil.diagonal] = plus
        if self.central:
            minus = X - h
            stencil.flat[stencil.second] = minus
            values = self._f_columns(stencil.states, stencil.parameters, 2 * m)
            J = values[:, :m] - values[:, m:]
            J /= plus - minus
            return J
        h = plus - X  # exactly representable steps
        if f0 is None:
            f0 = self.f(X)
        J = self._f_columns(stencil.states, stencil.parameters, m) - f0[:, None]
        J /= h
        return J

    def _stencil(self, m: int) -> _Stencil:
        """The (m, 2m) central (or (m, m) forward) stencil buffer of an X of length m."""
        self._stencils[m] = _Stencil(m, 2 * m if self.central else m)
        return self._stencils[m]

    def weights(self, X: np.ndarray) -> np.ndarray:
        """Weights of the convergence norm, 1 / (|X_j| + scale_j)."""
        return 1.0 / (np.abs(X) + self.scale)
