"""CLI habits of typer/click users (issue 18): -h, -V, -v/-q on every command, completion, clean help."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from airship_cli import __version__
from airship_cli.cli.app import _register_commands, app
from airship_cli.resources import scenarios_dir

_register_commands()
runner = CliRunner()
COMMANDS = ["batch", "calibrate", "continue", "info", "plot", "simulate", "validate"]


def test_dash_h_and_dash_dash_help_print_the_root_help():
    for flag in ("-h", "--help"):
        res = runner.invoke(app, [flag])
        assert res.exit_code == 0 and "Usage: airship" in res.output and "continue" in res.output


def test_dash_V_prints_the_version():
    res = runner.invoke(app, ["-V"])
    assert res.exit_code == 0 and res.output.strip() == f"airship {__version__}"


@pytest.mark.parametrize("command", COMMANDS)
def test_every_command_has_dash_h_verbose_and_quiet(command):
    res = runner.invoke(app, [command, "-h"])
    assert res.exit_code == 0, res.output
    assert "-v, --verbose" in res.output and "-q, --quiet" in res.output and "-h, --help" in res.output
    assert "<bool>" not in res.output


def test_verbose_and_quiet_together_are_invalid_input():
    res = runner.invoke(app, ["validate", "-v", "-q", str(scenarios_dir() / "level_turn.yaml")])
    assert res.exit_code == 2 and "--verbose" in res.output


def test_shell_completion_is_offered():
    res = runner.invoke(app, ["--help"])
    assert "--install-completion" in res.output and "--show-completion" in res.output


def test_quiet_validate_prints_nothing_and_exits_0():
    res = runner.invoke(app, ["validate", "-q", str(scenarios_dir() / "level_turn.yaml")])
    assert res.exit_code == 0 and res.output == ""


def test_info_quiet_prints_only_the_version():
    res = runner.invoke(app, ["info", "-q"])
    assert res.exit_code == 0 and res.output.strip() == f"airship {__version__}"


def test_shell_completion_completes_command_names():
    import os
    import subprocess
    import sys

    env = dict(os.environ, _AIRSHIP_COMPLETE="complete_bash", COMP_WORDS="airship con", COMP_CWORD="1")
    code = "import sys; sys.argv[0] = 'airship'; from airship_cli.cli import main; main()"
    proc = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=60)
    assert proc.stdout.split() == ["continue"], proc.stderr


def test_info_says_where_the_shipped_scenarios_are():
    from airship_cli.resources import scenarios_dir

    res = runner.invoke(app, ["info"])
    assert res.exit_code == 0
    assert f"scenarios (in {scenarios_dir()}): " in res.output
    assert (scenarios_dir() / "level_turn.yaml").is_file()
