"""The compiled flight path gives solve_ivp's numbers to the bit: the step loop (``stepping.solve``), the
packed control law (``controls.law_controls``) and the one-call right-hand side (``rhs.phase_rates``)."""

from __future__ import annotations

import os
from bisect import bisect_right

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from airship_cli.kernels import loader
from airship_cli.model import equations
from airship_cli.resources import scenarios_dir
from airship_cli.scenario import load_scenario
from airship_cli.simulation import controls, stepping
from airship_cli.simulation.integrate import safety_bounds
from airship_cli.simulation.rhs import compiled_rhs, make_rhs

LIMITS = (np.array([0.0, -0.4, -0.4, -0.4, -1.0]), np.array([1.0, 0.4, 0.4, 0.4, 1.5]))


def closure_law(table: controls.Table, limits):
    """The law as plain Python closures (the simulator's law before it was packed): the oracle."""
    a = [float(v) for v in table.axis]
    rows = [tuple(float(v) for v in r) for r in table.rows]
    slopes = [tuple((b - c) / (a[i + 1] - a[i]) for b, c in zip(rows[i + 1], rows[i], strict=True))
              for i in range(len(a) - 1)]

    def f(x):
        if x <= a[0]:
            return rows[0]
        if x >= a[-1]:
            return rows[-1]
        i = bisect_right(a, x) - 1
        return tuple(r + s * (x - a[i]) for r, s in zip(rows[i], slopes[i], strict=True))

    def clip(c):
        if limits is None:
            return tuple(c)
        return tuple(min(max(v, lo), hi) for v, lo, hi in zip(c, limits[0].tolist(), limits[1].tolist(), strict=True))

    axis = {"density": lambda t, h, r: r, "altitude": lambda t, h, r: h, "time": lambda t, h, r: t - table.t0,
            "constant": lambda t, h, r: 0.0}[table.against]
    return lambda t, h, r: clip(f(axis(t, h, r)))


@pytest.fixture(scope="module")
def vehicle():
    return load_scenario(scenarios_dir() / "ascend_helical.yaml").system.vehicle


@pytest.fixture(scope="module")
def schedule_table():
    rng = np.random.default_rng(11)
    return controls.Table("density", np.sort(rng.uniform(0.08, 1.2, 9)), rng.normal(size=(9, 5)) * 0.5, 0.0)


@pytest.mark.parametrize("against", ["density", "altitude", "time"])
@pytest.mark.parametrize("clipped", [False, True])
def test_the_packed_law_gives_the_closures_values_to_the_bit(against, clipped):
    rng = np.random.default_rng(5)
    axis = np.sort(rng.uniform(0.05, 1.3, 7))
    table = controls.Table(against, axis, rng.normal(size=(7, 5)), 0.3)
    limits = LIMITS if clipped else None
    expected, law = closure_law(table, limits), controls.applied_law(table, limits)
    for x in np.concatenate([rng.uniform(-0.2, 1.7, 500), axis, axis + 0.3]).tolist():
        assert law(x, x, x) == expected(x, x, x)


def test_a_constant_law_is_clipped_once_and_a_nan_axis_value_gives_nan_controls():
    table = controls.constant_table([1.5, 0.1, -0.9, 0.2, 2.0])
    assert controls.applied_law(table, LIMITS)(7.0, 1.0, 1.0) == (1.0, 0.1, -0.4, 0.2, 1.5)
    assert controls.raw_law(table)(7.0, 1.0, 1.0) == (1.5, 0.1, -0.9, 0.2, 2.0)
    scheduled = controls.applied_law(controls.Table("density", np.array([0.1, 1.0]), np.ones((2, 5))), LIMITS)
    assert all(np.isnan(scheduled(0.0, 0.0, float("nan"))))


def test_the_one_call_rhs_equals_the_model_around_the_python_law(vehicle, schedule_table):
    rng = np.random.default_rng(2)
    law = controls.applied_law(schedule_table, LIMITS)
    one_call = compiled_rhs(vehicle.params, law.vector, (1.0, -2.0, 0.5))
    around = make_rhs(vehicle.params, law, (1.0, -2.0, 0.5))
    for _ in range(200):
        y = np.array([14.0, 0.1, -0.2, 0.01, -0.02, 0.03, 0.1, 0.2, 1.0, 5.0, 6.0, -8_000.0])
        y += rng.normal(size=12) * np.r_[3.0, 0.1, 0.1, 0.01, 0.01, 0.01, 0.1, 0.1, 1.0, 10.0, 10.0, 6000.0]
        t = float(rng.uniform(0.0, 100.0))
        assert np.array_equal(one_call(t, y), around(t, y))


