"""The compiled dense algebra of a Hopf-curve point (continuation/codim2/dense.py, issue 15's speed)
against the numpy functions it replaces (independent formulas: LAPACK solves, the plane eigenvectors
and l1 of plane.py, a Householder QR), and its ahead-of-time variants against the just-in-time
ones bit for bit."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from airship_cli.continuation.codim2 import TwoParameterEvaluator, dense
from airship_cli.continuation.codim2 import examples as ex
from airship_cli.continuation.codim2.augmented import SECOND_STEP
from airship_cli.continuation.codim2.bordered import hopf_solve, orthonormal
from airship_cli.continuation.codim2.hopf import HopfSystem
from airship_cli.continuation.codim2.plane import first_lyapunov_in_plane, plane_eigenvectors
from airship_cli.kernels import loader

RNG = np.random.default_rng(15)


def hopf_matrix(n: int, omega: float) -> np.ndarray:
    """A random n×n matrix with eigenvalues ±iω and n − 2 stable real ones."""
    T = RNG.standard_normal((n, n))
    D = np.diag(-RNG.uniform(0.3, 2.0, n))
    D[:2, :2] = [[0.0, omega], [-omega, 0.0]]
    return T @ D @ np.linalg.inv(T)


def test_bordered_solution_and_its_orthonormal_borders_match_lapack_and_qr():
    for n in (2, 5, 8, 11):
        A = RNG.standard_normal((n, n))
        kappa = float(RNG.uniform(0.1, 2.0))
        B, C = np.linalg.qr(RNG.standard_normal((n, 2)))[0], np.linalg.qr(RNG.standard_normal((n, 2)))[0]
        VW = np.empty((n + 2, 8))
        dense.hopf_bordered(A, kappa, B, C, VW)
        M = np.block([[A @ A + kappa * np.eye(n), B], [C.T, np.zeros((2, 2))]])
        rhs = np.vstack([np.zeros((n, 2)), np.eye(2)])
        x, y = np.linalg.solve(M, rhs), np.linalg.solve(M.T, rhs)
        scale = np.abs(x).max() + np.abs(y).max()
        assert np.abs(VW[:, :2] - x).max() <= 1e-13 * scale and np.abs(VW[:n, 2:4] - y[:n]).max() <= 1e-13 * scale
        assert VW[n, 2] == pytest.approx(np.abs(M[:n, :n]).max(), rel=1e-14) and VW[n + 1, 2] == 0.0
        assert VW[n + 1, 3] == 0.0
        for got, columns in ((VW[:n, 4:6], y[:n]), (VW[:n, 6:8], x[:n])):
            Q, R = np.linalg.qr(columns)
            assert np.abs(got - Q * np.sign(np.diag(R))).max() <= 1e-12
            assert np.abs(got - orthonormal(columns)).max() <= 1e-13


def test_a_singular_bordered_matrix_is_flagged_and_raises_linalg_error():
    n = 4
    A = np.zeros((n, n))
    B = C = np.zeros((n, 2))  # zero borders: M is singular
    VW = np.empty((n + 2, 8))
    dense.hopf_bordered(A, 1.0, B, C, VW)
    assert VW[n + 1, 2] == 1.0
    with pytest.raises(np.linalg.LinAlgError):
        hopf_solve(A, 1.0, B, C)


def _point():
    """A Hopf point of the Brusselator cell with its exact Jacobians (no derivatives): the system, its
    point at A = 1.3 and the pieces the kernels take."""
    a = 1.3
    ev = TwoParameterEvaluator(dataclasses.replace(ex.brusselator_cell(), derivative=None))
    X = np.array([a, (1.0 + a * a) / a, 1.0 + a * a, a])
    system = HopfSystem(ev, X, a)
    pt = system.at(np.append(X[:-1], a * a), a)
    return system, pt


def test_critical_pair_and_first_lyapunov_in_the_plane_match_the_numpy_functions():
    for n in (3, 8):
        omega = float(RNG.uniform(0.3, 2.0))
        A = hopf_matrix(n, omega)
        B, C = np.linalg.qr(RNG.standard_normal((n, 2)))[0], np.linalg.qr(RNG.standard_normal((n, 2)))[0]
        VW = np.empty((n + 2, 8))
        dense.hopf_bordered(A, omega * omega, B, C, VW)
        X, scale = RNG.standard_normal(n + 3), np.ones(n + 3)
        qp, points, dirs, eps = np.empty((2, n), complex), np.empty((n + 3, 8)), np.empty((n + 1, 8)), np.empty(2)
        assert dense.critical_pair(A, VW, X, scale, SECOND_STEP, qp, points, dirs, eps)
        q, p = plane_eigenvectors(A, VW[:n, :2], VW[:n, 2:4])
        assert np.abs(qp[0] - q).max() <= 1e-12 and np.abs(qp[1] - p).max() <= 1e-12 * np.abs(p).max()
        # l1 from random "derivatives" of the state block and products: the same as plane.py's
        DE = RNG.standard_normal((2, n, n))
        P = RNG.standard_normal((n, 8))
        j = 0
        E = np.column_stack([VW[:n, j], A @ VW[:n, j]])
        Pc = P[:, 0::2] + 1j * P[:, 1::2]
        c_qqqbar = ((Pc[:, 0::2] + Pc[:, 1::2] - 2.0 * (A @ q)[:, None]) / (eps * eps)).sum(axis=1)
        expected = first_lyapunov_in_plane(A, omega, q, p, E, (DE[0], DE[1]), c_qqqbar)
        got = dense.first_lyapunov_plane(A, omega, qp, VW, j, DE, P, eps)
        assert got == pytest.approx(expected, rel=1e-10)


def test_the_planes_of_a_neutral_saddle_hold_no_critical_pair():
    n = 4
    T = RNG.standard_normal((n, n))
    A = T @ np.diag([0.5, -0.5, -1.0, -2.0]) @ np.linalg.inv(T)   # ±0.5 real: κ = −0.25
    B, C = np.linalg.qr(RNG.standard_normal((n, 2)))[0], np.linalg.qr(RNG.standard_normal((n, 2)))[0]
    VW = np.empty((n + 2, 8))
    dense.hopf_bordered(A, -0.25, B, C, VW)
    args = (np.zeros(n + 3), np.ones(n + 3), SECOND_STEP, np.empty((2, n), complex), np.empty((n + 3, 8)),
            np.empty((n + 1, 8)), np.empty(2))
    assert not dense.critical_pair(A, VW, *args)


def test_the_hopf_jacobian_rows_equal_the_general_numpy_rows():
    system, pt = _point()
    (_, j), _ = system.entries
    fast = system._column_jacobian(pt, j)
    pt.jet = None
    general = system._full_jacobian(np.append(pt.X[:-1], pt.kappa), float(pt.X[-1]), system.entries)
    assert np.abs(fast - general).max() <= 1e-12 * np.abs(general).max()


AOT = loader.selection().module is not None


@pytest.mark.skipif(not AOT, reason="no ahead-of-time module for these sources: `make kernels` builds it")
def test_dense_kernels_aot_equal_jit_bit_for_bit():
    system, pt = _point()
    n, N = system.n, system.N
    (_, j), _ = system.entries
    twin = {name: loader.jit_twin(f"airship_cli.continuation.codim2.dense:{name}")
            for name in ("hopf_bordered", "derivative_points", "hopf_rows", "critical_pair", "first_lyapunov_plane")}
    A = hopf_matrix(8, 0.7)
    B, C = np.linalg.qr(RNG.standard_normal((8, 2)))[0], np.linalg.qr(RNG.standard_normal((8, 2)))[0]
    got, expected = np.empty((10, 8)), np.empty((10, 8))
    dense.hopf_bordered(A, 0.49, B, C, got)
    twin["hopf_bordered"](A, 0.49, B, C, expected)
    assert np.array_equal(got, expected)
    Fu, b, c = RNG.standard_normal((5, 5)), RNG.standard_normal(5), RNG.standard_normal(5)
    got, expected = np.empty((7, 2)), np.empty((7, 2))
    dense.fold_bordered(Fu, b, c, got)
    loader.jit_twin("airship_cli.continuation.codim2.dense:fold_bordered")(Fu, b, c, expected)
    assert np.array_equal(got, expected)
    outs = []
    for kernels in (dense, None):
        call = (lambda name: getattr(dense, name)) if kernels else twin.__getitem__
        VW = np.empty((n + 2, 8))
        call("hopf_bordered")(pt.A, pt.kappa, system.B, system.C, VW)
        cols, eps = np.empty((N + 2, 4)), np.empty(2)
        call("derivative_points")(pt.X, pt.A, VW, j, system.ev.scale, system._delta, cols, eps)
        out, DE = np.empty((N + 2, N + 3)), np.empty((2, n, n))
        call("hopf_rows")(pt.J, system.ev.jacobians(cols), eps, VW, j, out, DE)
        qp, points, dirs, eps2 = np.empty((2, n), complex), np.empty((N + 2, 8)), np.empty((N, 8)), np.empty(2)
        assert call("critical_pair")(pt.A, VW, pt.X, system.ev.scale, SECOND_STEP, qp, points, dirs, eps2)
        P = system.ev.directional(points, dirs)[:n]
        l1 = call("first_lyapunov_plane")(pt.A, float(np.sqrt(pt.kappa)), qp, VW, j, DE, P, eps2)
        outs.append((VW, cols, eps, out, DE, qp, points, dirs, eps2, np.array(l1)))
    for a, b in zip(*outs, strict=True):
        assert np.array_equal(a, b)


def test_first_lyapunov_by_differences_is_normal_forms_value_with_q_and_p_from_the_planes():
    """A model without a Jacobian (differences): l1 by the compiled stencils equals
    normal_form.first_lyapunov's (the same stencils; q, p by inverse iteration there, in another
    phase: the stencils' points differ, so the two agree to the differences' accuracy, ~1e-7) and the
    Brusselator's exact value to that accuracy."""
    from airship_cli.continuation.normal_form import first_lyapunov
    from tests.continuation.reference import brusselator_l1_exact
    cell = ex.brusselator_cell()
    problem = dataclasses.replace(cell, jacobian=None, derivative=None, batched_jacobian=False)
    for a in (0.7, 1.3, 2.1):
        ev = TwoParameterEvaluator(problem)
        X = np.array([a, (1.0 + a * a) / a, 1.0 + a * a, a])
        system = HopfSystem(ev, X, a)
        pt = system.at(np.append(X[:-1], a * a), a)
        got = system._difference_lyapunov(pt, a)
        assert got == pytest.approx(first_lyapunov(ev, pt.X, pt.A, a), rel=1e-6)
        assert got == pytest.approx(brusselator_l1_exact(a), rel=1e-6)


