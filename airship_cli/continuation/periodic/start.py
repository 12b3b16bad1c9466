"""Starting cycles: from a Hopf point (the normal-form prediction) and from a settled trajectory.

From a Hopf point (x₀, λ₀) with frequency ω, eigenvector q (A q = iωq, ⟨q, q⟩ = 1) and first
Lyapunov coefficient l₁, the normal form ż = (μ(λ) + iω) z + ω l₁ z|z|² has the cycle
|z|² = −μ/(ω l₁): x(t) ≈ x₀ + 2|z| Re(q e^{iωt}). The first cycle is predicted at λ₀ + δλ, with
|δλ| = ``offset`` and the sign of −l₁/μ'(λ₀) (the side where the cycles exist: the unstable side
of the equilibrium for l₁ < 0, its stable side for l₁ > 0), of radius |z| = √(−μ'δλ/(ω l₁)),
then corrected at that fixed λ.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.interpolate import CubicSpline

from ...errors import ConvergenceError
from ..normal_form import first_lyapunov, hopf_eigenvectors
from ..problem import Evaluator, Problem
from .collocation import pack, phase_row
from .mesh import Mesh
from .problem import CycleProblem
from .result import HopfNormalForm
from .settings import CycleSettings
from .solver import CyclePoint, correct_fixed_parameter, finish_point


def _equilibrium(problem: CycleProblem, x: np.ndarray, lam: float) -> np.ndarray:
    """Newton on f(x, λ) = 0 at fixed λ (dense: n is small)."""
    x = np.array(x, dtype=float)
    for _ in range(30):
        f = problem.f(x[:, None], lam)[:, 0]
        dx = np.linalg.solve(problem.dfdx(x[:, None], lam)[0], f)
        x -= dx
        if np.max(np.abs(dx) / (1.0 + np.abs(x))) < 1e-13:
            return x
    raise ConvergenceError(f"no equilibrium near the Hopf point at {problem.parameter_name} = "
                           f"{problem.describe_parameter(lam)}")


def _critical_real_part(problem: CycleProblem, x: np.ndarray, lam: float, omega: float) -> float:
    ev = np.linalg.eigvals(problem.dfdx(x[:, None], lam)[0])
    return float(ev[np.argmin(np.abs(ev - 1j * omega))].real)


def crossing_speed(problem: CycleProblem, x0: np.ndarray, lam0: float, omega: float) -> float:
    """μ'(λ₀): the derivative of the real part of the critical eigenvalue along the equilibria."""
    d = 1e-5 * (1.0 + abs(lam0))
    mu = [_critical_real_part(problem, _equilibrium(problem, x0, lam0 + s * d), lam0 + s * d, omega)
          for s in (1.0, -1.0)]
    return (mu[0] - mu[1]) / (2.0 * d)


def lyapunov_coefficient(problem: CycleProblem, x0: np.ndarray, lam0: float, omega: float) -> float:
    """The first Lyapunov coefficient at the Hopf point, by the engine's normal-form code."""
    n = problem.n_states
    ev = Evaluator(Problem(residual=problem.field, n_unknowns=n, batched=True,
                           unknown_scales=problem.state_scales))
    X = np.append(np.asarray(x0, dtype=float), lam0)
    return first_lyapunov(ev, X, problem.dfdx(X[:n, None], lam0)[0], omega)


Form = tuple[HopfNormalForm, np.ndarray]   # the normal form and the complex eigenvector q


def normal_form(problem: CycleProblem, x0, lam0: float, omega: float, l1: float | None) -> Form:
    """The normal form at the Hopf point (x₀, λ₀) (``l1`` computed when None) and its eigenvector q."""
    x0 = np.asarray(x0, dtype=float).reshape(-1)
    if x0.shape != (problem.n_states,):
        raise ValueError(f"the Hopf point has {x0.size} states for {problem.n_states}")
    if not (math.isfinite(omega) and omega > 0):
        raise ValueError(f"the Hopf frequency must be positive, got {omega!r}")
    a = problem.dfdx(x0[:, None], lam0)[0]
    q, _, omega = hopf_eigenvectors(a, omega)
    if l1 is None:
        l1 = lyapunov_coefficient(problem, x0, lam0, omega)
    speed = crossing_speed(problem, x0, lam0, omega)
    if not (math.isfinite(l1) and l1 != 0.0 and math.isfinite(speed) and speed != 0.0):
        raise ConvergenceError(f"degenerate Hopf point (l1 = {l1!r}, dmu/dlambda = {speed!r}): "
                               "the side of the cycles is unknown")
    return HopfNormalForm(float(lam0), float(omega), float(l1), float(speed), np.abs(q)), q