def _oscillator(t, y):
    return np.array([y[1], -0.3 * y[1] - 4.0 * y[0] + 0.2 * np.sin(t)])


def _event(function, direction):
    function.terminal, function.direction = True, direction
    return function


@pytest.mark.parametrize("method", ["LSODA", "RK45", "DOP853"])
@pytest.mark.parametrize("level", [0.7, -0.55, 5.0])
def test_the_step_loop_gives_solve_ivps_steps_samples_and_event_to_the_bit(method, level):
    """Python events and compiled bounds together: the bound at ``level`` ends the run, or the time event
    when the bound is out of reach."""
    bounds = stepping.Bounds(np.array([0, 0, 1]), np.array([1.0, -1.0, 1.0]), np.array([level, 3.0, 9.0]),
                             np.array([1.0, -1.0, 0.0]))
    python = [_event(lambda t, y: y[1] - 4.0, 1.0), _event(lambda t, y: t - 17.0, 0.0)]
    as_functions = python + [_event(bounds.function(k), float(bounds.direction[k])) for k in range(3)]
    y0, t_eval = np.array([1.2, 0.0]), np.linspace(0.0, 20.0, 81)
    options = dict(method=method, t_eval=t_eval, rtol=1e-8, atol=1e-9, max_step=0.7)
    ref = solve_ivp(_oscillator, (0.0, 20.0), y0, events=as_functions, **options)
    got = stepping.solve(_oscillator, (0.0, 20.0), y0, events=python, bounds=bounds, **options)
    assert np.array_equal(got.t, ref.t) and np.array_equal(got.y, ref.y)
    assert got.nfev == ref.nfev and got.status == ref.status and got.message == ref.message
    fired = [k for k, times in enumerate(ref.t_events) if len(times)]
    assert fired == [k for k, times in enumerate(got.t_events) if len(times)]
    for k in fired:
        assert np.array_equal(got.t_events[k], ref.t_events[k]) and np.array_equal(got.y_events[k], ref.y_events[k])
    assert fired == ([1] if level == 5.0 else [2])           # the time event when the bound is never crossed


def test_a_flight_piece_through_the_step_loop_is_solve_ivps_to_the_bit(vehicle, schedule_table):
    """The airship on a clipped density schedule with the domain bounds: the shipped flight path."""
    law = controls.applied_law(schedule_table, LIMITS)
    rhs = compiled_rhs(vehicle.params, law.vector)
    y0 = np.array([14.0, 0.05, 0.02, 0.0, 0.0, 0.0, 0.02, 0.05, 0.0, 0.0, 0.0, -3000.0])
    bounds, _ = safety_bounds()
    as_functions = [_event(bounds.function(k), float(bounds.direction[k])) for k in range(bounds.index.size)]
    options = dict(method="LSODA", t_eval=np.arange(0.0, 601.0, 1.0), rtol=1e-8, atol=1e-9, max_step=60.0)
    ref = solve_ivp(rhs, (0.0, 600.0), y0, events=as_functions, **options)
    got = stepping.solve(rhs, (0.0, 600.0), y0, bounds=bounds, **options)
    assert np.array_equal(got.t, ref.t) and np.array_equal(got.y, ref.y) and got.nfev == ref.nfev
    assert [len(t) for t in got.t_events] == [len(t) for t in ref.t_events]


def test_the_compiled_kernels_cache_is_keyed_on_the_equations_file_too():
    """numba stamps a cache with the function's own file only; the kernels compile in the equations."""
    stamp = loader.jit_twin("airship_cli.simulation.flight_kernels:phase_rates")._cache._cache_file._source_stamp
    st = os.stat(equations.__file__)
    assert (st.st_mtime, st.st_size) in stamp[1:]
    st = os.stat(controls.__file__)
    assert (st.st_mtime, st.st_size) in stamp[1:]

