"""Regressions of the engine review: Hopf and branch-point detection and location in corner cases,
starts on a fold, points landing exactly on a parameter bound."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from airship_cli.continuation import (
    ContinuationSettings,
    Problem,
    continue_both_directions,
    continue_branch,
    locate,
    switch_branch,
)
from airship_cli.continuation import examples as ex
from airship_cli.continuation import testfunctions as tf
from airship_cli.errors import ConvergenceError


def only_one(points):
    assert len(points) == 1, [(p.kind, p.parameter) for p in points]
    return points[0]


def fixed_step(h: float, **kwargs) -> ContinuationSettings:
    return ContinuationSettings(initial_step=h, max_step=h, min_step=h, step_growth=1.0, **kwargs)


# -- Hopf ------------------------------------------------------------------------------------
def two_hopf(delta: float, opposite: bool) -> Problem:
    """Two decoupled Hopf normal forms (ω = 1 and 2) crossing at μ = 0 and μ = δ; the second one
    loses stability as μ decreases when ``opposite``."""
    s2 = -1.0 if opposite else 1.0

    def residual(u, mu):
        x, y, X, Y = u
        r, R, m2 = x * x + y * y, X * X + Y * Y, s2 * (mu - delta)
        return np.array([mu * x - y - x * r, x + mu * y - y * r,
                         m2 * X - 2.0 * Y - X * R, 2.0 * X + m2 * Y - Y * R])

    return Problem(residual=residual, n_unknowns=4, parameter_name="mu")


@pytest.mark.parametrize("opposite", [False, True], ids=["same-direction", "opposite-directions"])
def test_two_hopf_points_in_one_step_are_both_found(opposite):
    # ν jumps 0 → 4 (same direction) or stays 2 (opposite): neither the unstable count nor the
    # sign of the bialternate product tells that two pairs crossed
    branch = continue_branch(two_hopf(0.01, opposite), np.zeros(4), -1.0, ContinuationSettings(
        max_step=0.1, parameter_max=1.0))
    h = branch.special("H")
    assert [round(p.frequency, 9) for p in h] == [1.0, 2.0]
    assert [p.parameter for p in h] == pytest.approx([0.0, 0.01], abs=1e-9)
    assert all(p.converged for p in h)
    assert [p.lyapunov for p in h] == pytest.approx([-2.0, -1.0], rel=1e-4)


def colliding_pair(delta: float = 0.02) -> Problem:
    """A Hopf pair crossing at μ = 0 and an unstable real pair 0.5 ± √(δ − μ) that turns complex
    (Re 0.5: not a Hopf point) at μ = δ."""

    def residual(u, mu):
        x, y, X, Y = u
        r = x * x + y * y
        return np.array([mu * x - y - x * r, x + mu * y - y * r,
                         0.5 * X + Y, (delta - mu) * X + 0.5 * Y + X ** 3])

    return Problem(residual=residual, n_unknowns=4)


@pytest.mark.parametrize("step", [0.1, 0.01])
def test_a_real_pair_turning_complex_in_the_hopf_step_gives_one_hopf(step):
    branch = continue_branch(colliding_pair(), np.zeros(4), -0.05, fixed_step(
        step, parameter_max=0.3))
    h = only_one(branch.special("H"))
    assert abs(h.parameter) <= 1e-9 and h.frequency == pytest.approx(1.0, abs=1e-9)


def test_hopf_crossings_match_eigenvalues_one_to_one():
    # one pair at a; at b that pair (crossed) and a new pair from a collision, both nearest to it
    wr_a, wi_a = np.array([0.76, 0.24, -0.05, -0.05]), np.array([0.0, 0.0, 1.0, -1.0])
    wr_b, wi_b = np.array([0.5, 0.5, 0.05, 0.05]), np.array([0.17, -0.17, 1.0, -1.0])
    assert tf.hopf_crossings(wr_a, wi_a, wr_b, wi_b) == [(-0.05 + 1j, 0.05 + 1j)]
    a, b = wr_a + 1j * wi_a, wr_b + 1j * wi_b
    assert not tf.unstable_pairs_kept(tf.unstable_spectrum(a, 2), tf.unstable_spectrum(b, 4))
    # two pairs crossing in opposite directions, matched by distance
    wr_a, wi_a = np.array([0.01, 0.01, -0.01, -0.01]), np.array([1.0, -1.0, 2.0, -2.0])
    wr_b, wi_b = np.array([0.01, 0.01, -0.01, -0.01]), np.array([2.0, -2.0, 1.0, -1.0])
    assert sorted(tf.hopf_crossings(wr_a, wi_a, wr_b, wi_b), key=lambda p: p[0].imag) == [
        (0.01 + 1j, -0.01 + 1j), (-0.01 + 2j, 0.01 + 2j)]
    a, b = wr_a + 1j * wi_a, wr_b + 1j * wi_b  # one unstable pair at both: the shortcut must refuse
    assert not tf.unstable_pairs_kept(tf.unstable_spectrum(a, 2), tf.unstable_spectrum(b, 2))


def sorted_spectrum(pairs, reals) -> np.ndarray:
    """Eigenvalues as eigen_sorted gives them: by descending real part, +ω before −ω."""
    eig = np.array([z for p in pairs for z in (p, np.conj(p))] + list(reals), dtype=complex)
    return eig[np.argsort(-eig.real, kind="stable")]


@settings(max_examples=300, deadline=None)
@given(pairs=st.lists(st.complex_numbers(max_magnitude=2.0), min_size=1, max_size=6),
       reals=st.lists(st.floats(-2.0, 2.0), max_size=3), scale=st.floats(1e-4, 1.0),
       seed=st.integers(0, 2 ** 32 - 1))
def test_the_unstable_pair_shortcut_never_hides_a_crossing(pairs, reals, scale, seed):
    pairs = [complex(p.real, abs(p.imag) + 0.05) for p in pairs]
    rng = np.random.default_rng(seed)
    moved = [p + scale * complex(*rng.standard_normal(2)) for p in pairs]
    moved = [complex(p.real, abs(p.imag) + 1e-3) for p in moved]
    a, b = sorted_spectrum(pairs, reals), sorted_spectrum(moved, reals)
    spec_a, spec_b = (tf.unstable_spectrum(e, int(np.count_nonzero(e.real > 0.0))) for e in (a, b))
    if tf.unstable_pairs_kept(spec_a, spec_b):
        assert tf.pair_crossings(tf.upper_eigenvalues(a), tf.upper_eigenvalues(b)) == []


def test_a_hopf_located_twice_in_one_step_is_reported_once(monkeypatch):
    crossings = tf.pair_crossings
    monkeypatch.setattr(tf, "pair_crossings", lambda *args: 2 * crossings(*args))
    problem, u0, rho0 = ex.lorenz()
    branch = continue_branch(problem, u0, rho0, ContinuationSettings(max_step=0.5, parameter_max=30.0))
    h = only_one(branch.special("H"))
    assert abs(h.parameter - ex.LORENZ_RHO_HOPF) <= 1e-8 * ex.LORENZ_RHO_HOPF


def hopf_normal_form(a: float = -1.0) -> Problem:
    """ẋ = μx − y + a x r², ẏ = x + μy + a y r², analytic Jacobian: α = μ exactly (l1 = 2a)."""

    def residual(u, mu):
        x, y = u
        r2 = x * x + y * y
        return np.array([mu * x - y + a * x * r2, x + mu * y + a * y * r2])

    def jacobian(u, mu):
        x, y = u
        r2 = x * x + y * y
        return np.array([[mu + a * (r2 + 2 * x * x), -1.0 + 2 * a * x * y, x],
                         [1.0 + 2 * a * x * y, mu + a * (r2 + 2 * y * y), y]])

    return Problem(residual=residual, n_unknowns=2, jacobian=jacobian, parameter_name="mu")


@pytest.mark.parametrize("lam0,settings", [
    (0.0, ContinuationSettings(parameter_max=1.0)),
    (-0.5, fixed_step(0.125, parameter_max=0.5)),
    (0.5, fixed_step(0.125, parameter_min=-0.5, direction=-1)),
    (1.0, ContinuationSettings(parameter_min=0.0, direction=-1)),
], ids=["start-on-it", "grid-point-up", "grid-point-down", "last-point-on-the-bound"])
def test_hopf_with_zero_real_part_at_a_stored_point_is_reported_once(lam0, settings):
    branch = continue_branch(hopf_normal_form(), [0.0, 0.0], lam0, settings)
    assert np.any(branch.eigenvalues.real == 0.0)  # the exact zero is really stored
    h = only_one(branch.special("H"))
    assert h.parameter == 0.0 and h.converged
    assert h.frequency == pytest.approx(1.0) and h.lyapunov == pytest.approx(-2.0, rel=1e-6)


def test_hopf_signature_counts_a_zero_real_part_as_stable():
    wi = np.array([1.0, -1.0])
    assert tf.hopf_signature(np.zeros(2), wi) == tf.hopf_signature(np.full(2, -0.1), wi)


def test_a_hopf_whose_location_fails_gets_no_frequency(monkeypatch):
    monkeypatch.setattr(locate.Locator, "solve_on_plane", lambda self, c, level, guess: None)
    problem, u0, rho0 = ex.lorenz()
    branch = continue_branch(problem, u0, rho0, ContinuationSettings(max_step=0.5, parameter_max=30.0))
    h = only_one(branch.special("H"))
    assert not h.converged
    assert h.frequency is None and h.period is None and h.lyapunov is None


def test_a_failed_location_trial_is_retried_inside_the_bracket(monkeypatch):
    solve, calls = locate.Locator.solve_on_plane, []

    def first_trial_fails(self, c, level, guess):
        calls.append(level)
        return None if len(calls) == 1 else solve(self, c, level, guess)

    monkeypatch.setattr(locate.Locator, "solve_on_plane", first_trial_fails)
    problem, u0, rho0 = ex.lorenz()
    branch = continue_branch(problem, u0, rho0, ContinuationSettings(max_step=0.5, parameter_max=30.0))
    h = only_one(branch.special("H"))
    assert h.converged and abs(h.parameter - ex.LORENZ_RHO_HOPF) <= 1e-8 * ex.LORENZ_RHO_HOPF
    assert h.frequency == pytest.approx(9.6245300637, abs=1e-9)


# -- branch points ---------------------------------------------------------------------------
def transcritical() -> Problem:
    """F = λx − x²: the branches x = 0 and x = λ cross at the origin."""
    return Problem(residual=lambda u, lam: np.array([lam * u[0] - u[0] ** 2]), n_unknowns=1)


START_POINTS = [round(float(x), 2) for x in np.linspace(-1.0, -0.3, 15)]


@pytest.mark.parametrize("x0", START_POINTS)
def test_switching_at_a_transcritical_point_gives_the_trivial_branch(x0):
    problem = transcritical()
    branch = continue_branch(problem, [x0], x0, ContinuationSettings(parameter_max=1.0))
    bp = only_one(branch.special("BP"))
    np.testing.assert_allclose(bp.tangent, [math.sqrt(0.5), math.sqrt(0.5)], atol=1e-6)
    other = switch_branch(problem, branch, bp, ContinuationSettings(
        parameter_min=-1.0, parameter_max=1.0))
    assert np.abs(other.unknowns[:, 0]).max() < 1e-8
    assert other.parameter.max() == pytest.approx(1.0)


@pytest.mark.parametrize("x0", START_POINTS)
def test_branch_point_location_converges_at_a_double_root(x0):
    # the plane through the BP cuts both branches there: Newton on it converges only linearly
    problem = transcritical()
    branch = continue_branch(problem, [x0], x0, ContinuationSettings(parameter_max=1.0))
    bp = only_one(branch.special("BP"))
    assert abs(bp.parameter) <= 1e-10 and np.abs(bp.unknowns).max() <= 1e-10
    assert bp.converged and bp.precision <= 1e-10
    other = switch_branch(problem, branch, bp, ContinuationSettings(
        parameter_min=-1.0, parameter_max=1.0, direction=-1))
    assert np.abs(other.unknowns[:, 0]).max() < 1e-8
    assert other.parameter.min() == pytest.approx(-1.0)


# -- start points ----------------------------------------------------------------------------
def test_a_start_exactly_on_a_fold_is_accepted():
    problem, _, _ = ex.fold()
    branch = continue_branch(problem, [1.0], ex.FOLD_R, ContinuationSettings(max_points=20))
    assert branch.n_points == 20 and branch.parameter[0] == ex.FOLD_R
    down, up = continue_both_directions(problem, [1.0], ex.FOLD_R, ContinuationSettings(max_points=20))
    assert down.n_points == up.n_points == 20
    assert down.unknowns[-1, 0] * up.unknowns[-1, 0] < 1.0  # one goes each way from x = 1
    for b in (branch, down, up):
        x, r = b.unknowns[:, 0], b.parameter
        assert np.abs(r * np.exp(x) - x).max() <= 1e-9
    quadratic = Problem(residual=lambda u, lam: np.array([lam - u[0] ** 2]), n_unknowns=1,
                        jacobian=lambda u, lam: np.array([[-2.0 * u[0], 1.0]]))
    branch = continue_branch(quadratic, [0.0], 0.0, ContinuationSettings(max_points=10))
    assert branch.n_points == 10 and np.all(branch.parameter[1:] > 0.0)


def test_a_start_exactly_on_a_branch_point_still_raises():
    problem, _, _ = ex.lorenz(nontrivial=False)
    with pytest.raises(ConvergenceError, match="branch point"):
        continue_branch(problem, np.zeros(3), 1.0, ContinuationSettings(max_points=10))


# -- parameter bounds ------------------------------------------------------------------------
@pytest.mark.parametrize("lam0,settings,bound", [
    (-0.5, fixed_step(0.125, parameter_max=0.5), 0.5),
    (0.5, fixed_step(0.125, parameter_min=-0.5, direction=-1), -0.5),
])
def test_a_point_landing_exactly_on_the_bound_ends_the_branch_once(lam0, settings, bound):
    flat = Problem(residual=lambda u, lam: np.array([u[0]]), n_unknowns=1)  # u = 0: steps in λ only
    branch = continue_branch(flat, [0.0], lam0, settings)
    np.testing.assert_allclose(branch.parameter, np.linspace(lam0, bound, 9), atol=1e-15)
    assert branch.parameter[-1] == bound


def test_a_start_on_the_bound_moving_outward_gives_one_point():
    line = Problem(residual=lambda u, lam: np.array([u[0] - lam]), n_unknowns=1)
    branch = continue_branch(line, [1.0], 1.0, ContinuationSettings(parameter_max=1.0))
    assert len(branch) == 1 and branch.parameter[0] == 1.0
