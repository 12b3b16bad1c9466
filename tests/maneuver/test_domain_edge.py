"""A branch ends at the edge of the model's domain (V = 0.5 m/s, an angle at 90°) instead of going on through
roots of the trim equations that are no flight (the new-user tilt sweep ran to V ≈ 0 and came back with a
"SAT V_min" at a rudder of −245°)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from airship_cli.maneuver.run import run_continuation
from airship_cli.model.domain import MIN_AIRSPEED, TRIM_ANGLE_LIMIT, trim_margin
from airship_cli.scenario import load_scenario

TURN18 = Path(__file__).parent / "data" / "turn18_tilt.yaml"


def test_trim_margin_is_the_nearest_edge_of_the_domain():
    x = np.array([12.0, 0.1, -0.3, 0.0, 0.0, 0.01, 0.2, 0.05])
    assert math.isclose(trim_margin(x), TRIM_ANGLE_LIMIT - 0.3)   # |β| = 0.3 rad is the nearest edge
    x[0] = 0.7
    assert math.isclose(trim_margin(x), 0.7 - MIN_AIRSPEED)
    x[0], x[7] = 12.0, -math.pi / 2
    assert trim_margin(x) == 0.0


def test_a_branch_ends_where_the_airspeed_reaches_the_edge_of_the_domain():
    branch = run_continuation(load_scenario(TURN18)).branches["main"]
    edge = [p for p in branch.special_points if p.kind == "DOMAIN"]
    assert len(edge) == 1
    airspeed = branch.states[:, 0]
    assert math.isclose(float(edge[0].states[0]), MIN_AIRSPEED, rel_tol=1e-6)
    assert np.all(airspeed >= MIN_AIRSPEED * (1 - 1e-6))       # no point beyond the edge
    assert np.all(np.abs(branch.controls) <= math.pi / 2)       # no rudder at −245°
    assert "model_domain" in branch.stop_reason or "model_domain" in branch.message
