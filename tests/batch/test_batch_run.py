"""Batches on Dask: a sweep on a LocalCluster, a task that raises, a resumed run, an interrupted run."""

from __future__ import annotations

import math
import re

import h5py
import numpy as np
import pytest

from airship_cli.batch import CACHED, FAILED, NOT_RUN, OK, plan_batch, read_summary, run_batch
from airship_cli.batch.digest import digest
from airship_cli.batch.fingerprint import ATTRIBUTE, fingerprint
from airship_cli.resources import scenarios_dir
from airship_cli.results import read_result
from tests.batch.conftest import hopf_rho, level_turn_sweep, write_sweep
from tests.maneuver.synthetic import synthetic_result

SIGMAS = "model.parameters.sigma: [10, 12, 14]"


def statuses(report) -> list[str]:
    return [o.status for o in report.outcomes]


def hopf_of(path) -> float:
    (point,) = [p for p in read_result(path).branches["main"].special_points if p.kind == "H"]
    return point.parameter


def test_sweep_on_a_local_process_cluster_locates_every_hopf(tmp_path):
    plan = plan_batch([write_sweep(tmp_path, SIGMAS, function="airship_cli.examples.models:lorenz")])
    report = run_batch(plan, tmp_path / "out", workers=2)
    assert statuses(report) == [OK] * 3 and report.cluster == "local cluster of 2 workers"
    for sigma in (10, 12, 14):
        assert hopf_of(tmp_path / "out" / f"lorenz_sweep__sigma={sigma}.h5") == pytest.approx(hopf_rho(sigma),
                                                                                             abs=1e-6)
    summary = read_summary(tmp_path / "out" / "summary.h5")
    assert list(summary.tasks["name"]) == [t.name for t in plan.tasks]
    assert summary.tasks["sweep_values"][:, 0].tolist() == [10, 12, 14]
    assert list(summary.special_points["kind"]) == ["H"] * 3
    assert summary.special_points["task"].tolist() == [0, 1, 2]
    assert summary.units["tasks/elapsed_s"] == "s" and summary.attrs["n_ok"] == 3


def test_a_task_that_raises_is_reported_and_the_others_finish(tmp_path, scheduler):
    plan = plan_batch([write_sweep(tmp_path, "model.parameters.sigma: [10, -1, 12]")])
    report = run_batch(plan, tmp_path / "out", scheduler=scheduler)
    assert statuses(report) == [OK, FAILED, OK]
    failed = report.outcomes[1]
    # the user's exception, named with the model function and where it was evaluated
    assert "'boom.py:lorenz_or_boom' raised RuntimeError: boom: negative sigma" in failed.error
    assert failed.error_type == "ModelFunctionError"
    assert not (tmp_path / "out" / f"{failed.name}.h5").exists()
    summary = read_summary(report.summary_path)
    assert summary.attrs["n_failed"] == 1 and "boom" in summary.tasks["error"][1]
    assert summary.tasks["file"][1] == "" and math.isnan(summary.envelope["max_turn_rate"][1])


def test_a_resumed_run_skips_complete_results_and_redoes_the_rest(tmp_path, scheduler):
    plan = plan_batch([write_sweep(tmp_path, SIGMAS)])
    out = tmp_path / "out"
    first = run_batch(plan, out, scheduler=scheduler)
    assert statuses(first) == [OK] * 3
    again = run_batch(plan, out, scheduler=scheduler)
    assert statuses(again) == [CACHED] * 3 and again.cluster == ""  # nothing left to run: no cluster
    assert len(again.digests) == 3
    files = [out / f"{t.name}.h5" for t in plan.tasks]
    files[1].unlink()
    files[2].write_bytes(b"not an HDF5 file")  # a foreign file is not a complete result
    resumed = run_batch(plan, out, scheduler=scheduler)
    assert statuses(resumed) == [CACHED, OK, OK]
    assert hopf_of(files[2]) == pytest.approx(hopf_rho(14), abs=1e-6)
    edited = plan_batch([write_sweep(tmp_path, "model.parameters.sigma: [10]\ncontinuation.max_points: [300]")])
    assert statuses(run_batch(edited, out, scheduler=scheduler)) == [OK]  # a new task name: run
    rerun = run_batch(plan, out, scheduler=scheduler, rerun=True)
    assert statuses(rerun) == [OK] * 3


