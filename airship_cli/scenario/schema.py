"""The shape of a scenario file (pydantic models; unknown keys are rejected).

This is the syntax only. The meaning (which names exist, how many controls are freed, units) is
checked by :mod:`airship_cli.scenario.build`, which turns a parsed file into a
:class:`~airship_cli.scenario.model.Scenario` in SI units.
"""

from __future__ import annotations

import re
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, StrictBool, StrictInt, field_validator, model_validator

from airship_cli.continuation.kinds import default_detect, selectable_labels

Finite = float  # validated as finite by the model validators below
PROBES_WITH_CURVES = 4   # probe branches per plane of curves when the file does not say (envelope.probes)
MAX_PROBES = 20


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class StepSpec(_Strict):
    """Pseudo-arclength step sizes, in the raw SI space of [unknowns, parameter] (radians, m/s …)."""

    initial: float = Field(gt=0)
    min: float = Field(gt=0)
    max: float = Field(gt=0)


def two_values(value, expected: str):
    """A list given for a pair ``[a, b]`` with another count of values: say what was expected (pydantic's
    own message names the missing item, ``range[1]: required key is missing``)."""
    if isinstance(value, list | tuple) and len(value) != 2:
        raise ValueError(f"expected {expected}, got {len(value)} value{'' if len(value) == 1 else 's'}")
    return value


class ContinuationSpec(_Strict):
    """Which parameter is swept, from where, how far and how finely."""

    parameter: str = Field(min_length=1)
    start: float
    range: tuple[float, float]
    direction: Literal["up", "down", "both"] = "both"
    step: StepSpec | None = None
    max_points: int = Field(default=400, ge=2, le=1_000_000)
    newton_tol: float = Field(default=1e-9, ge=1e-12, lt=1)   # below 1e-12: not reachable in double precision
    detect: list[str] = Field(default_factory=lambda: list(default_detect()))   # kinds of the table of kinds
    stop_at: list[str] = []   # limit events that end the branch, e.g. V_max
    switch_branches: StrictBool = False   # also continue the other branch through every BP found
    max_wall_s: float = Field(default=1800.0, gt=0, le=1e7)   # wall-clock budget of each branch (s)

    @field_validator("range", mode="before")
    @classmethod
    def _bounds(cls, value):
        return two_values(value, "two bounds [min, max]")

    @field_validator("detect")
    @classmethod
    def _selectable_kinds(cls, value: list[str]) -> list[str]:
        valid = selectable_labels()
        unknown = [label for label in value if label not in valid]
        if unknown:
            raise ValueError(f"unknown special-point kind(s) {', '.join(map(repr, unknown))}; "
                             f"expected a list of {', '.join(valid)}")
        return value


class StartSpec(_Strict):
    """An optional starting guess: states and freed controls (unit-suffixed keys)."""

    states: dict[str, float] = {}
    controls: dict[str, float] = {}


class ConditionSpec(_Strict):
    """The flight condition: density or altitude, fixed controls, vehicle overrides."""

    density_kgpm3: float | None = Field(default=None, gt=0)
    altitude_m: float | None = None
    altitude_km: float | None = None
    controls: dict[str, float] = {}
    vehicle: dict[str, float | int | str | StrictBool] = {}


class ModelSpec(_Strict):
    """A generic ODE model instead of the airship: a Python callable ``f(x, params)``."""

    function: str = Field(min_length=3)
    states: list[str] = Field(min_length=1)
    parameters: dict[str, float] = {}
    batched: StrictBool = False
    jacobian: str | None = Field(default=None, min_length=3)   # J(x, params): ∂f/∂x (n, n) or [∂f/∂x | ∂f/∂λ]

    @field_validator("states")
    @classmethod
    def _unique_states(cls, value: list[str]) -> list[str]:
        if len(set(value)) != len(value):
            raise ValueError("state names must be unique")
        return value


