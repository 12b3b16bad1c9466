"""The first Lyapunov coefficient where the Hopf pair has split into two real eigenvalues (a Hopf curve's
point next to a Bogdanov–Takens point, κ = ω² > 0 but the rounded Jacobian's eigenvalues real, as on the
CSTR's Hopf curve of the new-user trial, issue 15): undefined, reported as NaN, without a numpy warning."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from airship_cli.continuation.normal_form import first_lyapunov
from airship_cli.continuation.problem import Evaluator, Problem


def _evaluator(eps2: float) -> Evaluator:
    """x' = y + x³, y' = eps2·x − x y: the Jacobian at 0 has eigenvalues ±√eps2 (a real pair for eps2 > 0)."""
    def residual(u, lam):
        x, y = u
        return np.array([y + x ** 3, eps2 * x - x * y])

    return Evaluator(Problem(residual=residual, n_unknowns=2))


def test_first_lyapunov_is_nan_and_silent_where_the_pair_is_real():
    eps = 1.6e-6   # the trial's: eigenvalues ±1.6e-6 where the curve's κ gave ω = 5.7e-6
    ev = _evaluator(eps * eps)
    X = np.zeros(3)
    A = ev.jacobian(X)[:2, :2]
    assert np.all(np.abs(np.linalg.eigvals(A).imag) == 0.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert math.isnan(first_lyapunov(ev, X, A, 5.7e-6))


def test_first_lyapunov_is_defined_where_the_pair_is_complex():
    """The same system with the pair ±i (eps2 = −1). In Guckenheimer–Holmes form (y → −y: x' = −y + x³,
    y' = x − xy) their planar coefficient is a = (f_xxx + f_xyy + g_xxy + g_yyy)/16 + (f_xy(f_xx + f_yy)
    − g_xy(g_xx + g_yy) − f_xx g_xx + f_yy g_yy)/(16ω) = 6/16; with ⟨q, q⟩ = 1, l1 = 2a/ω = 3/4."""
    ev = _evaluator(-1.0)
    X = np.zeros(3)
    A = ev.jacobian(X)[:2, :2]
    assert first_lyapunov(ev, X, A, 1.0) == pytest.approx(0.75, rel=1e-7)