def test_difference_jacobians_are_the_evaluators_numbers_bit_for_bit():
    from airship_cli.continuation.problem import Evaluator
    cell = ex.brusselator_cell()
    ev = TwoParameterEvaluator(dataclasses.replace(cell, jacobian=None, derivative=None, batched_jacobian=False))
    Xs = np.array([[0.7, 1.3, 2.0], [2.1, 2.0, 0.4], [1.5, 2.7, 5.0], [0.7, 1.3, 2.0]])
    reference = Evaluator.jacobians(ev, Xs)          # the engine's differences (numpy)
    assert np.array_equal(ev.jacobians(Xs), reference)
    F, J = ev.f_and_jacobian(Xs[:, 0].copy())
    assert np.array_equal(J, reference[0]) and np.array_equal(F, ev.f(Xs[:, 0].copy()))


def test_directional_stencils_match_the_numpy_stencil_and_the_exact_second_derivative():
    from airship_cli.continuation.codim2.forms import MultilinearForms, central_stencil
    problem = dataclasses.replace(ex.cusp(), derivative=None)
    ev = TwoParameterEvaluator(problem)
    X = np.array([0.4, -0.3, 1.2])                    # x, a, b
    forms = MultilinearForms(ev, X)
    D = np.array([[1.0, 0.0, -2.0]])
    got = forms.directional(D, 2)
    offsets, weights = central_stencil(2)
    for j, d in enumerate(D[0]):
        if d == 0.0:
            assert got[0, j] == 0.0
            continue
        h = np.finfo(float).eps ** (1.0 / 6.0) / (abs(d) / (abs(X[0]) + ev.scale[0]))
        cols = np.repeat(X[:, None], offsets.size, axis=1)
        cols[0] += offsets * h * d
        expected = ev.f_batch(cols)[0] @ weights / h ** 2
        assert got[0, j] == pytest.approx(expected, rel=1e-13)
        assert got[0, j] == pytest.approx(-6.0 * X[0] * d * d, rel=1e-7)   # x' = a + b x − x³