class DesignSpec(_Strict):
    """The stability margin of the designed points (tightest, fastest, minimum energy …)."""

    min_damping_ratio: float = Field(default=0.05, ge=-1.0, le=1.0)
    min_decay_rate_per_s: float | None = Field(default=None, ge=0.0)


class CycleSpec(_Strict):
    """Limit cycles born at a Hopf point of the run (open loop: at the Hopf trim's controls)."""

    from_: str | None = Field(default=None, alias="from")   # a Hopf point: H (= H1), H2, main:H1, bp1_up:H1
    from_flight: str | None = Field(default=None, min_length=1)   # or an airship simulate file that settled
    run: str | None = Field(default=None, min_length=1)     # its run (default: its only run)
    phase: str | None = Field(default=None, min_length=1)   # its phase flown at fixed controls (default: the last)
    name: str | None = Field(default=None, pattern=r"^[A-Za-z0-9_.\-]+$")
    ntst: int = Field(default=50, ge=4, le=2000)
    ncol: int = Field(default=4, ge=2, le=7)
    max_points: int = Field(default=100, ge=1, le=100_000)
    offset: float | None = Field(default=None, gt=0)   # |Δparameter| of the first cycle, in the parameter's unit
    step: StepSpec | None = None                         # pseudo-arclength steps of the cycles (SI)
    max_period_factor: float = Field(default=50.0, gt=1)

    @model_validator(mode="after")
    def _one_start(self) -> CycleSpec:
        if (self.from_ is None) == (self.from_flight is None):
            raise ValueError("expected exactly one of 'from' (a Hopf point) and 'from_flight' (a flight file)")
        if self.from_flight is None and (self.run is not None or self.phase is not None):
            raise ValueError("'run' and 'phase' go with 'from_flight'")
        return self

    @field_validator("from_")
    @classmethod
    def _hopf_reference(cls, value: str | None) -> str | None:
        if value is None:
            return value
        if not re.fullmatch(r"([A-Za-z0-9_]+:)?H([1-9][0-9]*)?", value):
            raise ValueError(f"expected a Hopf point of the result: H, H<k> or <branch>:H<k> (e.g. main:H1), "
                             f"got '{value}'")
        return value


class CurveSpec(_Strict):
    """A located point of the run followed in a second parameter (issue 15, docs/scenarios.md)."""

    from_: str = Field(alias="from")    # H, H2, LP1, main:H1, SAT throttle_max
    parameter: str = Field(min_length=1)  # the second parameter's key with its unit (density_kgpm3)
    range: tuple[float, float]            # in that key's unit
    direction: Literal["up", "down", "both"] = "both"
    name: str | None = Field(default=None, pattern=r"^[A-Za-z0-9_.\-]+$")
    max_points: int = Field(default=400, ge=2, le=100_000)
    step: StepSpec | None = None          # pseudo-arclength steps (SI); default: the continuation's

    @field_validator("range", mode="before")
    @classmethod
    def _ends(cls, value):
        return two_values(value, "[from, to]: the second parameter's two ends")


class EnvelopeSpec(_Strict):
    """The envelope figure's extra one-parameter runs (issue 15, docs/scenarios.md): ``probes`` branches
    in the branch parameter at other values of each curve plane's second parameter (0: none)."""

    probes: StrictInt = Field(default=PROBES_WITH_CURVES, ge=0, le=MAX_PROBES)


class ScenarioSpec(_Strict):
    """A whole scenario file."""

    name: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.\-]+$")
    description: str = ""
    vehicle: str | None = None
    model: ModelSpec | None = None
    condition: ConditionSpec = ConditionSpec()
    continuation: ContinuationSpec
    constraints: dict[str, float] = {}
    free: list[str] = []
    limits: dict[str, tuple[float | None, float | None]] = {}
    start: StartSpec | None = None
    design: DesignSpec = DesignSpec()
    curves: list[CurveSpec] = []
    cycles: list[CycleSpec] = []
    envelope: EnvelopeSpec | None = None   # probe branches of the curves' planes (default 4 with curves)
