"""The record types of every result file, as plain data: what the producers return, the files store and the
plots read (the readers of :mod:`airship_cli.results` give the same objects back).

``results/`` is the sink of the data flow: it imports no producer (maneuver, simulation, batch, calibration);
the producers import these types from here (their old names, e.g. ``airship_cli.simulation.result``, are
re-exports). Every run shares one :class:`RunHeader` (the tool, the scenario and vehicle text, the time);
the schema version and kind are the file's (:mod:`airship_cli.results.h5io`). Beside each record type
whose group is written generically stands its :class:`~airship_cli.results.layout.Layout` (``BRANCH_LAYOUT``,
``RUN_LAYOUT``): a new dataset of a record is its field here and one row in its layout. The records of two-parameter
curves and of limit cycles are in :mod:`airship_cli.results.records_curves`. A special point's own fields
(a Hopf point's frequency …) are data of its kind (:mod:`airship_cli.continuation.kinds`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from airship_cli.columns import NamedColumns
from airship_cli.results.layout import Attr, Column, Layout, Table
from airship_cli.results.records_curves import ManeuverCurve, ManeuverCycles

# the units of a simulated phase's metrics and of a run's (SI; /simulations/<run>/phases/metrics, summary)
METRIC_UNITS = {
    "duration": "s", "altitude_start": "m", "altitude_end": "m", "altitude_change": "m", "density_end": "kg/m^3",
    "mean_airspeed": "m/s", "lateral_excursion": "m", "radius_measured": "m", "radius_trim": "m",
    "radius_path": "m", "departure_max": "1", "departure_end": "1", "distance_end": "m",
    "along_track_distance": "m", "horizontal_excursion": "m",
}


@dataclass(frozen=True)
class RunHeader:
    """What every run's file says about the run: the tool that wrote it, the scenario and vehicle text it
    ran, when, its warnings and wall time, and whether it is complete (False: interrupted by Ctrl-C or a
    wall-clock budget, ``incomplete_reason`` "interrupted" or "max_wall"; the file holds what was computed)."""

    scenario_name: str
    scenario_text: str
    vehicle_text: str
    tool_version: str
    created_utc: str
    warnings: tuple[str, ...] = ()
    elapsed_s: float = 0.0
    complete: bool = True
    incomplete_reason: str = ""


# -- continuation (airship continue) ------------------------------------------------------------


@dataclass(frozen=True)
class SpecialPointRecord:
    """A located special point: a bifurcation (LP, H, BP), a saturation/user event (SAT, USER) or
    any kind of the table of kinds (:mod:`airship_cli.continuation.kinds`).

    ``data`` holds the fields of its own the kind records (``Kind.records``, SI; NaN where the
    location could not compute one), e.g. a Hopf point's ``frequency`` (rad/s), ``period`` (s) and
    ``lyapunov`` (first Lyapunov coefficient), also read as the properties of those names (NaN
    when absent)."""

    kind: str
    name: str
    index: int                 # index of the last branch point before it; the point itself is at index + 1
    parameter: float           # SI
    states: np.ndarray         # (n,)
    controls: np.ndarray       # (m,)  (empty for generic models)
    outputs: np.ndarray        # (k,)
    data: Mapping[str, float] = field(default_factory=dict)   # the kind's own fields (SI)
    precision: float = float("nan")   # |Δλ| of the last location step (SI)
    converged: bool = False
    n_unstable_before: int = -1
    n_unstable_after: int = -1

    def value(self, name: str) -> float:
        """The recorded field ``name`` (NaN when the point has none)."""
        return float(self.data.get(name, math.nan))

    @property
    def frequency(self) -> float:
        return self.value("frequency")

    @property
    def period(self) -> float:
        return self.value("period")

    @property
    def lyapunov(self) -> float:
        return self.value("lyapunov")

    @property
    def criticality(self) -> str:
        """"supercritical" or "subcritical" from the sign of the first Lyapunov coefficient ("" :
        none recorded)."""
        if not np.isfinite(self.lyapunov):
            return ""
        return "subcritical" if self.lyapunov > 0 else "supercritical"


@dataclass(frozen=True)
class DesignMargin:
    """The margin a designed point needs: its least-damped mode has a damping ratio of at least
    ``min_damping_ratio``, or every eigenvalue has Re λ ≤ −``min_decay_rate`` (1/s; NaN: not used)."""

    min_damping_ratio: float = 0.05
    min_decay_rate: float = float("nan")


NO_MARGIN = DesignMargin(min_damping_ratio=-1.0)     # every trim qualifies (damping ratios lie in [−1, 1])


@dataclass(frozen=True)
class TrimBranch(NamedColumns):
    """One branch of equilibria (trims) with everything the tool derives along it."""

    name: str
    parameter_name: str
    parameter_unit: str        # SI label
    parameter: np.ndarray      # (N,)
    state_names: tuple[str, ...]
    state_units: tuple[str, ...]
    states: np.ndarray         # (N, n)
    control_names: tuple[str, ...]
    control_units: tuple[str, ...]
    controls: np.ndarray       # (N, m)
    output_names: tuple[str, ...]
    output_units: tuple[str, ...]
    outputs: np.ndarray        # (N, k)
    eigenvalues: np.ndarray    # (N, n) complex
    n_unstable: np.ndarray     # (N,)
    stable: np.ndarray         # (N,) bool
    feasible: np.ndarray       # (N,) bool
    special_points: tuple[SpecialPointRecord, ...] = ()
    free: tuple[str, ...] = ()
    stop_reason: str = ""
    message: str = ""
    n_function_evals: int = 0
    n_newton_iterations: int = 0
    elapsed_s: float = 0.0
    # stability with the altitude mode (airship only; None for generic models and older files):
    # the 9 eigenvalues of [x, h] with ρ(h) from ISA and ḣ = V sin γ, at fixed controls
    eigenvalues_altitude: np.ndarray | None = None     # (N, 9) complex, 1/s
    stable_altitude: np.ndarray | None = None          # (N,) bool
    # designed points: the stability margin they need and where the aerodynamic model is valid
    design_margin: DesignMargin = field(default_factory=lambda: DesignMargin())
    aero_valid: np.ndarray | None = None               # (N,) bool, |α|, |β| within the vehicle's limits

    def __len__(self) -> int:
        return int(self.parameter.size)

    @property
    def has_altitude_mode(self) -> bool:
        return self.eigenvalues_altitude is not None and self.stable_altitude is not None

    @property
    def stable_fixed_density_only(self) -> np.ndarray:
        """(N,) True where a trim is stable at fixed density (the paper's) but not with the altitude mode."""
        stable = np.asarray(self.stable, dtype=bool)
        if not self.has_altitude_mode:
            return np.zeros_like(stable)
        return stable & ~np.asarray(self.stable_altitude, dtype=bool)

    def column(self, name: str) -> tuple[np.ndarray, str]:
        """Values (SI) and SI unit label of any stored quantity, by name."""
        if name == self.parameter_name or name == "parameter":
            return self.parameter, self.parameter_unit
        return self.table_column(name)

    def quantity_names(self) -> list[str]:
        return [self.parameter_name, *self.table_names()]


# a branch's group (besides its parameter, special points, altitude mode and design data): its trims,
# their spectra and stability, and how the engine ended it
BRANCH_LAYOUT = Layout(
    tables=(Table("states", "state_names", "state_units"), Table("controls", "control_names", "control_units"),
            Table("outputs", "output_names", "output_units")),
    columns=(Column("eigenvalues", complex, "1/s"), Column("n_unstable", np.int64), Column("stable", bool),
             Column("feasible", bool)),
    attrs=(Attr("free", tuple, ()), Attr("stop_reason"), Attr("message"), Attr("n_function_evals", int, 0),
           Attr("n_newton_iterations", int, 0), Attr("elapsed_s", float, 0.0)))


@dataclass(frozen=True)
class ProbeBranch(TrimBranch):
    """A probe branch of an envelope (issue 15): a branch in the branch parameter at another value of a
    curve plane's second parameter, started from a curve's trim there; ``/probes/<name>`` stores it as a
    branch with the second parameter's name (``density``, ``beta_target``), value (SI) and unit, and the
    curve point it started from (``source``)."""

    second_name: str = ""
    second_value: float = math.nan
    second_unit: str = ""
    source: str = ""


@dataclass(frozen=True)
class ContinuationResult(RunHeader):
    """A whole `airship continue` run: the header, its branches, and the limit cycles (scenario key
    ``cycles:``) and two-parameter curves (``curves:``) computed from its special points, by name; the
    probe branches of the curves' planes (``envelope.probes``) by name."""

    branches: dict[str, TrimBranch] = field(default_factory=dict)
    cycles: dict[str, ManeuverCycles] = field(default_factory=dict)
    curves: dict[str, ManeuverCurve] = field(default_factory=dict)
    probes: dict[str, ProbeBranch] = field(default_factory=dict)


# -- simulation (airship simulate) -------------------------------------------------------------


@dataclass(frozen=True)
class PhaseRecord:
    """One phase of a simulated maneuver and why it ended."""

    name: str
    kind: str            # "hold", "switch", "schedule"
    t_start: float       # s
    t_end: float         # s
    end_reason: str      # e.g. "time", "altitude_m >= 16500", "failed: ..."
    status: str = "ok"   # ok, incomplete (max duration before the end condition), failed
    metrics: dict[str, float] = field(default_factory=dict)   # SI; see METRIC_UNITS
    notes: tuple[str, ...] = ()                               # saturation, departure, infeasible branch


@dataclass(frozen=True)
class SimulationRun(NamedColumns):
    """A simulated trajectory sampled at a fixed rate."""

    name: str
    time: np.ndarray                 # (N,) s
    state_names: tuple[str, ...]     # the 12 states
    state_units: tuple[str, ...]
    states: np.ndarray               # (N, 12)
    control_names: tuple[str, ...]
    control_units: tuple[str, ...]
    controls: np.ndarray             # (N, m)
    output_names: tuple[str, ...]
    output_units: tuple[str, ...]
    outputs: np.ndarray              # (N, k)
    phases: tuple[PhaseRecord, ...] = ()
    status: str = "ok"               # ok, incomplete, failed, or departed (see simulation.run.run_simulation)
    message: str = ""
    metrics: dict[str, float] = field(default_factory=dict)   # whole run: lateral excursion, final h, ρ …

    def __len__(self) -> int:
        return int(self.time.size)

    def column(self, name: str) -> tuple[np.ndarray, str]:
        """Values (SI) and SI unit of any stored quantity, by name (``time`` included)."""
        if name in ("time", "t"):
            return self.time, "s"
        return self.table_column(name)

    def quantity_names(self) -> list[str]:
        return ["time", *self.table_names()]


# a run's group (besides its phases and summary): the samples, with names and units, and its verdict
RUN_LAYOUT = Layout(
    tables=(Table("states", "state_names", "state_units"), Table("controls", "control_names", "control_units"),
            Table("outputs", "output_names", "output_units")),
    columns=(Column("time", float, "s"),),
    attrs=(Attr("status", str, "ok"), Attr("message", str, "")))


@dataclass(frozen=True)
class SimulationResult(RunHeader):
    """A whole `airship simulate` run: the header and its runs by name."""

    runs: dict[str, SimulationRun] = field(default_factory=dict)


# -- batch summary (airship batch) -------------------------------------------------------------


@dataclass(frozen=True)
class BatchSummary:
    """A summary file read back: file attributes and each group's columns (with their units)."""

    attrs: dict[str, Any]
    tasks: dict[str, np.ndarray]
    special_points: dict[str, np.ndarray]
    designed_points: dict[str, np.ndarray]
    envelope: dict[str, np.ndarray]
    units: dict[str, Any]            # "group/column" -> units attribute (when it has one)
