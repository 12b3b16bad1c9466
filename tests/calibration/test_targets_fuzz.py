"""Fuzzing the calibration targets loader: any input gives an InputError (exit 2), never another exception."""

from __future__ import annotations

import yaml
from hypothesis import given
from hypothesis import strategies as st

from airship_cli.calibration import targets_from_text
from airship_cli.errors import InputError
from airship_cli.resources import REPO_DIR
from tests.fuzzing import fuzz_settings, yaml_values

BASE = yaml.safe_load((REPO_DIR / "reference" / "calibration.yaml").read_text())
BASE["fit"]["mass.pendulum_arm_m"] = {"min": 2.0, "max": 18.0, "prior": {"value": 10.0, "sigma": 2.0}}

values = yaml_values()
FUZZ = fuzz_settings(100)


def _try(text: str) -> None:
    try:
        targets_from_text(text, "fuzz.yaml", REPO_DIR / "reference")
    except InputError:
        pass


def test_the_base_file_loads():
    targets = targets_from_text(yaml.safe_dump(BASE), "base.yaml", REPO_DIR / "reference")
    assert targets.priors == {"mass.pendulum_arm_m": (10.0, 2.0)}


@FUZZ
@given(st.text(max_size=200))
def test_arbitrary_text_never_crashes(text):
    _try(text)


@FUZZ
@given(st.sampled_from(sorted(BASE)), values)
def test_replacing_a_top_level_value_never_crashes(key, value):
    data = dict(BASE)
    data[key] = value
    _try(yaml.safe_dump(data))


@FUZZ
@given(st.sampled_from(["name", "kind", "scenario", "at", "match", "stable", "sigma", "search", "weight"]),
       st.integers(0, 3), values)
def test_replacing_a_value_of_a_target_never_crashes(key, index, value):
    data = yaml.safe_load(yaml.safe_dump(BASE))
    data["targets"][index][key] = value
    _try(yaml.safe_dump(data))


@FUZZ
@given(st.sampled_from(["min", "max", "prior"]), values)
def test_replacing_a_bound_or_prior_never_crashes(key, value):
    data = yaml.safe_load(yaml.safe_dump(BASE))
    data["fit"]["mass.pendulum_arm_m"][key] = value
    _try(yaml.safe_dump(data))
