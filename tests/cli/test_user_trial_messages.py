"""Messages a new user found wrong or misleading (the user trial, engineer M's items)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from airship_cli.batch.plan import plan_batch
from airship_cli.errors import InputError, ScenarioError
from airship_cli.resources import scenarios_dir
from airship_cli.scenario.build import scenario_from_text


def test_a_closed_pipe_ends_quietly_with_the_sigpipe_exit_code_not_an_internal_error():
    """``airship info -v | head -3``: the reader leaves before the writer is done; that is no bug."""
    env = dict(os.environ, AIRSHIP_DEBUG="")
    proc = subprocess.Popen([sys.executable, "-m", "airship_cli", "info", "-v"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, env=env)
    proc.stdout.close()          # the reader is gone before the first line is written
    err = proc.stderr.read().decode()
    proc.stderr.close()
    assert proc.wait(timeout=60) == 141, err
    assert "internal error" not in err and "BrokenPipe" not in err and "Exception ignored" not in err, err


@pytest.mark.parametrize("entry, says", [
    ("{from: -2, to: 2, step: 0}", "'step' must be non-zero and point from 'from' towards 'to'"),
    ("{from: -2, to: 2}", "give exactly one of 'step' or 'num'"),
    ("{values: []}", "at least 1 item"),
    ("3", "expected a list of values, {values: [...]}, or a range {from: a, to: b, step: h}"),
])
def test_a_bad_sweep_range_says_what_the_range_form_expects_not_valid_list(tmp_path, entry, says):
    sweep = tmp_path / "s.yaml"
    sweep.write_text(f"base: {scenarios_dir() / 'level_turn.yaml'}\nvary:\n  constraints.gamma_deg: {entry}\n")
    with pytest.raises(InputError) as exc:
        plan_batch([sweep])
    assert says in str(exc.value) and "valid list" not in str(exc.value)
    assert exc.value.key.startswith("vary.constraints.gamma_deg") and "Spec" not in exc.value.key
    assert exc.value.line == 3


LT15_RHO = """name: lt15_rho
vehicle: stratospheric_gertler
condition: {density_kgpm3: 0.09, controls: {tilt_deg: 0.0}}
continuation: {parameter: elevator_deg, start: 18.0, range: [-2.0, 30.0]}
constraints: {gamma_deg: 0.0, beta_deg: -15.0, phi_deg: 0.0}
free: [throttle, rudder, aileron]
curves:
  - {from: H, parameter: PARAM, range: [0.05, 0.25]}
