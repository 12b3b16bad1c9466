"""Values refused at validation that used to pass it and fail (or mislead) only after a run (new-user
trial 6): a missing or wrong ``cycles[i].from_flight`` file, a density outside the atmosphere model,
a control outside the model's domain (a range of ±1700° for ``elevator_rad``, ``tilt_deg: 200``), a
generic model's curve range leaving out the value the file gives its parameter. Each: exit 2 at the
key and line, with the expected values in the key's unit."""

from __future__ import annotations

import math
import shutil

import pytest
from typer.testing import CliRunner

from airship_cli.cli.app import _register_commands, app
from airship_cli.errors import ScenarioError
from airship_cli.model.atmosphere import MAX_ALTITUDE_M, MIN_ALTITUDE_M, density_from_altitude
from airship_cli.resources import scenarios_dir
from airship_cli.scenario import scenario_from_text
from airship_cli.scenario.domains import density_range
from tests.scenario.test_duplicates_and_altitude import LEVEL  # a level turn: 11 lines, tilt on line 5


def load(text: str, base=None):
    return scenario_from_text(text, "s.yaml", base_dir=base or scenarios_dir())


def error_of(text: str, base=None) -> ScenarioError:
    with pytest.raises(ScenarioError) as exc:
        load(text, base)
    return exc.value


# --- cycles from a flight file ----------------------------------------------------------------------

def test_a_missing_from_flight_file_is_refused_at_validation_naming_line_and_key(tmp_path):
    err = error_of(LEVEL + "cycles:\n  - {from_flight: nope.h5, name: ff}\n", tmp_path)
    assert err.key == "cycles[0].from_flight" and err.line == 13, err
    assert "flight file not found" in err.message and str(tmp_path / "nope.h5") in err.message


def test_a_from_flight_file_that_is_a_continuation_result_is_refused_at_validation(tmp_path):
    shutil.copy(scenarios_dir() / "cycles" / "straight_level_flight.h5", tmp_path / "flight.h5")
    assert load(LEVEL + "cycles:\n  - {from_flight: flight.h5}\n", tmp_path).cycles[0].flight.endswith("flight.h5")
    (tmp_path / "branch.h5").write_bytes(b"not an HDF5 file at all")
    err = error_of(LEVEL + "cycles:\n  - {from_flight: branch.h5}\n", tmp_path)
    assert err.key == "cycles[0].from_flight" and err.line == 13 and "not an HDF5 file" in err.message, err


@pytest.mark.parametrize("entry, key, words", [
    ("{from_flight: flight.h5, run: other}", "cycles[0].run", "no run 'other' in"),
    ("{from_flight: flight.h5, phase: climb}", "cycles[0].phase", "no phase 'climb' in run 'straight_level_flight'"),
])
def test_a_from_flight_run_or_phase_not_in_the_file_is_refused_at_validation_with_the_line(tmp_path, entry, key,
                                                                                            words):
    # regression (engineer M's list, session 6): they were checked only when the cycles were computed, with no line
    shutil.copy(scenarios_dir() / "cycles" / "straight_level_flight.h5", tmp_path / "flight.h5")
    err = error_of(LEVEL + f"cycles:\n  - {entry}\n", tmp_path)
    assert err.key == key and err.line == 13 and words in err.message, err
    assert "(phases: settle)" in err.message or "(runs: straight_level_flight)" in err.message, err
    ok = load(LEVEL + "cycles:\n  - {from_flight: flight.h5, run: straight_level_flight, phase: settle}\n", tmp_path)
    assert ok.cycles[0].phase == "settle"


