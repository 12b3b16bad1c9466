"""Derived outputs of a state: γ, μ, turn rate and radius, thrust, power, altitude, coefficients."""

from __future__ import annotations

import numpy as np

from airship_cli.model import equations as eq
from airship_cli.model.aero import coefficients
from airship_cli.model.atmosphere import MAX_ALTITUDE_M, MIN_ALTITUDE_M, altitude_from_density, isa
from airship_cli.model.dynamics import flight_path_angle, thrust_N, wind_bank_angle
from airship_cli.model.names import AILERON, ELEVATOR, N_STATES, OUTPUT_NAMES, RUDDER, THROTTLE

_RHO_LO = float(isa(MAX_ALTITUDE_M)[2])
_RHO_HI = float(isa(MIN_ALTITUDE_M)[2])


def altitude_or_nan(density):
    """Standard-atmosphere altitude of a density, NaN outside the table instead of an error."""
    rho = np.asarray(density, dtype=float)
    ok = np.isfinite(rho) & (rho >= _RHO_LO) & (rho <= _RHO_HI)
    alt = altitude_from_density(np.where(ok, rho, 0.1))
    return np.where(ok, alt, np.nan)


def turn_rate_radps(q, r, phi, theta):
    """ψ̇ of Eq. 9 (complex-step safe)."""
    return eq.turn_rate(q, r, phi, theta)


STRAIGHT_TURN_RATE = 1e-9   # rad/s: |ψ̇| at or below this is straight flight (one turn in 200 years)


def turn_radius_m(V, gamma, turn_rate):
    """Horizontal turn radius V cos γ / ψ̇ (m), signed like ψ̇; +inf in straight flight.

    The one formula of the turn radius (trims, flights, compiled or not). Straight flight is
    |ψ̇| ≤ STRAIGHT_TURN_RATE: the round-off ψ̇ (1e-20 rad/s and less) of a straight trim would give
    radii of ±1e25 m and more."""
    turn_rate = np.asarray(turn_rate, dtype=float)
    straight = np.abs(turn_rate) <= STRAIGHT_TURN_RATE        # False for NaN: NaN stays NaN
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        radius = np.asarray(V, dtype=float) * np.cos(gamma) / np.where(straight, 1.0, turn_rate)
    return np.where(straight, np.inf, radius)


def outputs(x, controls, density, vehicle):
    """(len(OUTPUT_NAMES), ...) array for the 8-state (or 12-state: the first 8 are used) ``x``.

    turn_rate is ψ̇ of Eq. 9; turn_radius the horizontal radius V cos γ / ψ̇, signed like ψ̇
    (positive: turning right), +inf in straight flight (see ``turn_radius_m``). power is the
    propulsive power T·V. altitude is the standard-atmosphere altitude of ``density`` (NaN outside
    the table).
    """
    x = np.asarray(x, dtype=float)
    u = np.asarray(controls, dtype=float)
    P = vehicle.params
    V, alpha, beta, p, q, r, phi, theta = x[:N_STATES]
    throttle, elevator, aileron, rudder = u[THROTTLE], u[ELEVATOR], u[AILERON], u[RUDDER]
    gamma = flight_path_angle(alpha, beta, phi, theta)
    mu = wind_bank_angle(alpha, beta, phi, theta)
    turn_rate = turn_rate_radps(q, r, phi, theta)
    radius = turn_radius_m(V, gamma, turn_rate)
    T = thrust_N(P, throttle, V)
    rho = np.asarray(density, dtype=float)
    coeffs = coefficients(P, V, alpha, beta, p, q, r, elevator, aileron, rudder)
    parts = (gamma, mu, turn_rate, radius, T, T * V, altitude_or_nan(rho), rho, 0.5 * rho * V * V) + coeffs
    shape = np.broadcast_shapes(*(np.shape(v) for v in parts))
    out = np.empty((len(OUTPUT_NAMES),) + shape)
    for i, v in enumerate(parts):
        out[i] = v
    return out
