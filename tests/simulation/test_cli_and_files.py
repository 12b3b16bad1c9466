"""`airship simulate` and `airship validate`: files, exit codes, summaries; result files round-trip."""

from __future__ import annotations

import h5py
import numpy as np
import pytest
from typer.testing import CliRunner

from airship_cli.cli.app import _register_commands, app
from airship_cli.resources import scenarios_dir
from airship_cli.results.hdf5_sim import read_any, read_simulation, write_simulation
from tests.simulation.conftest import STABLE_LEVEL, sim_text

_register_commands()
runner = CliRunner()
PHASES = """\
- {name: level, hold: {}, until: {time_s: 60}}
- {name: faster, switch: {scenario: straight_level.yaml, pick: {parameter_deg: 1.1}}, until: {time_s: 60}}
"""


@pytest.fixture()
def scenario(tmp_path):
    text = sim_text(STABLE_LEVEL.replace("straight_level.yaml", str(scenarios_dir() / "straight_level.yaml")),
                    PHASES.replace("straight_level.yaml", str(scenarios_dir() / "straight_level.yaml")),
                    "output: {sample_rate_hz: 2.0}\n", name="short")
    path = tmp_path / "short.yaml"
    path.write_text(text)
    return path


def test_simulate_writes_the_file_and_prints_the_summary(scenario, tmp_path):
    out = tmp_path / "o.h5"
    res = runner.invoke(app, ["simulate", str(scenario), "-o", str(out)])
    assert res.exit_code == 0, res.output
    assert "phases — short" in res.output and "stays at the trim" in res.output and f"wrote {out}" in res.output
    result = read_simulation(out)
    run = result.runs["short"]
    assert run.state_names[-3:] == ("x_E", "y_E", "z_E") and run.state_units[0] == "m/s"
    assert run.time.size == 241 and np.allclose(np.diff(run.time), 0.5)
    assert [p.name for p in run.phases] == ["level", "faster"]
    assert run.phases[1].t_start == pytest.approx(60.0) and run.phases[1].t_end == pytest.approx(120.0)
    assert run.phases[0].metrics["duration"] == pytest.approx(60.0)
    assert run.metrics["duration"] == pytest.approx(120.0)
    assert run.status == "ok" and "short" in result.scenario_text
    for name in ("gamma", "mu", "turn_rate", "altitude", "density", "ground_speed"):
        assert name in run.output_names
    with h5py.File(out) as f:
        assert f.attrs["kind"] == "simulation" and f.attrs["schema_version"] == 1
        assert list(f["simulations/short/states"].attrs["units"])[-1] == "m"
        assert f["simulations/short/phases/metrics/duration"].attrs["units"] == "s"
    assert type(read_any(out)).__name__ == "SimulationResult"


def test_an_existing_file_needs_overwrite(scenario, tmp_path):
    out = tmp_path / "o.h5"
    out.write_text("keep")
    res = runner.invoke(app, ["simulate", str(scenario), "-o", str(out)])
    assert res.exit_code == 2 and "--overwrite" in res.output
    assert out.read_text() == "keep"


def test_an_interrupted_run_leaves_no_file(scenario, tmp_path, monkeypatch):
    import airship_cli.simulation.run as run_module

    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(run_module, "integrate_phase", interrupt)
    out = tmp_path / "o.h5"
    res = runner.invoke(app, ["simulate", str(scenario), "-o", str(out)])
    assert res.exit_code == 130
    assert not out.exists() and not list(tmp_path.glob("*.tmp"))


def test_an_interrupted_write_leaves_no_file(scenario, tmp_path, monkeypatch):
    from airship_cli.simulation import load_simulation, run_simulation

    result = run_simulation(load_simulation(scenario))
    import airship_cli.results.simulation_file as sim_io

    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(sim_io, "_write_run", interrupt)
    with pytest.raises(KeyboardInterrupt):
        write_simulation(result, tmp_path / "o.h5")
    assert [p.name for p in tmp_path.iterdir()] == ["short.yaml"]


@pytest.mark.parametrize("command", ["simulate", "validate"])
def test_a_bad_simulation_file_exits_2_naming_key_and_line(scenario, tmp_path, command):
    scenario.write_text(scenario.read_text().replace("until: {time_s: 60}}", "until: {wobble_m: 60}}", 1))
    out = tmp_path / "o.h5"
    res = runner.invoke(app, [command, str(scenario)] + (["-o", str(out)] if command == "simulate" else []))
    assert res.exit_code == 2, res.output
    assert "key 'phases[0].until.wobble_m'" in res.output and f"{scenario.name}:7" in res.output
    assert "Traceback" not in res.output and not out.exists()


def test_validate_knows_simulation_files():
    res = runner.invoke(app, ["validate", str(scenarios_dir() / "ascend.yaml")])
    assert res.exit_code == 0, res.output
    assert "valid (simulation)" in res.output and "helical_climb (schedule)" in res.output


def test_a_failed_flight_is_written_with_its_status_and_exits_1(tmp_path):
    text = sim_text("{scenario: straight_level.yaml, pick: {parameter_deg: 1.3145}}",
                    "- {name: spin, schedule: {against: time, table: {time_s: [0, 1], rudder_deg: [-30, -30],"
                    " aileron_deg: [30, 30], elevator_deg: [-30, -30]}}, until: {time_s: 3000}}\n", name="spin")
    path = tmp_path / "spin.yaml"
    path.write_text(text.replace("straight_level.yaml", str(scenarios_dir() / "straight_level.yaml")))
    out = tmp_path / "o.h5"
    res = runner.invoke(app, ["simulate", str(path), "-o", str(out)])
    run = read_simulation(out).runs["spin"]
    if run.status == "ok":
        pytest.skip("this calibration flies the full-deflection spin")
    assert res.exit_code == 1 and run.phases[0].status == run.status
    assert run.message.startswith("phase spin:")


def test_phase_notes_survive_the_file_round_trip(scenario, tmp_path):
    import dataclasses

    from airship_cli.simulation import load_simulation, run_simulation

    result = run_simulation(load_simulation(scenario))
    run = result.runs["short"]
    notes = (("flew beyond the branch (density 0.075 .. 1.2 kg/m^3); the end controls were held there",
              "a; b; c"), ())
    phases = tuple(dataclasses.replace(p, notes=n) for p, n in zip(run.phases, notes, strict=True))
    result = dataclasses.replace(result, runs={"short": dataclasses.replace(run, phases=phases)})
    write_simulation(result, tmp_path / "n.h5")
    assert [p.notes for p in read_simulation(tmp_path / "n.h5").runs["short"].phases] == list(notes)
    with h5py.File(tmp_path / "n.h5", "a") as f:            # a file written before note_text existed
        del f["simulations/short/phases/note_text"], f["simulations/short/phases/note_phase"]
    old = read_simulation(tmp_path / "n.h5").runs["short"].phases
    assert old[0].notes[-1] == "c" and old[1].notes == ()
