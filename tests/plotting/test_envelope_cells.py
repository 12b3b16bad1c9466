"""The envelope's region is decided cell by cell of the plane cut by the curves, from the branch's points
in each cell (issue 15, new-user trial: the CSTR's envelope shaded the whole box, also the gap between the
upper fold and the Hopf point at B = 14 where no stable equilibrium exists)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pytest
from scipy.optimize import brentq

from airship_cli import api
from airship_cli.plotting.envelope_region import stable_feasible_region
from airship_cli.plotting.two_parameter import curve_figures

B0, BETA = 14.0, 2.0
CSTR = """\
name: cstr
model:
  function: cstr.py:cstr
  states: [x1, x2]
  parameters: {D: 0.0, B: 14.0, beta: 2.0}
continuation: {parameter: D, start: 0.0, range: [0.0, 0.3], direction: up, max_points: 500,
               step: {initial: 0.001, min: 1.0e-8, max: 0.05}}
start: {states: {x1: 0.0, x2: 0.0}}
curves:
  - {from: LP1, parameter: B, range: [4.0, 20.0], name: lp1_B, max_points: 600}
  - {from: H1, parameter: B, range: [4.0, 20.0], name: h1_B, max_points: 600}
"""
MODEL = """\
import numpy as np
def cstr(x, p):
    D, B, beta = p["D"], p["B"], p["beta"]
    r = D * (1.0 - x[0]) * np.exp(x[1])
    return np.array([-x[0] + r, -x[1] + B * r - beta * x[1]])
"""
# the region's edges are the curves as polylines (steps <= 0.05): a chord error well below this
CHORD_TOL = 2e-4


def cstr_points(b: float) -> dict[str, float]:
    """The equilibria as x2 ↦ (x1 = (1 + β)x2/B, D = x1 e^(−x2)/(1 − x1)): the folds where dD/dx2 = 0, the
    Hopf point where the trace −2 − β − D e^(x2) + B x1 vanishes (independent of the tool)."""
    def d_of(x2):
        x1 = (1.0 + BETA) * x2 / b
        return x1 * math.exp(-x2) / (1.0 - x1)

    def slope(x2, h=1e-7):
        return (d_of(x2 + h) - d_of(x2 - h)) / (2 * h)

    def trace(x2):
        x1 = (1.0 + BETA) * x2 / b
        return -2.0 - BETA - d_of(x2) * math.exp(x2) + b * x1

    grid = np.linspace(0.05, b / (1.0 + BETA) - 1e-3, 4000)

    def roots(f, lo=0.0):
        values = np.array([f(x) for x in grid])
        cross = np.flatnonzero((values[:-1] * values[1:] < 0) & (grid[:-1] > lo))
        return [brentq(f, grid[i], grid[i + 1], xtol=1e-14) for i in cross]

    upper, lower = roots(slope)[:2]   # the upper fold (in D) comes first in x2
    hopf = roots(trace, lower)[0]     # on the sheet past the lower fold
    first = [x for x in roots(trace) if x < upper]   # on the lower sheet, before its fold (B < 13.5, the BT)
    return {"fold_upper": d_of(upper), "fold_lower": d_of(lower), "hopf": d_of(hopf),
            "end_lower_sheet": d_of(first[0]) if first else d_of(upper)}


@pytest.fixture(scope="module")
def cstr(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cstr")
    (folder / "cstr.py").write_text(MODEL)
    result = api.run_continuation(api.scenario_from_text(CSTR, source=str(folder / "cstr.yaml"), base_dir=folder))
    curves = list(result.curves.values())
    return result, curves, stable_feasible_region(curves, result.branches["main"], B0)


def test_cstr_envelope_leaves_the_gap_between_the_upper_fold_and_the_hopf_point_unshaded(cstr):
    """At B = 14 the stable equilibria are D < 0.10574 (the lower sheet, to its fold) and D > 0.13090 (past
    the Hopf point): the region there is those two intervals of [0, 0.3], not the whole box."""
    _, _, region = cstr
    exact = cstr_points(B0)
    assert exact["fold_upper"] == pytest.approx(0.105739, abs=1e-6) and exact["hopf"] == pytest.approx(0.1309, abs=1e-4)
    (low, high) = region.interval_at(B0)
    assert low[0] == 0.0 and low[1] == pytest.approx(exact["fold_upper"], abs=CHORD_TOL)
    assert high[0] == pytest.approx(exact["hopf"], abs=CHORD_TOL) and high[1] == pytest.approx(0.3, abs=1e-12)


@pytest.mark.parametrize("b", [12.5, 13.0, 14.5, 15.0])
def test_cstr_envelope_follows_the_fold_and_hopf_curves_to_other_b(b):
    """Left of their crossing (B ≈ 15.5) the gap at another B is again (end of the lower sheet's stable
    part, Hopf point of the upper sheet) at that B. Between the cusp (B = 12) and the Bogdanov–Takens point
    (B = 13.5) the lower sheet loses stability at a Hopf point of its own just before its fold (0.12563 <
    0.12592 at B = 12.5): the stable interval ends there, not at the fold."""
    exact = cstr_points(b)
    if b < 13.5:
        assert exact["end_lower_sheet"] < exact["fold_upper"]
    intervals = _cstr_region().interval_at(b)
    assert len(intervals) == 2
    assert intervals[0] == (0.0, pytest.approx(exact["end_lower_sheet"], abs=CHORD_TOL))
    assert intervals[1][0] == pytest.approx(exact["hopf"], abs=CHORD_TOL)


_CACHE: dict = {}


def _cstr_region():
    return _CACHE["region"]


@pytest.fixture(autouse=True)
def _share(cstr):
    _CACHE["region"] = cstr[2]


def test_cstr_cell_between_the_hopf_and_the_upper_fold_past_their_crossing_is_undecided(cstr):
    """At B = 17 the Hopf curve lies below the upper fold: the cell between them meets the B = 14 line
    nowhere, so no branch point decides it: not shaded, drawn as undecided. Below and above it the cells
    reached from the branch's stable trims are shaded (the lower sheet; past the Hopf point)."""
    _, _, region = cstr
    exact = cstr_points(17.0)
    assert exact["hopf"] < exact["fold_upper"]
    (low, high) = region.interval_at(17.0)
    assert low[1] == pytest.approx(exact["hopf"], abs=CHORD_TOL)
    assert high[0] == pytest.approx(exact["fold_upper"], abs=CHORD_TOL)
    middle = 0.5 * (exact["hopf"] + exact["fold_upper"])
    covered = [(float(np.interp(17.0, region.p2, lo)), float(np.interp(17.0, region.p2, hi)))
               for lo, hi in region.undecided]
    assert any(a < middle < b for a, b in covered)


