"""Pseudo-arclength continuation of periodic orbits in λ, in the style of the equilibrium engine
(:mod:`..engine`): adaptive steps, special points (LPC, PD, NS) located by secant iterations in
the arclength and inserted into the branch, mesh redistribution every ``adapt_every`` steps and
a stop when the period blows up.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping

import numpy as np

from .builder import BranchBuilder
from .mesh import redistribute
from .problem import CycleProblem
from .result import CycleBranch, CycleSpecialPoint, CycleStopReason
from .settings import CycleSettings
from .solver import CyclePoint, arclength_corrector, finish_point, remesh_point

Test = Callable[[CyclePoint], float]

# As AUTO-07p does, PD and NS are not detected where the multipliers are inaccurate: where the
# trivial one is further than this from 1 (near a homoclinic orbit the monodromy is so badly
# conditioned that the nontrivial multipliers mean nothing).
MULTIPLIER_TRUST = 1e-3

# The branch ends (HOPF) when a shrinking cycle gets smaller than this fraction of the first one's
# size: it is collapsing onto an equilibrium at another Hopf point (continuing through it would
# retrace the branch with a shifted phase). A step that went through that point shows a turn in λ
# (an "LPC") at a cycle of about zero size: the branch ends there instead.
COLLAPSE = 0.5
Progress = Callable[[int, float, float], object]


def _tests(st: CycleSettings) -> dict[str, Test]:
    tests: dict[str, Test] = {}
    if st.detect_lpc:
        tests["LPC"] = lambda p: float(p.t[-1])
    if st.detect_pd:
        tests["PD"] = lambda p: p.floquet.period_doubling_test()
    if st.detect_ns:
        tests["NS"] = lambda p: p.floquet.torus_test()
    return tests


class _Stepper:
    """Corrector steps from a point, with the settings' tolerances."""

    def __init__(self, problem: CycleProblem, st: CycleSettings) -> None:
        self.problem, self.st = problem, st
        self.cos_max = math.cos(st.max_turn_angle)

    def trial(self, prev: CyclePoint, h: float) -> CyclePoint | None:
        st = self.st
        res = arclength_corrector(self.problem, prev, h, st.newton_tol, st.newton_max_iter)
        if res is None:
            return None
        X, phase, it = res
        return finish_point(self.problem, prev.mesh, X, phase, prev.t, st.multiplier_tol, it, h, st.period_weight)

    def step(self, prev: CyclePoint, h: float) -> CyclePoint | None:
        """An accepted step (halving on failure or a sharp turn), or None at the minimum step."""
        W = prev.weights()
        while True:
            cur = self.trial(prev, h)
            if cur is not None:
                if float(prev.t @ (W * cur.t)) >= self.cos_max:
                    return cur
            if h <= self.st.min_step:
                return None
            h = max(h * self.st.step_shrink, self.st.min_step)

    def locate(self, prev: CyclePoint, cur: CyclePoint, test: Test,
               g0: float, g1: float) -> tuple[CyclePoint, bool]:
        """The zero of ``test`` between ``prev`` (arclength 0) and ``cur`` (arclength cur.step) by
        the Illinois variant of regula falsi, to arclength steps below location_tol·max(1, |λ|)
        (which bounds |Δλ| too); (point, converged)."""
        a, b, ga, gb = 0.0, cur.step, g0, g1
        best, side = cur, 0
        tol = self.st.location_tol * max(1.0, abs(cur.parameter))
        s_last = cur.step
        for _ in range(self.st.location_max_iter):
            s = b - gb * (b - a) / (gb - ga) if gb != ga else 0.5 * (a + b)
            if not a < s < b:
                s = 0.5 * (a + b)
            point = self.trial(prev, s)
            if point is None:
                return best, False
            g = test(point)
            best = point
            if g == 0.0 or abs(s - s_last) <= tol:  # in arclength: also where λ is stationary (an LPC)
                return point, True
            s_last = s
            if (g > 0) == (ga > 0):
                a, ga = s, g
                if side == -1:
                    gb *= 0.5
                side = -1
            else:
                b, gb = s, g
                if side == 1:
                    ga *= 0.5
                side = 1
        return best, False


def _special(stepper: _Stepper, tests: dict[str, Test], prev: CyclePoint,
             cur: CyclePoint) -> list[tuple[float, CyclePoint, str, bool]]:
    found = []
    trusted = max(prev.floquet.trivial_error, cur.floquet.trivial_error) <= MULTIPLIER_TRUST
    for kind, test in tests.items():
        if kind != "LPC" and not trusted:
            continue
        g0, g1 = test(prev), test(cur)
        if not (math.isfinite(g0) and math.isfinite(g1)) or (g0 > 0) == (g1 > 0) or g0 == 0.0:
            continue
        point, converged = stepper.locate(prev, cur, test, g0, g1)
        if kind == "NS" and not point.floquet.on_circle_pair(1e-4 + 1e3 * stepper.st.location_tol):
            continue  # a neutral saddle (real μ, 1/μ), not a torus
        if kind == "PD" and not np.any(np.abs(point.floquet.nontrivial() + 1.0) < 1e-3):
            continue
        found.append((point.step, point, kind, converged))
    return sorted(found, key=lambda item: item[0])


