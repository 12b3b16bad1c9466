"""What a point of a fold or Hopf curve computes and from how many calls (issue 15's speed): one
call of F with its Jacobian per corrector iterate, the Jacobian's derivatives in one batched call,
the first Lyapunov coefficient from them (no eigen-solve, no stencils of its own), each piece
against an independent value."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from airship_cli.continuation import ContinuationSettings
from airship_cli.continuation.codim2 import (
    TwoParameterEvaluator,
    TwoParameterProblem,
    continue_fold_curve,
    continue_hopf_curve,
)
from airship_cli.continuation.codim2 import examples as ex
from airship_cli.continuation.codim2.hopf import HopfSystem
from airship_cli.continuation.codim2.plane import plane_eigenvectors
from tests.continuation.reference import brusselator_l1_exact

STEP = 1e-30


def settings(**kw) -> ContinuationSettings:
    base = dict(initial_step=0.05, max_step=0.1, max_points=80)
    base.update(kw)
    return ContinuationSettings(**base)


def complex_step_brusselator(counts: dict | None = None) -> TwoParameterProblem:
    """The Brusselator cell with its value and Jacobian from one complex-step call and
    Jacobian-vector products by complex steps (as the airship curves), no derivatives."""
    cell = ex.brusselator_cell()
    counts = {} if counts is None else counts

    def count(name):
        counts[name] = counts.get(name, 0) + 1

    def residual(u, b, a):
        count("residual")
        return cell.residual(u, b, a)

    def value_and_jacobian(u, b, a):
        count("value_and_jacobian")
        Z = np.array([u[0], u[1], b, a], dtype=complex)[:, None] + 1j * STEP * np.eye(4)
        out = cell.residual(Z[:2], Z[2], Z[3])
        return out[:, 0].real.copy(), out.imag / STEP

    def jacobian(u, b, a):  # batched: (k, N, N + 2) for columns
        count("jacobian")
        if np.ndim(u) == 1:
            return cell.jacobian(u, b, a)
        b, a = np.broadcast_to(b, u.shape[1:]), np.broadcast_to(a, u.shape[1:])
        return np.array([cell.jacobian(u[:, k], b[k], a[k]) for k in range(u.shape[1])])

    def directional(u, b, a, v):
        count("directional")
        return cell.residual(u + 1j * STEP * v, b, a).imag / STEP

    return TwoParameterProblem(residual=residual, n_unknowns=2, jacobian=jacobian, batched=True,
                               batched_jacobian=True, value_and_jacobian=value_and_jacobian, directional=directional,
                               parameter_names=("B", "A"))


def on_curve(a: float) -> np.ndarray:
    """X = [x, y, B, A] on the Brusselator's Hopf curve B = 1 + A² (equilibrium (A, B/A))."""
    return np.array([a, (1.0 + a * a) / a, 1.0 + a * a, a])


@pytest.mark.parametrize("a", [0.7, 1.0, 2.3])
def test_first_lyapunov_from_the_jacobian_derivatives_matches_the_exact_brusselator_value(a):
    exact = brusselator_l1_exact(a)
    for problem in (dataclasses.replace(ex.brusselator_cell(), derivative=None), complex_step_brusselator()):
        ev = TwoParameterEvaluator(problem)
        system = HopfSystem(ev, on_curve(a), a)
        U = np.append(on_curve(a)[:-1], a * a)
        assert system.lyapunov_test(U, a) == pytest.approx(exact, rel=1e-7)


def test_plane_eigenvectors_are_the_critical_eigenvectors_of_any_basis_of_the_planes():
    rng = np.random.default_rng(3)
    omega = 1.7
    T = rng.standard_normal((5, 5))
    D = np.zeros((5, 5))
    D[:2, :2] = [[0.0, omega], [-omega, 0.0]]
    D[2:, 2:] = np.diag([-1.0, -2.0, -0.5])
    A = T @ D @ np.linalg.inv(T)
    V = T[:, :2] @ rng.standard_normal((2, 2))            # any basis of the right plane
    W = np.linalg.inv(T).T[:, :2] @ rng.standard_normal((2, 2))  # and of the left one
    q, p = plane_eigenvectors(A, V, W)
    scale = np.linalg.norm(A)  # residuals to rounding of A's entries
    assert np.linalg.norm(A @ q - 1j * omega * q) <= 1e-14 * scale
    assert np.linalg.norm(A.T @ p + 1j * omega * p) <= 1e-14 * scale * np.linalg.norm(p)
    assert np.vdot(q, q).real == pytest.approx(1.0, abs=1e-14)
    assert abs(np.vdot(p, q) - 1.0) <= 1e-12 and abs(q.real @ q.imag) <= 1e-14
    D[:2, :2] = [[0.5, 0.0], [0.0, -0.5]]  # a neutral saddle: no critical pair
    assert plane_eigenvectors(T @ D @ np.linalg.inv(T), V, W) is None


