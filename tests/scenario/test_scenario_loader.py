"""Scenario files: valid ones resolve to SI, invalid ones name the key and line (exit code 2)."""

from __future__ import annotations

import math
import textwrap
from pathlib import Path

import pytest

from airship_cli.errors import ScenarioError
from airship_cli.resources import scenarios_dir
from airship_cli.scenario import load_scenario, scenario_from_text

LEVEL = textwrap.dedent("""\
    name: t
    vehicle: stratospheric_gertler
    condition:
      density_kgpm3: 0.075
      controls: {tilt_deg: 0.0}
    continuation:
      parameter: elevator_deg
      start: 1.3
      range: [-2.0, 25.0]
    constraints: {gamma_deg: 0.0, beta_deg: -25.0, phi_deg: 0.0}
    free: [throttle, rudder, aileron]
    """)


def load(text: str):
    return scenario_from_text(text, "s.yaml", base_dir=scenarios_dir())


def error_of(text: str) -> ScenarioError:
    with pytest.raises(ScenarioError) as exc:
        load(text)
    return exc.value


def test_level_turn_scenario_resolves_to_si_units():
    s = load(LEVEL)
    assert s.parameter.kind == "control" and s.parameter.name == "elevator"
    assert s.parameter.start == pytest.approx(math.radians(1.3))
    assert s.parameter.maximum == pytest.approx(math.radians(25.0))
    values = {c.quantity.name: c.value for c in s.constraints}
    assert values["beta"] == pytest.approx(math.radians(-25.0))
    assert s.free == ("throttle", "rudder", "aileron")
    assert s.system.density == 0.075


def test_altitude_condition_gives_isa_density():
    s = load(LEVEL.replace("density_kgpm3: 0.075", "altitude_km: 11.0"))
    # US Standard Atmosphere 1976 at 11 km geometric altitude (10 981 m geopotential)
    assert s.system.density == pytest.approx(0.36480, rel=1e-4)


def _is_simulation(path: Path) -> bool:
    """Simulation scenarios (top-level ``kind: simulation``) have their own loader and tests."""
    from airship_cli.simulation import is_simulation_file

    return is_simulation_file(path)


@pytest.mark.parametrize("path", sorted(p.name for p in scenarios_dir().glob("*.yaml")
                                        if p.name != "expected.yaml" and not _is_simulation(p)))
def test_every_shipped_scenario_validates(path):
    s = load_scenario(scenarios_dir() / path)
    assert len(s.free) == len(s.constraints) + (s.parameter.kind == "constraint")


@pytest.mark.parametrize("path", sorted(p.name for p in (scenarios_dir() / "examples").glob("*.yaml")))
def test_every_shipped_example_validates(path):
    s = load_scenario(scenarios_dir() / "examples" / path)
    assert not s.is_airship


@pytest.mark.parametrize("old, new, key, words", [
    ("free: [throttle, rudder, aileron]", "free: [throttle, rudder, aileron]\ncolour: red", "colour", "unknown key"),
    ("start: 1.3", "start: one", "continuation.start", "number"),
    ("free: [throttle, rudder, aileron]", "free: [throttle, rudder, flaps]", "free[2]", "unknown control"),
    ("free: [throttle, rudder, aileron]", "free: [throttle, rudder]", "free", "as many controls"),
    ("beta_deg: -25.0", "beta_furlongs: -25.0", "constraints.beta_furlongs", "unit"),
    ("beta_deg: -25.0", "wobble_deg: -25.0", "constraints.wobble_deg", "unknown constrained quantity"),
    ("start: 1.3", "start: 40.0", "continuation.start", "outside the range"),
    ("vehicle: stratospheric_gertler", "vehicle: zeppelin", "vehicle", "unknown vehicle"),
    ("parameter: elevator_deg", "parameter: throttle", "free[0]", "continuation parameter"),
    ("controls: {tilt_deg: 0.0}", "controls: {tilt_deg: 0.0, rudder_deg: 1}", "free[1]", "fixed"),
    ("density_kgpm3: 0.075", "density_kgpm3: -1", "condition.density_kgpm3", "greater than 0"),
    ("density_kgpm3: 0.075", "altitude_m: 1000", None, None),
])
def test_bad_scenarios_name_the_key(old, new, key, words):
    text = LEVEL.replace(old, new)
    assert text != LEVEL
    if key is None:  # a valid variant
        load(text)
        return
    err = error_of(text)
    assert err.key == key, err
    assert words in err.message, err
    assert err.line is not None and err.line >= 1


