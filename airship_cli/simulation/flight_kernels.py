"""The flight's compiled kernels: the still-air right-hand side of a phase and the step's domain-bounds test.

They live in a module of their own (used by :mod:`airship_cli.simulation.rhs` and
:mod:`airship_cli.simulation.stepping`) so that the ahead-of-time module, keyed on the files compiled
into it (``kernels.signatures.KERNEL_SOURCES``), does not go stale when the Python around them changes.
"""

from __future__ import annotations

from airship_cli.kernels.loader import kernel
from airship_cli.model import atmosphere, names
from airship_cli.model import equations as eq
from airship_cli.model.names import AILERON, ELEVATOR, RUDDER, THROTTLE, TILT, Z_E
from airship_cli.simulation import controls
from airship_cli.simulation.controls import law_controls

_density = atmosphere.compiled()[0]
_derivative_12 = eq.derivative_12


@kernel(keyed_on=(eq, atmosphere, names, controls))
def phase_rates(t, y, pv, law, wind):
    """ẏ (12,) of the 12-state model at (t, y) under the packed control law, in still air plus the
    steady earth-axis ``wind`` (3,)."""
    h = -y[Z_E]
    rho = _density(h)
    u = law_controls(law, t, h, rho)
    return _derivative_12(pv, y, u[THROTTLE], u[ELEVATOR], u[AILERON], u[RUDDER], u[TILT], rho, False,
                          0.0, 0.0, 0.0, wind[0], wind[1], wind[2])


@kernel
def bounds_step(y, index, sign, offset, direction, g, g_new):
    """g_new = the bounds at y; True when one crossed in its direction since g (solve_ivp's test)."""
    crossed = False
    for k in range(index.size):
        value = y[index[k]] * sign[k] - offset[k]
        g_new[k] = value
        up = g[k] <= 0.0 and value >= 0.0
        down = g[k] >= 0.0 and value <= 0.0
        d = direction[k]
        if (up and d > 0.0) or (down and d < 0.0) or ((up or down) and d == 0.0):
            crossed = True
    return crossed
