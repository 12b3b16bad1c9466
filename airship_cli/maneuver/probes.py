"""Probe branches of an envelope (issue 15): what a careful MATCONT user does by hand after following
curves in two parameters.

An envelope's cells are decided by the one-parameter branches that pass through them; with only the
scenario's own branch (at its value p2₀ of the second parameter) a boundary that has no curve — a limit
that this branch never reaches — goes unseen, and a cell is judged from that one line (the user trial's
descending turn: the rudder saturates from ρ ≈ 0.139 on, never on the branch at ρ = 0.1). So, per plane
of curves (branch parameter p1, second parameter p2), a few more branches in p1 are run at other values
of p2 ("probes", ``envelope.probes``), each started from an exact trim: the computed curve point nearest
in p2 (its states, controls, p1 and its own p2), as a variant of the scenario through the normal run (a
probe is an ordinary branch: stability, feasibility, special points, saturation events). Every limit a
probe reaches that has no curve in the plane yet is followed as a curve in p2 over the plane's range
("discovered", said in its source and in a warning); a Hopf or fold point of a probe that no curve of
its kind passes near is a warning. A probe that cannot start or fails is a warning, never a failure.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, fields, replace

import numpy as np

from airship_cli.errors import AirshipError, ConvergenceError
from airship_cli.maneuver.curves import SecondParameter, follow_curve, joined, second_parameter, stopped_early
from airship_cli.maneuver.problem import ManeuverProblem
from airship_cli.maneuver.result import ContinuationResult, TrimBranch
from airship_cli.model.atmosphere import density_from_altitude
from airship_cli.results.records import ProbeBranch
from airship_cli.results.records_curves import ManeuverCurve
from airship_cli.scenario import Scenario
from airship_cli.units import display_text

NEAR = 2e-2   # a curve passes near a point within this fraction of the plane's width and height
_FAILURES = (AirshipError, ConvergenceError, ValueError, FloatingPointError, np.linalg.LinAlgError)


@dataclass(frozen=True)
class Plane:
    """A plane of curves: its second parameter, the key it was asked in (``density_kgpm3``), its range (SI)
    and the curves in it."""

    second: SecondParameter
    key: str
    low: float
    high: float
    curves: tuple[ManeuverCurve, ...]

    def text(self, value: float) -> str:
        return f"{self.second.name.removesuffix('_target')} = {display_text(value, self.second.unit)}"


def planes(mp: ManeuverProblem, result: ContinuationResult) -> list[Plane]:
    """The planes of the computed curves the scenario asked for, each with the union of its entries' ranges."""
    found: dict[str, Plane] = {}
    for request in mp.scenario.curves:
        curve = result.curves.get(request.name)
        if curve is None or len(curve) == 0:
            continue
        second = second_parameter(mp, request.parameter)
        lo, hi = sorted(v * second.to_si for v in request.range)
        plane = found.get(second.name)
        if plane is None:
            found[second.name] = Plane(second, request.parameter, lo, hi, (curve,))
        else:
            found[second.name] = replace(plane, low=min(plane.low, lo), high=max(plane.high, hi),
                                         curves=(*plane.curves, curve))
    return list(found.values())


def probe_targets(low: float, high: float, p0: float, count: int) -> list[float]:
    """``count`` values of p2 spread over [low, high] away from the branch's own ``p0``: split between the
    two sides of p0 in proportion to their lengths, at the middles of equal parts of each side."""
    below, above = max(p0 - low, 0.0), max(high - p0, 0.0)
    if count <= 0 or below + above <= 0.0:
        return []
    n_below = int(round(count * below / (below + above)))
    n_above = count - n_below
    out = [p0 - below * (i - 0.5) / n_below for i in range(1, n_below + 1)]
    out += [p0 + above * (i - 0.5) / n_above for i in range(1, n_above + 1)]
    return sorted(out)