def test_a_stale_result_of_another_scenario_text_is_run_again(tmp_path, scheduler):
    out = tmp_path / "out"
    run_batch(plan_batch([write_sweep(tmp_path, "model.parameters.sigma: [10]")]), out, scheduler=scheduler)
    (tmp_path / "lorenz_base.yaml").write_text((tmp_path / "lorenz_base.yaml").read_text()
                                               .replace("max_points: 400", "max_points: 350"))
    sweep = tmp_path / "sweep.yaml"
    assert statuses(run_batch(plan_batch([sweep]), out, scheduler=scheduler)) == [OK]


def test_an_interrupt_keeps_finished_files_and_leaves_no_partial_one(tmp_path, scheduler):
    plan = plan_batch([write_sweep(tmp_path, SIGMAS)])
    out = tmp_path / "out"

    def interrupt(outcome, done, total):
        raise KeyboardInterrupt

    report = run_batch(plan, out, scheduler=scheduler, notify=interrupt)
    assert report.interrupted and statuses(report).count(OK) == 1 and statuses(report).count(NOT_RUN) == 2
    assert sorted(p.name for p in out.iterdir() if p.suffix != ".h5") == []  # no temporary files
    assert read_summary(out / "summary.h5").attrs["interrupted"]
    assert sorted(statuses(run_batch(plan, out, scheduler=scheduler))) == [CACHED, OK, OK]


def test_turn_envelope_of_a_synthetic_branch():
    # synthetic branch: stable for parameter <= 0.5, feasible for <= 0.9; turn rate 1e-2 (1 + parameter)
    env = digest(synthetic_result()).envelope
    assert env["max_turn_rate"].value == pytest.approx(1.5e-2) and env["max_turn_rate"].parameter == 0.5
    assert env["min_turn_radius"].value == pytest.approx(1 / 1.5e-2)
    assert env["max_turn_rate_feasible"].value == pytest.approx(1.9e-2)
    assert env["min_turn_radius_feasible"].parameter == pytest.approx(0.9)


def test_a_beta_sweep_writes_the_turn_envelope_with_units(tmp_path, scheduler):
    report = run_batch(plan_batch([level_turn_sweep(tmp_path, "[-25, -5]")]), tmp_path / "out",
                       scheduler=scheduler)
    assert statuses(report) == [OK, OK]
    with h5py.File(report.summary_path) as f:
        env = f["envelope"]
        assert env["max_turn_rate"].attrs["units"] == "rad/s" and env["min_turn_radius"].attrs["units"] == "m"
        assert env["max_turn_rate_parameter"].attrs["units"] == "rad" and env["max_turn_rate"].shape == (2,)
        values = f["tasks/sweep_values"]
        assert values[:, 0] == pytest.approx(np.radians([-25, -5]))
        assert list(values.attrs["units"]) == ["rad"] and list(values.attrs["names"]) == ["constraints.beta_deg"]
        assert list(f["tasks/sweep_values_as_written"].attrs["units"]) == ["deg"]
        rate, feasible = env["max_turn_rate"][()], env["max_turn_rate_feasible"][()]
        assert np.all(np.isnan(rate) | (rate <= feasible + 1e-15))  # stable feasible ⊂ feasible


def test_a_simulation_scenario_is_a_task_too(tmp_path, scheduler):
    from airship_cli.resources import scenarios_dir
    from airship_cli.results.hdf5_sim import read_simulation

    plan = plan_batch([scenarios_dir() / "level_to_turn.yaml"])
    assert [t.kind for t in plan.tasks] == ["simulation"]
    report = run_batch(plan, tmp_path, scheduler=scheduler)
    assert statuses(report) == [OK]
    flown = read_simulation(tmp_path / "level_to_turn.h5")
    assert [p.name for p in next(iter(flown.runs.values())).phases] == ["level", "turn"]
    summary = read_summary(report.summary_path)
    assert summary.tasks["kind"][0] == "simulation" and summary.tasks["note"][0].startswith("flight ")
    assert summary.tasks["n_points"][0] == -1  # the continuation columns do not apply


