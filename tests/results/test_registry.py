"""Results are a sink (issue 13): one run header for every run's file, one reader registry keyed by the
file's kind, and ``results/`` loads no producer (maneuver, simulation, batch, calibration)."""

from __future__ import annotations

import subprocess
import sys

import h5py
import numpy as np
import pytest

from airship_cli.errors import ResultFileError
from airship_cli.results import read_any, read_result, write_result
from airship_cli.results.h5io import read_run_header, strings, write_column, write_tool_attrs
from airship_cli.results.records import BatchSummary, RunHeader, SimulationResult
from airship_cli.results.registry import READERS
from airship_cli.results.simulation_file import write_simulation
from tests.plotting import synthetic as syn

HEADER = dict(scenario_name="turn", scenario_text="name: turn\n", vehicle_text="mass_kg: 1\n",
              tool_version="9.9", created_utc="2001-02-03T04:05:06+00:00", warnings=("w1", "w2"),
              elapsed_s=1.25, complete=False, incomplete_reason="interrupted")


def _summary_file(path, kind="batch"):
    """A minimal batch summary: the tool attributes and one column in each group."""
    with h5py.File(path, "w") as f:
        write_tool_attrs(f, kind, 1, "9.9", "2001-02-03T04:05:06+00:00")
        for group in ("tasks", "special_points", "designed_points", "envelope"):
            write_column(f.create_group(group), "task", [0, 1], "1", dtype=np.int64)
        f["tasks"].create_dataset("name", data=strings(["a", "b"]))
    return path


def test_continuation_and_simulation_files_share_one_run_header(tmp_path):
    cont = syn.continuation([syn.airship_branch()], "turn")
    cont = type(cont)(**{**HEADER, "branches": cont.branches})
    sim = SimulationResult(**HEADER, runs={"run": syn.helix_run()})
    write_result(cont, tmp_path / "c.h5")
    write_simulation(sim, tmp_path / "s.h5")
    with h5py.File(tmp_path / "c.h5") as fc, h5py.File(tmp_path / "s.h5") as fs:
        assert read_run_header(fc) == read_run_header(fs) == HEADER
        shared = set(fc.attrs) - {"kind"}
        assert shared == set(fs.attrs) - {"kind"}
        assert (fc.attrs["kind"], fs.attrs["kind"]) == ("continuation", "simulation")
    for back in (read_any(tmp_path / "c.h5"), read_any(tmp_path / "s.h5")):
        assert isinstance(back, RunHeader)
        assert {key: getattr(back, key) for key in HEADER} == HEADER


def test_read_any_dispatches_on_the_files_kind(tmp_path):
    write_result(syn.continuation([syn.generic_branch()], "lorenz"), tmp_path / "c.h5")
    write_simulation(syn.simulation([syn.helix_run()]), tmp_path / "s.h5")
    summary = read_any(_summary_file(tmp_path / "summary.h5"))
    assert isinstance(summary, BatchSummary)
    assert summary.attrs["kind"] == "batch" and list(summary.tasks["name"]) == ["a", "b"]
    assert summary.units["envelope/task"] == "1"
    assert read_any(tmp_path / "c.h5").branches["main"].state_names == ("x", "y", "z")
    assert read_any(tmp_path / "s.h5").runs["run"].states.shape == (301, 12)
    assert read_result(tmp_path / "s.h5", kind=None).runs["run"].time[-1] == 600.0
    assert set(READERS) == {"continuation", "simulation", "batch"}


def test_an_unknown_kind_is_a_result_file_error_naming_the_file_and_the_kinds(tmp_path):
    path = _summary_file(tmp_path / "spectrum.h5", kind="spectrum")
    with pytest.raises(ResultFileError) as exc:
        read_any(path)
    assert exc.value.source == str(path) and exc.value.exit_code == 2
    assert exc.value.message == "unknown result kind 'spectrum' (readable kinds: continuation, simulation, batch)"


def test_read_result_of_another_kind_says_which_kind_it_found(tmp_path):
    write_simulation(syn.simulation([syn.helix_run()]), tmp_path / "s.h5")
    with pytest.raises(ResultFileError, match="expected a continuation result, found a simulation result"):
        read_result(tmp_path / "s.h5")


def test_reading_and_writing_results_loads_no_producer(tmp_path):
    """results/ is a sink at run time too: its writers, and reading every kind of file, load no maneuver,
    simulation, batch or calibration module; nor, for a file without cycles, the engine's periodic
    orbits (collocation, scipy.interpolate: ~0.7 s of `airship continue`)."""
    paths = (str(tmp_path / "c.h5"), str(tmp_path / "s.h5"))
    write_result(syn.continuation([syn.airship_branch()], "turn"), paths[0])
    write_simulation(syn.simulation([syn.helix_run()]), paths[1])
    code = ("import sys; from airship_cli.results import read_any, write_result; "
            "from airship_cli.results.simulation_file import write_simulation; "
            f"[read_any(p) for p in {paths!r}]; write_result.__name__; "
            "print(sorted(m for m in sys.modules if m.startswith('airship_cli.') or m == 'scipy.interpolate'))")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True)
    loaded = set(eval(run.stdout))
    layers = {m.split(".")[1] for m in loaded if m.startswith("airship_cli.")}
    assert "results" in layers
    assert not layers & {"maneuver", "simulation", "batch", "calibration", "plotting", "cli", "api"}, layers
    assert not loaded & {"airship_cli.continuation.periodic", "airship_cli.results.cycles", "scipy.interpolate"}


def test_a_batch_summary_without_a_group_is_a_result_file_error_not_a_traceback(tmp_path):
    path = _summary_file(tmp_path / "summary.h5")
    with h5py.File(path, "r+") as f:
        del f["envelope"]
    with pytest.raises(ResultFileError) as exc:
        read_any(path)
    assert exc.value.source == str(path)
    assert exc.value.message == "incomplete result file: missing the /envelope group"
