"""Engine behaviour: API contracts, stop reasons, events, state-block stability, properties."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from airship_cli.continuation import (
    Branch,
    BranchPoint,
    ContinuationSettings,
    Evaluator,
    Event,
    Problem,
    StopReason,
    continue_both_directions,
    continue_branch,
    correct,
    iter_branch,
    tangent,
)
from airship_cli.continuation import examples as ex
from airship_cli.continuation import testfunctions as tf
from airship_cli.errors import ConvergenceError
from tests.continuation.reference import brusselator_l1_exact


def residual_norm(problem: Problem, branch: Branch) -> float:
    return max(float(np.max(np.abs(problem.residual(u, lam))))
               for u, lam in zip(branch.unknowns, branch.parameter, strict=True))


def assert_points_solve(problem: Problem, branch: Branch, tol: float = 1e-10) -> None:
    """Each stored point is within the corrector tolerance of a solution: the corrector bounds
    the weighted error max_j |ΔX_j| / (|X_j| + scale_j) by ``tol``, so the residual is at most
    ‖[F_u F_λ]‖∞ · tol · (‖X‖∞ + 1); a factor 10 covers the contraction estimate."""
    ev = Evaluator(problem)
    for u, lam in zip(branch.unknowns, branch.parameter, strict=True):
        X = np.append(u, lam)
        bound = 10.0 * tol * np.abs(ev.fd_jacobian(X)).sum(axis=1).max() * (np.abs(X).max() + 1.0)
        assert np.abs(problem.residual(u, lam)).max() <= bound


def only_one(points):
    assert len(points) == 1, [(p.kind, p.parameter) for p in points]
    return points[0]


# -- start ---------------------------------------------------------------------------------
def test_correct_converges_from_a_rough_guess_and_reports():
    problem, u0, rho = ex.lorenz(rho0=10.0)
    u, info = correct(problem, u0 * 1.3, rho)
    np.testing.assert_allclose(u, u0, rtol=1e-12)
    assert info.converged and info.residual_norm < 1e-10 and info.iterations >= 2


def test_correct_raises_convergence_error_with_residual_norm():
    problem = Problem(residual=lambda u, lam: u * u + 1.0 + lam, n_unknowns=1)
    with pytest.raises(ConvergenceError) as err:
        correct(problem, [0.3], 0.0, ContinuationSettings(start_max_iter=10))
    assert err.value.residual_norm is not None and err.value.residual_norm > 0.5
    assert "residual norm" in str(err.value)


def test_initial_tangent_in_both_directions():
    problem, u0, r0 = ex.fold()
    t_plus, t_minus = tangent(problem, u0, r0, 1), tangent(problem, u0, r0, -1)
    np.testing.assert_allclose(t_plus, -t_minus)
    assert t_plus[-1] > 0 and np.linalg.norm(t_plus) == pytest.approx(1.0)
    down, up = continue_both_directions(problem, u0, r0, ContinuationSettings(
        initial_step=0.05, max_points=10))
    assert np.all(np.diff(down.parameter) < 0) and np.all(np.diff(up.parameter) > 0)


# -- settings and problem validation ---------------------------------------------------------
@pytest.mark.parametrize("kwargs", [
    dict(initial_step=0.0), dict(min_step=0.2, initial_step=0.1), dict(max_step=0.001),
    dict(direction=0), dict(parameter_min=1.0, parameter_max=0.0), dict(max_points=0),
    dict(newton_tol=-1.0), dict(max_turn_angle=4.0), dict(step_shrink=1.5),
    dict(events=(Event("a", lambda u, lam: 0.0), Event("a", lambda u, lam: 1.0))),
    dict(events=("not an event",)), dict(block_size=0),
])
def test_invalid_settings_raise_value_error(kwargs):
    with pytest.raises(ValueError):
        ContinuationSettings(**kwargs)


@pytest.mark.parametrize("kwargs", [
    dict(n_unknowns=0), dict(n_unknowns=2, n_states=3), dict(n_unknowns=2, unknown_names=("a",)),
    dict(n_unknowns=2, unknown_names=("a", "a")), dict(n_unknowns=1, unknown_scales=(0.0,)),
])
def test_invalid_problem_raises_value_error(kwargs):
    with pytest.raises(ValueError):
        Problem(residual=lambda u, lam: u, **kwargs)


def test_event_kind_must_not_shadow_builtin_kinds():
    with pytest.raises(ValueError):
        Event("x", lambda u, lam: 0.0, kind="H")


# -- iteration, callback, counts ------------------------------------------------------------
def test_iterator_yields_every_point_and_exposes_the_branch():
    problem, u0, rho = ex.lorenz()
    s = ContinuationSettings(initial_step=0.3, max_step=0.5, max_points=30, parameter_max=30.0)
    run = iter_branch(problem, u0, rho, s)
    points = list(run)
    branch = run.branch
    assert isinstance(branch, Branch) and len(points) == len(branch)
    assert all(isinstance(p, BranchPoint) for p in points)
    assert [p.index for p in points] == list(range(len(branch)))
    seen = []
    again = continue_branch(problem, u0, rho, s, callback=seen.append)
    assert len(seen) == len(again) and again.stop_reason is StopReason.MAX_POINTS
    assert again.n_points == 30 and again.n_function_evals > 0 and again.n_newton_iterations > 0
    specials = [p for p in points if p.special is not None]
    assert [p.special.kind for p in specials] == [s.kind for s in branch.special_points]


def test_eigenvalues_sorted_by_descending_real_part():
    problem, u0, b0 = ex.brusselator_chain(8)
    branch = continue_branch(problem, u0, b0, ContinuationSettings(
        initial_step=0.05, max_step=0.05, max_points=60))
    re = branch.eigenvalues.real
    assert np.all(np.diff(re, axis=1) <= 0)
    assert np.array_equal(branch.n_unstable, np.count_nonzero(re > 0, axis=1))


# -- stop reasons ----------------------------------------------------------------------------
def circle_problem() -> Problem:
    return Problem(residual=lambda u, lam: u * u + lam * lam - 1.0, n_unknowns=1, batched=True,
                   unknown_names=("x",), parameter_name="mu")


def test_closed_branch_is_detected_and_both_folds_located():
    branch = continue_branch(circle_problem(), [1.0], 0.0, ContinuationSettings(
        initial_step=0.1, max_step=0.2, max_points=500))
    assert branch.stop_reason is StopReason.CLOSED_BRANCH
    folds = sorted(p.parameter for p in branch.special("LP"))
    assert len(folds) == 2 and folds[0] == pytest.approx(-1.0, abs=1e-10)
    assert folds[1] == pytest.approx(1.0, abs=1e-10)
    assert branch.n_points < 80


def test_failure_at_minimum_step_is_the_stop_reason():
    # beyond λ = 1 the residual is finite but has no root (u² + 1): the corrector fails on finite values
    problem = Problem(residual=lambda u, lam: u - lam if lam < 1.0 else u * u + 1.0, n_unknowns=1)
    branch = continue_branch(problem, [0.0], 0.0, ContinuationSettings(
        initial_step=0.1, min_step=1e-4, max_step=0.1, max_points=1000))
    assert branch.stop_reason is StopReason.MIN_STEP
    assert 0.99 < branch.parameter[-1] < 1.0
    assert "minimum step" in branch.message


def test_a_corrector_failing_on_nan_at_the_minimum_step_stops_non_finite():
    """New-user trial 6: a model NaN beyond λ = 1 stopped as MIN_STEP with no word of NaN; docs/results.md
    promises NON_FINITE (the points before kept)."""
    problem = Problem(residual=lambda u, lam: u - lam if lam < 1.0 else u * np.nan, n_unknowns=1)
    branch = continue_branch(problem, [0.0], 0.0, ContinuationSettings(
        initial_step=0.1, min_step=1e-4, max_step=0.1, max_points=1000))
    assert branch.stop_reason is StopReason.NON_FINITE
    assert 0.99 < branch.parameter[-1] < 1.0 and np.isfinite(branch.unknowns).all()
    assert "non-finite values (NaN or inf) beyond" in branch.message


def test_parameter_min_bound_reached_exactly_going_down():
    problem, u0, rho = ex.lorenz(rho0=20.0)
    branch = continue_branch(problem, u0, rho, ContinuationSettings(
        initial_step=0.2, max_step=0.5, direction=-1, parameter_min=3.0, max_points=500))
    assert branch.stop_reason is StopReason.PARAMETER_MIN
    assert branch.parameter[-1] == pytest.approx(3.0, abs=1e-10)


# -- events ----------------------------------------------------------------------------------
def test_user_event_located_and_recorded_with_its_kind():
    problem, u0, rho = ex.lorenz()
    event = Event("x_is_5", lambda u, lam: u[0], kind="SAT", value=5.0)
    branch = continue_branch(problem, u0, rho, ContinuationSettings(
        initial_step=0.3, max_step=0.5, parameter_max=30.0, events=(event,)))
    sat = branch.special("SAT")
    assert len(sat) == 1 and sat[0].name == "x_is_5" and sat[0].converged
    assert sat[0].unknowns[0] == pytest.approx(5.0, abs=1e-9)
    assert sat[0].parameter == pytest.approx(1.0 + 25.0 / ex.LORENZ_BETA, abs=1e-8)
    assert branch.stop_reason is StopReason.PARAMETER_MAX


def test_stopping_event_ends_the_branch_at_the_event():
    problem, u0, rho = ex.lorenz()
    event = Event("x_is_5", lambda u, lam: u[0] - 5.0, kind="SAT", stop=True)
    branch = continue_branch(problem, u0, rho, ContinuationSettings(
        initial_step=0.3, max_step=0.5, parameter_max=30.0, events=(event,)))
    assert branch.stop_reason is StopReason.EVENT
    assert branch.special_mask[-1] and branch.unknowns[-1, 0] == pytest.approx(5.0, abs=1e-9)


# -- stability from the state block only, neutral saddles ------------------------------------
def controlled_cell(k: float = 0.1) -> Problem:
    """Brusselator cell with a freed 'control' c and the constraint c = k(B − 1)."""

    def residual(u, b):
        x, y, c = u[0], u[1], u[2]
        return np.array([1.0 - (b + 1.0) * x + x * x * y + c, b * x - x * x * y, c - k * (b - 1.0)])

    return Problem(residual=residual, n_unknowns=3, n_states=2, batched=True,
                   unknown_names=("x", "y", "c"), parameter_name="B", unknown_scales=(1.0, 1.0, 0.1))


def test_stability_and_hopf_use_only_the_state_block_with_frozen_controls():
    k = 0.1
    z = (0.8 - math.sqrt(0.64 - 0.04)) / 0.02  # B − 1 = (1 + k(B − 1))², see the docstring
    b_hopf, x_hopf = 1.0 + z, 1.0 + k * z
    problem = controlled_cell(k)
    branch = continue_branch(problem, [1.0, 1.0, 0.0], 1.0, ContinuationSettings(
        initial_step=0.05, max_step=0.1, max_points=100, parameter_max=3.0))
    assert branch.eigenvalues.shape[1] == 2
    h = [p for p in branch.special_points if p.kind == "H"]
    assert len(h) == 1
    assert abs(h[0].parameter - b_hopf) <= 1e-8 * b_hopf
    assert h[0].frequency == pytest.approx(x_hopf, abs=1e-8)
    # frozen control: the open-loop cell with A = x*, whose Hopf coefficient is known exactly
    assert h[0].lyapunov == pytest.approx(brusselator_l1_exact(x_hopf), rel=1e-5)
    assert_points_solve(problem, branch)


def test_neutral_saddle_is_not_reported_as_hopf():
    def residual(u, lam):
        return np.array([u[0] + u[1] ** 2, (lam - 1.0) * u[1] + u[0] ** 2])

    problem = Problem(residual=residual, n_unknowns=2, batched=True)
    branch = continue_branch(problem, [0.0, 0.0], -0.5, ContinuationSettings(
        initial_step=0.05, max_step=0.1, parameter_max=0.5))
    assert branch.special_points == []
    # the bialternate test function does change sign there (eigenvalues 1 and λ − 1)
    signs = {tf.hopf_signature(e.real, e.imag)[0] for e in branch.eigenvalues}
    assert signs == {-1, 1}
    assert np.all(branch.n_unstable == 1)


def test_branch_point_located_when_a_trial_lands_exactly_on_it():
    # linear determinant along the trivial Lorenz branch: the first secant trial is the BP itself
    problem, u0, _ = ex.lorenz(nontrivial=False)
    branch = continue_branch(problem, u0, 0.5, ContinuationSettings(
        initial_step=0.25, max_step=0.25, max_points=5))
    bp = branch.special("BP")
    assert len(bp) == 1 and bp[0].converged and bp[0].parameter == pytest.approx(1.0, abs=1e-12)


def test_finite_difference_steps_follow_each_unknowns_scale():
    """Mixed scales (V ~ 15, angle ~ 0.01, rate ~ 1e-3): the fold is found as with exact
    derivatives and the convergence norm is not dominated by the large component."""
    s_v, s_a, s_r = 15.0, 0.01, 1e-3

    def residual(u, r):
        x = u[0] / s_v
        return np.stack([s_v * (r * np.exp(x) - x), u[1] - s_a * x, u[2] - s_r * x * x])

    problem = Problem(residual=residual, n_unknowns=3, batched=True,
                      unknown_scales=(s_v, s_a, s_r))
    branch = continue_branch(problem, [0.0, 0.0, 0.0], 0.0, ContinuationSettings(
        initial_step=0.05, max_step=2.0, max_points=60))
    lp = only_one(branch.special("LP"))
    assert abs(lp.parameter - ex.FOLD_R) <= 1e-8
    np.testing.assert_allclose(lp.unknowns, [s_v, s_a, s_r], rtol=1e-5)
    assert_points_solve(problem, branch)


def test_non_batched_problem_gives_the_same_hopf():
    s, b = ex.LORENZ_SIGMA, ex.LORENZ_BETA
    problem = Problem(residual=lambda u, rho: np.array(
        [s * (u[1] - u[0]), u[0] * (rho - u[2]) - u[1], u[0] * u[1] - b * u[2]]), n_unknowns=3)
    _, u0, rho0 = ex.lorenz()
    branch = continue_branch(problem, u0, rho0, ContinuationSettings(
        initial_step=0.3, max_step=0.5, parameter_max=30.0))
    h = branch.special("H")
    assert len(h) == 1 and abs(h[0].parameter - ex.LORENZ_RHO_HOPF) <= 1e-8 * ex.LORENZ_RHO_HOPF
    assert h[0].lyapunov > 0


# -- properties ------------------------------------------------------------------------------
def cusp_problem(a: float) -> Problem:
    return Problem(residual=lambda u, lam: u ** 3 - a * u - lam, n_unknowns=1, batched=True,
                   jacobian=lambda u, lam: np.array([[3 * u[0] ** 2 - a, -1.0]]))


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(a=st.floats(0.2, 3.0), step=st.floats(0.01, 0.3), block=st.sampled_from([1, 8]))
def test_every_stored_point_solves_the_equations(a, step, block):
    problem = cusp_problem(a)
    u0 = -math.sqrt(a) - 0.5
    branch = continue_branch(problem, [u0], u0 ** 3 - a * u0, ContinuationSettings(
        initial_step=step, max_step=max(step, 0.3), max_points=300, block_size=block,
        parameter_min=-10.0, parameter_max=10.0))
    assert_points_solve(problem, branch)
    folds = branch.special("LP")
    lam_fold = 2.0 * (a / 3.0) ** 1.5
    assert len(folds) == 2
    assert sorted(p.parameter for p in folds) == pytest.approx([-lam_fold, lam_fold], abs=1e-8)
    assert all(p.converged for p in folds)


@settings(max_examples=10, deadline=None)
@given(step=st.floats(0.05, 0.4), n=st.integers(8, 30))
def test_reversing_direction_retraces_the_branch(step, n):
    problem, u0, r0 = ex.fold()
    s = ContinuationSettings(initial_step=step, max_step=step, max_points=n)
    forward = continue_branch(problem, u0, r0, s)
    end_u, end_r = forward.unknowns[-1], forward.parameter[-1]
    back_dir = -1 if forward.tangents[-1][-1] > 0 else 1
    back = continue_branch(problem, end_u, end_r, ContinuationSettings(
        initial_step=step, max_step=step, max_points=500, direction=back_dir,
        parameter_min=-0.1))
    # the way back passes through the forward start and every forward point lies on it
    xs, rs = back.unknowns[:, 0], back.parameter
    assert np.min(np.hypot(xs - u0[0], rs - r0)) < step
    assert np.all(np.abs(rs - xs * np.exp(-xs)) < 1e-9)
    assert len(back.special("LP")) >= len(forward.special("LP"))
    for lp_f in forward.special("LP"):
        lp_b = min(back.special("LP"), key=lambda p: abs(p.parameter - lp_f.parameter))
        assert abs(lp_b.parameter - lp_f.parameter) <= 1e-8
        assert (lp_b.n_unstable_before, lp_b.n_unstable_after) == (lp_f.n_unstable_after,
                                                                  lp_f.n_unstable_before)


@pytest.mark.parametrize("a,step,block", [(1.543388672191296, 0.25, 8), (2.0, 0.2401039662558883, 8),
                                          (1.0, 0.25, 1)])
def test_chord_error_estimate_is_not_fooled_near_a_fold(a, step, block):
    # regression: a curvature predictor off the corrector's hyperplane and a chord matrix with a
    # stale last row made the first contraction estimate 100x too optimistic near the folds
    problem = cusp_problem(a)
    u0 = -math.sqrt(a) - 0.5
    branch = continue_branch(problem, [u0], u0 ** 3 - a * u0, ContinuationSettings(
        initial_step=step, max_step=max(step, 0.3), max_points=300, block_size=block,
        parameter_min=-10.0, parameter_max=10.0))
    assert_points_solve(problem, branch)
