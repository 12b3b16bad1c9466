"""One trim service: the trim of a scenario at a parameter value, at a branch's special or stored
point, and the Hopf point near a parameter value, by the continuation engine's Newton correction and
the engine's location.

Flights (:mod:`airship_cli.simulation.trims`: start trims, schedules), calibration
(:mod:`airship_cli.calibration.solve`: target trims, Hopf locations) and the start of a branch
(:func:`airship_cli.maneuver.run.start_point`, through :mod:`.start`) all ask here, so that a trim is
one thing: the engine's corrected root of the scenario's constrained problem, inside the model's valid
domain (:mod:`airship_cli.model.domain`).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace

import numpy as np

from airship_cli.continuation import SpecialPoint, correct, iter_branch
from airship_cli.errors import ConvergenceError
from airship_cli.maneuver.problem import ManeuverProblem, build_problem
from airship_cli.maneuver.run import settings_for, start_point
from airship_cli.maneuver.start import correction_settings, newton_start, search_start
from airship_cli.scenario import Scenario

HOPF = "H"


def correct_trim(mp: ManeuverProblem, u, lam: float) -> np.ndarray:
    """The engine's Newton correction of ``u`` at the fixed parameter ``lam`` (ConvergenceError when it
    does not converge)."""
    exact, _ = correct(mp.problem, np.asarray(u, float), float(lam), correction_settings(mp))
    return exact


def at_parameter(scenario: Scenario, lam: float) -> ManeuverProblem:
    """The scenario's problem with its parameter started at ``lam`` (the constraint's target, the guesses)."""
    return build_problem(replace(scenario, parameter=replace(scenario.parameter, start=float(lam))))


def trim_at(scenario: Scenario, lam: float) -> tuple[ManeuverProblem, np.ndarray]:
    """The trim of ``scenario`` at the parameter value ``lam``, exactly as ``airship continue`` finds its
    start: Newton from the start guesses, the search when that fails (RunError when nothing converges)."""
    mp = at_parameter(scenario, lam)
    u, _ = start_point(mp)
    return mp, u


def trim_near(mp: ManeuverProblem, lam: float, guesses: Iterable[np.ndarray] = (),
              search: bool = True) -> np.ndarray | None:
    """The trim at ``lam`` by Newton from each of ``guesses`` in turn (warm starts), then, with ``search``,
    from the scenario's start guesses and the least-squares search; None when none is reached."""
    for guess in guesses:
        u = newton_start(mp, lam, guess)
        if u is not None:
            return u
    if not search:
        return None
    start = search_start(mp, lam)
    if start is None:
        return None
    return newton_start(mp, lam, start)


def branch_unknowns(mp: ManeuverProblem, states, controls) -> np.ndarray:
    """The problem's unknowns [states, freed controls] of a stored branch point."""
    return np.concatenate([np.asarray(states, float), np.asarray(controls, float)[mp.layout.free_index]])


def trim_at_point(mp: ManeuverProblem, branch, index: int) -> tuple[np.ndarray, float]:
    """The trim at point ``index`` of a stored branch (a designed point, a picked index), re-corrected
    by Newton on the problem (ConvergenceError when it does not converge)."""
    u = branch_unknowns(mp, branch.states[index], branch.controls[index])
    lam = float(branch.parameter[index])
    return correct_trim(mp, u, lam), lam


def trim_at_special(mp: ManeuverProblem, point) -> tuple[np.ndarray, float]:
    """The trim at a located special point of a stored branch (a record with ``states``, ``controls``
    and ``parameter``), re-corrected by Newton (ConvergenceError when it does not converge)."""
    u = branch_unknowns(mp, point.states, point.controls)
    return correct_trim(mp, u, point.parameter), float(point.parameter)


def hopf_near(mp: ManeuverProblem, u, lam: float, lower: float, upper: float) -> SpecialPoint | None:
    """The Hopf point nearest ``lam`` on the branch through the trim ``(u, lam)`` inside [lower, upper],
    detected and located by the engine: the branch is continued both ways up to its first Hopf point
    (or the range's end); None when neither side has one."""
    scenario = mp.scenario
    if HOPF not in scenario.detect:
        scenario = replace(scenario, detect=(*scenario.detect, HOPF))
    found: list[SpecialPoint] = []
    for direction in (+1, -1):
        if (direction > 0 and lam >= upper) or (direction < 0 and lam <= lower):
            continue
        settings = replace(settings_for(scenario, mp, direction), parameter_min=lower, parameter_max=upper,
                           events=())
        point = _first_hopf(mp, u, lam, settings)
        if point is not None:
            found.append(point)
    return min(found, key=lambda sp: abs(sp.parameter - lam), default=None)


def _first_hopf(mp: ManeuverProblem, u, lam: float, settings) -> SpecialPoint | None:
    try:
        for point in iter_branch(mp.problem, u, lam, settings):
            if point.special is not None and point.special.kind == HOPF:
                return point.special
    except (ConvergenceError, ValueError, FloatingPointError, np.linalg.LinAlgError):
        return None
    return None
