"""A branch of limit cycles as ``airship plot --y`` draws a branch: one row per cycle against its parameter.

What an AUTO user draws first of a branch of cycles: its period T against the parameter (``--y period``,
in s for the airship, unitless for a generic model), and the amplitude of a state (``--y amplitude_alpha``,
half its peak-to-peak excursion, in the state's unit); stable cycles solid, unstable dashed, infeasible
grey, the located LPC/PD/NS points marked. The record is read, never recomputed.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

PERIOD = "period"
AMPLITUDE = "amplitude_"


@dataclass(frozen=True)
class CyclePoint:
    """A located point of a branch of cycles (LPC, PD, NS) as :func:`.sources.point_value` reads it: its
    parameter and, as its one output, its period."""

    kind: str
    name: str
    parameter: float
    outputs: tuple[float, ...]
    states: tuple[float, ...] = ()
    controls: tuple[float, ...] = ()


class CycleColumns:
    """The columns of a :class:`~airship_cli.results.records_curves.ManeuverCycles` with the interface a
    branch source has (``parameter_name``, ``column``, ``quantity_names``, ``stable``, ``feasible``,
    ``special_points``)."""

    def __init__(self, record: Any) -> None:
        b = record.branch
        self.name = record.name
        self.parameter_name = b.parameter_name
        self.parameter = np.asarray(b.parameter, float)
        self.parameter_unit = record.parameter_unit
        self.stable = np.asarray(b.stable, bool)
        self.feasible = np.asarray(b.feasible, bool)
        self.control_names = tuple(record.control_names)   # the airship's: its symbols and time in s
        self.state_names: tuple[str, ...] = ()
        self.output_names = (PERIOD,)
        self.time_unit = "s" if self.control_names else "1"
        self._period = np.asarray(b.period, float)
        self._amplitude = {name: (np.asarray(b.amplitude, float)[:, k], record.state_units[k])
                           for k, name in enumerate(b.state_names)}
        self.special_points = [CyclePoint(p.kind, p.kind, float(p.parameter), (float(p.period),))
                               for p in b.special_points]

    def column(self, name: str) -> tuple[np.ndarray, str]:
        """Values (SI) and SI unit of ``parameter``/its name, ``period`` or ``amplitude_<state>``."""
        if name in (self.parameter_name, "parameter"):
            return self.parameter, self.parameter_unit
        if name == PERIOD:
            return self._period, self.time_unit
        if name.startswith(AMPLITUDE) and name.removeprefix(AMPLITUDE) in self._amplitude:
            return self._amplitude[name.removeprefix(AMPLITUDE)]
        raise KeyError(name)

    def quantity_names(self) -> list[str]:
        return [self.parameter_name, PERIOD, *(AMPLITUDE + n for n in self._amplitude)]
