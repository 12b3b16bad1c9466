"""Units of the quantities people write in files and read in tables.

Inside the tool everything is SI with angles in radians. In YAML keys a quantity carries its unit
as a suffix (``beta_deg``, ``V_mps``, ``density_kgpm3``); tables and plots label their columns
the same way. This module maps between the two.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

DEG = math.pi / 180.0


@dataclass(frozen=True)
class Unit:
    """A user-facing unit: its suffix, its label and the factor that turns it into SI."""

    suffix: str
    label: str
    to_si: float


UNITS: dict[str, Unit] = {u.suffix: u for u in (
    Unit("", "-", 1.0),
    Unit("deg", "deg", DEG),
    Unit("rad", "rad", 1.0),
    Unit("degps", "deg/s", DEG),
    Unit("radps", "rad/s", 1.0),
    Unit("mps", "m/s", 1.0),
    Unit("m", "m", 1.0),
    Unit("km", "km", 1000.0),
    Unit("kgpm3", "kg/m^3", 1.0),
    Unit("N", "N", 1.0),
    Unit("W", "W", 1.0),
    Unit("kW", "kW", 1000.0),
    Unit("s", "s", 1.0),
    Unit("Pa", "Pa", 1.0),
)}

# SI unit label of each dimension, and the user suffixes accepted for it (the first is the default
# for display).
DIMENSIONS: dict[str, tuple[str, tuple[str, ...]]] = {
    "dimensionless": ("1", ("",)),
    "angle": ("rad", ("deg", "rad")),
    "rate": ("rad/s", ("degps", "radps")),
    "speed": ("m/s", ("mps",)),
    "length": ("m", ("m", "km")),
    "density": ("kg/m^3", ("kgpm3",)),
    "force": ("N", ("N",)),
    "power": ("W", ("kW", "W")),
    "time": ("s", ("s",)),
    "pressure": ("Pa", ("Pa",)),
}


def si_label(dimension: str) -> str:
    """SI unit label of a dimension (``"rad"`` for an angle)."""
    return DIMENSIONS[dimension][0]


def display_unit(dimension: str) -> Unit:
    """The unit people read a dimension in (degrees for angles)."""
    return UNITS[DIMENSIONS[dimension][1][0]]


def split_key(key: str, known: dict[str, str]) -> tuple[str, Unit] | None:
    """Split ``"beta_deg"`` into ``("beta", Unit(deg))`` given ``known`` quantity -> dimension.

    Returns None when the key names no known quantity with an allowed unit.
    """
    if key in known and "" in DIMENSIONS[known[key]][1]:
        return key, UNITS[""]
    name, _, suffix = key.rpartition("_")
    if name in known and suffix in DIMENSIONS[known[name]][1]:
        return name, UNITS[suffix]
    return None


def allowed_keys(name: str, dimension: str) -> list[str]:
    """Every spelling of a quantity's key (``beta_deg``, ``beta_rad``)."""
    return [name if not s else f"{name}_{s}" for s in DIMENSIONS[dimension][1]]


_SI_TO_DIMENSION = {
    "": "dimensionless", "-": "dimensionless", "1": "dimensionless",
    "rad": "angle", "rad/s": "rate", "m/s": "speed", "m": "length", "kg/m^3": "density",
    "kg/m3": "density", "N": "force", "W": "power", "s": "time", "Pa": "pressure",
}


def display_text(value: float, si_unit: str, digits: int = 6) -> str:
    """An SI value as people read it: in its display unit with the unit's label (``0.0350407`` rad ->
    ``"2.00768 deg"``; a dimensionless value bare; an unknown unit label as given)."""
    try:
        unit = display_unit(dimension_of(si_unit))
    except ValueError:
        return f"{value:.{digits}g} {si_unit}".rstrip()
    label = "" if unit.label == "-" else f" {unit.label}"
    return f"{value / unit.to_si:.{digits}g}{label}"


@dataclass(frozen=True)
class DisplayText:
    """:func:`display_text` of one SI unit as a callable (picklable, unlike a lambda): how a continuation
    engine's messages write a parameter value (``Problem.parameter_text``)."""

    si_unit: str

    def __call__(self, value: float) -> str:
        return display_text(value, self.si_unit)


def dimension_of(si_unit: str) -> str:
    """Dimension of an SI unit label as the model writes it (``"rad/s"`` -> ``"rate"``)."""
    try:
        return _SI_TO_DIMENSION[si_unit]
    except KeyError:
        raise ValueError(f"unknown SI unit label {si_unit!r}") from None
