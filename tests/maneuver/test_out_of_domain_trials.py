"""A trial point where the compiled model divides by zero (V = 0 exactly: 1/V in the aerodynamics) is
a failed trial, NaN, not a ZeroDivisionError out of the kernel; and the new-user trial's tilt sweep
(18 km, β = −15°, throttle/rudder/aileron freed), whose branch runs down to V ≈ 0, ends cleanly with its
points instead of crashing (it raised at maneuver/problem.py's compiled residual while locating)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from airship_cli.cli.app import _register_commands, app
from airship_cli.maneuver import problem as mprob
from airship_cli.maneuver.run import run_continuation
from airship_cli.model.names import V
from airship_cli.scenario import load_scenario

TURN18 = Path(__file__).parent / "data" / "turn18_tilt.yaml"
# the trial point the locator reached (V = α = 0, β = −15°, throttle 0, tilt 7e-4 rad)
AT_ZERO_AIRSPEED = np.array([0.0, 0.0, -0.2617993877991494, 0.0, 0.0, 2.11758237e-22, 0.0, 0.0,
                             0.0, -8.27927603, -0.170802109])
TILT = 7.06791309e-04


@pytest.fixture(scope="module")
def problem():
    return mprob.build_problem(load_scenario(TURN18)).problem


def test_the_residual_at_zero_airspeed_is_nan_not_a_division_error(problem):
    assert AT_ZERO_AIRSPEED[V] == 0.0
    assert np.isnan(problem.residual(AT_ZERO_AIRSPEED, TILT)).all()
    assert np.isnan(problem.jacobian(AT_ZERO_AIRSPEED, TILT)).all()


def test_a_batch_with_one_zero_airspeed_column_is_nan_there_and_exact_elsewhere(problem):
    good = AT_ZERO_AIRSPEED.copy()
    good[V] = 5.0
    U = np.column_stack([good, AT_ZERO_AIRSPEED, good])
    out = problem.residual(U, np.full(3, TILT))
    assert np.isnan(out[:, 1]).all()
    single = problem.residual(good, TILT)
    assert np.isfinite(single).all()
    assert (out[:, 0] == single).all() and (out[:, 2] == single).all()


@pytest.mark.parametrize("detect", [None, []])
def test_the_tilt_sweep_down_to_zero_airspeed_ends_cleanly_with_its_points(tmp_path, detect):
    data = yaml.safe_load(TURN18.read_text())
    if detect is not None:
        data["continuation"]["detect"] = detect
    path = tmp_path / "turn18.yaml"
    path.write_text(yaml.safe_dump(data))
    result = run_continuation(load_scenario(path))
    assert list(result.branches) == ["main"]
    branch = result.branches["main"]
    tilt = np.degrees(branch.parameter)
    assert len(tilt) > 100 and np.isfinite(tilt).all() and np.isfinite(branch.states).all()
    assert tilt.min() < -20.0                      # past where the crash was (between −20° and −21°)
    assert abs(tilt.max() - 30.0) < 1e-9           # the up direction reaches the range's end
    assert branch.stop_reason and branch.message


def test_airship_continue_writes_the_tilt_sweep_and_exits_0(tmp_path):
    _register_commands()
    out = tmp_path / "turn18.h5"
    run = CliRunner().invoke(app, ["continue", str(TURN18), "-o", str(out)])
    assert run.exit_code == 0, run.output
    assert "internal error" not in run.output
    assert out.is_file() and out.stat().st_size > 0
