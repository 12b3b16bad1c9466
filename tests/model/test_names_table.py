"""The table of states and controls (model/names.py) is what every layer reads."""

from __future__ import annotations

import math

import pytest
import yaml

from airship_cli.model import equations as eq
from airship_cli.model import names
from airship_cli.model.schema import VehicleFile
from airship_cli.model.vehicle import vehicle_from_text
from airship_cli.resources import vehicles_dir
from airship_cli.units import DIMENSIONS, UNITS, dimension_of


def test_the_compiled_model_takes_the_tables_states_and_controls():
    assert (eq.N_STATES, eq.N_CONTROLS) == (len(names.STATES), len(names.CONTROLS)) == (8, 5)
    assert eq.N_INPUTS == 8 + 5 + 1


def test_the_index_constants_follow_the_table_order():
    for index, name in ((names.THROTTLE, "throttle"), (names.ELEVATOR, "elevator"), (names.AILERON, "aileron"),
                        (names.RUDDER, "rudder"), (names.TILT, "tilt")):
        assert names.CONTROL_NAMES[index] == name
    assert names.STATE12_NAMES[names.Z_E] == "z_E" and names.STATE_NAMES[names.THETA] == "theta"


@pytest.mark.parametrize("row", names.STATES + names.NAVIGATION + names.CONTROLS + names.OUTPUTS,
                         ids=lambda row: row.name)
def test_each_rows_display_unit_is_the_display_unit_of_its_si_unit(row):
    suffix = DIMENSIONS[dimension_of(row.unit)][1][0]
    assert UNITS[suffix].label == row.display


@pytest.mark.parametrize("row", names.CONTROLS, ids=lambda row: row.name)
def test_each_controls_limits_keys_are_keys_of_the_vehicle_format(row):
    for key in row.limits_keys:
        section, _, field = key.partition(".")
        assert field in VehicleFile.model_fields[section].annotation.model_fields


def test_vehicle_limits_are_read_from_the_keys_the_table_names():
    data = yaml.safe_load((vehicles_dir() / "stratospheric_gertler.yaml").read_text())
    data.setdefault("propulsion", {}).update(throttle_min=0.05, throttle_max=0.9, tilt_min_deg=-30.0,
                                             tilt_max_deg=45.0)
    data.setdefault("limits", {})["fin_deflection_deg"] = 25.0
    limits = vehicle_from_text(yaml.safe_dump(data)).limits
    assert set(limits.controls) == set(names.CONTROL_NAMES)
    assert limits["throttle"] == (0.05, 0.9)
    assert limits["tilt"] == (-30.0 * math.pi / 180.0, 45.0 * math.pi / 180.0)
    for name in ("elevator", "aileron", "rudder"):
        assert limits[name] == (-25.0 * math.pi / 180.0, 25.0 * math.pi / 180.0)


@pytest.mark.parametrize("row", [r for r in names.CONTROLS if not r.symmetric], ids=lambda row: row.name)
def test_a_control_whose_minimum_is_not_below_its_maximum_is_refused_naming_the_key(row):
    from airship_cli.errors import VehicleError

    data = yaml.safe_load((vehicles_dir() / "stratospheric_gertler.yaml").read_text())
    section, _, low = row.lower_key.partition(".")
    high = row.upper_key.partition(".")[2]
    data.setdefault(section, {}).update({low: 0.5, high: 0.5})
    with pytest.raises(VehicleError) as info:
        vehicle_from_text(yaml.safe_dump(data))
    assert info.value.key == row.lower_key
    assert f"{low} must be below {high}" in info.value.message