def test_cstr_figure_names_the_hopf_curve_and_the_rule_of_the_shading(cstr):
    """The Hopf curve starts on its neutral-saddle stretch (dotted): it is named at its first solid one."""
    result, _, _ = cstr
    (fig,) = curve_figures(result, "cstr").values()
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert "h1_B (H)" in labels and "lp1_B (LP)" in labels
    assert any("at least one stable feasible trim" in t for t in labels)
    assert any(t.startswith("undecided: no branch point") for t in labels)


@dataclass
class Line:
    """A straight curve p1 = a + b p2 on [p2 from, p2 to] (a duck-typed curve record)."""

    name: str
    kind: str
    a: float
    b: float
    span: tuple[float, float]
    special_points: tuple = ()
    stop_reason: str = "parameter_min, parameter_max"
    parameter_names: tuple[str, str] = ("p1", "p2")
    parameters: np.ndarray = field(init=False)

    def __post_init__(self):
        p2 = np.linspace(*self.span, 21)
        self.parameters = np.column_stack([self.a + self.b * p2, p2])
        self.neutral_saddle = np.zeros(p2.size, dtype=bool)

    def __len__(self):
        return self.parameters.shape[0]


@dataclass
class Branch:
    parameter: np.ndarray
    stable: np.ndarray
    feasible: np.ndarray
    special_points: tuple = ()


def test_a_curve_that_stops_inside_the_plane_decides_nothing_beyond_its_end():
    """A Hopf line p1 = 0.5 for p2 in [0, 0.5] only (stopped, say, by max_points) over a saturation line
    p1 = 0.2 across [0, 1]; the branch at p2 = 0.25 is stable above the Hopf line. Right of the Hopf line's
    end the stable and unstable sides would join around it: nothing is decided there (undecided), and the
    stable region is p1 > 0.5 on [0, 0.5] only."""
    hopf = Line("h", "H", 0.5, 0.0, (0.0, 0.5))
    sat = Line("s", "SAT-throttle_max", 0.2, 0.0, (0.0, 1.0))
    p1 = np.linspace(0.0, 1.0, 101)
    branch = Branch(p1, p1 > 0.5, p1 > 0.2)
    region = stable_feasible_region([hopf, sat], branch, 0.25)
    assert region.interval_at(0.25) == [pytest.approx((0.5, 1.0), abs=1e-12)]
    assert region.interval_at(0.49) == [pytest.approx((0.5, 1.0), abs=1e-12)]
    assert region.interval_at(0.75) == []
    undecided = [(float(np.interp(0.75, region.p2, lo)), float(np.interp(0.75, region.p2, hi)))
                 for lo, hi in region.undecided]
    assert any(a <= 0.21 and b >= 0.99 for a, b in undecided if math.isfinite(a))


@dataclass
class Located:
    index: int   # the last sampled row before the located point's row


def test_two_stable_sheets_over_one_cell_shade_it_once():
    """Two fold lines p1 = 0.3 and p1 = 0.6 across the plane (as past a cusp): between them three equilibria,
    the branch (an S over p1, its folds located rows on the lines) stable on its lower and upper sheets.
    The middle cell holds a stable trim of each outer sheet: shaded (at least one stable feasible trim), so
    the whole height is, at every p2; no cell is left undecided."""
    lower, upper = Line("lp_lo", "LP", 0.3, 0.0, (0.0, 1.0)), Line("lp_up", "LP", 0.6, 0.0, (0.0, 1.0))
    up, back, again = np.linspace(0.0, 0.58, 30), np.linspace(0.58, 0.32, 14), np.linspace(0.32, 1.0, 35)
    parameter = np.concatenate([up, [0.6], back, [0.3], again])
    stable = np.concatenate([np.ones(up.size + 1, bool), np.zeros(back.size + 1, bool), np.ones(again.size, bool)])
    folds = (Located(up.size - 1), Located(up.size + back.size))
    branch = Branch(parameter, stable, np.ones(parameter.size, dtype=bool), folds)
    region = stable_feasible_region([lower, upper], branch, 0.25)
    for p2 in (0.0, 0.25, 0.7, 1.0):
        assert region.interval_at(p2) == [pytest.approx((0.0, 1.0), abs=1e-12)]
    assert not any(np.any(np.isfinite(lo)) for lo, _ in region.undecided)
