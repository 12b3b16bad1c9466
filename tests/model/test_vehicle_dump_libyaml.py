"""An overridden vehicle's text (Vehicle.with_values) is dumped by libyaml: the same text to the character as
PyYAML's Python emitter (yaml.safe_dump) over the shipped vehicles with every shipped scenario's overrides;
data libyaml would write otherwise (non-ASCII or empty keys, long escaped strings) go to the Python emitter."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st

from airship_cli import yamlio
from airship_cli.model.vehicle import load_vehicle
from airship_cli.resources import shipped_vehicles
from tests.fuzzing import fuzz_settings

ROOT = Path(__file__).resolve().parents[2]
needs_libyaml = pytest.mark.skipif(not yaml.__with_libyaml__, reason="PyYAML built without libyaml")


def _shipped_overrides() -> list[dict]:
    """The condition.vehicle overrides of every shipped scenario (and none: the vehicle as shipped)."""
    found = [{}]
    for path in sorted(ROOT.glob("scenarios/**/*.yaml")):
        data = yaml.safe_load(path.read_text())
        overrides = (data.get("condition") or {}).get("vehicle") if isinstance(data, dict) else None
        if overrides and overrides not in found:
            found.append(overrides)
    return found


OVERRIDES = _shipped_overrides()


def test_the_shipped_scenarios_have_overrides():
    assert any("propulsion.max_thrust_N" in o for o in OVERRIDES) and any(o == {"propulsion.mode": "power"}
                                                                          for o in OVERRIDES)


@needs_libyaml
@pytest.mark.parametrize("name", shipped_vehicles())
@pytest.mark.parametrize("overrides", OVERRIDES, ids=repr)
def test_overridden_vehicle_text_is_the_python_emitters_to_the_character(name, overrides):
    vehicle = load_vehicle(name)
    if overrides:
        vehicle = vehicle.with_values(dict(overrides))
    assert yamlio._dumps_alike(vehicle.data), "the shipped vehicle would not go through libyaml"
    text = yamlio.dump_yaml(vehicle.data)
    assert text == yaml.safe_dump(vehicle.data, sort_keys=False)
    if overrides:
        assert vehicle.source_text.endswith("\n" + text) and yaml.safe_load(text) == vehicle.data


_KEYS = st.from_regex(r"[A-Za-z_][A-Za-z0-9_.]{0,10}", fullmatch=True)
_ASCII = st.text(st.characters(min_codepoint=32, max_codepoint=126), max_size=300) | st.text(" ab:#-'\"", max_size=120)
_TREES = st.recursive(st.none() | st.booleans() | st.integers() | st.floats() | _ASCII,
                      lambda inner: st.lists(inner, max_size=4) | st.dictionaries(_KEYS, inner, max_size=4),
                      max_leaves=20)


@needs_libyaml
@fuzz_settings(300)
@given(st.dictionaries(_KEYS, _TREES, max_size=5))
def test_libyaml_writes_plain_ascii_trees_as_the_python_emitter(data):
    assert yamlio._dumps_alike(data)
    assert yamlio.dump_yaml(data) == yaml.safe_dump(data, sort_keys=False)


@pytest.mark.parametrize("data", [
    {"": None},                                   # libyaml writes "'': null", Python "? ''\n: null"
    {"name": "é" * 30 + "\x10" * 30},             # escaped and wrapped at other columns
    {"a": {"b": ["line\nbreak"]}},
    {1: "integer key"},
])
def test_data_libyaml_writes_otherwise_go_to_the_python_emitter(data):
    assert not yamlio._dumps_alike(data)
    assert yamlio.dump_yaml(data) == yaml.safe_dump(data, sort_keys=False)


@needs_libyaml
def test_libyaml_really_writes_the_empty_key_otherwise():
    """The reason for the guard (if libyaml ever writes it alike, the guard may be widened)."""
    assert yaml.dump({"": None}, Dumper=yaml.CSafeDumper) != yaml.safe_dump({"": None})
