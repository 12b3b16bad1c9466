"""The data of an envelope figure: where in the plane (second parameter p2, branch parameter p1) the
trims are stable and feasible, decided from the source branch's points and bounded by the curves.

Stability changes only across fold and Hopf curves (not across a neutral-saddle stretch), feasibility
only across saturation curves. On the source branch's own line p2 = p2₀ each curve crossing it has a
good side: the side where the branch is stable (LP, H curves) or feasible (SAT curves) next to the
crossing. Each stretch of stable feasible trims of the branch is then carried across p2 between the
curves: at every p2 its lower edge is the highest curve (good side above) that lay below the stretch
on the branch's line, its upper edge the lowest curve (good side below) that lay above it, clipped
to the span of p1 of the branch and the curves. A curve constrains only on the piece of it (monotone
in p2) that crosses the branch's line. Curves that do not cross it say nothing about which side is
good and are not used. Where an edge curve's trims break one of the scenario's limits (other than its
own saturation: e.g. |β| ≤ 30° past a corner in β) the region ends: limits without a curve of their
own still bound it, conservatively: such columns are kept apart as ``unresolved`` (the curves do not
tell where inside them the limit is met), unless the broken limit is on the second parameter itself
(β for a curve in ``beta_target``), or has a saturation curve of its own that ran from edge to edge
of the plane (every stop a range end or a ``stop_at`` event) and does not reach that column: the limit's
boundary does not cross the column, so the column is infeasible throughout. The good side of a
saturation curve is where its own limit holds on the branch (not every limit: next to a throttle
saturation the rudder may be saturated on both sides). Pure data (SI): the figure code draws it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

GRID = 400            # p2 samples across the plotted span
BELOW, ABOVE = -1, 1  # the good side of a curve


@dataclass(frozen=True)
class Bound:
    """One curve as an edge: p1 = f(p2) on its monotone piece through the branch's line."""

    name: str
    p2: np.ndarray        # increasing
    p1: np.ndarray        # NaN where the curve is no boundary (neutral saddle)
    at_start: float       # p1 where it crosses the branch's line
    side: int             # ABOVE: the good region is p1 > f(p2)
    rows: np.ndarray      # the curve's row of each sample (for its outputs)
    feasible: np.ndarray  # the scenario's limits (but the curve's own) hold at each sample
    column: np.ndarray    # the limits on the second parameter's own quantity hold at each sample

    def value(self, p2: np.ndarray) -> np.ndarray:
        out = np.interp(p2, self.p2, self.p1, left=np.nan, right=np.nan)
        return np.where((p2 >= self.p2[0]) & (p2 <= self.p2[-1]), out, np.nan)

    def feasible_at(self, p2: np.ndarray) -> np.ndarray:
        return np.interp(p2, self.p2, self.feasible.astype(float)) > 0.5

    def column_at(self, p2: np.ndarray) -> np.ndarray:
        return np.interp(p2, self.p2, self.column.astype(float)) > 0.5


@dataclass(frozen=True)
class Region:
    """Stable feasible band(s): for each stretch, ``lower``/``upper`` p1 (SI) at ``p2``; NaN: empty."""

    p2: np.ndarray
    stretches: tuple[tuple[np.ndarray, np.ndarray], ...]
    bounds: tuple[Bound, ...]
    unresolved: tuple[tuple[np.ndarray, np.ndarray], ...] = ()   # stable, but an edge breaks a limit

    @property
    def empty(self) -> bool:
        return not any(np.any(np.isfinite(lo)) for lo, _ in self.stretches)

    def interval_at(self, p2: float) -> list[tuple[float, float]]:
        """The stable feasible p1 intervals at ``p2`` (interpolated on the grid)."""
        out = []
        for lo, hi in self.stretches:
            a, b = float(np.interp(p2, self.p2, lo)), float(np.interp(p2, self.p2, hi))
            if math.isfinite(a) and math.isfinite(b) and a < b:
                out.append((a, b))
        return out


def _piece_through(curve, p2_0: float):
    """(p2, p1, neutral) of the monotone-in-p2 piece of ``curve`` that crosses p2 = p2_0, increasing in p2."""
    p1, p2 = curve.parameters[:, 0], curve.parameters[:, 1]
    if len(p2) < 2 or not (np.min(p2) <= p2_0 <= np.max(p2)):
        return None
    turns = np.flatnonzero(np.diff(np.sign(np.diff(p2))) != 0) + 1
    for a, b in zip([0, *turns.tolist()], [*turns.tolist(), len(p2) - 1], strict=True):
        lo, hi = sorted((p2[a], p2[b]))
        if lo <= p2_0 <= hi and b > a:
            idx = np.arange(a, b + 1)
            if p2[b] < p2[a]:
                idx = idx[::-1]
            return p2[idx], p1[idx], np.asarray(curve.neutral_saddle[idx], dtype=bool), idx
    return None


