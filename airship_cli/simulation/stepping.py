"""One solver run of a phase piece: the step loop of ``scipy.integrate.solve_ivp`` (forward in time,
terminal events, output at ``t_eval``), with the model-domain bounds checked by one compiled call
per step instead of one Python call per bound.

It drives the same scipy solver objects (LSODA, RK45, DOP853, Radau, BDF) the same way solve_ivp
does: the same steps, the same interpolant at the same sample times, and the same event location
(``brentq`` on the step's interpolant, xtol = rtol = 4 eps, the earliest terminal root ends the run),
so the numbers are those of solve_ivp to the bit (``tests/simulation/test_stepping.py`` compares).
What changes is the cost of a step: solve_ivp calls every event function in Python and compares
their signs with numpy; here the bounds ``y[i]·sign − offset`` are one compiled call, and only the
phase's few other events (end conditions, wall clock, Ctrl-C) are Python calls. With LSODA and a
right-hand side that is one compiled call (``rhs.compiled_rhs``), LSODA's C loop calls that kernel
itself (no Python frame per evaluation), and the samples of a step without an event are taken from
LSODA's Nordsieck array directly (the arithmetic of scipy's ``LsodaDenseOutput``, without building
it). LSODA and ``brentq`` are scipy's on their compiled routines alone (``simulation/lsoda.py``: a flight
imports neither scipy.integrate nor scipy.optimize, 0.25-0.35 s); another method loads scipy.integrate.
"""

from __future__ import annotations

import importlib
from bisect import bisect_right
from dataclasses import dataclass

import numpy as np

from airship_cli.simulation.flight_kernels import bounds_step as _bounds_step
from airship_cli.simulation.lsoda import LSODA, brentq

METHODS = ("RK23", "RK45", "DOP853", "Radau", "BDF", "LSODA")
EPS = np.finfo(float).eps
MESSAGES = {0: "The solver successfully reached the end of the integration interval.",
            1: "A termination event occurred."}


@dataclass(frozen=True)
class Bounds:
    """Terminal events ``g_k(y) = y[index_k]·sign_k − offset_k`` crossed in ``direction_k``."""

    index: np.ndarray       # (k,) int64
    sign: np.ndarray        # (k,) float
    offset: np.ndarray      # (k,) float
    direction: np.ndarray   # (k,) float

    def values(self, y: np.ndarray) -> np.ndarray:
        return y[self.index] * self.sign - self.offset

    def function(self, k: int):
        """``g_k(t, y)`` alone (the event location's), the same operations as :meth:`values`."""
        i, sign, offset = int(self.index[k]), float(self.sign[k]), float(self.offset[k])
        return lambda t, y: y[i] * sign - offset


@dataclass
class Solution:
    """What ``solve_ivp`` returns, the fields a phase reads."""

    t: np.ndarray
    y: np.ndarray
    t_events: list
    y_events: list
    nfev: int
    status: int
    message: str


def _active(g, g_new, direction) -> np.ndarray:
    """Indices of the events that crossed in their direction (scipy's ``find_active_events``)."""
    g, g_new = np.asarray(g), np.asarray(g_new)
    up = (g <= 0) & (g_new >= 0)
    down = (g >= 0) & (g_new <= 0)
    either = up | down
    mask = up & (direction > 0) | down & (direction < 0) | either & (direction == 0)
    return np.nonzero(mask)[0]


def _crossed(g, g_new, direction) -> bool:
    """True when :func:`_active` finds an event (a plain loop: cheaper for a few Python events)."""
    for a, b, d in zip(g, g_new, direction, strict=True):
        up = a <= 0 and b >= 0
        down = a >= 0 and b <= 0
        if (up and d > 0) or (down and d < 0) or ((up or down) and d == 0):
            return True
    return False


def _first_root(sol, functions, active: np.ndarray, t_old: float, t: float) -> tuple[int, float]:
    """(event, time) of the earliest root among the active terminal events (brentq on the interpolant)."""
    roots = np.asarray([brentq(lambda s, f=functions[k]: f(s, sol(s)), t_old, t, xtol=4 * EPS, rtol=4 * EPS)
                        for k in active])
    order = np.argsort(roots)
    return int(active[order[0]]), float(roots[order[0]])


def _lsoda_calls_kernel(solver, fun) -> bool:
    """Hand LSODA's C loop the compiled kernel of ``fun`` and its data (``fun.kernel(t, y, *fun.args)``,
    see ``rhs.compiled_rhs``): each evaluation is then one call from C instead of scipy's two Python
    wrappers and ``fun`` around the same call (the same function of the same float and contiguous float64
    array: the same numbers). LSODA counts those evaluations itself. False (nothing changed) for another
    method or right-hand side."""
    kernel = getattr(fun, "kernel", None)
    if kernel is None or not isinstance(solver, LSODA):
        return False
    ode = solver._lsoda_solver                   # scipy's ode object: its f and f_params go to the C call
    ode.f = kernel
    ode.set_f_params(*fun.args)
    return True


