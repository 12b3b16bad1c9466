"""Every layer's states and controls are the model's table (airship_cli/model/names.py), in its order."""

from __future__ import annotations

import numpy as np
import pytest

from airship_cli import api
from airship_cli.display_names import SYMBOLS
from airship_cli.maneuver import build_problem
from airship_cli.model import load_vehicle
from airship_cli.model.names import CONTROLS, N_CONTROLS, OUTPUTS, STATES
from airship_cli.resources import scenarios_dir
from airship_cli.scenario.build import MAX_FREE
from airship_cli.scenario.names import airship_names
from airship_cli.simulation.controls import applied_law, constant_table
from airship_cli.simulation.samples import sampled_columns
from airship_cli.simulation.spec import Disturbances
from airship_cli.units import dimension_of

CONTROL_NAMES = tuple(c.name for c in CONTROLS)
STATE_NAMES = tuple(s.name for s in STATES)


def test_the_scenario_knows_the_tables_controls_and_states_with_their_dimensions():
    names = airship_names()
    assert tuple(names.controls) == CONTROL_NAMES
    assert tuple(names.states) == STATE_NAMES
    assert names.controls == {c.name: dimension_of(c.unit) for c in CONTROLS}
    assert set(names.outputs) == {q.name for q in OUTPUTS} - set(STATE_NAMES)
    assert MAX_FREE == N_CONTROLS - 1          # the paper's rule: m − 1 of the table's m controls


def test_the_vehicles_limits_cover_the_tables_controls_in_its_order():
    vehicle = load_vehicle("stratospheric_gertler")
    assert tuple(vehicle.limits.controls) == CONTROL_NAMES
    lo, hi = vehicle.limits.control_bounds()
    assert lo.shape == hi.shape == (N_CONTROLS,)
    names = airship_names()
    limits, units = names.default_limits(vehicle)
    assert set(CONTROL_NAMES) <= set(limits) and units["tilt"] == "deg" and units["throttle"] == ""


def test_a_branch_and_its_problem_carry_the_tables_controls():
    scenario = api.load_scenario(scenarios_dir() / "straight_level.yaml")
    mp = build_problem(scenario)
    assert mp.layout.base_controls.shape == (N_CONTROLS,)
    assert mp.problem.unknown_names[:len(STATES)] == STATE_NAMES
    branch = api.run_continuation(scenario).branches["main"]
    assert tuple(branch.control_names) == CONTROL_NAMES
    assert tuple(branch.control_units) == tuple(c.unit for c in CONTROLS)
    assert branch.controls.shape[1] == N_CONTROLS


def test_every_control_and_angle_has_the_tables_symbol():
    for row in CONTROLS + STATES:
        assert SYMBOLS.get(row.name, row.name) == row.symbol
    assert SYMBOLS["elevator"] == "δe" and SYMBOLS["tilt"] == "ζ" and "V" not in SYMBOLS


@pytest.mark.parametrize("n", [0, 3])
def test_a_flights_sampled_controls_have_the_tables_width(n):
    class Run:
        t = np.linspace(0.0, 1.0, n)
        y = np.tile(np.r_[12.0, np.zeros(10), -1000.0], (n, 1))

    vehicle = load_vehicle("stratospheric_gertler")
    law = raw = applied_law(constant_table(np.r_[0.2, np.zeros(N_CONTROLS - 1)]), None)
    columns = sampled_columns(Run, raw, law, vehicle, Disturbances(), 12.0)
    assert columns.control_names == CONTROL_NAMES
    assert columns.controls.shape == (n, N_CONTROLS) and columns.saturated.shape == (N_CONTROLS,)