def test_validate_of_a_missing_from_flight_file_exits_2_with_the_line(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(LEVEL + "cycles:\n  - {from_flight: nope.h5, name: ff}\n")
    _register_commands()
    res = CliRunner().invoke(app, ["validate", str(path)])
    text = " ".join(res.output.split())
    assert res.exit_code == 2 and f"{path.name}:13" in text and "cycles[0].from_flight" in text, res.output


# --- densities of the atmosphere model ---------------------------------------------------------------

def test_the_density_range_is_the_atmosphere_models_at_its_altitude_bounds():
    low, high = density_range()
    assert low == float(density_from_altitude(MAX_ALTITUDE_M)) and high == float(density_from_altitude(MIN_ALTITUDE_M))
    assert low == pytest.approx(6.958e-6, rel=1e-3) and high == pytest.approx(1.347, rel=1e-3)   # ISA -1 and 86 km


@pytest.mark.parametrize("value", ["100.0", "1.35", "5.0e-6"])
def test_a_density_outside_the_atmosphere_model_is_refused_with_its_range(value):
    err = error_of(LEVEL.replace("density_kgpm3: 0.075", f"density_kgpm3: {value}"))
    assert err.key == "condition.density_kgpm3" and err.line == 4, err
    assert "expected 6.958e-06 to 1.347 kg/m^3" in err.message and "-1 to 86 km" in err.message, err


@pytest.mark.parametrize("value", ["1.3", "0.075", "1.0e-5"])
def test_a_density_inside_the_atmosphere_model_is_valid(value):
    assert load(LEVEL.replace("density_kgpm3: 0.075", f"density_kgpm3: {value}")).system.density == float(value)


def test_a_density_sweep_leaving_the_atmosphere_model_is_refused_at_its_range():
    text = LEVEL.replace("  density_kgpm3: 0.075\n", "").replace(
        "parameter: elevator_deg\n  start: 1.3\n  range: [-2.0, 25.0]",
        "parameter: density_kgpm3\n  start: 0.1\n  range: [0.05, 2.0]").replace(
        "controls: {tilt_deg: 0.0}", "controls: {tilt_deg: 0.0, elevator_deg: 1.3}")
    err = error_of(text)
    assert err.key == "continuation.range" and "the range [0.05, 2] of density_kgpm3 leaves" in err.message, err


# --- controls in the model's domain ------------------------------------------------------------------

def test_a_surface_sweep_beyond_90_deg_is_refused_in_the_keys_unit():
    err = error_of(LEVEL.replace("parameter: elevator_deg\n  start: 1.3", "parameter: elevator_rad\n  start: 0.02"))
    assert err.key == "continuation.range" and err.line == 9, err
    limit = math.pi / 2
    assert f"expected {-limit:g} to {limit:g} rad" in err.message and "±90°" in err.message, err


def test_a_surface_sweep_in_radians_within_its_domain_is_valid():
    text = LEVEL.replace("parameter: elevator_deg\n  start: 1.3\n  range: [-2.0, 25.0]",
                         "parameter: elevator_rad\n  start: 0.02\n  range: [-1.5707963267948966, 0.4]")
    assert load(text).parameter.minimum == -math.pi / 2


@pytest.mark.parametrize("value, ok", [("200.0", False), ("-180.5", False), ("180.0", True), ("-90.0", True)])
def test_a_fixed_tilt_beyond_180_deg_is_refused_and_within_is_valid(value, ok):
    text = LEVEL.replace("tilt_deg: 0.0", f"tilt_deg: {value}")
    if ok:
        assert load(text).system is not None
        return
    err = error_of(text)
    assert err.key == "condition.controls.tilt_deg" and err.line == 5, err
    assert "expected -180 to 180 deg" in err.message, err


def test_a_curve_range_of_a_control_beyond_its_domain_is_refused():
    err = error_of(LEVEL + "curves:\n  - {from: H, parameter: tilt_deg, range: [-10.0, 270.0]}\n")
    assert err.key == "curves[0].range" and "expected -180 to 180 deg" in err.message, err


# --- generic models: a curve range must contain the parameter's value ----------------------------------

BRUSSELATOR = (scenarios_dir() / "examples" / "brusselator_cell.yaml").read_text()


def test_a_generic_curve_range_leaving_out_the_files_parameter_value_is_refused():
    err = error_of(BRUSSELATOR.replace("range: [0.3, 3.0], name: hopf", "range: [1.5, 3.0], name: hopf"))
    assert err.key == "curves[0].range" and err.line == 21, err
    assert "A = 1, where the curve starts (model.parameters in this file), is outside [1.5, 3]" in err.message


def test_a_generic_curve_range_containing_the_parameter_value_is_valid():
    assert load(BRUSSELATOR).curves[0].range == (0.3, 3.0)


@pytest.mark.parametrize("value, ok", [("rudder_rad: 20.0", False), ("rudder_deg: -95.0", False),
                                       ("rudder_deg: -20.0", True), ("throttle: 5.0", True)])
def test_a_start_guess_of_a_freed_control_beyond_its_domain_is_refused_in_the_keys_unit(value, ok):
    # regression (engineer M's list, session 6): start.controls guesses were not checked against the domains
    text = LEVEL + f"start:\n  controls: {{{value}}}\n"
    if ok:
        assert load(text).system is not None
        return
    err = error_of(text)
    key = value.split(":")[0]
    assert err.key == f"start.controls.{key}" and err.line == 13, err
    unit = "rad" if key.endswith("_rad") else "deg"
    limit = math.pi / 2 if unit == "rad" else 90.0
    assert f"expected {-limit:g} to {limit:g} {unit}" in err.message, err


@pytest.mark.parametrize("key, line", [("continuation", 6), ("envelope", 12)])
def test_a_scalar_where_a_mapping_belongs_says_a_mapping_is_expected_not_a_class_name(key, line):
    # regression (lead's trial, session 6): "Input should be a valid dictionary or instance of EnvelopeSpec"
    text = LEVEL + "envelope: 3\n" if key == "envelope" else LEVEL.replace(
        "continuation:\n  parameter: elevator_deg\n  start: 1.3\n  range: [-2.0, 25.0]\n", "continuation: 5\n")
    err = error_of(text)
    assert err.key == key and err.line == line, err
    assert err.message.startswith("expected a mapping of keys") and "Spec" not in err.message, err
