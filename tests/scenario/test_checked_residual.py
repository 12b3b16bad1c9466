"""The residual the engine calls for a generic model (``CheckedFunction.residual``): F(u, λ) = f(u, params
with the swept parameter set to λ), as float64, with the checks of the model function inlined (issue 14:
no dict copy, no class call, no conversion of a float64 result), and every failure still naming
``model.function`` and where it was evaluated."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from airship_cli.examples import models
from airship_cli.maneuver.problem import build_problem
from airship_cli.resources import scenarios_dir
from airship_cli.scenario import scenario_from_text
from airship_cli.scenario.callables import CheckedFunction, ModelFunctionError

PARAMS = {"sigma": 10.0, "rho": 2.0, "beta": 8.0 / 3.0}
X = np.array([1.5, -0.5, 2.0])


def _residual(function, name="rho"):
    return CheckedFunction(function, "m.py:f").residual(dict(PARAMS), name)


def test_checked_residual_returns_the_models_float64_array_itself_with_the_swept_parameter_set():
    seen = []

    def f(x, p):
        seen.append(dict(p))
        return models.lorenz(x, p)

    out = _residual(f)(X, 7.5)
    np.testing.assert_array_equal(out, models.lorenz(X, {**PARAMS, "rho": 7.5}))
    assert seen == [{"sigma": 10.0, "rho": 7.5, "beta": 8.0 / 3.0}]
    kept = np.zeros(3)
    assert _residual(lambda x, p: kept)(X, 2.0) is kept       # nothing converted, nothing copied


@pytest.mark.parametrize("dtype", [np.int64, np.float32, np.int8])
def test_checked_residual_converts_other_numeric_results_to_float64(dtype):
    out = _residual(lambda x, p: np.array([1, 2, 3], dtype=dtype))(X, 2.0)
    assert out.dtype == np.float64
    np.testing.assert_array_equal(out, [1.0, 2.0, 3.0])
    listed = _residual(lambda x, p: [1.0, 2.0, 3.0])(X, 2.0)
    assert type(listed) is np.ndarray and listed.dtype == np.float64


def test_checked_residual_gives_the_model_a_new_dict_at_every_call():
    """A model that keeps or changes the dict it got changes neither later calls nor the kept dicts."""
    kept = []

    def f(x, p):
        kept.append(p)
        out = np.array([p["rho"], p["sigma"], p.get("extra", 0.0)])
        p["sigma"] = -1.0          # changes its own copy only
        p["extra"] = 5.0
        return out

    residual = _residual(f)
    np.testing.assert_array_equal(residual(X, 3.0), [3.0, 10.0, 0.0])
    np.testing.assert_array_equal(residual(X, 4.0), [4.0, 10.0, 0.0])
    assert kept[0] is not kept[1] and kept[0]["rho"] == 3.0 and kept[1]["rho"] == 4.0


def _boom(x, p):
    raise RuntimeError("boom")


def _exits(x, p):
    raise SystemExit(3)


@pytest.mark.parametrize("function, words", [
    (_boom, "raised RuntimeError: boom"),
    (_exits, "called sys.exit(3)"),
    (lambda x, p: np.zeros(2), "returned shape (2,), expected (3,)"),
    (lambda x, p: None, "returned None, expected an array of numbers of shape (3,)"),
    (lambda x, p: np.array(["a", "b", "c"]), "returned a ndarray of <U1"),
])
def test_checked_residual_names_the_model_function_and_the_point_when_it_fails(function, words):
    with pytest.raises(ModelFunctionError) as failure:
        _residual(function)(X, 2.5)
    message = str(failure.value)
    assert message.startswith(f"model.function 'm.py:f' {words}"), message
    assert "(at x = [1.5, -0.5, 2], sigma = 10, rho = 2.5, beta = 2.66667)" in message
    assert "batched" not in message


def test_checked_residual_of_a_batched_call_says_it_was_batched():
    with pytest.raises(ModelFunctionError, match=r"returned shape \(3,\), expected \(3, 4\).*it was called "
                                                 r"batched \(model.batched: true\)"):
        _residual(lambda x, p: np.zeros(3))(np.ones((3, 4)), np.full(4, 2.0))


def test_keyboard_interrupt_in_the_model_passes_through_the_checked_residual():
    def interrupted(x, p):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        _residual(interrupted)(X, 2.0)


def _lorenz_scenario():
    path = scenarios_dir() / "examples" / "lorenz.yaml"
    return scenario_from_text(path.read_text(), str(path), path.parent)


def test_the_generic_problem_calls_the_model_through_the_checked_residual_and_a_plain_callable_too():
    scenario = _lorenz_scenario()
    residual = build_problem(scenario).problem.residual
    expected = models.lorenz(X, {**scenario.system.parameters, "rho": 6.0})
    np.testing.assert_array_equal(residual(X, 6.0), expected)
    columns, lam = np.repeat(X[:, None], 4, axis=1), np.linspace(2.0, 5.0, 4)
    batched = residual(columns, lam)
    for j in range(4):
        np.testing.assert_array_equal(batched[:, j], models.lorenz(X, {**scenario.system.parameters,
                                                                        "rho": lam[j]}))
    plain = dataclasses.replace(scenario, system=dataclasses.replace(scenario.system, function=models.lorenz))
    np.testing.assert_array_equal(build_problem(plain).problem.residual(X, 6.0), expected)


def test_the_shipped_lorenz_gives_the_numbers_of_np_stack_on_one_point_and_on_columns():
    """examples/models.lorenz returns np.array of its expressions (faster on one point than np.stack,
    issue 14): the same numbers, shape (3,) for (3,) and (3, k) for (3, k)."""
    def stacked(x, p):
        return np.stack([p["sigma"] * (x[1] - x[0]), x[0] * (p["rho"] - x[2]) - x[1],
                         x[0] * x[1] - p["beta"] * x[2]])

    rng = np.random.default_rng(4)
    columns = rng.uniform(-20.0, 20.0, (3, 6))
    params = {**PARAMS, "rho": rng.uniform(0.0, 30.0, 6)}
    one = models.lorenz(columns[:, 0], PARAMS)
    assert one.shape == (3,) and one.dtype == np.float64
    np.testing.assert_array_equal(one, stacked(columns[:, 0], PARAMS))
    many = models.lorenz(columns, params)
    assert many.shape == (3, 6)
    np.testing.assert_array_equal(many, stacked(columns, params))
    z = columns[:, 0] + 1e-30j          # complex in, complex out (a complex step through the model works)
    assert models.lorenz(z, PARAMS).dtype == np.complex128
