"""An existing output file without --overwrite is refused before any work (no trims computed, no start searched)."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

import airship_cli.api as api
import airship_cli.simulation as simulation
from airship_cli.cli.app import _register_commands, app
from airship_cli.resources import scenarios_dir

_register_commands()
runner = CliRunner()


def _no_work(*args, **kwargs):
    raise AssertionError("the scenario was loaded although the output file exists")


@pytest.mark.parametrize(("command", "scenario", "module", "loader"), [
    ("simulate", "ascend.yaml", simulation, "load_simulation"),
    ("continue", "level_turn.yaml", api, "load_scenario"),
])
def test_an_existing_output_is_refused_before_the_scenario_is_loaded(tmp_path, monkeypatch, command, scenario,
                                                                   module, loader):
    target = tmp_path / "out.h5"
    target.write_bytes(b"keep me")
    monkeypatch.setattr(module, loader, _no_work)
    res = runner.invoke(app, [command, str(scenarios_dir() / scenario), "-o", str(target)])
    assert res.exit_code == 2, res.output
    assert "--overwrite" in res.output
    assert target.read_bytes() == b"keep me"
