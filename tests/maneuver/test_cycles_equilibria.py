"""The open-loop equilibria the cycles surround (issue 16): the branch of the fixed-controls
equations through the Hopf point, in the same parameter. In the level turn the constrained trims
speed up to ~25 m/s past the Hopf point (their throttle rises) while the cycles stay near 17 m/s:
the equilibria at the Hopf trim's fixed controls are the ones the cycles surround."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import h5py
import numpy as np
import pytest

from airship_cli.api import load_scenario, run_continuation
from airship_cli.continuation.periodic import CycleSettings
from airship_cli.maneuver.cycles import (
    find_hopf,
    follow_cycles,
    open_loop_equilibria,
    open_loop_problem,
    request_settings,
)
from airship_cli.maneuver.problem import build_problem
from airship_cli.results.cycles import read_cycles, write_cycles

ROOT = Path(__file__).resolve().parents[2]
V = 0


@pytest.fixture(scope="module")
def turn():
    scenario = load_scenario(ROOT / "scenarios/cycles/level_turn.yaml")
    request = scenario.cycles[0]
    scenario = replace(scenario, cycles=())
    mp = build_problem(scenario)
    result = run_continuation(scenario)
    hopf = find_hopf(result, "H1")[1]
    return mp, result, hopf, open_loop_equilibria(mp, hopf, request_settings(mp, request))


def test_the_open_loop_equilibria_solve_the_fixed_controls_equations(turn):
    mp, _, hopf, eq = turn
    f = open_loop_problem(mp, hopf).field(eq.states.T, eq.parameter)
    assert np.abs(f).max() < 1e-9
    assert np.all(np.diff(eq.parameter) != 0)
    assert eq.parameter.min() < hopf.parameter < eq.parameter.max()


def test_the_open_loop_equilibria_pass_through_the_hopf_point_with_its_frequency(turn):
    _, _, hopf, eq = turn
    i = int(np.argmin(np.abs(eq.parameter - hopf.parameter)))
    assert eq.parameter[i] == pytest.approx(hopf.parameter, abs=1e-12)
    np.testing.assert_allclose(eq.states[i], hopf.states, rtol=0, atol=1e-9)
    pair = eq.eigenvalues[i][np.argmin(np.abs(eq.eigenvalues[i].imag - hopf.frequency))]
    assert abs(pair.real) < 1e-7 and pair.imag == pytest.approx(hopf.frequency, rel=1e-7)
    # a complex pair crosses there, and the flag is the sign of the eigenvalues' real parts
    unstable = np.count_nonzero(eq.eigenvalues.real > 0, axis=1)
    assert abs(int(unstable[i + 1]) - int(unstable[i - 1])) == 2
    away = np.abs(eq.eigenvalues.real).min(axis=1) > 1e-7
    np.testing.assert_array_equal(eq.stable[away], unstable[away] == 0)


def test_the_cycles_surround_the_open_loop_equilibria_not_the_constrained_trims(turn):
    mp, result, hopf, eq = turn
    st = CycleSettings(ntst=40, ncol=4, max_points=12, max_turn_angle=0.5)   # 12 cycles far from the Hopf point
    record = follow_cycles(mp, result, "H1", settings=replace(st, parameter_min=mp.scenario.parameter.minimum,
                                                              parameter_max=mp.scenario.parameter.maximum),
                           offset=math.radians(0.01))
    trims = result.branches["main"]
    b = record.branch
    # the cycles' mean speed stays on the open-loop equilibria (within the amplitude) ...
    order = np.argsort(eq.parameter)
    v_eq = np.interp(b.parameter, eq.parameter[order], eq.states[order, V])
    mean = 0.5 * (b.state_max[:, V] + b.state_min[:, V])
    near = np.arange(len(b)) < 3   # the small cycles near the Hopf point: the mean shift is O(amplitude²)
    assert np.all(np.abs(mean - v_eq)[near] <= b.amplitude[near, V])
    t_order = np.argsort(trims.parameter)
    v_trim = np.interp(b.parameter, trims.parameter[t_order], trims.states[t_order, V])
    assert np.all(np.abs(mean - v_eq) < 0.02)
    # ... while the constrained trims at the same parameter leave them (their throttle varies)
    assert abs(mean[-1] - v_trim[-1]) > 5.0
    assert trims.states[:, V].max() > eq.states[:, V].max() + 5.0
    assert record.equilibria is not None and len(record.equilibria) > len(eq)   # finer under its cycles


def test_the_open_loop_equilibria_read_back_from_hdf5(turn, tmp_path):
    mp, result, hopf, eq = turn
    record = follow_cycles(mp, result, "H1", settings=CycleSettings(ntst=20, ncol=3, max_points=2),
                           offset=math.radians(0.01))
    with h5py.File(tmp_path / "c.h5", "w") as f:
        write_cycles(f.create_group("cycles"), {"turn": record})
    with h5py.File(tmp_path / "c.h5", "r") as f:
        assert f["cycles/turn/equilibria/states"].attrs["units"][0] in (b"m/s", "m/s")
        back = read_cycles(f["cycles"])["turn"].equilibria
    e = record.equilibria
    for key in ("parameter", "states", "eigenvalues", "stable"):
        np.testing.assert_array_equal(getattr(back, key), getattr(e, key))


@pytest.fixture(scope="module")
def straight_level_cycles():
    result = run_continuation(load_scenario(ROOT / "scenarios/cycles/straight_level.yaml"))
    return result.cycles["pendulum"]


def test_open_loop_equilibria_are_resolved_under_the_cycles_and_change_stability_at_both_hopf_points(
        straight_level_cycles):
    """Last user trial: the cycle figure's equilibria had 5 points in the cycles' window (steps of the
    whole range, -2 to 25 deg) and changed stability at δe = -0.20 and 1.21 deg, the samples next to the
    Hopf points. Now at least 50 steps span the cycles, and the stability changes within 2 % of their
    span of the two Hopf points: the source (0.7835 deg) and the one the cycles shrink onto (where the
    engine stopped them, -0.874 deg; a complex pair's real part crosses zero there, from the
    equilibria's own eigenvalues)."""
    record = straight_level_cycles
    eq, b = record.equilibria, record.branch
    span = float(np.ptp(b.parameter))
    order = np.argsort(eq.parameter)
    lam, stable = eq.parameter[order], eq.stable[order]
    window = (lam >= b.parameter.min()) & (lam <= b.parameter.max())
    assert np.count_nonzero(window) >= 50
    assert np.max(np.diff(lam[window])) <= span / 50 + 1e-12
    switches = 0.5 * (lam[1:] + lam[:-1])[stable[1:] != stable[:-1]]
    source = find_hopf_parameter(record)
    far = float(b.parameter[-1])
    pair = np.array([np.max(ev.real[np.abs(ev.imag) > 1e-3]) for ev in eq.eigenvalues[order]])
    crossing = lam[1:][(pair[1:] > 0) != (pair[:-1] > 0)]
    assert np.min(np.abs(crossing - far)) <= 0.02 * span
    for hopf in (source, far):
        assert np.min(np.abs(switches - hopf)) <= 0.02 * span


def find_hopf_parameter(record) -> float:
    """The cycles' source Hopf point: where their branch starts (offset 0.01 deg from it)."""
    return float(record.branch.parameter[0]) + math.radians(0.01)
