"""Limit cycles from a settled flight (issue 16): `cycles: [{from_flight: FILE.h5, run, phase}]` and
api.cycles_from_flight take the last revolution of an `airship simulate` phase flown at fixed controls,
correct it at those controls and continue it. The shipped example (scenarios/cycles/straight_level_flight
.yaml: the Hopf trim with the elevator 3 % below its Hopf value) gives back the cycle continued from the
Hopf point at the same elevator."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from airship_cli.api import cycles_from_flight, load_scenario, run_continuation, simulate_scenario
from airship_cli.continuation.periodic import CycleSettings
from airship_cli.errors import ScenarioError
from airship_cli.maneuver.cycles import cycles_from_hopf, find_hopf
from airship_cli.maneuver.problem import build_problem

ROOT = Path(__file__).resolve().parents[2]
CYCLES = ROOT / "scenarios/cycles"
ELEVATOR = np.radians(0.75995217)   # the flight's elevator (scenarios/cycles/straight_level_flight.yaml)


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    """The example flown again (the shipped flight file is its output) next to the scenario that uses it."""
    path = tmp_path_factory.mktemp("from_flight")
    simulate_scenario(CYCLES / "straight_level_flight.yaml", path / "straight_level_flight.h5")
    text = (CYCLES / "straight_level_from_flight.yaml").read_text()
    (path / "straight_level_from_flight.yaml").write_text(text)
    return path


@pytest.fixture(scope="module")
def from_hopf():
    scenario = load_scenario(ROOT / "scenarios/straight_level.yaml")
    mp = build_problem(scenario)
    hopf = find_hopf(run_continuation(scenario), "H1")[1]
    return scenario, cycles_from_hopf(mp, hopf, CycleSettings(ntst=100, ncol=4, max_points=1),
                                      offset=abs(hopf.parameter - ELEVATOR))


def test_the_cycle_of_a_settled_flight_is_the_one_continued_from_the_hopf_point(folder, from_hopf):
    scenario, hopf_branch = from_hopf
    record = cycles_from_flight(scenario, folder / "straight_level_flight.h5", phase="settle",
                                settings=CycleSettings(ntst=100, ncol=4, max_points=1))
    b = record.branch
    assert b.parameter[0] == ELEVATOR == pytest.approx(hopf_branch.parameter[0], abs=1e-15)
    assert b.period[0] == pytest.approx(hopf_branch.period[0], rel=1e-6)
    np.testing.assert_allclose(b.amplitude[0], hopf_branch.amplitude[0], rtol=1e-6, atol=1e-12)
    assert b.stable[0]
    assert record.source == "flight:straight_level_flight.h5:straight_level_flight:settle"
    np.testing.assert_allclose(record.controls[0, 1], ELEVATOR, rtol=1e-15)


def test_the_shipped_scenario_continues_the_cycles_of_the_shipped_flight_file(from_hopf):
    result = run_continuation(load_scenario(CYCLES / "straight_level_from_flight.yaml"))
    assert not result.warnings or all("pendulum_from_flight" not in w for w in result.warnings)
    b = result.cycles["pendulum_from_flight"].branch
    assert b.parameter[0] == ELEVATOR
    assert b.period[0] == pytest.approx(from_hopf[1].period[0], rel=1e-6)


def _scenario(folder: Path, old: str, new: str) -> Path:
    path = folder / "changed.yaml"
    text = (folder / "straight_level_from_flight.yaml").read_text()
    assert old in text
    path.write_text(text.replace(old, new))
    return path


def test_a_flight_at_other_fixed_controls_is_refused_naming_the_key(folder):
    path = _scenario(folder, "controls: {tilt_deg: 0.0}", "controls: {tilt_deg: 5.0}")
    with pytest.raises(ScenarioError) as info:
        run_continuation(load_scenario(path))
    assert info.value.key == "cycles[0].from_flight"
    assert "other fixed controls" in info.value.message and "tilt" in info.value.message


def test_a_flight_at_another_density_is_refused_naming_the_key(folder):
    path = _scenario(folder, "density_kgpm3: 0.075", "density_kgpm3: 0.09")
    with pytest.raises(ScenarioError) as info:
        run_continuation(load_scenario(path))
    assert info.value.key == "cycles[0].from_flight" and "density" in info.value.message


@pytest.mark.parametrize(("old", "new", "key", "message"), [
    ("phase: settle", "phase: climb", "cycles[0].phase", "no phase 'climb'"),
    ("phase: settle", "run: other", "cycles[0].run", "no run 'other'"),
    ("from_flight: straight_level_flight.h5", "from_flight: missing.h5", "cycles[0].from_flight",
     "flight file not found"),   # at validation now (load_scenario), with its line
])
def test_a_missing_run_phase_or_file_is_refused_naming_the_key(folder, old, new, key, message):
    path = _scenario(folder, old, new)
    with pytest.raises(ScenarioError) as info:
        run_continuation(load_scenario(path))
    assert info.value.key == key and message in info.value.message


def test_a_phase_with_moving_controls_is_refused(folder, tmp_path):
    flight = (CYCLES / "straight_level_flight.yaml").read_text().replace(
        "elevator_deg: [0.75995217, 0.75995217]", "elevator_deg: [0.75995217, 0.76]").replace(
        "../straight_level.yaml", str(ROOT / "scenarios/straight_level.yaml")).replace("time_s: 12000", "time_s: 50")
    (tmp_path / "moving.yaml").write_text(flight)
    simulate_scenario(tmp_path / "moving.yaml", tmp_path / "moving.h5")
    with pytest.raises(ScenarioError) as info:
        cycles_from_flight(load_scenario(ROOT / "scenarios/straight_level.yaml"), tmp_path / "moving.h5")
    assert info.value.key == "cycles_from_flight.phase" and "elevator vary" in info.value.message


def test_an_entry_with_both_a_hopf_point_and_a_flight_is_refused(folder):
    path = _scenario(folder, "{from_flight:", "{from: H1, from_flight:")
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    assert info.value.key.startswith("cycles[0]") and "exactly one of 'from'" in info.value.message


def test_the_equilibria_inside_a_flights_cycle_are_the_open_loop_ones_through_the_hopf_point(folder):
    from airship_cli.maneuver.cycles import open_loop_equilibria

    scenario = load_scenario(ROOT / "scenarios/straight_level.yaml")
    mp = build_problem(scenario)
    hopf = find_hopf(run_continuation(scenario), "H1")[1]
    st = CycleSettings(ntst=60, ncol=4, max_points=1, parameter_min=np.radians(-2.0), parameter_max=np.radians(25.0))
    eq = cycles_from_flight(scenario, folder / "straight_level_flight.h5", settings=st).equilibria
    through_hopf = open_loop_equilibria(mp, hopf, st)
    k = int(np.argmin(np.abs(eq.parameter - ELEVATOR)))
    assert eq.parameter[k] == pytest.approx(ELEVATOR, abs=1e-15)
    assert np.all(np.diff(through_hopf.parameter) > 0)   # monotone in this range: interpolation is defined
    for n in range(8):   # the same branch: at the flight's elevator the states agree
        assert eq.states[k, n] == pytest.approx(
            np.interp(ELEVATOR, through_hopf.parameter, through_hopf.states[:, n]), abs=1e-5)
    assert eq.parameter.min() < hopf.parameter < eq.parameter.max()   # through the Hopf point
    for n in range(8):
        assert np.interp(hopf.parameter, eq.parameter, eq.states[:, n]) == pytest.approx(hopf.states[n], abs=1e-5)
