"""`airship plot` never replaces an existing image without --overwrite, and writes each image
atomically (a failed write leaves neither a partial image nor a temporary file)."""

from __future__ import annotations

import os

import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from typer.testing import CliRunner

from airship_cli.cli.app import _register_commands, app
from airship_cli.errors import OutputExistsError
from airship_cli.plotting import save_figure
from airship_cli.results.hdf5 import write_result
from tests.plotting import synthetic as syn


@pytest.fixture(scope="module")
def result(tmp_path_factory):
    path = tmp_path_factory.mktemp("results") / "turn.h5"
    write_result(syn.continuation([syn.airship_branch()], "turn"), path)
    return path


@pytest.fixture(scope="module")
def runner():
    _register_commands()
    return CliRunner()


def plot(runner, *args):
    return runner.invoke(app, ["plot", *map(str, args)])


def test_plotting_again_into_the_same_folder_refuses_to_overwrite_without_the_flag(result, runner, tmp_path):
    figs = tmp_path / "figs"
    assert plot(runner, result, "-o", figs).exit_code == 0
    images = sorted(figs.iterdir())
    assert [p.name for p in images] == ["turn_controls.png", "turn_performance.png", "turn_states.png"]
    for p in images:
        p.write_bytes(b"keep")
    again = plot(runner, result, "-o", figs)
    assert again.exit_code == 2, again.output
    assert "exists" in again.output and "--overwrite" in again.output
    assert all(p.read_bytes() == b"keep" for p in images)  # not one of them replaced
    forced = plot(runner, result, "-o", figs, "--overwrite")
    assert forced.exit_code == 0, forced.output
    assert all(p.read_bytes()[:4] == b"\x89PNG" for p in images)
    assert sorted(figs.iterdir()) == images  # no temporary file left


@pytest.mark.parametrize("args", [("--figure", "states"), ("--y", "V")])
def test_a_single_existing_image_is_not_overwritten_without_the_flag(result, runner, tmp_path, args):
    target = tmp_path / "one.svg"
    target.write_text("keep")
    res = plot(runner, result, *args, "-o", target)
    assert res.exit_code == 2 and "--overwrite" in res.output, res.output
    assert target.read_text() == "keep"
    assert plot(runner, result, *args, "-o", target, "--overwrite").exit_code == 0
    assert target.read_text().lstrip().startswith("<?xml")


def test_a_failed_image_write_leaves_no_partial_file_and_is_no_traceback(result, runner, tmp_path, monkeypatch):
    figs = tmp_path / "figs"
    figs.mkdir()
    (figs / "turn_states.png").write_bytes(b"old")
    written = []

    def failing_savefig(self, fname, **kwargs):
        written.append((str(fname), kwargs.get("format")))
        with open(fname, "wb") as out:
            out.write(b"partial")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(Figure, "savefig", failing_savefig)
    res = plot(runner, result, "-o", figs, "--overwrite")
    assert res.exit_code == 1, res.output
    assert "cannot write" in res.output and "No space left on device" in res.output
    assert "Traceback" not in res.output and "internal error" not in res.output
    assert os.listdir(figs) == ["turn_states.png"] and (figs / "turn_states.png").read_bytes() == b"old"
    name, fmt = written[0]
    assert name != str(figs / "turn_states.png") and name.endswith(".tmp") and fmt == "png"


def test_save_figure_can_refuse_an_existing_file(tmp_path):
    fig = Figure()
    FigureCanvasAgg(fig)
    fig.add_subplot().plot([0, 1], [1, 0])
    path = save_figure(fig, tmp_path / "f.pdf")
    first = path.read_bytes()
    with pytest.raises(OutputExistsError):
        save_figure(fig, path, overwrite=False)
    assert save_figure(fig, path).read_bytes() == first  # the library's default replaces, reproducibly


def test_a_read_only_output_folder_is_exit_2_before_anything_is_written(result, runner, tmp_path, monkeypatch):
    import airship_cli.cli.plot_cmd as plot_cmd

    figs = tmp_path / "ro"
    figs.mkdir()
    # a read-only mount (root may write anywhere else, so the check is what is tested here)
    real_access = os.access
    monkeypatch.setattr(plot_cmd.os, "access", lambda path, mode: real_access(path, mode) and not (
        mode & os.W_OK and os.fspath(path) == os.fspath(figs)))
    res = plot(runner, result, "-o", figs)
    assert res.exit_code == 2 and "not writable" in res.output and str(figs) in res.output, res.output
    assert os.listdir(figs) == []


@pytest.mark.parametrize("args, name", [(("--figure", "states"), "turn_states.png"),
                                        (("--y", "V"), "turn_V_vs_parameter.png")])
def test_a_trailing_slash_on_minus_o_makes_the_folder_and_writes_into_it(result, runner, tmp_path, args, name):
    target = tmp_path / "new" / "figs"          # neither folder exists yet
    res = plot(runner, result, "-o", f"{target}/", *args)
    assert res.exit_code == 0, res.output
    assert sorted(p.name for p in target.iterdir()) == [name]
    assert not (tmp_path / "new" / "figs.png").exists()
    # without the slash, -o names the file (the suffix from --format)
    res = plot(runner, result, "-o", tmp_path / "one", *args)
    assert res.exit_code == 0 and (tmp_path / "one.png").is_file()
