"""What a designer reads off a simulated phase: duration, climb, speed, turn radius, excursion, departure.

Departure: each of the 8 dynamic states' deviation from the trim is scaled by its own threshold
(``DEPARTURE_SCALES``: 5 % of the trim airspeed for V, 5° for α, β, φ, θ, 1°/s for p, q, r); the largest
scaled deviation is 1 at the threshold. A phase *departs* from its trim when the scaled deviation over
the last ``END_WINDOW`` of the judged part (a hold: the whole phase; a switch: after settling) exceeds
1: a transient that dies out (a gust on a stable trim) is reported as its maximum but is not a departure.

Excursions (:func:`track_metrics`): along and across the line through the start in the initial flight
direction (the horizontal direction of the air-relative velocity at the start, ψ0 when the airship
hovers): ``lateral_excursion`` is the largest cross-track distance from that line, ``along_track_distance``
the distance along it at the end (signed), ``horizontal_excursion`` the largest horizontal distance
from the start (a straight flight's along-track distance, a helix's diameter).

Turn radius: an algebraic (Kåsa) circle fit to the ground track over the *settled* part of the phase
(after ``settle_s``, by default its second half), reported when the heading turns by at least 90°
there; it is compared with V cos γ/ψ̇ of the phase's trim, or, on a schedule, with the branch's radius
averaged over the same settled samples (at each one's density or altitude: like for like).
"""

from __future__ import annotations

import math

import numpy as np

from airship_cli.model import STATE_NAMES
from airship_cli.model.atmosphere import isa_density
from airship_cli.model.equations import kinematics
from airship_cli.results.records import METRIC_UNITS as METRIC_UNITS  # the metrics' units (re-export)
from airship_cli.units import DEG

TURN_MIN_HEADING_CHANGE = math.pi / 2
MIN_TURN_RATE = 1e-6          # rad/s: slower than this a trim is straight (V/ψ̇ not reported)
MAX_RADIUS = 1e7              # m: a branch turning wider than this counts as straight
DEPARTED = 1.0                # scaled deviation above which a phase has left its trim
DEPARTURE_V_FRACTION = 0.05   # ΔV threshold as a fraction of the trim airspeed
DEPARTURE_ANGLE = math.radians(5.0)   # rad: Δα, Δβ, Δφ, Δθ threshold
DEPARTURE_RATE = math.radians(1.0)    # rad/s: Δp, Δq, Δr threshold
ORBIT_CHUNK = 2048            # samples compared with a cycle's orbit at a time
END_WINDOW = 0.1              # the fraction of the judged part, at its end, that decides a departure


def circle_fit(x: np.ndarray, y: np.ndarray) -> tuple[float, float, float]:
    """(centre x, centre y, radius) of the least-squares circle x² + y² + D x + E y + F = 0."""
    x0, y0 = float(np.mean(x)), float(np.mean(y))
    u, v = x - x0, y - y0
    a = np.column_stack([u, v, np.ones_like(u)])
    coef, *_ = np.linalg.lstsq(a, -(u * u + v * v), rcond=None)
    cx, cy = -coef[0] / 2.0, -coef[1] / 2.0
    return cx + x0, cy + y0, float(math.sqrt(max(cx * cx + cy * cy - coef[2], 0.0)))


def settled_mask(t: np.ndarray, t_start: float, t_end: float, settle_s: float | None) -> np.ndarray:
    settle = 0.5 * (t_end - t_start) if settle_s is None else settle_s
    return t >= t_start + settle


def measured_radius(t, states, t_start, t_end, settle_s) -> tuple[float, float]:
    """(circle-fit radius, path length over heading change) over the settled part; NaN when not turning."""
    mask = settled_mask(t, t_start, t_end, settle_s)
    if mask.sum() < 5:
        return math.nan, math.nan
    psi = states[mask, 8]
    if abs(psi[-1] - psi[0]) < TURN_MIN_HEADING_CHANGE:
        return math.nan, math.nan
    _, _, radius = circle_fit(states[mask, 9], states[mask, 10])
    duration = t[mask][-1] - t[mask][0]
    path = float(np.sum(np.hypot(np.diff(states[mask, 9]), np.diff(states[mask, 10]))))
    return radius, path / abs(psi[-1] - psi[0]) if duration > 0 else math.nan


def departure_scales(trim_states: np.ndarray) -> np.ndarray:
    """Per-state thresholds (SI) of the 8 dynamic states: a scaled deviation of 1 is the threshold."""
    scales = {"V": DEPARTURE_V_FRACTION * max(abs(float(trim_states[0])), 1.0), "p": DEPARTURE_RATE,
              "q": DEPARTURE_RATE, "r": DEPARTURE_RATE}
    return np.array([scales.get(name, DEPARTURE_ANGLE) for name in STATE_NAMES[:8]])