def _good_side(curve, c0: float, parameter: np.ndarray, status: np.ndarray) -> int:
    """ABOVE, BELOW or 0 from the branch's ``status`` (stable, or its own limit holds) on either side of
    the crossing p1 = c0."""
    span = float(np.ptp(parameter)) or 1.0
    order = np.argsort(parameter)
    p, s = parameter[order], status[order]
    below, above = p < c0 - 1e-9 * span, p > c0 + 1e-9 * span
    near = 0.05 * span
    lo = s[below & (p > c0 - near)]
    hi = s[above & (p < c0 + near)]
    side_lo = bool(lo[-1]) if lo.size else None   # the branch point nearest below
    side_hi = bool(hi[0]) if hi.size else None
    if side_lo is None and side_hi:
        return ABOVE  # the branch ends at this curve (a stop_at limit): good where it exists
    if side_hi is None and side_lo:
        return BELOW
    if side_lo is None or side_hi is None or side_lo == side_hi:
        return 0
    return ABOVE if side_hi else BELOW


def saturated_quantity(curve) -> str | None:
    """The quantity a saturation curve holds at its limit (``SAT-rudder_min`` -> ``rudder``), else None."""
    return curve.kind.removeprefix("SAT-").rsplit("_", 1)[0] if curve.kind.startswith("SAT-") else None


def curve_feasibility(curve, limits, only: str | None = None, own: str | None = None) -> np.ndarray:
    """(M,) True where every limit (``Limit`` of the scenario) but the curve's own saturation holds
    (``only``: just the limits on that quantity; ``own``: the quantity left out, default the curve's
    saturated one). Works on anything with states, controls and outputs and their names (a branch too)."""
    own = saturated_quantity(curve) if own is None else own
    ok = np.ones(len(curve), dtype=bool)
    for limit in limits:
        name = limit.quantity.name
        if name == own or (only is not None and name != only):
            continue
        for names, data in ((curve.state_names, curve.states), (curve.control_names, curve.controls),
                            (curve.output_names, curve.outputs)):
            if name in names:
                ok &= np.asarray(limit.holds(data[:, list(names).index(name)]), dtype=bool)
                break
    return ok


def _branch_status(curve, branch, limits) -> np.ndarray:
    """Stable (LP, H curves), or the curve's own limit holds (SAT curves; the branch's feasibility
    when the scenario's limits are not known)."""
    own = saturated_quantity(curve)
    if own is None:
        return np.asarray(branch.stable, dtype=bool)
    if not any(limit.quantity.name == own for limit in limits):
        return np.asarray(branch.feasible, dtype=bool)
    return curve_feasibility(branch, limits, only=own, own="")


COMPLETE_ENDS = {"parameter_min", "parameter_max", "event", "closed_branch"}


def _decided_spans(curves) -> dict[str, tuple[float, float]]:
    """The quantities whose saturation curve ran from edge to edge of the plane, with its span in p2."""
    out = {}
    for curve in curves:
        own = saturated_quantity(curve)
        ends = {part.strip() for part in str(curve.stop_reason).split(",")}
        if own is not None and len(curve) > 1 and ends <= COMPLETE_ENDS:
            lo, hi = float(np.min(curve.parameters[:, 1])), float(np.max(curve.parameters[:, 1]))
            span = out.get(own, (lo, hi))
            out[own] = (min(lo, span[0]), max(hi, span[1]))
    return out


def _column_feasibility(curve, limits, decided: dict[str, tuple[float, float]]) -> np.ndarray:
    """(M,) False where a limit breaks that is decided for the whole column of that sample: one on the
    second parameter itself, or one whose edge-to-edge saturation curve does not reach that column."""
    ok = curve_feasibility(curve, limits, only=curve.parameter_names[1].removesuffix("_target"))
    p2 = curve.parameters[:, 1]
    for name, (lo, hi) in decided.items():
        if name != saturated_quantity(curve):
            ok &= curve_feasibility(curve, limits, only=name) | ((p2 >= lo) & (p2 <= hi))
    return ok


def _bound(curve, branch, p2_0: float, limits, decided=None) -> Bound | None:
    if curve.kind not in ("LP", "H") and not curve.kind.startswith("SAT"):
        return None
    piece = _piece_through(curve, p2_0)
    if piece is None:
        return None
    p2, p1, neutral, rows = piece
    p1 = np.where(neutral, np.nan, p1)
    c0 = float(np.interp(p2_0, p2, p1))
    if not math.isfinite(c0):
        return None
    side = _good_side(curve, c0, np.asarray(branch.parameter, dtype=float), _branch_status(curve, branch, limits))
    if not side:
        return None
    feasible = curve_feasibility(curve, limits)
    column = _column_feasibility(curve, limits, decided or {})
    return Bound(curve.name, p2, p1, c0, side, rows, feasible[rows], column[rows])


