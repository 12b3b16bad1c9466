"""What a designer reads off a branch: stable and feasible intervals and the designed points.

Designed points are chosen among the trims that are stable, feasible, inside the aerodynamic model's
validity (|α|, |β| within the vehicle's limits: ``Vehicle.limits.states``) and have the branch's
stability margin (:class:`~airship_cli.maneuver.result.DesignMargin`: the least-damped mode's damping
ratio ζ = −Re λ / |λ| at least the scenario's ``design.min_damping_ratio``, or max Re λ ≤
−``design.min_decay_rate_per_s``), on the paper's fixed-density spectrum.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from airship_cli.maneuver.result import DesignMargin, TrimBranch
from airship_cli.units import display_text


@dataclass(frozen=True)
class Interval:
    """A run of consecutive branch points [first, last] and its parameter range (SI)."""

    first: int
    last: int
    parameter_from: float
    parameter_to: float


@dataclass(frozen=True)
class DesignedPoint:
    """A trim chosen by a criterion among stable feasible trims."""

    criterion: str      # e.g. "minimum throttle"
    label: str          # e.g. "minimum energy"
    index: int
    parameter: float
    value: float        # the criterion's value (SI)
    quantity: str
    damping_ratio: float = math.nan   # of the least-damped mode at the point
    decay_rate: float = math.nan      # −max Re λ at the point (1/s): the stability margin


def intervals(branch: TrimBranch, mask: np.ndarray) -> list[Interval]:
    """Runs of consecutive True entries of ``mask`` along the branch."""
    mask = np.asarray(mask, dtype=bool)
    out: list[Interval] = []
    if mask.size == 0:
        return out
    edges = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(np.int8), [0]])))
    for start, stop in zip(edges[::2], edges[1::2], strict=True):
        out.append(Interval(int(start), int(stop - 1), float(branch.parameter[start]),
                            float(branch.parameter[stop - 1])))
    return out


def stable_feasible(branch: TrimBranch) -> np.ndarray:
    return np.asarray(branch.stable, bool) & np.asarray(branch.feasible, bool)


def least_damping_ratio(eigenvalues: np.ndarray) -> np.ndarray:
    """(N,) damping ratio −Re λ / |λ| of the least-damped mode (a zero eigenvalue counts as 0)."""
    eig = np.atleast_2d(np.asarray(eigenvalues, dtype=complex))
    size = np.abs(eig)
    zeta = np.where(size > 0.0, -eig.real / np.where(size > 0.0, size, 1.0), 0.0)
    return np.min(zeta, axis=1) if eig.shape[1] else np.ones(eig.shape[0])


def decay_rate(eigenvalues: np.ndarray) -> np.ndarray:
    """(N,) −max Re λ: how fast the slowest mode decays (1/s; negative when unstable)."""
    eig = np.atleast_2d(np.asarray(eigenvalues, dtype=complex))
    return -np.max(eig.real, axis=1) if eig.shape[1] else np.full(eig.shape[0], math.inf)


def has_margin(branch: TrimBranch, margin: DesignMargin | None = None) -> np.ndarray:
    """(N,) True where the trim has the stability margin of the designed points."""
    margin = margin or branch.design_margin
    ok = least_damping_ratio(branch.eigenvalues) >= margin.min_damping_ratio
    if math.isfinite(margin.min_decay_rate):
        ok |= decay_rate(branch.eigenvalues) >= margin.min_decay_rate
    return ok


def design_pool(branch: TrimBranch, margin: DesignMargin | None = None) -> np.ndarray:
    """(N,) the trims designed points are chosen among: stable, feasible, valid aerodynamics, margin."""
    valid = np.ones(len(branch), bool) if branch.aero_valid is None else np.asarray(branch.aero_valid, bool)
    return stable_feasible(branch) & valid & has_margin(branch, margin)


def aero_validity(branch: TrimBranch, vehicle) -> np.ndarray | None:
    """(N,) |α| and |β| inside the vehicle's limits of the aerodynamics (None for generic models)."""
    if vehicle is None or not {"alpha", "beta"} <= set(branch.state_names):
        return None
    ok = np.ones(len(branch), bool)
    for name in ("alpha", "beta"):
        lo, hi = vehicle.limits.states[name]
        values = branch.states[:, branch.state_names.index(name)]
        ok &= (values >= lo) & (values <= hi)
    return ok


