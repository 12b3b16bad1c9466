"""Finite-difference Jacobians of batched problems: one residual call on the whole stencil, with the
numbers of the column-by-column differences (steps δ·(|X_j| + scale_j))."""

from __future__ import annotations

import numpy as np
import pytest

from airship_cli.continuation import Problem
from airship_cli.continuation.problem import Evaluator


def _counting_problem(calls: list, scales=None) -> Problem:
    def residual(u, lam):
        calls.append(np.shape(u))
        x, y, z = u[0], u[1], u[2]
        return np.stack([10.0 * (y - x), x * (lam - z) - y, np.exp(0.1 * x) * y - 2.5 * np.sin(z)])

    return Problem(residual=residual, n_unknowns=3, batched=True, unknown_scales=scales)


def _by_columns(ev: Evaluator, residual, X: np.ndarray, central: bool) -> np.ndarray:
    """The differences one column at a time (the reference)."""
    h = ev.fd_step * (np.abs(X) + ev.scale)
    out = np.empty((3, X.size))
    for j in range(X.size):
        plus, minus = X.copy(), X.copy()
        plus[j] += h[j]
        minus[j] -= h[j]
        if central:
            out[:, j] = (residual(plus[:-1], plus[-1]) - residual(minus[:-1], minus[-1])) / (plus[j] - minus[j])
        else:
            out[:, j] = (residual(plus[:-1], plus[-1]) - residual(X[:-1], X[-1])) / (plus[j] - X[j])
    return out


@pytest.mark.parametrize("central", [True, False])
def test_fd_jacobian_is_one_batched_call_with_the_numbers_of_column_differences(central):
    calls: list = []
    problem = _counting_problem(calls, scales=(1.0, 2.0, 0.5))
    ev = Evaluator(problem, central_differences=central)
    X = np.array([1.3, -0.7, 2.2, 4.0])
    f0 = ev.f(X)
    calls.clear()
    J = ev.jacobian(X, f0)
    assert calls == [(3, 8 if central else 4)]
    np.testing.assert_array_equal(J, _by_columns(ev, problem.residual, X, central))
    # against the derivatives: central O(h²) ≈ 1e-10, forward O(h) ≈ 1e-7
    x, y, z, lam = X
    exact = np.array([[-10.0, 10.0, 0.0, 0.0], [lam - z, -1.0, -x, x],
                      [0.1 * np.exp(0.1 * x) * y, np.exp(0.1 * x), -2.5 * np.cos(z), 0.0]])
    np.testing.assert_allclose(J, exact, atol=1e-9 if central else 1e-6)


def test_fd_jacobian_of_an_extended_vector_of_another_length_uses_its_own_stencil():
    """The codim-2 evaluators difference X = [u, p1, p2] (one entry longer) with the same evaluator code."""
    calls: list = []
    problem = _counting_problem(calls)
    ev = Evaluator(problem)
    X = np.array([1.3, -0.7, 2.2, 4.0])
    J4 = ev.jacobian(X)
    ev.scale = np.append(ev.scale, 1.0)

    def residual3(u, lam):     # a residual of [x, y, z, ρ] and a second parameter μ that it ignores
        return problem.residual(u[:3], u[3])

    ev._residual = residual3
    J5 = ev.jacobian(np.append(X, 9.0))
    assert J5.shape == (3, 5)
    np.testing.assert_array_equal(J5[:, :4], J4)
    np.testing.assert_array_equal(J5[:, 4], 0.0)


def test_fd_jacobian_at_a_second_point_has_the_numbers_of_a_fresh_evaluator_and_leaves_the_first_alone():
    """The stencil's columns live in a buffer of the evaluator, refilled at every call: a Jacobian at a new
    point (and at another length of X) is that of a new evaluator, and an earlier result is not touched."""
    calls: list = []
    problem = _counting_problem(calls, scales=(1.0, 2.0, 0.5))
    ev = Evaluator(problem)
    X1, X2 = np.array([1.3, -0.7, 2.2, 4.0]), np.array([-0.2, 3.1, 0.0, -1.5])
    J1 = ev.jacobian(X1)
    kept = J1.copy()
    J2 = ev.jacobian(X2)
    np.testing.assert_array_equal(J2, Evaluator(problem).jacobian(X2))
    np.testing.assert_array_equal(J1, kept)
    np.testing.assert_array_equal(ev.jacobian(X1), kept)


def _rounding_tolerance(ev: Evaluator, X: np.ndarray, magnitude: float) -> np.ndarray:
    """Per column, the error bound of a central difference of a function at most quadratic in each unknown
    (no truncation error: the third derivative along each unknown is 0): both values rounded to within
    a few ε·magnitude (the size of the terms summed), divided by the step 2h_j; a factor 10 for the sums."""
    h = ev.fd_step * (np.abs(X) + ev.scale)
    return 10.0 * np.finfo(float).eps * magnitude / (2.0 * h)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_fd_jacobians_of_the_reference_problems_equal_their_analytic_jacobians_to_rounding(seed):
    """Lorenz and the Brusselator chain (N = 8) differenced by the engine against their hand-written
    Jacobians at random points: both are at most quadratic in each unknown, so the central difference is
    exact but for rounding (bound: :func:`_rounding_tolerance`)."""
    from airship_cli.continuation import examples as ex

    rng = np.random.default_rng(seed)
    lorenz, u0, rho0 = ex.lorenz(rho0=2.0)
    chain, v0, b0 = ex.brusselator_chain(8)
    # the size of the terms summed, for m = max|X_j|: σ|y| + |x||ρ| + |x||y| ≤ 10(1 + m)² (Lorenz);
    # x²y + B|x| + A + (D/h²)·3|x| ≤ 2(1 + m)³ (the chain: D/h² = 0.016·49 < 1, A ≤ 1.2)
    for problem, X, magnitude in (
            (lorenz, np.append(u0, rho0) + rng.uniform(-3.0, 3.0, 4), lambda m: 10.0 * (1.0 + m) ** 2),
            (chain, np.append(v0, b0) + rng.uniform(-0.5, 0.5, 17), lambda m: 2.0 * (1.0 + m) ** 3)):
        differenced = Problem(residual=problem.residual, n_unknowns=problem.n_unknowns, batched=True)
        ev = Evaluator(differenced)
        J = ev.jacobian(X)
        exact = problem.jacobian(X[:-1], X[-1])
        err = np.abs(J - exact)
        bound = _rounding_tolerance(ev, X, magnitude(np.max(np.abs(X))))
        assert np.all(err <= bound[None, :]), (problem.parameter_name, err.max())
        assert err.max() < 1e-7     # the bound itself is small: h ≈ 6e-6·(|X| + 1)


def test_fd_jacobian_of_an_integer_point_is_that_of_the_same_point_in_floats():
    problem = _counting_problem([], scales=(1.0, 2.0, 0.5))
    ev = Evaluator(problem)
    np.testing.assert_array_equal(ev.jacobian(np.array([1, -2, 3, 4])), ev.jacobian(np.array([1.0, -2.0, 3.0, 4.0])))
