"""Solve calibration targets for one vehicle: constrained trims and Hopf locations.

Both come from the trim service (:mod:`airship_cli.maneuver.trims`): a trim is solved exactly as
``airship continue`` solves its start point (the scenario turned into the constrained problem and
corrected by the continuation engine's Newton, from a warm start or from the start search); a Hopf
location is the engine's located Hopf point (H) nearest the target on the constrained branch through the
target's trim, inside the target's search range. Stability is judged from all 8 eigenvalues.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from airship_cli import model
from airship_cli.calibration.targets import Target
from airship_cli.maneuver import build_problem
from airship_cli.maneuver.convert import columns
from airship_cli.maneuver.trims import hopf_near, trim_near
from airship_cli.model.names import N_STATES, OUTPUT_NAMES

OSCILLATORY = 1e-4      # rad/s: eigenvalues with a larger imaginary part form an oscillatory pair


@dataclass(frozen=True)
class TrimSolution:
    """A solved trim: parameter (SI), states, all controls, outputs, eigenvalues of ∂f/∂x."""

    parameter: float
    states: np.ndarray
    controls: np.ndarray
    outputs: np.ndarray
    eigenvalues: np.ndarray
    unknowns: np.ndarray

    @property
    def stable(self) -> bool:
        return bool(np.all(self.eigenvalues.real < 0.0))

    def value(self, name: str) -> float:
        for names, data in ((model.STATE_NAMES, self.states), (model.CONTROL_NAMES, self.controls),
                            (model.OUTPUT_NAMES, self.outputs)):
            if name in names:
                return float(data[names.index(name)])
        raise KeyError(name)


def oscillatory_real(eigenvalues: np.ndarray) -> float:
    """Largest real part among the oscillatory pairs (−inf when there is none)."""
    osc = eigenvalues[np.abs(eigenvalues.imag) > OSCILLATORY]
    return float(np.max(osc.real)) if osc.size else -math.inf


def scenario_for(target: Target, vehicle) -> Any:
    """The target's scenario with ``vehicle`` (plus the scenario's own vehicle overrides)."""
    v = vehicle.with_values(target.overrides) if target.overrides else vehicle
    system = replace(target.scenario.system, vehicle=v)
    return replace(target.scenario, system=system)


class TargetSolver:
    """Solves the targets of one vehicle; keeps warm starts across vehicles (calls during a fit)."""

    def __init__(self) -> None:
        self._warm: dict[tuple[str, float], np.ndarray] = {}

    def trim(self, target: Target, vehicle, parameter: float | None = None) -> TrimSolution | None:
        scenario = scenario_for(target, vehicle)
        return self._solve(target.name, build_problem(scenario), target.at_si if parameter is None
                           else parameter)

    def _solve(self, name: str, mp, lam: float, guess: np.ndarray | None = None) -> TrimSolution | None:
        key = (name, round(lam, 12))
        tries = [g for g in (guess, self._warm.get(key)) if g is not None]
        u = trim_near(mp, lam, tries)
        if u is None:
            return None
        self._warm[key] = u
        return _solution(mp, u, lam)

    def hopf(self, target: Target, vehicle) -> tuple[float, TrimSolution] | None:
        """(location SI, trim there) of the engine's located Hopf point nearest the target, or None."""
        mp = build_problem(scenario_for(target, vehicle))
        lo, hi = target.search_si
        centre = self._solve(target.name, mp, target.at_si)
        if centre is None:
            return None
        point = hopf_near(mp, centre.unknowns, target.at_si, lo, hi)
        if point is None:
            return None
        return point.parameter, _solution(mp, np.asarray(point.unknowns, float), point.parameter)


def _solution(mp, u: np.ndarray, lam: float) -> TrimSolution:
    states, controls, outputs = columns(mp, u[None, :], np.array([lam]))
    x, c = states[0], controls[0]
    density = float(outputs[0][OUTPUT_NAMES.index("density")])
    jac = model.state_jacobian(x, c, density, mp.layout.vehicle)[:, :N_STATES]
    return TrimSolution(parameter=float(lam), states=x, controls=c, outputs=outputs[0],
                        eigenvalues=np.linalg.eigvals(jac), unknowns=np.array(u, dtype=float))
