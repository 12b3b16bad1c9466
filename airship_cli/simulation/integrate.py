"""One phase = one solver run (``stepping.solve``: solve_ivp's step loop; one run per gust window, see
below), with terminal events for its end conditions.

Besides the phase's own end conditions, safety events stop a flight that leaves the model's domain
(airspeed below 0.5 m/s, |α|, |β|, |θ| or |φ| above 80°, altitude outside the standard atmosphere); such a
phase ends with status ``failed``, and so does a phase that *starts* outside that domain (it is not
flown). A phase that reaches its ``max_duration_s`` before its end condition ends ``incomplete``.

An end condition needs a crossing after the phase start: when the flight starts at the end value
(within :data:`START_TOLERANCE`), or on the wrong side of it for the condition's ``direction``, the
event is armed only once the quantity has been on the side the crossing starts from, so neither the
start point nor rounding noise around the value ends the phase.

Output samples lie on the global grid ``k / sample_rate_hz``; each phase emits the grid indices from
``first_sample`` up to its end (a grid time within rounding of the phase end is kept, at the end time),
so consecutive phases neither drop nor repeat a sample at their boundary.

With gusts the step bound ``duration / 8`` applies only inside the gust windows: the phase is then
integrated in pieces split at the window edges, each piece one solver run with its own bound.
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass

import numpy as np

from airship_cli.model import OUTPUT_NAMES, outputs
from airship_cli.model.atmosphere import isa_density
from airship_cli.model.domain import FLIGHT_ALTITUDE_RANGE_M, FLIGHT_ANGLE_LIMIT, MIN_AIRSPEED
from airship_cli.model.names import ALPHA, BETA, PHI, STATE12_NAMES, THETA, Z_E, V
from airship_cli.simulation import stepping
from airship_cli.simulation.spec import EndCondition, Integrator
from airship_cli.simulation.stepping import Bounds

ALTITUDE_RANGE = FLIGHT_ALTITUDE_RANGE_M
START_TOLERANCE = 1e-9     # |q − value| ≤ this · max(1, |value|) (SI): the flight starts at the end value
GRID_TOLERANCE = 1e-9      # in output steps: a grid time this close to a phase end belongs to that phase
_STATE_INDEX = {n: i for i, n in enumerate(STATE12_NAMES)}


INTERRUPTED = "interrupted (Ctrl-C)"


@dataclass(frozen=True)
class PhaseRun:
    t: np.ndarray          # (n,) sample times inside the phase
    y: np.ndarray          # (n, 12)
    t_end: float
    y_end: np.ndarray      # (12,)
    reason: str
    status: str            # ok, incomplete, failed
    n_function_evals: int


def quantity_function(name: str, law, vehicle):
    """``q(t, y) -> float`` of a state or model output along the trajectory (SI)."""
    if name in _STATE_INDEX:
        i = _STATE_INDEX[name]
        return lambda t, y: y[i]
    if name == "altitude":
        return lambda t, y: -y[Z_E]
    if name == "density":
        return lambda t, y: isa_density(-y[Z_E])
    k = OUTPUT_NAMES.index(name)

    def value(t, y):
        rho = isa_density(-y[Z_E])
        return float(outputs(y[:8], np.array(law(t, -y[Z_E], rho)), rho, vehicle)[k])

    return value


def _event(function, direction: float):
    function.terminal = True
    function.direction = direction
    return function


def _beyond(gap: float, direction: float, tolerance: float) -> bool:
    """True when ``gap = q − value`` is on the side a crossing in ``direction`` starts from, by more than
    ``tolerance`` (either side for direction 0)."""
    if direction > 0.0:
        return gap < -tolerance
    if direction < 0.0:
        return gap > tolerance
    return abs(gap) > tolerance


def _crossing_function(q, value: float, direction: float, tolerance: float, start: float):
    """The event function ``q − value`` of a crossing in ``direction``.

    When the start is not already on the side the crossing starts from (by more than ``tolerance``), the
    function is NaN until the quantity has been there at a solver step (scipy detects no crossing next to
    a NaN): neither the start point nor rounding noise around the value ends a phase."""
    if _beyond(start - value, direction, tolerance):
        return lambda t, y: q(t, y) - value
    armed = False

    def g(t, y):
        nonlocal armed
        gap = q(t, y) - value
        if not armed:
            if not _beyond(gap, direction, tolerance):
                return math.nan
            armed = True
        return gap

    return g


def end_events(conditions: tuple[EndCondition, ...], t0: float, y0: np.ndarray, law, vehicle):
    """(events, labels) of the crossing conditions.

    Without a direction, a condition ends the phase when the quantity reaches the value from the side it
    starts on; when it starts at the value (within :data:`START_TOLERANCE`), when it comes back to it
    after leaving it. With a direction, the quantity must first be on the far side of the value (below
    it for ``up``) by more than that tolerance."""
    events, labels = [], []
    for cond in conditions:
        if cond.quantity == "time":
            continue
        q = quantity_function(cond.quantity, law, vehicle)
        start = q(t0, y0)
        tolerance = START_TOLERANCE * max(1.0, abs(cond.value))
        direction = {"up": 1.0, "down": -1.0, "any": 0.0}.get(cond.direction or "", None)
        if direction is None:
            gap = start - cond.value
            direction = 0.0 if abs(gap) <= tolerance else 1.0 if gap < 0.0 else -1.0
        events.append(_event(_crossing_function(q, cond.value, direction, tolerance, start), direction))
        labels.append(f"{cond.key} = {cond.display:g}")
    return events, labels


def _latch_event(fired, t0: float):
    """A terminal event that fires at the first solver step after ``fired()`` has become true.

    Once it is true at time t_late > t0 the function is +1 before t_late and -1 from it on, a
    function of t alone, so the event locator finds t_late however often it evaluates it."""
    late: list[float] = []

    def g(t, y):
        if not late and t > t0 and fired():
            late.append(t)
        return 1.0 if not late or t < late[0] else -1.0

    return _event(g, -1.0)


def wall_clock_event(max_wall_s: float, t0: float):
    """A terminal event that fires at the first solver step after ``max_wall_s`` of wall time."""
    deadline = time.monotonic() + max_wall_s
    return _latch_event(lambda: time.monotonic() > deadline, t0)


def stop_event(stop: threading.Event, t0: float):
    """A terminal event that fires at the first solver step after ``stop`` is set (Ctrl-C)."""
    return _latch_event(stop.is_set, t0)


def safety_bounds() -> tuple[Bounds, list[str]]:
    """The model's domain as terminal bounds ``y[i]·sign − offset`` (one compiled check per step) and
    their labels."""
    lo, hi = ALTITUDE_RANGE
    rows = [(V, 1.0, MIN_AIRSPEED, -1.0, f"airspeed below {MIN_AIRSPEED:g} m/s"),
            (Z_E, -1.0, lo, -1.0, f"altitude below {lo:g} m"), (Z_E, -1.0, hi, 1.0, f"altitude above {hi / 1e3:g} km")]
    for i, name in ((ALPHA, "alpha"), (BETA, "beta"), (PHI, "phi"), (THETA, "theta")):
        label = f"|{name}| above {math.degrees(FLIGHT_ANGLE_LIMIT):g} deg (the model's domain)"
        rows += [(i, 1.0, FLIGHT_ANGLE_LIMIT, 1.0, label), (i, 1.0, -FLIGHT_ANGLE_LIMIT, -1.0, label)]
    index, sign, offset, direction, labels = zip(*rows, strict=True)
    bounds = Bounds(np.array(index, np.int64), np.array(sign, float), np.array(offset, float),
                    np.array(direction, float))
    return bounds, list(labels)


def outside_domain(t: float, y: np.ndarray) -> str | None:
    """Which safety bound (label) the state is already beyond, or None inside the model's domain."""
    if not np.all(np.isfinite(y)):
        return "the state is not finite"
    bounds, labels = safety_bounds()
    beyond = bounds.values(np.asarray(y, float)) * bounds.direction > 0.0   # on the side its crossing leads to
    return labels[int(np.argmax(beyond))] if beyond.any() else None


