"""Trims and control schedules from branches: continuation scenarios (run once, cached) or result files.

A picked trim comes from the trim service (:mod:`airship_cli.maneuver.trims`): re-corrected with the
engine's Newton solver on the source's own problem, so the simulation starts from an exact equilibrium
of the vehicle the trim belongs to.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from airship_cli import model
from airship_cli.continuation.periodic.mesh import Mesh
from airship_cli.errors import ConvergenceError, InputError, ScenarioError
from airship_cli.maneuver import build_problem, run_continuation
from airship_cli.maneuver.analysis import designed_points, is_held
from airship_cli.maneuver.convert import feasibility
from airship_cli.maneuver.result import NO_MARGIN
from airship_cli.maneuver.trims import branch_unknowns, correct_trim, trim_at, trim_at_point, trim_at_special
from airship_cli.model.names import CONTROL_NAMES, N_STATES
from airship_cli.results import read_result
from airship_cli.scenario import scenario_from_text
from airship_cli.simulation.scenario_cache import cached_scenario
from airship_cli.simulation.spec import BranchSource, Pick, ScheduleRef, TrimRef, Where
from airship_cli.units import DisplayText, display_text

_CACHE: dict[tuple, object] = {}
ORBIT_SAMPLES = 256   # phases of a stored cycle a flight from it is measured against (0.4 % of a period apart)


@dataclass(frozen=True)
class Trim:
    """An exact trim of a vehicle: its states, controls (the model's table), density; its stability and
    feasibility."""

    label: str
    states: np.ndarray
    controls: np.ndarray
    density: float
    vehicle: object
    eigenvalues: np.ndarray
    feasible: bool
    outputs: np.ndarray
    output_names: tuple[str, ...]
    # a start on a stored limit cycle: the 8 states at ORBIT_SAMPLES phases of that cycle (K, 8), so that a
    # flight from it is judged by its distance from the orbit, not from its start point
    orbit: np.ndarray | None = None

    @property
    def n_unstable(self) -> int:
        return int(np.sum(self.eigenvalues.real > 0.0))

    @property
    def stable(self) -> bool:
        return self.n_unstable == 0

    def output(self, name: str) -> float:
        return float(self.outputs[self.output_names.index(name)])


@dataclass(frozen=True)
class Schedule:
    """Controls (N, N_CONTROLS) against a monotone increasing axis (density kg/m³, altitude m or time s)."""

    label: str
    against: str
    axis: np.ndarray
    controls: np.ndarray            # NaN: keep the control of the previous phase (time tables)
    vehicle: object | None
    stable: np.ndarray | None = None
    feasible: np.ndarray | None = None
    turn_radius: np.ndarray | None = None


@dataclass(frozen=True)
class _Source:
    problem: object                 # ManeuverProblem
    branch: object                  # TrimBranch


def _fail(where: Where, message: str) -> ScenarioError:
    return ScenarioError(message, source=where.source, key=where.key, line=where.line)


def source_of(ref: BranchSource, where: Where) -> _Source:
    """The source's problem and branch (runs the continuation of a scenario once per process)."""
    scenario, branch = _scenario_and_branch(ref, where)
    return _Source(build_problem(scenario), branch)


def _scenario_and_branch(ref: BranchSource, where: Where):
    if ref.kind == "scenario":
        scenario = cached_scenario(ref.path)
        key = ("scenario", str(ref.path), scenario.text, scenario.system.vehicle.source_text)
        if key not in _CACHE:
            try:
                _CACHE[key] = run_continuation(scenario)
            except InputError as exc:
                raise _fail(where, f"continuing {ref.path.name} failed: {exc.describe()}") from None
        return scenario, _CACHE[key].branches["main"]
    return _stored(ref, where)


def _stored(ref: BranchSource, where: Where):
    result = read_result(ref.path)
    if ref.branch not in result.branches:
        raise _fail(where, f"no branch '{ref.branch}' in {ref.path.name}")
    try:
        scenario = scenario_from_text(result.scenario_text, f"{ref.path} (stored scenario)", ref.path.parent)
    except InputError as exc:
        raise _fail(where, f"the scenario stored in {ref.path.name} is invalid: {exc.describe()}") from None
    if not scenario.is_airship:
        raise _fail(where, f"{ref.path.name} is not an airship result")
    if result.vehicle_text:
        vehicle = model.vehicle_from_text(result.vehicle_text, f"{ref.path} (stored vehicle)")
        scenario = replace(scenario, system=replace(scenario.system, vehicle=vehicle))
    return scenario, result.branches[ref.branch]


# ---------------------------------------------------------------------------------------------
# trims


def resolve_trim(ref: TrimRef) -> tuple[Trim, list[str]]:
    """The exact trim a reference names, and warnings (unstable, infeasible, fallbacks)."""
    if ref.cycle is not None:
        return _cycle_start(ref)
    src = source_of(ref.source, ref.where)
    mp = src.problem
    warnings: list[str] = []
    if ref.at is not None:
        try:
            mp, u = trim_at(mp.scenario, float(ref.at))
        except InputError as exc:
            raise _fail(ref.where, exc.message) from None
        lam = mp.scenario.parameter.start
        text = f"{mp.scenario.parameter.quantity.key} = {mp.scenario.parameter.quantity.to_user(lam):g}"
    else:
        u, lam, text = _picked(src, ref.pick, ref.where, warnings)
    trim = _trim(mp, u, lam, f"{ref.source.label}, {text}")
    if not trim.stable:
        warnings.append(f"trim {trim.label} is unstable ({trim.n_unstable} eigenvalue(s) with positive real part)")
    if not trim.feasible:
        warnings.append(f"trim {trim.label} violates a limit of its scenario (infeasible)")
    return trim, warnings


def _cycle_start(ref: TrimRef) -> tuple[Trim, list[str]]:
    """A point of a stored limit cycle as the start of a flight: the state at the cycle's phase, the
    fixed controls it is flown at; its "eigenvalues" are the Floquet exponents log(μ)/T (the
    trivial one 0), so that stability means the cycle's."""
    scenario, _ = _stored(ref.source, ref.where)
    pick = ref.cycle
    record = read_result(ref.source.path).cycles[pick.name]
    b, i = record.branch, pick.index
    mesh, profile = Mesh(np.asarray(b.meshes[i], float), b.ncol), np.asarray(b.profiles[i], float)
    x = mesh.evaluate(profile, [pick.phase])[0]
    orbit = mesh.evaluate(profile, np.linspace(0.0, 1.0, ORBIT_SAMPLES, endpoint=False))
    controls = np.asarray(record.controls[i], float)
    layout = build_problem(scenario).layout
    density = float(layout.density_of(float(b.parameter[i])))
    exponents = np.log(np.asarray(b.multipliers[i], complex)) / float(b.period[i])
    exponents[np.argmin(np.abs(np.asarray(b.multipliers[i]) - 1.0))] = 0.0
    label = f"{ref.source.path.name}: cycles {pick.name} #{i} at phase {pick.phase:g}"
    trim = Trim(label=label, states=x, controls=controls, density=density, vehicle=layout.vehicle,
                eigenvalues=exponents, feasible=bool(b.feasible[i]),
                outputs=np.asarray(model.outputs(x, controls, density, layout.vehicle), float),
                output_names=tuple(model.OUTPUT_NAMES), orbit=orbit)
    warnings = [] if b.stable[i] else [f"{label} is an unstable cycle ({int(b.n_unstable[i])} multiplier(s) "
                                       "outside the unit circle)"]
    if not trim.feasible:
        warnings.append(f"{label} violates a limit of its scenario over the cycle (infeasible)")
    return trim, warnings


def _picked(src: _Source, pick: Pick, where: Where, warnings: list[str]):
    """The exact trim (unknowns, parameter, label) of a pick: the trim service's, at the branch point or
    special point picked, or Newton from the branch's interpolation at a parameter value."""
    try:
        return (*_picked_trim(src, pick, where, warnings), pick.text)
    except ConvergenceError as exc:
        raise _fail(where, f"the picked trim does not converge (residual norm {exc.residual_norm:.3g})") from None


def _picked_trim(src: _Source, pick: Pick, where: Where, warnings: list[str]) -> tuple[np.ndarray, float]:
    branch, mp = src.branch, src.problem
    if pick.kind == "parameter":
        u, lam = _at_parameter(src, float(pick.value), pick.index, where)
        return correct_trim(mp, u, lam), lam
    if pick.kind == "special":
        want = str(pick.value)
        points = [sp for sp in branch.special_points if want in (sp.kind, sp.name)]
        if len(points) <= pick.index:
            found = ", ".join(sp.kind if sp.name in ("", sp.kind) else f"{sp.kind} {sp.name}"
                              for sp in branch.special_points) or "none"
            have = f"{len(points)} '{want}' point(s): index 0 to {len(points) - 1}" if points else f"no '{want}' point"
            raise _fail(where, f"no special point '{want}' #{pick.index} on the branch ({have}; found: {found})")
        return trim_at_special(mp, points[pick.index])
    if pick.kind == "point":
        i = int(pick.value)
        if not 0 <= i < len(branch):
            raise _fail(where, f"point {i} is not on the branch (0 .. {len(branch) - 1})")
    else:
        i = _designed_index(branch, pick, where, warnings)
    return trim_at_point(mp, branch, i)


def _designed_index(branch, pick: Pick, where: Where, warnings: list[str]) -> int:
    for point in designed_points(branch):
        if point.label == pick.value:
            return point.index
    if pick.allow_unstable:
        relaxed = replace(branch, stable=np.ones(len(branch), dtype=bool), design_margin=NO_MARGIN)
        for point in designed_points(relaxed):
            if point.label == pick.value:
                warnings.append(f"no stable feasible trim gives the '{pick.value}'; picked it among the "
                                "feasible trims (allow_unstable)")
                return point.index
    raise _fail(where, f"the branch has no stable feasible trim for '{pick.value}'"
                + ("" if pick.allow_unstable else "; set allow_unstable: true to pick among feasible trims"))


END_TOLERANCE = 1e-9  # relative to the branch's parameter span


def _at_parameter(src: _Source, value: float, occurrence: int, where: Where):
    branch, mp = src.branch, src.problem
    p = np.asarray(branch.parameter, float)
    tol = END_TOLERANCE * max(1.0, float(np.ptp(p)))
    if p.min() - tol <= value <= p.max() + tol:  # a branch end is located to rounding only
        value = min(max(value, float(p.min())), float(p.max()))
    hits = crossings(p, value)
    if len(hits) <= occurrence:
        shown = DisplayText(branch.parameter_unit)   # degrees with their unit, as the user wrote the pick
        text = f"{branch.parameter_name} = {shown(value)}"
        if hits:
            raise _fail(where, f"the branch passes {text} {len(hits)} time(s) only; index {occurrence} asks for "
                        f"passage {occurrence + 1}")
        raise _fail(where, f"{text} is not on the branch (it spans {shown(p.min())} .. {shown(p.max())})")
    i, w = hits[occurrence]
    u0 = branch_unknowns(mp, branch.states[i], branch.controls[i])
    if w == 0.0:
        return u0, value
    u1 = branch_unknowns(mp, branch.states[i + 1], branch.controls[i + 1])
    return (1.0 - w) * u0 + w * u1, value


def crossings(p: np.ndarray, value: float) -> list[tuple[int, float]]:
    """Where the branch parameter ``p`` passes ``value``, in branch order, each passage once: (i, w) with
    the value at ``(1 − w)·p[i] + w·p[i+1]`` (w = 0: at the stored point i; a run of points at the value
    counts once)."""
    d = np.asarray(p, float) - value
    at = d == 0.0
    points = np.flatnonzero(at & ~np.r_[False, at[:-1]])
    between = np.flatnonzero(d[:-1] * d[1:] < 0.0)
    hits = [(int(i), 0.0) for i in points]
    hits += [(int(i), float(-d[i] / (d[i + 1] - d[i]))) for i in between]
    return sorted(hits)


def _trim(mp, u, lam, label: str) -> Trim:
    layout = mp.layout
    x, controls, density = layout.split(np.asarray(u, float), lam)
    density = float(density)
    jac = model.state_jacobian(x, controls, density, layout.vehicle)[:, :N_STATES]
    outs = np.asarray(model.outputs(x, controls, density, layout.vehicle), float)
    ok = feasibility(mp, x[None, :], controls[None, :], outs[None, :])[0]
    return Trim(label=label, states=np.array(x, float), controls=np.array(controls, float), density=density,
                vehicle=layout.vehicle, eigenvalues=np.linalg.eigvals(jac), feasible=bool(ok), outputs=outs,
                output_names=tuple(model.OUTPUT_NAMES))


# ---------------------------------------------------------------------------------------------
# schedules


def _check_swept(ref: ScheduleRef, branch, axis: np.ndarray, rows: np.ndarray) -> None:
    """A schedule against a quantity held along the branch (the density of a fixed-density scenario)
    has no axis: say so, not that the branch is 'not monotone' in it."""
    mask = np.zeros(axis.shape, bool)
    mask[rows] = True
    if not is_held(axis, mask):
        return
    value = display_text(float(axis[rows[0]]), branch.column(ref.against)[1])
    raise _fail(ref.where, f"the scenario of {ref.source.label} is not swept in {ref.against}: {ref.against} is "
                f"held at {value} along its branch (swept in {branch.parameter_name}); a schedule against "
                f"{ref.against} needs a scenario swept in density or altitude (continuation.parameter: "
                "density_kgpm3, altitude_m)")


def resolve_schedule(ref: ScheduleRef) -> Schedule:
    """The control table of a schedule, monotone increasing on its axis."""
    if ref.against == "time":
        table = np.full((len(ref.table_time), len(CONTROL_NAMES)), np.nan)
        for name, values in ref.table.items():
            table[:, CONTROL_NAMES.index(name)] = values
        return Schedule("table against time", "time", np.asarray(ref.table_time, float), table, None)
    src = source_of(ref.source, ref.where)
    branch = src.branch
    axis = np.asarray(branch.column(ref.against)[0], float)
    rows = np.arange(len(branch))
    if ref.range is not None:
        rows = rows[(axis >= ref.range[0]) & (axis <= ref.range[1])]
    if rows.size < 2:
        raise _fail(ref.where, f"fewer than two branch points in the {ref.against} range")
    _check_swept(ref, branch, axis, rows)
    steps = np.diff(axis[rows])
    if np.all(steps < 0):
        rows = rows[::-1]
    elif not np.all(steps > 0):
        turn = rows[1:][np.flatnonzero(np.sign(steps[1:]) != np.sign(steps[:-1]))[:1] + 1]
        at = f" (it turns back at {ref.against} = {axis[turn[0]]:.6g})" if turn.size else ""
        raise _fail(ref.where, f"the branch of {ref.source.label} is not monotone in {ref.against}{at}; "
                    "restrict the schedule with 'range' to a monotone part")
    radius = branch.column("turn_radius")[0][rows] if "turn_radius" in branch.output_names else None
    return Schedule(f"{ref.source.label} against {ref.against}", ref.against, axis[rows],
                    np.asarray(branch.controls, float)[rows], src.problem.layout.vehicle,
                    stable=np.asarray(branch.stable, bool)[rows], feasible=np.asarray(branch.feasible, bool)[rows],
                    turn_radius=radius)
