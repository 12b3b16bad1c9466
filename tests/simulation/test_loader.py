"""Simulation scenario files: valid ones resolve, bad ones name the file, key and line; a fuzz never crashes."""

from __future__ import annotations

import math

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from airship_cli.errors import InputError, ScenarioError
from airship_cli.resources import scenarios_dir
from airship_cli.simulation import is_simulation_file, load_simulation, simulation_from_text
from tests.fuzzing import yaml_values

SHIPPED = ("level_to_turn.yaml", "ascend.yaml", "descend.yaml")
BASE = (scenarios_dir() / "level_to_turn.yaml").read_text()


def load(text: str):
    return simulation_from_text(text, "s.yaml", base_dir=scenarios_dir())


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_simulations_validate(name):
    path = scenarios_dir() / name
    assert is_simulation_file(path)
    sim = load_simulation(path)
    assert sim.phases and sim.initial_trim.source.path.is_file()


def test_continuation_scenarios_are_not_simulation_files():
    assert not is_simulation_file(scenarios_dir() / "level_turn.yaml")


def test_values_resolve_to_si():
    sim = load(BASE.replace("until: {time_s: 500}", "until: {time_s: 500, altitude_km: 20}"))
    level, turn = sim.phases
    assert sim.initial_trim.pick.kind == "parameter"
    assert sim.initial_trim.pick.value == pytest.approx(math.radians(1.3145))
    assert [c.quantity for c in level.until] == ["time", "altitude"]
    assert level.until[1].value == 20000.0
    assert turn.trim.pick.kind == "designed" and turn.trim.pick.value == "tightest turn"


def test_a_pick_by_altitude_becomes_a_density():
    sim = load(BASE.replace("straight_level.yaml, pick: {parameter_deg: 1.3145}",
                            "ascend_helical.yaml, pick: {altitude_km: 11.0}"))
    assert sim.initial_trim.pick.value == pytest.approx(0.36480, rel=1e-4)


@pytest.mark.parametrize("old, new, key, words", [
    ("name: level_to_turn", "name: level_to_turn\ncolour: red", "colour", "unknown key"),
    ("until: {time_s: 500}", "until: {time_s: soon}", "phases[0].until.time_s", ""),
    ("until: {time_s: 500}", "until: {wobble_m: 5}", "phases[0].until.wobble_m", "unknown end condition"),
    ("until: {time_s: 500}", "until: {altitude_furlong: 5}", "phases[0].until.altitude_furlong", ""),
    ("until: {time_s: 500}", "until: {time_s: -5}", "phases[0].until.time_s", "positive"),
    ("straight_level.yaml, pick", "nowhere.yaml, pick", "initial.trim.scenario", "file not found"),
    ("pick: {parameter_deg: 1.3145}", "pick: {parameter_furlongs: 1.3145}", "initial.trim.pick.parameter_furlongs",
     "no valid unit"),
    ("pick: {parameter_deg: 1.3145}", "pick: {wobble_deg: 1.3145}", "initial.trim.pick.wobble_deg", "unknown pick key"),
    ("pick: {parameter_deg: 1.3145}", "pick: {parameter_deg: 1.3, special: H}", "initial.trim.pick", "exactly one"),
    ("pick: {designed: tightest turn}", "pick: {designed: prettiest turn}",
     "phases[1].switch.pick.designed", "unknown designed point"),
    ("    hold: {}", "    hold: {}\n    switch: {scenario: level_turn.yaml, pick: {point: 3}}", "phases[0]",
     "exactly one of: hold"),
    ("  - name: turn", "  - name: level", "phases[1].name", "used twice"),
    ("kind: simulation", "kind: simulations", "kind", ""),
    ("output: {sample_rate_hz: 1.0}", "output: {sample_rate_hz: 0}", "output.sample_rate_hz", ""),
])
def test_bad_files_name_the_key_and_line(old, new, key, words):
    text = BASE.replace(old, new)
    assert text != BASE
    with pytest.raises(ScenarioError) as info:
        load(text)
    err = info.value
    assert err.key == key, err.describe()
    assert err.source == "s.yaml" and err.line is not None
    assert words in err.message
    line = text.splitlines()[err.line - 1]
    assert key.split(".")[-1].split("[")[0] in line or key.endswith("]") or key.startswith("phases[")


def test_an_unknown_designed_point_lists_each_designed_point_once():
    # regression (user trial): "expected one of: 'minimum energy', 'minimum energy', 'minimum time', ..."
    with pytest.raises(ScenarioError) as info:
        load(BASE.replace("pick: {designed: tightest turn}", "pick: {designed: tightest turns}"))
    listed = info.value.message.split("expected one of: ")[1].split(", ")
    assert listed == ["'minimum energy'", "'minimum time'", "'tightest turn'", "'fastest turn'"]


def test_an_unknown_end_condition_lists_time_s_and_suggests_the_closest_key():
    with pytest.raises(ScenarioError) as info:
        load(BASE.replace("until: {time_s: 500}", "until: {time: 500}"))
    err = info.value
    assert err.key == "phases[0].until.time"
    assert "did you mean 'time_s'?" in err.message
    listed = err.message.split("expected one of: ")[1].split(", ")
    assert "time_s" in listed and "altitude_m" in listed and "V_mps" in listed
    with pytest.raises(ScenarioError) as info:
        load(BASE.replace("until: {time_s: 500}", "until: {altitud_m: 500}"))
    assert "did you mean 'altitude_m'?" in info.value.message


