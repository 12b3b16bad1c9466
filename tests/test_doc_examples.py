"""The README's and docs' commands and YAML examples work as written (user trial: `airship calibrate
reference/calibration.yaml --check` from docs/calibration.md exited 2).

Fast: every command in a code block names a command of the CLI and inputs that exist (in the repository or
written by an earlier command); every YAML example that is a whole file validates, and every fragment
(``cycles:``, ``curves:``, ``model:``) validates inside the shipped scenario it extends. Slow: every command in
a code block runs from a copy of the repository's layout and exits 0.
"""

from __future__ import annotations

import re
import shlex
import shutil
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from airship_cli.calibration.targets import load_targets
from airship_cli.cli.app import _register_commands, app

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
COMMANDS = {"batch", "calibrate", "continue", "info", "plot", "simulate", "validate"}
_BLOCK = re.compile(r"^```(\w*)\n(.*?)^```", re.S | re.M)
_register_commands()
runner = CliRunner()


def _blocks(lang: str) -> list[tuple[str, str]]:
    """(``file:line``, text) of every fenced block of ``lang`` ('' for plain blocks)."""
    out = []
    for path in DOCS:
        text = path.read_text()
        for m in _BLOCK.finditer(text):
            if m.group(1) == lang:
                out.append((f"{path.name}:{text[:m.start()].count(chr(10)) + 1}", m.group(2)))
    return out


def doc_commands() -> list[tuple[str, list[str]]]:
    """The ``airship …`` lines of the plain code blocks, without their comments, in the order written (a
    command written twice, in the README and in a doc, once)."""
    out, seen = [], set()
    for where, text in _blocks(""):
        for line in text.splitlines():
            argv = shlex.split(line, comments=True)
            if argv[:1] == ["airship"] and tuple(argv) not in seen:
                seen.add(tuple(argv))
                out.append((where, argv))
    return out


def _outputs(argv: list[str]) -> set[str]:
    """What a command writes (``-o X``; a batch output folder holds summary.h5)."""
    if "-o" not in argv:
        return set()
    out = argv[argv.index("-o") + 1]
    return {out, out.rstrip("/") + "/summary.h5"} if argv[1] == "batch" else {out}


def test_the_docs_have_commands_to_check():
    assert len(doc_commands()) >= 8


def test_every_doc_command_names_a_command_and_inputs_that_exist():
    written: set[str] = set()
    for where, argv in doc_commands():
        assert argv[0] == "airship" and argv[1] in COMMANDS, f"{where}: {shlex.join(argv)}"
        outputs = _outputs(argv)
        for arg in argv[2:]:
            if arg in outputs or not arg.endswith((".yaml", ".h5")):
                continue
            assert (ROOT / arg).exists() or arg in written, f"{where}: {arg} does not exist ({shlex.join(argv)})"
        written |= outputs


def _whole_files() -> list[tuple[str, str]]:
    return [(w, t) for w, t in _blocks("yaml") if re.match(r"^(name|base|kind):", t)]


def _fragments() -> list[tuple[str, str]]:
    return [(w, t) for w, t in _blocks("yaml") if not re.match(r"^(name|base|kind):", t)]


def _layout(tmp_path: Path) -> Path:
    """A folder laid out like the repository (its scenarios, vehicles and reference files), where an example
    file's relative paths (``../vehicles/…``, ``../level_turn.yaml``) resolve as they do in the repository."""
    for name in ("scenarios", "vehicles", "reference"):
        (tmp_path / name).symlink_to(ROOT / name)
    return tmp_path


def _place(tmp_path: Path, text: str) -> Path:
    """Where an example file goes: a calibration targets file beside reference/ (``../scenarios/…``); a sweep
    in a folder below the shipped scenarios (its base is ``../level_turn.yaml``); a scenario or a flight
    beside them (a flight's trims name ``straight_level.yaml``)."""
    root = _layout(tmp_path)
    if "targets" in yaml.safe_load(text):
        (root / "targets_home").mkdir()
        return root / "targets_home" / "example.yaml"
    home = root / "scenarios_home"
    (home / "sweeps").mkdir(parents=True)
    for item in (ROOT / "scenarios").glob("*.yaml"):
        (home / item.name).symlink_to(item)
    return home / ("sweeps" if "base" in yaml.safe_load(text) else ".") / "example.yaml"


@pytest.mark.parametrize("where, text", _whole_files(), ids=[w for w, _ in _whole_files()])
def test_every_whole_yaml_example_of_the_docs_is_valid_as_written(tmp_path, where, text):
    path = _place(tmp_path, text)
    path.write_text(text)
    if "targets" in yaml.safe_load(text):
        load_targets(path)
        return
    res = runner.invoke(app, ["validate", str(path)])
    assert res.exit_code == 0, f"{where}: {res.output}"


# the shipped scenario each fragment extends (its section replaced by the fragment's)
_FRAGMENT_BASES = {"cycles": "scenarios/straight_level.yaml", "curves": "scenarios/straight_level.yaml",
                   "model": "scenarios/examples/lorenz.yaml", "envelope": "scenarios/envelopes/level_turn_beta.yaml"}


@pytest.mark.parametrize("where, text", _fragments(), ids=[w for w, _ in _fragments()])
def test_every_yaml_fragment_of_the_docs_is_valid_in_the_scenario_it_extends(tmp_path, where, text):
    fragment = yaml.safe_load(text)
    (key,) = fragment
    base = ROOT / _FRAGMENT_BASES[key]
    if key == "cycles" and "from_flight" in fragment[key][0]:
        base = ROOT / "scenarios/cycles/straight_level_from_flight.yaml"
        shutil.copy(base.parent / fragment[key][0]["from_flight"], tmp_path)
    data = yaml.safe_load(base.read_text())
    data[key] = {**data[key], **fragment[key]} if key == "model" else fragment[key]
    path = tmp_path / "example.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    res = runner.invoke(app, ["validate", str(path)])
    assert res.exit_code == 0, f"{where}: {res.output}"


@pytest.mark.slow
def test_every_doc_command_runs_as_written(tmp_path, monkeypatch):
    """About 90 s on 2 cores: continue, plot, simulate, a Dask batch and three calibrations."""
    monkeypatch.chdir(_layout(tmp_path))
    for where, argv in doc_commands():
        res = runner.invoke(app, argv[1:])
        assert res.exit_code == 0, f"{where}: {shlex.join(argv)} -> {res.exit_code}: {res.output[-2000:]}"
