"""Stable and feasible intervals of a branch with both ends at located points where there are some.

A branch's rows are sampled points and located special points (H, LP, BP, SAT). A run of rows where
a property holds starts or ends at a sampled row; where the row just outside the run is a located
point that changes the property (a Hopf, fold or branch point for stability, a saturation for
feasibility), that point is the run's end: the interval reaches the located parameter on both sides,
not on one side only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from airship_cli.continuation.kinds import kinds
from airship_cli.maneuver.analysis import intervals, stable_feasible
from airship_cli.maneuver.result import TrimBranch

WHAT = ("stable", "feasible", "stable and feasible")


@dataclass(frozen=True)
class LocatedInterval:
    """An interval of the parameter (SI, ``unit``) where a property holds, its rows and end points."""

    what: str                 # "stable", "feasible" or "stable and feasible"
    first: int                # first row where the property holds
    last: int                 # last row where it holds
    parameter_from: float     # SI
    parameter_to: float       # SI
    unit: str                 # SI unit label of the parameter
    from_point: str = ""      # kind of the located point the interval starts at ("" : a sampled row)
    to_point: str = ""

    @property
    def points(self) -> int:
        return self.last - self.first + 1


def stability_kinds() -> frozenset[str]:
    """The kinds whose located points end a stable interval (``Kind.ends_stability``: H, LP, BP)."""
    return frozenset(k.label for k in kinds() if k.ends_stability)


def feasibility_kinds() -> frozenset[str]:
    """The kinds whose located points end a feasible interval (``Kind.ends_feasibility``: SAT)."""
    return frozenset(k.label for k in kinds() if k.ends_feasibility)


def _mask_and_kinds(branch: TrimBranch, what: str) -> tuple[np.ndarray, frozenset[str]]:
    if what == "stable":
        return np.asarray(branch.stable, bool), stability_kinds()
    if what == "feasible":
        return np.asarray(branch.feasible, bool), feasibility_kinds()
    if what == "stable and feasible":
        return stable_feasible(branch), stability_kinds() | feasibility_kinds()
    raise ValueError(f"unknown interval kind {what!r}; expected one of {', '.join(WHAT)}")


def located_intervals(branch: TrimBranch, what: str) -> list[LocatedInterval]:
    """The intervals where ``what`` holds, each end at the adjacent located point that ends it."""
    mask, kinds = _mask_and_kinds(branch, what)
    # a special point's row is index + 1 (index: the last sampled row before it)
    located = {sp.index + 1: sp.kind for sp in branch.special_points if sp.kind in kinds}
    out = []
    for iv in intervals(branch, mask):
        lo = located.get(iv.first - 1, "") if iv.first > 0 else ""
        hi = located.get(iv.last + 1, "") if iv.last + 1 < len(branch) else ""
        out.append(LocatedInterval(
            what=what, first=iv.first, last=iv.last,
            parameter_from=float(branch.parameter[iv.first - 1]) if lo else iv.parameter_from,
            parameter_to=float(branch.parameter[iv.last + 1]) if hi else iv.parameter_to,
            unit=branch.parameter_unit, from_point=lo or located.get(iv.first, ""),
            to_point=hi or located.get(iv.last, "")))
    return out


def closure(branch: TrimBranch, what: str) -> np.ndarray:
    """(N,) the rows in the closure of the set where ``what`` holds: its rows and the located points that
    end one of its runs (next to a row where it holds). A located Hopf row has Re λ = ±1e-17 and a SAT row
    its limit exactly active: whether the row itself counts is the sign of rounding, but it is the edge
    of the set, so it belongs to it (an envelope's best turn may be reached there, as the intervals' ends
    are). A point ending stability must be feasible itself, one ending feasibility stable, for "stable and
    feasible" (it ends only its own property)."""
    mask, _ = _mask_and_kinds(branch, what)
    stable, feasible = np.asarray(branch.stable, bool), np.asarray(branch.feasible, bool)
    ends = {"stable": (stability_kinds(), frozenset()), "feasible": (frozenset(), feasibility_kinds()),
            "stable and feasible": (stability_kinds(), feasibility_kinds())}[what]
    out = mask.copy()
    for sp in branch.special_points:
        row = sp.index + 1   # a special point's row (index: the last sampled row before it)
        if sp.kind not in ends[0] | ends[1] or not 0 <= row < len(mask):
            continue
        other_holds = (what != "stable and feasible" or (feasible[row] if sp.kind in ends[0] else stable[row]))
        beside = (row > 0 and mask[row - 1]) or (row + 1 < len(mask) and mask[row + 1])
        out[row] |= bool(beside and other_holds)
    return out


def _values(branch: TrimBranch, name: str) -> np.ndarray | None:
    for names, data in ((branch.state_names, branch.states), (branch.control_names, branch.controls),
                        (branch.output_names, branch.outputs)):
        if name in names:
            return np.asarray(data[:, list(names).index(name)], dtype=float)
    return None


def broken_limits(branch: TrimBranch, limits) -> list[tuple[str, int]]:
    """(limit event name, number of trims breaking it) for every side of the scenario's ``limits``
    (``Limit``s) broken somewhere on ``branch``, most often broken first: ``[("rudder_min", 159)]``."""
    out = []
    for limit in limits:
        values = _values(branch, limit.quantity.name)
        if values is None:
            continue
        broken = ~np.asarray(limit.holds(values), dtype=bool)
        low = int(np.count_nonzero(broken & (values < limit.lower)))
        high = int(np.count_nonzero(broken & (values > limit.upper)))
        out += [(f"{limit.quantity.name}_{side}", n) for side, n in (("min", low), ("max", high)) if n]
    return sorted(out, key=lambda item: -item[1])
