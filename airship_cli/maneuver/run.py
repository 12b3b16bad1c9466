"""Run a scenario's continuation: start trim, both directions, branches with derived data."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import replace
from datetime import UTC, datetime

import numpy as np

from airship_cli import __version__
from airship_cli.continuation import (
    BRANCH_POINT,
    ContinuationSettings,
    StopReason,
    continue_branch,
    correct,
    switch_branch,
)
from airship_cli.continuation.detectors import detectors_for
from airship_cli.continuation.threads import one_blas_thread
from airship_cli.errors import ConvergenceError, RunError
from airship_cli.maneuver.analysis import design_notes, with_design_data
from airship_cli.maneuver.convert import to_trim_branch
from airship_cli.maneuver.influence import influence_warnings
from airship_cli.maneuver.problem import ManeuverProblem, build_problem
from airship_cli.maneuver.result import ContinuationResult, TrimBranch
from airship_cli.maneuver.stability import with_altitude_mode
from airship_cli.maneuver.start import correction_failure, find_start
from airship_cli.maneuver.stitch import stitch
from airship_cli.maneuver.turns import turn_warnings
from airship_cli.scenario import Scenario

Progress = Callable[[str, object], None]


def settings_for(scenario: Scenario, mp: ManeuverProblem, direction: int) -> ContinuationSettings:
    """Engine settings of a scenario for one direction (+1: parameter increasing)."""
    p, steps = scenario.parameter, scenario.steps
    return ContinuationSettings(
        initial_step=steps.initial, min_step=steps.min, max_step=steps.max,
        max_points=scenario.max_points, parameter_min=p.minimum, parameter_max=p.maximum,
        direction=direction, newton_tol=scenario.newton_tol,
        detectors=detectors_for(scenario.detect, mp.problem), events=mp.events, max_wall_s=scenario.max_wall_s,
    )


def start_point(mp: ManeuverProblem) -> tuple[np.ndarray, float]:
    """The corrected first trim (equilibrium) at the parameter's start value (RunError when unreachable)."""
    scenario = mp.scenario
    lam0 = scenario.parameter.start
    guess = find_start(mp, lam0)       # RunError (exit 1) with the best residual when the search fails
    settings = settings_for(scenario, mp, +1)
    try:
        u0, _ = correct(mp.problem, guess, lam0, settings)
    except ConvergenceError as exc:
        hints = " ".join(influence_warnings(mp, guess, lam0))
        raise RunError(f"{correction_failure(mp, guess, lam0, exc)}. {hints}".strip()) from None
    return u0, lam0


def _directions(scenario: Scenario) -> list[int]:
    p = scenario.parameter
    wanted = {"up": [+1], "down": [-1], "both": [-1, +1]}[scenario.direction]
    return [d for d in wanted if not ((d > 0 and p.start >= p.maximum) or (d < 0 and p.start <= p.minimum))]


