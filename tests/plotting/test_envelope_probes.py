"""The envelope's cells decided by the branch and its probe branches together (issue 15): a cell is stable
feasible only where every line through it says so; where two lines disagree (a boundary without a curve
crosses the cell between them) it is undecided. A plane cut by one Hopf curve p1 = 0.5 across p2 in [0, 1]."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from airship_cli.plotting.envelope_region import stable_feasible_region
from airship_cli.results.records_curves import ManeuverCurve

P1 = np.linspace(0.0, 1.0, 101)


def hopf_curve() -> ManeuverCurve:
    p2 = np.linspace(0.0, 1.0, 21)
    m = p2.size
    empty = np.zeros((m, 0))
    return ManeuverCurve(name="hopf", kind="H", source="H at p1 = 0.5", parameter_names=("p1", "p2"),
                         parameter_units=("1", "1"), parameters=np.column_stack([np.full(m, 0.5), p2]),
                         state_names=(), state_units=(), states=empty, control_names=(), control_units=(),
                         controls=empty, output_names=(), output_units=(), outputs=empty,
                         eigenvalues=np.zeros((m, 2), complex), omega=np.ones(m), neutral_saddle=np.zeros(m, bool),
                         special_mask=np.zeros(m, bool), special_points=(), stop_reason="parameter_min, parameter_max",
                         message="", start_parameters=(0.5, 0.2))


def line(p2: float | None, feasible) -> SimpleNamespace:
    """A branch over P1, stable above the Hopf curve, with its Hopf point located; ``feasible`` per point."""
    hopf = SimpleNamespace(kind="H", name="H", index=49, parameter=0.5)
    return SimpleNamespace(parameter=P1, stable=P1 > 0.5, feasible=np.asarray(feasible, dtype=bool),
                           special_points=(hopf,), second_value=p2)


def above(region, p2: float) -> bool:
    return any(a <= 0.75 <= b for a, b in region.interval_at(p2))


def test_without_probes_the_branch_alone_decides_the_cell_above_the_curve():
    region = stable_feasible_region([hopf_curve()], line(None, np.ones(P1.size)), 0.2)
    assert above(region, 0.2) and above(region, 0.9)
    ((lo, hi),) = region.interval_at(0.9)
    assert lo == pytest.approx(0.5, abs=1e-12) and hi == pytest.approx(1.0, abs=1e-12)


def test_a_probe_that_agrees_keeps_the_cell_stable_feasible():
    region = stable_feasible_region([hopf_curve()], line(None, np.ones(P1.size)), 0.2,
                                    probes=[line(0.8, np.ones(P1.size))])
    assert above(region, 0.9)


def test_a_probe_infeasible_above_the_curve_makes_the_cell_undecided_not_stable_feasible():
    region = stable_feasible_region([hopf_curve()], line(None, np.ones(P1.size)), 0.2,
                                    probes=[line(0.8, P1 < 0.5)])
    assert region.interval_at(0.9) == [] and region.interval_at(0.2) == []
    assert any(np.any(np.isfinite(lo)) for lo, _ in region.undecided)


def test_a_probe_whose_status_changes_inside_the_cell_across_no_curve_makes_it_undecided():
    region = stable_feasible_region([hopf_curve()], line(None, np.ones(P1.size)), 0.2,
                                    probes=[line(0.8, P1 < 0.7)])
    assert region.interval_at(0.5) == []
