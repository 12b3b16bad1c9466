"""Bad scenarios through the CLI: exit code 2 and a message naming the key; never a traceback."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from airship_cli.cli.app import _register_commands, app
from airship_cli.resources import scenarios_dir

_register_commands()
runner = CliRunner()
BASE = (scenarios_dir() / "level_turn.yaml").read_text()


@pytest.mark.parametrize("old, new, key", [
    ("name: level_turn", "name: level_turn\nflavour: mint", "flavour"),               # unknown key
    ("max_points: 400", "max_points: lots", "continuation.max_points"),              # wrong type
    ("free: [throttle, rudder, aileron]", "free: [throttle, rudder, flap]", "free[2]"),  # unknown control
    ("free: [throttle, rudder, aileron]", "free: [throttle, rudder]", "free"),       # count mismatch
    ("start: 18.0", "start: 18.0\n  newton_tol: 1.0e-12", None),                     # valid
])
@pytest.mark.parametrize("command", ["validate", "continue"])
def test_bad_scenario_exit_code_and_key(tmp_path, old, new, key, command):
    text = BASE.replace(old, new)
    assert text != BASE
    path = tmp_path / "s.yaml"
    path.write_text(text)
    args = [command, str(path)] + (["-o", str(tmp_path / "o.h5")] if command == "continue" else [])
    if key is None:
        if command == "validate":
            res = runner.invoke(app, args)
            assert res.exit_code == 0, res.output
        return
    res = runner.invoke(app, args)
    assert res.exit_code == 2, res.output
    assert f"key '{key}'" in res.output
    assert "Traceback" not in res.output
    assert not (tmp_path / "o.h5").exists()


def test_unreachable_start_is_a_failed_run_naming_the_best_residual(tmp_path):
    # a 60 deg climb is inside the model's domain (|gamma| < 90 deg, so valid input) but no control
    # setting trims it: no starting trim exists (beta = -150 deg, used before, is now refused at
    # validation as outside the domain; beta = -80 deg was used before issue 6's recalibration found a trim)
    text = BASE.replace("gamma_deg: 0.0", "gamma_deg: 60.0")
    path = tmp_path / "s.yaml"
    path.write_text(text)
    res = runner.invoke(app, ["continue", str(path), "-o", str(tmp_path / "o.h5")])
    assert res.exit_code == 1, res.output             # valid input, the run failed (issue 18)
    assert "no trim found at elevator_deg = 18" in res.output and "did not converge" in res.output
    assert not (tmp_path / "o.h5").exists()


def test_validate_prints_a_summary():
    res = runner.invoke(app, ["validate", str(scenarios_dir() / "level_turn.yaml")])
    assert res.exit_code == 0
    assert "valid" in res.output and "beta_deg = -25" in res.output