@pytest.mark.parametrize("held, key, bound", [
    ("beta_deg: -95.0", "constraints.beta_deg", "|beta| < 90 deg"),
    ("beta_deg: 90.0", "constraints.beta_deg", "|beta| < 90 deg"),
    ("beta_rad: -1.6", "constraints.beta_rad", "|beta| < 1.5708 rad"),
    ("beta_deg: -25.0, alpha_deg: 100", "constraints.alpha_deg", "|alpha| < 90 deg"),
    ("beta_deg: -25.0, theta_deg: -91", "constraints.theta_deg", "|theta| < 90 deg"),
    ("beta_deg: -25.0, V_mps: 0.2", "constraints.V_mps", "V ≥ 0.5 m/s"),
])
def test_a_constraint_outside_the_model_domain_is_refused_at_validation(held, key, bound):
    err = error_of(LEVEL.replace("beta_deg: -25.0", held))
    assert err.key == key, err
    assert "outside the model's domain" in err.message and bound in err.message, err.message
    assert err.line == 10
    gamma = error_of(LEVEL.replace("gamma_deg: 0.0", "gamma_deg: 90.0"))
    assert gamma.key == "constraints.gamma_deg" and "|gamma| < 90 deg" in gamma.message


def test_a_start_outside_the_range_is_reported_in_the_unit_the_user_wrote():
    # regression (user trial): "start 45.0 lies outside the range [-2.0, 30.0]" gave no unit
    err = error_of(LEVEL.replace("start: 1.3", "start: 45.0"))
    assert err.key == "continuation.start"
    assert "start 45 deg lies outside the range [-2, 25] deg" in err.message, err.message
    dimensionless = LEVEL.replace("parameter: elevator_deg\n  start: 1.3\n  range: [-2.0, 25.0]",
                                  "parameter: throttle\n  start: 1.5\n  range: [0.0, 1.0]")
    dimensionless = dimensionless.replace("free: [throttle, rudder, aileron]", "free: [elevator, rudder, aileron]")
    assert dimensionless != LEVEL
    assert "start 1.5 lies outside the range [0, 1]" in error_of(dimensionless).message


@pytest.mark.parametrize("curve, words", [
    ("{from: H, parameter: beta_deg, range: [-5.0, 5.0]}", "beta = -25 deg, where the curve starts"),
    ("{from: H, parameter: beta_rad, range: [0.1, -0.1]}", "beta = -25 deg, where the curve starts"),
    ("{from: H, parameter: tilt_deg, range: [5.0, 10.0]}", "tilt = 0 deg, where the curve starts"),
    ("{from: H, parameter: density_kgpm3, range: [0.1, 0.4]}", "density = 0.075 kg/m^3, where"),
])
def test_a_curve_range_without_its_known_start_is_refused_at_validation(curve, words):
    # regression (user trial): warned "the start beta_target = -0.436332 is outside [-0.0872665, 0.0872665]"
    # after the whole run and exited 0
    err = error_of(LEVEL + f"curves:\n  - {curve}\n")
    assert err.key == "curves[0].range" and err.line == 13, err
    assert words in err.message and "expected a range [from, to] that contains it" in err.message, err.message
    if "beta_deg" in curve:
        assert "is outside [-5, 5] deg" in err.message
    load(LEVEL + "curves:\n  - {from: H, parameter: beta_deg, range: [-35.0, -25.0]}\n")   # the start at an end


