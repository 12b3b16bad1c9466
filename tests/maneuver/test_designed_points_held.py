"""A designed point over a quantity held fixed along the branch is no choice (user trial: 'minimum throttle
(minimum energy)' at throttle 0.3 picked an arbitrary trim of a descent at fixed throttle)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from airship_cli.maneuver.analysis import design_notes, design_pool, designed_points
from tests.maneuver.synthetic import synthetic_branch


def _held_throttle(power=None):
    """The synthetic branch (V rising with λ in [0, 1], stable for λ ≤ 0.5) at throttle 1, with a power
    output (W) when given."""
    b = synthetic_branch()
    controls = b.controls.copy()
    controls[:, 0] = 1.0
    b = replace(b, controls=controls, feasible=np.ones(len(b.parameter), bool))
    if power is None:
        return b
    return replace(b, output_names=(*b.output_names, "power"), output_units=(*b.output_units, "W"),
                   outputs=np.column_stack([b.outputs, power(b.parameter)]))


def test_with_the_throttle_held_minimum_energy_is_the_minimum_power_and_a_note_says_so():
    b = _held_throttle(power=lambda lam: 1000.0 * (2.0 - lam))      # falls with λ: least at the last pool trim
    points = {p.label: p for p in designed_points(b)}
    last = int(np.flatnonzero(design_pool(b))[-1])
    assert points["minimum energy"].criterion == "minimum power" and points["minimum energy"].index == last
    assert points["minimum energy"].value == 1000.0 * (2.0 - b.parameter[last])
    assert design_notes(b) == ["designed points of branch main: 'minimum energy' is the minimum power: "
                               "throttle is held at 1"]


def test_with_throttle_and_power_held_there_is_no_minimum_energy_point_and_a_note_says_so():
    b = _held_throttle(power=lambda lam: np.full_like(lam, 73241.0))
    points = {p.label: p for p in designed_points(b)}
    assert "minimum energy" not in points and "minimum time" in points
    assert design_notes(b) == ["designed points of branch main: no 'minimum energy' point: throttle is held at 1 "
                               "and power is held at 73.241 kW"]


def test_a_speed_held_by_a_constraint_gives_no_minimum_time_point():
    b = synthetic_branch()
    states = b.states.copy()
    states[:, 0] = 13.5
    b = replace(b, states=states)
    assert "minimum time" not in {p.label for p in designed_points(b)}
    assert "designed points of branch main: no 'minimum time' point: V is held at 13.5 m/s" in design_notes(b)


def test_a_branch_whose_throttle_varies_keeps_the_minimum_throttle_and_has_no_note():
    b = synthetic_branch()
    assert {p.label: p.criterion for p in designed_points(b)}["minimum energy"] == "minimum throttle"
    assert design_notes(b) == []
