"""`airship continue` of a scenario with cycles: the cycles' summary line and /cycles in the file."""

from __future__ import annotations

from pathlib import Path

import h5py
from typer.testing import CliRunner

from airship_cli.cli.app import _register_commands, app

_register_commands()
ROOT = Path(__file__).resolve().parents[2]
runner = CliRunner()


def test_continue_prints_the_cycles_line_and_writes_them(tmp_path):
    out = tmp_path / "nf.h5"
    res = runner.invoke(app, ["continue", str(ROOT / "scenarios/cycles/hopf_normal_form.yaml"), "-o", str(out)])
    assert res.exit_code == 0, res.output
    line = next(x for x in res.output.splitlines() if x.startswith("cycles circles"))
    assert "from main:H1" in line and "13 cycles" in line and "13 stable" in line
    assert "period 2.0944 to 2.0944 time units" in line and "stop: parameter_max" in " ".join(res.output.split())
    with h5py.File(out, "r") as f:
        assert f["cycles/circles/profiles"].shape == (13, 20 * 4 + 1, 2)
        assert f["cycles/circles"].attrs["source"] == "main:H1"


def test_continue_from_a_flight_at_other_controls_exits_2_naming_the_key(tmp_path):
    import shutil

    shutil.copy(ROOT / "scenarios/cycles/straight_level_flight.h5", tmp_path)
    text = (ROOT / "scenarios/cycles/straight_level_from_flight.yaml").read_text()
    (tmp_path / "s.yaml").write_text(text.replace("controls: {tilt_deg: 0.0}", "controls: {tilt_deg: 2.0}"))
    out = tmp_path / "r.h5"
    res = runner.invoke(app, ["continue", str(tmp_path / "s.yaml"), "-o", str(out)])
    assert res.exit_code == 2, res.output
    text = " ".join(res.output.split())
    assert "cycles[0].from_flight" in text and "tilt" in text and "Traceback" not in text
    assert not out.exists()
