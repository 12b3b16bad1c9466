"""Continuation of fold and Hopf curves in two parameters, with their codimension-2 points.

Each curve is a minimally augmented system run by the engine's own continuation loop
(:func:`~airship_cli.continuation.iter_branch`): the same step control, events and stop reasons as
one-parameter branches; the borders are updated after every accepted point. Codimension-2 points
are engine events on the system's test functions (MATCONT's): on fold curves CP (pᵀB(q,q)), BT
(pᵀq, when there are no extra unknowns) and ZH (a complex pair of the state block crossing the
axis, the engine's Hopf detection); on Hopf curves BT (κ = 0), ZH (product of the other
eigenvalues), HH (their bialternate product; a neutral saddle of the others is dropped) and GH
(l1). A Hopf curve is continued through a BT into its neutral-saddle stretch (κ < 0) as a new
segment, without GH there, and back.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

import numpy as np

from ..detectors import HOPF
from ..engine import iter_branch
from ..result import Branch, BranchPoint, SpecialPoint
from ..settings import ContinuationSettings, Event
from .coefficients import bogdanov_takens_coefficients, cusp_coefficient, hopf_terms, second_lyapunov
from .fold import FoldSystem
from .forms import MultilinearForms, StateForms
from .hopf import HopfSystem
from .problem import TwoParameterEvaluator, TwoParameterProblem
from .result import Codim2Point, Curve
from .spectrum import has_complex_pair_on_axis, rest

Callback = Callable[[BranchPoint], object] | None
MAX_SEGMENTS = 8
GH_SINGULAR_TOL = 1e-6  # a "GH" where A is this near singular is the pole of l1 at a ZH point


def _evaluator(problem: TwoParameterProblem, st: ContinuationSettings) -> TwoParameterEvaluator:
    return TwoParameterEvaluator(problem, central_differences=st.central_differences, fd_step=st.fd_step)


def bound_events(N: int, bounds: tuple[float, float], name: str) -> list[Event]:
    """Terminal events (kind BOUND) where U[N] (p1 on a curve) reaches a finite bound (events on
    one unknown: the engine tests them with the other such events in one array operation)."""
    lo, hi = bounds
    out = []
    if math.isfinite(lo):
        out.append(Event(f"{name}_min", kind="BOUND", value=float(lo), stop=True, unknown=N))
    if math.isfinite(hi):
        out.append(Event(f"{name}_max", kind="BOUND", value=float(hi), stop=True, unknown=N))
    return out


def _engine_settings(st: ContinuationSettings, events: list[Event], zero_hopf: bool,
                     detectors: tuple = (), **changes) -> ContinuationSettings:
    """The curve's run: ``detectors`` (events with tests of their own) and the plain ``events``
    after the user's, which the engine tests together."""
    return dataclasses.replace(st, detectors=((HOPF,) if zero_hopf else ()) + tuple(detectors),
                               compute_lyapunov=False, events=(*st.events, *events), **changes)


def _run_segment(system, U0: np.ndarray, p2: float, st: ContinuationSettings, callback: Callback) -> Branch:
    run = iter_branch(system.engine_problem(), U0, p2, st)
    for point in run:
        if point.special is None:
            system.adapt(point.unknowns, point.parameter)
        if callback is not None:
            callback(point)
    assert run.branch is not None
    return run.branch


def continue_fold_curve(problem: TwoParameterProblem, u, p1: float, p2: float,
                        settings: ContinuationSettings | None = None, *,
                        p1_bounds: tuple[float, float] = (-math.inf, math.inf),
                        callback: Callback = None) -> Curve:
    """The curve of folds (singular ∂F/∂u) through the fold point (u, p1, p2), continued in
    p2 (``settings``: steps, p2 bounds, direction of dp2) until a stop reason; ``p1_bounds`` end
    it too. ``settings.events`` are functions of (U, p2), U = [u, p1]."""
    st = settings or ContinuationSettings()
    ev = _evaluator(problem, st)
    X0 = np.concatenate([np.asarray(u, dtype=float).reshape(-1), [float(p1), float(p2)]])
    system = FoldSystem(ev, X0)
    events = [Event("CP", system.cusp_test, kind="CP")]
    if ev.N == ev.n:
        events.append(Event("BT", system.bt_test, kind="BT"))
    events += bound_events(ev.N, p1_bounds, problem.parameter_names[0])
    branch = _run_segment(system, X0[:-1], float(p2), _engine_settings(st, events, True), callback)
    return _curve("LP", system, [branch], _fold_point)