@one_blas_thread
def run_continuation(scenario: Scenario, progress: Progress | None = None) -> ContinuationResult:
    """Continue the scenario's branch of trims in the requested directions."""
    started = time.perf_counter()
    mp = build_problem(scenario)
    u0, lam0 = start_point(mp)
    warnings = list(influence_warnings(mp, u0, lam0))
    pieces: list[TrimBranch] = []
    engine_branches = []
    for direction in _directions(scenario):
        if engine_branches and engine_branches[-1].stop_reason is StopReason.INTERRUPTED:
            break                  # Ctrl-C: keep what was computed, start nothing new
        label = "up" if direction > 0 else "down"
        callback = (lambda point, label=label: progress(label, point)) if progress else None
        t0 = time.perf_counter()
        branch = continue_branch(mp.problem, u0, lam0, settings_for(scenario, mp, direction), callback=callback)
        engine_branches.append(branch)
        pieces.append(replace(to_trim_branch(mp, branch, label), elapsed_s=time.perf_counter() - t0))
    main = stitch(pieces, "main") if len(pieces) > 1 else replace(pieces[0], name="main")
    branches = {"main": main}
    interrupted = bool(engine_branches) and engine_branches[-1].stop_reason is StopReason.INTERRUPTED
    if scenario.switch_branches and not interrupted:
        switched = _switched(mp, engine_branches, progress)
        interrupted = any(b.stop_reason == StopReason.INTERRUPTED.name for b in switched.values())
        branches.update(switched)
    reason = "interrupted" if interrupted else _wall_reason(engine_branches, branches)
    if mp.layout is not None:     # the airship: stability with the altitude mode beside the paper's
        branches = {key: with_altitude_mode(b, mp.layout.vehicle) for key, b in branches.items()}
    branches = {key: with_design_data(b, scenario, mp.layout.vehicle if mp.layout else None)
                for key, b in branches.items()}
    warnings += turn_warnings(scenario, branches)
    warnings += [note for b in branches.values() for note in design_notes(b)]
    vehicle_text = getattr(getattr(scenario.system, "vehicle", None), "source_text", "") or ""
    result = ContinuationResult(
        scenario_name=scenario.name, scenario_text=scenario.text, vehicle_text=vehicle_text,
        tool_version=__version__, created_utc=datetime.now(UTC).isoformat(timespec="seconds"),
        branches=branches, warnings=tuple(warnings), elapsed_s=time.perf_counter() - started,
        complete=not reason, incomplete_reason=reason,
    )
    if scenario.cycles and not reason:   # limit cycles from Hopf points (open loop), issue 16
        from airship_cli.maneuver.cycles import with_cycles  # collocation + scipy.interpolate: ~0.4 s to import

        result = replace(with_cycles(mp, result), elapsed_s=time.perf_counter() - started)
    if scenario.curves and result.complete:   # two-parameter curves from located points, issue 15
        from airship_cli.maneuver.curves import stopped_early, with_curves  # only when a scenario asks for curves

        curves, notes = with_curves(mp, result)
        stopped = next((why for why in map(stopped_early, curves.values()) if why), "")
        result = replace(result, curves=curves, warnings=(*result.warnings, *notes),
                         elapsed_s=time.perf_counter() - started, complete=not stopped, incomplete_reason=stopped)
        if scenario.probes and curves and not stopped:   # branches at other values of each plane's second parameter
            from airship_cli.maneuver.probes import with_probes  # with the curves' module

            result = replace(with_probes(mp, result, run_continuation), elapsed_s=time.perf_counter() - started)
    return result


def _wall_reason(engine_branches, branches: dict[str, TrimBranch]) -> str:
    """"max_wall" when a branch used up its wall-clock budget (continuation.max_wall_s), else ""."""
    hit = any(b.stop_reason is StopReason.MAX_WALL for b in engine_branches) or \
        any(b.stop_reason == StopReason.MAX_WALL.name for b in branches.values())
    return "max_wall" if hit else ""


def _switched(mp: ManeuverProblem, engine_branches, progress: Progress | None) -> dict[str, TrimBranch]:
    """The other branches through every branch point: ``bp1_up``, ``bp1_down``, … (by dλ or by
    the largest component of the new tangent where dλ ≈ 0, as in a pitchfork)."""
    out: dict[str, TrimBranch] = {}
    points = [sp for branch in engine_branches for sp in branch.special_points
              if sp.kind == BRANCH_POINT.kind]
    for number, point in enumerate(points, start=1):
        for direction, side in ((+1, "up"), (-1, "down")):
            label = f"bp{number}_{side}"
            callback = (lambda p, label=label: progress(label, p)) if progress else None
            t0 = time.perf_counter()
            try:
                other = switch_branch(mp.problem, None, point, settings_for(mp.scenario, mp, direction),
                                      callback=callback)
            except ConvergenceError as exc:
                raise RunError(f"branch switching at the branch point {number} failed: {exc}") from None
            out[label] = replace(to_trim_branch(mp, other, label), elapsed_s=time.perf_counter() - t0)
            if other.stop_reason is StopReason.INTERRUPTED:
                return out
    return out