def nearest_point(curves, target: float) -> tuple[ManeuverCurve, int]:
    """The curve and row whose p2 is nearest ``target`` (the first such, in the curves' order)."""
    best = None
    for curve in curves:
        p2 = curve.parameters[:, 1]
        ok = np.isfinite(p2) & np.all(np.isfinite(curve.states), axis=1)
        if not np.any(ok):
            continue
        row = int(np.argmin(np.where(ok, np.abs(p2 - target), np.inf)))
        if best is None or abs(p2[row] - target) < abs(best[0].parameters[best[1], 1] - target):
            best = (curve, row)
    if best is None:
        raise ValueError("no curve point to start from")
    return best


def _start_curves(plane: Plane, scenario: Scenario) -> tuple[ManeuverCurve, ...]:
    """The curves a probe may start on: not those of a limit that ends branches (``stop_at``: a branch
    started on it stops there at once on one side and runs beyond it on the other), unless there is no other."""
    ending = {f"SAT-{name}" for name in scenario.stop_at}
    return tuple(c for c in plane.curves if c.kind not in ending) or plane.curves


def variant(scenario: Scenario, second: SecondParameter, p2: float, curve: ManeuverCurve, row: int) -> Scenario:
    """The scenario at the second parameter ``p2`` (SI), its branch started from the trim of ``curve`` at
    ``row`` (its states and freed controls the start guess, its p1 the start): no curves, cycles or probes."""
    system, constraints = scenario.system, scenario.constraints
    if second.kind == "model":
        system = replace(system, parameters={**system.parameters, second.name: p2})
    elif second.kind == "control":
        system = replace(system, fixed_controls={**system.fixed_controls, second.name: p2})
    elif second.kind == "density":
        system = replace(system, density=float(p2))
    elif second.kind == "altitude":
        system = replace(system, density=float(density_from_altitude(p2)))
    elif second.kind == "constraint":
        name = second.name.removesuffix("_target")
        constraints = tuple(replace(c, value=float(p2)) if c.quantity.name == name else c for c in constraints)
    states = dict(zip(curve.state_names, map(float, curve.states[row]), strict=True))
    controls = dict(zip(curve.control_names, map(float, curve.controls[row]), strict=True))
    parameter = replace(scenario.parameter, start=float(curve.parameters[row, 0]))
    return replace(scenario, system=system, constraints=constraints, parameter=parameter, start_states=states,
                   start_controls={n: controls[n] for n in scenario.free}, curves=(), cycles=(), probes=0,
                   switch_branches=False)


def _probe(branch: TrimBranch, name: str, plane: Plane, p2: float, curve: ManeuverCurve, row: int) -> ProbeBranch:
    p1 = curve.parameters[row, 0]
    source = (f"the {curve.name} point at ({branch.parameter_name} = {display_text(p1, branch.parameter_unit)}, "
              f"{plane.text(p2)})")
    return ProbeBranch(**{f.name: getattr(branch, f.name) for f in fields(TrimBranch)} | {"name": name},
                       second_name=plane.second.name, second_value=float(p2), second_unit=plane.second.unit,
                       source=source)


def with_probes(mp: ManeuverProblem, result: ContinuationResult,
                run: Callable[[Scenario], ContinuationResult]) -> ContinuationResult:
    """``result`` with the probe branches of every plane of its curves (``run``: the scenario runner,
    :func:`airship_cli.maneuver.run.run_continuation`), the curves of the limits they discovered and the
    warnings of both."""
    probes, curves, warnings = {}, dict(result.curves), []
    for plane in planes(mp, result):
        done: list[float] = []
        span = plane.high - plane.low
        for target in probe_targets(plane.low, plane.high, plane.second.value, mp.scenario.probes):
            curve, row = nearest_point(_start_curves(plane, mp.scenario), target)
            p2 = float(curve.parameters[row, 1])
            if any(abs(p2 - q) <= 1e-6 * span for q in (*done, plane.second.value)):
                continue
            done.append(p2)
            name = f"{plane.key}={p2 / plane.second.to_si:.6g}"
            scenario = variant(mp.scenario, plane.second, p2, curve, row)
            try:
                ran = run(scenario)
            except _FAILURES as exc:
                warnings.append(f"probe branch at {plane.text(p2)} (from {curve.name}): did not run: {exc}")
                continue
            probe = _probe(ran.branches["main"], name, plane, p2, curve, row)
            probes[name] = probe
            if ran.incomplete_reason:   # Ctrl-C or a wall-clock budget: keep what was computed, start nothing new
                return replace(result, probes=probes, curves=curves, warnings=(*result.warnings, *warnings),
                               complete=False, incomplete_reason=ran.incomplete_reason)
            found = _discovered(scenario, plane, probe, curves, warnings)
            stopped = next((why for why in map(stopped_early, found) if why), "")
            if stopped:   # a discovered curve interrupted: the same
                return replace(result, probes=probes, curves=curves, warnings=(*result.warnings, *warnings),
                               complete=False, incomplete_reason=stopped)
            plane = replace(plane, curves=plane.curves + found)
            warnings += _unfollowed(plane, probe)
    return replace(result, probes=probes, curves=curves, warnings=(*result.warnings, *warnings))