def test_hopf_curve_point_calls_the_model_once_per_corrector_iterate_and_once_for_its_derivatives():
    counts: dict = {}
    curve = continue_hopf_curve(complex_step_brusselator(counts), [1.0, 2.0], 2.0, 1.0, 1.0,
                                settings(initial_step=0.02, max_step=0.02, max_points=40, parameter_max=3.0))
    B, A = curve.parameters.T
    assert np.max(np.abs(B - 1.0 - A * A)) <= 1e-8 and curve.n_points == 40
    assert "residual" not in counts  # F comes with the Jacobian of every corrector iterate
    # per regular point: the Jacobian's derivatives in one batched call and one call of products for
    # l1 (plus the start's choice of the equations); one value_and_jacobian per corrector iterate
    # and per accepted point, at most 4 corrector iterates
    assert counts["jacobian"] <= curve.n_points + 3
    assert counts["directional"] == curve.n_points
    assert curve.n_points <= counts["value_and_jacobian"] <= 5 * curve.n_points


def test_evaluator_gives_value_and_difference_jacobian_from_one_batched_call():
    cell = ex.brusselator_cell()
    calls = []

    def residual(u, b, a):
        calls.append(np.shape(u))
        return cell.residual(u, b, a)

    ev = TwoParameterEvaluator(TwoParameterProblem(residual=residual, n_unknowns=2, batched=True))
    X = on_curve(1.3)
    F, J = ev.f_and_jacobian(X)
    assert calls == [(2, 9)]  # 2·4 central differences and X
    assert np.array_equal(F, ev.f(X)) and np.array_equal(J, ev.jacobian(X))
    assert np.max(np.abs(J - cell.jacobian(X[:2], X[2], X[3]))) <= 1e-9


def test_gh_and_cp_without_derivatives_from_exact_jacobians():
    """Analytic Jacobians, no derivatives: l1 from the Jacobian's derivatives places the Bautin GH
    (l1 = 2β2) at 0 to its accuracy; the cusp test from the derivative the Jacobian takes places CP."""
    bautin = continue_hopf_curve(dataclasses.replace(ex.bautin(), derivative=None), [0.0, 0.0], 0.0, -1.0, 1.0,
                                 settings(parameter_min=-1.0, parameter_max=1.0))
    (gh,) = [p for p in bautin.points if p.kind == "GH"]
    assert abs(gh.parameters[0]) <= 1e-8 and abs(gh.parameters[1]) <= 1e-7
    assert gh.coefficients["l2"] == pytest.approx(-4.0, rel=1e-4)
    cusp = continue_fold_curve(dataclasses.replace(ex.cusp(), derivative=None), [1.0], -2.0, 3.0,
                               settings(max_step=0.2, parameter_min=-1.0, parameter_max=3.0, direction=-1))
    (cp,) = [p for p in cusp.points if p.kind == "CP"]
    assert max(abs(v) for v in cp.parameters) <= 1e-8
    assert cp.coefficients["c"] == pytest.approx(-1.0, abs=1e-6)


def test_hopf_equations_are_one_column_of_g_so_the_jacobian_differentiates_along_two_directions():
    """Both equations are entries g_0j, g_1j of one column of G: the extended Jacobian's rows need
    A differentiated along v_j and A v_j only, four Jacobians (one batched call) per point."""
    problem = ex.brusselator_cell()
    batches: list[int] = []
    jacobian = problem.jacobian

    def counted(u, b, a):
        if np.ndim(u) == 2:
            batches.append(u.shape[1])
            b, a = np.broadcast_to(b, u.shape[1:]), np.broadcast_to(a, u.shape[1:])
            return np.array([jacobian(u[:, k], b[k], a[k]) for k in range(u.shape[1])])
        return jacobian(u, b, a)

    ev = TwoParameterEvaluator(dataclasses.replace(problem, jacobian=counted, batched_jacobian=True))
    system = HopfSystem(ev, on_curve(1.2), 1.2)
    (i0, j0), (i1, j1) = system.entries
    assert j0 == j1 and {i0, i1} == {0, 1}
    batches.clear()
    U = np.append(on_curve(1.2)[:-1], 1.44)
    rows = system.jacobian(U, 1.2)
    assert batches == [4]  # X ± ε v_j, X ± ε A v_j
    # the rows against central differences of the two equations themselves
    h = 1e-6
    X = np.append(U, 1.2)
    for k in range(X.size):
        Xp, Xm = X.copy(), X.copy()
        Xp[k] += h
        Xm[k] -= h
        d = (system.residual(Xp[:-1], Xp[-1]) - system.residual(Xm[:-1], Xm[-1])) / (2 * h)
        assert np.allclose(rows[:, k], d, rtol=1e-6, atol=1e-7)


