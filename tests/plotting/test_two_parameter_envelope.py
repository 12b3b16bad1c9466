"""The shaded envelope of a two-parameter figure: the stable feasible region of the level turn in
(β, δe), decided from the β = −25° branch and bounded by its curves, checked against independent
one-parameter branches at other β."""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from airship_cli import api
from airship_cli.plotting.envelope_region import stable_feasible_region
from airship_cli.plotting.two_parameter import _limits, curve_figures, envelope_turns

ROOT = Path(__file__).resolve().parents[2]
ENVELOPE = ROOT / "scenarios" / "envelopes" / "level_turn_beta.yaml"
LEVEL_TURN = ROOT / "scenarios" / "level_turn.yaml"
# The region's edge is the curves linearly interpolated between their points (steps <= 0.1 in SI) on a
# 400-point grid in beta: a chord error of up to ~0.01 deg where the throttle saturation curve is steep.
EDGE_TOL_DEG = 0.02


@cache
def envelope():
    result = api.run_continuation(api.load_scenario(ENVELOPE))
    curves = list(result.curves.values())
    region = stable_feasible_region(curves, result.branches["main"], curves[0].start_parameters[1], _limits(result))
    return result, curves, region


@cache
def branch_at(beta_deg: float):
    text = LEVEL_TURN.read_text().replace("beta_deg: -25.0", f"beta_deg: {beta_deg!r}")
    scenario = api.scenario_from_text(text, source=str(LEVEL_TURN), base_dir=LEVEL_TURN.parent)
    return api.run_continuation(scenario).branches["main"]


@pytest.mark.parametrize("beta_deg", [-28.0, -20.0, -8.0])
def test_envelope_at_another_beta_is_the_stable_feasible_interval_of_the_branch_at_that_beta(beta_deg):
    """Below the corner (β ≈ −19.3°) the throttle saturation bounds the envelope, above it the Hopf
    curve; the branch run at that β starts being stable and feasible at the later of its located H and
    throttle_max points and stays so to the end of its range (δe = 30°)."""
    _, _, region = envelope()
    (interval,) = region.interval_at(math.radians(beta_deg))
    branch = branch_at(beta_deg)
    located = [p.parameter for p in branch.special_points if p.kind == "H" or p.name == "throttle_max"]
    ok = branch.stable & branch.feasible
    assert np.all(ok[branch.parameter > max(located) + 1e-9])  # the branch: stable feasible past both
    assert not np.any(ok[branch.parameter < max(located) - 1e-9])
    assert math.degrees(interval[0]) == pytest.approx(math.degrees(max(located)), abs=EDGE_TOL_DEG)
    assert math.degrees(interval[1]) == pytest.approx(math.degrees(branch.parameter.max()), abs=1e-9)


def test_envelope_ends_at_the_sideslip_limit_without_a_curve_of_its_own():
    """|β| ≤ 30° is a limit on the second parameter itself: the throttle saturation curve's trims break
    it past β = −30°, so nothing is shaded there (the branch at β = −25° says nothing about it)."""
    _, _, region = envelope()
    assert region.interval_at(math.radians(-30.5)) == []
    assert region.interval_at(math.radians(-29.5)) != []
    # decided infeasible (the limit is on β itself), not left undecided
    left = region.p2 < math.radians(-30.5)
    assert all(not np.any(np.isfinite(lo[left])) for lo, _ in region.unresolved)


def test_envelope_figure_shades_the_region_and_writes_the_turn_at_its_corner():
    result, curves, region = envelope()
    turns = envelope_turns(region, curves)
    # the region's two corners: Hopf x throttle saturation (β ≈ −19.3°) and, on the sideslip limit,
    # throttle saturation x β = −30° (a column of the region's grid at every crossing: both found)
    hopf = next(c for c in curves if c.kind == "H")
    throttle = next(c for c in curves if c.kind == "SAT-throttle_max")
    (corner,) = [p for p in hopf.special("SAT") if p.name == "throttle_max"]
    (on_limit,) = [p for p in throttle.special("SAT") if p.name == "beta_min"]
    assert sorted(p for p, _ in turns["corners"]) == sorted([corner.parameters, on_limit.parameters])
    ((p1, p2), (rate, radius)), = [c for c in turns["corners"] if c[0] == corner.parameters]
    assert (p1, p2) == corner.parameters
    names = list(hopf.output_names)
    assert rate == hopf.outputs[corner.index, names.index("turn_rate")]
    assert abs(radius) == pytest.approx(abs(hopf.outputs[corner.index, names.index("turn_radius")]), rel=1e-12)
    # an independent check of the corner's turn: ψ̇ = V cos γ / R for a level turn
    V = hopf.states[corner.index, hopf.state_names.index("V")]
    assert abs(rate) * abs(radius) == pytest.approx(V, rel=1e-6)
    (fig,) = curve_figures(result, "level_turn_beta").values()
    ax = fig.axes[0]
    assert any(type(c).__name__ in ("PolyCollection", "FillBetweenPolyCollection") for c in ax.collections)
    texts = " ".join(t.get_text() for t in ax.texts)
    assert "deg/s" in texts and "envelope edge" in texts


def test_level_turn_rudder_stays_inside_its_travel_over_the_envelope_so_it_has_no_saturation_curve():
    """|δr| holding β peaks near β = −32° below the 30° fin travel (vehicle limits) on every curve of the
    envelope, and no branch at any β of the range has a rudder saturation point to follow."""
    result, curves, _ = envelope()
    travel = math.radians(30.0)
    for curve in curves:
        rudder = np.abs(curve.controls[:, curve.control_names.index("rudder")])
        assert rudder.max() < travel - math.radians(0.5), curve.name
    names = [p.name for p in result.branches["main"].special_points]
    assert "rudder_min" not in names and "rudder_max" not in names
    hopf = next(c for c in curves if c.kind == "H")
    rudder = np.abs(hopf.controls[:, hopf.control_names.index("rudder")])
    assert math.degrees(hopf.parameters[np.argmax(rudder), 1]) == pytest.approx(-32.0, abs=1.5)
