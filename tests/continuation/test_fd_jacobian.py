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
