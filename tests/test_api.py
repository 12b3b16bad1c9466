"""The Python API exposes simulation as well as continuation, and intervals carry units (issue 18)."""

from __future__ import annotations

import pytest

from airship_cli import api
from airship_cli.resources import scenarios_dir


def test_api_flies_writes_and_reads_a_simulation(tmp_path):
    text = (f"kind: simulation\nname: short\ninitial:\n  trim: {{scenario: {scenarios_dir() / 'straight_level.yaml'}, "
            "pick: {parameter_deg: 1.3145}}\nphases:\n  - {name: hold, hold: {}, until: {time_s: 20}}\n")
    path = tmp_path / "short.yaml"
    path.write_text(text)
    result = api.simulate_scenario(path, tmp_path / "short.h5")
    back = api.read_simulation(tmp_path / "short.h5")
    run = back.runs["short"]
    assert run.status == "ok" and run.time[-1] == pytest.approx(20.0)
    assert run.states[0, 0] == pytest.approx(result.runs["short"].states[0, 0], rel=0, abs=0)
    again = api.run_simulation(api.load_simulation(path))
    api.write_simulation(again, tmp_path / "again.h5")
    assert api.read_simulation(tmp_path / "again.h5").runs["short"].status == "ok"


def test_api_intervals_carry_the_parameter_unit():
    from tests.cli.test_display import _generic

    branch = _generic()
    [stable] = api.intervals(branch, "stable")
    assert stable.unit == "rad" and stable.to_point == "H"
    with pytest.raises(ValueError, match="unknown interval kind"):
        api.intervals(branch, "stabel")


def test_api_follow_curve_defaults_to_both_directions_like_a_curves_entry():
    """The fold of the cusp normal form from LP1 (a = -2, b = 3) over b in [-1, 3.5]: by default both halves,
    joined (b from below 3 up to 3.5), as a YAML ``curves:`` entry without ``direction`` does; ``"up"`` and
    +1 give the same single half; 27 a^2 = 4 b^3 on every point (validation.md §6)."""
    import numpy as np

    from airship_cli import api
    from airship_cli.maneuver.curves import with_curves
    from airship_cli.maneuver.problem import build_problem
    from airship_cli.resources import scenarios_dir

    text = (scenarios_dir() / "examples" / "cusp.yaml").read_text()
    text = text.replace("range: [-1.0, 3.0], direction: down,", "range: [-1.0, 3.5],")
    scenario = api.scenario_from_text(text)
    result = api.run_continuation(scenario)
    lp = next(p for p in result.branches["main"].special_points if p.kind == "LP")
    both = api.follow_curve(result, lp, "b", (-1.0, 3.5), name="fold_ab", max_points=200)
    yaml_curve = with_curves(build_problem(scenario), result)[0]["fold_ab"]
    np.testing.assert_array_equal(both.parameters, yaml_curve.parameters)
    a, b = both.parameters[:, 0], both.parameters[:, 1]
    assert b.max() == pytest.approx(3.5, abs=1e-9) and b.min() < 2.9
    assert np.max(np.abs(27 * a**2 - 4 * b**3)) < 1e-6
    up = api.follow_curve(result, lp, "b", (-1.0, 3.5), direction="up", max_points=200)
    plus = api.follow_curve(result, lp, "b", (-1.0, 3.5), direction=1, max_points=200)
    np.testing.assert_array_equal(up.parameters, plus.parameters)
    assert up.parameters[:, 1].min() == pytest.approx(3.0, abs=1e-9) and len(up) < len(both)
    with pytest.raises(ValueError, match="'both', 'up' or 'down'"):
        api.follow_curve(result, lp, "b", (-1.0, 3.5), direction="sideways")