def with_design_data(branch: TrimBranch, scenario, vehicle) -> TrimBranch:
    """The branch with the scenario's design margin and the aerodynamic validity of every trim."""
    margin = DesignMargin(min_damping_ratio=scenario.min_damping_ratio, min_decay_rate=scenario.min_decay_rate)
    return replace(branch, design_margin=margin, aero_valid=aero_validity(branch, vehicle))


# (criterion, label, quantity, pick, is_turn); pick: "min" / "max" of the value (turn ones in magnitude). A
# label takes its first criterion whose quantity varies over the pool: a quantity held fixed (the throttle of
# a climb at full throttle, V of a speed-constrained climb) has its extreme at every trim, so it would pick
# an arbitrary one; with the throttle held the energy rate is the power, and with both held there is no
# minimum-energy point
_CRITERIA = (
    ("minimum throttle", "minimum energy", "throttle", "min", False),
    ("minimum power", "minimum energy", "power", "min", False),
    ("maximum airspeed", "minimum time", "V", "max", False),
    ("minimum turn radius", "tightest turn", "turn_radius", "min", True),
    ("maximum turn rate", "fastest turn", "turn_rate", "max", True),
)
HELD_RTOL = 1e-9   # a quantity within this (relative) spread over the pool is held fixed


def is_held(values: np.ndarray, ok: np.ndarray) -> bool:
    """Whether a quantity is the same at every trim of the pool (two or more)."""
    v = values[ok & np.isfinite(values)]
    return v.size > 1 and float(np.ptp(v)) <= HELD_RTOL * (1.0 + float(np.max(np.abs(v))))


def design_notes(branch: TrimBranch, margin: DesignMargin | None = None) -> list[str]:
    """What :func:`designed_points` chose instead of, or left out for, a quantity held fixed on ``branch``
    (``'minimum energy' is the minimum power: throttle is held at 1``)."""
    ok = design_pool(branch, margin)
    if not ok.any():
        return []
    names, turning = set(branch.quantity_names()), _turning(branch, ok)
    chosen = {p.label: p.criterion for p in designed_points(branch, margin=margin)}
    notes = []
    for label in dict.fromkeys(row[1] for row in _CRITERIA):
        rows = [row for row in _CRITERIA if row[1] == label and row[2] in names and (turning or not row[4])]
        held = [f"{q} is held at {display_text(float(branch.column(q)[0][ok][0]), branch.column(q)[1])}"
                for _, _, q, _, _ in rows if is_held(branch.column(q)[0], ok)]
        if not held:
            continue
        if label not in chosen:
            notes.append(f"designed points of branch {branch.name}: no '{label}' point: {' and '.join(held)}")
        elif chosen[label] != rows[0][0]:
            notes.append(f"designed points of branch {branch.name}: '{label}' is the {chosen[label]}: "
                         f"{' and '.join(held)}")
    return notes


def _turning(branch: TrimBranch, ok: np.ndarray, turn_rate_floor: float = 1e-6) -> bool:
    if "turn_rate" not in set(branch.quantity_names()):
        return False
    rate, _ = branch.column("turn_rate")
    return bool(np.nanmax(np.abs(rate[ok])) > turn_rate_floor)


def designed_points(branch: TrimBranch, turn_rate_floor: float = 1e-6,
                    margin: DesignMargin | None = None) -> list[DesignedPoint]:
    """The paper's designed maneuver points among the trims of :func:`design_pool` (``margin``:
    the branch's own by default)."""
    ok = design_pool(branch, margin)
    if not ok.any():
        return []
    names = set(branch.quantity_names())
    turning = _turning(branch, ok, turn_rate_floor)
    points, labels = [], set()
    for criterion, label, quantity, pick, is_turn in _CRITERIA:
        if quantity not in names or (is_turn and not turning) or label in labels:
            continue
        values, _ = branch.column(quantity)
        values = np.abs(values) if is_turn else values
        if is_held(values, ok):
            continue
        masked = np.where(ok & np.isfinite(values), values, np.nan)
        if np.all(np.isnan(masked)):
            continue
        labels.add(label)
        index = int(np.nanargmin(masked) if pick == "min" else np.nanargmax(masked))
        eig = branch.eigenvalues[index:index + 1]
        points.append(DesignedPoint(criterion, label, index, float(branch.parameter[index]),
                                    float(values[index]), quantity, float(least_damping_ratio(eig)[0]),
                                    float(decay_rate(eig)[0])))
    return points
