"""The model's valid domain: where a trim is a flight and where a flight leaves the model.

One definition read by the start search (its box and its plausibility test), calibration (which trims
count) and the simulator (its departure events). The equations hold at any angle; what bounds the
domain is the description of a flight by flow angles and Euler angles:

- airspeed at least :data:`MIN_AIRSPEED` (V = 0 is a trivial "trim", and α, β are undefined there);
- a trim's flow and attitude angles α, β, φ, θ strictly inside ±:data:`TRIM_ANGLE_LIMIT` (90°): past it
  the angles wrap (θ = 180° − θ', φ' = φ + 180° describe the same attitude) and a second, equivalent
  root of the trim equations appears;
- a trim's controls inside their ``domain`` of the table (:data:`airship_cli.model.names.CONTROLS`):
  surface deflections below 90° (the vehicle format's largest fin deflection), the tilt within ±180°
  (where it wraps);
- a flight leaves the domain when one of them passes ±:data:`FLIGHT_ANGLE_LIMIT` (80°), before the
  Euler angles' singularity at θ = ±90°, when V falls below :data:`MIN_AIRSPEED`, or when its altitude
  leaves :data:`FLIGHT_ALTITUDE_RANGE_M`.
"""

from __future__ import annotations

import math

import numpy as np

from airship_cli.model.names import ALPHA, BETA, CONTROLS, PHI, THETA, V

MIN_AIRSPEED = 0.5                        # m/s
TRIM_ANGLE_LIMIT = math.pi / 2            # rad: |α|, |β|, |φ|, |θ| of a trim strictly below
FLIGHT_ANGLE_LIMIT = math.radians(80.0)   # rad: a flight ends when |α|, |β|, |φ| or |θ| passes it
# m: a flight ends when its altitude leaves this range, 100 m and 1 km inside the standard atmosphere's
# (model.atmosphere.MIN_ALTITUDE_M, MAX_ALTITUDE_M), so that a step past the bound is still evaluable
FLIGHT_ALTITUDE_RANGE_M = (-900.0, 85_000.0)
DOMAIN_ANGLES = ("alpha", "beta", "phi", "theta")
_ANGLE_INDEX = (ALPHA, BETA, PHI, THETA)
_CONTROL_DOMAIN = np.array([np.inf if c.domain is None else c.domain for c in CONTROLS])

TRIM_DOMAIN_TEXT = f"V ≥ {MIN_AIRSPEED:g} m/s, |α|, |β|, |φ|, |θ| < {math.degrees(TRIM_ANGLE_LIMIT):g}°"
# The flight-path angle of a trim is likewise inside ±90° (γ = ±90° is vertical flight, past it the
# flight is reversed): a held value (a constraint) outside these open intervals, or V below MIN_AIRSPEED,
# has no trim in the domain.
TRIM_BOUNDED_ANGLES = (*DOMAIN_ANGLES, "gamma")


def trim_value_in_domain(name: str, value: float) -> bool:
    """Whether a trim can have state or output ``name`` at ``value`` (SI): V ≥ MIN_AIRSPEED, the angles
    of TRIM_BOUNDED_ANGLES strictly inside ±TRIM_ANGLE_LIMIT, any other quantity any finite value."""
    if name == "V":
        return value >= MIN_AIRSPEED
    return name not in TRIM_BOUNDED_ANGLES or abs(value) < TRIM_ANGLE_LIMIT


def trim_in_domain(states, controls=None) -> bool:
    """Whether the 8 (or 12) states are finite, fly (V ≥ MIN_AIRSPEED) and have unwrapped angles, and the
    controls (when given, all of them in the table's order) are finite and within their domain (the
    bound included: the vehicle format allows a 90° fin deflection and a 180° tilt)."""
    x = np.asarray(states, dtype=float)
    ok = bool(np.all(np.isfinite(x)) and x[V] >= MIN_AIRSPEED
              and np.all(np.abs(x[list(_ANGLE_INDEX)]) < TRIM_ANGLE_LIMIT))
    if controls is None or not ok:
        return ok
    u = np.asarray(controls, dtype=float)
    return bool(np.all(np.isfinite(u)) and np.all(np.abs(u) <= _CONTROL_DOMAIN))


def trim_margin(states) -> float:
    """How far the 8 states lie inside the trim domain: min(V − MIN_AIRSPEED [m/s], TRIM_ANGLE_LIMIT − |angle| [rad]
    for α, β, φ, θ); positive inside, zero on its edge (a terminal event of the branches: beyond it the
    equations still have roots, such as V ≈ 0 with a rudder at −245°, but no flight)."""
    margin = float(states[V]) - MIN_AIRSPEED
    for i in _ANGLE_INDEX:
        margin = min(margin, TRIM_ANGLE_LIMIT - abs(float(states[i])))
    return margin


def trim_box(names) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper) bounds of unknowns named ``names``: V ≥ MIN_AIRSPEED, the angles within
    ±TRIM_ANGLE_LIMIT, everything else free."""
    names = list(names)
    lower, upper = np.full(len(names), -np.inf), np.full(len(names), np.inf)
    lower[names.index("V")] = MIN_AIRSPEED
    for name in DOMAIN_ANGLES:
        lower[names.index(name)], upper[names.index(name)] = -TRIM_ANGLE_LIMIT, TRIM_ANGLE_LIMIT
    return lower, upper