def _period_limit(st: CycleSettings, start: CyclePoint) -> float:
    return min(st.max_period, st.max_period_factor * start.period)


def _onto_bound(stepper: _Stepper, prev: CyclePoint, cur: CyclePoint, st: CycleSettings):
    """(cur, or the cycle located on the parameter bound it crossed, and the stop reason or None)."""
    if st.parameter_min < cur.parameter < st.parameter_max:
        return cur, None, ""
    bound = st.parameter_max if cur.parameter >= st.parameter_max else st.parameter_min
    reason = CycleStopReason.PARAMETER_MAX if bound == st.parameter_max else CycleStopReason.PARAMETER_MIN
    located = stepper.locate(prev, cur, lambda p: p.parameter - bound, prev.parameter - bound,
                             cur.parameter - bound)[0]
    return located, reason, f"reached {reason.value} = {stepper.problem.describe_parameter(bound)}"


def _ends_here(problem: CycleProblem, cur: CyclePoint, t_limit: float, size: float, size0: float,
               size_prev: float):
    """(stop reason, message) when the branch ends at ``cur``: the period blew up, or the cycles
    collapse onto an equilibrium; (None, "") otherwise."""
    at = f"{problem.parameter_name} = {problem.describe_parameter(cur.parameter)}"
    if cur.period > t_limit:
        return CycleStopReason.PERIOD, (f"the period {cur.period:.6g} exceeded {t_limit:.6g} at {at} "
                                        "(homoclinic approach)")
    if size < COLLAPSE * size0 and size < size_prev:
        return CycleStopReason.HOPF, f"the cycles shrank onto an equilibrium (a Hopf point) near {at}"
    return None, ""


def run_cycles(problem: CycleProblem, start: CyclePoint, st: CycleSettings,
               limits: Mapping[str, tuple[float, float]] | None = None,
               progress: Progress | None = None) -> CycleBranch:
    """Continue the branch of cycles from the converged ``start`` along its tangent."""
    if not st.parameter_min <= start.parameter <= st.parameter_max:
        raise ValueError(f"the first cycle, at {problem.parameter_name} = "
                         f"{problem.describe_parameter(start.parameter)}, is outside "
                         f"[{st.parameter_min:g}, {st.parameter_max:g}]")
    stepper, tests = _Stepper(problem, st), _tests(st)
    out = BranchBuilder(problem, st, limits or {})
    out.add(start)
    prev, h, n = start, st.initial_step, problem.n_states
    t_limit = _period_limit(st, start)
    size0 = size_prev = start.size()
    stop, message, n_steps = None, "", 0
    try:
        while stop is None:
            if out.n_regular >= st.max_points:
                stop, message = CycleStopReason.MAX_POINTS, f"reached max_points = {st.max_points}"
                break
            if st.adapt_every and n_steps and n_steps % st.adapt_every == 0:
                prev = remesh_point(problem, prev, redistribute(prev.mesh, prev.X[:-2].reshape(-1, n)))
            cur = stepper.step(prev, h)
            if cur is None:
                stop = CycleStopReason.MIN_STEP
                message = (f"the corrector failed at the minimum step {st.min_step:g} after "
                           f"{problem.parameter_name} = {problem.describe_parameter(prev.parameter)}")
                break
            n_steps, h = n_steps + 1, cur.step
            cur, stop, message = _onto_bound(stepper, prev, cur, st)
            for _, point, kind, converged in _special(stepper, tests, prev, cur):
                if kind == "LPC" and point.size() < COLLAPSE * size0:  # the step went through a Hopf point
                    cur, stop = point, CycleStopReason.HOPF
                    message = (f"the cycles shrank onto an equilibrium (a Hopf point) at "
                               f"{problem.parameter_name} = {problem.describe_parameter(point.parameter)}")
                    break
                out.add(point, CycleSpecialPoint(kind, len(out), point.parameter, point.period,
                                                 point.floquet.multipliers.copy(), converged))
            out.add(cur)
            if progress is not None:
                progress(len(out) - 1, cur.parameter, cur.period)
            size = cur.size()
            if stop is None:
                stop, message = _ends_here(problem, cur, t_limit, size, size0, size_prev)
            prev, size_prev = cur, size
            if cur.iterations <= st.easy_iterations:
                h = min(h * st.step_growth, st.max_step)
    except KeyboardInterrupt:
        stop, message = CycleStopReason.INTERRUPTED, "interrupted"
    return out.finish(stop, message)
