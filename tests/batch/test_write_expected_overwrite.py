"""`airship batch --write-expected FILE` never replaces an existing FILE without --overwrite; the
refusal comes before the batch runs, and the file is written atomically."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from airship_cli.batch.expected import load_expected, write_expected
from airship_cli.cli.app import _register_commands, app
from airship_cli.errors import OutputExistsError
from tests.batch.conftest import write_sweep

_register_commands()
runner = CliRunner()


def invoke(*args: str):
    return runner.invoke(app, ["batch", *args])


def test_write_expected_refuses_an_existing_file_without_overwrite_before_running(tmp_path, scheduler):
    sweep = write_sweep(tmp_path, "model.parameters.sigma: [10, 12]")
    expected = tmp_path / "expected.yaml"
    expected.write_text("keep\n")
    res = invoke(str(sweep), "-o", str(tmp_path / "out"), "--scheduler", scheduler, "-q",
                 "--write-expected", str(expected))
    assert res.exit_code == 2, res.output
    assert str(expected) in res.output and "--overwrite" in res.output
    assert expected.read_text() == "keep\n"
    assert not (tmp_path / "out").exists()  # told before the batch ran


def test_write_expected_replaces_an_existing_file_with_overwrite(tmp_path, scheduler):
    sweep = write_sweep(tmp_path, "model.parameters.sigma: [10, 12]")
    expected = tmp_path / "expected.yaml"
    expected.write_text("keep\n")
    res = invoke(str(sweep), "-o", str(tmp_path / "out"), "--scheduler", scheduler, "-q",
                 "--write-expected", str(expected), "--overwrite")
    assert res.exit_code == 0, res.output
    assert sorted(load_expected(expected)) == ["lorenz_sweep__sigma=10", "lorenz_sweep__sigma=12"]
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(".expected")) == []


def test_write_expected_into_a_missing_folder_is_refused_before_running(tmp_path):
    sweep = write_sweep(tmp_path, "model.parameters.sigma: [10]")
    res = invoke(str(sweep), "-o", str(tmp_path / "out"), "--write-expected", str(tmp_path / "no" / "e.yaml"))
    assert res.exit_code == 2 and "does not exist" in res.output, res.output
    assert not (tmp_path / "out").exists()


def test_the_library_writer_refuses_an_existing_file_unless_asked(tmp_path):
    path = tmp_path / "e.yaml"
    path.write_text("keep\n")
    with pytest.raises(OutputExistsError):
        write_expected({}, path)
    assert path.read_text() == "keep\n"
    write_expected({}, path, overwrite=True)
    assert load_expected(path) == {}
