"""libyaml's parse (the fast path of yamlio.parse_yaml) gives what the Python loader gives: the same data
and key lines for every good file, and for every bad one the Python loader's own message, line and column."""

from __future__ import annotations

from pathlib import Path
from unittest import mock

import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st

from airship_cli import yamlio
from airship_cli.errors import InputError
from airship_cli.yamlio import MAX_DEPTH, MAX_VALUES, parse_yaml
from tests.fuzzing import fuzz_settings, yaml_values

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = sorted({*ROOT.glob("scenarios/**/*.yaml"), *ROOT.glob("vehicles/*.yaml"), *ROOT.glob("calibration/**/*.yaml"),
                  *ROOT.glob("examples/**/*.yaml")})
needs_libyaml = pytest.mark.skipif(not yaml.__with_libyaml__, reason="PyYAML built without libyaml")


def _outcome(text: str, fast: bool):
    """(data, lines) of the parse, or (message, line, column) of its error; by libyaml or the Python loader."""
    with mock.patch.object(yamlio, "_C_LOADER", yamlio._C_LOADER if fast else None):
        try:
            doc = parse_yaml(text, "f.yaml")
        except InputError as exc:
            return "error", exc.message, exc.line, exc.column
    return "parsed", doc.data, doc.lines


def _same_either_way(text: str) -> None:
    fast, python = _outcome(text, fast=True), _outcome(text, fast=False)
    assert repr(fast) == repr(python), (text, fast, python)   # repr: nan == nan, 1 != True


@needs_libyaml
@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: str(p.relative_to(ROOT)))
def test_shipped_files_are_parsed_by_libyaml_with_the_same_data_and_lines(path):
    text = path.read_text()
    assert yamlio._fast_composed(text) is not None, "libyaml refused a shipped file"
    _same_either_way(text)


def test_shipped_files_exist():
    assert len(SHIPPED) > 20


@needs_libyaml
@pytest.mark.parametrize("text", [
    "a: &x {b: 1}\nc: *x\n",                     # an alias: refused, named by the Python loader's line
    "a: &x 1\nc: *x\n",                          # an alias of a scalar (the same node object in libyaml)
    "a: 1\n<<: *base\n",                         # an undefined alias: still 'aliases are not supported'
    "a: &x 1\nb: 2\n",                           # an anchor alone is fine
    "x: " + "[" * (MAX_DEPTH - 1) + "1" + "]" * (MAX_DEPTH - 1) + "\n",   # nested to the limit: parsed
    "x: " + "[" * MAX_DEPTH + "1" + "]" * MAX_DEPTH + "\n",               # one deeper: refused
    "x: " + "[" * 2000 + "]" * 2000 + "\n",      # beyond libyaml's own nesting limit
    "v: [" + ",".join(["1"] * (MAX_VALUES - 3)) + "]\n",   # exactly MAX_VALUES values: parsed
    "v: [" + ",".join(["1"] * (MAX_VALUES - 2)) + "]\n",   # one more: refused
    "a: x\x01y\n", "a: x\x7fy\n", "a: \ufffe\n",  # characters the Python reader refuses (libyaml takes some)
    "a: 1\na: 2\n",                              # a key given twice
    "a: [1, 2\n", "a: 'open\n", "a:\n\t- 1\n", "- 1\nb: 2\n", "a: 1\n---\nb: 2\n", "{a: 1}}\n",
    "", "# only a comment\n", "\ufeffa: 1\n", "a: 1\x85b: 2\n", "? [1, 2]\n: x\n", "a: !!binary aGk=\n",
    "a: !!python/name:os.system\n", "x: 1e3\ny: .inf\nz: 0x1f\nw: 012\nv: 2001-12-14\n",
    "a: 1  # why? not!\n", "# a comment?\na: [b?, c]\n", "a: ['x #', b?]\n", "a: \"q\" # ok?\n", "a: x#y?\n",
])
def test_libyaml_and_the_python_loader_agree(text):
    _same_either_way(text)


# single characters that change a YAML document's structure, for mutating shipped files
_YAML_CHARACTERS = st.sampled_from(list(":-[]{},#&*!|>'\"%@`? \t\n") + ["\x01", "\x85", "\u2028", "é", "  "])


@needs_libyaml
@fuzz_settings(150)
@given(st.sampled_from(SHIPPED[:12]), st.lists(st.tuples(st.floats(0, 1), st.integers(0, 3), _YAML_CHARACTERS),
                                             min_size=1, max_size=4))
def test_mutated_files_give_the_same_outcome_either_way(path, edits):
    text = path.read_text()
    for where, cut, insert in edits:
        at = int(where * len(text))
        text = text[:at] + insert + text[at + cut:]
    _same_either_way(text)


@needs_libyaml
@fuzz_settings(150)
@given(yaml_values(), st.sampled_from([{}, {"default_flow_style": True}, {"allow_unicode": True}]))
def test_dumped_trees_give_the_same_outcome_either_way(value, style):
    _same_either_way(yaml.safe_dump({"root": value}, **style))
