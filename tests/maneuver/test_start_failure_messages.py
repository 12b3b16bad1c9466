"""A start that fails says where it stalled, with a finite residual and the point in display units (user trial:
CG above the CV, no 'start': "does not converge (residual norm nan)", no point)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from airship_cli.errors import ConvergenceError, RunError
from airship_cli.maneuver.problem import build_problem
from airship_cli.maneuver.start import correction_failure, find_start, point_text, search
from airship_cli.model.domain import MIN_AIRSPEED
from airship_cli.resources import scenarios_dir, vehicles_dir
from airship_cli.scenario.build import scenario_from_text

LEVEL = """name: cg_above
vehicle: VEHICLE
condition: {density_kgpm3: 0.075, controls: {tilt_deg: 0.0}}
continuation: {parameter: elevator_deg, start: 1.3145, range: [-2.0, 25.0]}
constraints: {gamma_deg: 0.0, beta_deg: 0.0, phi_deg: 0.0}
free: [throttle, rudder, aileron]
"""


@pytest.fixture(scope="module")
def cg_above(tmp_path_factory):
    """The shipped vehicle with its CG 30 m above the CV and no fitted pendulum arm (the user's file)."""
    text = (vehicles_dir() / "stratospheric_gertler.yaml").read_text()
    text = text.replace("cg_below_cv_m: 18.0", "cg_below_cv_m: -30.0").replace("  pendulum_arm_m: 11.3253", "  #")
    text = text.replace("  mass.pendulum_arm_m: {min: 1.57, max: 18.0}\n", "")
    path = tmp_path_factory.mktemp("v") / "cg_above.yaml"
    path.write_text(text)
    return build_problem(scenario_from_text(LEVEL.replace("VEHICLE", str(path))))


def test_a_search_that_ends_on_the_trim_domain_edge_is_no_start_and_says_so_with_a_finite_residual(cg_above):
    found = search(cg_above, cg_above.scenario.parameter.start)
    assert found.edge == ("V",) and not found.found
    assert found.point[0] == pytest.approx(MIN_AIRSPEED, abs=1e-9)
    with pytest.raises(RunError) as exc:
        find_start(cg_above, cg_above.scenario.parameter.start)
    message = str(exc.value)
    norm = float(message.partition("the best residual ‖f‖ = ")[2].split()[0])
    assert math.isfinite(norm) and norm == pytest.approx(found.residual_norm, rel=1e-2)
    assert "at V = 0.5 m/s, alpha = " in message and " deg, " in message
    assert "on the edge of the trim domain" in message and "in V" in message and "nan" not in message


def test_a_start_point_newton_cannot_correct_is_reported_with_its_own_residual_and_point():
    mp = build_problem(scenario_from_text((scenarios_dir() / "level_turn.yaml").read_text()))
    lam0 = mp.scenario.parameter.start
    guess = np.zeros(mp.problem.n_unknowns)
    guess[0], guess[1] = 10.0, math.radians(2.0)            # V = 10 m/s, alpha = 2 deg
    message = correction_failure(mp, guess, lam0, ConvergenceError("x", residual_norm=math.nan))
    expected = float(np.linalg.norm(mp.problem.residual(guess, lam0)))
    assert f"‖f‖ = {expected:.3g} at " in message and "ended at ‖f‖ = nan (diverged)" in message
    assert point_text(mp, guess).startswith("V = 10 m/s, alpha = 2 deg, beta = 0 deg, p = 0 deg/s")
    assert f"elevator_deg = {mp.scenario.parameter.quantity.to_user(lam0):g}" in message
