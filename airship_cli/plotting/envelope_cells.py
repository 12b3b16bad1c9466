"""The cells of a two-parameter plane cut by curves, and which of them one branch decides.

The plane (second parameter p2 across, branch parameter p1 up) is cut by walls: the pieces of the fold,
Hopf and saturation curves (a Hopf curve's neutral-saddle stretches are no wall: no eigenvalue crosses
there). Inside a cell no eigenvalue crosses the imaginary axis and no limit becomes active, so each
sheet of equilibria over the cell keeps its stability and feasibility, and the number of sheets is the
same throughout (they are born and die in pairs on fold curves, which are walls). A cell is then
decided by the branch's (sampled) points on its line p2 = p2₀ that lie inside it:

- ``GOOD``: a visit of the branch (a run of consecutive points in the cell) is stable and feasible
  throughout: one sheet there is, so at least one stable feasible trim exists everywhere in the cell;
- ``BAD``: every visit is unstable or infeasible throughout (the sheets the branch follows there);
- ``MIXED``: a visit changes status inside the cell, across no wall: a boundary that has no curve here
  (a limit without its saturation curve, a Hopf point whose curve was not followed): undecided;
- ``NONE``: no branch point lies in the cell: undecided.

The decomposition is exact for the curves as polylines: the columns are every vertex, every crossing of
two segments, the branch's line and a uniform grid, so that between two columns each wall is one
straight segment and the walls do not cross (a trapezoidal decomposition); cells are the gaps between
walls in each strip, joined across columns where they overlap. A wall that ends inside the plane, on no
other wall and not at the plane's edge (a curve stopped by ``max_points``), would let two sides of it
join around its end, and its unfollowed continuation may cross the other walls beyond it: there the
whole column is cut, so what lies beyond the end's p2 is left to itself (undecided unless the branch
passes there).

Two curves that cross in the projection need not meet in state space: on different sheets (the Hopf
curve at one airspeed, the V_max curve at another) the cells on either side of the crossing's p2 are
not the same sheets' cells, and a verdict carried across would be a guess (issue 15, trial: the
straight-level Hopf and V_max curves in thrust tilt). A crossing is trusted only where the curves record
it (a special point of a meeting kind, ``MEETINGS``, on either curve within ``NEAR`` of the crossing, as
the Hopf curve records a SAT point where it meets a saturation curve); at every other crossing the whole
column is cut: nothing joins across it, so the far side is undecided unless the branch passes there
(conservative: also cells far from the crossing stay apart). Pure data (SI).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

GOOD, BAD, MIXED, NONE = "good", "bad", "mixed", "none"
GRID = 400   # uniform columns across the plane (beside the vertices and crossings)
# Two gaps join across a column where they overlap by more than this fraction of the plane's height: a
# curve that ends on another (located to ~1e-9) or two that cross within rounding of a column leave no
# opening between the cells they separate.
OPENING = 1e-6
# The special points by which a curve records that it meets another curve there (GH is the curve's own).
MEETINGS = frozenset({"SAT", "H", "LP", "BT", "ZH", "HH", "CP", "BOUND"})
NEAR = 1e-2   # a recorded meeting this close (fraction of the plane's width and height) is the crossing


@dataclass(frozen=True)
class Wall:
    """One piece of a curve that bounds cells: samples ``rows`` of curve ``curve`` (a polyline in (p2, p1))."""

    curve: int
    p2: np.ndarray
    p1: np.ndarray
    rows: np.ndarray


def walls(curves) -> list[Wall]:
    """The boundary pieces of LP, H and SAT curves: runs of at least two samples off a neutral saddle."""
    out = []
    for i, curve in enumerate(curves):
        if curve.kind not in ("LP", "H") and not curve.kind.startswith("SAT"):
            continue
        good = ~np.asarray(curve.neutral_saddle, dtype=bool)
        edges = np.flatnonzero(np.diff(np.concatenate([[0], good.astype(int), [0]])))
        for a, b in zip(edges[::2], edges[1::2], strict=True):
            if b - a >= 2:
                rows = np.arange(a, b)
                out.append(Wall(i, curve.parameters[rows, 1].astype(float), curve.parameters[rows, 0].astype(float),
                                rows))
    return out


@dataclass(frozen=True)
class Segments:
    """Every wall segment, oriented left to right: ends (a2, a1) - (b2, b1), and where it lies on its
    curve (rows r0 at a, r1 at b)."""

    a2: np.ndarray
    a1: np.ndarray
    b2: np.ndarray
    b1: np.ndarray
    wall: np.ndarray
    r0: np.ndarray
    r1: np.ndarray

    def at(self, s: np.ndarray, p2: float) -> np.ndarray:
        """p1 of segments ``s`` at ``p2`` (inside their span)."""
        width = self.b2[s] - self.a2[s]
        f = np.where(width > 0, (p2 - self.a2[s]) / np.where(width > 0, width, 1.0), 0.0)
        return self.a1[s] + f * (self.b1[s] - self.a1[s])

    def row_at(self, s: int, p2: float) -> float:
        """The fractional curve row of segment ``s`` at ``p2``."""
        width = self.b2[s] - self.a2[s]
        f = (p2 - self.a2[s]) / width if width > 0 else 0.0
        return float(self.r0[s] + f * (self.r1[s] - self.r0[s]))


def segments(ws: list[Wall]) -> Segments:
    parts = []
    for k, w in enumerate(ws):
        left = w.p2[:-1] <= w.p2[1:]
        a2, b2 = np.where(left, w.p2[:-1], w.p2[1:]), np.where(left, w.p2[1:], w.p2[:-1])
        a1, b1 = np.where(left, w.p1[:-1], w.p1[1:]), np.where(left, w.p1[1:], w.p1[:-1])
        r0, r1 = np.where(left, w.rows[:-1], w.rows[1:]), np.where(left, w.rows[1:], w.rows[:-1])
        parts.append((a2, a1, b2, b1, np.full(a2.shape, k), r0, r1))
    if not parts:
        return Segments(*(np.empty(0, dtype=float if i < 4 else int) for i in range(7)))
    return Segments(*(np.concatenate([p[i] for p in parts]) for i in range(7)))


@dataclass
class Cells:
    """The decomposition: ``columns`` (C,); per strip k (between columns k and k+1) the spanning segments
    in order from below (``order[k]``), and per gap of strip k its component ``cell[k][g]`` (gap g lies
    between segments order[k][g − 1] and order[k][g]; −1 stands for the plane's bottom and top)."""

    columns: np.ndarray
    box: tuple[float, float]   # p1 bottom and top
    seg: Segments
    order: list[np.ndarray]
    cell: list[np.ndarray]
    ends: tuple[tuple[int, int], ...] = ()   # (column, curve) of every curve end that cuts its whole column

    def extents(self) -> dict[int, tuple[int, int]]:
        """Per component, the first and last column its gaps touch."""
        out: dict[int, tuple[int, int]] = {}
        for k, gaps in enumerate(self.cell):
            for c in gaps.tolist():
                lo, hi = out.get(c, (k, k + 1))
                out[c] = (min(lo, k), max(hi, k + 1))
        return out

    def bounds(self, k: int, side: int) -> tuple[np.ndarray, np.ndarray]:
        """(lower, upper) p1 of the gaps of strip k at its left (side 0) or right (side 1) column."""
        p2 = self.columns[k + side]
        values = self.seg.at(self.order[k], p2) if self.order[k].size else np.empty(0)
        values = np.maximum.accumulate(values) if values.size else values   # a crossing within rounding of p2
        return np.concatenate([[self.box[0]], values]), np.concatenate([values, [self.box[1]]])

    def locate(self, p2_index: int, p1: np.ndarray, tol: float) -> np.ndarray:
        """The component of each point (p1 at column ``p2_index``), −1 on a wall or outside the plane."""
        k = min(p2_index, len(self.order) - 1)
        lower, upper = self.bounds(k, 0 if k == p2_index else 1)
        out = np.full(p1.shape, -1)
        for g, (lo, hi) in enumerate(zip(lower, upper, strict=True)):
            inside = (p1 > lo + tol) & (p1 < hi - tol)
            out[inside] = self.cell[k][g]
        return out


def _dedupe(columns: np.ndarray, tol: float) -> np.ndarray:
    """Sorted unique columns, those closer than ``tol`` to the previous one dropped (a strip of width 1e-15
    would join the two sides of a curve's tip at the plane's edge)."""
    columns = np.unique(columns)
    keep = np.concatenate([[True], np.diff(columns) > tol]) if columns.size else np.zeros(0, dtype=bool)
    return columns[keep]


def _columns(seg: Segments, lo2: float, hi2: float, extra, tol: float) -> np.ndarray:
    base = np.concatenate([np.linspace(lo2, hi2, GRID), seg.a2, seg.b2, np.asarray(extra, dtype=float)])
    return _dedupe(base[(base >= lo2) & (base <= hi2)], tol)


def _nearest(columns: np.ndarray, values: np.ndarray) -> np.ndarray:
    k = np.clip(np.searchsorted(columns, values), 1, max(columns.size - 1, 1))
    return np.where(np.abs(values - columns[k - 1]) <= np.abs(columns[k] - values), k - 1, k)


def _spanning(seg: Segments, columns: np.ndarray) -> tuple[list[list[int]], dict[int, list[tuple[float, float]]]]:
    """Per strip, the segments spanning it (their ends snapped to the nearest column), and per column the
    p1 intervals of segments that lie within one column (vertical)."""
    strips: list[list[int]] = [[] for _ in range(max(len(columns) - 1, 0))]
    vertical: dict[int, list[tuple[float, float]]] = {}
    inside = (seg.b2 >= columns[0]) & (seg.a2 <= columns[-1])
    k0 = _nearest(columns, np.clip(seg.a2, columns[0], columns[-1]))
    k1 = _nearest(columns, np.clip(seg.b2, columns[0], columns[-1]))
    for s in np.flatnonzero(inside):
        if k1[s] == k0[s]:
            vertical.setdefault(int(k0[s]), []).append((float(min(seg.a1[s], seg.b1[s])),
                                                        float(max(seg.a1[s], seg.b1[s]))))
        for k in range(int(k0[s]), int(k1[s])):
            strips[k].append(int(s))
    return strips, vertical


def _crossings(seg: Segments, columns: np.ndarray, strips: list[list[int]]) -> list[float]:
    """p2 of every crossing of two segments strictly inside a strip."""
    out = []
    for k, members in enumerate(strips):
        if len(members) < 2:
            continue
        s = np.asarray(members)
        left, right = seg.at(s, columns[k]), seg.at(s, columns[k + 1])
        dl, dr = left[:, None] - left[None, :], right[:, None] - right[None, :]
        i, j = np.nonzero(np.triu(dl * dr < 0.0, 1))
        t = dl[i, j] / (dl[i, j] - dr[i, j])
        out.extend((columns[k] + t * (columns[k + 1] - columns[k])).tolist())
    return out


def _records_meeting(curve, p2: float, p1: float, span: tuple[float, float]) -> bool:
    """Whether ``curve`` records a meeting (a ``MEETINGS`` point) within ``NEAR`` of the plane's width and
    height (``span``) of (p2, p1): the polylines' crossing is off the located point by their chord errors,
    more where the curves meet tangentially (a Hopf curve leaving a fold curve at BT)."""
    return any(p.kind in MEETINGS and abs(p.parameters[1] - p2) <= NEAR * span[0]
               and abs(p.parameters[0] - p1) <= NEAR * span[1] for p in curve.special_points)


def _swapped(before: dict, after: dict) -> list[tuple[int, int]]:
    """The segment pairs (of ``before``) whose walls' order swaps from ``before`` to ``after``: both dicts map
    (wall, row at the column) to a segment, in order from below."""
    rank = {key: r for r, key in enumerate(after)}
    common = [key for key in before if key in rank]
    return [(before[lower], before[upper]) for i, lower in enumerate(common) for upper in common[i + 1:]
            if rank[upper] < rank[lower]]


def _unrecorded(curves, ws: list[Wall], seg: Segments, cells: Cells) -> list[int]:
    """The columns at which two walls cross (their order swaps from the strip before to the one after:
    every crossing is a column) and neither curve records a meeting there: crossings in projection only,
    as far as the curves tell."""
    span = (cells.columns[-1] - cells.columns[0], cells.box[1] - cells.box[0])
    out = []
    for k in range(1, len(cells.order)):
        p2 = float(cells.columns[k])
        before, after = ({(int(seg.wall[s]), round(seg.row_at(int(s), p2), 6)): int(s) for s in cells.order[m]}
                         for m in (k - 1, k))
        for pair in _swapped(before, after):
            p1 = float(seg.at(np.array([pair[0]]), p2)[0])
            if not any(_records_meeting(curves[ws[seg.wall[u]].curve], p2, p1, span) for u in pair):
                out.append(k)
                break
    return out


class _Union:
    def __init__(self) -> None:
        self.parent: list[int] = []

    def new(self) -> int:
        self.parent.append(len(self.parent))
        return len(self.parent) - 1

    def find(self, a: int) -> int:
        while self.parent[a] != a:
            self.parent[a] = self.parent[self.parent[a]]
            a = self.parent[a]
        return a

    def join(self, a: int, b: int) -> None:
        self.parent[self.find(a)] = self.find(b)


def _open_length(lo: float, hi: float, blocked: list[tuple[float, float]]) -> float:
    """The length of (lo, hi) outside the ``blocked`` intervals."""
    length = hi - lo
    for a, b in blocked:
        length -= max(0.0, min(hi, b) - max(lo, a))
    return length


# The stop reasons that end a curve where the plane ends for it (its range, a limit it stops at, a closed loop).
COMPLETE_ENDS = frozenset({"parameter_min", "parameter_max", "event", "closed_branch"})


def _stopped_short(curve, last: bool) -> bool:
    """Whether the curve's first (or ``last``) row is an end where its computation gave up (``max_points``, a
    minimum step …): its stop reasons are written first end, last end (``"parameter_min, max_points"``)."""
    reasons = [part.strip() for part in str(getattr(curve, "stop_reason", "")).split(",")]
    if len(reasons) != 2:
        return False
    return reasons[int(last)] not in COMPLETE_ENDS


def _dangling_cuts(curves, ws: list[Wall], seg: Segments, columns: np.ndarray, box: tuple[float, float],
                   tol2: float, tol1: float) -> tuple[dict[int, list[tuple[float, float]]], list[tuple[int, int]]]:
    """Per column, the p1 intervals cut at the ends of walls that end inside the plane on no other wall: the
    whole column (the curve goes on past its end, unfollowed, and may cross the other walls there, in the
    projection only as well: nothing is carried across its end's p2); and those ends as (column, curve).
    An end at the top or bottom of the plane is inside it when the curve stopped short there (the plane's
    height is the curves' own: a curve stopped by ``max_points`` at its lowest point makes the bottom)."""
    cuts: dict[int, list[tuple[float, float]]] = {}
    ends: list[tuple[int, int]] = []
    for k, w in enumerate(ws):
        curve = curves[w.curve]
        for p2, p1, row in ((w.p2[0], w.p1[0], w.rows[0]), (w.p2[-1], w.p1[-1], w.rows[-1])):
            short = row in (0, len(curve) - 1) and _stopped_short(curve, row == len(curve) - 1 and row > 0)
            if min(p2 - columns[0], columns[-1] - p2) <= tol2 or (min(p1 - box[0], box[1] - p1) <= tol1
                                                                  and not short):
                continue
            near = np.flatnonzero((seg.a2 <= p2 + tol2) & (seg.b2 >= p2 - tol2) & (seg.wall != k))
            values = seg.at(near, float(p2)) if near.size else np.empty(0)
            if values.size and np.min(np.abs(values - p1)) <= tol1:
                continue
            j = int(np.argmin(np.abs(columns - p2)))
            cuts.setdefault(j, []).append((float(box[0]), float(box[1])))
            ends.append((j, w.curve))
    return cuts, ends


def decompose(curves, lo2: float, hi2: float, box: tuple[float, float], extra=()) -> Cells:
    """The cells of the plane [lo2, hi2] × ``box`` cut by the curves' walls (``extra``: further columns)."""
    ws = walls(curves)
    seg = segments(ws)
    tol2 = 1e-9 * max(hi2 - lo2, 1e-300)
    columns = _columns(seg, lo2, hi2, extra, tol2)
    columns = _dedupe(np.concatenate([columns, _crossings(seg, columns, _spanning(seg, columns)[0])]), tol2)
    strips, cuts = _spanning(seg, columns)
    span1 = max(box[1] - box[0], 1e-300)
    # an end on another wall: within a thousandth of the walls' own height (the plane's may be the branch's,
    # many times theirs: δe to 25° over curves within 0.4 .. 0.9°)
    walls_span = float(np.ptp(np.concatenate([seg.a1, seg.b1]))) if seg.a1.size else span1
    dangling, ends = _dangling_cuts(curves, ws, seg, columns, box, tol2, 1e-3 * min(span1, max(walls_span, 1e-300)))
    for j, blocked in dangling.items():
        cuts.setdefault(j, []).extend(blocked)
    eps = OPENING * span1
    union = _Union()
    order, cell = [], []
    for k, members in enumerate(strips):
        s = np.asarray(members, dtype=int)
        mid = 0.5 * (columns[k] + columns[k + 1])
        s = s[np.argsort(seg.at(s, mid), kind="stable")] if s.size else s
        order.append(s)
        cell.append(np.array([union.new() for _ in range(s.size + 1)]))
    result = Cells(columns, box, seg, order, cell, tuple(ends))
    for k in _unrecorded(curves, ws, seg, result):
        cuts.setdefault(k, []).append((float(box[0]), float(box[1])))
    for k in range(1, len(strips)):
        _join_across(result, union, k, cuts.get(k, []), eps)
    result.cell = [np.array([union.find(int(c)) for c in gaps]) for gaps in cell]
    return result


def _join_across(cells: Cells, union: _Union, k: int, blocked, eps: float) -> None:
    """Join the gaps of strips k − 1 and k that overlap at column k (outside the ``blocked`` cuts)."""
    left_lo, left_hi = cells.bounds(k - 1, 1)
    right_lo, right_hi = cells.bounds(k, 0)
    i = j = 0
    while i < left_lo.size and j < right_lo.size:
        lo, hi = max(left_lo[i], right_lo[j]), min(left_hi[i], right_hi[j])
        if hi - lo > eps and _open_length(lo, hi, blocked) > eps:
            union.join(int(cells.cell[k - 1][i]), int(cells.cell[k][j]))
        if left_hi[i] < right_hi[j]:
            i += 1
        else:
            j += 1


def labels(cells: Cells, p2_0: float, p1: np.ndarray, good: np.ndarray, located: np.ndarray) -> dict[int, str]:
    """GOOD, BAD or MIXED per component the branch's points (``p1`` on the line p2 = ``p2_0``, in branch
    order; ``good``: stable and feasible) visit; components not listed are NONE. A visit ends where the
    branch meets a wall: a point on one, or a ``located`` point (LP, H, SAT ...) near one (within the
    curves' chord error: a fold of the branch touches the fold curve there and turns back into the same
    cell, on another sheet). A located point on no wall (a Hopf point whose curve was not followed) is
    skipped: the status change there has no wall, and the visit is MIXED."""
    j = int(np.argmin(np.abs(cells.columns - p2_0)))
    p1 = np.asarray(p1, dtype=float)
    span = cells.box[1] - cells.box[0]
    where = cells.locate(j, p1, 1e-9 * span)
    near_wall = cells.locate(j, p1, 1e-3 * span) == -1
    out: dict[int, str] = {}
    visit, status = None, None

    def close() -> None:
        if visit is not None:
            previous = out.get(visit)
            out[visit] = MIXED if MIXED in (status, previous) else GOOD if GOOD in (status, previous) else BAD

    for c, ok, at_point, near in zip(where.tolist(), np.asarray(good, dtype=bool).tolist(),
                                     np.asarray(located, dtype=bool).tolist(), near_wall.tolist(), strict=True):
        if c == -1 or (at_point and near):
            close()
            visit = None
            continue
        if at_point:
            continue
        if c != visit:
            close()
            visit, status = c, (GOOD if ok else BAD)
        elif status != (GOOD if ok else BAD):
            status = MIXED
    close()
    return out


def agreed(per_line: list[dict[int, str]]) -> dict[int, str]:
    """The verdict of several lines (the branch and its probe branches, each :func:`labels` at its own p2) on
    the cells: a cell is GOOD (BAD) where every line that visits it says so; MIXED where one line is MIXED or
    two disagree (a boundary without a curve crosses the cell between them: undecided); cells no line visits
    are not listed (NONE)."""
    out: dict[int, str] = {}
    for verdicts in per_line:
        for c, label in verdicts.items():
            previous = out.get(c, label)
            out[c] = label if previous == label else MIXED
    return out
