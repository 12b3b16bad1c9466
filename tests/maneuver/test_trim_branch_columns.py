"""The derived data of a branch and of its special points come from one call of the model (issue 14):
the columns are computed point by point, so a special point's states, controls and outputs are those a
call on that point alone gives, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from airship_cli.api import load_scenario
from airship_cli.continuation import continue_branch
from airship_cli.maneuver import run as mrun
from airship_cli.maneuver.convert import columns, to_trim_branch
from airship_cli.maneuver.problem import build_problem
from airship_cli.resources import scenarios_dir


@pytest.fixture(scope="module")
def level_turn_branch():
    scenario = load_scenario(scenarios_dir() / "level_turn.yaml")
    mp = build_problem(scenario)
    u0, lam0 = mrun.start_point(mp)
    branch = continue_branch(mp.problem, u0, lam0, mrun.settings_for(scenario, mp, -1))
    return mp, branch


def test_special_point_columns_are_those_of_the_point_alone(level_turn_branch):
    mp, branch = level_turn_branch
    trims = to_trim_branch(mp, branch, "down")
    assert len(trims.special_points) == len(branch.special_points) >= 2   # the Hopf point and V_max
    for record, sp in zip(trims.special_points, branch.special_points, strict=True):
        states, controls, outputs = columns(mp, np.asarray(sp.unknowns)[None, :], np.array([sp.parameter]))
        np.testing.assert_array_equal(record.states, states[0])
        np.testing.assert_array_equal(record.controls, controls[0])
        np.testing.assert_array_equal(record.outputs, outputs[0])   # NaN where the point has none


def test_branch_columns_are_unchanged_by_its_special_points(level_turn_branch):
    mp, branch = level_turn_branch
    trims = to_trim_branch(mp, branch, "down")
    states, controls, outputs = columns(mp, np.asarray(branch.unknowns), np.asarray(branch.parameter))
    np.testing.assert_array_equal(trims.states, states)
    np.testing.assert_array_equal(trims.controls, controls)
    np.testing.assert_array_equal(trims.outputs, outputs)
    assert trims.states.shape == (branch.parameter.size, 8)
