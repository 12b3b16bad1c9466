"""Density schedules (paper Fig. 12), end conditions as solver events, the shipped §5 cases."""

from __future__ import annotations

import numpy as np
import pytest

from airship_cli.model.atmosphere import density_from_altitude
from airship_cli.resources import scenarios_dir
from airship_cli.results.simulation_file import read_simulation, write_simulation
from airship_cli.simulation import load_simulation, run_simulation
from tests.simulation.conftest import STABLE_LEVEL, fly, sim_text

HELICAL = "{scenario: ascend_helical.yaml, pick: {parameter_kgpm3: 1.2256}}"


@pytest.fixture(scope="module")
def ascend():
    sim = load_simulation(scenarios_dir() / "ascend.yaml")
    result = run_simulation(sim)
    return result, result.runs[sim.name]


def test_the_ascend_reaches_its_target_density(ascend):
    _, run = ascend
    helical, speed = run.phases
    assert run.status == "ok", run.message
    assert -run.states[0, 11] == pytest.approx(0.0, abs=10.0)            # sea level
    assert helical.metrics["altitude_end"] == pytest.approx(16500.0, abs=1.0)
    assert speed.metrics["density_end"] == pytest.approx(0.075, abs=1e-6)
    assert run.metrics["density_end"] == pytest.approx(0.075, abs=1e-6)
    assert speed.metrics["mean_airspeed"] == pytest.approx(13.5, abs=0.2)  # the V = 13.5 m/s schedule
    assert 3600.0 < run.metrics["duration"] < 6 * 3600.0


def test_the_ascend_states_where_its_schedule_is_infeasible(ascend):
    _, run = ascend
    notes = " ".join(run.phases[0].notes)
    if "saturated" in notes:          # the present calibration needs more rudder than the fins give
        assert "infeasible" in notes and "controls saturated" in run.message


def test_stored_density_is_the_isa_density_of_the_altitude(ascend):
    _, run = ascend
    rho, _ = run.column("density")
    h = -run.states[:, 11]
    np.testing.assert_allclose(rho, density_from_altitude(h), rtol=1e-12)
    assert np.all(np.diff(run.time) == pytest.approx(1.0))


def test_an_altitude_event_ends_the_phase_within_one_metre():
    phases = ("- {name: climb, schedule: {scenario: ascend_helical.yaml, against: density},"
              " until: {altitude_m: 1234.5}}\n")
    _, run = fly(sim_text(HELICAL, phases))
    phase = run.phases[0]
    assert phase.status == "ok" and phase.end_reason == "altitude_m = 1234.5"
    assert phase.metrics["altitude_end"] == pytest.approx(1234.5, abs=1.0)
    assert abs(phase.metrics["altitude_end"] - 1234.5) < 1e-3        # the event is located, not sampled
    assert run.time[-1] <= phase.t_end


def test_a_crossing_in_any_output_ends_a_phase():
    phases = ("- {name: turn, switch: {scenario: straight_level.yaml, pick: {parameter_deg: 2.0}},"
              " until: {V_mps: 14.0}}\n")
    _, run = fly(sim_text(STABLE_LEVEL, phases))
    phase = run.phases[0]
    assert phase.status == "ok" and phase.end_reason == "V_mps = 14"
    assert run.states[-1, 0] > 14.0


def test_a_phase_that_never_meets_its_end_condition_is_incomplete():
    phases = "- {name: wait, hold: {}, until: {altitude_m: 30000}, max_duration_s: 50}\n"
    _, run = fly(sim_text(STABLE_LEVEL, phases))
    assert run.status == "incomplete" and "max_duration_s = 50" in run.message
    assert run.phases[0].t_end == pytest.approx(50.0)


def test_a_time_table_schedule_applies_its_controls_in_time():
    phases = """\
    - name: kick
      schedule: {against: time, table: {time_s: [0, 10, 20], rudder_deg: [0, 5, 0]}}
      until: {time_s: 30}
    """
    _, run = fly(sim_text(STABLE_LEVEL, phases))
    rudder, _ = run.column("rudder")
    assert np.degrees(rudder[10]) == pytest.approx(5.0)
    assert np.degrees(rudder[5]) == pytest.approx(2.5)
    throttle, _ = run.column("throttle")
    assert np.ptp(throttle) == 0.0                       # columns not in the table keep their values


def test_controls_saturate_at_the_vehicle_limits():
    phases = """\
    - name: kick
      schedule: {against: time, table: {time_s: [0, 10], rudder_deg: [50, 50]}}
      until: {time_s: 5}
    """
    _, run = fly(sim_text(STABLE_LEVEL, phases))
    rudder, _ = run.column("rudder")
    assert np.degrees(rudder).max() == pytest.approx(30.0)
    assert any("rudder saturated" in n for n in run.phases[0].notes)


def test_a_schedule_against_a_quantity_the_branch_holds_is_refused_as_not_swept(tmp_path):
    from airship_cli.errors import ScenarioError
    phases = "- {name: s, schedule: {scenario: straight_level.yaml, against: altitude}, until: {time_s: 5}}\n"
    with pytest.raises(ScenarioError, match="straight_level.yaml is not swept in altitude: altitude is held at"):
        fly(sim_text(STABLE_LEVEL, phases))