@pytest.mark.parametrize("old, new, key, words", [
    ("range: [-2.0, 25.0]", "range: [-2.0]", "continuation.range", "expected two bounds [min, max], got 1 value"),
    ("range: [-2.0, 25.0]", "range: [-2.0, 5.0, 25.0]", "continuation.range", "got 3 values"),
    ("free: [throttle, rudder, aileron]\n",
     "free: [throttle, rudder, aileron]\ncurves:\n  - {from: H, parameter: beta_deg, range: [-35.0]}\n",
     "curves[0].range", "expected [from, to]"),
])
def test_a_range_without_two_values_says_what_was_expected(old, new, key, words):
    # regression (user trial): "'curves[0].range[1]': required key is missing"
    err = error_of(LEVEL.replace(old, new))
    assert err.key == key and words in err.message and "required key" not in err.message, err
    assert err.line is not None


def test_a_constraint_just_inside_the_model_domain_is_accepted():
    s = load(LEVEL.replace("gamma_deg: 0.0", "gamma_deg: -89.9").replace("beta_deg: -25.0", "beta_deg: 89.9"))
    values = {c.quantity.name: c.value for c in s.constraints}
    assert values["beta"] == pytest.approx(math.radians(89.9)) and values["gamma"] == pytest.approx(math.radians(-89.9))


def test_more_than_m_minus_one_freed_controls_is_refused():
    text = LEVEL.replace("controls: {tilt_deg: 0.0}", "controls: {}").replace(
        "parameter: elevator_deg\n  start: 1.3\n  range: [-2.0, 25.0]",
        "parameter: altitude_m\n  start: 1000\n  range: [0, 20000]").replace("density_kgpm3: 0.075", "")
    text = text.replace("phi_deg: 0.0}", "phi_deg: 0.0, V_mps: 13, theta_deg: 1}")
    text = text.replace("free: [throttle, rudder, aileron]", "free: [throttle, rudder, aileron, elevator, tilt]")
    err = error_of(text)
    assert err.key == "free" and "at most 4" in err.message


def test_error_message_has_file_and_line():
    err = error_of(LEVEL.replace("start: 1.3", "start: one"))
    assert str(err).startswith("s.yaml:8, key 'continuation.start'")


def test_missing_file_is_a_scenario_error(tmp_path: Path):
    with pytest.raises(ScenarioError, match="not found"):
        load_scenario(tmp_path / "nope.yaml")


def test_generic_model_parameter_must_be_declared():
    text = (scenarios_dir() / "examples" / "lorenz.yaml").read_text().replace("parameter: rho", "parameter: kappa")
    err = error_of(text)
    assert err.key == "continuation.parameter" and "kappa" in err.message


def test_generic_model_function_must_import():
    text = (scenarios_dir() / "examples" / "lorenz.yaml").read_text().replace("models:lorenz", "models:nothing")
    err = error_of(text)
    assert err.key == "model.function" and "no callable" in err.message


def test_a_given_vehicle_replaces_the_files_and_sets_the_default_limits():
    from airship_cli.model import load_vehicle

    text = (scenarios_dir() / "level_turn.yaml").read_text()
    slow = load_vehicle("stratospheric_gertler").with_values({"limits.airspeed_max_mps": 20.0})
    sc = scenario_from_text(text, "t.yaml", scenarios_dir(), vehicle=slow)
    v_max = [lim for lim in sc.limits if lim.quantity.name == "V"]
    assert v_max and v_max[0].upper == pytest.approx(20.0)
    assert sc.system.vehicle.value("propulsion.max_thrust_N") == 6000.0     # the file's overrides applied
    assert sc.system.vehicle.value("limits.airspeed_max_mps") == 20.0