def _evaluations(solver, direct: bool) -> int:
    """The right-hand side evaluations: LSODA's own count (IWORK(12), NFE) when it called the kernel."""
    return int(solver._lsoda_solver._integrator.iwork[11]) if direct else solver.nfev


def _lsoda_samples(solver, times: np.ndarray) -> np.ndarray:
    """``solver.dense_output()(times)`` of LSODA: scipy's ``LSODA._dense_output_impl`` and
    ``LsodaDenseOutput._call_impl`` operation for operation (the same Nordsieck columns, powers and
    ``np.dot``), without the two objects."""
    integrator = solver._lsoda_solver._integrator
    iwork, rwork = integrator.iwork, integrator.rwork
    order, h, n = iwork[13], rwork[11], solver.n
    yh = rwork[20:20 + (order + 1) * n].reshape((n, order + 1), order="F").copy()
    if iwork[14] < order:
        yh[:, -1] *= (h / rwork[10]) ** order
    powers = _POWERS.get(int(order))
    if powers is None:
        powers = _POWERS[int(order)] = np.arange(order + 1)[:, None]
    return np.dot(yh, ((times - solver.t) / h) ** powers)


_POWERS: dict[int, np.ndarray] = {}     # order -> the exponents 0 .. order as a column (LsodaDenseOutput.p)


def solver_class(method: str) -> type:
    """The solver ``method`` (one of :data:`METHODS`): LSODA on scipy's compiled routine alone
    (``simulation/lsoda.py``), the others from ``scipy.integrate`` when a phase asks for one."""
    if method == "LSODA":
        return LSODA
    if method not in METHODS:
        raise KeyError(method)
    return getattr(importlib.import_module("scipy.integrate"), method)


def solve(fun, t_span, y0, *, method: str, t_eval: np.ndarray, rtol: float, atol: float, max_step: float,
          events=(), bounds: Bounds | None = None) -> Solution:
    """``solve_ivp(fun, t_span, y0, method, t_eval, events=events + bounds, rtol, atol, max_step)`` for
    terminal events only, forward in time (``t_eval`` sorted inside ``t_span``)."""
    t0, tf = map(float, t_span)
    solver = solver_class(method)(fun, t0, np.asarray(y0), tf, vectorized=False, rtol=rtol, atol=atol,
                                  max_step=max_step)
    direct = _lsoda_calls_kernel(solver, fun)
    nordsieck = isinstance(solver, LSODA)
    y0 = solver.y
    direction = np.array([getattr(e, "direction", 0.0) for e in events], float)
    signs = direction.tolist()
    g = [e(t0, y0) for e in events]
    n_bounds = 0 if bounds is None else bounds.index.size
    functions = list(events) + ([bounds.function(k) for k in range(n_bounds)] if n_bounds else [])
    directions = np.concatenate([direction, bounds.direction]) if n_bounds else direction
    if n_bounds:
        gb, gb_new = bounds.values(y0), np.empty(n_bounds)
    t_events: list[list] = [[] for _ in functions]
    y_events: list[list] = [[] for _ in functions]
    ts, ys, t_eval_i, status, message = [], [], 0, None, None
    t_eval = np.asarray(t_eval, float)
    samples = t_eval.tolist()
    while status is None:
        message = solver.step()
        if solver.status == "finished":
            status = 0
        elif solver.status == "failed":
            status = -1
            break
        t_old, t, y = solver.t_old, solver.t, solver.y
        sol = None
        g_new = [e(t, y) for e in events]
        crossed = n_bounds and _bounds_step(y, bounds.index, bounds.sign, bounds.offset, bounds.direction, gb,
                                            gb_new)
        if crossed or _crossed(g, g_new, signs):
            active = _active(np.concatenate([g, gb]), np.concatenate([g_new, gb_new]), directions) if n_bounds \
                else _active(g, g_new, direction)
            sol = solver.dense_output()
            k, root = _first_root(sol, functions, active, t_old, t)
            t_events[k].append(root)
            y_events[k].append(sol(root))
            status, t = 1, root
            y = sol(t)
        g = g_new
        if n_bounds:
            gb, gb_new = gb_new, gb
        t_eval_i_new = bisect_right(samples, t)            # np.searchsorted(t_eval, t, side="right")
        if t_eval_i_new > t_eval_i:
            t_eval_step = t_eval[t_eval_i:t_eval_i_new]
            ts.append(t_eval_step)
            if sol is None and nordsieck:
                ys.append(_lsoda_samples(solver, t_eval_step))
            else:
                ys.append((sol or solver.dense_output())(t_eval_step))
            t_eval_i = t_eval_i_new
    message = MESSAGES.get(status, message)
    return Solution(t=np.hstack(ts) if ts else [], y=np.hstack(ys) if ys else [],
                    t_events=[np.asarray(te) for te in t_events], y_events=[np.asarray(ye) for ye in y_events],
                    nfev=_evaluations(solver, direct), status=status, message=message)
