"""Results of a continuation run as plain data: branches of trims with their special points.

These objects are what the Python API returns, what HDF5 files store and what plots read; the
reader in :mod:`airship_cli.results` gives the same objects back.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from airship_cli.columns import NamedColumns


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


@dataclass(frozen=True)
class ContinuationResult:
    """A whole `airship continue` run: branches plus what produced them."""

    scenario_name: str
    scenario_text: str
    vehicle_text: str
    tool_version: str
    created_utc: str
    branches: dict[str, TrimBranch] = field(default_factory=dict)
    warnings: tuple[str, ...] = ()
    elapsed_s: float = 0.0
    # False when the run was interrupted (Ctrl-C): the branches hold the points computed until then
    complete: bool = True
    incomplete_reason: str = ""     # "interrupted" when not complete
    # limit cycles from Hopf points (scenario key cycles:), name -> maneuver.cycles.ManeuverCycles
    cycles: dict[str, Any] = field(default_factory=dict)
    # two-parameter curves from located points (scenario key curves:), name -> maneuver.curves.ManeuverCurve
    curves: dict[str, Any] = field(default_factory=dict)
