"""How people read a quantity: its symbol and its value in display units (degrees for angles).

Shared by the CLI's tables (:mod:`airship_cli.cli.display`) and the figures
(:mod:`airship_cli.plotting.style`), so that neither imports the other.
"""

from __future__ import annotations

import numpy as np

from airship_cli.model.names import SYMBOLS
from airship_cli.units import DIMENSIONS, UNITS, dimension_of

__all__ = ["SYMBOLS", "to_display"]   # SYMBOLS: the model's table of states, controls and outputs


def to_display(value: float | np.ndarray, si_unit: str) -> tuple[float | np.ndarray, str]:
    """Convert an SI value to the unit people read (rad -> deg) and return its label."""
    try:
        unit = UNITS[DIMENSIONS[dimension_of(si_unit)][1][0]]
    except (KeyError, ValueError):
        return value, si_unit
    return np.asarray(value) / unit.to_si if not np.isscalar(value) else value / unit.to_si, unit.label
