"""`airship batch` end to end through the CLI: tables, exit codes 0/1/2, the expected-results check."""

from __future__ import annotations

from typer.testing import CliRunner

from airship_cli.cli.app import _register_commands, app
from tests.batch.conftest import write_sweep

_register_commands()
runner = CliRunner()


def invoke(*args: str):
    return runner.invoke(app, ["batch", *args])


def test_a_sweep_prints_the_summary_and_resumes(tmp_path, scheduler):
    sweep = write_sweep(tmp_path, "model.parameters.sigma: [10, 12]")
    out = tmp_path / "out"
    res = invoke(str(sweep), "-o", str(out), "--scheduler", scheduler)
    assert res.exit_code == 0, res.output
    assert "lorenz_sweep__sigma=12" in res.output and "H 24.7368" in res.output and "2 ok" in res.output
    assert (out / "summary.h5").is_file() and (out / "lorenz_sweep__sigma=10.h5").is_file()
    again = invoke(str(sweep), "-o", str(out), "--scheduler", scheduler, "-q")
    assert again.exit_code == 0 and "2 cached" in again.output and "nothing to run" in again.output


def test_a_failed_task_gives_exit_code_1_and_the_error(tmp_path, scheduler):
    sweep = write_sweep(tmp_path, "model.parameters.sigma: [10, -1]")
    res = invoke(str(sweep), "-o", str(tmp_path / "out"), "--scheduler", scheduler)
    assert res.exit_code == 1, res.output
    assert "1 ok, 1 failed" in res.output and "boom: negative sigma" in res.output


def test_a_bad_sweep_gives_exit_code_2_naming_file_key_and_line(tmp_path):
    sweep = write_sweep(tmp_path, "model.parameters.sigma: [10]\ncontinuation.sweep_speed: [1]")
    res = invoke(str(sweep), "-o", str(tmp_path / "out"))
    assert res.exit_code == 2
    assert f"{sweep}:4" in res.output and "vary.continuation.sweep_speed" in res.output
    assert not (tmp_path / "out").exists()  # nothing submitted, nothing written
    both = invoke(str(sweep), "--workers", "2", "--scheduler", "tcp://127.0.0.1:1")
    assert both.exit_code == 2


def test_check_and_write_expected(tmp_path, scheduler):
    sweep = write_sweep(tmp_path, "model.parameters.sigma: [10, 12]")
    expected = tmp_path / "expected.yaml"
    common = [str(sweep), "-o", str(tmp_path / "out"), "--scheduler", scheduler, "-q"]
    assert invoke(*common, "--write-expected", str(expected)).exit_code == 0
    ok = invoke(*common, "--check", str(expected))
    assert ok.exit_code == 0 and "2 match, 0 differ" in ok.output
    expected.write_text(expected.read_text().replace("lorenz_sweep__sigma=12:", "renamed:"))
    bad = invoke(*common, "--check", str(expected))
    assert bad.exit_code == 1 and "lorenz_sweep__sigma=12: no entry" in bad.output


def test_a_missing_check_file_is_refused_before_any_task_runs(tmp_path):
    """New-user trial 6: `--check nope.yaml` ran every task and only then said the file was not found."""
    sweep = write_sweep(tmp_path, "model.parameters.sigma: [10, 12]")
    missing = tmp_path / "nope.yaml"
    res = invoke(str(sweep), "-o", str(tmp_path / "out"), "--check", str(missing))
    assert res.exit_code == 2, res.output
    assert "expected-results file not found" in res.output and str(missing) in res.output.replace("\n", "")
    assert not (tmp_path / "out").exists()   # nothing ran, nothing written
