"""The simulator's right-hand side: the compiled 12-state model (``model.equations.derivative_12``), one
state at a time as an ODE solver calls it, with ISA density at −z_E and the flight's air motion.

In still air or a steady wind the whole right-hand side is one compiled call (:func:`phase_rates`):
density, the phase's control law (``simulation.controls.law_vector``: schedule, clipping) and the
model. With gusts or turbulence the law and the gust are Python closures around ``derivative_12``.
Both give the same numbers (the same operations in the same order).

Disturbances are inputs of that one model (see :mod:`airship_cli.simulation.disturbances`): a steady
wind moves the ground track only; gusts and turbulence are the body-axis air velocity at which the
aerodynamic forces and moments are evaluated (air-relative flow ``body velocity − gust``).
"""

from __future__ import annotations

import numpy as np

from airship_cli.kernels.loader import exact
from airship_cli.model import atmosphere, state_derivative_12
from airship_cli.model import equations as eq
from airship_cli.model.atmosphere import isa_density
from airship_cli.model.names import AILERON, ELEVATOR, RUDDER, THROTTLE, TILT, Z_E
from airship_cli.simulation.flight_kernels import phase_rates  # noqa: F401 (rhs.phase_rates: the kernel's name)

_density = atmosphere.compiled()[0]
_derivative_12 = eq.derivative_12



class CompiledRhs:
    """``rhs(t, y) -> (12,) array``, the call ``kernel(t, y, *args)`` of one compiled function; the ODE
    step loop (``stepping.solve``) hands ``kernel`` and ``args`` to LSODA's C loop directly."""

    __slots__ = ("args", "kernel")

    def __init__(self, kernel, args: tuple):
        self.kernel, self.args = kernel, args

    def __call__(self, t, y) -> np.ndarray:
        return self.kernel(float(t), np.ascontiguousarray(y, float), *self.args)    # one compiled signature


def compiled_rhs(P, law: np.ndarray, wind=(0.0, 0.0, 0.0)) -> CompiledRhs:
    """``rhs(t, y) -> (12,) array``: one compiled call (:func:`phase_rates`) with ``law`` packed by
    ``controls.law_vector`` and a steady earth-axis ``wind`` [m/s]."""
    law = np.ascontiguousarray(law, float)
    wind = np.ascontiguousarray(np.asarray(wind, float).reshape(3))
    return CompiledRhs(exact(phase_rates), (eq.pack(P), law, wind))     # arguments of exactly its types


def make_rhs(P, controls_of, wind=(0.0, 0.0, 0.0), gust_of=None):
    """``rhs(t, y) -> (12,) array`` of the 12-state model with ISA density at −z_E (one compiled signature:
    float arguments, a contiguous ``y``).

    ``controls_of(t, h, rho) -> controls`` (``model.names.CONTROL_NAMES`` order; h = −z_E); ``wind`` a steady
    earth-axis wind [m/s] added to the ground velocity; ``gust_of(t, phi, theta, psi) -> (u_g, v_g, w_g)``
    body-axis gust velocity or None.
    """
    pv = eq.pack(P)
    derivative = _derivative_12
    density_at = _density
    wn, we, wd = (float(w) for w in wind)
    gusted = gust_of is not None

    def rhs(t, y):
        h = -float(y[Z_E])
        rho = density_at(h)
        u = controls_of(t, h, rho)
        ug, vg, wg = gust_of(t, y[6], y[7], y[8]) if gusted else (0.0, 0.0, 0.0)
        return derivative(pv, np.ascontiguousarray(y), float(u[THROTTLE]), float(u[ELEVATOR]), float(u[AILERON]),
                          float(u[RUDDER]), float(u[TILT]), rho, gusted, float(ug), float(vg), float(wg), wn, we, wd)

    return rhs


def reference_rhs(vehicle, law):
    """The right-hand side through the numpy execution of the same equations (``state_derivative_12``)."""

    def rhs(t, y):
        h = -y[Z_E]
        return state_derivative_12(y, np.array(law(t, h, isa_density(h))), None, vehicle)

    return rhs
