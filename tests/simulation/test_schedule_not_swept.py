"""A schedule against density from a scenario that holds the density says the scenario is not swept
in density (new-user trial 6: 'the branch ... is not monotone in density; restrict the schedule with
range' for a fixed-density descending turn), with the held value and the branch's own parameter."""

from __future__ import annotations

import pytest

from airship_cli.errors import ScenarioError
from tests.simulation.conftest import STABLE_LEVEL, fly, sim_text


def test_a_density_schedule_from_a_fixed_density_scenario_says_it_is_not_swept_in_density():
    phases = "- {name: s, schedule: {scenario: straight_level.yaml, against: density}, until: {time_s: 5}}\n"
    with pytest.raises(ScenarioError) as info:
        fly(sim_text(STABLE_LEVEL, phases))
    err = info.value
    assert err.key == "phases[0].schedule" and err.line == 6, err
    assert ("straight_level.yaml is not swept in density: density is held at 0.075 kg/m^3 along its branch "
            "(swept in elevator)") in err.message
    assert "monotone" not in err.message and "continuation.parameter: density_kgpm3" in err.message