def test_fold_bordered_solution_solves_both_bordered_systems():
    from airship_cli.continuation.codim2.bordered import fold_solve
    for N in (1, 4, 11):
        Fu, b, c = RNG.standard_normal((N, N)), RNG.standard_normal(N), RNG.standard_normal(N)
        sol = fold_solve(Fu, b, c)
        M = np.block([[Fu, b[:, None]], [c[None, :], np.zeros((1, 1))]])
        rhs = np.zeros(N + 1)
        rhs[N] = 1.0
        x, y = np.linalg.solve(M, rhs), np.linalg.solve(M.T, rhs)
        assert np.allclose(sol.v, x[:N], rtol=0, atol=1e-12) and sol.g == pytest.approx(x[N], abs=1e-12)
        assert np.allclose(sol.w, y[:N], rtol=0, atol=1e-12)
    with pytest.raises(np.linalg.LinAlgError):
        fold_solve(np.zeros((2, 2)), np.zeros(2), np.zeros(2))


@pytest.mark.skipif(not AOT, reason="no ahead-of-time module for these sources: `make kernels` builds it")
def test_curves_call_the_compiled_variants_themselves_and_import_no_numba():
    """The curves call each kernel's compiled variant without the loader's check of the arrays' types
    (arrays returned by compiled kernels carry a float64 dtype object that is not numpy's own, which the
    check sends to its slow lookup), and in ahead-of-time mode a Hopf curve imports no numba."""
    import subprocess
    import sys

    from airship_cli.continuation.codim2.bordered import _dense
    assert _dense().hopf_bordered is dense.hopf_bordered.variants["f8"]
    code = ("import sys, dataclasses; from airship_cli.continuation.codim2 import examples as ex, continue_hopf_curve;"
            "from airship_cli.continuation import ContinuationSettings as S;"
            "c = continue_hopf_curve(ex.brusselator_cell(), [1.0, 2.0], 2.0, 1.0, 1.0, S(max_points=5));"
            "print(len(c) > 3, 'numba' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["True", "False"]