def _discovered(scenario: Scenario, plane: Plane, probe: ProbeBranch, curves: dict, warnings: list) -> tuple:
    """The curves in p2 (over the plane's range, both directions) of the limits ``probe`` reaches that no curve
    of the plane follows yet; added to ``curves`` (named ``<limit>_<p2>``), each with a warning."""
    out = []
    for point in probe.special_points:
        kinds = {c.kind for c in plane.curves + tuple(out)}
        if point.kind != "SAT" or f"SAT-{point.name}" in kinds:
            continue
        name = _free_name(f"{point.name}_{plane.second.name.removesuffix('_target')}", curves)
        where = (f"{probe.parameter_name} = {display_text(point.parameter, probe.parameter_unit)}, "
                 f"{plane.text(probe.second_value)}")
        bounds = (plane.low / plane.second.to_si, plane.high / plane.second.to_si)
        try:
            halves = [follow_curve(scenario, point, plane.key, bounds, direction=-1, name=name)]
            if not stopped_early(halves[0]):
                halves.append(follow_curve(scenario, point, plane.key, bounds, direction=1, name=name))
        except _FAILURES as exc:
            warnings.append(f"probe branch {probe.name}: the limit {point.name} is reached at ({where}), which no "
                            f"curve follows; following it in {plane.key} failed: {exc}")
            continue
        curve = joined(*halves) if len(halves) == 2 else halves[0]
        found_at = plane.text(probe.second_value)
        curve = replace(curve, source=f"{curve.source} (discovered on the probe branch at {found_at})")
        curves[name] = curve
        out.append(curve)
        warnings.append(f"probe branch {probe.name}: the limit {point.name} is reached at ({where}), which no "
                        f"curve in the plane followed: followed it in {plane.key} as curve '{name}' (to ask for "
                        f"it yourself: a scenario at {plane.text(probe.second_value)} with curves: [{{from: SAT "
                        f"{point.name}, parameter: {plane.key}, ...}}])")
        if stopped_early(curve):
            break
    return tuple(out)


def _free_name(name: str, taken) -> str:
    out, k = name, 2
    while out in taken:
        out, k = f"{name}_{k}", k + 1
    return out


def _unfollowed(plane: Plane, probe: ProbeBranch) -> list[str]:
    """Warnings for the Hopf and fold points of ``probe`` that no curve of their kind passes near."""
    out = []
    p2_all = np.concatenate([c.parameters[:, 1] for c in plane.curves])
    p1_all = np.concatenate([c.parameters[:, 0] for c in plane.curves] + [probe.parameter])
    span2 = max(plane.high - plane.low, float(np.ptp(p2_all)), 1e-300)
    span1 = max(float(np.ptp(p1_all)), 1e-300)
    for point in probe.special_points:
        if point.kind not in ("H", "LP"):
            continue
        near = [c for c in plane.curves if c.kind == point.kind and np.any(
            (np.abs(c.parameters[:, 0] - point.parameter) <= NEAR * span1)
            & (np.abs(c.parameters[:, 1] - probe.second_value) <= NEAR * span2))]
        if not near:
            out.append(f"probe branch {probe.name}: a {point.kind} point at {probe.parameter_name} = "
                       f"{display_text(point.parameter, probe.parameter_unit)} that no {point.kind} curve in the "
                       f"plane passes near: a boundary of the envelope without a curve (its cells stay undecided)")
    return out
