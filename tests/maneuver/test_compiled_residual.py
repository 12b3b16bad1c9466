"""The constrained residual and its Jacobian by the compiled trim equations (model.equations.trim_*)
against their numpy assembly (the dynamics by the compiled model, the constraint rows by the numpy gaps
of maneuver.constraints): the same numbers, one call per point."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from airship_cli.maneuver import problem as mprob
from airship_cli.maneuver.stability import _state_block
from airship_cli.model import state_jacobian
from airship_cli.resources import scenarios_dir
from airship_cli.scenario import load_scenario

SHIPPED = ["level_turn.yaml", "straight_level.yaml", "ascend_speed.yaml", "ascend_helical.yaml",
           "descend_helical.yaml", "envelopes/straight_level_density.yaml", "envelopes/ascend_min_time_gamma.yaml"]
POINT = np.array([14.0, 0.05, -0.1, 0.01, 0.02, 0.03, 0.05, 0.04, 0.3, 0.05, 0.02, 0.01, 0.1])


def _layout(name: str):
    return mprob.build_problem(load_scenario(scenarios_dir() / name)).layout


def _points(rng, n: int, k: int = 4) -> np.ndarray:
    return POINT[:n, None] * (1.0 + 0.1 * rng.normal(size=(n, k)))


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_scenarios_run_the_compiled_residual_with_the_numpy_numbers_bit_for_bit(name):
    layout = _layout(name)
    mp = mprob.build_problem(load_scenario(scenarios_dir() / name))
    assert mprob.trim_spec(layout) is not None
    old = mprob._numpy_residual(layout)
    old_jacobian = mprob.complex_step_jacobian(old)
    n = mp.problem.n_unknowns
    lam = float(mp.scenario.parameter.start)
    U = _points(np.random.default_rng(0), n)
    L = lam * (1.0 + 0.01 * np.arange(U.shape[1]))
    assert np.array_equal(mp.problem.residual(U, L), old(U, L))
    for j in range(U.shape[1]):
        u = U[:, j].copy()
        assert np.array_equal(mp.problem.residual(u, float(L[j])), old(u, float(L[j])))
        assert np.array_equal(mp.problem.jacobian(u, float(L[j])), old_jacobian(u, float(L[j])))


ROW_SETS = [("gamma", "mu", "turn_rate"), ("turn_radius", "thrust", "power"), ("beta", "power", "mu")]


@pytest.mark.parametrize("names", ROW_SETS)
@pytest.mark.parametrize("swept", [None, 0, 2])
@pytest.mark.parametrize("second", [None, mprob.SecondSlot("density"), mprob.SecondSlot("control", 4),
                                    mprob.SecondSlot("constraint", 1)])
def test_every_constraint_row_kind_agrees_with_its_numpy_gap(names, swept, second):
    """Real columns bit for bit; complex columns (the complex-step Jacobians) to rounding: the
    compiled complex division and cos/sin of a complex target round differently from numpy's."""
    base = _layout("level_turn.yaml")
    rows = tuple(mprob._constraint_row(name, 0.1 * (i + 1), swept == i) for i, name in enumerate(names))
    kind = "control" if swept is None else "constraint"
    layout = dataclasses.replace(base, rows=rows, parameter_kind=kind,
                                 parameter_index=base.parameter_index if kind == "control" else -1)
    spec = mprob.trim_spec(layout, second)
    assert spec is not None
    old, new = mprob._numpy_residual(layout, second), mprob._compiled_residual(spec, second is not None)
    rng = np.random.default_rng(1)
    U = _points(rng, 11)
    params = [0.3 * (1.0 + 0.1 * rng.normal(size=U.shape[1]))]
    if second is not None:
        params.append(0.07 * (1.0 + 0.1 * rng.normal(size=U.shape[1])))
    assert np.array_equal(new(U, *params), old(U, *params))
    for j in range(U.shape[1]):
        one = [float(p[j]) for p in params]
        assert np.array_equal(new(U[:, j].copy(), *one), old(U[:, j].copy(), *one))
    packed = np.vstack([U, *params]).astype(complex)
    Z = np.repeat(packed[:, :1], packed.shape[0], axis=1)
    Z[np.arange(Z.shape[0]), np.arange(Z.shape[0])] += 1e-30j
    a, b = new(Z[:11], *Z[11:]), old(Z[:11], *Z[11:])
    np.testing.assert_allclose(a.real, b.real, rtol=1e-15, atol=1e-16)
    np.testing.assert_allclose(a.imag / 1e-30, b.imag / 1e-30, rtol=1e-14, atol=1e-15)


def test_the_compiled_jacobian_is_the_complex_step_of_every_row_kind():
    base = _layout("level_turn.yaml")
    rows = tuple(mprob._constraint_row(name, 0.1 * (i + 1), False)
                 for i, name in enumerate(("gamma", "turn_rate", "turn_radius")))
    layout = dataclasses.replace(base, rows=rows)
    new = mprob._compiled_jacobian(mprob.trim_spec(layout))
    old = mprob.complex_step_jacobian(mprob._numpy_residual(layout))
    np.testing.assert_allclose(new(POINT[:11], 0.3), old(POINT[:11], 0.3), rtol=1e-14, atol=1e-15)
    assert new(POINT[:11], 0.3).shape == (11, 12)


def test_non_smooth_output_rows_and_the_altitude_keep_the_numpy_residual():
    base = _layout("level_turn.yaml")
    output_row = dataclasses.replace(base, rows=(*base.rows[:2], mprob._constraint_row("C_L", 0.1, False)))
    assert mprob.trim_spec(output_row) is None
    assert mprob.trim_spec(dataclasses.replace(base, parameter_kind="altitude")) is None
    assert mprob.trim_spec(base, mprob.SecondSlot("altitude")) is None
    assert mprob.trim_spec(base, mprob.SecondSlot("density")) is not None


def test_the_altitude_modes_state_block_is_the_models_state_jacobian_bit_for_bit():
    vehicle = _layout("level_turn.yaml").vehicle
    rng = np.random.default_rng(3)
    x = POINT[:8, None] * (1.0 + 0.1 * rng.normal(size=(8, 5)))
    controls = np.array([0.3, 0.05, 0.02, 0.01, 0.0])[:, None] + 0.01 * rng.normal(size=(5, 5))
    density = 0.075 * (1.0 + 0.1 * rng.normal(size=5))
    assert np.array_equal(_state_block(x, controls, density, vehicle),
                          state_jacobian(x, controls, density, vehicle)[:, :8])