def scaled_deviation(states: np.ndarray, trim_states: np.ndarray, orbit: np.ndarray | None = None) -> np.ndarray:
    """(N, 8) |x − x_trim| / threshold of the 8 dynamic states (see ``departure_scales``); with an ``orbit``
    (K, 8: a stored cycle's states over its period) |x − x_orbit| to each sample's nearest orbit point (in the
    scaled Euclidean norm), the scaled distance from the orbit."""
    trim = np.asarray(trim_states, float)[:8]
    scales = departure_scales(trim)
    x = np.asarray(states, float)[:, :8]
    if orbit is None:
        return np.abs(x - trim[None, :]) / scales[None, :]
    ring = np.asarray(orbit, float)[:, :8] / scales[None, :]
    out = np.empty_like(x)
    for lo in range(0, x.shape[0], ORBIT_CHUNK):       # (chunk, K, 8) at a time: bounded memory
        diff = np.abs(x[lo:lo + ORBIT_CHUNK, None, :] / scales[None, None, :] - ring[None, :, :])
        nearest = np.argmin(np.sum(diff * diff, axis=2), axis=1)
        out[lo:lo + ORBIT_CHUNK] = diff[np.arange(diff.shape[0]), nearest]
    return out


def departure(states: np.ndarray, trim_states: np.ndarray, orbit: np.ndarray | None = None) -> tuple[float, str]:
    """The largest scaled deviation from the trim (or distance from the ``orbit``) over the samples and the
    state where it is."""
    if states.size == 0:
        return math.nan, ""
    dev = np.max(scaled_deviation(states, trim_states, orbit), axis=0)
    i = int(np.argmax(dev))
    return float(dev[i]), STATE_NAMES[i]


def departure_verdict(t: np.ndarray, states: np.ndarray, trim_states: np.ndarray,
                      orbit: np.ndarray | None = None) -> tuple[float, float, str]:
    """(max scaled deviation, scaled deviation over the end window, state of the max) of a judged part
    (from the trim, or with an ``orbit`` from that cycle)."""
    peak, state = departure(states, trim_states, orbit)
    if not state:
        return math.nan, math.nan, ""
    end = t >= t[-1] - END_WINDOW * (t[-1] - t[0])
    tail, _ = departure(states[end], trim_states, orbit)
    return peak, tail, state


def departure_note(peak: float, tail: float, state: str, settled: bool, on_cycle: bool = False) -> str:
    """One wording everywhere: 'departs from the trim', 'returns to the trim' or 'stays at the trim' (a
    flight started on a stored cycle: 'departs from the cycle', 'returns to the cycle', 'stays on the cycle',
    measured as the scaled distance from that orbit)."""
    where = " after settling" if settled else ""
    target, at = ("the cycle", "on") if on_cycle else ("the trim", "at")
    if tail > DEPARTED:
        verdict = f"departs from {target}"
    elif peak > DEPARTED:
        verdict = f"returns to {target}"
    else:
        verdict = f"stays {at} {target}"
    measure = "scaled distance from the orbit" if on_cycle else "scaled deviation"
    return (f"{verdict}{where} ({measure}: max {peak:.3g} in {state}, {tail:.3g} at the end; "
            "departed above 1 = 5 % of V, 5° in α, β, φ, θ, 1°/s in p, q, r)")


def track_metrics(every: np.ndarray, start: np.ndarray) -> dict[str, float]:
    """Excursions of the samples ``every`` (N, 12) from the 12-state ``start``: the largest cross-track
    distance from the line through the start in the initial flight direction (``lateral_excursion``), the
    along-track distance at the end (``along_track_distance``) and the largest horizontal distance from
    the start (``horizontal_excursion``), all in m."""
    s = np.asarray(start, float)
    _, north, east, _ = kinematics(s[0], s[1], s[2], s[4], s[5], s[6], s[7], s[8])
    track = math.atan2(float(east), float(north)) if math.hypot(float(north), float(east)) > 1e-9 else float(s[8])
    dx, dy = every[:, 9] - s[9], every[:, 10] - s[10]
    along = dx * math.cos(track) + dy * math.sin(track)
    cross = -dx * math.sin(track) + dy * math.cos(track)
    return {"lateral_excursion": float(np.max(np.abs(cross))), "along_track_distance": float(along[-1]),
            "horizontal_excursion": float(np.max(np.hypot(dx, dy)))}


