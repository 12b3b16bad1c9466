"""Results of the engine: stop reasons, special points, per-point records and the branch."""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np


class StopReason(enum.Enum):
    """Why a branch ended."""

    MAX_POINTS = "max_points"
    PARAMETER_MIN = "parameter_min"
    PARAMETER_MAX = "parameter_max"
    CLOSED_BRANCH = "closed_branch"
    MIN_STEP = "min_step"
    EVENT = "event"
    INTERRUPTED = "interrupted"
    NON_FINITE = "non_finite"   # the model gave NaN/inf where the branch went on
    MAX_WALL = "max_wall"       # the branch used up its wall-clock budget (ContinuationSettings.max_wall_s)


@dataclass(frozen=True)
class CorrectionInfo:
    """What :func:`correct` did."""

    iterations: int
    residual_norm: float
    n_function_evals: int
    converged: bool = True


@dataclass(frozen=True, eq=False)
class SpecialPoint:
    """A located special point.

    ``kind`` is the label of its row in the table of kinds (:mod:`.kinds`): ``"LP"`` (fold),
    ``"H"`` (Hopf), ``"BP"`` (branch point) or a user event's kind; ``name`` is the event's name or
    the kind. ``index`` is the index, in the branch arrays, of the last point before it: located
    special points are inserted into the branch, so the point itself is at ``index + 1``.
    ``precision`` is the smaller of |Δλ| of the last location step and the λ width of the final
    bracket (0 where the test function vanished exactly) and ``converged`` says whether the
    location met ``location_tol``. ``data`` holds the fields of its own the kind records
    (``Kind.records``; SI), set only where the location could solve a point: at Hopf points
    ``frequency`` ω, ``period`` 2π/ω and ``lyapunov`` (first Lyapunov coefficient; < 0
    supercritical, > 0 subcritical; absent when not computed), also read as the properties of
    those names (None when absent).
    ``tangent`` is the branch tangent [du, dλ] there (used by :func:`switch_branch`).
    """

    kind: str
    name: str
    index: int
    parameter: float
    unknowns: np.ndarray
    eigenvalues: np.ndarray
    converged: bool
    precision: float
    n_unstable_before: int
    n_unstable_after: int
    data: Mapping[str, float] = field(default_factory=dict)
    tangent: np.ndarray | None = None
    iterations: int = 0

    @property
    def frequency(self) -> float | None:
        return self.data.get("frequency")

    @property
    def period(self) -> float | None:
        return self.data.get("period")

    @property
    def lyapunov(self) -> float | None:
        return self.data.get("lyapunov")

    @property
    def criticality(self) -> str | None:
        """"supercritical", "subcritical" or None, from the sign of the Lyapunov coefficient."""
        if self.lyapunov is None or not np.isfinite(self.lyapunov):
            return None
        return "supercritical" if self.lyapunov < 0 else "subcritical"


@dataclass(slots=True)
class BranchPoint:
    """One point as reported to a callback or by :func:`iter_branch`.

    ``index`` is its index in the final branch arrays; ``special`` is set for inserted special
    points and None for regular ones.
    """

    index: int
    parameter: float
    unknowns: np.ndarray
    eigenvalues: np.ndarray
    n_unstable: int
    stable: bool
    step: float
    newton_iterations: int
    special: SpecialPoint | None = None


@dataclass(eq=False)
class Branch:
    """A computed branch: regular points and the located special points, in arclength order.

    ``special_mask[i]`` is True where point i is an inserted special point. ``eigenvalues`` are
    those of ∂F[:n]/∂u[:n], sorted by descending real part (a complex pair: +ω first).
    """

    parameter: np.ndarray
    unknowns: np.ndarray
    eigenvalues: np.ndarray
    n_unstable: np.ndarray
    stable: np.ndarray
    tangents: np.ndarray
    special_mask: np.ndarray
    special_points: list[SpecialPoint]
    stop_reason: StopReason
    message: str
    n_function_evals: int
    n_jacobian_evals: int
    n_newton_iterations: int
    unknown_names: tuple[str, ...]
    parameter_name: str
    n_states: int
    steps: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def __len__(self) -> int:
        return int(self.parameter.shape[0])

    @property
    def n_points(self) -> int:
        """Number of regular (not inserted) points."""
        return int(np.count_nonzero(~self.special_mask))

    def states(self) -> np.ndarray:
        return self.unknowns[:, :self.n_states]

    def special(self, kind: str | None = None) -> list[SpecialPoint]:
        """Special points, optionally of one kind."""
        return [s for s in self.special_points if kind is None or s.kind == kind]

    def column(self, name: str) -> np.ndarray:
        """Values of the unknown (or the parameter) called ``name`` along the branch."""
        if name == self.parameter_name:
            return self.parameter
        try:
            return self.unknowns[:, self.unknown_names.index(name)]
        except ValueError:
            raise KeyError(f"no unknown named {name!r}; have {', '.join(self.unknown_names)}") from None
