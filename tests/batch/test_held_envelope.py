"""A quantity held along the branch is no envelope criterion (new-user trial, issue 15: a sweep of a
descending turn constrained to ψ̇ = 0.8 deg/s printed 'ψ̇ max 0.8 at δe 22.19 / 18.58 / …', an arbitrary
argmax of rounding noise, and summary_envelope.png drew that 1e-12 noise): as ``airship continue`` takes
no designed point over a held quantity, the batch keeps the held value with ``held`` set and no
parameter, the table says 'held at', the figure draws nothing for it and says why."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from airship_cli.batch.digest import digest, envelope
from airship_cli.batch.plan import BatchPlan
from airship_cli.batch.runner import BatchReport
from airship_cli.batch.summary import read_summary, write_summary
from airship_cli.batch.tasks import Outcome, Task
from airship_cli.maneuver.result import ContinuationResult
from airship_cli.plotting.envelope import envelope_figure
from tests.maneuver.synthetic import synthetic_branch

RATE = math.radians(0.8)


def held_turn_branch(noise: float = 1e-14):
    """The synthetic branch (V = 10 + λ) turning at a held 0.8 deg/s (with rounding noise): R = V / ψ̇."""
    b = synthetic_branch()
    rate = RATE * (1.0 + noise * np.sin(7.0 * b.parameter))
    outputs = np.column_stack([b.outputs[:, 0], rate, b.states[:, 0] / rate])
    return replace(b, outputs=outputs)


def test_a_held_turn_rate_is_kept_as_held_with_no_parameter_and_the_radius_still_has_its_minimum():
    b = held_turn_branch()
    env = envelope([b])
    for field in ("max_turn_rate", "max_turn_rate_feasible"):
        assert env[field].held and math.isnan(env[field].parameter)
        assert env[field].value == pytest.approx(RATE, rel=1e-12)
    radius = env["min_turn_radius"]          # R = V/ψ̇ is least at the least V: λ = 0, stable there
    assert not radius.held and radius.parameter == 0.0
    assert radius.value == pytest.approx(10.0 / RATE, rel=1e-12)


def test_a_varying_turn_rate_is_not_held():
    env = envelope([synthetic_branch()])    # ψ̇ = 0.01 (1 + λ): largest stable feasible at the Hopf (λ = 0.5)
    assert not env["max_turn_rate"].held and env["max_turn_rate"].parameter == 0.5


def _report(tmp_path: Path, branches) -> BatchReport:
    tasks, outcomes, digests = [], [], {}
    for i, b in enumerate(branches):
        name = f"t{i}"
        tasks.append(Task(name, "continuation", "name: t\n", "t.yaml", str(tmp_path),
                          values=(("constraints.gamma_deg", -2 * i),)))
        outcomes.append(Outcome(name, "ok"))
        digests[name] = digest(ContinuationResult("t", "name: t\n", "", "0", "", branches={"main": b}))
    plan = BatchPlan(tuple(tasks), sweep_keys=("constraints.gamma_deg",))
    return BatchReport(plan, tmp_path, outcomes, digests)


def test_the_batch_table_says_held_at_and_names_no_parameter_for_a_held_turn_rate(tmp_path):
    from rich.console import Console

    from airship_cli.cli.batch_cmd import envelope_table

    console = Console(width=200, record=True)
    console.print(envelope_table(_report(tmp_path, [held_turn_branch(), held_turn_branch(3e-14)])))
    text = console.export_text()
    rows = [line for line in text.splitlines() if "held at 0.8 (held at 0.8)" in line]
    assert len(rows) == 2
    for row in rows:
        cells = [c.strip() for c in row.strip("│").split("│")]
        assert cells[1:4] == ["held at 0.8 (held at 0.8)", "–", "716.197 (716.197)"]   # R = 10 m/s / 0.8 deg/s


def test_the_summary_marks_a_held_turn_rate_and_the_envelope_figure_draws_none_of_it(tmp_path):
    report = _report(tmp_path, [held_turn_branch(), held_turn_branch(3e-14), synthetic_branch()])
    summary = read_summary(write_summary(report, tmp_path / "summary.h5"))
    assert list(summary.envelope["max_turn_rate_held"]) == [1, 1, 0]
    assert np.isnan(summary.envelope["max_turn_rate_parameter"][:2]).all()
    assert summary.envelope["max_turn_rate"][:2] == pytest.approx([RATE, RATE], rel=1e-12)
    fig = envelope_figure(summary, "sweep")
    rate_axes = fig.axes[0]
    drawn = np.concatenate([line.get_ydata() for line in rate_axes.lines])
    assert np.isfinite(drawn).sum() == 2      # the one task that varies, stable feasible and feasible
    # feasible (drawn first): ψ̇ = 0.01 (1 + λ) up to the throttle saturation's row λ = 0.9; stable
    # feasible: up to the Hopf at λ = 0.5
    assert drawn[np.isfinite(drawn)] == pytest.approx([math.degrees(0.019), math.degrees(0.015)], rel=1e-12)
    notes = [t.get_text() for t in rate_axes.texts]
    assert notes == ["|$\\dot{\\psi}$| held at 0.8 deg/s in 2 of 3 tasks:\nno fastest turn point (no extreme)"]
    radius_lines = np.concatenate([line.get_ydata() for line in fig.axes[1].lines])
    assert np.isfinite(radius_lines).sum() == 6 and not fig.axes[1].texts