def hopf_guess(problem: CycleProblem, mesh: Mesh, x0, lam0: float, omega: float, l1: float | None,
               offset: float, form: Form | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(the predicted cycle X = [U, T, λ] at |λ − λ₀| = ``offset`` on the side of the cycles, the
    zero-amplitude cycle at the Hopf point); ``form``: :func:`normal_form`'s, computed when None."""
    x0 = np.asarray(x0, dtype=float).reshape(-1)
    nf, q = form if form is not None else normal_form(problem, x0, lam0, omega, l1)
    omega, l1, speed = nf.frequency, nf.lyapunov, nf.crossing_speed
    dlam = -math.copysign(offset, omega * l1 / speed)
    amplitude = math.sqrt(-speed * dlam / (omega * l1))  # |z|² = −μ/(ω l₁), μ = μ'·δλ
    theta = 2.0 * math.pi * mesh.times()
    U = x0[None, :] + 2.0 * amplitude * (np.outer(np.cos(theta), q.real) - np.outer(np.sin(theta), q.imag))
    T = 2.0 * math.pi / omega
    return pack(U, T, lam0 + dlam), pack(np.repeat(x0[None, :], mesh.n_nodes, axis=0), T, lam0)


def start_from_guess(problem: CycleProblem, mesh: Mesh, X: np.ndarray, orient: np.ndarray,
                     st: CycleSettings) -> CyclePoint:
    """Correct the guess X at its λ and take the tangent with ⟨orient, t⟩ > 0."""
    res = correct_fixed_parameter(problem, mesh, X, st.newton_tol, st.start_max_iter)
    if res is None:
        raise ConvergenceError(f"the starting cycle at {problem.parameter_name} = "
                               f"{problem.describe_parameter(X[-1])} did not converge")
    Xc, it = res
    point = finish_point(problem, mesh, Xc, phase_row(mesh, Xc[:-2].reshape(-1, problem.n_states)),
                         orient, st.multiplier_tol, it, period_weight=st.period_weight)
    if point is None:
        raise ConvergenceError("the starting cycle is singular (a fold of cycles?): cannot continue")
    return point


# The first cycle from a Hopf point must be the family born there: its size (√∫|u − ū|² dt, states scaled)
# within this of the normal form's prediction, |corrected/predicted − 1| <= AMPLITUDE_TOL. The prediction's
# error is O(offset) (seen ~2 % at 1e-6, ~8 % at 1e-5 on the subcritical CSTR Hopf next to its generalized
# Hopf point); a cycle of another family that the corrector fell onto (the large stable cycles beyond a fold
# of cycles: 1.95x there) is refused and the offset halved.
AMPLITUDE_TOL = 0.25
START_TRIES = 12   # offsets down to 2^-11 of the first


def scaled_size(problem: CycleProblem, mesh: Mesh, X: np.ndarray) -> float:
    """√∫₀¹ |(u − ū)/s|² dt of the cycle X = [U, T, λ] on ``mesh`` (s: the problem's state scales)."""
    q = mesh.quadrature_weights()
    U = X[:-2].reshape(mesh.n_nodes, problem.n_states) / np.asarray(problem.state_scales)
    dev = U - q @ U
    return float(np.sqrt(q @ np.sum(dev * dev, axis=1)))


def start_at_hopf(problem: CycleProblem, x0, lam0: float, omega: float, l1: float | None,
                  st: CycleSettings, offset: float, form: Form | None = None) -> CyclePoint:
    """The first cycle of the branch born at a Hopf point, |λ − λ₀| = ``offset`` from it, its tangent
    pointing away from the Hopf point. The offset is halved (up to ``START_TRIES`` times) while the
    prediction does not converge or converges to a cycle whose size is not the normal form's
    (another family: see ``AMPLITUDE_TOL``)."""
    mesh = Mesh.uniform(st.ntst, st.ncol)
    first, refused = offset, []
    form = form if form is not None else normal_form(problem, x0, lam0, omega, l1)
    for _ in range(START_TRIES):
        X, X_hopf = hopf_guess(problem, mesh, x0, lam0, omega, l1, offset, form)
        try:
            point = start_from_guess(problem, mesh, X, X - X_hopf, st)
        except ConvergenceError:
            offset *= 0.5
            continue
        ratio = scaled_size(problem, mesh, point.X) / scaled_size(problem, mesh, X)
        if abs(ratio - 1.0) <= AMPLITUDE_TOL:
            return point
        refused.append(f"{ratio:.3g}x at {problem.parameter_name} = {problem.describe_parameter(X[-1])}")
        offset *= 0.5
    why = f"; cycles of another size than the normal form's were refused ({', '.join(refused)})" if refused else ""
    raise ConvergenceError(f"no cycle could be started from the Hopf point at {problem.parameter_name} = "
                           f"{problem.describe_parameter(lam0)} with offsets {first:.3g} down to "
                           f"{offset * 2.0:.3g}{why}; try a smaller 'offset'")


def settled_period(t: np.ndarray, x: np.ndarray, closure_tol: float = 1e-3) -> tuple[float, float, int]:
    """(start time, period, section component) of the last full revolution of a settled trajectory.

    The Poincaré section is the mid level of the component with the largest range over the
    second half, crossed upwards; the revolution must close to ``closure_tol`` × that range."""
    half = t >= t[0] + 0.5 * (t[-1] - t[0])
    span = x[half].max(axis=0) - x[half].min(axis=0)
    a = int(np.argmax(span))
    if span[a] <= 0.0:
        raise ValueError("the trajectory does not oscillate")
    level = 0.5 * (x[half, a].max() + x[half, a].min())
    s = x[:, a] - level
    up = np.nonzero((s[:-1] < 0.0) & (s[1:] >= 0.0))[0]
    if up.size < 3:
        raise ValueError("the trajectory crosses its section fewer than three times: not settled on a cycle")
    tc = t[up] - s[up] * (t[up + 1] - t[up]) / (s[up + 1] - s[up])
    t0, t1 = float(tc[-2]), float(tc[-1])
    spline = CubicSpline(t, x, axis=0)
    gap = float(np.max(np.abs(spline(t1) - spline(t0))))
    if gap > closure_tol * float(np.max(span)):
        raise ValueError(f"the last revolution does not close (gap {gap:.3g} of a range {np.max(span):.3g}): "
                         "the trajectory has not settled on a cycle")
    return t0, t1 - t0, a


def start_from_trajectory(problem: CycleProblem, t, x, lam: float, st: CycleSettings,
                          closure_tol: float = 1e-3) -> CyclePoint:
    """The cycle nearest the last revolution of a trajectory ``x`` (``(k, n)`` at times ``t``), which
    must close to ``closure_tol`` (see :func:`settled_period`)."""
    t, x = np.asarray(t, dtype=float).reshape(-1), np.asarray(x, dtype=float)
    if x.ndim != 2 or x.shape != (t.shape[0], problem.n_states):
        raise ValueError(f"the trajectory must be ({t.shape[0]}, {problem.n_states}), got {x.shape}")
    t0, period, _ = settled_period(t, x, closure_tol)
    mesh = Mesh.uniform(st.ntst, st.ncol)
    U = CubicSpline(t, x, axis=0)(t0 + period * mesh.times())
    U[-1] = U[0]
    orient = np.zeros(problem.n_states * mesh.n_nodes + 2)
    orient[-1] = st.direction
    return start_from_guess(problem, mesh, pack(U, period, lam), orient, st)
