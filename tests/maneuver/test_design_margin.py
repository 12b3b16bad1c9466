"""Designed points with a stability margin and inside the aerodynamics' validity (issue 17)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from airship_cli.errors import ScenarioError
from airship_cli.maneuver.analysis import aero_validity, decay_rate, designed_points, least_damping_ratio
from airship_cli.maneuver.result import NO_MARGIN, DesignMargin
from airship_cli.model import load_vehicle
from airship_cli.resources import scenarios_dir
from airship_cli.results import read_result, write_result
from tests.maneuver.synthetic import synthetic_branch, synthetic_result


def test_least_damping_ratio_and_decay_rate_of_known_spectra():
    eig = np.array([[-0.03 + 0.4j, -0.03 - 0.4j, -2.0],       # ζ = 0.03 / |λ| of the pair
                    [-1.0, 0.0, -0.5],                         # a zero eigenvalue: ζ = 0
                    [0.2, -1.0 + 1.0j, -1.0 - 1.0j]])          # a positive real one: ζ = −1
    np.testing.assert_allclose(least_damping_ratio(eig), [0.03 / math.hypot(0.03, 0.4), 0.0, -1.0])
    np.testing.assert_allclose(decay_rate(eig), [0.03, -0.0, -0.2])


def _lightly_damped_at(index: int):
    """The synthetic branch (stable for λ ≤ 0.5, V rising with λ, ζ = 0 at λ = 0.5: index 5) with ζ = 0.01
    (Re λ = −0.01) at ``index``."""
    b = synthetic_branch()
    eig = b.eigenvalues.copy()
    eig[index] = [-0.01 + 1j, -0.01 - 1j, -3.0]
    return replace(b, eigenvalues=eig)


def test_designed_points_skip_trims_below_the_damping_margin():
    b = _lightly_damped_at(4)                       # the fastest stable trims: 5 (ζ = 0), 4 (ζ = 0.01)
    fastest = {p.label: p for p in designed_points(b)}["minimum time"]
    assert fastest.index == 3 and fastest.damping_ratio >= 0.05
    assert {p.label: p for p in designed_points(b, margin=NO_MARGIN)}["minimum time"].index == 5
    relaxed = {p.label: p for p in designed_points(replace(b, design_margin=DesignMargin(0.005)))}
    assert relaxed["minimum time"].index == 4 and relaxed["minimum time"].damping_ratio == pytest.approx(0.01, rel=1e-3)


def test_decay_rate_margin_admits_a_lightly_damped_but_fast_decaying_trim():
    b = _lightly_damped_at(4)                       # Re λ = −0.01: decays at 0.01 1/s
    either = DesignMargin(min_damping_ratio=0.05, min_decay_rate=0.005)
    assert {p.label: p for p in designed_points(b, margin=either)}["minimum time"].index == 4
    neither = DesignMargin(min_damping_ratio=0.05, min_decay_rate=0.02)
    point = {p.label: p for p in designed_points(b, margin=neither)}["minimum time"]
    assert point.index == 3 and point.decay_rate == pytest.approx(-np.max(b.eigenvalues[3].real))


def test_designed_points_skip_trims_outside_the_aerodynamics_validity():
    vehicle = load_vehicle("stratospheric_gertler")
    b = synthetic_branch()
    states = b.states.copy()
    states[4, 1] = vehicle.limits.states["alpha"][1] + 1e-3   # just beyond |α| max
    states[2, 2] = vehicle.limits.states["beta"][0] - 1e-3    # just beyond |β| max
    b = replace(b, states=states)
    valid = aero_validity(b, vehicle)
    np.testing.assert_array_equal(np.flatnonzero(~valid), [2, 4])
    b = replace(b, aero_valid=valid)
    points = {p.label: p for p in designed_points(b)}
    assert points["minimum time"].index == 3 and points["minimum energy"].index not in (2, 4)


def test_design_margin_is_a_scenario_key(tmp_path):
    from airship_cli.api import run_continuation
    from airship_cli.scenario import scenario_from_text

    path = scenarios_dir() / "straight_level.yaml"
    text = path.read_text(encoding="utf-8") + "design: {min_damping_ratio: 0.2, min_decay_rate_per_s: 0.001}\n"
    sc = scenario_from_text(text, str(path), path.parent)
    branch = run_continuation(sc).branches["main"]
    assert branch.design_margin == DesignMargin(0.2, 0.001)
    for point in designed_points(branch):
        assert point.damping_ratio >= 0.2 or point.decay_rate >= 0.001
    bad = path.read_text(encoding="utf-8") + "design: {min_damping_ratio: 2}\n"
    with pytest.raises(ScenarioError, match="design.min_damping_ratio"):
        scenario_from_text(bad, str(path), path.parent)


def test_minimum_time_level_flight_keeps_the_damping_margin_next_to_the_hopf():
    """The fastest level trim used to sit at the Hopf (ζ → 0); now it is the fastest with ζ ≥ 0.05."""
    from airship_cli.api import load_scenario, run_continuation

    b = run_continuation(load_scenario(scenarios_dir() / "straight_level.yaml")).branches["main"]
    fastest = {p.label: p for p in designed_points(b)}["minimum time"]
    zeta = least_damping_ratio(b.eigenvalues)
    speed = b.states[:, 0]
    pool = np.asarray(b.stable) & np.asarray(b.feasible) & b.aero_valid
    assert zeta[fastest.index] >= 0.05
    faster = pool & (speed > speed[fastest.index])
    assert faster.any() and np.all(zeta[faster] < 0.05)          # only lightly damped trims are faster
    paper_pick = {p.label: p for p in designed_points(b, margin=NO_MARGIN)}["minimum time"]
    assert speed[paper_pick.index] > speed[fastest.index]


def test_design_margin_and_validity_round_trip_through_hdf5(tmp_path):
    result = synthetic_result()
    branch = replace(result.branches["main"], design_margin=DesignMargin(0.1, 0.002),
                     aero_valid=np.arange(11) % 3 > 0)
    path = write_result(replace(result, branches={"main": branch}), tmp_path / "m.h5")
    back = read_result(path).branches["main"]
    assert back.design_margin == DesignMargin(0.1, 0.002)
    np.testing.assert_array_equal(back.aero_valid, branch.aero_valid)


def test_designed_table_shows_the_margin():
    from rich.console import Console

    from airship_cli.cli.display import designed_table

    b = replace(_lightly_damped_at(4), design_margin=DesignMargin(0.05, 0.02))
    console = Console(width=250, record=True)
    console.print(designed_table(b))
    text = console.export_text()
    assert "least-damped mode's damping ratio ≥ 0.05 or max Re λ ≤ −0.02 1/s" in text
    assert "−max Re λ [1/s]" in text
    zeta = least_damping_ratio(b.eigenvalues[3:4])[0]
    assert f"{zeta:.3f}" in text
