"""The model's states, controls and outputs as data: one table read by every layer.

Each row names a quantity, its symbol (what tables and figures print), its SI unit (what arrays and
files hold) and the unit people read it in. A control's row also names the vehicle-file keys of its
limits. The order of the rows is the order of every array axis (states, controls, outputs); every
other layer (scenario keys, freed controls, limits, result files, flights, tables, plots) reads this
table, so a new control is one row here plus its terms in the equations and its keys in the vehicle
schema (see docs/architecture.md, "Trace: add a control surface").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

DEG = math.pi / 180.0


@dataclass(frozen=True)
class Quantity:
    """A state or an output: its name, symbol (the name when it has none), SI unit and display unit."""

    name: str
    symbol: str
    unit: str          # SI (the arrays and the files)
    display: str       # what people read (degrees for angles)


@dataclass(frozen=True)
class Control:
    """A control: name, symbol, units, and where the vehicle file gives its limits.

    ``lower_key``/``upper_key`` are dotted keys of the vehicle file (``propulsion.tilt_min_deg``); a
    symmetric control has one key for its magnitude (``upper_key``; limits ±value, ``lower_key`` None).
    ``key_to_si`` turns the file's value into SI (``DEG`` for ``_deg`` keys). ``domain`` is the largest
    magnitude the model describes (a surface deflection below 90°, a tilt up to 180°; None: unbounded),
    part of the model's valid domain (:mod:`airship_cli.model.domain`)."""

    name: str
    symbol: str
    unit: str
    display: str
    upper_key: str
    lower_key: str | None = None
    key_to_si: float = 1.0
    domain: float | None = None

    @property
    def symmetric(self) -> bool:
        return self.lower_key is None

    @property
    def limits_keys(self) -> tuple[str, ...]:
        return (self.upper_key,) if self.lower_key is None else (self.lower_key, self.upper_key)


STATES = (
    Quantity("V", "V", "m/s", "m/s"),
    Quantity("alpha", "α", "rad", "deg"),
    Quantity("beta", "β", "rad", "deg"),
    Quantity("p", "p", "rad/s", "deg/s"),
    Quantity("q", "q", "rad/s", "deg/s"),
    Quantity("r", "r", "rad/s", "deg/s"),
    Quantity("phi", "φ", "rad", "deg"),
    Quantity("theta", "θ", "rad", "deg"),
)
# the 12-state simulator adds the heading and the earth-axis position (z down)
NAVIGATION = (
    Quantity("psi", "psi", "rad", "deg"),
    Quantity("x_E", "x_E", "m", "m"),
    Quantity("y_E", "y_E", "m", "m"),
    Quantity("z_E", "z_E", "m", "m"),
)
SURFACE_DOMAIN = math.pi / 2      # a surface deflected 90° or more is not a deflection the model describes
TILT_DOMAIN = math.pi             # the thrust line's tilt wraps at ±180°
CONTROLS = (
    Control("throttle", "η", "-", "-", lower_key="propulsion.throttle_min", upper_key="propulsion.throttle_max"),
    Control("elevator", "δe", "rad", "deg", upper_key="limits.fin_deflection_deg", key_to_si=DEG,
            domain=SURFACE_DOMAIN),
    Control("aileron", "δa", "rad", "deg", upper_key="limits.fin_deflection_deg", key_to_si=DEG,
            domain=SURFACE_DOMAIN),
    Control("rudder", "δr", "rad", "deg", upper_key="limits.fin_deflection_deg", key_to_si=DEG,
            domain=SURFACE_DOMAIN),
    Control("tilt", "ζ", "rad", "deg", lower_key="propulsion.tilt_min_deg", upper_key="propulsion.tilt_max_deg",
            key_to_si=DEG, domain=TILT_DOMAIN),
)
OUTPUTS = (
    Quantity("gamma", "γ", "rad", "deg"),
    Quantity("mu", "μ", "rad", "deg"),
    Quantity("turn_rate", "ψ̇", "rad/s", "deg/s"),
    Quantity("turn_radius", "R", "m", "m"),
    Quantity("thrust", "thrust", "N", "N"),
    Quantity("power", "power", "W", "kW"),
    Quantity("altitude", "h", "m", "m"),
    Quantity("density", "ρ", "kg/m^3", "kg/m^3"),
    Quantity("dynamic_pressure", "dynamic_pressure", "Pa", "Pa"),
    Quantity("C_D", "C_D", "-", "-"),
    Quantity("C_Y", "C_Y", "-", "-"),
    Quantity("C_L", "C_L", "-", "-"),
    Quantity("C_l", "C_l", "-", "-"),
    Quantity("C_m", "C_m", "-", "-"),
    Quantity("C_n", "C_n", "-", "-"),
)

N_STATES = len(STATES)
N_CONTROLS = len(CONTROLS)
N_INPUTS = N_STATES + N_CONTROLS + 1          # a column of the compiled model: states, controls, density

STATE_NAMES = tuple(q.name for q in STATES)
STATE_UNITS = tuple(q.unit for q in STATES)
STATE12_NAMES = STATE_NAMES + tuple(q.name for q in NAVIGATION)
STATE12_UNITS = STATE_UNITS + tuple(q.unit for q in NAVIGATION)
CONTROL_NAMES = tuple(c.name for c in CONTROLS)
CONTROL_UNITS = tuple(c.unit for c in CONTROLS)
OUTPUT_NAMES = tuple(q.name for q in OUTPUTS)
OUTPUT_UNITS = tuple(q.unit for q in OUTPUTS)
# the symbols that differ from the name (a quantity without one is printed by its name)
SYMBOLS = {q.name: q.symbol for q in STATES + NAVIGATION + CONTROLS + OUTPUTS if q.symbol != q.name}

# index constants (module-level ints: cheap in the hot path)
V, ALPHA, BETA, P, Q, R, PHI, THETA, PSI, X_E, Y_E, Z_E = range(len(STATE12_NAMES))
THROTTLE, ELEVATOR, AILERON, RUDDER, TILT = (CONTROL_NAMES.index(n)
                                             for n in ("throttle", "elevator", "aileron", "rudder", "tilt"))


def control(name: str) -> Control:
    """The table row of a control (KeyError for an unknown name)."""
    for row in CONTROLS:
        if row.name == name:
            return row
    raise KeyError(name)


def control_column(controls, name: str):
    """One control's row of a (N_CONTROLS, ...) array (or column of (..., N_CONTROLS) with ``axis=-1``)."""
    return controls[CONTROL_NAMES.index(name)]
