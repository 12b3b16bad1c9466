"""A plane solve whose iterate leaves the model's domain (the residual turns NaN) fails as a trial:
it returns None, never the NaN point as a solution (new-user trial, tilt sweep down to V = 0)."""

from __future__ import annotations

import math

import numpy as np

from airship_cli.continuation import ContinuationSettings
from airship_cli.continuation.locate import Locator
from airship_cli.continuation.problem import Evaluator, Problem

X_DOMAIN = 0.5   # the toy model x' = r·eˣ − x is "defined" for x < X_DOMAIN only


def _cut_fold() -> Problem:
    def residual(u, r):
        return np.where(u < X_DOMAIN, r * np.exp(u) - u, np.nan)

    def jacobian(u, r):
        e = math.exp(u[0])
        return np.array([[r * e - 1.0, e]]) if u[0] < X_DOMAIN else np.full((1, 2), np.nan)

    return Problem(residual=residual, n_unknowns=1, n_states=1, jacobian=jacobian, batched=True)


def _locator() -> Locator:
    return Locator(Evaluator(_cut_fold()), ContinuationSettings(parameter_min=-10.0, parameter_max=10.0))


def test_a_plane_solve_whose_iterate_leaves_the_domain_fails_as_a_trial():
    # plane r = 1/e: the only root is x = 1 (the fold), outside the domain; the guess x = 0.6 is outside too
    loc = _locator()
    c = np.array([0.0, 1.0])
    assert loc.solve_on_plane(c, math.exp(-1.0), np.array([0.6, math.exp(-1.0)])) is None


def test_a_plane_solve_inside_the_domain_still_converges_to_the_root():
    # plane r = 0.2: the root of 0.2·eˣ = x below 0.5 is x = −W(−0.2) = 0.2591711018190737
    loc = _locator()
    sol = loc.solve_on_plane(np.array([0.0, 1.0]), 0.2, np.array([0.2, 0.2]))
    assert sol is not None
    X = sol[0]
    assert abs(X[0] - 0.2591711018190737) < 1e-10
    assert abs(0.2 * math.exp(X[0]) - X[0]) < 1e-12
