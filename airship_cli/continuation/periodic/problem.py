"""The periodic-orbit problem: an autonomous vector field x' = f(x, λ) whose cycles are continued
in λ. Knows nothing about what the states mean.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..problem import FD_CENTRAL_STEP, Problem

Field = Callable[[np.ndarray, np.ndarray], np.ndarray]
FieldJacobian = Callable[[np.ndarray, np.ndarray], np.ndarray]
Outputs = Callable[[np.ndarray, float], dict[str, np.ndarray]]


@dataclass(frozen=True, eq=False)
class CycleProblem:
    """x' = f(x, λ) with n states.

    ``field(x, lam)`` maps states ``(n, k)`` and parameters ``(k,)`` to ``(n, k)`` (one column per
    point: the collocation evaluates every point of a cycle in one call). ``jacobian(x, lam)``, if
    given, maps the same to ``(k, n, n)`` = ∂f/∂x at each column; otherwise it is taken by central
    differences with steps relative to ``state_scales``. ``outputs(x, lam)``, if given, maps a
    profile ``(n, k)`` to named derived quantities ``{name: (k,)}`` whose extremes are reported per
    cycle.
    """

    field: Field
    n_states: int
    jacobian: FieldJacobian | None = None
    state_names: tuple[str, ...] | None = None
    parameter_name: str = "lambda"
    state_scales: tuple[float, ...] | None = None
    outputs: Outputs | None = None
    parameter_text: Callable[[float], str] | None = None   # as Problem.parameter_text: "5 deg"; None: "%.10g"

    def describe_parameter(self, value: float) -> str:
        """A parameter value as the messages write it."""
        return self.parameter_text(value) if self.parameter_text is not None else f"{value:.10g}"

    def __post_init__(self) -> None:
        if not callable(self.field):
            raise ValueError("CycleProblem.field must be callable as field(x, lam)")
        if not isinstance(self.n_states, int | np.integer) or self.n_states < 1:
            raise ValueError(f"CycleProblem.n_states must be a positive integer, got {self.n_states!r}")
        names = self.state_names or tuple(f"x{i}" for i in range(self.n_states))
        if len(names) != self.n_states or len(set(names)) != len(names):
            raise ValueError("CycleProblem.state_names must be n_states distinct names")
        object.__setattr__(self, "state_names", tuple(str(s) for s in names))
        scales = self.state_scales or (1.0,) * self.n_states
        if len(scales) != self.n_states or not all(np.isfinite(s) and s > 0 for s in scales):
            raise ValueError("CycleProblem.state_scales must hold n_states positive finite numbers")
        object.__setattr__(self, "state_scales", tuple(float(s) for s in scales))

    def f(self, x: np.ndarray, lam: float) -> np.ndarray:
        """f at the columns of ``x`` (n, k), all at the parameter ``lam``."""
        k = x.shape[1]
        out = np.asarray(self.field(x, np.full(k, float(lam))), dtype=float)
        if out.shape != x.shape:
            raise ValueError(f"the vector field returned shape {out.shape}, expected {x.shape}")
        return out

    def dfdx(self, x: np.ndarray, lam: float) -> np.ndarray:
        """∂f/∂x at the columns of ``x``: ``(k, n, n)``."""
        n, k = x.shape
        if self.jacobian is not None:
            return np.asarray(self.jacobian(x, np.full(k, float(lam))), dtype=float).reshape(k, n, n)
        h = FD_CENTRAL_STEP * (np.abs(x) + np.array(self.state_scales)[:, None])  # (n, k)
        cols = np.repeat(x[:, :, None], 2 * n, axis=2)  # (n, k, 2n)
        idx = np.arange(n)
        cols[idx, :, idx] += h
        cols[idx, :, n + idx] -= h
        vals = self.f(cols.reshape(n, -1), lam).reshape(n, k, 2 * n)
        diff = (vals[:, :, :n] - vals[:, :, n:]) / (2.0 * h.T)[None, :, :]  # (n_out, k, n_in)
        return diff.transpose(1, 0, 2)

    def dfdlam(self, x: np.ndarray, lam: float) -> np.ndarray:
        """∂f/∂λ at the columns of ``x`` (n, k), by central differences."""
        d = FD_CENTRAL_STEP * (abs(lam) + 1.0)
        return (self.f(x, lam + d) - self.f(x, lam - d)) / (2.0 * d)

    @classmethod
    def from_problem(cls, problem: Problem, outputs: Outputs | None = None) -> CycleProblem:
        """The vector field of an equilibrium :class:`Problem` without extra unknowns (batched).

        Its single-point Jacobian is not used: batched central differences over all Gauss points
        in one call are several times faster than a Python loop over the points."""
        if problem.n_states != problem.n_unknowns:
            raise ValueError("CycleProblem.from_problem needs a problem whose unknowns are all states")
        if not problem.batched:
            raise ValueError("CycleProblem.from_problem needs a batched problem (residual on columns)")
        return cls(field=problem.residual, n_states=problem.n_states, state_names=problem.unknown_names,
                   parameter_name=problem.parameter_name,
                   state_scales=problem.unknown_scales, outputs=outputs)

