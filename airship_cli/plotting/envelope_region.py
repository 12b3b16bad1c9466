"""The data of an envelope figure: where in the plane (second parameter p2, branch parameter p1) the
trims are stable and feasible, decided from the source branch's points, the curves bounding it.

The curves cut the plane into cells (:mod:`.envelope_cells`: fold and Hopf curves bound stability, but
not a neutral-saddle stretch; saturation curves bound feasibility). A cell is decided only where the
branch passes (its line p2 = p2₀): stable and feasible where a run of the branch's points inside it is,
i.e. at least one stable feasible trim exists there (several equilibria may coexist past a fold: the
cell is shaded when one of them is stable and feasible); not, where every run is unstable or infeasible;
undecided where no branch point lies (``undecided``: not shaded as stable) or where the branch's status
changes inside the cell across no curve (a boundary with no curve of its own). Where an edge curve's
trims break one of the scenario's limits (other than its own saturation: e.g. |β| ≤ 30° past a corner
in β) the region ends: limits without a curve of their own still bound it, conservatively: such columns
are kept apart as ``unresolved`` (the curves do not tell where inside them the limit is met), unless the
broken limit is on the second parameter itself (β for a curve in ``beta_target``), or has a saturation
curve of its own that ran from edge to edge of the plane (every stop a range end or a ``stop_at`` event)
and does not reach that column: the limit's boundary does not cross the column, so the column is
infeasible throughout. Pure data (SI): the figure code draws it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from airship_cli.plotting.envelope_cells import GOOD, MIXED, NONE, Cells, agreed, decompose, labels, walls

Layer = tuple[np.ndarray, np.ndarray]   # (lower, upper) p1 on the grid, NaN where the layer is empty


@dataclass(frozen=True)
class Region:
    """Stable feasible intervals on the grid ``p2``: layers of ``lower``/``upper`` p1 (SI; NaN: empty), one
    per cell and interval of it at a column; ``edges``: per curve bounding it, (p1, fractional curve row)
    where it is the region's edge (NaN elsewhere); ``unresolved``: stable, but an edge breaks a limit that
    has no curve; ``undecided``: cells that no branch point decides."""

    p2: np.ndarray
    stretches: tuple[Layer, ...]
    edges: dict[str, Layer]
    unresolved: tuple[Layer, ...] = ()
    undecided: tuple[Layer, ...] = ()
    not_computed: tuple[Layer, ...] = ()   # cells beyond where the branch or a curve stopped: left blank
    beyond: tuple[str, ...] = ()           # what stopped there: "branch:<end>", "curve:<name>"
    broken: tuple[str, ...] = ()           # the limits (throttle_max …) the unresolved cells' edges break
    top: float = float("nan")              # the plane's p1 bottom and top (SI)
    bottom: float = float("nan")

    @property
    def empty(self) -> bool:
        return not any(np.any(np.isfinite(lo)) for lo, _ in self.stretches)

    def interval_at(self, p2: float) -> list[tuple[float, float]]:
        """The stable feasible p1 intervals at ``p2`` (interpolated on the grid; touching ones merged)."""
        found = []
        for lo, hi in self.stretches:
            a, b = float(np.interp(p2, self.p2, lo)), float(np.interp(p2, self.p2, hi))
            if math.isfinite(a) and math.isfinite(b) and a < b:
                found.append((a, b))
        out: list[tuple[float, float]] = []
        for a, b in sorted(found):
            if out and a <= out[-1][1] + 1e-12 * max(abs(b), 1.0):
                out[-1] = (out[-1][0], max(out[-1][1], b))
            else:
                out.append((a, b))
        return out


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


def _row_flags(flags: np.ndarray, row: float) -> bool:
    """A per-row flag of a curve at a fractional row (between two samples: the nearer one's)."""
    return bool(flags[min(max(int(round(row)), 0), flags.size - 1)])


@dataclass(frozen=True)
class _CurveFlags:
    feasible: np.ndarray   # the scenario's limits but the curve's own hold at each sample
    column: np.ndarray     # the limits decided for the whole column hold at each sample


def _wall_flags(cells: Cells, s: int, p2: float, flags: list[_CurveFlags], curve_of: np.ndarray):
    """(feasible, column ok, curve index, fractional row) of segment ``s`` at ``p2``; a plane edge (s < 0)
    is feasible."""
    if s < 0:
        return True, True, -1, math.nan
    row = cells.seg.row_at(s, p2)
    f = flags[int(curve_of[cells.seg.wall[s]])]
    return _row_flags(f.feasible, row), _row_flags(f.column, row), int(curve_of[cells.seg.wall[s]]), row


def _second_parameter_ok(curves, limits, grid: np.ndarray) -> np.ndarray:
    """(G,) True where the limits on the second parameter's own quantity (β for ``beta_target``) hold."""
    name = curves[0].parameter_names[1].removesuffix("_target")
    ok = np.ones(grid.shape, dtype=bool)
    for limit in limits:
        if limit.quantity.name == name:
            ok &= np.asarray(limit.holds(grid), dtype=bool)
    return ok


class _Layers:
    """Intervals gathered per (cell, ordinal, kind) into layers over the grid."""

    def __init__(self, size: int) -> None:
        self.size = size
        self.layers: dict[tuple[str, int, int], Layer] = {}

    def add(self, kind: str, cell: int, ordinal: int, j: int, lo: float, hi: float) -> None:
        key = (kind, cell, ordinal)
        if key not in self.layers:
            self.layers[key] = (np.full(self.size, np.nan), np.full(self.size, np.nan))
        self.layers[key][0][j], self.layers[key][1][j] = lo, hi

    def of(self, kind: str) -> tuple[Layer, ...]:
        return tuple(v for (k, _, _), v in self.layers.items() if k == kind)


PROBE_NEAR = 1e-3   # at most this far from a wall (fraction of the plane's height) a probe's point is on it


def _chord_tolerance(cells: Cells, j: int, located: np.ndarray) -> float:
    """How far the walls at column ``j`` lie off a probe's located points that are on them (the polylines'
    chord error there: a probe crosses the curves between their samples), doubled; at most ``PROBE_NEAR`` of
    the plane's height (a located point farther from every wall is on none), at least labels' 1e-9."""
    height = cells.box[1] - cells.box[0]
    k = min(j, len(cells.order) - 1)
    at = cells.bounds(k, 0 if k == j else 1)[0][1:]
    gaps = [float(np.min(np.abs(at - p))) for p in located] if at.size else []
    return max([2.0 * g for g in gaps if g <= PROBE_NEAR * height] + [1e-9 * height])


def _located_row(parameter: np.ndarray, point) -> int:
    """The row of a located point: ``index + 1`` (after the last point before it), or ``index`` on a piece
    of the branch stitched in reverse (the down direction), whichever holds its parameter."""
    rows = [r for r in (point.index + 1, point.index) if 0 <= r < parameter.size]
    value = getattr(point, "parameter", None)   # a point with its index only: after it
    return rows[0] if value is None else min(rows, key=lambda r: abs(parameter[r] - value))


def _line_labels(cells: Cells, p2: float, branch, probe: bool = False) -> dict[int, str]:
    """:func:`.envelope_cells.labels` of one branch on its line p2 (its located points end visits). A probe's
    line crosses the curves between their samples, where a polyline is off the curve by its chord error: its
    points within twice that error of a wall end visits as located points do (a located SAT V_max would
    otherwise fall just past the chord, into the cell beyond the limit)."""
    parameter = np.asarray(branch.parameter, dtype=float)
    located = np.zeros(parameter.shape, dtype=bool)
    located[[_located_row(parameter, sp) for sp in branch.special_points if 0 <= sp.index < parameter.size]] = True
    if probe:
        j = int(np.argmin(np.abs(cells.columns - p2)))
        tol = _chord_tolerance(cells, j, parameter[located])
        located |= cells.locate(j, parameter, tol) == -1
    good = np.asarray(branch.stable, dtype=bool) & np.asarray(branch.feasible, dtype=bool)
    return labels(cells, p2, parameter, good, located)


def stable_feasible_region(curves: list, branch, p2_0: float, limits=(),
                           span: tuple[float, float] | None = None, probes=()) -> Region:
    """The stable feasible region of the plane of ``curves`` (sharing their pair of parameters) decided by
    ``branch`` (at p2 = ``p2_0``, SI; ``limits`` the scenario's) and the ``probes`` (branches in the same
    parameter at their own ``second_value``; the lines must agree on a cell, else it is undecided), on
    ``span`` of p2 (default: the curves')."""
    lines = [(float(p.second_value), p) for p in probes]
    p2_all = np.concatenate([c.parameters[:, 1] for c in curves] + [[p2_0]])
    lo2, hi2 = span if span is not None else (float(np.min(p2_all)), float(np.max(p2_all)))
    corners = [p.parameters[1] for c in curves for p in c.special_points if p.kind in ("SAT", "H")
               and lo2 <= p.parameters[1] <= hi2]   # a column at every crossing: corners fall on the grid
    lines = [(v, p) for v, p in lines if lo2 <= v <= hi2]
    p1_all = np.concatenate([c.parameters[:, 0] for c in curves] + [np.asarray(b.parameter, dtype=float)
                                                                    for b in (branch, *(p for _, p in lines))])
    cells = decompose(curves, lo2, hi2, (float(np.min(p1_all)), float(np.max(p1_all))),
                      [p2_0, *(v for v, _ in lines), *corners])
    decided = agreed([_line_labels(cells, p2_0, branch), *(_line_labels(cells, v, p, probe=True) for v, p in lines)])
    outside = _not_computed(cells, decided, p2_0, branch, curves)
    decided_spans = _decided_spans(curves)
    flags = [_CurveFlags(curve_feasibility(c, limits), _column_feasibility(c, limits, decided_spans)) for c in curves]
    curve_of = np.array([w.curve for w in walls(curves)], dtype=int)
    grid = cells.columns
    p2_ok = _second_parameter_ok(curves, limits, grid)
    layers, edges, broken = _Layers(grid.size), {}, set()
    for j, p2 in enumerate(grid):
        k = min(j, len(cells.order) - 1)
        lower, upper = cells.bounds(k, 0 if k == j else 1)
        seen: dict[tuple[str, int], int] = {}
        for g, (lo, hi) in enumerate(zip(lower, upper, strict=True)):
            if not hi > lo:
                continue
            c = int(cells.cell[k][g])
            below = int(cells.order[k][g - 1]) if g > 0 else -1
            above = int(cells.order[k][g]) if g < cells.order[k].size else -1
            low, high = _wall_flags(cells, below, p2, flags, curve_of), _wall_flags(cells, above, p2, flags, curve_of)
            kind = _interval_kind(decided.get(c, NONE), p2_ok[j], low, high)
            if kind == "undecided" and c in outside:
                kind = "not_computed"
            if kind is None:
                continue
            if kind == "unresolved":
                broken.update(_broken_limits(curves, limits, (low, high)))
            ordinal = seen.get((kind, c), 0)
            seen[(kind, c)] = ordinal + 1
            layers.add(kind, c, ordinal, j, lo, hi)
            if kind == GOOD:
                _record_edges(edges, curves, grid.size, j, (lo, below), (hi, above), cells, p2, flags, curve_of)
    return Region(grid, layers.of(GOOD), edges, layers.of("unresolved"), layers.of("undecided"),
                  layers.of("not_computed"), tuple(dict.fromkeys(outside.values())), tuple(sorted(broken)),
                  bottom=cells.box[0], top=cells.box[1])


def _branch_end(branch, high: bool) -> str:
    """The branch's end at its lowest (or ``high``-est) parameter: the located point there (``V_max``), else
    ``""``."""
    parameter = np.asarray(branch.parameter, dtype=float)
    row = int(np.argmax(parameter) if high else np.argmin(parameter))
    for sp in branch.special_points:
        if abs(sp.index + 1 - row) <= 1 and getattr(sp, "name", ""):
            return str(sp.name)
    return ""


def _stops_at(parameter: np.ndarray, high: bool) -> bool:
    """Whether the branch's lowest (``high``-est) parameter is one of its ends (within a row: an end located
    as a special point), where it stopped, not a fold inside its rows, where it turned back."""
    row = int(np.argmax(parameter) if high else np.argmin(parameter))
    return min(row, parameter.size - 1 - row) <= 1


def _not_computed(cells: Cells, decided: dict, p2_0: float, branch, curves) -> dict[int, str]:
    """The cells no branch point decides that lie beyond where the computation stopped, with what stopped
    (MATCONT's plane: what was not computed is blank, not "undecided"): a cell that the branch's own line
    p2 = p2₀ meets past the branch's lowest or highest point when it ended there (a ``stop_at`` limit, its
    range, ``max_points``; not a fold, where it turned back: undecided), or a cell wholly past the end of a
    curve stopped inside the plane (on the far side of that end's column from the branch)."""
    out: dict[int, str] = {}
    parameter = np.asarray(branch.parameter, dtype=float)
    lo1, hi1 = float(np.min(parameter)), float(np.max(parameter))
    tol = 1e-9 * max(cells.box[1] - cells.box[0], 1e-300)
    j0 = int(np.argmin(np.abs(cells.columns - p2_0)))
    k = min(j0, len(cells.order) - 1)
    lower, upper = cells.bounds(k, 0 if k == j0 else 1)
    for g, (lo, hi) in enumerate(zip(lower, upper, strict=True)):
        c = int(cells.cell[k][g])
        if decided.get(c, NONE) != NONE or not hi > lo:
            continue
        if lo < lo1 - tol and _stops_at(parameter, high=False):
            out[c] = "branch:" + _branch_end(branch, high=False)
        elif hi > hi1 + tol and _stops_at(parameter, high=True):
            out[c] = "branch:" + _branch_end(branch, high=True)
    extents = cells.extents()
    for column, curve in cells.ends:
        for c, (first, last) in extents.items():
            if c in out or decided.get(c, NONE) != NONE:
                continue
            if (column <= j0 and last <= column) or (column >= j0 and first >= column):
                why = [r.strip() for r in str(getattr(curves[curve], "stop_reason", "")).split(",")]
                short = [r for r in why if r and r not in COMPLETE_ENDS]
                out[c] = "curve:" + curves[curve].name + (f" ({', '.join(short)})" if short else "")
    return out


def _broken_limits(curves, limits, walls_at) -> list[str]:
    """The limits (``throttle_max``, ``beta_min`` …) broken at the walls ``walls_at`` (wall flags: curve index,
    fractional row), other than the curve's own saturation."""
    out = []
    for feasible, _, i, row in walls_at:
        if i < 0 or feasible:
            continue
        curve = curves[i]
        at = min(max(int(round(row)), 0), len(curve) - 1)
        for limit in limits:
            name = limit.quantity.name
            if name == saturated_quantity(curve):
                continue
            for names, data in ((curve.state_names, curve.states), (curve.control_names, curve.controls),
                                (curve.output_names, curve.outputs)):
                if name in names:
                    value = float(data[at, list(names).index(name)])
                    if not bool(limit.holds(value)):
                        out.append(f"{name}_{'max' if value > limit.upper else 'min'}")
                    break
    return out


def _interval_kind(label: str, p2_ok: bool, lower, upper) -> str | None:
    """GOOD, "unresolved", "undecided" or None (not stable feasible, or decided infeasible) of an interval."""
    column_ok = p2_ok and lower[1] and upper[1]
    if label == GOOD:
        if lower[0] and upper[0] and p2_ok:
            return GOOD
        return "unresolved" if column_ok else None
    if label in (NONE, MIXED):
        return "undecided" if column_ok else None
    return None


def _record_edges(edges: dict, curves, size: int, j: int, low, high, cells: Cells, p2: float, flags,
                  curve_of) -> None:
    for value, s in (low, high):
        if s < 0:
            continue
        _, _, i, row = _wall_flags(cells, s, p2, flags, curve_of)
        name = curves[i].name
        if name not in edges:
            edges[name] = (np.full(size, np.nan), np.full(size, np.nan))
        edges[name][0][j], edges[name][1][j] = value, row


def edge_outputs(region: Region, curves: dict, names: tuple[str, ...]) -> dict[str, dict[str, np.ndarray]]:
    """Per bounding curve, the outputs ``names`` (SI, interpolated along the curve on the grid) where that
    curve is the region's edge (NaN elsewhere): e.g. the turn rate and radius along the envelope's edge."""
    out = {}
    for name, (_, rows) in region.edges.items():
        curve = curves.get(name)
        if curve is None or not all(n in curve.output_names for n in names) or not np.any(np.isfinite(rows)):
            continue
        on_edge = np.isfinite(rows)
        at = np.where(on_edge, rows, 0.0)
        series = {}
        for n in names:
            column = curve.outputs[:, list(curve.output_names).index(n)]
            series[n] = np.where(on_edge, np.interp(at, np.arange(column.size), column), np.nan)
        out[name] = series
    return out
