"""Equations of motion exactly as the paper writes them (Eqs. 4-9 and 17-22), vectorised.

``x`` is (8, ...) = STATE_NAMES, ``controls`` (5, ...) = CONTROL_NAMES, ``density`` a scalar or an array
broadcasting against the trailing axes; the result has the broadcast shape. Pure functions; complex-step
safe. The formulas are in :mod:`airship_cli.model.equations`: :func:`state_derivative` runs them compiled
(real or complex columns), :func:`state_derivative_reference` runs the same source as plain numpy (the
reference of the tests, and any dtype).
"""

from __future__ import annotations

import numpy as np

from airship_cli.model import equations as eq
from airship_cli.model.atmosphere import density_from_altitude
from airship_cli.model.names import N_CONTROLS, N_INPUTS, N_STATES, PSI, Z_E

_COMPILED_DTYPES = (np.dtype(float), np.dtype(complex))


def thrust_N(P, throttle, airspeed_mps):
    """T = η·T_max, or in power mode T = η·P_m/V (Eq. 32, efficiency included in P_m)."""
    return eq.thrust(eq.pack(P), throttle, airspeed_mps)


def wind_angles(alpha, beta, phi, theta):
    """(sin γ, cos γ sin μ, cos γ cos μ) from body attitude and flow angles (zero wind); compiled for
    four contiguous 1-D arrays of one real or complex dtype (the rows of a batch), numpy otherwise."""
    if _same_rows(alpha, beta, phi, theta):
        out = np.empty((3, alpha.size), dtype=alpha.dtype)
        eq.wind_angle_columns(alpha, beta, phi, theta, out)
        return out[0], out[1], out[2]
    return eq.wind_angles(alpha, beta, phi, theta)


def _same_rows(*arrays) -> bool:
    first = arrays[0]
    if not isinstance(first, np.ndarray) or first.ndim != 1 or first.dtype not in _COMPILED_DTYPES:
        return False
    return all(isinstance(a, np.ndarray) and a.dtype == first.dtype and a.shape == first.shape
               and a.flags.c_contiguous for a in arrays)


def flight_path_angle(alpha, beta, phi, theta):
    """γ [rad] (climb positive)."""
    s, a, b = wind_angles(alpha, beta, phi, theta)
    return np.arctan2(s, np.sqrt(a * a + b * b))


def wind_bank_angle(alpha, beta, phi, theta):
    """μ [rad], the bank angle about the velocity vector."""
    _, a, b = wind_angles(alpha, beta, phi, theta)
    return np.arctan2(a, b)


def _stack(parts, like):
    shape = np.broadcast_shapes(*(np.shape(v) for v in parts))
    dtype = np.result_type(*parts, like)
    out = np.empty((len(parts),) + shape, dtype=dtype)
    for i, v in enumerate(parts):
        out[i] = v
    return out


def model_inputs(x, controls, density):
    """(N_INPUTS, K) columns [states, controls, density] of the compiled model, and the trailing shape."""
    x, u, rho = np.asarray(x), np.asarray(controls), np.asarray(density)
    shape = np.broadcast_shapes(x.shape[1:], u.shape[1:], rho.shape)
    dtype = np.result_type(x, u, rho, float)
    X = np.empty((N_INPUTS,) + shape, dtype=dtype)
    X[:N_STATES] = x[:N_STATES]
    X[N_STATES:N_STATES + N_CONTROLS] = u
    X[-1] = rho
    return X.reshape(N_INPUTS, -1), shape


def state_derivative(x, controls, density, vehicle):
    """ẋ of the 8-state model (Eqs. 7-8, 17-22); x (8, ...), controls (5, ...), density (...)."""
    X, shape = model_inputs(x, controls, density)
    if X.dtype not in _COMPILED_DTYPES:
        return state_derivative_reference(x, controls, density, vehicle)
    out = np.empty((N_STATES, X.shape[1]), dtype=X.dtype)
    eq.derivative_columns(eq.pack(vehicle.params), X, out)
    return out.reshape((N_STATES,) + shape)


def state_derivative_reference(x, controls, density, vehicle):
    """:func:`state_derivative` evaluated as plain numpy on the whole arrays (same equations)."""
    x = np.asarray(x)
    return _stack(eq.rates(eq.pack(vehicle.params), *x[:N_STATES], *np.asarray(controls), density), x)


def state_derivative_12(x12, controls, density, vehicle):
    """ẋ of the 12-state model: the 8-state dynamics plus ψ̇ (Eq. 9) and Eqs. 4-6 (earth axes, z down),
    plain numpy (the compiled one-point form is ``equations.derivative_12``, the simulator's).

    ``density=None`` takes the standard-atmosphere density at altitude −z_E.
    """
    x12 = np.asarray(x12)
    if density is None:
        density = density_from_altitude(-np.real(x12[Z_E]))
    rates = tuple(state_derivative_reference(x12, controls, density, vehicle))
    V, alpha, beta, _p, q, r, phi, theta, psi = x12[:PSI + 1]
    return _stack(rates + eq.kinematics(V, alpha, beta, q, r, phi, theta, psi), x12)
