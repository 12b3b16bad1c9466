"""A sweep and a curve in one figure (issue 15): the Hopf points of an `airship batch` sweep of the
straight-level scenario over density lie on the Hopf curve continued in density."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from airship_cli import api
from airship_cli.batch import plan_batch, read_summary, run_batch
from airship_cli.cli.app import _register_commands, app
from airship_cli.plotting import default_figures
from airship_cli.plotting.sweep_overlay import sweep_locus
from airship_cli.results import write_result
from airship_cli.results.hdf5_sim import read_any

ROOT = Path(__file__).resolve().parents[2]
DENSITIES = (0.08, 0.1, 0.12, 0.15, 0.18)
# Linear interpolation of the curve between its points: ~4e-4 kg/m^3 apart on this stretch, and
# |d²δe/dρ²| <= ~1 rad/(kg/m^3)^2, so a chord error below 1e-7 rad.
ON_CURVE_TOL = 1e-6


@pytest.fixture(scope="module")
def sweep_files(tmp_path_factory):
    """(summary.h5 of the density sweep, the continuation result with curves in density)."""
    folder = tmp_path_factory.mktemp("sweep")
    sweep = folder / "density_sweep.yaml"
    sweep.write_text(f"base: {ROOT / 'scenarios' / 'straight_level.yaml'}\n"
                     f"vary:\n  condition.density_kgpm3: [{', '.join(map(str, DENSITIES))}]\n")
    report = run_batch(plan_batch([sweep]), folder / "out", workers=1, processes=False)
    assert all(o.status == "ok" for o in report.outcomes)
    result = api.run_continuation(api.load_scenario(ROOT / "scenarios" / "envelopes" / "straight_level_density.yaml"))
    return report.summary_path, result


@pytest.fixture(scope="module")
def sweep_and_curve(sweep_files):
    summary_path, result = sweep_files
    return read_summary(summary_path), result


def test_sweep_hopf_points_lie_on_the_hopf_curve_in_density(sweep_and_curve):
    summary, result = sweep_and_curve
    curve = result.curves["hopf_density"]
    locus = sweep_locus(summary, curve)
    assert locus is not None and locus.kind == "H"
    np.testing.assert_allclose(np.sort(locus.p2), DENSITIES, rtol=0, atol=1e-12)
    order = np.argsort(curve.parameters[:, 1])
    p2, p1 = curve.parameters[order, 1], curve.parameters[order, 0]
    assert np.all(np.diff(p2) > 0)  # a graph over density on this stretch (before the GH point)
    on_curve = np.interp(locus.p2, p2, p1)
    np.testing.assert_allclose(locus.p1, on_curve, rtol=0, atol=ON_CURVE_TOL)
    # a SAT curve's locus is the sweep's points of that limit, not its Hopf points
    vmax = sweep_locus(summary, result.curves["vmax_density"])
    assert vmax.kind == "SAT" and vmax.name == "V_max" and len(vmax.p1) == len(DENSITIES)


def test_plot_of_a_result_with_curves_and_a_sweep_lays_the_sweep_over_the_curves(sweep_and_curve):
    summary, result = sweep_and_curve
    figures = default_figures([result, summary])
    ax = figures["curves"].axes[0]
    labels = [line.get_label() for line in ax.get_lines()]
    assert "sweep: H of each run" in labels and "sweep: V_max of each run" in labels
    (hopf_marks,) = [line for line in ax.get_lines() if line.get_label() == "sweep: H of each run"]
    assert len(hopf_marks.get_xdata()) == len(DENSITIES)
    assert "special_points" in figures  # the sweep's own figure is still drawn


def test_plot_of_a_curve_file_and_a_sweep_file_writes_the_overlay(sweep_files, tmp_path):
    """`airship plot curve.h5 sweep/summary.h5 -o fig/` (docs/scenarios.md): the two files' labels
    follow their results, so the overlay is drawn instead of 'one label per result is needed'."""
    summary_path, result = sweep_files
    curve_file = tmp_path / "sld.h5"
    write_result(result, curve_file)
    _register_commands()
    res = CliRunner().invoke(app, ["plot", str(curve_file), str(summary_path), "-o", str(tmp_path / "fig")])
    assert res.exit_code == 0, res.output
    assert (tmp_path / "fig" / "overlay_curves.png").stat().st_size > 0
    assert "internal error" not in res.output
    figures = default_figures([read_any(curve_file), read_any(summary_path)], ["sld", "summary"])
    labels = [line.get_label() for line in figures["curves"].axes[0].get_lines()]
    assert "sweep: H of each run" in labels
