"""Acceptance test of issue 13 "special-point kinds as data": a kind added from outside the library.

The toy kind XV ("a state crosses a value") is one detector and one row of the table of kinds,
defined here with no library edit. On the Lorenz system's nontrivial branch x = y = √(β(ρ − 1)),
z = ρ − 1, so x crosses 3 at ρ = 1 + 9/β = 4.375 (β = 8/3), where dx/dρ = β/(2x) = 4/9. The point
is detected and located there, written to HDF5 and read back with its own field, shown in the CLI
table, counted in a batch summary and drawn on the bifurcation diagram; a scenario's ``detect:``
may name it, and an unknown kind is an input error (exit 2) listing the valid ones.
"""

from __future__ import annotations

import math
import textwrap
from dataclasses import dataclass

import h5py
import pytest
from rich.console import Console
from typer.testing import CliRunner

from airship_cli import api
from airship_cli.batch import plan_batch, run_batch
from airship_cli.cli.app import _register_commands, app
from airship_cli.cli.display import special_points_table
from airship_cli.continuation import Detector, Field, Kind, register_kind
from airship_cli.continuation.kinds import unregister_kind
from airship_cli.plotting import default_figures

BETA = 8.0 / 3.0
LEVEL = 3.0
RHO_CROSSING = 1.0 + LEVEL ** 2 / BETA        # 4.375
SLOPE = BETA / (2.0 * LEVEL)                  # dx/dρ there: 4/9
MARKER, COLOR, LEGEND = "8", "#17becf", "x crosses 3 (XV)"

SCENARIO = textwrap.dedent("""\
    name: lorenz_xv
    model:
      function: airship_cli.examples.models:lorenz
      states: [x, y, z]
      parameters: {{sigma: 10.0, rho: 2.0, beta: 2.6666666666666667}}
      batched: true
    continuation:
      parameter: rho
      start: 2.0
      range: [1.5, 8.0]
      direction: up
      step: {{initial: 0.05, min: 1.0e-6, max: 0.5}}
      max_points: 200
      detect: [{detect}]
    start:
      states: {{x: 1.632993161855452, y: 1.632993161855452, z: 1.0}}
    """)

_register_commands()
runner = CliRunner()


@dataclass(frozen=True, eq=False)
class StateCrossing(Detector):
    """A state ``index`` crosses ``level``; the located point records the slope dx/dλ there."""

    index: int
    level: float
    kind: str = "XV"
    name: str = "XV"

    def test(self, X, J, t) -> float:
        return float(X[self.index]) - self.level

    def record(self, located, cand, loc) -> dict[str, float]:
        return {"slope": float(located.t[self.index] / located.t[-1])}


def _detector(problem) -> StateCrossing:
    return StateCrossing(index=problem.unknown_names.index("x"), level=LEVEL)


@pytest.fixture
def toy_kind():
    row = register_kind(Kind("XV", "state crossing", marker=MARKER, color=COLOR, legend=LEGEND,
                             records=(Field("slope", "1", "dx/dλ at the crossing", "dx/dρ"),),
                             selectable=True, counted=True, detector=_detector))
    yield row
    unregister_kind("XV")


def _scenario_file(tmp_path, detect: str):
    path = tmp_path / "lorenz_xv.yaml"
    path.write_text(SCENARIO.format(detect=detect))
    return path


def _xv(branch):
    [point] = [p for p in branch.special_points if p.kind == "XV"]
    return point


def test_a_kind_added_from_outside_is_detected_located_written_shown_and_drawn(toy_kind, tmp_path):
    result = api.run_continuation(api.load_scenario(_scenario_file(tmp_path, "LP, H, BP, XV")))
    branch = result.branches["main"]
    point = _xv(branch)
    assert point.converged
    assert point.parameter == pytest.approx(RHO_CROSSING, abs=1e-9)                  # location_tol 1e-10·max(1, ρ)
    assert point.states[0] == pytest.approx(LEVEL, abs=1e-8)                         # the state equals the value
    assert point.data["slope"] == pytest.approx(SLOPE, rel=1e-6)

    path = tmp_path / "xv.h5"
    api.write_result(result, path, overwrite=True)
    again = _xv(api.read_result(path).branches["main"])
    assert (again.parameter, again.data["slope"]) == (point.parameter, point.data["slope"])
    with h5py.File(path) as f:
        table = f["branches/main/special_points"]
        assert table["slope"].attrs["units"] == "1"
        assert {"frequency", "period", "lyapunov"} <= set(table)                     # the built-in columns stay

    console = Console(record=True, width=240)
    console.print(special_points_table(branch))
    text = console.export_text()
    assert "XV" in text and "dx/dρ [1]" in text and f"{SLOPE:.6g}" in text

    fig = default_figures(result)["states"]
    marks = [ln for ax in fig.axes for ln in ax.get_lines() if ln.get_label() == "_point XV XV"]
    assert marks and all(ln.get_marker() == MARKER and ln.get_markerfacecolor() == COLOR for ln in marks)
    assert LEGEND in [t.get_text() for legend in fig.legends for t in legend.get_texts()]


def test_a_kind_added_from_outside_is_counted_in_a_batch_summary(toy_kind, tmp_path):
    report = run_batch(plan_batch([_scenario_file(tmp_path, "XV")]), tmp_path / "out", workers=1,
                       processes=False)   # thread workers share this process's table of kinds
    assert [o.status for o in report.outcomes] == ["ok"]
    with h5py.File(tmp_path / "out" / "summary.h5") as f:
        counts = f["tasks/special_counts"]
        names = [n.decode() if isinstance(n, bytes) else str(n) for n in counts.attrs["names"]]
        assert names == ["LP", "H", "BP", "SAT", "USER", "XV"]
        assert counts[0].tolist() == [0, 0, 0, 0, 0, 1]


def test_detect_naming_a_registered_kind_runs_only_its_detector(toy_kind, tmp_path):
    branch = api.run_continuation(api.load_scenario(_scenario_file(tmp_path, "XV"))).branches["main"]
    assert [p.kind for p in branch.special_points] == ["XV"]
    assert math.isclose(_xv(branch).parameter, RHO_CROSSING, abs_tol=1e-9)


def test_detect_naming_an_unknown_kind_is_an_input_error_listing_the_valid_ones(toy_kind, tmp_path):
    res = runner.invoke(app, ["validate", str(_scenario_file(tmp_path, "LP, QQ"))])
    assert res.exit_code == 2
    assert "continuation.detect" in res.output and "'QQ'" in res.output
    assert "LP, H, BP, XV" in res.output and "Traceback" not in res.output


def test_an_unregistered_kind_is_unknown_again(tmp_path):
    res = runner.invoke(app, ["validate", str(_scenario_file(tmp_path, "XV"))])
    assert res.exit_code == 2 and "expected a list of LP, H, BP" in res.output
