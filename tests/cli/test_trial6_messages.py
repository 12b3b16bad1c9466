"""Small messages of new-user trial 6: each says what the file is or what the key means (exit 2)."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from airship_cli import api
from airship_cli.cli.app import _register_commands, app
from airship_cli.cli.cycles_display import cycles_summary_line
from airship_cli.cli.display import special_points_table, time_unit
from airship_cli.errors import ScenarioError
from airship_cli.resources import scenarios_dir
from airship_cli.scenario import scenario_from_text
from tests.simulation.conftest import fly, sim_text

_register_commands()
runner = CliRunner()
HOPF_NORMAL_FORM = scenarios_dir() / "cycles" / "hopf_normal_form.yaml"


def test_simulate_on_a_continuation_scenario_says_it_is_one_and_to_use_continue():
    res = runner.invoke(app, ["simulate", str(scenarios_dir() / "level_turn.yaml")])
    text = " ".join(res.output.split())
    assert res.exit_code == 2, res.output
    assert "key 'continuation': this is a continuation scenario" in text and "'airship continue'" in text
    assert "required key is missing" not in text


def test_simulate_on_a_sweep_file_says_it_is_one_and_to_use_batch():
    res = runner.invoke(app, ["simulate", str(scenarios_dir() / "sweeps" / "beta_envelope.yaml")])
    assert res.exit_code == 2 and "this is a sweep file" in res.output and "'airship batch'" in res.output


def test_a_start_guess_for_the_continuation_parameter_names_continuation_start():
    text = (scenarios_dir() / "level_turn.yaml").read_text()
    text = text.replace("start:\n", "start:\n  controls: {elevator_deg: 12}\n", 1) if "\nstart:\n" in text else \
        text + "start:\n  controls: {elevator_deg: 12}\n"
    with pytest.raises(ScenarioError) as info:
        scenario_from_text(text, "s.yaml", base_dir=scenarios_dir())
    err = info.value
    assert err.key == "start.controls.elevator_deg", err
    assert "'elevator' is the continuation parameter: its start value is continuation.start" in err.message
    assert "is not freed" not in err.message


def test_a_missing_special_pick_lists_the_points_once_each_with_the_count():
    initial = "{scenario: straight_level.yaml, pick: {special: H, index: 2}}"
    with pytest.raises(ScenarioError) as info:
        fly(sim_text(initial, "- {name: h, hold: {}, until: {time_s: 5}}\n"))
    message = info.value.message
    assert "no special point 'H' #2 on the branch (1 'H' point(s): index 0 to 0; found: " in message, message
    found = message.rpartition("found: ")[2].rstrip(")").split(", ")
    assert "H H" not in message and found.count("H") == 1, message     # a Hopf point is 'H', not 'H H'


@pytest.mark.parametrize("si, airship, shown", [("s", True, "s"), ("rad/s", True, "rad/s"), ("s", False, "time units"),
                                               ("rad/s", False, "rad/time unit"), ("1/s", False, "1/time unit"),
                                               ("1", False, "1")])
def test_a_generic_models_time_units_are_its_own(si, airship, shown):
    assert time_unit(si, airship) == shown


@pytest.fixture(scope="module")
def hopf_normal_form():
    return api.run_continuation(api.load_scenario(HOPF_NORMAL_FORM))


def test_a_generic_models_hopf_frequency_and_cycle_period_are_in_its_time_units(hopf_normal_form):
    from rich.console import Console

    console = Console(width=200, record=True, markup=False)   # as the CLI's console: '[rad/s]' is text
    console.print(special_points_table(hopf_normal_form.branches["main"]))
    table = console.export_text()
    assert "ω [rad/time unit]" in table and "rad/s" not in table
    (cycles,) = hopf_normal_form.cycles.values()
    text = cycles_summary_line(cycles)
    assert "period 2.0944 to 2.0944 time units;" in text and " s;" not in text   # 2π/3 for ω = 3


def test_plot_y_of_an_unknown_name_for_a_generic_model_suggests_only_its_own_names(tmp_path, hopf_normal_form):
    path = api.write_result(hopf_normal_form, tmp_path / "hnf.h5")
    res = runner.invoke(app, ["plot", str(path), "--y", "nope", "-o", str(tmp_path / "fig")])
    text = " ".join(res.output.split())
    assert res.exit_code == 2, res.output
    assert "valid names: mu, x, y, eig_real" in text and "turn_rate_degps" not in text and "alpha_rad" not in text