def test_zero_hopf_and_double_hopf_tests_at_engine_points_equal_their_own_eigen_solve():
    """ZH and HH at the engine's analysed points come from the engine's eigenvalues (no second
    eigen-solve): the same values as the tests computed from the state block."""
    rng = np.random.default_rng(5)
    problem = ex.brusselator_cell()
    ev = TwoParameterEvaluator(problem)
    system = HopfSystem(ev, on_curve(0.8), 0.8)
    zh, hh = system.spectrum_events()

    class Record:  # the fields of the engine's PointRecord these events read
        def __init__(self, X, eigenvalues):
            self.X, self.eigenvalues = X, eigenvalues

    for a in (0.8, 1.1, 1.9):
        U = np.append(on_curve(a)[:-1], a * a) + 1e-3 * rng.standard_normal(4)
        A = system.state_matrix(U, a)
        rec = Record(np.append(U, a), np.linalg.eigvals(A)[::-1])
        assert zh.evaluate(rec, None) == pytest.approx(system.zero_hopf_test(U, a), rel=1e-12)
        assert hh.evaluate(rec, None) == pytest.approx(system.double_hopf_test(U, a), rel=1e-12, abs=1e-15)


def test_orthonormal_borders_are_the_q_of_qr_with_a_positive_diagonal():
    from airship_cli.continuation.codim2.bordered import orthonormal
    rng = np.random.default_rng(7)
    near = np.column_stack([np.ones(5), np.ones(5) + 1e-9 * np.arange(5)])  # nearly dependent columns
    for V, tol in ((rng.standard_normal((8, 2)), 1e-14), (near, 1e-7)):
        Q, R = np.linalg.qr(V)
        expected = Q * np.sign(np.diag(R))
        assert np.max(np.abs(orthonormal(V) - expected)) <= tol
        assert np.max(np.abs(orthonormal(V).T @ orthonormal(V) - np.eye(2))) <= 4e-15
    dependent = np.column_stack([np.arange(4.0), 2 * np.arange(4.0)])  # falls back to QR, stays finite
    assert np.isfinite(orthonormal(dependent)).all()


def test_hopf_bordered_solution_solves_both_bordered_systems():
    from airship_cli.continuation.codim2.bordered import hopf_solve
    rng = np.random.default_rng(11)
    n, kappa = 6, 0.9
    A = rng.standard_normal((n, n))
    B, C = np.linalg.qr(rng.standard_normal((n, 2)))[0], np.linalg.qr(rng.standard_normal((n, 2)))[0]
    sol = hopf_solve(A, kappa, B, C)
    M = np.block([[A @ A + kappa * np.eye(n), B], [C.T, np.zeros((2, 2))]])
    rhs = np.vstack([np.zeros((n, 2)), np.eye(2)])
    x, y = np.linalg.solve(M, rhs), np.linalg.solve(M.T, rhs)
    assert np.allclose(sol.V, x[:n], rtol=0, atol=1e-13) and np.allclose(sol.G, x[n:], rtol=0, atol=1e-13)
    assert np.allclose(sol.W, y[:n], rtol=0, atol=1e-13)
    assert sol.a2_max == pytest.approx(np.abs(A @ A + kappa * np.eye(n)).max(), rel=1e-14)


def test_curve_bound_events_are_events_on_an_unknown_tested_with_the_others_at_once():
    """The p1 bounds of a curve are events on the unknown U[N] (as the branch's limits on states and
    freed controls), so the engine tests them with the other plain events in one array operation;
    their values are those of the former functions U[N] − bound."""
    from airship_cli.continuation.codim2.curve import bound_events
    from airship_cli.continuation.detectors import Event, EventSet, event_detectors
    low, high = bound_events(3, (-0.5, 2.0), "p1")
    assert (low.unknown, low.value, high.unknown, high.value) == (3, -0.5, 3, 2.0)
    assert low.stop and high.stop and low.kind == high.kind == "BOUND"
    X = np.array([0.1, 0.2, 0.3, 0.7, 9.0])
    assert low.test(X, None, None) == 0.7 + 0.5 and high.test(X, None, None) == 0.7 - 2.0
    kappa_zero = Event("BT", kind="BT", stop=True, unknown=3)
    (grouped,) = event_detectors((low, high, kappa_zero, Event("x", lambda u, lam: 1.0)), 4)
    assert isinstance(grouped, EventSet)


def test_an_undefined_first_lyapunov_coefficient_repeats_the_last_value_so_no_gh_is_looked_for(monkeypatch):
    """Next to a BT the rounded critical pair can be real (ω computed as 0) and l1 is NaN: the GH test
    function repeats its last value there instead of handing the engine a NaN (issue 15, CSTR trial)."""
    ev = TwoParameterEvaluator(dataclasses.replace(ex.brusselator_cell(), derivative=None))
    system = HopfSystem(ev, on_curve(1.0), 1.0)
    U = np.append(on_curve(1.0)[:-1], 1.0)
    defined = system.lyapunov_test(U, 1.0)
    assert defined == pytest.approx(brusselator_l1_exact(1.0), rel=1e-7)
    monkeypatch.setattr(system, "_first_lyapunov", lambda pt: float("nan"))
    U2 = np.append(on_curve(1.1)[:-1], 1.21)
    assert system.lyapunov_test(U2, 1.1) == defined
