"""The Python API for notebooks and scripts; the CLI only wraps these functions.

>>> from airship_cli import api
>>> scenario = api.load_scenario("scenarios/level_turn.yaml")
>>> result = api.run_continuation(scenario)
>>> api.write_result(result, "level_turn.h5", overwrite=True)
>>> again = api.read_result("level_turn.h5")
>>> stable = api.intervals(again.branches["main"], "stable")   # parameter_from/_to (SI) and unit
>>> hopf = next(p for p in result.branches["main"].special_points if p.kind == "H")
>>> curve = api.follow_curve(result, hopf, "beta_deg", (-35.0, -5.0))   # its Hopf curve in (δe, β), both ways
>>> cycles = api.follow_cycles(scenario, result, "H1")   # its limit cycles (open loop): .branch.period …

Open-loop flights the same way:

>>> sim = api.load_simulation("scenarios/level_to_turn.yaml")
>>> flight = api.run_simulation(sim)
>>> api.write_simulation(flight, "level_to_turn.h5", overwrite=True)
>>> flight = api.read_simulation("level_to_turn.h5")   # .runs[name].status: ok, departed, incomplete, failed
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from airship_cli.lazy import lazy_exports

if TYPE_CHECKING:
    from airship_cli.maneuver import ContinuationResult, TrimBranch
    from airship_cli.maneuver.curves import ManeuverCurve
    from airship_cli.maneuver.cycles import ManeuverCycles
    from airship_cli.maneuver.intervals import LocatedInterval
    from airship_cli.scenario import Scenario
    from airship_cli.simulation import SimulationResult

# Loaded on first use (PEP 562): `airship continue` imports no periodic-orbit, two-parameter-curve or
# flight module unless its scenario asks for one (issue 14).
__getattr__, _, _EXPORTS = lazy_exports(__name__, {
    "airship_cli.maneuver": ("ContinuationResult", "TrimBranch", "designed_points", "run_continuation"),
    "airship_cli.maneuver.curves": ("ManeuverCurve",),
    "airship_cli.maneuver.cycles": ("ManeuverCycles",),
    "airship_cli.maneuver.intervals": ("LocatedInterval",),
    "airship_cli.results": ("read_result", "write_result"),
    "airship_cli.results.hdf5_sim": ("read_simulation", "write_simulation"),
    "airship_cli.scenario": ("Scenario", "load_scenario", "scenario_from_text"),
    "airship_cli.simulation": ("SimulationResult", "load_simulation", "run_simulation"),
    "airship_cli.simulation.spec": ("Simulation",),
})


def follow_cycles(scenario: Scenario, result: ContinuationResult, source: str = "H1", name: str | None = None,
                  settings=None, offset: float | None = None) -> ManeuverCycles:
    """The limit cycles born at the Hopf point ``source`` (``H1``, ``main:H2`` …) of ``result`` (a run
    of ``scenario``), open loop at the Hopf trim's controls; ``settings`` a
    :class:`~airship_cli.continuation.periodic.CycleSettings`, ``offset`` |Δparameter| (SI) of the first cycle."""
    from airship_cli.maneuver.cycles import follow_cycles as follow
    from airship_cli.maneuver.problem import build_problem

    return follow(build_problem(scenario), result, source, name, settings, offset)


def cycles_from_flight(scenario: Scenario, flight: str | Path, run: str = "", phase: str = "",
                       name: str = "from_flight", settings=None) -> ManeuverCycles:
    """The limit cycles through the cycle an ``airship simulate`` flight settled on: ``phase`` (default:
    its last) of ``run`` (default: its only one) of the file ``flight``, flown at fixed controls equal
    to ``scenario``'s (a continuation swept in a control; the flight sets its value): its last
    revolution corrected at those controls, then continued; ScenarioError when the flight does not
    match the scenario. ``settings`` a :class:`~airship_cli.continuation.periodic.CycleSettings`."""
    from airship_cli.maneuver.cycles import cycles_from_flight as from_flight
    from airship_cli.maneuver.cycles import read_flight_phase
    from airship_cli.maneuver.problem import build_problem

    mp = build_problem(scenario)
    return from_flight(mp, read_flight_phase(str(flight), run, phase, "cycles_from_flight", scenario.source),
                       name, settings, "cycles_from_flight")


_DIRECTIONS = {"both": (1, -1), "up": (1,), "down": (-1,), 1: (1,), -1: (-1,)}


def follow_curve(result, point, parameter: str, range: tuple[float, float], *, direction: str | int = "both",
                 max_points: int | None = None, name: str | None = None, scenario: Scenario | None = None,
                 settings=None) -> ManeuverCurve:
    """Continue the LP, H or SAT ``point`` of a branch of ``result`` (or of the scenario that made it) in the
    second parameter ``parameter`` (a key with its unit, e.g. ``density_kgpm3``) over ``range`` (in that
    key's unit). ``direction`` is the scenario file's: ``"both"`` (the default, as in a ``curves:`` entry:
    both halves from the point, joined), ``"up"`` (the second parameter grows) or ``"down"``; +1 and -1
    are ``"up"`` and ``"down"``. ``settings``, a :class:`~airship_cli.continuation.ContinuationSettings`,
    replaces the scenario's (its direction is set per half)."""
    from dataclasses import replace

    from airship_cli.maneuver.curves import follow_curve as follow
    from airship_cli.maneuver.curves import joined

    if direction not in _DIRECTIONS:
        raise ValueError(f"direction must be 'both', 'up' or 'down' (or +1, -1), got {direction!r}")
    pieces = [follow(result, point, parameter, range, direction=d, max_points=max_points, name=name,
                     scenario=scenario, settings=None if settings is None else replace(settings, direction=d))
              for d in _DIRECTIONS[direction]]
    return pieces[0] if len(pieces) == 1 else joined(pieces[1], pieces[0])


def intervals(branch: TrimBranch, what: str = "stable") -> list[LocatedInterval]:
    """Where ``what`` ("stable", "feasible", "stable and feasible") holds along a branch: each interval
    with its parameter range (SI, with ``unit``) ending at the located points that bound it."""
    from airship_cli.maneuver.intervals import located_intervals

    return located_intervals(branch, what)


def simulate_scenario(path: str | Path, output: str | Path | None = None,
                      overwrite: bool = False) -> SimulationResult:
    """Load, fly and (optionally) write a simulation scenario in one call."""
    from airship_cli.results.atomic import check_output
    from airship_cli.results.hdf5_sim import write_simulation
    from airship_cli.simulation import load_simulation, run_simulation

    sim = load_simulation(path)
    if output is not None:
        check_output(output, overwrite)
    result = run_simulation(sim)
    if output is not None:
        write_simulation(result, output, overwrite=overwrite)
    return result


def continue_scenario(path: str | Path, output: str | Path | None = None, overwrite: bool = False,
                      progress=None) -> ContinuationResult:
    """Load, run and (optionally) write a scenario in one call."""
    from airship_cli.maneuver import run_continuation
    from airship_cli.results import write_result
    from airship_cli.results.atomic import check_output
    from airship_cli.scenario import load_scenario

    scenario = load_scenario(path)
    if output is not None:
        check_output(output, overwrite)
    result = run_continuation(scenario, progress=progress)
    if output is not None:
        write_result(result, output, overwrite=overwrite)
    return result


__all__ = sorted([*_EXPORTS, "continue_scenario", "cycles_from_flight", "follow_curve", "follow_cycles", "intervals",
                  "simulate_scenario"])


def __dir__() -> list[str]:
    return __all__
