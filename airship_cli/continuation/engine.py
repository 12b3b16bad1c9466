"""The continuation algorithm: pseudo-arclength predictor–corrector with adaptive steps,
special-point detection and location, and branch switching.

Located special points are inserted into the branch arrays between the two points that bracket
them (as MATCONT does) and are also listed in ``Branch.special_points``; ``Branch.special_mask``
tells them apart. The engine never prints: progress goes to a callback or through the iterator.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable, Iterator

import numpy as np

from ..errors import ConvergenceError
from .block import block_size_after, block_step
from .detectors import BRANCH_POINT, Candidate
from .locate import Located, Locator, PointRecord
from .newton import (
    arclength_corrector,
    factor_bordered,
    newton_fixed_parameter,
    null_tangent,
    tangent_from_factors,
)
from .normal_form import second_branch_tangent
from .problem import Evaluator, Problem
from .result import Branch, BranchPoint, SpecialPoint, StopReason
from .settings import ContinuationSettings
from .testfunctions import extrapolated_curvature, turn_curvature


class BranchRun:
    """Iterator over the points of a branch as they are computed (:class:`BranchPoint`).

    After the iteration ends, ``branch`` holds the :class:`Branch` (also the ``StopIteration``
    value); ``run()`` iterates to the end and returns it. If the iteration is abandoned early,
    ``branch`` stays None; call ``run()`` to finish it instead.
    """

    def __init__(self, generator: Iterator[BranchPoint]) -> None:
        self._gen = generator
        self.branch: Branch | None = None

    def __iter__(self) -> BranchRun:
        return self

    def __next__(self) -> BranchPoint:
        try:
            return next(self._gen)
        except StopIteration as stop:
            self.branch = stop.value
            raise

    def run(self, callback: Callable[[BranchPoint], object] | None = None) -> Branch:
        """Iterate to the end; Ctrl-C (KeyboardInterrupt), in the engine or in ``callback``, ends the
        branch with the points computed so far and stop reason ``interrupted``."""
        for point in self:
            if callback is not None:
                try:
                    callback(point)
                except KeyboardInterrupt:
                    return self.interrupt()
        assert self.branch is not None
        return self.branch

    def interrupt(self) -> Branch:
        """End the branch now, with the points computed so far (stop reason ``interrupted``)."""
        try:
            self._gen.throw(KeyboardInterrupt())
        except StopIteration as stop:
            self.branch = stop.value
        assert self.branch is not None
        return self.branch


class _Builder:
    """Accumulates the branch arrays."""

    def __init__(self, ev: Evaluator) -> None:
        self.ev = ev
        self.X: list[np.ndarray] = []
        self.T: list[np.ndarray] = []
        self.eig: list[np.ndarray] = []
        self.nu: list[int] = []
        self.mask: list[bool] = []
        self.steps: list[float] = []
        self.specials: list[SpecialPoint] = []
        self.n_regular = 0

    def add(self, rec: PointRecord, special: SpecialPoint | None = None) -> BranchPoint:
        index = len(self.X)
        eig = rec.eigenvalues
        self.X.append(rec.X)
        self.T.append(rec.t)
        self.eig.append(eig)
        self.nu.append(rec.nu)
        self.mask.append(special is not None)
        self.steps.append(rec.step)
        if special is None:
            self.n_regular += 1
        else:
            self.specials.append(special)
        return BranchPoint(index, float(rec.X[-1]), rec.X[:-1], eig, rec.nu, rec.nu == 0, rec.step,
                           rec.iterations, special)

    def finish(self, reason: StopReason, message: str) -> Branch:
        ev, p = self.ev, self.ev.problem
        X = np.array(self.X)
        nu = np.array(self.nu, dtype=int)
        kinds = [s.kind for s in self.specials]
        summary = ", ".join(f"{kinds.count(k)} {k}" for k in dict.fromkeys(kinds)) or "no special points"
        return Branch(parameter=X[:, -1].copy(), unknowns=X[:, :-1].copy(),
                      eigenvalues=np.array(self.eig, dtype=complex).reshape(len(self.X), ev.n),
                      n_unstable=nu, stable=nu == 0, tangents=np.array(self.T),
                      special_mask=np.array(self.mask, dtype=bool), special_points=list(self.specials),
                      stop_reason=reason, message=f"{message}; {self.n_regular} points, {summary}",
                      n_function_evals=ev.n_function_evals, n_jacobian_evals=ev.n_jacobian_evals,
                      n_newton_iterations=ev.n_newton_iterations, unknown_names=p.unknown_names,
                      parameter_name=p.parameter_name, n_states=ev.n, steps=np.array(self.steps))


def _evaluator(problem: Problem, st: ContinuationSettings) -> Evaluator:
    return Evaluator(problem, central_differences=st.central_differences, fd_step=st.fd_step)


def _step(ev: Evaluator, loc: Locator, prev: PointRecord, h: float, st: ContinuationSettings,
          cos_max: float):
    """One accepted predictor–corrector step from ``prev`` (halving on failure), or None.

    The factors returned are those of [J; prev.tᵀ]: their null vector is the new tangent, so the
    next corrector uses them as they are (see :func:`.newton.arclength_corrector`), and det has
    the sign of det [J; tᵀ] since prev.tᵀt = cos_turn > 0.
    """
    e_last = loc.e_last
    while True:
        res = arclength_corrector(ev, prev.X, prev.t, h, prev.factors, st.newton_tol,
                                  st.newton_max_iter, st.reuse_jacobian, prev.curvature)
        # a NaN/inf point is a failed correction (XᵀX is NaN or inf when an entry is, and, harmlessly,
        # when one is beyond 1e154: one BLAS call, no warning, a third of np.isfinite(X).all())
        if res is not None and math.isfinite(res[0].dot(res[0])):
            X, it, _ = res
            J = ev.jacobian(X)
            factors = factor_bordered(J, prev.t) if np.isfinite(J).all() else None
            if factors is not None:
                t, cos_turn = tangent_from_factors(factors, e_last)
                if cos_turn >= cos_max:
                    return X, J, factors, t, it, h, cos_turn
        if h <= st.min_step:
            return None
        h = max(h * st.step_shrink, st.min_step)


def _special_point(loc: Locator, prev: PointRecord, cur: PointRecord, cand: Candidate,
                   index: int) -> tuple[float, PointRecord, SpecialPoint] | None:
    detector = cand.detector
    located = loc.locate(prev, cur, cand.test, cand.tau_a, cand.tau_b)
    failed = located is None
    if failed:  # no trial could be solved: report the bracket end, unconverged
        located = Located(cur.X, cur.J, cur.t, math.inf, False, abs(float(cur.X[-1] - prev.X[-1])), 0)
    located = detector.refine(located, prev, cur)
    data = {}
    if not failed:  # what a kind records at the bracket end would mean nothing
        data = detector.record(located, cand, loc)
        if data is None:
            return None
    rec = loc.analyze(located.X, located.t, located.J, factor_bordered(located.J, prev.t),
                      0.0, located.iterations)
    sp = SpecialPoint(kind=cand.kind, name=cand.name, index=index, parameter=float(located.X[-1]),
                      unknowns=located.X[:-1].copy(), eigenvalues=rec.eigenvalues.copy(),
                      converged=located.converged, precision=float(located.precision),
                      n_unstable_before=prev.nu, n_unstable_after=cur.nu, data=data,
                      tangent=located.t.copy(), iterations=located.iterations)
    return located.s, rec, sp


def _onto_bound(loc: Locator, prev: PointRecord, cur: PointRecord, bound: float) -> PointRecord:
    """``cur``, which reached or crossed the parameter bound, moved onto it (or left beyond it when
    the location fails)."""
    lam = float(cur.X[-1])
    if lam == bound:
        return cur
    located = loc.locate(prev, cur, lambda X, J, t: float(X[-1]) - bound, float(prev.X[-1]) - bound,
                         lam - bound)
    if located is None:
        return cur
    return loc.analyze(located.X, located.t, located.J, factor_bordered(located.J, prev.t), cur.step,
                       cur.iterations)


def _closes(prev: PointRecord, cur: PointRecord, X0: np.ndarray, t0: np.ndarray) -> bool:
    """True when the step prev → cur passed through the start point in the start direction."""
    d = cur.X - prev.X
    dd = float(d @ d)
    if dd == 0.0 or float(cur.t @ t0) <= 0.0:
        return False
    tau = float((X0 - prev.X) @ d) / dd
    if not 0.0 < tau <= 1.0:
        return False
    return float(np.linalg.norm(prev.X + tau * d - X0)) <= 0.1 * math.sqrt(dd)


def _closing(prev: PointRecord, cur: PointRecord, X0: np.ndarray, t0: np.ndarray, far: float,
             far_enough: float) -> tuple[float, bool]:
    """(updated largest distance from the start, whether the branch closed at ``cur``).

    Beyond ``far_enough`` = 3·max_step (≥ 3h) from the start only the fact matters: there
    ``|Δλ|`` stands in for the distance, and the branch cannot be closing (distance > 2h)."""
    dl = abs(float(cur.X[-1] - X0[-1]))
    if dl > far_enough:
        return max(far, dl), False
    d0 = cur.X - X0
    dist = math.sqrt(d0 @ d0)
    h = cur.step
    return max(far, dist), far > 3.0 * h and dist < 2.0 * h and _closes(prev, cur, X0, t0)


def _run(ev: Evaluator, X: np.ndarray, t: np.ndarray, J: np.ndarray, st: ContinuationSettings):
    loc = Locator(ev, st)
    out = _Builder(ev)
    factors = factor_bordered(J, t)
    if factors is None:
        raise ConvergenceError("the start point is singular (a branch point?): cannot continue",
                               residual_norm=0.0)
    prev = loc.analyze(X, t, J, factors)
    try:
        stop, message = yield from _points(ev, loc, out, prev, X, t, st)
    except KeyboardInterrupt:
        stop, message = StopReason.INTERRUPTED, f"interrupted (Ctrl-C) after {ev.problem.parameter_name} = " \
            f"{ev.problem.describe_parameter(out.X[-1][-1], '.10g')}" if out.X else "interrupted (Ctrl-C)"
    except (np.linalg.LinAlgError, FloatingPointError) as exc:   # the model gave NaN/inf (or LAPACK failed)
        stop = StopReason.NON_FINITE
        message = (f"the model gave non-finite values (NaN or inf) beyond {ev.problem.parameter_name} = "
                   f"{ev.problem.describe_parameter(out.X[-1][-1], '.10g')} ({exc}); try smaller steps or a "
                   "narrower range")
    return out.finish(stop, message)


def _min_step_stop(ev: Evaluator, prev: PointRecord, min_step: float) -> tuple[StopReason, str]:
    """MIN_STEP, or NON_FINITE when the model's residual or Jacobian is NaN/inf at the last predictor
    (the corrector failed because of the non-finite values, as docs/results.md promises)."""
    where = ev.problem.describe_parameter(prev.X[-1], '.10g')
    ahead = prev.X + min_step * prev.t
    with np.errstate(all="ignore"):
        finite = np.isfinite(ev.f(ahead)).all() and np.isfinite(ev.jacobian(ahead)).all()
    if not finite:
        return StopReason.NON_FINITE, (f"the model gave non-finite values (NaN or inf) beyond "
                                       f"{ev.problem.parameter_name} = {where}: the corrector failed there "
                                       "at the minimum step on them")
    return StopReason.MIN_STEP, f"the corrector failed at the minimum step {min_step:g} after " \
        f"{ev.problem.parameter_name} = {where}"


def _points(ev: Evaluator, loc: Locator, out: _Builder, prev: PointRecord, X: np.ndarray, t: np.ndarray,
            st: ContinuationSettings):
    """The points of the branch from ``prev`` on (added to ``out``); returns (stop reason, message)."""
    yield out.add(prev)
    X0, t0 = X, t
    name = ev.problem.parameter_name
    lo, hi = st.parameter_min, st.parameter_max
    h, cos_max, far = st.initial_step, math.cos(st.max_turn_angle), 0.0
    stop, message = None, ""
    use_blocks = st.block_size > 1 and ev.problem.batched
    k_block = min(2, st.block_size)
    far_enough = 3.0 * st.max_step
    deadline = time.monotonic() + st.max_wall_s
    while stop is None:
        remaining = st.max_points - out.n_regular
        if remaining <= 0:
            stop, message = StopReason.MAX_POINTS, f"reached max_points = {st.max_points}"
            break
        if time.monotonic() >= deadline:
            stop, message = StopReason.MAX_WALL, (f"used up the wall-clock budget max_wall_s = {st.max_wall_s:g} s "
                                                  f"after {name} = {ev.problem.describe_parameter(prev.X[-1], '.10g')}")
            break
        records: list[PointRecord] = []
        if use_blocks and k_block > 1 and remaining > 1:
            K = min(k_block, remaining)
            records, it = block_step(ev, loc, prev, h, K, st, cos_max)
            k_block = block_size_after(k_block, len(records), K, st.block_size)
        if not records:
            step = _step(ev, loc, prev, h, st, cos_max)
            if step is None:
                stop, message = _min_step_stop(ev, prev, st.min_step)
                break
            X, J, factors, t, it, h, cos_turn = step
            cur = loc.analyze(X, t, J, factors, h, it, finite=True)
            cur.turn_rate = turn_curvature(t, prev.t, cos_turn, h)
            cur.curvature = cur.turn_rate if prev.turn_rate is None else \
                extrapolated_curvature(cur.turn_rate, prev.turn_rate, t, h, prev.step)
            records = [cur]
            if use_blocks:
                k_block = min(2, st.block_size)
        for cur in records:
            if not st.second_order_predictor:
                cur.curvature = None
            lam = float(cur.X[-1])
            if lam >= hi or lam <= lo:
                bound = hi if lam >= hi else lo
                stop = StopReason.PARAMETER_MAX if bound == hi else StopReason.PARAMETER_MIN
                message = f"reached {stop.value} = {ev.problem.describe_parameter(bound)}"
                if float(prev.X[-1]) == bound:  # the start is on the bound and the branch leaves
                    break
                cur = _onto_bound(loc, prev, cur, bound)
            found = []
            for cand in loc.detect(prev, cur):
                sp = _special_point(loc, prev, cur, cand, 0)
                if sp is not None and not cand.detector.repeats(sp[2], [f[2] for f in found], st.location_tol):
                    found.append((sp[0], sp[1], sp[2], cand))
            found.sort(key=lambda item: item[0])
            for _, rec, sp, cand in found:
                sp = dataclasses.replace(sp, index=len(out.X) - 1)
                yield out.add(rec, sp)
                if cand.detector.stop:
                    stop, message = StopReason.EVENT, f"stopped at event {cand.name!r}"
                    break
            if stop is StopReason.EVENT:
                break
            yield out.add(cur)
            if st.detect_closed_branch and stop is None and out.n_regular > 3:
                far, closed = _closing(prev, cur, X0, t0, far, far_enough)
                if closed:
                    stop, message = StopReason.CLOSED_BRANCH, "the branch closed on its start point"
            prev = cur
            if stop is not None:
                break
        if it <= st.easy_iterations:  # grow once per accepted point
            h = min(h * st.step_growth ** len(records), st.max_step)
    return stop, message


def _start(problem: Problem, u0, lam0: float, st: ContinuationSettings, direction: int):
    u = np.asarray(u0, dtype=float).reshape(-1)
    if u.shape != (problem.n_unknowns,):
        raise ValueError(f"u0 has {u.size} values for {problem.n_unknowns} unknowns")
    if not st.parameter_min <= lam0 <= st.parameter_max:
        show = problem.describe_parameter   # in the unit people read ("-25 deg"), not radians
        raise ValueError(f"the start {problem.parameter_name} = {show(lam0)} is outside "
                         f"[{show(st.parameter_min)}, {show(st.parameter_max)}]")
    ev = _evaluator(problem, st)
    X, _ = newton_fixed_parameter(ev, np.append(u, float(lam0)), st.newton_tol, st.start_max_iter)
    J = ev.jacobian(X)
    return ev, X, J, null_tangent(J, direction)


def tangent(problem: Problem, u, lam: float, direction: int = 1,
            settings: ContinuationSettings | None = None) -> np.ndarray:
    """Unit tangent [du, dλ] of the branch through the solution (u, λ), with sign(dλ) = direction
    (or, where dλ ≈ 0, its largest component of that sign)."""
    st = settings or ContinuationSettings()
    ev = _evaluator(problem, st)
    return null_tangent(ev.jacobian(np.append(np.asarray(u, dtype=float), float(lam))), direction)


def iter_branch(problem: Problem, u0, lam0: float,
                settings: ContinuationSettings | None = None) -> BranchRun:
    """Continue the branch through (u0, λ0), yielding points as they are computed.

    The start is Newton-corrected first (raising ConvergenceError at once if that fails). See
    :class:`BranchRun` for getting the final :class:`Branch`.
    """
    st = settings or ContinuationSettings()
    ev, X, J, t = _start(problem, u0, float(lam0), st, st.direction)
    return BranchRun(_run(ev, X, t, J, st))


def continue_branch(problem: Problem, u0, lam0: float, settings: ContinuationSettings | None = None,
                    callback: Callable[[BranchPoint], object] | None = None) -> Branch:
    """Continue the branch through (u0, λ0); ``callback(point)`` is called for every point."""
    return iter_branch(problem, u0, lam0, settings).run(callback)


def continue_both_directions(problem: Problem, u0, lam0: float,
                             settings: ContinuationSettings | None = None) -> tuple[Branch, Branch]:
    """The branch through (u0, λ0) continued with dλ < 0 and with dλ > 0 at the start."""
    st = settings or ContinuationSettings()
    out = []
    for direction in (-1, 1):
        ev, X, J, t = _start(problem, u0, float(lam0), st, direction)
        out.append(BranchRun(_run(ev, X, t, J, st)).run())
    return out[0], out[1]


def switch_branch(problem: Problem, branch: Branch, point: SpecialPoint,
                  settings: ContinuationSettings | None = None,
                  callback: Callable[[BranchPoint], object] | None = None) -> Branch:
    """Continue the other branch through the branch point ``point`` of ``branch``.

    Its tangent solves the algebraic bifurcation equation; ``settings.direction`` picks its sign
    (by dλ, or by its largest component where dλ ≈ 0). The new branch starts one
    ``initial_step`` away from the branch point.
    """
    del branch  # the special point carries everything needed
    if point.kind != BRANCH_POINT.kind or point.tangent is None:
        raise ValueError(f"switch_branch needs a located BP special point, got kind {point.kind!r}")
    st = settings or ContinuationSettings()
    ev = _evaluator(problem, st)
    Xb = np.append(point.unknowns, point.parameter)
    J = ev.jacobian(Xb)
    t2 = second_branch_tangent(ev, Xb, J, point.tangent)
    key = t2[-1] if abs(t2[-1]) > 1e-8 else t2[np.argmax(np.abs(t2))]
    if key * st.direction < 0:
        t2 = -t2
    h = st.initial_step
    for _ in range(20):
        res = arclength_corrector(ev, Xb, t2, h, None, st.newton_tol, st.newton_max_iter, False)
        if res is not None:
            X = res[0]
            J1 = ev.jacobian(X)
            factors = factor_bordered(J1, t2)
            if factors is not None:
                t1, _ = tangent_from_factors(factors, np.eye(1, ev.N + 1, ev.N)[0])
                return BranchRun(_run(ev, X, t1, J1, st)).run(callback)
        h = max(0.5 * h, st.min_step)
    raise ConvergenceError(f"could not step onto the second branch at {problem.parameter_name} = "
                           f"{problem.describe_parameter(point.parameter, '.10g')}", residual_norm=math.nan)