def continue_hopf_curve(problem: TwoParameterProblem, u, p1: float, p2: float, omega: float,
                        settings: ContinuationSettings | None = None, *,
                        p1_bounds: tuple[float, float] = (-math.inf, math.inf),
                        callback: Callback = None) -> Curve:
    """The curve of Hopf points (eigenvalues ±iω of the state block) through (u, p1, p2) with
    frequency ω, continued in p2 as :func:`continue_fold_curve`, carrying κ = ω². Through a BT the
    curve goes on as a neutral-saddle stretch (κ < 0), marked in :attr:`Curve.neutral_saddle`.
    ``settings.events`` are functions of (U, p2), U = [u, p1, κ]."""
    st = settings or ContinuationSettings()
    ev = _evaluator(problem, st)
    X0 = np.concatenate([np.asarray(u, dtype=float).reshape(-1), [float(p1), float(p2)]])
    system = HopfSystem(ev, X0, float(omega))
    U0, lam0, direction = np.append(X0[:-1], float(omega) ** 2), float(p2), st.direction
    branches: list[Branch] = []
    remaining = st.max_points
    while remaining > 1 and len(branches) < MAX_SEGMENTS:
        events = [Event("BT", kind="BT", stop=True, unknown=ev.N + 1),  # κ = 0
                  Event("off_hopf_set", system.off_curve_test, kind="END", stop=True)]
        if U0[-1] > 0.0:
            system.last_l1 = 0.0
            events.append(Event("GH", system.lyapunov_test, kind="GH"))
        events += bound_events(ev.N, p1_bounds, problem.parameter_names[0])
        est = _engine_settings(st, events, False, tuple(system.spectrum_events()), max_points=remaining,
                               direction=direction)
        branch = _run_segment(system, U0, lam0, est, callback)
        if branches and system.off_curve_test(branch.unknowns[0], float(branch.parameter[0])) > 0.0:
            break  # the restart past the BT landed off the Hopf set: end the curve at the BT
        branches.append(branch)
        remaining -= branch.n_points
        last = branch.special_points[-1] if branch.special_points else None
        if last is None or last.kind != "BT" or branch.stop_reason.value != "event":
            break
        step = _restart(branch, st)
        if step is None:
            break
        U0, lam0, direction = step
    return _curve("H", system, branches, _hopf_point)


def _restart(branch: Branch, st: ContinuationSettings):
    """(U, p2, direction) one initial step past the BT that ended ``branch``, along the secant from
    the point before it, or None out of bounds. (At a BT the 2-entry system has a second solution
    curve crossing the Hopf set, so the located tangent there is unreliable; the secant keeps the
    direction the curve came in.)"""
    X = np.hstack([branch.unknowns[-2:], branch.parameter[-2:, None]])
    d = X[1] - X[0]
    norm = float(np.linalg.norm(d))
    if not norm > 0.0:
        return None
    Y = X[1] + st.initial_step * d / norm
    if not st.parameter_min < Y[-1] < st.parameter_max:
        return None
    return Y[:-1], float(Y[-1]), (1 if d[-1] >= 0.0 else -1)


# -- building the curve ------------------------------------------------------------------------
def _curve(kind: str, system, branches: list[Branch], convert) -> Curve:
    N, ev = system.N, system.ev
    rows_U, rows_p2, eig, mask, points = [], [], [], [], []
    for branch in branches:
        specials = dict(zip(np.flatnonzero(branch.special_mask).tolist(), branch.special_points, strict=True))
        for i in range(len(branch)):
            sp = specials.get(i)
            point = None
            if sp is not None:
                point = convert(system, sp, len(rows_U))
                if point is None:
                    continue  # not a codimension-2 point after all (e.g. a neutral saddle)
                points.append(point)
            rows_U.append(branch.unknowns[i])
            rows_p2.append(branch.parameter[i])
            eig.append(branch.eigenvalues[i])
            mask.append(sp is not None)
    U = np.array(rows_U)
    last = branches[-1]
    kappa = U[:, N + 1] if kind == "H" else np.full(len(U), np.nan)
    kinds = [p.kind for p in points]
    summary = ", ".join(f"{kinds.count(k)} {k}" for k in dict.fromkeys(kinds)) or "no special points"
    n_regular = int(np.count_nonzero(~np.array(mask, dtype=bool)))
    stops = "; then ".join(b.message.split("; ")[0] for b in branches)  # the engine's stop messages
    message = f"{stops}; {n_regular} points, {summary}"
    return Curve(kind=kind, parameter_names=ev.problem.parameter_names,
                 unknown_names=ev.problem.unknown_names, n_states=ev.n,
                 parameters=np.column_stack([U[:, N], rows_p2]), unknowns=U[:, :N].copy(),
                 kappa=np.array(kappa, dtype=float), eigenvalues=np.array(eig),
                 special_mask=np.array(mask, dtype=bool), points=points, stop_reason=last.stop_reason,
                 message=message, n_function_evals=ev.n_function_evals, n_segments=len(branches))


