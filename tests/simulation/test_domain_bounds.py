"""The simulator's departure bounds are the model's one valid domain (model/domain.py)."""

import numpy as np

from airship_cli.model import domain
from airship_cli.model.atmosphere import MAX_ALTITUDE_M, MIN_ALTITUDE_M
from airship_cli.model.names import ALPHA, BETA, PHI, THETA, Z_E, V
from airship_cli.simulation.integrate import safety_bounds


def test_flight_bounds_are_the_model_domain():
    bounds, labels = safety_bounds()
    rows = {(int(i), float(d)): float(o) for i, o, d in zip(bounds.index, bounds.offset, bounds.direction,
                                                               strict=True)}
    assert rows[(V, -1.0)] == domain.MIN_AIRSPEED
    for i in (ALPHA, BETA, PHI, THETA):
        assert rows[(i, 1.0)] == domain.FLIGHT_ANGLE_LIMIT
        assert rows[(i, -1.0)] == -domain.FLIGHT_ANGLE_LIMIT
    lo, hi = domain.FLIGHT_ALTITUDE_RANGE_M
    assert MIN_ALTITUDE_M < lo < hi < MAX_ALTITUDE_M   # a step past the bound is still in the atmosphere
    assert np.count_nonzero(bounds.index == Z_E) == 2
    assert "airspeed below 0.5 m/s" in labels and "|theta| above 80 deg (the model's domain)" in labels

