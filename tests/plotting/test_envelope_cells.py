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
from airship_cli.plotting.two_parameter import _limits, curve_figures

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


def test_cstr_past_the_crossing_in_projection_of_the_hopf_and_the_upper_fold_is_undecided(cstr):
    """The Hopf curve (on the upper sheet, past the lower fold) and the upper fold (the lower sheet's end)
    cross near B = 15.5 in the plane only: they are different equilibria and neither curve records a
    meeting there. No verdict of the B = 14 line is carried across it: at B = 17 nothing is shaded and
    the whole column, also the cell between the Hopf curve and the upper fold, is undecided (left of the
    crossing, at B = 14.5 and 15, the region is unchanged: the test above)."""
    _, _, region = cstr
    exact = cstr_points(17.0)
    assert exact["hopf"] < exact["fold_upper"]
    assert region.interval_at(17.0) == []
    covered = [(float(np.interp(17.0, region.p2, lo)), float(np.interp(17.0, region.p2, hi)))
               for lo, hi in region.undecided]
    for d in (0.01, 0.5 * (exact["hopf"] + exact["fold_upper"]), 0.25):
        assert any(a < d < b for a, b in covered)


def test_cstr_figure_names_the_hopf_curve_and_the_rule_of_the_shading(cstr):
    """The Hopf curve starts on its neutral-saddle stretch (dotted): it is named at its first solid one."""
    result, _, _ = cstr
    (fig,) = curve_figures(result, "cstr").values()
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "h1_B (H)" in labels and "lp1_B (LP)" in labels
    assert any("at least one stable feasible trim" in t for t in labels)
    assert not any("ρ" in t for t in labels)   # a generic model: no density, no altitude mode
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
    stable region is p1 > 0.5 on [0, 0.5] only. What lies past the end was not computed (the Hopf line
    stopped there): blank, "not computed", not "undecided" (MATCONT's plane; issue 15, last trial)."""
    hopf = Line("h", "H", 0.5, 0.0, (0.0, 0.5))
    sat = Line("s", "SAT-throttle_max", 0.2, 0.0, (0.0, 1.0))
    p1 = np.linspace(0.0, 1.0, 101)
    branch = Branch(p1, p1 > 0.5, p1 > 0.2)
    region = stable_feasible_region([hopf, sat], branch, 0.25)
    assert region.interval_at(0.25) == [pytest.approx((0.5, 1.0), abs=1e-12)]
    assert region.interval_at(0.49) == [pytest.approx((0.5, 1.0), abs=1e-12)]
    assert region.interval_at(0.75) == []
    blank = [(float(np.interp(0.75, region.p2, lo)), float(np.interp(0.75, region.p2, hi)))
             for lo, hi in region.not_computed]
    assert any(a <= 0.21 and b >= 0.99 for a, b in blank if math.isfinite(a))
    assert not _undecided_at(region, 0.75)
    assert region.beyond == ("curve:h",)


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


@dataclass
class Meeting:
    kind: str
    index: int
    parameters: tuple[float, float]   # (p1, p2)


def _crossing_lines(records: tuple = (), hopf_span: tuple[float, float] = (-1.0, 1.0)):
    """A Hopf line p1 = 0.3 − 0.2 p2 and a V_max saturation line p1 = 0.3 − 0.6 p2 on p2 in [−1, 1]: they
    cross at p2 = 0 (row 10 of both); the branch at p2 = 0.5 is stable above the Hopf line (p1 > 0.2) and
    feasible above the saturation line (p1 > 0)."""
    hopf = Line("h", "H", 0.3, -0.2, hopf_span, special_points=records)
    sat = Line("v", "SAT-V_max", 0.3, -0.6, (-1.0, 1.0))
    p1 = np.linspace(-0.5, 1.0, 151)
    return stable_feasible_region([hopf, sat], Branch(p1, p1 > 0.2, p1 > 0.0), 0.5)


def _undecided_at(region, p2: float) -> list[tuple[float, float]]:
    return [(float(np.interp(p2, region.p2, lo)), float(np.interp(p2, region.p2, hi)))
            for lo, hi in region.undecided if math.isfinite(float(np.interp(p2, region.p2, lo)))]


def test_cells_are_not_joined_across_a_crossing_in_projection_that_no_curve_records():
    """Right of the crossing the branch decides: stable feasible above the Hopf line. Left of it (p2 < 0)
    the lines cross in the plane only (nothing recorded): no verdict is carried there, the whole column
    at p2 = −0.5 is undecided, not shaded above the saturation line (the trial's sl_tilt inversion)."""
    region = _crossing_lines()
    assert region.interval_at(0.5) == [pytest.approx((0.2, 1.0), abs=1e-12)]
    assert region.interval_at(-0.5) == []
    undecided = _undecided_at(region, -0.5)
    for p1 in (-0.4, 0.5, 0.9):   # below both lines, between them, above both
        assert any(a < p1 < b for a, b in undecided)


def test_nothing_is_carried_past_the_end_of_a_curve_stopped_before_a_crossing_in_projection():
    """The same lines with the Hopf line stopped at p2 = 0.2 (as by max_points), before the crossing: its
    continuation would cross the saturation line unseen. Nothing joins across its end's p2, also not the
    cell below the saturation line (infeasible at p2 = 0.5): at p2 = −0.5 the whole column is not computed
    (past the Hopf line's end), neither shaded nor left blank as decided."""
    region = _crossing_lines(hopf_span=(0.2, 1.0))
    assert region.interval_at(0.5) == [pytest.approx((0.2, 1.0), abs=1e-12)]
    assert region.interval_at(-0.5) == []
    blank = [(float(np.interp(-0.5, region.p2, lo)), float(np.interp(-0.5, region.p2, hi)))
             for lo, hi in region.not_computed if math.isfinite(float(np.interp(-0.5, region.p2, lo)))]
    for p1 in (-0.4, 0.5, 0.9):
        assert any(a < p1 < b for a, b in blank)


def test_a_crossing_the_curves_record_still_joins_the_cells():
    """The same lines with the crossing recorded on the Hopf line (a SAT point at its row 10, p2 = 0): a
    corner of the envelope; the cell above both lines is joined across it and shaded at p2 = −0.5 above
    the saturation line (p1 > 0.6)."""
    region = _crossing_lines((Meeting("SAT", 10, (0.3, 0.0)),))
    assert region.interval_at(-0.5) == [pytest.approx((0.6, 1.0), abs=1e-12)]


SL_TILT = """\
name: sl_tilt
vehicle: stratospheric_gertler
condition:
  density_kgpm3: 0.075
  controls: {tilt_deg: TILT}
  vehicle: {propulsion.mode: thrust, propulsion.max_thrust_N: 6000.0}
continuation:
  parameter: elevator_deg
  start: 1.3145
  range: [-2.0, 25.0]
  direction: both
  step: {initial: 0.01, min: 1.0e-7, max: 0.1}
  max_points: 400
constraints: {gamma_deg: 0.0, beta_deg: 0.0, phi_deg: 0.0}
free: [throttle, rudder, aileron]
"""
SL_TILT_CURVES = """\
curves:
  - {from: H, parameter: tilt_deg, range: [-30.0, 60.0], name: hopf_tilt}
  - {from: SAT V_max, parameter: tilt_deg, range: [-30.0, 60.0], name: vmax_tilt}
"""


def _run(tmp_path, name: str, text: str):
    path = tmp_path / f"{name}.yaml"
    path.write_text(text)
    return api.run_continuation(api.load_scenario(path))


def test_straight_level_tilt_envelope_is_undecided_past_the_hopf_and_vmax_crossing_in_projection(tmp_path):
    """The new user's sl_tilt: the level Hopf (V ≈ 17.4 m/s) and V_max (25 m/s) curves in thrust tilt cross
    in the plane near tilt −5.2° only. The region decided by the tilt = 0 branch (stable feasible above its
    Hopf point) is not carried past it: at tilt −10° nothing is shaded (it was: elevator above V_max,
    where the one-parameter branch at tilt −10° is infeasible, and no trims exist above 1.533°), and the
    branch's own stable feasible part there (elevator −2° to its Hopf point) is undecided, not blank."""
    result = _run(tmp_path, "sl_tilt", SL_TILT.replace("TILT", "0.0") + SL_TILT_CURVES)
    curves = list(result.curves.values())
    region = stable_feasible_region(curves, result.branches["main"], 0.0, _limits(result))
    hopf0 = next(p.parameter for p in result.branches["main"].special_points if p.kind == "H")
    top = max(float(np.max(result.branches["main"].parameter)), *(float(np.max(c.parameters[:, 0])) for c in curves))
    assert region.interval_at(0.0) == [(pytest.approx(hopf0, abs=2e-4), pytest.approx(top, abs=1e-12))]

    one = _run(tmp_path, "sl_tilt_m10", SL_TILT.replace("TILT", "-10.0")).branches["main"]
    ok = np.asarray(one.stable, dtype=bool) & np.asarray(one.feasible, dtype=bool)
    hopf, vmax = (next(p.parameter for p in one.special_points if p.kind == k) for k in ("H", "SAT"))
    assert math.degrees(hopf) == pytest.approx(1.1654, abs=1e-3)
    assert math.degrees(vmax) == pytest.approx(1.4299, abs=1e-3)
    assert float(np.max(one.parameter[ok])) == pytest.approx(hopf, abs=1e-6)   # stable feasible: [−2°, H]
    tilt = math.radians(-10.0)
    assert region.interval_at(tilt) == []
    undecided = _undecided_at(region, tilt)
    for elevator_deg in (0.0, 1.3, 2.0):   # stable feasible, unstable feasible, no trim (one-parameter run)
        assert any(a < math.radians(elevator_deg) < b for a, b in undecided)


def test_airship_envelope_legend_says_the_stability_is_at_fixed_density(tmp_path):
    """The envelope's stability is the paper's, of the 8 states at fixed ρ (the altitude mode is not in it;
    in other scenarios many trims are unstable with it): the legend of the shading says so."""
    result = _run(tmp_path, "sl_tilt", SL_TILT.replace("TILT", "0.0") + SL_TILT_CURVES)
    assert result.branches["main"].has_altitude_mode
    (fig,) = curve_figures(result, "sl_tilt").values()
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "stable (at fixed ρ: no altitude mode) and feasible (envelope): at least one stable feasible trim" in labels
