"""The what-if level-turn envelope with the rudder travel cut to ±27.6° (scenarios/envelopes/
level_turn_beta_rudder.yaml): its rudder saturation curve, followed in β, and the corners where it
crosses the Hopf and throttle saturation curves, checked against one-parameter branches run at the
corners' β (as test_two_parameter_envelope.py checks the shipped envelope)."""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from airship_cli import api
from airship_cli.plotting.envelope_region import stable_feasible_region
from airship_cli.plotting.two_parameter import _limits, curve_figures

ROOT = Path(__file__).resolve().parents[2]
WHAT_IF = ROOT / "scenarios" / "envelopes" / "level_turn_beta_rudder.yaml"
TRAVEL = math.radians(27.6)
# Both sides are located points: on the one-parameter branch by the locator (Newton to 1e-9; the H point
# by the root of its test function, seen to agree to ~1e-9 deg), on the curve by the curve's event location.
CORNER_TOL_DEG = 1e-6


@cache
def envelope():
    return api.run_continuation(api.load_scenario(WHAT_IF))


@cache
def branch_at(beta_deg: float):
    """The what-if scenario's own elevator branch at another β (its curves left out)."""
    text = WHAT_IF.read_text().split("\ncurves:")[0].replace("beta_deg: -25.0", f"beta_deg: {beta_deg!r}")
    return api.run_continuation(api.scenario_from_text(text, source=str(WHAT_IF), base_dir=WHAT_IF.parent)).branches[
        "main"]


def _rudder_curve():
    return envelope().curves["rudder_min_beta"]


def test_rudder_saturation_curve_holds_the_rudder_at_its_cut_travel_along_beta():
    curve = _rudder_curve()
    assert curve.kind == "SAT-rudder_min"
    rudder = curve.controls[:, curve.control_names.index("rudder")]
    np.testing.assert_allclose(rudder, -TRAVEL, atol=1e-9)
    beta = curve.states[:, curve.state_names.index("beta")]
    np.testing.assert_allclose(beta, curve.parameters[:, 1], atol=1e-9)   # the constraint still holds
    # nearly vertical in (β, δe): the rudder holding β hardly depends on the elevator
    assert np.ptp(np.degrees(curve.parameters[:, 1])) < 1.0
    assert math.degrees(np.ptp(curve.parameters[:, 0])) > 25.0


@pytest.mark.parametrize("kind, name", [("H", "H"), ("SAT", "throttle_max")])
def test_rudder_envelope_corners_equal_the_crossings_of_one_parameter_runs_at_their_beta(kind, name):
    """At the corner's β the elevator branch meets the rudder limit exactly where it meets the other
    curve's point (its Hopf point, its throttle saturation): both at the corner's δe."""
    (corner,) = [p for p in _rudder_curve().special_points if p.kind == kind and p.name == name]
    elevator, beta = (math.degrees(v) for v in corner.parameters)
    branch = branch_at(beta)
    located = {p.name: math.degrees(p.parameter) for p in branch.special_points if p.kind in ("H", "SAT")}
    assert located["rudder_min"] == pytest.approx(elevator, abs=CORNER_TOL_DEG)
    assert located[name] == pytest.approx(elevator, abs=CORNER_TOL_DEG)


@pytest.mark.parametrize("curve_name, corner", [("hopf_beta", ("H", "H")),
                                                ("throttle_max_beta", ("SAT", "throttle_max"))])
def test_rudder_corner_is_recorded_alike_on_the_crossing_curve(curve_name, corner):
    """The Hopf (throttle) curve records the rudder limit where the rudder curve records it."""
    result = envelope()
    (on_rudder,) = [p for p in _rudder_curve().special_points if (p.kind, p.name) == corner]
    (on_other,) = [p for p in result.curves[curve_name].special_points if p.name == "rudder_min"]
    np.testing.assert_allclose(np.degrees(on_other.parameters), np.degrees(on_rudder.parameters),
                               atol=CORNER_TOL_DEG)


def test_rudder_envelope_ends_at_the_rudder_curve_and_is_decided_beyond_it():
    """Left of the rudder curve every trim needs more than ±27.6°: nothing shaded, nothing left undecided
    (the curve runs from V_max to the end of the elevator range, so the limit's edge crosses no column
    beyond it); right of it the throttle saturation curve is the lower edge, as on the branch there."""
    result = envelope()
    curves = list(result.curves.values())
    region = stable_feasible_region(curves, result.branches["main"], curves[0].start_parameters[1], _limits(result))
    assert region.interval_at(math.radians(-26.0)) == []
    left = region.p2 < math.radians(-25.3)
    assert all(not np.any(np.isfinite(lo[left])) for lo, _ in region.unresolved)
    (interval,) = region.interval_at(math.radians(-22.0))
    branch = branch_at(-22.0)
    (throttle,) = [p.parameter for p in branch.special_points if p.name == "throttle_max"]
    assert "rudder_min" not in [p.name for p in branch.special_points]
    assert math.degrees(interval[0]) == pytest.approx(math.degrees(throttle), abs=0.02)
    (fig,) = curve_figures(result, "level_turn_beta_rudder").values()
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert any("rudder_min_beta" in t for t in labels)