def test_a_bad_referenced_scenario_is_reported_at_the_reference(tmp_path):
    bad = (scenarios_dir() / "straight_level.yaml").read_text().replace("free: [throttle, rudder, aileron]",
                                                                       "free: [throttle, rudder]")
    (tmp_path / "bad.yaml").write_text(bad)
    text = BASE.replace("straight_level.yaml", str(tmp_path / "bad.yaml"))
    with pytest.raises(ScenarioError) as info:
        load(text)
    assert info.value.key == "initial.trim.scenario" and "as many controls" in info.value.message


values = yaml_values(max_leaves=10)
DATA = yaml.safe_load(BASE)


def _try(text: str) -> None:
    try:
        load(text)
    except InputError:
        pass


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.text(max_size=200))
def test_arbitrary_text_never_crashes(text):
    _try(text)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(["initial", "phases", "output", "name", "kind", "disturbances", "integrator"]), values)
def test_replacing_a_top_level_value_never_crashes(key, value):
    data = dict(DATA)
    data[key] = value
    _try(yaml.safe_dump(data))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(["name", "hold", "switch", "until", "settle_s", "schedule"]), values, st.integers(0, 1))
def test_replacing_a_phase_value_never_crashes(key, value, which):
    data = yaml.safe_load(BASE)
    data["phases"][which][key] = value
    _try(yaml.safe_dump(data))


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(["scenario", "result", "branch", "pick", "at"]), values)
def test_replacing_a_trim_reference_value_never_crashes(key, value):
    data = yaml.safe_load(BASE)
    data["initial"]["trim"][key] = value
    _try(yaml.safe_dump(data))


@pytest.mark.parametrize("extra, key, words", [
    ("disturbances:\n  gusts: [{start_s: 0, duration_s: 1.0e-300, velocity_mps: [0, 1, 0]}]\n",
     "disturbances.gusts[0].duration_s", "greater than or equal to 0.1"),
    ("disturbances:\n  gusts: [{start_s: 0, duration_s: 5, velocity_mps: [0, 1.0e+300, 0]}]\n",
     "disturbances.gusts[0].velocity_mps[1]", "less than or equal to 50"),
    ("disturbances:\n  wind: {velocity_mps: [1.0e+300, 0, 0]}\n", "disturbances.wind.velocity_mps[0]",
     "less than or equal to 100"),
    ("disturbances:\n  turbulence: {intensity_mps: 1, step_s: 1.0e-300}\n", "disturbances.turbulence.step_s",
     "greater than or equal to 0.01"),
])
def test_extreme_disturbance_values_are_refused_with_their_bounds(extra, key, words):
    with pytest.raises(ScenarioError) as info:
        load(BASE + extra)
    assert info.value.key == key and words in info.value.message, info.value.describe()
    assert info.value.line is not None


@pytest.mark.parametrize("extra, key, count", [
    ("disturbances:\n  gusts: [{start_s: 300, duration_s: 20, velocity_mps: [0, 2]}]\n",
     "disturbances.gusts[0].velocity_mps", 2),
    ("disturbances:\n  gusts: [{start_s: 300, duration_s: 20, velocity_mps: [0, 2, 0, 1]}]\n",
     "disturbances.gusts[0].velocity_mps", 4),
    ("disturbances:\n  wind: {velocity_mps: [3]}\n", "disturbances.wind.velocity_mps", 1),
])
def test_a_velocity_with_the_wrong_number_of_components_asks_for_north_east_down(extra, key, count):
    with pytest.raises(ScenarioError) as info:
        load(BASE + extra)
    err = info.value
    assert err.key == key, err.describe()
    assert f"expected 3 components (north, east, down) in m/s, got {count}" in err.message
    assert err.line is not None and "velocity_mps" in (BASE + extra).splitlines()[err.line - 1]


def test_disturbances_with_the_reference_rhs_are_refused_at_load_time():
    with pytest.raises(ScenarioError) as info:
        load(BASE + "integrator: {rhs: reference}\ndisturbances:\n  wind: {velocity_mps: [0, 2, 0]}\n")
    assert info.value.key == "integrator.rhs" and "fast right-hand side" in info.value.message
    assert load(BASE + "integrator: {rhs: reference}\n").integrator.rhs == "reference"


def test_a_time_end_longer_than_the_written_max_duration_is_refused():
    with pytest.raises(ScenarioError) as info:
        load(BASE.replace("until: {time_s: 500}", "until: {time_s: 500}\n    max_duration_s: 400"))
    assert info.value.key == "phases[0].until.time_s" and "max_duration_s = 400" in info.value.message


def test_a_time_end_raises_the_default_duration_cap():
    level, turn = load(BASE.replace("until: {time_s: 500}", "until: {time_s: 40000}")).phases
    assert level.max_duration_s == 40000.0 and level.max_duration_default
    assert turn.max_duration_s == 36000.0
    with pytest.raises(ScenarioError, match="at most 1e"):
        load(BASE.replace("until: {time_s: 500}", "until: {time_s: 1.0e+300}"))
