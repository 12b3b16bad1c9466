"""A validated scenario: every name resolved, every number in SI units and radians."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Literal

from airship_cli.continuation.kinds import default_detect
from airship_cli.units import Unit

LIMIT_SLACK = 1e-9  # relative: bounds reached by located points hold to rounding

ParameterKind = Literal["control", "density", "altitude", "constraint", "model"]


@dataclass(frozen=True)
class Quantity:
    """A named quantity with its dimension and the unit the user wrote it in."""

    name: str
    dimension: str
    unit: Unit

    @property
    def key(self) -> str:
        """The unit-suffixed key (``beta_deg``)."""
        return self.name if not self.unit.suffix else f"{self.name}_{self.unit.suffix}"

    def to_user(self, value_si: float) -> float:
        return value_si / self.unit.to_si


@dataclass(frozen=True)
class Parameter:
    """The continuation parameter: what it is, where it starts and its bounds (SI)."""

    quantity: Quantity
    kind: ParameterKind
    start: float
    minimum: float
    maximum: float

    @property
    def name(self) -> str:
        return self.quantity.name


@dataclass(frozen=True)
class Constraint:
    """Output ``quantity`` held at ``value`` (SI)."""

    quantity: Quantity
    value: float


@dataclass(frozen=True)
class Limit:
    """Bounds (SI) on a control, state or output that mark feasibility."""

    quantity: Quantity
    lower: float = -math.inf
    upper: float = math.inf

    def holds(self, value: Any) -> Any:
        """True within the bounds; a point on a bound (to rounding, e.g. a located end) holds."""
        slack_lo = LIMIT_SLACK * max(1.0, abs(self.lower)) if math.isfinite(self.lower) else 0.0
        slack_hi = LIMIT_SLACK * max(1.0, abs(self.upper)) if math.isfinite(self.upper) else 0.0
        return (value >= self.lower - slack_lo) & (value <= self.upper + slack_hi)


@dataclass(frozen=True)
class Steps:
    initial: float
    min: float
    max: float


@dataclass(frozen=True)
class CycleRequest:
    """Limit cycles from the Hopf point ``source`` (``main:H1`` …), stored as ``/cycles/<name>``;
    ``offset`` (SI, NaN: the engine's default) is |Δparameter| of the first cycle."""

    source: str
    name: str
    ntst: int = 50
    ncol: int = 4
    max_points: int = 100
    offset: float = float("nan")
    steps: Steps | None = None
    max_period_factor: float = 50.0
    flight: str = ""     # from_flight: the resolved path of an airship simulate file ("" : from a Hopf point)
    run: str = ""        # its run ("" : its only one)
    phase: str = ""      # its phase ("" : the last)
    key: str = ""        # "cycles[i]": where the entry is, for messages


@dataclass(frozen=True)
class AirshipSystem:
    """The airship: a vehicle, the fixed controls and the density when it is not swept."""

    vehicle: Any  # airship_cli.model.Vehicle
    fixed_controls: dict[str, float]
    density: float | None
    input_files: tuple[str, ...] = ()   # files the system was built from (the vehicle file)


@dataclass(frozen=True)
class GenericSystem:
    """A user ODE ``f(x, params) -> dx/dt`` with named states and parameters."""

    function: Callable[..., Any]
    function_ref: str
    state_names: tuple[str, ...]
    parameters: dict[str, float]
    batched: bool
    input_files: tuple[str, ...] = ()   # the Python file of the function, when it has one
    jacobian: Callable[..., Any] | None = None   # the user's ∂f/∂x (model.jacobian), when given
    jacobian_ref: str | None = None


@dataclass(frozen=True)
class Scenario:
    """Everything a continuation run needs, validated."""

    name: str
    description: str
    source: str
    text: str
    system: AirshipSystem | GenericSystem
    parameter: Parameter
    constraints: tuple[Constraint, ...] = ()
    free: tuple[str, ...] = ()
    limits: tuple[Limit, ...] = ()
    start_states: dict[str, float] = field(default_factory=dict)
    start_controls: dict[str, float] = field(default_factory=dict)
    direction: Literal["up", "down", "both"] = "both"
    steps: Steps | None = None
    max_points: int = 400
    newton_tol: float = 1e-9
    detect: tuple[str, ...] = field(default_factory=default_detect)   # labels of the table of kinds
    stop_at: tuple[str, ...] = ()
    switch_branches: bool = False
    max_wall_s: float = 1800.0               # wall-clock budget of each branch (s): stop reason MAX_WALL
    min_damping_ratio: float = 0.05          # designed points: least-damped mode's damping ratio at least
    min_decay_rate: float = float("nan")     # … or max Re λ ≤ −this (1/s); NaN: not used
    curves: tuple = ()                       # scenario.curves.CurveRequest entries (issue 15), after the branches
    cycles: tuple[CycleRequest, ...] = ()    # limit cycles from Hopf points, after the branches
    probes: int = 0                          # probe branches per plane of curves (envelope.probes), after them

    def limit_event_names(self) -> list[str]:
        """Names of the saturation events the limits create (``V_max``, ``rudder_min`` …)."""
        names = []
        for limit in self.limits:
            if math.isfinite(limit.lower):
                names.append(f"{limit.quantity.name}_min")
            if math.isfinite(limit.upper):
                names.append(f"{limit.quantity.name}_max")
        return names

    @property
    def is_airship(self) -> bool:
        return isinstance(self.system, AirshipSystem)