"""


def test_a_curve_parameter_without_its_unit_is_told_the_spellings_with_units():
    with pytest.raises(ScenarioError) as exc:
        scenario_from_text(LT15_RHO.replace("PARAM", "density"))
    assert "'density' has no valid unit; write one of: density_kgpm3" in str(exc.value)
    assert exc.value.key == "curves[0].parameter" and exc.value.line == 8


def test_an_unknown_curve_parameter_lists_every_accepted_spelling_with_its_unit():
    with pytest.raises(ScenarioError) as exc:
        scenario_from_text(LT15_RHO.replace("PARAM", "dens"))
    listed = str(exc.value).partition("(one of: ")[2].partition(")")[0].split(", ")
    assert {"density_kgpm3", "altitude_m", "altitude_km", "beta_deg", "tilt_deg", "gamma_rad"} <= set(listed)
    assert "density" not in listed and "beta" not in listed and "elevator_deg" not in listed
    scenario_from_text(LT15_RHO.replace("PARAM", listed[0]).replace("[0.05, 0.25]", "[100, 200]"))  # accepted


def test_the_cycles_summary_line_gives_each_lpc_with_its_parameter_in_display_units_and_period():
    """The fold of cycles of the Bautin normal form at beta1 = -beta2^2/4 (validation.md §6), its period 2 pi:
    the line says where it is (the parameter taken as an angle in rad, shown in deg), not only '1 LPC'."""
    import math
    from types import SimpleNamespace

    import numpy as np

    from airship_cli.cli.cycles_display import cycles_summary_line
    from airship_cli.continuation.periodic import CycleProblem, CycleSettings, continue_from_hopf

    def field(x, beta1):
        r2 = x[0] ** 2 + x[1] ** 2
        g = beta1 + r2 - r2 * r2
        return np.stack([g * x[0] - x[1], x[0] + g * x[1]])

    st = CycleSettings(ntst=20, ncol=4, max_points=60, initial_step=0.02, max_step=0.05, parameter_max=0.2)
    branch = continue_from_hopf(CycleProblem(field=field, n_states=2, parameter_name="beta1"), np.zeros(2), 0.0,
                                1.0, settings=st)
    (lpc,) = branch.special("LPC")
    record = SimpleNamespace(name="bautin", source="main:H1", branch=branch, parameter_unit="rad",
                             state_units=("-", "-"))
    line = cycles_summary_line(record)
    where = line.partition("1 LPC at beta1 = ")[2].partition(";")[0]
    value, period = float(where.split()[0]), float(where.partition("(period ")[2].split()[0])
    assert value == pytest.approx(math.degrees(-0.25), rel=1e-5) and where.split()[1] == "deg"
    assert period == pytest.approx(2 * math.pi, rel=1e-4) and period == pytest.approx(lpc.period, rel=1e-4)


def test_the_engine_writes_a_bound_in_the_callers_display_unit_and_plain_without_one():
    """x = λ from 0 up to 5 deg (0.0872665 rad): the stop message reads '5 deg', not '0.0872665'."""
    import math

    import numpy as np

    from airship_cli.continuation import ContinuationSettings, Problem, continue_branch
    from airship_cli.units import DisplayText

    st = ContinuationSettings(parameter_min=-1.0, parameter_max=math.radians(5.0), initial_step=0.01, max_step=0.02)
    line = {"residual": lambda u, lam: np.array([u[0] - lam]), "n_unknowns": 1, "parameter_name": "elevator"}
    shown = continue_branch(Problem(**line, parameter_text=DisplayText("rad")), np.zeros(1), 0.0, st)
    plain = continue_branch(Problem(**line), np.zeros(1), 0.0, st)
    assert "reached parameter_max = 5 deg" in shown.message
    assert "reached parameter_max = 0.0872665" in plain.message


def test_a_cycle_branch_writes_its_parameter_in_the_display_unit():
    """The Bautin cycles (beta1 taken as an angle in rad) stop at parameter_max = 0.2 rad = 11.4592 deg."""
    import math

    import numpy as np

    from airship_cli.continuation.periodic import CycleProblem, CycleSettings, continue_from_hopf
    from airship_cli.units import DisplayText

    def field(x, beta1):
        r2 = x[0] ** 2 + x[1] ** 2
        g = beta1 + r2 - r2 * r2
        return np.stack([g * x[0] - x[1], x[0] + g * x[1]])

    st = CycleSettings(ntst=20, ncol=4, max_points=60, initial_step=0.02, max_step=0.05, parameter_max=0.2)
    problem = CycleProblem(field=field, n_states=2, parameter_name="beta1", parameter_text=DisplayText("rad"))
    branch = continue_from_hopf(problem, np.zeros(2), 0.0, 1.0, settings=st)
    assert f"reached parameter_max = {math.degrees(0.2):.6g} deg" in branch.message, branch.message


def test_a_codimension_two_frequency_is_printed_with_its_unit():
    from airship_cli.cli.curves_display import coefficient_text

    assert coefficient_text("omega", 0.0523, 1e-6) == "ω = 0.0523 rad/s (error 1e-06 rad/s)"
    assert coefficient_text("l2", -4.0) == "l2 = -4"


def test_an_airship_branch_message_gives_its_elevator_bound_in_degrees():
    from airship_cli import api

    text = (scenarios_dir() / "level_turn.yaml").read_text()
    result = api.run_continuation(scenario_from_text(text.replace("max_points: 400", "max_points: 60")))
    message = result.branches["main"].message
    bounds = [part for part in message.split("; ") if "reached parameter_" in part]
    assert bounds and all(part.rstrip().endswith(" deg") for part in bounds), message


def test_a_newton_failure_names_the_parameter_in_the_callers_display_unit():
    import math

    import numpy as np

    from airship_cli.continuation import ContinuationSettings, Problem, correct
    from airship_cli.errors import ConvergenceError
    from airship_cli.units import DisplayText

    problem = Problem(residual=lambda u, lam: np.array([math.nan]), n_unknowns=1, parameter_name="elevator",
                      parameter_text=DisplayText("rad"))
    with pytest.raises(ConvergenceError, match=r"not finite at elevator = 5 deg"):
        correct(problem, np.zeros(1), math.radians(5.0), ContinuationSettings())
