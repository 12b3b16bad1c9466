"""Scenario values the model cannot use or that contradict each other: altitudes outside the
atmosphere model, and one control or quantity given twice in two units (exit code 2, naming the key)."""

from __future__ import annotations

import math
import textwrap

import pytest
from typer.testing import CliRunner

from airship_cli.cli.app import _register_commands, app
from airship_cli.errors import ScenarioError
from airship_cli.model.atmosphere import MAX_ALTITUDE_M, MIN_ALTITUDE_M
from airship_cli.resources import scenarios_dir
from airship_cli.scenario import scenario_from_text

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

ALTITUDE_SWEEP = LEVEL.replace("  density_kgpm3: 0.075\n", "").replace(
    "parameter: elevator_deg\n  start: 1.3\n  range: [-2.0, 25.0]",
    "parameter: KEY\n  start: START\n  range: RANGE")


def altitude_sweep(key: str, start: float, range_: str) -> str:
    return ALTITUDE_SWEEP.replace("KEY", key).replace("START", str(start)).replace("RANGE", range_)


def load(text: str):
    return scenario_from_text(text, "s.yaml", base_dir=scenarios_dir())


def error_of(text: str) -> ScenarioError:
    with pytest.raises(ScenarioError) as exc:
        load(text)
    return exc.value


# --- item 8: altitudes against the atmosphere model ----------------------------------------------

@pytest.mark.parametrize("condition", ["altitude_m: -3000", "altitude_m: -1000.5", "altitude_km: 86.5",
                                       "altitude_km: 200"])
def test_an_altitude_condition_outside_the_atmosphere_model_is_refused_naming_the_key(condition):
    err = error_of(LEVEL.replace("density_kgpm3: 0.075", condition))
    key = condition.partition(":")[0]
    assert err.key == f"condition.{key}" and err.line == 4, err
    assert "standard atmosphere" in err.message
    unit = 1000.0 if key.endswith("_km") else 1.0
    assert f"{MIN_ALTITUDE_M / unit:g} to {MAX_ALTITUDE_M / unit:g}" in err.message, err


@pytest.mark.parametrize("condition", ["altitude_m: -1000", "altitude_km: 86", "altitude_m: 0"])
def test_altitudes_at_the_ends_of_the_atmosphere_model_are_valid(condition):
    assert load(LEVEL.replace("density_kgpm3: 0.075", condition)).system.density > 0


@pytest.mark.parametrize("key, start, range_", [
    ("altitude_km", 20, "[0, 200]"),
    ("altitude_km", -0.5, "[-3, 1]"),
    ("altitude_m", 20000, "[-5000, 25000]"),
    ("altitude_m", 20000, "[15000, 90000]"),
])
def test_an_altitude_sweep_leaving_the_atmosphere_model_is_refused_naming_the_range(key, start, range_):
    err = error_of(altitude_sweep(key, start, range_))
    assert err.key == "continuation.range" and err.line == 8, err
    assert key in err.message and "standard atmosphere" in err.message, err


def test_an_altitude_sweep_inside_the_atmosphere_model_is_valid():
    sc = load(altitude_sweep("altitude_km", 20, "[-1, 86]"))
    assert sc.parameter.kind == "altitude" and sc.parameter.maximum == pytest.approx(86000.0)


def test_validate_of_a_negative_altitude_is_exit_2_not_a_traceback(tmp_path):
    path = tmp_path / "alt.yaml"
    path.write_text(LEVEL.replace("density_kgpm3: 0.075", "altitude_m: -3000"))
    _register_commands()
    res = CliRunner().invoke(app, ["validate", str(path)])
    assert res.exit_code == 2 and "condition.altitude_m" in res.output, res.output


# --- item 9: one control fixed twice, one quantity limited twice ----------------------------------

@pytest.mark.parametrize("old, new, key, both", [
    ("controls: {tilt_deg: 0.0}", "controls: {tilt_deg: 0.0, tilt_rad: 0.5}",
     "condition.controls.tilt_rad", ("tilt_deg", "tilt_rad")),
    ("free: [throttle, rudder, aileron]\n", "free: [throttle, rudder, aileron]\n"
     "limits: {beta_deg: [-30, 30], beta_rad: [-0.1, 0.1]}\n", "limits.beta_rad", ("beta_deg", "beta_rad")),
    ("free: [throttle, rudder, aileron]\n", "free: [throttle, rudder, aileron]\n"
     "start: {states: {alpha_deg: -4, alpha_rad: -0.1}}\n", "start.states.alpha_rad", ("alpha_deg", "alpha_rad")),
    ("free: [throttle, rudder, aileron]\n", "free: [throttle, rudder, aileron]\n"
     "start: {controls: {rudder_deg: -20, rudder_rad: -0.3}}\n", "start.controls.rudder_rad",
     ("rudder_deg", "rudder_rad")),
    ("beta_deg: -25.0", "beta_deg: -25.0, beta_rad: -0.4", "constraints.beta_rad", ("beta_deg", "beta_rad")),
])
def test_the_same_quantity_given_twice_in_two_units_is_refused_naming_both_keys(old, new, key, both):
    text = LEVEL.replace(old, new)
    assert text != LEVEL
    err = error_of(text)
    assert err.key == key, err
    assert "twice" in err.message and all(f"'{k}'" in err.message for k in both), err
    assert err.line is not None


def test_a_limit_in_the_file_still_replaces_the_vehicles_default():
    sc = load(LEVEL + "limits: {rudder_deg: [-10, 10]}\n")
    rudder = [lim for lim in sc.limits if lim.quantity.name == "rudder"]
    assert len(rudder) == 1 and rudder[0].upper == pytest.approx(math.radians(10))