def _point(system, sp: SpecialPoint, index: int, kind: str, coefficients: dict) -> Codim2Point:
    N = system.N
    return Codim2Point(kind=kind, name=kind if sp.name == sp.kind else sp.name, index=index,
                       parameters=(float(sp.unknowns[N]), float(sp.parameter)),
                       unknowns=sp.unknowns[:N].copy(), eigenvalues=sp.eigenvalues.copy(),
                       converged=sp.converged, precision=sp.precision, coefficients=coefficients)


ERROR_STEP_FACTORS = (0.5, 2.0)  # difference steps scaled by these estimate a coefficient's error


def with_error(compute, system, X: np.ndarray, estimated: tuple[str, ...]) -> dict[str, float]:
    """``compute(forms, state_forms)`` (a dict of coefficients) at X with the forms' own steps, and
    for each name in ``estimated`` its estimated absolute error ``<name>_error``: the largest change
    when every difference step is scaled by ½ and by 2 (0 with the problem's analytic derivatives;
    inf when a recomputation is not finite). The coefficients themselves are those of factor 1."""
    forms = MultilinearForms(system.ev, X)
    values = compute(forms, StateForms(forms, system.n))
    errors = dict.fromkeys(estimated, 0.0)
    if not forms.exact:
        for factor in ERROR_STEP_FACTORS:
            scaled = MultilinearForms(system.ev, X, factor)
            other = compute(scaled, StateForms(scaled, system.n))
            for name in estimated:
                change = abs(float(other[name]) - float(values[name]))
                errors[name] = max(errors[name], change if math.isfinite(change) else math.inf)
    out: dict[str, float] = {}
    for name, value in values.items():
        out[name] = float(value)
        if name in errors:
            out[f"{name}_error"] = errors[name]
    return out


def _bt_coefficients(system, X: np.ndarray, A: np.ndarray) -> dict[str, float]:
    def compute(forms, state):
        a, b = bogdanov_takens_coefficients(A, state)
        return {"a": a, "b": b}
    return with_error(compute, system, X, ("a", "b"))


def _fold_point(system: FoldSystem, sp: SpecialPoint, index: int) -> Codim2Point | None:
    X = np.append(sp.unknowns, sp.parameter)
    J, _ = system.point(X)
    if sp.kind == "H":  # a pair of the state block on the axis at a fold: zero-Hopf
        return _point(system, sp, index, "ZH", {"omega": float(sp.frequency)})
    if sp.kind == "CP":
        q, p = system.null_vectors(X)
        values = with_error(lambda forms, state: {"c": cusp_coefficient(J[:, :system.N], q, p, forms)},
                            system, X, ("c",))
        return _point(system, sp, index, "CP", values)
    if sp.kind == "BT":
        return _point(system, sp, index, "BT", _bt_coefficients(system, X, J[:system.n, :system.n]))
    return _point(system, sp, index, sp.kind, {})


def _hopf_point(system: HopfSystem, sp: SpecialPoint, index: int) -> Codim2Point | None:
    kappa = float(sp.unknowns[-1])
    X = system.X2(sp.unknowns, sp.parameter)
    A = system.state_matrix(sp.unknowns, sp.parameter)
    size = max(1.0, float(np.max(np.abs(sp.eigenvalues))))
    if sp.kind == "HH":
        found, omega2 = has_complex_pair_on_axis(rest(A, kappa), 1e-8 * size)
        if not found or kappa <= 0.0:
            return None
        return _point(system, sp, index, "HH", {"omega1": math.sqrt(kappa), "omega2": omega2})
    if sp.kind == "ZH":
        return _point(system, sp, index, "ZH", {"omega": math.sqrt(max(kappa, 0.0))})
    if sp.kind == "BT":
        return _point(system, sp, index, "BT", _bt_coefficients(system, X, A))
    if sp.kind == "GH":
        sv = np.linalg.svd(A, compute_uv=False)
        if sv[-1] <= GH_SINGULAR_TOL * sv[0]:  # l1 changed sign through its pole at a ZH point
            return None

        def compute(forms, state):
            terms = hopf_terms(A, math.sqrt(kappa), state)
            return {"l2": second_lyapunov(terms, state), "omega": terms.omega}
        return _point(system, sp, index, "GH", with_error(compute, system, X, ("l2",)))
    return _point(system, sp, index, sp.kind, {})
