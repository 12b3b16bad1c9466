"""YAML with line numbers and validation errors naming file, key and line."""

from __future__ import annotations

import pytest
from pydantic import BaseModel, ConfigDict

from airship_cli.errors import InputError
from airship_cli.yamlio import dotted, parse_yaml, validate_document


class Inner(BaseModel):
    model_config = ConfigDict(extra="forbid")
    value: float


class Outer(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str
    items: list[Inner]


TEXT = "name: x\nitems:\n  - value: 1\n  - value: oops\n"


def test_lines_of_nested_keys_are_recorded():
    doc = parse_yaml(TEXT, "f.yaml")
    assert doc.lines[("name",)] == 1
    assert doc.lines[("items", 1, "value")] == 4


def test_wrong_type_names_key_path_and_line():
    doc = parse_yaml(TEXT, "f.yaml")
    with pytest.raises(InputError) as exc:
        validate_document(Outer, doc)
    assert exc.value.key == "items[1].value"
    assert exc.value.line == 4
    assert "f.yaml:4" in str(exc.value)


def test_unknown_key_is_rejected_by_name():
    doc = parse_yaml("name: x\nitems: []\ncolour: red\n", "f.yaml")
    with pytest.raises(InputError) as exc:
        validate_document(Outer, doc)
    assert exc.value.key == "colour" and exc.value.line == 3
    assert "unknown key" in exc.value.message


def test_syntax_error_gives_line():
    with pytest.raises(InputError) as exc:
        parse_yaml("a: [1, 2\nb: 3\n", "bad.yaml")
    assert exc.value.source == "bad.yaml"
    assert "not valid YAML" in exc.value.message


def test_top_level_must_be_a_mapping():
    with pytest.raises(InputError, match="mapping"):
        validate_document(Outer, parse_yaml("- 1\n- 2\n", "l.yaml"))


def test_dotted_key_paths():
    assert dotted(("constraints", 0, "value")) == "constraints[0].value"


def test_a_key_given_twice_is_an_error_naming_both_lines():
    with pytest.raises(InputError) as err:
        parse_yaml("a: 1\nb:\n  c: 2\n  c: 3\n", "d.yaml")
    assert err.value.line == 4 and "'c' is given twice (first on line 3)" in err.value.message


def test_yaml_aliases_are_refused_so_that_self_references_and_alias_bombs_cannot_hang():
    bomb = 'a: &a ["x","x"]\nb: &b [*a,*a]\nc: &c [*b,*b]\nd: [*c,*c]\n'
    for text in ("a: &x [1, *x]\n", bomb, "base: &b {k: 1}\nother:\n  <<: *b\n"):
        with pytest.raises(InputError) as err:
            parse_yaml(text, "alias.yaml")
        assert "aliases" in err.value.message and err.value.line is not None


def test_an_unknown_key_lists_the_keys_allowed_there():
    from airship_cli.resources import scenarios_dir
    from airship_cli.scenario import scenario_from_text

    text = (scenarios_dir() / "level_turn.yaml").read_text().replace("max_points: 400", "max_pointz: 400")
    with pytest.raises(InputError) as err:
        scenario_from_text(text, "s.yaml", scenarios_dir())
    assert err.value.key == "continuation.max_pointz"
    assert "expected one of:" in err.value.message and "max_points" in err.value.message


def test_a_wrong_type_names_the_key_without_pydantic_type_tags():
    from airship_cli.model import vehicle_from_text
    from airship_cli.resources import REPO_DIR

    text = (REPO_DIR / "vehicles" / "stratospheric_gertler.yaml").read_text()
    text = text.replace("max_thrust_N: 6000.0", "max_thrust_N: lots")
    with pytest.raises(InputError) as err:
        vehicle_from_text(text, "v.yaml")
    assert err.value.key == "propulsion.max_thrust_N"


def test_an_error_inside_a_tagged_section_names_the_files_key_path():
    from airship_cli.model import vehicle_from_text
    from airship_cli.resources import REPO_DIR

    text = (REPO_DIR / "vehicles" / "stratospheric_gertler.yaml").read_text()
    text = text.replace("  axial_drag_coefficient: 0.03", "  axial_drag_coefficient: 0.03\n  flap_count: 4")
    with pytest.raises(InputError) as err:
        vehicle_from_text(text, "v.yaml")
    assert err.value.key == "aerodynamics.flap_count" and "expected one of:" in err.value.message