def sample_grid(first: int, t0: float, t_stop: float, dt: float) -> np.ndarray:
    """The output times of a phase: grid times ``k·dt`` (k ≥ ``first``) in [t0, t_stop], a grid time
    within rounding of t_stop (or t0) moved onto it."""
    def slack(x: float) -> float:
        return GRID_TOLERANCE + 8.0 * np.finfo(float).eps * abs(x)

    lo, hi = t0 / dt, t_stop / dt
    k0 = max(first, math.ceil(lo - slack(lo)))
    k1 = math.floor(hi + slack(hi))
    return np.clip(np.arange(k0, k1 + 1) * dt, t0, t_stop)


def _pieces(max_step, t0: float, t_stop: float) -> list[tuple[float, float, float]]:
    if callable(max_step):
        return max_step(t0, t_stop)
    return [(t0, t_stop, max_step)]


def integrate_phase(rhs, t0: float, y0: np.ndarray, conditions: tuple[EndCondition, ...], cap_s: float,
                    grid_dt: float, integ: Integrator, max_step, law, vehicle, first_sample: int = 0,
                    cap_is_default: bool = False, stop: threading.Event | None = None) -> PhaseRun:
    """Integrate from (t0, y0) until an end condition, a safety event or the duration cap.

    ``max_step``: a step bound, or ``f(t0, t_stop) -> [(t_a, t_b, bound), ...]`` pieces of the phase
    with their own bounds. ``first_sample``: the first grid index the phase may emit. ``stop``: once
    set (Ctrl-C), the phase ends at the next solver step, status ``incomplete``, reason INTERRUPTED."""
    y0 = np.asarray(y0, float)
    timed = [c.value for c in conditions if c.quantity == "time"]
    duration = min([cap_s, *timed])
    t_stop = t0 + duration
    t_eval = sample_grid(first_sample, t0, t_stop, grid_dt)
    outside = outside_domain(t0, y0)
    if outside is not None:
        keep = t_eval.size > 0 and t_eval[0] == t0 and _evaluates(rhs, t0, y0)
        return PhaseRun(t_eval[:1] if keep else np.zeros(0), y0[None, :] if keep else np.zeros((0, 12)), t0, y0,
                        f"failed: {outside} at the phase start", "failed", 0)
    events, labels = end_events(conditions, t0, y0, law, vehicle)
    ends = len(events)
    events.append(wall_clock_event(integ.max_wall_s, t0))
    labels.append(f"failed: the phase's wall-time limit integrator.max_wall_s = {integ.max_wall_s:g} s was reached")
    if stop is not None:
        events.append(stop_event(stop, t0))
        labels.append(INTERRUPTED)
    bounds, bound_labels = safety_bounds()
    labels += [f"failed: {label}" for label in bound_labels]
    t_parts, y_parts, nfev = [], [], 0
    t_a, y_a = t0, y0
    for _, t_b, step in _pieces(max_step, t0, t_stop):
        inside = t_eval[(t_eval > t_a) | ((t_eval == t_a) & (t_a == t0))]
        inside = inside[inside <= t_b]
        extra = not (inside.size and inside[-1] == t_b)
        try:
            sol = stepping.solve(rhs, (t_a, t_b), y_a, method=integ.method, events=events, bounds=bounds,
                                 t_eval=np.append(inside, t_b) if extra else inside,
                                 rtol=integ.rtol, atol=integ.atol, max_step=step)
        except (ValueError, ArithmeticError) as exc:
            t, y = _joined(t_parts, y_parts)
            return PhaseRun(t, y, t_a, y_a, f"failed: the model could not be evaluated ({exc})", "failed", nfev)
        nfev += sol.nfev
        t, y = np.asarray(sol.t, float), np.asarray(sol.y, float).reshape(12, -1).T   # sol.y is [] on a failure
        y_final = np.asarray(y[-1] if len(t) else y_a, float)
        t_final = float(t[-1]) if len(t) else t_a
        if extra and len(t) and t[-1] == t_b:
            t, y = t[:-1], y[:-1]
        t_parts.append(t)
        y_parts.append(y)
        if sol.status == -1:
            t, y = _joined(t_parts, y_parts)
            return PhaseRun(t, y, t_final, y_final, f"failed: {sol.message}", "failed", nfev)
        for i, times in enumerate(sol.t_events):
            if len(times):
                t, y = _joined(t_parts, y_parts)
                t_end, y_end = float(times[0]), np.asarray(sol.y_events[i][0], float)
                if i < ends:
                    return PhaseRun(t, y, t_end, y_end, labels[i], "ok", nfev)
                if labels[i] == INTERRUPTED:
                    return PhaseRun(t, y, t_end, y_end, INTERRUPTED, "incomplete", nfev)
                return PhaseRun(t, y, t_end, y_end, labels[i], "failed", nfev)
        t_a, y_a = t_b, y_final
    t, y = _joined(t_parts, y_parts)
    if timed and duration == min(timed):
        return PhaseRun(t, y, t_stop, y_a, f"time_s = {duration:g}", "ok", nfev)
    waiting = ", ".join(labels[:ends]) or "its end condition"   # the end conditions only, not the safety events
    cap = f"max_duration_s = {cap_s:g}" + (" (the default cap; set max_duration_s to fly longer)"
                                           if cap_is_default else "")
    return PhaseRun(t, y, t_stop, y_a, f"{cap} reached before {waiting}", "incomplete", nfev)


def _evaluates(rhs, t: float, y: np.ndarray) -> bool:
    """True when the right-hand side gives finite rates at (t, y) (the start sample can be stored)."""
    try:
        return bool(np.all(np.isfinite(rhs(t, y))))
    except (ValueError, ArithmeticError):
        return False


def _joined(t_parts, y_parts) -> tuple[np.ndarray, np.ndarray]:
    if not t_parts:
        return np.zeros(0), np.zeros((0, 12))
    if len(t_parts) == 1:
        return t_parts[0], y_parts[0]
    return np.concatenate(t_parts), np.vstack(y_parts).reshape(-1, 12)
