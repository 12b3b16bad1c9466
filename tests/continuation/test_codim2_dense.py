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
