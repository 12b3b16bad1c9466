"""Newton solvers: the start correction at fixed λ, the pseudo-arclength corrector, tangents.

All vectors are extended, X = [u, λ]. Convergence is judged in the weighted max-norm
``max_j |ΔX_j| / (|X_j| + scale_j)`` so that no component of mixed-scale states dominates.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ConvergenceError
from ..kernels.lapack import lapack  # scipy.linalg.lapack's routines, without importing scipy.linalg
from .problem import Evaluator, Problem
from .result import CorrectionInfo
from .settings import ContinuationSettings

# The chord error estimate θ/(1−θ)·‖ΔX‖ rests on a contraction rate measured from two steps;
# near folds it can be optimistic by an order of magnitude, so it must beat the tolerance by this.
SAFETY = 0.1

_dgetrf = lapack.dgetrf
_dgetrs = lapack.dgetrs


def _fail(ev: Evaluator, message: str, residual: float, iterations: int) -> ConvergenceError:
    return ConvergenceError(message, residual_norm=float(residual), iterations=iterations)


def residual_ratio(g: np.ndarray, A: np.ndarray, X: np.ndarray, scale: np.ndarray) -> float:
    """max_i |g_i| / Σ_j |A_ij| (|X_j| + scale_j): the residual g of the system with Jacobian A at X
    relative to the one a weighted error of 1 (in the norm max_j |ΔX_j| / (|X_j| + scale_j))
    could leave to first order. At most ``tol``: X solves the system to within ``tol`` as far as
    its residual can tell, also where A is singular in some direction (a fold, a branch point)."""
    bound = np.abs(A) @ (np.abs(X) + scale)
    return float(np.max(np.abs(g) / np.maximum(bound, 1e-300)))


def newton_fixed_parameter(ev: Evaluator, X: np.ndarray, tol: float,
                           max_iter: int) -> tuple[np.ndarray, CorrectionInfo]:
    """Newton on F(u, λ) = 0 in u at the fixed λ = X[-1], with a backtracking line search.

    A guess whose residual is already within ``tol`` (:func:`residual_ratio` with [F_u F_λ]) is
    returned at once (0 iterations), before F_u is factorised: it may be singular there, as at a
    fold, where the point is still a regular start for pseudo-arclength continuation."""
    N = ev.N
    X = np.array(X, dtype=float)
    lam = X[-1]
    at = f"{ev.problem.parameter_name} = {ev.problem.describe_parameter(lam, '.10g')}"   # as messages write it
    nfev0 = ev.n_function_evals
    f = ev.f_checked(X)
    res = float(np.max(np.abs(f)))
    for it in range(1, max_iter + 1):
        if not math.isfinite(res):
            raise _fail(ev, f"the residual is not finite at {at}", res, it - 1)
        J = ev.jacobian(X, f)
        if it == 1 and residual_ratio(f, J, X, ev.scale) <= tol:
            return X, CorrectionInfo(iterations=0, residual_norm=res,
                                     n_function_evals=ev.n_function_evals - nfev0)
        lu, piv, info = _dgetrf(J[:, :N])
        if info > 0:
            raise _fail(ev, f"singular Jacobian in Newton at {at} (residual norm "
                            f"{res:.3e}); is the guess at a fold or branch point?", res, it)
        du, _ = _dgetrs(lu, piv, f)
        w = ev.weights(X)[:N]
        t = 1.0
        while True:
            trial = X.copy()
            trial[:N] -= t * du
            f_new = ev.f(trial)
            res_new = float(np.max(np.abs(f_new)))
            if res_new <= (1.0 - 1e-4 * t) * res or t < 1.0 / 64 or res_new <= 1e-300:
                break
            t *= 0.5
        X, f, res = trial, f_new, res_new
        ev.n_newton_iterations += 1
        if t * float(np.max(np.abs(du) * w)) <= tol and math.isfinite(res):
            return X, CorrectionInfo(iterations=it, residual_norm=res,
                                     n_function_evals=ev.n_function_evals - nfev0)
    raise _fail(ev, f"Newton did not converge at {at}: residual norm {res:.3e} "
                    f"after {max_iter} iterations", res, max_iter)


def correct(problem: Problem, u_guess, lam0: float,
            settings: ContinuationSettings | None = None) -> tuple[np.ndarray, CorrectionInfo]:
    """Newton-correct ``u_guess`` at the fixed parameter ``lam0``.

    Returns the corrected unknowns and a :class:`CorrectionInfo`; raises
    :class:`~airship_cli.errors.ConvergenceError` (with ``residual_norm``) when Newton fails.
    """
    settings = settings or ContinuationSettings()
    u = np.asarray(u_guess, dtype=float).reshape(-1)
    if u.shape != (problem.n_unknowns,):
        raise ValueError(f"u_guess has {u.size} values for {problem.n_unknowns} unknowns")
    if not (np.all(np.isfinite(u)) and math.isfinite(lam0)):
        raise ValueError("u_guess and lam0 must be finite")
    ev = Evaluator(problem, central_differences=settings.central_differences, fd_step=settings.fd_step)
    X, info = newton_fixed_parameter(ev, np.append(u, float(lam0)), settings.newton_tol,
                                     settings.start_max_iter)
    return X[:-1], info


def factor_bordered(J: np.ndarray, row: np.ndarray):
    """LU factors of [J; rowᵀ] (``(N+1, N+1)``), or None when singular."""
    N = J.shape[0]
    A = np.empty((N + 1, N + 1), order="F")   # LAPACK's order: factorised in place, not copied first
    A[:N] = J
    A[N] = row
    lu, piv, info = _dgetrf(A, overwrite_a=1)
    return None if info > 0 else (lu, piv)


def tangent_from_factors(factors, e_last: np.ndarray) -> tuple[np.ndarray, float]:
    """Unit tangent from the factors of [J; cᵀ], and 1/‖z‖ (= cos of the turn when c is a unit
    tangent, since cᵀz = 1). The tangent satisfies cᵀt > 0."""
    z = _dgetrs(factors[0], factors[1], e_last)[0]
    c = 1.0 / math.sqrt(z.dot(z))
    z *= c
    return z, c


def null_tangent(J: np.ndarray, direction: int) -> np.ndarray:
    """Unit null vector of the ``(N, N+1)`` matrix J, oriented so that sign(dλ) = direction (or,
    when dλ ≈ 0, so that its largest component has that sign)."""
    _, _, vt = np.linalg.svd(J)
    t = vt[-1].copy()
    key = t[-1] if abs(t[-1]) > 1e-10 else t[np.argmax(np.abs(t))]
    return -t if key * direction < 0 else t


def arclength_corrector(ev: Evaluator, X0: np.ndarray, t0: np.ndarray, h: float, factors,
                        tol: float, max_iter: int, reuse: bool, curvature: np.ndarray | None = None):
    """Pseudo-arclength Newton/chord corrector from the predictor X0 + h·t0 (+ h²/2·curvature,
    a higher-order predictor when the change of the tangent per unit step is known; it must be
    orthogonal to t0).

    Solves F(X) = 0, t0ᵀ(X − X0) = h. With ``reuse`` it starts from ``factors``, the LU of a
    bordered Jacobian [J(X0); cᵀ] whose null vector is t0 (any last row c with cᵀt0 ≠ 0), and
    refreshes the Jacobian only when the contraction estimate is poor; each step solves with
    [J(X0); t0ᵀ] exactly. It stops when the error estimate θ/(1−θ)·‖ΔX‖ (θ the
    contraction rate) is below ``SAFETY·tol`` or ‖ΔX‖ itself is below ``tol``, in the weighted
    2-norm ‖ΔX ⊙ w‖₂ (w_j = 1/(|X_j| + scale_j)), which bounds the weighted max-norm. Returns
    ``(X, iterations, theta)`` or None on failure.
    """
    N = ev.N
    X = X0 + h * t0
    if curvature is not None:  # orthogonal to t0: the predictor lies on the hyperplane
        X += (0.5 * h * h) * curvature
    w = ev.weights(X0)
    # The hyperplane row of the right-hand side stays 0: every step keeps t0ᵀΔX = 0. The factors'
    # last row c may be an older tangent; as their null vector is t0, y − (t0ᵀy)·t0 turns the
    # solution y with [J; cᵀ] into the one with [J; t0ᵀ] (adding a multiple of t0 keeps J y; on
    # refreshed factors, with c = t0, t0ᵀy is 0 to rounding).
    g = np.zeros(N + 1)
    fresh = False
    if not reuse or factors is None:
        factors, fresh = None, True
    prev = theta = math.inf
    residual, u = ev.problem.residual, X[:-1]  # X is updated in place: u stays its view
    for it in range(1, max_iter + 1):
        ev.n_function_evals += 1
        g[:N] = residual(u, X[-1])
        if factors is None:
            factors = factor_bordered(ev.jacobian(X, g[:N]), t0)
            if factors is None:
                return None
        dx = _dgetrs(factors[0], factors[1], g)[0]
        dx -= t0.dot(dx) * t0     # ndarray.dot: the numbers of @, with less call overhead
        X -= dx
        dx *= w
        nrm = math.sqrt(dx.dot(dx))  # weighted 2-norm, never below the weighted max-norm
        if not nrm < math.inf:  # also catches NaN
            break
        if it > 1:
            theta = nrm / prev
        if nrm <= tol or (it > 1 and theta < 1.0 and theta * nrm <= SAFETY * tol * (1.0 - theta)):
            ev.n_newton_iterations += it
            return X, it, theta
        if it > 1 and theta >= 1.0 and fresh:
            break
        if not reuse:
            factors = None
        elif it > 1 and theta > 0.25 and not fresh:
            factors, fresh = None, True  # slow chord: refresh the Jacobian at this iterate
        prev = nrm
    ev.n_newton_iterations += it
    return None
