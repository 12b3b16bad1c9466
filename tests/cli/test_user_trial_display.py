"""What `airship continue` prints, as a new user found it wanting (issue 15's user trial): the damping
ratio's name, the curve summary's source point in degrees, piped tables that are not cut, and a branch
infeasible everywhere that names the limits it breaks."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
from rich.table import Table
from typer.testing import CliRunner

from airship_cli.cli.app import _register_commands, app
from airship_cli.cli.common import out_console
from airship_cli.cli.curves_display import curve_summary_line, source_text
from airship_cli.cli.display import branch_summary_line, designed_table, margin_text
from airship_cli.maneuver.intervals import broken_limits
from airship_cli.results.records_curves import ManeuverCurve
from airship_cli.scenario.scenario import Limit, Quantity
from airship_cli.units import UNITS
from tests.plotting.synthetic import airship_branch

ROOT = Path(__file__).resolve().parents[2]


def test_designed_table_writes_the_damping_ratio_out_instead_of_the_thrust_tilt_symbol():
    branch = airship_branch()
    assert "ζ" not in margin_text(branch) and "damping ratio" in margin_text(branch)
    table = designed_table(branch)
    headers = [str(c.header) for c in table.columns]
    assert "damping ratio" in headers and "ζ" not in headers


def _curve(source: str, names=("elevator", "beta_target"), units=("rad", "rad")) -> ManeuverCurve:
    n = 3
    return ManeuverCurve(
        name="hopf_beta", kind="H", source=source, parameter_names=names, parameter_units=units,
        parameters=np.radians([[5.0, -25.0], [4.0, -20.0], [3.0, -15.0]]), state_names=("V",), state_units=("m/s",),
        states=np.ones((n, 1)), control_names=(), control_units=(), controls=np.zeros((n, 0)), output_names=(),
        output_units=(), outputs=np.zeros((n, 0)), eigenvalues=np.zeros((n, 1), complex), omega=np.full(n, 0.05),
        neutral_saddle=np.zeros(n, bool), special_mask=np.zeros(n, bool), special_points=(), stop_reason="event",
        message="")


def test_curve_summary_prints_the_source_points_parameter_in_degrees():
    curve = _curve("H at elevator = 0.08847125425 rad")   # what the file stores (SI)
    assert source_text(curve) == f"H at elevator = {math.degrees(0.08847125425):.6g} deg"
    line = curve_summary_line(curve)
    assert "0.0884" not in line and "from H at elevator = 5.06903 deg:" in line
    assert "beta_target" not in line and "beta -25 to -15 deg" in line   # the scenario's name for it
    assert source_text(_curve("SAT V_max at density = 0.075 kg/m^3")) == "SAT V_max at density = 0.075 kg/m^3"
    assert source_text(_curve("H at mu = 2.5")) == "H at mu = 2.5"    # a generic model's parameter: no unit


def test_a_discovered_curves_source_prints_its_parameter_in_degrees_and_keeps_where_it_was_found():
    # regression (lead's trial, session 6): a curve discovered on a probe branch printed "elevator = 0.1246 rad"
    note = " (discovered on the probe branch at gamma = -10.2534 deg)"
    text = source_text(_curve("SAT V_max at elevator = 0.1246456234 rad" + note))
    assert text == f"SAT V_max at elevator = {math.degrees(0.1246456234):.6g} deg" + note
    assert source_text(_curve("H at mu = 2.5 (discovered on the probe branch at a = 1)")) == \
        "H at mu = 2.5 (discovered on the probe branch at a = 1)"


def test_a_curve_stopped_by_events_names_them_in_its_summary():
    # regression (user trial): SAT curves said "stop: event, event" while H curves named parameter_min/max
    both = replace(_curve("H at elevator = 0.0884 rad"), stop_reason="event, event",
                   message="down: stopped at event 'elevator_max'; 10 points, 1 BOUND; "
                           "up: stopped at event 'V_max'; 141 points, 2 SAT, 1 H")
    assert curve_summary_line(both).endswith("; stop: elevator_max, V_max")
    mixed = replace(both, stop_reason="parameter_min, event",
                    message="down: reached parameter_min = -35 deg; 17 points; up: stopped at event 'V_max'; 3 points")
    assert curve_summary_line(mixed).endswith("; stop: parameter_min, V_max")
    assert curve_summary_line(replace(both, message="")).endswith("; stop: event, event")   # no names: as stored


def test_a_saturation_curve_reports_the_parameter_bound_it_reached_in_degrees():
    # regression (user trial): "reached parameter_min = -0.610865" (radians) on the V_max curve
    from airship_cli import api

    result = api.run_continuation(api.load_scenario(ROOT / "scenarios" / "envelopes" / "level_turn_beta.yaml"))
    vmax = result.curves["vmax_beta"]
    assert vmax.kind == "SAT-V_max" and vmax.stop_reason == "parameter_min, parameter_max"
    assert "reached parameter_min = -35 deg" in vmax.message and "reached parameter_max = -5 deg" in vmax.message


def test_piped_tables_are_never_cut_at_a_fixed_width():
    console = out_console()
    assert not console.is_terminal   # pytest captures the output: a pipe
    table = Table(title="wide")
    for i in range(40):
        table.add_column(f"column number {i}")
    table.add_row(*[f"value {i} of the row" for i in range(40)])
    with console.capture() as captured:
        console.print(table)
    text = captured.get()
    assert "column number 39" in text and "value 39 of the row" in text and "…" not in text


def _limit(name, dimension, suffix, lower=-math.inf, upper=math.inf):
    return Limit(Quantity(name, dimension, UNITS[suffix]), lower, upper)


def test_broken_limits_counts_each_side_of_each_limit_broken_on_a_branch():
    branch = airship_branch()      # rudder -10 .. -30 deg, throttle 0.2 .. 1.2
    rudder = np.degrees(branch.controls[:, branch.control_names.index("rudder")])
    throttle = branch.controls[:, branch.control_names.index("throttle")]
    limits = (_limit("rudder", "angle", "deg", math.radians(-25.0), math.radians(25.0)),
              _limit("throttle", "dimensionless", "", 0.0, 1.0))
    assert broken_limits(branch, limits) == sorted(
        [("rudder_min", int(np.sum(rudder < -25.0))), ("throttle_max", int(np.sum(throttle > 1.0)))],
        key=lambda item: -item[1])


def test_infeasible_everywhere_branch_summary_names_the_limits_it_breaks(tmp_path):
    branch = replace(airship_branch(), feasible=np.zeros(60, dtype=bool))
    limits = (_limit("rudder", "angle", "deg", math.radians(-9.0), math.radians(9.0)),
              _limit("throttle", "dimensionless", "", 0.0, 1.0))
    line = branch_summary_line(branch, limits)
    assert "0 feasible (infeasible everywhere: rudder_min broken at all 60 trims, throttle_max broken at " in line
    assert "0 feasible (infeasible everywhere)" in branch_summary_line(branch, ())
    assert "infeasible everywhere" not in branch_summary_line(airship_branch(), limits)
    # end to end: the paper's turn at rho = 0.085 needs more than the 30 deg of rudder everywhere
    text = (ROOT / "scenarios" / "level_turn.yaml").read_text().replace("density_kgpm3: 0.075", "density_kgpm3: 0.085")
    scenario = tmp_path / "turn.yaml"
    scenario.write_text(text)
    _register_commands()
    result = CliRunner().invoke(app, ["continue", str(scenario), "-o", str(tmp_path / "turn.h5")])
    assert result.exit_code == 0, result.output
    first = result.output.splitlines()[0]
    assert "0 feasible (infeasible everywhere: rudder_min broken at all " in first
    # piped: the designed table keeps every column, wider than the 140 columns it was cut to
    (header,) = [ln for ln in result.output.splitlines() if "criterion" in ln]
    assert header.rstrip().endswith("δa [deg] ┃") and len(header) > 140
