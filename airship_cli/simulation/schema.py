"""The shape of a simulation scenario file (pydantic; unknown keys are rejected).

Syntax only; :mod:`airship_cli.simulation.loader` checks the meaning (names, units, references)
and resolves everything to SI. A simulation file is told apart from a continuation scenario by
its top-level ``kind: simulation``.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, StrictBool, StrictInt

MAX_DURATION_S = 1e7            # s: the longest phase (max_duration_s, time_s)
DEFAULT_MAX_DURATION_S = 36_000.0
# Every run ends: a phase lasts at least MIN_DURATION_S (shorter spans drown in rounding of t and stall
# LSODA), steps are at least MIN_STEP_S, a phase's integration stops at max_wall_s of wall time, and the
# output is at most MAX_SAMPLES samples (about 0.2 GB), estimated from the phases' durations up front.
MIN_DURATION_S = 0.01
MIN_STEP_S = 1e-3
DEFAULT_MAX_WALL_S = 1800.0
MAX_WALL_S = 7 * 86_400.0
MAX_SAMPLES = 1_000_000
# Disturbance bounds: beyond them the flight is meaningless for an airship (a gust or turbulence stronger
# than several times the airspeed, a gust shorter than the time the air takes to pass a fin) and the
# solver's step bound or error control can stall the run.
MAX_WIND_MPS = 100.0            # each component of the steady wind
MAX_GUST_MPS = 50.0             # each component of a gust's peak velocity (as the turbulence intensity)
MIN_GUST_DURATION_S = 0.1
MIN_TURBULENCE_STEP_S = 0.01
WindComponent = Annotated[float, Field(ge=-MAX_WIND_MPS, le=MAX_WIND_MPS)]
GustComponent = Annotated[float, Field(ge=-MAX_GUST_MPS, le=MAX_GUST_MPS)]


def _three_components(value: Any) -> Any:
    """A velocity is a list of 3 components: say so (pydantic would call a short list's last one missing)."""
    if isinstance(value, list | tuple) and len(value) != 3:
        raise ValueError(f"expected 3 components (north, east, down) in m/s, got {len(value)}: {list(value)}")
    return value


WindVelocity = Annotated[tuple[WindComponent, WindComponent, WindComponent], BeforeValidator(_three_components)]
GustVelocity = Annotated[tuple[GustComponent, GustComponent, GustComponent], BeforeValidator(_three_components)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class PickSpec(BaseModel):
    """Which trim of a branch: ``parameter[_unit]`` (or the parameter's own key), ``special``,
    ``designed`` or ``point``. Unit-suffixed keys are checked by the loader."""

    model_config = ConfigDict(extra="allow", allow_inf_nan=False)

    special: str | None = Field(default=None, min_length=1)
    designed: str | None = Field(default=None, min_length=1)
    point: int | None = None
    index: int = Field(default=0, ge=0)
    allow_unstable: StrictBool = False


class CycleStartSpec(_Strict):
    """A point of a stored limit cycle: ``/cycles/<name>`` of a result file, its cycle ``index`` (row)
    and the ``phase`` in [0, 1) of its period."""

    name: str = Field(min_length=1)
    index: int = Field(default=0, ge=0)
    phase: float = Field(default=0.0, ge=0.0, lt=1.0)


class TrimSpec(_Strict):
    """A trim from a continuation scenario (run on the spot) or from a continuation result file, or
    (``result`` + ``cycle``) a point of a stored limit cycle with the controls it is flown at."""

    scenario: str | None = Field(default=None, min_length=1)
    result: str | None = Field(default=None, min_length=1)
    branch: str = Field(default="main", min_length=1)
    pick: PickSpec | None = None
    at: dict[str, float] | None = None
    cycle: CycleStartSpec | None = None


class ScheduleSpec(_Strict):
    """Controls interpolated along a branch against density or altitude, or a table against time."""

    scenario: str | None = Field(default=None, min_length=1)
    result: str | None = Field(default=None, min_length=1)
    branch: str = Field(default="main", min_length=1)
    against: Literal["density", "altitude", "time"] = "density"
    range: tuple[float, float] | None = None
    table: dict[str, list[float]] | None = None


class HoldSpec(_Strict):
    """Keep the controls applied at the end of the previous phase (the initial trim's at first)."""


class CrossingSpec(_Strict):
    """``{value: 16500, direction: up}``: the long form of an end condition (a number is the short form)."""

    value: float
    direction: Literal["up", "down", "any"] | None = None


class PhaseSpec(_Strict):
    name: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.\-]+$")
    hold: HoldSpec | None = None
    switch: TrimSpec | None = None
    schedule: ScheduleSpec | None = None
    until: dict[str, Any] = Field(min_length=1)   # number or CrossingSpec, checked by the loader
    # default: ≥ time_s
    max_duration_s: float = Field(default=DEFAULT_MAX_DURATION_S, ge=MIN_DURATION_S, le=MAX_DURATION_S)
    settle_s: float | None = Field(default=None, ge=0)


class InitialSpec(_Strict):
    trim: TrimSpec
    altitude_m: float | None = Field(default=None, ge=-900.0, le=85_000.0)
    heading_deg: float = 0.0
    position_m: tuple[float, float] = (0.0, 0.0)
    offset: dict[str, float] = {}


class WindSpec(_Strict):
    velocity_mps: WindVelocity


class GustSpec(_Strict):
    start_s: float = Field(ge=0)
    duration_s: float = Field(ge=MIN_GUST_DURATION_S, le=MAX_DURATION_S)
    velocity_mps: GustVelocity


class TurbulenceSpec(_Strict):
    model: Literal["dryden"] = "dryden"
    intensity_mps: float = Field(ge=0, le=50)
    scale_length_m: float = Field(default=533.0, gt=0, le=1e5)
    seed: StrictInt = 0
    step_s: float = Field(default=0.5, ge=MIN_TURBULENCE_STEP_S, le=10)


class DisturbanceSpec(_Strict):
    wind: WindSpec | None = None
    gusts: list[GustSpec] = []
    turbulence: TurbulenceSpec | None = None


class OutputSpec(_Strict):
    sample_rate_hz: float = Field(default=1.0, gt=0, le=1000)


class IntegratorSpec(_Strict):
    method: Literal["RK45", "DOP853", "LSODA", "Radau", "BDF"] = "LSODA"
    rtol: float = Field(default=1e-8, gt=0, lt=1)
    atol: float = Field(default=1e-9, gt=0, lt=1)
    max_step_s: float = Field(default=60.0, ge=MIN_STEP_S, le=MAX_DURATION_S)
    max_wall_s: float = Field(default=DEFAULT_MAX_WALL_S, gt=0, le=MAX_WALL_S)   # wall time of one phase
    rhs: Literal["fast", "reference"] = "fast"     # reference: the model's own numpy function (slower)


class SimulationSpec(_Strict):
    kind: Literal["simulation"]
    name: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.\-]+$")
    description: str = ""
    initial: InitialSpec
    phases: list[PhaseSpec] = Field(min_length=1, max_length=100)
    disturbances: DisturbanceSpec = DisturbanceSpec()
    output: OutputSpec = OutputSpec()
    integrator: IntegratorSpec = IntegratorSpec()
    saturate: StrictBool = True
