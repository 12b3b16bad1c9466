"""The start search finds a flying trim, not the trivial V = 0 root of the equations."""

from __future__ import annotations

import math

from airship_cli.maneuver import build_problem
from airship_cli.maneuver.start import search_start
from airship_cli.model.domain import MIN_AIRSPEED
from airship_cli.resources import scenarios_dir
from airship_cli.scenario import load_scenario


def test_start_search_never_returns_the_zero_airspeed_state():
    # regression: with throttle freed, V = 0, throttle = 0 solves every equation; the search found it
    scenario = load_scenario(scenarios_dir() / "straight_level.yaml")
    mp = build_problem(scenario)
    u = search_start(mp, scenario.parameter.start)
    names = list(mp.problem.unknown_names)
    assert u[names.index("V")] > MIN_AIRSPEED
    # the paper's cruise (Eqs. 40-41) at this elevator: V = 14.67 m/s, alpha = theta = -0.48 deg
    assert abs(u[names.index("V")] - 14.67) < 0.5
    assert abs(math.degrees(u[names.index("alpha")]) + 0.48) < 0.1