def _level_turn_with_own_vehicle(folder):
    from airship_cli.resources import REPO_DIR

    vehicle = folder / "vehicle.yaml"
    vehicle.write_text((REPO_DIR / "vehicles" / "stratospheric_gertler.yaml").read_text())
    text = (scenarios_dir() / "level_turn.yaml").read_text().replace("vehicle: stratospheric_gertler",
                                                                      "vehicle: vehicle.yaml")
    text = text.replace("max_points: 400", "max_points: 30")
    scenario = folder / "turn.yaml"
    scenario.write_text(text)
    return scenario, vehicle


def test_a_result_made_with_another_vehicle_file_is_run_again(tmp_path, scheduler):
    scenario, vehicle = _level_turn_with_own_vehicle(tmp_path)
    out = tmp_path / "out"
    assert statuses(run_batch(plan_batch([scenario]), out, scheduler=scheduler)) == [OK]
    assert statuses(run_batch(plan_batch([scenario]), out, scheduler=scheduler)) == [CACHED]
    vehicle.write_text(re.sub(r"pendulum_arm_m: [0-9.]+", "pendulum_arm_m: 10.0", vehicle.read_text()))
    assert statuses(run_batch(plan_batch([scenario]), out, scheduler=scheduler)) == [OK]  # same text, new vehicle
    assert statuses(run_batch(plan_batch([scenario]), out, scheduler=scheduler)) == [CACHED]


def test_a_result_without_a_fingerprint_is_not_trusted(tmp_path, scheduler):
    plan = plan_batch([write_sweep(tmp_path, "model.parameters.sigma: [10]")])
    out = tmp_path / "out"
    run_batch(plan, out, scheduler=scheduler)
    with h5py.File(out / f"{plan.tasks[0].name}.h5", "r+") as f:   # as written by an older version
        del f.attrs[ATTRIBUTE]
    assert statuses(run_batch(plan, out, scheduler=scheduler)) == [OK]


def test_the_fingerprint_of_a_simulation_covers_the_scenarios_and_vehicle_it_flies(tmp_path):
    from airship_cli.batch.tasks import kinds
    from airship_cli.simulation import load_simulation

    scenario, vehicle = _level_turn_with_own_vehicle(tmp_path)
    sim_file = tmp_path / "sim.yaml"
    sim_file.write_text("kind: simulation\nname: s\ninitial:\n"
                        "  trim: {scenario: turn.yaml, pick: {parameter_deg: 18.0}}\n"
                        "phases:\n  - {name: hold, hold: {}, until: {time_s: 10}}\n")
    kind = kinds()["simulation"]

    def fp():
        return fingerprint(sim_file.read_text(), kind.inputs(load_simulation(sim_file)))

    first = fp()
    assert fp() == first
    scenario.write_text(scenario.read_text().replace("max_points: 30", "max_points: 31"))
    second = fp()
    vehicle.write_text(re.sub(r"pendulum_arm_m: [0-9.]+", "pendulum_arm_m: 10.0", vehicle.read_text()))
    assert len({first, second, fp()}) == 3


def test_editing_the_python_file_of_a_generic_model_changes_the_fingerprint(tmp_path):
    sweep = write_sweep(tmp_path, "model.parameters.sigma: [10]")
    first = plan_batch([sweep]).tasks[0].inputs
    (tmp_path / "boom.py").write_text((tmp_path / "boom.py").read_text() + "\n# edited\n")
    assert first and plan_batch([sweep]).tasks[0].inputs != first


def test_a_process_reuses_a_loaded_scenario_only_while_its_vehicle_file_is_unchanged(tmp_path):
    # long-lived workers keep referenced scenarios in memory: a vehicle edit must reach the next flight
    from airship_cli.simulation.trims import cached_scenario

    scenario, vehicle = _level_turn_with_own_vehicle(tmp_path)
    first = cached_scenario(scenario)
    assert cached_scenario(scenario) is first
    vehicle.write_text(re.sub(r"pendulum_arm_m: [0-9.]+", "pendulum_arm_m: 10.0", vehicle.read_text()))
    again = cached_scenario(scenario)
    assert again is not first and again.system.vehicle.value("mass.pendulum_arm_m") == 10.0