def test_a_trim_picked_at_the_branch_end_is_found_despite_rounding():
    # regression: the parameter bound is located to rounding, so the end point may lie 1e-16 inside
    import numpy as np

    from airship_cli.simulation import trims

    class Branch:
        parameter = np.array([0.075, 0.5, 1.2256 - 2e-16])
        parameter_name, parameter_unit = "density", "kg/m^3"

    class Src:
        branch, problem = Branch(), None

    hits = np.asarray(Branch.parameter)
    value = 1.2256
    assert not (hits.min() <= value <= hits.max())
    try:
        trims._at_parameter(Src(), value, 0, ("initial", "trim"))
    except Exception as exc:  # anything but "not on the branch" (the fake has no problem to re-solve)
        assert "not on the branch" not in str(exc)


RUDDER_KICK = "schedule: {against: time, table: {time_s: [0, 5, 15, 20], rudder_deg: [0, 5, 5, 0]}}"


@pytest.mark.parametrize("until", ["{phi_deg: 0, time_s: 100}", "{beta_deg: {value: 0, direction: up}, time_s: 100}",
                                   "{beta_deg: {value: 0, direction: any}, time_s: 100}"])
def test_an_end_value_equal_to_the_start_value_does_not_end_the_phase_at_the_start(until):
    # the level trim has phi = beta = 0 (to rounding): neither the start point nor noise is a crossing
    _, run = fly(sim_text(STABLE_LEVEL, f"- {{name: level, hold: {{}}, until: {until}}}\n"))
    phase = run.phases[0]
    assert phase.status == "ok" and phase.end_reason == "time_s = 100", phase.end_reason
    assert phase.t_end == pytest.approx(100.0)


def test_an_end_value_equal_to_the_start_value_ends_the_phase_when_the_flight_comes_back_to_it():
    # a rudder kick from beta = 0: beta leaves 0 (up to ~1.5 deg) and comes back to it
    _, run = fly(sim_text(STABLE_LEVEL, f"- {{name: kick, {RUDDER_KICK}, until: {{beta_deg: 0, time_s: 2000}}}}\n"))
    phase = run.phases[0]
    assert phase.status == "ok" and phase.end_reason == "beta_deg = 0"
    assert 20.0 < phase.t_end < 2000.0
    assert np.degrees(run.states[:, 2]).max() > 1.0


def test_a_time_only_phase_longer_than_the_default_cap_flies_its_whole_time():
    _, run = fly(sim_text(STABLE_LEVEL, "- {name: long, hold: {}, until: {time_s: 40000}}\n",
                          "output: {sample_rate_hz: 0.01}\n"))
    phase = run.phases[0]
    assert run.status == "ok" and phase.end_reason == "time_s = 40000"
    assert phase.t_end == pytest.approx(40000.0) and run.time[-1] == pytest.approx(40000.0)


def test_the_default_duration_cap_is_named_when_it_stops_a_phase():
    _, run = fly(sim_text(STABLE_LEVEL, "- {name: wait, hold: {}, until: {altitude_m: 30000}}\n",
                          "output: {sample_rate_hz: 0.01}\n"))
    assert run.status == "incomplete"
    assert "max_duration_s = 36000 (the default cap; set max_duration_s to fly longer) reached before " \
           "altitude_m = 30000" in run.message


def test_a_phase_stopped_by_its_duration_cap_names_only_its_end_condition(tmp_path):
    # the wall-clock guard, Ctrl-C and the model-domain bounds are safety events: none of them happened
    phases = "- {name: wait, hold: {}, until: {altitude_m: 25000}, max_duration_s: 30}\n"
    result, run = fly(sim_text(STABLE_LEVEL, phases))
    expected = "max_duration_s = 30 reached before altitude_m = 25000"
    phase = run.phases[0]
    assert run.status == phase.status == "incomplete"
    assert phase.end_reason == expected
    assert not any("failed" in note or "interrupted" in note for note in phase.notes), phase.notes
    assert run.message.count(expected) == 1
    for word in ("failed", "wall-time", "interrupted", "domain"):
        assert word not in run.message, run.message
    stored = read_simulation(write_simulation(result, tmp_path / "cap.h5")).runs["t"].phases[0]
    assert stored.end_reason == expected and stored.notes == phase.notes


@pytest.mark.parametrize("rate, first", [(10.0, 0.3), (3.0, 500.0), (7.0, 100.0), (0.3, 100.0), (10.0, 0.7)])
def test_samples_at_phase_boundaries_are_neither_lost_nor_repeated(rate, first):
    phases = (f"- {{name: a, hold: {{}}, until: {{time_s: {first}}}}}\n"
              "- {name: b, hold: {}, until: {time_s: 50}}\n")
    _, run = fly(sim_text(STABLE_LEVEL, phases, f"output: {{sample_rate_hz: {rate}}}\n"))
    dt = 1.0 / rate
    end = first + 50.0
    expected = np.arange(0, int(np.floor(end / dt + 1e-9)) + 1) * dt
    assert run.time.size == expected.size
    np.testing.assert_allclose(run.time, np.minimum(expected, end), rtol=0, atol=1e-9 * end)
    assert np.all(np.diff(run.time) > 0.5 * dt)