def phase_metrics(t, states, y_start, y_end, t_start, t_end, settle_s, kind: str, trim=None,
                  schedule=None) -> tuple[dict[str, float], list[str]]:
    """Metrics (SI, see METRIC_UNITS) and notes of one phase."""
    every = np.vstack([y_start[None, :], states, y_end[None, :]])
    m = {"duration": t_end - t_start, "altitude_start": -y_start[11], "altitude_end": -y_end[11],
         "altitude_change": y_start[11] - y_end[11], "density_end": isa_density(-y_end[11]),
         "mean_airspeed": float(np.mean(every[:, 0])), **track_metrics(every, y_start)}
    m["radius_measured"], m["radius_path"] = measured_radius(t, states, t_start, t_end, settle_s)
    notes: list[str] = []
    m["radius_trim"] = math.nan
    m["departure_max"] = m["departure_end"] = math.nan
    if trim is not None:
        if abs(trim.output("turn_rate")) > MIN_TURN_RATE:
            m["radius_trim"] = abs(trim.output("turn_radius"))
        settled = settled_mask(t, t_start, t_end, settle_s)
        judged = np.ones_like(settled) if kind == "hold" or not settled.any() else settled
        if judged.any():
            orbit = getattr(trim, "orbit", None)
            m["departure_max"], m["departure_end"], state = departure_verdict(t[judged], states[judged],
                                                                              trim.states, orbit)
            notes.append(departure_note(m["departure_max"], m["departure_end"], state, not judged.all(),
                                        on_cycle=orbit is not None))
    elif schedule is not None:
        m["radius_trim"], note = schedule_radius(schedule, t, states, y_end, settled_mask(t, t_start, t_end, settle_s))
        notes += [note] if note else []
    return {k: float(v) for k, v in m.items()}, notes


def schedule_radius(schedule, t, states, y_end, settled) -> tuple[float, str]:
    """The schedule's designed radius V cos γ/ψ̇ where the ground track was fitted: the branch's radius at
    the density (or altitude) of every settled sample, averaged as the circle fit weighs them (like for
    like: not the radius at the end of the phase), and a note saying what is compared; (NaN, "") for a
    schedule without a turning branch. Without settled samples: the radius at the phase's end."""
    if schedule.turn_radius is None or schedule.against not in ("density", "altitude"):
        return math.nan, ""
    radius = np.abs(np.asarray(schedule.turn_radius, float))
    if not (np.all(np.isfinite(radius)) and np.max(radius) < MAX_RADIUS):
        return math.nan, ""
    fitted = states[settled] if settled.sum() >= 5 else np.asarray(y_end, float)[None, :]
    altitude = -fitted[:, 11]
    at = altitude if schedule.against == "altitude" else np.array([isa_density(h) for h in altitude])
    designed = np.interp(at, schedule.axis, radius)
    unit = "kg/m^3" if schedule.against == "density" else "m"
    where = (f"{schedule.against} {at.min():.4g} .. {at.max():.4g} {unit}, t = {t[settled][0]:.0f} .. "
             f"{t[settled][-1]:.0f} s" if settled.sum() >= 5 else f"the end, {schedule.against} {at[0]:.4g} {unit}")
    return float(np.mean(designed)), (f"R trim: the schedule's designed radius over the fitted part ({where}), "
                                      f"{designed.min():.1f} .. {designed.max():.1f} m, mean {np.mean(designed):.1f} m")


def schedule_notes(schedule, flown: np.ndarray) -> list[str]:
    """Where the flown part of a branch schedule is infeasible, unstable or beyond the branch."""
    if schedule is None or schedule.against == "time" or flown.size == 0:
        return []
    lo, hi = float(np.min(flown)), float(np.max(flown))
    unit = "kg/m^3" if schedule.against == "density" else "m"
    notes = []
    slack = 1e-9 * (schedule.axis[-1] - schedule.axis[0])
    if lo < schedule.axis[0] - slack or hi > schedule.axis[-1] + slack:
        notes.append(f"flew beyond the branch ({schedule.against} {schedule.axis[0]:.4g} .. "
                     f"{schedule.axis[-1]:.4g} {unit}); the end controls were held there")
    rows = (schedule.axis >= lo) & (schedule.axis <= hi)
    for mask, what in ((schedule.feasible, "infeasible"), (schedule.stable, "unstable")):
        if mask is None or not rows.any():
            continue
        bad = rows & ~mask
        if bad.any():
            a = schedule.axis[bad]
            notes.append(f"the branch is {what} over {schedule.against} {a.min():.4g} .. {a.max():.4g} {unit} "
                         f"({bad.sum()} of {rows.sum()} flown branch points)")
    return notes


def saturation_notes(names, fraction: np.ndarray) -> list[str]:
    return [f"{n} saturated {100 * f:.0f}% of the time" for n, f in zip(names, fraction, strict=True) if f > 0]


def limit_notes(vehicle, states: np.ndarray) -> list[str]:
    """Where the flight leaves the vehicle's state limits (airspeed, α, β)."""
    notes = []
    for name, (lo, hi) in vehicle.limits.states.items():
        if name not in STATE_NAMES or states.size == 0:
            continue
        values = states[:, STATE_NAMES.index(name)]
        scale, unit = (1.0, "m/s") if name == "V" else (1.0 / DEG, "deg")
        if values.max() > hi:
            notes.append(f"{name} exceeds its limit: up to {values.max() * scale:.4g} > {hi * scale:.4g} {unit}")
        if values.min() < lo:
            notes.append(f"{name} exceeds its limit: down to {values.min() * scale:.4g} < {lo * scale:.4g} {unit}")
    return notes
