"""Fuzzing the scenario loader: any input gives a ScenarioError (exit 2), never another exception."""

from __future__ import annotations

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from airship_cli.errors import InputError
from airship_cli.resources import scenarios_dir
from airship_cli.scenario import scenario_from_text
from tests.fuzzing import yaml_values

BASE = yaml.safe_load((scenarios_dir() / "level_turn.yaml").read_text())

values = yaml_values()


def _try(text: str) -> None:
    try:
        scenario_from_text(text, "fuzz.yaml", base_dir=scenarios_dir())
    except InputError:
        pass


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.text(max_size=200))
def test_arbitrary_text_never_crashes(text):
    _try(text)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(sorted(BASE)), values)
def test_replacing_a_top_level_value_never_crashes(key, value):
    data = dict(BASE)
    data[key] = value
    _try(yaml.safe_dump(data))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(["continuation", "condition", "constraints"]), st.data(), values)
def test_replacing_a_nested_value_never_crashes(section, data_strategy, value):
    data = yaml.safe_load(yaml.safe_dump(BASE))
    inner = data[section]
    target = data_strategy.draw(st.one_of(st.sampled_from(sorted(inner)), st.text(max_size=10)))
    inner[target] = value
    _try(yaml.safe_dump(data))
