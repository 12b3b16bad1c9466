"""The airship's named quantities (states, controls, outputs) and their dimensions."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from airship_cli import model
from airship_cli.units import DIMENSIONS, dimension_of


@dataclass(frozen=True)
class AirshipNames:
    """Quantity name -> dimension for the 8 states, the 5 controls and the model outputs."""

    states: dict[str, str]
    controls: dict[str, str]
    outputs: dict[str, str]

    def default_limits(self, vehicle) -> tuple[dict[str, tuple[float, float]], dict[str, str]]:
        """The vehicle's limits (SI) and the display unit suffix of each limited quantity."""
        table = {**vehicle.limits.controls, **vehicle.limits.states}
        limits = {name: (float(lo), float(hi)) for name, (lo, hi) in table.items()}
        known = {**self.states, **self.controls, **self.outputs}
        units = {name: DIMENSIONS[known[name]][1][0] for name in limits if name in known}
        return limits, units


@lru_cache(maxsize=1)
def airship_names() -> AirshipNames:
    def table(names, units):
        return {n: dimension_of(u) for n, u in zip(names, units, strict=True)}

    states = table(model.STATE_NAMES, model.STATE_UNITS)
    controls = table(model.CONTROL_NAMES, model.CONTROL_UNITS)
    outputs = {n: d for n, d in table(model.OUTPUT_NAMES, model.OUTPUT_UNITS).items() if n not in states}
    return AirshipNames(states=states, controls=controls, outputs=outputs)
