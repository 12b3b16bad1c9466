"""The branches of cycles from their starts: a Hopf point or a settled trajectory (the package's entry points)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import replace

from ..result import SpecialPoint
from .engine import Progress, run_cycles
from .problem import CycleProblem
from .result import CycleBranch
from .settings import CycleSettings
from .solver import CyclePoint
from .start import normal_form, start_at_hopf, start_from_trajectory

Limits = Mapping[str, tuple[float, float]]


def default_offset(lam0: float, settings: CycleSettings) -> float:
    """|λ − λ₀| of the first cycle from a Hopf point: 1 % of max(|λ₀|, initial_step) (the predicted
    amplitude then follows from the normal form, whatever the scales of the states)."""
    return 0.01 * max(abs(float(lam0)), settings.initial_step)


def continue_cycles(problem: CycleProblem, start: CyclePoint, settings: CycleSettings | None = None,
                    limits: Limits | None = None, progress: Progress | None = None) -> CycleBranch:
    """Continue the branch of cycles from a converged start (see :func:`continue_from_hopf` and
    :func:`continue_from_trajectory`). ``limits`` ``{name: (lo, hi)}`` on states or outputs set
    each cycle's ``feasible`` flag; ``progress(index, λ, T)`` is called for every cycle."""
    return run_cycles(problem, start, settings or CycleSettings(), limits, progress)


def continue_from_hopf(problem: CycleProblem, x0, lam0: float, omega: float, lyapunov: float | None = None,
                       settings: CycleSettings | None = None, offset: float | None = None,
                       limits: Limits | None = None, progress: Progress | None = None) -> CycleBranch:
    """The branch of cycles born at the Hopf point (x₀, λ₀) of frequency ω (``lyapunov``: the first
    Lyapunov coefficient, computed when None); the first cycle is ``offset`` away from λ₀ in the
    parameter, on the side where the cycles exist (default :func:`default_offset`)."""
    st = settings or CycleSettings()
    d = default_offset(lam0, st) if offset is None else float(offset)
    if not (math.isfinite(d) and d > 0):
        raise ValueError(f"offset must be positive, got {offset!r}")
    form = normal_form(problem, x0, float(lam0), float(omega), lyapunov)
    start = start_at_hopf(problem, x0, float(lam0), float(omega), lyapunov, st, d, form)
    return replace(run_cycles(problem, start, st, limits, progress), normal_form=form[0])


def continue_from_special_point(problem: CycleProblem, point: SpecialPoint, **kwargs) -> CycleBranch:
    """:func:`continue_from_hopf` at a Hopf point located by the equilibrium engine."""
    if point.kind != "H" or point.frequency is None:
        raise ValueError(f"cycles start at a located Hopf point, got kind {point.kind!r}")
    lyap = point.lyapunov if point.lyapunov is not None and math.isfinite(point.lyapunov) else None
    return continue_from_hopf(problem, point.unknowns[:problem.n_states], point.parameter, point.frequency,
                              lyap, **kwargs)


def continue_from_trajectory(problem: CycleProblem, t, x, lam: float, settings: CycleSettings | None = None,
                             limits: Limits | None = None, progress: Progress | None = None,
                             closure_tol: float = 1e-3) -> CycleBranch:
    """The branch of cycles through the cycle a settled trajectory ``x(t)`` (``(k, n)``) lies on, at λ;
    its last revolution must close to ``closure_tol`` of the largest state range (it is only the guess)."""
    st = settings or CycleSettings()
    return run_cycles(problem, start_from_trajectory(problem, t, x, float(lam), st, closure_tol), st, limits,
                      progress)

