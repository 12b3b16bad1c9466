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


def test_simulate_refuses_an_existing_output_before_the_flight_modules_load(tmp_path):
    """0.3 s, not the ~1 s of importing the simulator (scipy.integrate, the kernels) first."""
    import subprocess
    import sys

    target = tmp_path / "out.h5"
    target.write_bytes(b"keep me")
    probe = ("import sys; from airship_cli.cli.app import run_app; "
             f"rc = run_app(['simulate', {str(scenarios_dir() / 'ascend.yaml')!r}, '-o', {str(target)!r}]); "
             "print(rc, 'airship_cli.simulation.run' in sys.modules, 'scipy.integrate' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert out.stdout.split()[-3:] == ["2", "False", "False"], out.stdout + out.stderr
    assert target.read_bytes() == b"keep me"
