"""Vehicle files: loading, derived quantities, overrides, errors naming file/key/line, fuzzing."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from airship_cli.errors import InputError, VehicleError
from airship_cli.model import CONTROL_NAMES, load_vehicle, vehicle_from_text
from airship_cli.resources import vehicles_dir

TEXT = (vehicles_dir() / "stratospheric_gertler.yaml").read_text()


def test_shipped_vehicle_loads_with_its_source_text(vehicle):
    assert vehicle.name == "stratospheric_gertler"
    assert vehicle.source_text == TEXT
    assert vehicle.params.S == pytest.approx(327_160 ** (2 / 3))
    assert vehicle.params.c == pytest.approx(327_160 ** (1 / 3))


def test_limits_cover_every_control_and_follow_the_fin_limit(vehicle):
    lo, hi = vehicle.limits.control_bounds()
    assert len(lo) == len(CONTROL_NAMES)
    fin = vehicle.limits.fin_deflection_rad
    for name in ("elevator", "aileron", "rudder"):
        assert vehicle.limits[name] == (-fin, fin)
    assert vehicle.limits["throttle"] == (0.0, 1.0)
    assert vehicle.limits["V"][1] > 0


def test_missing_lamb_factors_are_derived_from_the_fineness(vehicle):
    data = yaml.safe_load(TEXT)
    for key in ("lamb_k1", "lamb_k2", "lamb_k_rot"):
        data["hull"].pop(key)
    v = vehicle_from_text(yaml.safe_dump(data))
    assert v.derived["hull.lamb_k1"] == pytest.approx(0.0816, abs=1e-4)
    assert v.derived["hull.lamb_k2"] == pytest.approx(0.8598, abs=1e-4)


def test_with_values_overrides_and_rederives(vehicle):
    v2 = vehicle.with_values({"propulsion.max_thrust_N": 5000.0, "propulsion.mode": "power"})
    assert v2.params.max_thrust_N == 5000.0 and v2.params.power_mode
    assert vehicle.params.max_thrust_N == 6000.0          # the original is untouched
    # a new hull displaces a new mass of air: mass_kg follows (else mass and buoyancy contradict each other)
    v3 = vehicle.with_values({"hull.volume_m3": 300_000.0, "mass.mass_kg": 0.0767 * 300_000.0})
    assert v3.params.S == pytest.approx(300_000 ** (2 / 3))      # reference area re-derived
    assert "propulsion.max_thrust_N: 5000.0" in v2.source_text
    assert vehicle_from_text(v2.source_text).params == v2.params


def test_with_values_rejects_unknown_keys_by_name(vehicle):
    with pytest.raises(VehicleError) as exc:
        vehicle.with_values({"propulsion.max_thrust": 1.0})
    assert exc.value.key == "propulsion.max_thrust"
    with pytest.raises(VehicleError) as exc:
        vehicle.with_values({"propulsion.max_thrust_N": -1.0})
    assert exc.value.key == "propulsion.max_thrust_N"


def test_calibration_keys_name_existing_constants_with_bounds(vehicle):
    assert vehicle.calibration_keys
    for key, (lo, hi) in vehicle.calibration_keys.items():
        assert lo < float(vehicle.value(key)) < hi or lo <= float(vehicle.value(key)) <= hi


def test_error_names_file_key_and_line(tmp_path: Path):
    bad = TEXT.replace("length_m: 226.0", "length_m: -226.0")
    path = tmp_path / "bad.yaml"
    path.write_text(bad)
    with pytest.raises(VehicleError) as exc:
        load_vehicle(path)
    line = bad.splitlines().index(next(s for s in bad.splitlines() if "length_m: -226.0" in s)) + 1
    assert exc.value.key == "hull.length_m" and exc.value.line == line
    assert str(path) in str(exc.value)


def test_unknown_shipped_name_lists_the_shipped_vehicles():
    with pytest.raises(VehicleError, match="stratospheric_gertler"):
        load_vehicle("no_such_ship")


def test_impossible_geometry_is_a_vehicle_error():
    data = yaml.safe_load(TEXT)
    data["hull"]["diameter_m"] = 300.0      # fineness < 1
    with pytest.raises(VehicleError):
        vehicle_from_text(yaml.safe_dump(data))


def test_power_mode_without_power_is_a_vehicle_error():
    data = yaml.safe_load(TEXT)
    data["propulsion"].pop("max_power_W")
    data["propulsion"]["mode"] = "power"
    with pytest.raises(VehicleError) as exc:
        vehicle_from_text(yaml.safe_dump(data))
    assert exc.value.key == "propulsion.max_power_W"


def test_derivative_table_kind_loads():
    data = yaml.safe_load(TEXT)
    data["aerodynamics"] = {"model": "derivatives", "C_D0": 0.03, "C_L_alpha_per_rad": 0.62,
                            "C_m_alpha_per_rad": 0.15, "C_m_q": -0.065}
    data.pop("calibration")
    v = vehicle_from_text(yaml.safe_dump(data))
    assert v.params.CLa == 0.62 and v.params.aero_kind == 1


scalars = st.one_of(st.none(), st.booleans(), st.integers(), st.floats(allow_nan=True),
                    st.text(max_size=8))
trees = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=3), st.dictionaries(st.text(max_size=12), inner, max_size=4)), max_leaves=12)


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(trees)
def test_fuzzed_mappings_give_vehicle_errors_only(tree):
    try:
        vehicle_from_text(yaml.safe_dump(tree))
    except InputError as exc:
        assert isinstance(exc, VehicleError)


def _mutations():
    base = yaml.safe_load(TEXT)
    paths = []

    def walk(node, path):
        if isinstance(node, dict):
            for k, v in node.items():
                walk(v, (*path, k))
        else:
            paths.append(path)

    walk(base, ())
    return base, paths


BASE, PATHS = _mutations()


@settings(max_examples=100, deadline=None)
@given(st.sampled_from(PATHS), st.one_of(scalars, st.floats(-1e6, 1e6), st.just(math.inf)))
def test_fuzzed_values_in_the_shipped_file_give_vehicle_errors_only(path, value):
    import copy

    data = copy.deepcopy(BASE)
    node = data
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    try:
        v = vehicle_from_text(yaml.safe_dump(data))
    except VehicleError:
        return
    assert all(math.isfinite(float(x)) for x in vars(v.params).values())


@settings(max_examples=60, deadline=None)
@given(st.text(max_size=200))
def test_fuzzed_text_gives_vehicle_errors_only(text):
    try:
        vehicle_from_text(text)
    except VehicleError:
        pass
