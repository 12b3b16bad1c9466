"""What a batch keeps of each task's result: special points, designed points and the turn envelope.

The turn envelope of a trim branch is the largest |turn rate| and the smallest |turn radius| among
its stable feasible trims (and, for comparison, among its feasible trims whatever their stability):
the closure of those sets (``maneuver.intervals.closure``), so that the located boundary points (the
Hopf point, a saturation with its limit exactly active) count whatever the sign of rounding at them.
A β sweep of the level turn gives the turn-performance envelope against β. A quantity held along the
branch (the turn rate of a scenario that constrains it) has no extreme: its value is kept with
``held`` set and no parameter, as ``airship continue`` skips a designed point over a held quantity.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from airship_cli.maneuver import ContinuationResult, TrimBranch, designed_points, stable_feasible
from airship_cli.maneuver.analysis import is_held
from airship_cli.maneuver.intervals import closure

ENVELOPE = (  # (field, quantity, pick, mask)
    ("max_turn_rate", "turn_rate", "max", "stable feasible"),
    ("min_turn_radius", "turn_radius", "min", "stable feasible"),
    ("max_turn_rate_feasible", "turn_rate", "max", "feasible"),
    ("min_turn_radius_feasible", "turn_radius", "min", "feasible"),
)
ENVELOPE_UNITS = {"turn_rate": "rad/s", "turn_radius": "m"}
TURN_RATE_FLOOR = 1e-6  # rad/s; slower trims fly straight (as in maneuver.analysis.designed_points)


@dataclass(frozen=True)
class PointDigest:
    """A special point: kind, name, where (SI) and the Hopf criticality."""

    branch: str
    kind: str
    name: str
    parameter: float
    criticality: str = ""


@dataclass(frozen=True)
class DesignedDigest:
    """A designed point: criterion, the criterion's value (SI) and where it lies (SI)."""

    branch: str
    criterion: str
    label: str
    quantity: str
    value: float
    unit: str
    parameter: float


@dataclass(frozen=True)
class Extreme:
    """An envelope value (SI, NaN when no trim qualifies) and the parameter where it is reached; ``held``:
    the value is the same at every qualifying trim (no extreme, parameter NaN)."""

    value: float = math.nan
    parameter: float = math.nan
    held: bool = False


@dataclass(frozen=True)
class TaskDigest:
    """The summary of one task's continuation result."""

    parameter_name: str
    parameter_unit: str
    parameter_min: float
    parameter_max: float
    is_airship: bool
    n_points: int
    n_stable_feasible: int
    special_points: tuple[PointDigest, ...]
    designed: tuple[DesignedDigest, ...]
    envelope: dict[str, Extreme]


def _unit_of(branch: TrimBranch, name: str) -> str:
    try:
        return branch.column(name)[1]
    except KeyError:
        return ""


def _turn_values(branch: TrimBranch, quantity: str) -> np.ndarray:
    """|turn rate| or |turn radius|; below TURN_RATE_FLOOR the trim does not turn (rate 0, radius ∞)."""
    rate = np.abs(branch.column("turn_rate")[0])
    straight = ~(rate > TURN_RATE_FLOOR)
    if quantity == "turn_rate":
        return np.where(straight, 0.0, rate)
    return np.where(straight, np.inf, np.abs(branch.column(quantity)[0]))


def _extreme(branch: TrimBranch, mask: np.ndarray, quantity: str, pick: str) -> Extreme:
    if not {quantity, "turn_rate"} <= set(branch.output_names) or not mask.any():
        return Extreme()
    values = _turn_values(branch, quantity)
    masked = np.where(mask & ~np.isnan(values), values, np.nan)
    if np.all(np.isnan(masked)):
        return Extreme()
    if is_held(values, mask):
        return Extreme(float(np.nanmax(masked)), math.nan, held=True)
    i = int(np.nanargmax(masked) if pick == "max" else np.nanargmin(masked))
    return Extreme(float(values[i]), float(branch.parameter[i]))


def _better(a: Extreme, b: Extreme, pick: str) -> Extreme:
    if math.isnan(a.value) or (a.held and not b.held and not math.isnan(b.value)):
        return b
    if math.isnan(b.value) or (b.held and not a.held):
        return a
    return (max if pick == "max" else min)(a, b, key=lambda e: e.value)


def envelope(branches: list[TrimBranch]) -> dict[str, Extreme]:
    """The turn envelope over every branch of a result."""
    out = {field: Extreme() for field, *_ in ENVELOPE}
    for branch in branches:
        masks = {"stable feasible": closure(branch, "stable and feasible"), "feasible": closure(branch, "feasible")}
        for field, quantity, pick, which in ENVELOPE:
            out[field] = _better(out[field], _extreme(branch, masks[which], quantity, pick), pick)
    return out


def digest(result: ContinuationResult) -> TaskDigest:
    """Summarize a continuation result (SI throughout)."""
    branches = list(result.branches.values())
    first = branches[0]
    points = tuple(PointDigest(b.name, sp.kind, sp.name, float(sp.parameter), sp.criticality)
                   for b in branches for sp in b.special_points)
    designed = tuple(DesignedDigest(b.name, dp.criterion, dp.label, dp.quantity, dp.value,
                                    _unit_of(b, dp.quantity), dp.parameter)
                     for b in branches for dp in designed_points(b))
    params = np.concatenate([b.parameter for b in branches])
    return TaskDigest(
        parameter_name=first.parameter_name, parameter_unit=first.parameter_unit,
        parameter_min=float(np.min(params)) if params.size else math.nan,
        parameter_max=float(np.max(params)) if params.size else math.nan,
        is_airship=bool(first.control_names), n_points=int(sum(len(b) for b in branches)),
        n_stable_feasible=int(sum(int(stable_feasible(b).sum()) for b in branches)),
        special_points=points, designed=designed, envelope=envelope(branches),
    )
