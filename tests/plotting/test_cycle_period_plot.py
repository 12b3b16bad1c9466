"""``airship plot --y period`` (issue 14/15 user trial 6): a branch of cycles' period against the parameter,
with units (s for the airship, unitless for a generic model), the amplitude of a state, the LPC marked;
what the cycles do not store is refused naming them. Each test inspects the matplotlib artists."""

from __future__ import annotations

import math
from dataclasses import replace
from functools import cache
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from typer.testing import CliRunner

from airship_cli.api import load_scenario, run_continuation
from airship_cli.errors import InputError
from airship_cli.plotting import quantity_figure
from airship_cli.results import write_result
from tests.plotting import synthetic as syn

ROOT = Path(__file__).resolve().parents[2]


@cache
def straight_level_cycles():
    return run_continuation(load_scenario(ROOT / "scenarios/cycles/straight_level.yaml"))


def _drawn(ax, quantity: str):
    """(x, y) of the curve runs of ``quantity`` in draw order, each run's shared last point dropped."""
    runs = [ln for ln in ax.get_lines() if ln.get_label().startswith("_curve") and f" {quantity} " in ln.get_label()]
    xs, ys = [], []
    for line in runs:
        first, stop = (int(v) for v in line.get_label().rsplit(" ", 1)[1].split(":"))
        xs.append(np.asarray(line.get_xdata(), float)[:stop - first])
        ys.append(np.asarray(line.get_ydata(), float)[:stop - first])
    return np.concatenate(xs), np.concatenate(ys)


def test_period_of_the_airship_cycles_is_drawn_in_seconds_against_the_elevator_in_degrees():
    result = straight_level_cycles()
    (record,) = result.cycles.values()
    fig = quantity_figure(result, None, ["period"])
    (ax,) = fig.axes
    assert ax.get_ylabel() == "period [s]"
    x, y = _drawn(ax, "period")
    np.testing.assert_allclose(y, record.branch.period, rtol=1e-12)      # stored in s, drawn in s
    np.testing.assert_allclose(x, np.degrees(record.branch.parameter), rtol=1e-12)
    assert 100.0 < y.min() < y.max() < 200.0     # the phugoid-like pendulum cycles: ~133 s


def test_amplitude_and_a_branch_quantity_share_one_figure_each_from_its_own_source():
    result = straight_level_cycles()
    (record,) = result.cycles.values()
    k = record.branch.state_names.index("theta")
    fig = quantity_figure(result, None, ["amplitude_theta", "theta"])
    amp_ax, theta_ax = fig.axes
    _, amp = _drawn(amp_ax, "amplitude_theta")
    np.testing.assert_allclose(amp, np.degrees(0.5 * (record.branch.state_max[:, k] - record.branch.state_min[:, k])),
                               rtol=1e-12)
    assert amp_ax.get_ylabel().endswith("[deg]")
    _, theta = _drawn(theta_ax, "theta")
    assert theta.size == len(result.branches["main"].parameter)   # the trims, not the cycles


def _generic_with_lpc():
    """A generic branch with a branch of cycles folding (LPC) at mu = 0.9375, period 2 pi / omega."""
    n = 7
    mu = np.array([1.0, 0.96, 0.94, 0.9375, 0.95, 1.0, 1.2])
    period = 2 * math.pi / np.linspace(2.0, 2.3, n)
    branch = SimpleNamespace(parameter=mu, period=period, stable=np.array([0, 0, 0, 1, 1, 1, 1], bool),
                             feasible=np.ones(n, bool), state_names=("x", "y"), parameter_name="mu",
                             amplitude=np.column_stack([np.linspace(0.1, 1.0, n)] * 2),
                             special_points=[SimpleNamespace(kind="LPC", parameter=0.9375, period=period[3])])
    record = SimpleNamespace(name="cyc", branch=branch, parameter_unit="1", state_units=("1", "1"), control_names=())
    trims = syn.generic_branch()
    trims = replace(trims, parameter_name="mu")
    return replace(syn.continuation([trims]), cycles={"cyc": record}), period


def test_period_of_a_generic_model_is_unitless_and_its_fold_of_cycles_is_marked():
    result, period = _generic_with_lpc()
    (ax,) = quantity_figure(result, None, ["period"]).axes
    assert ax.get_ylabel() == "period [-]"
    (mark,) = [ln for ln in ax.get_lines() if ln.get_label() == "_point LPC LPC"]
    assert (float(mark.get_xdata()[0]), float(mark.get_ydata()[0])) == pytest.approx((0.9375, period[3]), rel=1e-12)
    styles = {ln.get_label().rsplit(" ", 1)[1]: ln.get_linestyle() for ln in ax.get_lines()
              if ln.get_label().startswith("_curve")}
    assert styles == {"0:3": "--", "3:7": "-"}      # unstable before the fold, stable after


def test_a_name_neither_the_trims_nor_the_cycles_store_is_refused_naming_both():
    result, _ = _generic_with_lpc()
    with pytest.raises(InputError) as error:
        quantity_figure(result, None, ["perio"])
    assert error.value.key == "--y" and "period" in error.value.message and "cyc" in error.value.message
    with pytest.raises(InputError, match="unknown quantity 'x' in cyc"):
        quantity_figure(result, None, ["x"], select=["cyc"])


def test_a_misspelt_branch_with_y_says_it_is_unknown_and_lists_the_files_branches():
    # regression (review, session 6): with --y, `--branch mian` said "the files hold no branch or run to plot"
    result = straight_level_cycles()
    with pytest.raises(InputError) as error:
        quantity_figure(result, None, ["V"], select=["mian"])
    assert error.value.key == "--branch" and "unknown branch/run mian" in error.value.message
    assert "main" in error.value.message.split("hold:")[1], error.value.message


def test_cli_plot_y_period_writes_the_figure(tmp_path):
    from airship_cli.cli.app import _register_commands, app
    _register_commands()
    path = tmp_path / "cycles.h5"
    write_result(straight_level_cycles(), path)
    out = tmp_path / "period.png"
    res = CliRunner().invoke(app, ["plot", str(path), "--y", "period", "-o", str(out)])
    assert res.exit_code == 0, res.output
    assert out.stat().st_size > 10_000
