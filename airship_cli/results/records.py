"""The record types of every result file, as plain data: what the producers return, the files store and the
plots read (the readers of :mod:`airship_cli.results` give the same objects back).

``results/`` is the sink of the data flow: it imports no producer (maneuver, simulation, batch, calibration);
the producers import these types from here (their old names, e.g. ``airship_cli.simulation.result``, are
re-exports). Every run shares one :class:`RunHeader` (the tool, the scenario and vehicle text, the time);
the schema version and kind are the file's (:mod:`airship_cli.results.h5io`). The records of two-parameter
curves and of limit cycles are in :mod:`airship_cli.results.records_curves`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from airship_cli.columns import NamedColumns

# the units of a simulated phase's metrics and of a run's (SI; /simulations/<run>/phases/metrics, summary)
METRIC_UNITS = {
    "duration": "s", "altitude_start": "m", "altitude_end": "m", "altitude_change": "m", "density_end": "kg/m^3",
    "mean_airspeed": "m/s", "lateral_excursion": "m", "radius_measured": "m", "radius_trim": "m",
    "radius_path": "m", "departure_max": "1", "departure_end": "1", "distance_end": "m",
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