def _stretches(branch) -> list[tuple[float, float]]:
    ok = np.asarray(branch.stable, dtype=bool) & np.asarray(branch.feasible, dtype=bool)
    p = np.asarray(branch.parameter, dtype=float)
    out, start = [], None
    for i, good in enumerate(ok):
        if good and start is None:
            start = i
        if start is not None and (not good or i == len(ok) - 1):
            end = i if good else i - 1
            out.append(tuple(sorted((float(p[start]), float(p[end])))))
            start = None
    return out


def stable_feasible_region(curves: list, branch, p2_0: float, limits=(),
                           span: tuple[float, float] | None = None) -> Region:
    """The stable feasible region of ``branch`` (at p2 = ``p2_0``, SI) carried across p2 by ``curves``
    (sharing their pair of parameters; ``limits`` the scenario's), sampled on ``span`` (default: all
    the curves' p2)."""
    p2_all = np.concatenate([c.parameters[:, 1] for c in curves] + [[p2_0]])
    lo2, hi2 = span if span is not None else (float(np.min(p2_all)), float(np.max(p2_all)))
    corners = [p.parameters[1] for c in curves for p in c.special_points if p.kind in ("SAT", "H")
               and lo2 <= p.parameters[1] <= hi2]   # a column at every crossing: corners fall on the grid
    grid = np.unique(np.concatenate([np.linspace(lo2, hi2, GRID), [p2_0], corners]))
    decided = _decided_spans(curves)
    bounds = tuple(b for b in (_bound(c, branch, p2_0, limits, decided) for c in curves) if b is not None)
    p1_all = np.concatenate([c.parameters[:, 0] for c in curves] + [np.asarray(branch.parameter, dtype=float)])
    p1_min, p1_max = float(np.min(p1_all)), float(np.max(p1_all))
    stretches, unresolved = [], []
    for a, b in _stretches(branch):
        tol = 1e-6 * max(p1_max - p1_min, 1e-12)
        lower, upper = np.full(grid.shape, p1_min), np.full(grid.shape, p1_max)
        edge_ok = np.ones(grid.shape, dtype=bool), np.ones(grid.shape, dtype=bool)
        column_ok = np.ones(grid.shape, dtype=bool)
        for bd in bounds:
            values = bd.value(grid)
            if bd.side == ABOVE and bd.at_start <= a + tol:
                active = values > lower
                lower = np.where(active, values, lower)
                edge_ok[0][active] = bd.feasible_at(grid[active])
                column_ok[active] &= bd.column_at(grid[active])
            elif bd.side == BELOW and bd.at_start >= b - tol:
                active = values < upper
                upper = np.where(active, values, upper)
                edge_ok[1][active] = bd.feasible_at(grid[active])
                column_ok[active] &= bd.column_at(grid[active])
        open_ = lower < upper
        empty = ~open_ | ~edge_ok[0] | ~edge_ok[1]
        stretches.append((np.where(empty, np.nan, lower), np.where(empty, np.nan, upper)))
        cut = open_ & empty & column_ok
        unresolved.append((np.where(cut, lower, np.nan), np.where(cut, upper, np.nan)))
    return Region(grid, tuple(stretches), bounds, tuple(unresolved))


def edge_outputs(region: Region, curves: dict, names: tuple[str, ...]) -> dict[str, dict[str, np.ndarray]]:
    """Per bounding curve, the outputs ``names`` (SI, interpolated on the grid) where that curve is the
    region's edge (NaN elsewhere): e.g. the turn rate and radius along the envelope's edge."""
    out = {}
    for bd in region.bounds:
        curve = curves[bd.name]
        if not all(n in curve.output_names for n in names):
            continue
        values = bd.value(region.p2)
        on_edge = np.zeros(region.p2.shape, dtype=bool)
        for lo, hi in region.stretches:
            edge = lo if bd.side == ABOVE else hi
            scale = max(float(np.nanmax(np.abs(edge))) if np.any(np.isfinite(edge)) else 1.0, 1e-12)
            on_edge |= np.isfinite(edge) & (np.abs(values - edge) <= 1e-9 * scale)
        if not on_edge.any():
            continue
        series = {}
        for name in names:
            column = curve.outputs[bd.rows, list(curve.output_names).index(name)]
            series[name] = np.where(on_edge, np.interp(region.p2, bd.p2, column), np.nan)
        out[bd.name] = series
    return out
