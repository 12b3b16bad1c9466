"""Limit cycles born at a scenario's Hopf points, open loop.

A cycle is flown at fixed controls, not under the maneuver's constraints: the 8-state equations
with every control held at the Hopf trim's values (the freed ones included) and the scenario's
swept parameter (a control, the density or the altitude) as the continuation parameter. A generic
model's cycles are those of its own vector field. Knows the model and the engine; no files.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

import h5py
import numpy as np

from airship_cli import model
from airship_cli.continuation import FOLD, ContinuationSettings, Problem, continue_both_directions
from airship_cli.continuation.periodic import (
    CycleBranch,
    CycleProblem,
    CycleSettings,
    CycleStopReason,
    continue_from_hopf,
    continue_from_trajectory,
)
from airship_cli.errors import ConvergenceError, ScenarioError
from airship_cli.maneuver.problem import ManeuverProblem, domain_event
from airship_cli.maneuver.result import ContinuationResult, SpecialPointRecord
from airship_cli.model import equations as eq
from airship_cli.results.records_curves import ManeuverCycles, OpenLoopEquilibria  # the records, re-exported here

# outputs reported per cycle (extremes), SI; climb_rate = V sin γ is derived here
CYCLE_OUTPUTS = ("gamma", "mu", "turn_rate", "thrust", "power", "dynamic_pressure")
CYCLE_OUTPUT_UNITS = {"climb_rate": "m/s"}

Progress = Callable[[int, float, float], object]


def open_loop_problem(mp: ManeuverProblem, hopf: SpecialPointRecord) -> CycleProblem:
    """The vector field whose cycles are born at ``hopf`` (a Hopf record of a branch of ``mp``)."""
    if hopf.kind != "H":
        raise ValueError(f"cycles start at a Hopf point, got a special point of kind {hopf.kind!r}")
    return fixed_controls_problem(mp, hopf.controls)


def fixed_controls_problem(mp: ManeuverProblem, controls) -> CycleProblem:
    """The 8-state equations at the fixed ``controls`` (all 5, SI; the swept one is replaced by the
    parameter), or a generic model's vector field (``controls`` ignored)."""
    if mp.layout is None:
        return _generic_problem(mp)
    return _airship_problem(mp, np.asarray(controls, dtype=float))


def _generic_problem(mp: ManeuverProblem) -> CycleProblem:
    problem = mp.problem
    if problem.batched:
        return CycleProblem.from_problem(problem)
    residual = problem.residual

    def field(x: np.ndarray, lam: np.ndarray) -> np.ndarray:
        return np.column_stack([residual(x[:, j], float(lam[j])) for j in range(x.shape[1])])

    return CycleProblem(field=field, n_states=problem.n_states, state_names=problem.unknown_names,
                        parameter_name=problem.parameter_name, state_scales=problem.unknown_scales)


def _airship_problem(mp: ManeuverProblem, controls: np.ndarray) -> CycleProblem:
    layout = mp.layout
    if layout.parameter_kind not in ("control", "density", "altitude"):
        raise ValueError(f"open-loop cycles need a control, the density or the altitude as the swept parameter; "
                         f"{mp.scenario.parameter.name!r} is a constraint target, which has no meaning at fixed "
                         "controls")
    vehicle = layout.vehicle
    pv = eq.pack(vehicle.params)
    n = layout.n_states
    row = n + layout.parameter_index if layout.parameter_kind == "control" else None

    def inputs(x: np.ndarray, lam: np.ndarray) -> np.ndarray:
        X = np.empty((eq.N_INPUTS, x.shape[1]))
        X[:n] = x
        X[n:n + eq.N_CONTROLS] = controls[:, None]
        if row is not None:
            X[row] = lam
        X[-1] = layout.density_of(lam)
        return X

    def field(x: np.ndarray, lam: np.ndarray) -> np.ndarray:
        out = np.empty((n, x.shape[1]))
        eq.derivative_columns(pv, inputs(x, lam), out)
        return out

    def jacobian(x: np.ndarray, lam: np.ndarray) -> np.ndarray:
        out = np.empty((n, eq.N_INPUTS, x.shape[1]))
        eq.jacobian_columns(pv, inputs(x, lam), out)
        return np.ascontiguousarray(out[:, :n, :].transpose(2, 0, 1))

    index = [model.OUTPUT_NAMES.index(k) for k in CYCLE_OUTPUTS]

    def outputs(x: np.ndarray, lam: float) -> dict[str, np.ndarray]:
        X = inputs(x, np.full(x.shape[1], lam))
        values = model.outputs(x, X[n:n + eq.N_CONTROLS], X[-1], vehicle)
        out = {name: values[i] for name, i in zip(CYCLE_OUTPUTS, index, strict=True)}
        out["climb_rate"] = x[0] * np.sin(values[model.OUTPUT_NAMES.index("gamma")])
        return out

    scales = mp.problem.unknown_scales
    return CycleProblem(field=field, n_states=n, jacobian=jacobian, state_names=tuple(model.STATE_NAMES),
                        parameter_name=mp.problem.parameter_name, parameter_text=mp.problem.parameter_text,
                        outputs=outputs,
                        state_scales=None if scales is None else scales[:n])


def output_units(mp: ManeuverProblem, names: tuple[str, ...]) -> tuple[str, ...]:
    """SI units of the per-cycle outputs ``names``."""
    units = dict(zip(model.OUTPUT_NAMES, model.OUTPUT_UNITS, strict=True)) | CYCLE_OUTPUT_UNITS
    return tuple(units.get(k, "") for k in names)


def cycle_limits(mp: ManeuverProblem) -> dict[str, tuple[float, float]]:
    """The scenario's limits (SI) on states and reported outputs: what a cycle can violate at fixed
    controls (limits on controls are met or not by the Hopf trim itself)."""
    names = set(mp.problem.unknown_names[:mp.problem.n_states])
    if mp.layout is not None:
        names |= set(CYCLE_OUTPUTS) | set(CYCLE_OUTPUT_UNITS)
    return {lim.quantity.name: (lim.lower, lim.upper) for lim in mp.scenario.limits if lim.quantity.name in names}


def cycles_from_hopf(mp: ManeuverProblem, hopf: SpecialPointRecord, settings: CycleSettings | None = None,
                     offset: float | None = None, progress: Progress | None = None) -> CycleBranch:
    """The branch of open-loop cycles born at the Hopf record ``hopf`` of a branch of ``mp``, with
    the ``feasible`` flag from the scenario's limits on states and outputs."""
    problem = open_loop_problem(mp, hopf)
    lyap = hopf.lyapunov if math.isfinite(hopf.lyapunov) else None
    omega = hopf.frequency
    if not (math.isfinite(omega) and omega > 0):
        raise ValueError("the Hopf record has no frequency (its location did not converge)")
    return continue_from_hopf(problem, np.asarray(hopf.states, dtype=float), hopf.parameter, omega, lyap,
                              settings=settings, offset=offset, limits=cycle_limits(mp), progress=progress)


def _equilibrium_problem(mp: ManeuverProblem, cycle_problem: CycleProblem) -> Problem:
    field_ = cycle_problem.field

    def residual(u: np.ndarray, lam) -> np.ndarray:
        if u.ndim == 1:
            return field_(u[:, None], np.array([float(lam)]))[:, 0]
        return field_(u, np.broadcast_to(np.asarray(lam, dtype=float), (u.shape[1],)))

    return Problem(residual=residual, n_unknowns=cycle_problem.n_states, batched=True,
                   unknown_names=cycle_problem.state_names, parameter_name=cycle_problem.parameter_name,
                   unknown_scales=cycle_problem.state_scales, parameter_scale=mp.problem.parameter_scale)


# The open-loop equilibria are drawn under the cycles: at least this many steps across the cycles' parameter
# span (their steps bounded by span / this: the stability changes within 2 % of the span of the Hopf point
# that ends the cycles); cheap (8 states: ~0.25 ms a point), so up to EQUILIBRIA_MAX_POINTS a direction.
EQUILIBRIA_PER_CYCLES = 50
EQUILIBRIA_MAX_POINTS = 2000


def open_loop_equilibria(mp: ManeuverProblem, hopf: SpecialPointRecord,
                         settings: CycleSettings | None = None, max_points: int = EQUILIBRIA_MAX_POINTS,
                         span: float = math.inf) -> OpenLoopEquilibria:
    """The open-loop equilibrium branch through the Hopf record ``hopf`` (controls fixed at the Hopf
    trim's, only the swept parameter varies), continued both ways within the settings' range (``span``:
    the parameter span of the cycles drawn over it)."""
    return equilibria_through(mp, hopf.controls, np.asarray(hopf.states, dtype=float), hopf.parameter, settings,
                              max_points, span)


def equilibria_through(mp: ManeuverProblem, controls, x0, lam0: float, settings: CycleSettings | None = None,
                       max_points: int = EQUILIBRIA_MAX_POINTS, span: float = math.inf) -> OpenLoopEquilibria:
    """The equilibrium branch at the fixed ``controls`` through the equilibrium nearest ``x0`` at
    ``lam0`` (corrected there first), continued both ways within the settings' range, with steps of at
    most ``span`` / EQUILIBRIA_PER_CYCLES; an airship's ends at the edge of
    the model's domain, as the trim branches do (V = 0.5 m/s, an angle at 90°)."""
    cs = settings or CycleSettings()
    events = (domain_event(),) if mp.layout is not None else ()
    finest = span / EQUILIBRIA_PER_CYCLES if math.isfinite(span) and span > 0 else math.inf
    max_step = max(min(cs.max_step, finest), cs.min_step)
    st = ContinuationSettings(initial_step=min(cs.initial_step, max_step), min_step=cs.min_step, max_step=max_step,
                              max_points=max_points, parameter_min=cs.parameter_min,
                              parameter_max=cs.parameter_max, detectors=(FOLD,), compute_lyapunov=False,
                              events=events)
    problem = _equilibrium_problem(mp, fixed_controls_problem(mp, controls))
    down, up = continue_both_directions(problem, np.asarray(x0, dtype=float), float(lam0), st)
    parts = [(b.parameter[::-1], b.states()[::-1], b.eigenvalues[::-1], b.stable[::-1]) for b in (down,)]
    parts.append((up.parameter[1:], up.states()[1:], up.eigenvalues[1:], up.stable[1:]))
    lam, x, ev, stable = (np.concatenate([p[i] for p in parts]) for i in range(4))
    return OpenLoopEquilibria(parameter=lam, states=x, eigenvalues=ev, stable=stable.astype(bool))


_REF = re.compile(r"^(?:(?P<branch>[A-Za-z0-9_]+):)?H(?P<number>[1-9][0-9]*)?$")


def find_hopf(result: ContinuationResult, ref: str) -> tuple[str, SpecialPointRecord]:
    """The Hopf record ``ref`` of a result: ``H`` or ``H1`` (the first Hopf point of branch main),
    ``H2``, ``main:H2``, ``bp1_up:H1``; (canonical name ``branch:Hk``, record). ValueError naming
    what exists when there is no such point."""
    match = _REF.match(str(ref).strip())
    if match is None:
        raise ValueError(f"{ref!r} is not a Hopf reference; expected H, H<k> or <branch>:H<k>")
    name, number = match["branch"] or "main", int(match["number"] or 1)
    have = {b: [sp for sp in branch.special_points if sp.kind == "H"] for b, branch in result.branches.items()}
    points = have.get(name)
    if points is None or number > len(points):
        found = ", ".join(f"{b}:H1..H{len(p)}" for b, p in have.items() if p) or "none"
        raise ValueError(f"no Hopf point {name}:H{number} in the result (Hopf points: {found})")
    return f"{name}:H{number}", points[number - 1]


def follow_cycles(mp: ManeuverProblem, result: ContinuationResult, ref: str, name: str | None = None,
                  settings: CycleSettings | None = None, offset: float | None = None,
                  progress: Progress | None = None) -> ManeuverCycles:
    """The cycles born at the Hopf point ``ref`` (see :func:`find_hopf`) of ``result``, as a record."""
    source, hopf = find_hopf(result, ref)
    branch = result.branches[source.split(":")[0]]
    cycles = cycles_from_hopf(mp, hopf, settings, offset=offset, progress=progress)
    controls = np.repeat(np.asarray(hopf.controls, dtype=float).reshape(1, -1), len(cycles), axis=0)
    if mp.layout is not None and mp.layout.parameter_kind == "control":
        controls[:, mp.layout.parameter_index] = cycles.parameter
    return ManeuverCycles(name=name or source.replace(":", "_"), source=source,
                          parameter_unit=branch.parameter_unit, state_units=tuple(branch.state_units),
                          output_units=output_units(mp, cycles.output_names), branch=cycles,
                          control_names=tuple(branch.control_names), control_units=tuple(branch.control_units),
                          controls=controls.reshape(len(cycles), len(branch.control_names)),
                          equilibria=open_loop_equilibria(mp, hopf, settings, span=_span(cycles.parameter)))


def _span(parameter) -> float:
    values = np.asarray(parameter, dtype=float)
    return float(np.ptp(values)) if values.size > 1 else math.inf


def cycles_from_trajectory(mp: ManeuverProblem, controls, lam: float, t, states,
                           settings: CycleSettings | None = None, closure_tol: float = 1e-3) -> CycleBranch:
    """The branch of cycles through the cycle a settled open-loop flight lies on: ``states`` ``(k, ≥8)``
    at times ``t`` (an ``airship simulate`` record's first 8 states, or a generic model's states),
    flown at the fixed ``controls`` and the parameter value ``lam`` (SI); the period is taken
    from the last revolution through a Poincaré section, then corrected."""
    problem = fixed_controls_problem(mp, controls)
    x = np.asarray(states, dtype=float)[:, :problem.n_states]
    return continue_from_trajectory(problem, t, x, lam, settings=settings, limits=cycle_limits(mp),
                                    closure_tol=closure_tol)


def request_settings(mp: ManeuverProblem, request) -> CycleSettings:
    """Engine settings of a scenario's ``cycles:`` entry (a :class:`~airship_cli.scenario.CycleRequest`):
    its mesh and steps (default: the scenario's), the scenario's parameter range."""
    scenario = mp.scenario
    steps = request.steps or scenario.steps
    step = {} if steps is None else dict(initial_step=steps.initial, min_step=steps.min, max_step=steps.max)
    return CycleSettings(ntst=request.ntst, ncol=request.ncol, max_points=request.max_points,
                         parameter_min=scenario.parameter.minimum, parameter_max=scenario.parameter.maximum,
                         max_period_factor=request.max_period_factor, **step)


def with_cycles(mp: ManeuverProblem, result: ContinuationResult) -> ContinuationResult:
    """``result`` with the cycles its scenario asks for (``cycles:``); a missing Hopf point or a start
    that does not converge is a warning, not a failure of the run; Ctrl-C keeps what was computed."""
    cycles: dict[str, ManeuverCycles] = {}
    warnings = list(result.warnings)
    complete, reason = result.complete, result.incomplete_reason
    for request in mp.scenario.cycles:
        offset = request.offset if math.isfinite(request.offset) else None
        try:
            record = _requested_cycles(mp, result, request, offset)
        except (ValueError, ConvergenceError) as exc:
            warnings.append(f"cycles '{request.name}' from {request.source}: {exc}")
            continue
        cycles[request.name] = record
        if record.branch.stop_reason is CycleStopReason.INTERRUPTED:
            complete, reason = False, "interrupted"
            break
    return replace(result, cycles=cycles, warnings=tuple(warnings), complete=complete, incomplete_reason=reason)


def _requested_cycles(mp: ManeuverProblem, result: ContinuationResult, request, offset) -> ManeuverCycles:
    settings = request_settings(mp, request)
    if not request.flight:
        return follow_cycles(mp, result, request.source, request.name, settings, offset)
    key = request.key or "cycles[0]"
    flight = read_flight_phase(request.flight, request.run, request.phase, key, mp.scenario.source)
    return cycles_from_flight(mp, flight, request.name, settings, key)


# a flight's controls count as fixed, and equal to the scenario's, to this relative tolerance
FLIGHT_CONTROL_TOL = 1e-9
# the flight (ISA density at its altitude) only guesses the fixed-density cycle, which is then corrected:
# its mean density must be the scenario's to this relative tolerance (an open-loop flight drifts in altitude)
FLIGHT_DENSITY_TOL = 0.05
# and its last revolution closes only to ~1 % (the altitude mode moves V and θ a little every period):
# it is the guess of the corrector, which finds the fixed-density cycle
FLIGHT_CLOSURE_TOL = 0.05


@dataclass(frozen=True)
class FlightPhase:
    """The samples of one phase of an ``airship simulate`` run (SI): what a cycle starts from."""

    path: str
    run: str
    phase: str
    time: np.ndarray
    states: np.ndarray
    control_names: tuple[str, ...]
    controls: np.ndarray
    density: np.ndarray


def _texts(values) -> list[str]:
    return [v.decode() if isinstance(v, bytes) else str(v) for v in values]


def read_flight_phase(path: str, run: str = "", phase: str = "", key: str = "cycles[0]",
                      source: str | None = None) -> FlightPhase:
    """The samples of ``phase`` (default: the last) of ``run`` (default: the only one) of the simulation
    file ``path``; a ScenarioError naming ``key`` (``source`` the scenario file) when there is none."""
    def fail(sub: str, message: str) -> ScenarioError:
        return ScenarioError(message, source=source, key=f"{key}.{sub}")

    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise fail("from_flight", f"cannot read the flight file {path}: {exc}") from None
    with f:
        runs = sorted(f["simulations"]) if "simulations" in f else []
        if not runs:
            raise fail("from_flight", f"{path} is not an 'airship simulate' file (no /simulations)")
        if not run and len(runs) > 1:
            raise fail("run", f"{path} has runs {', '.join(runs)}; name one with 'run'")
        name = run or runs[0]
        if name not in runs:
            raise fail("run", f"no run '{name}' in {path} (runs: {', '.join(runs)})")
        g = f["simulations"][name]
        names = _texts(g["phases/name"][()])
        pick = phase or names[-1]
        if pick not in names:
            raise fail("phase", f"no phase '{pick}' in run '{name}' of {path} (phases: {', '.join(names)})")
        i = names.index(pick)
        t = g["time"][()]
        a, b = float(g["phases/t_start"][i]), float(g["phases/t_end"][i])
        rows = (t >= a) & (t <= b)
        outputs = _texts(g["outputs"].attrs["names"])
        return FlightPhase(path=str(path), run=name, phase=pick, time=t[rows], states=g["states"][()][rows],
                           control_names=tuple(_texts(g["controls"].attrs["names"])),
                           controls=g["controls"][()][rows],
                           density=g["outputs"][()][rows, outputs.index("density")])


def flight_controls(mp: ManeuverProblem, flight: FlightPhase, key: str = "cycles[0]") -> tuple[np.ndarray, float]:
    """The flight phase's fixed controls (all 5, SI) and the parameter value they set; a ScenarioError
    naming ``key`` when the phase is not flown at fixed controls, when a control the scenario fixes or
    its density differs from the flight's, or when the parameter is not a control."""
    layout, where = mp.layout, f"{key}.from_flight"
    if layout is None or layout.parameter_kind != "control":
        raise ScenarioError("cycles from a flight need an airship scenario swept in a control (the flight sets "
                            "its value)", source=mp.scenario.source, key=where)
    u = np.asarray(flight.controls, dtype=float)
    if u.shape[0] < 2:
        raise ScenarioError(f"phase '{flight.phase}' of {flight.path} has fewer than 2 samples",
                            source=mp.scenario.source, key=f"{key}.phase")
    spread = np.ptp(u, axis=0)
    moving = [n for n, s, v in zip(flight.control_names, spread, u[0], strict=True)
              if s > FLIGHT_CONTROL_TOL * (1 + abs(v))]
    if moving:
        raise ScenarioError(f"phase '{flight.phase}' of {flight.path} is not flown at fixed controls ("
                            f"{', '.join(moving)} vary); a cycle is corrected at fixed controls",
                            source=mp.scenario.source, key=f"{key}.phase")
    controls = np.array([u[0, flight.control_names.index(n)] for n in model.CONTROL_NAMES])
    fixed = [i for i in range(controls.size) if i not in set(layout.free_index) and i != layout.parameter_index]
    bad = [i for i in fixed if abs(controls[i] - layout.base_controls[i]) > FLIGHT_CONTROL_TOL * (1 + abs(controls[i]))]
    if bad:
        text = ", ".join(f"{model.CONTROL_NAMES[i]} {controls[i]:.9g} (scenario: {layout.base_controls[i]:.9g})"
                         for i in bad)
        raise ScenarioError(f"the flight {flight.path} is flown at other fixed controls than the scenario's "
                            f"(SI): {text}", source=mp.scenario.source, key=where)
    rho = float(np.mean(flight.density))
    if abs(rho - layout.density) > FLIGHT_DENSITY_TOL * layout.density:
        raise ScenarioError(f"the flight {flight.path} flies at a mean density of {rho:.6g} kg/m^3, the scenario "
                            f"at {layout.density:.6g} kg/m^3", source=mp.scenario.source, key=where)
    lam = float(controls[layout.parameter_index])
    sc = mp.scenario.parameter
    if not sc.minimum <= lam <= sc.maximum:
        raise ScenarioError(f"the flight's {model.CONTROL_NAMES[layout.parameter_index]} ({lam:.9g} SI) lies "
                            "outside the scenario's continuation range", source=mp.scenario.source, key=where)
    return controls, lam


def cycles_from_flight(mp: ManeuverProblem, flight: FlightPhase, name: str, settings: CycleSettings | None = None,
                       key: str = "cycles[0]") -> ManeuverCycles:
    """The branch of cycles through the cycle a settled flight phase lies on (its last revolution,
    corrected), at the phase's fixed controls, as a record (source ``flight:<file>:<run>:<phase>``)."""
    controls, lam = flight_controls(mp, flight, key)
    cycles = cycles_from_trajectory(mp, controls, lam, flight.time, flight.states, settings, FLIGHT_CLOSURE_TOL)
    rows = np.repeat(controls.reshape(1, -1), len(cycles), axis=0)
    rows[:, mp.layout.parameter_index] = cycles.parameter
    units = dict(zip(model.STATE_NAMES, model.STATE_UNITS, strict=False))
    return ManeuverCycles(name=name, source=f"flight:{Path(flight.path).name}:{flight.run}:{flight.phase}",
                          parameter_unit=model.CONTROL_UNITS[mp.layout.parameter_index],
                          state_units=tuple(units[n] for n in cycles.state_names),
                          output_units=output_units(mp, cycles.output_names), branch=cycles,
                          control_names=tuple(model.CONTROL_NAMES), control_units=tuple(model.CONTROL_UNITS),
                          controls=rows, equilibria=_equilibria_inside(mp, controls, cycles, settings))


def _equilibria_inside(mp: ManeuverProblem, controls, cycles: CycleBranch,
                       settings: CycleSettings | None) -> OpenLoopEquilibria | None:
    """The equilibria a branch of cycles surrounds, through the one inside its first cycle (from the
    cycle's mean state); None when none is found there."""
    try:
        return equilibria_through(mp, controls, np.mean(cycles.profiles[0], axis=0), float(cycles.parameter[0]),
                                  settings, span=_span(cycles.parameter))
    except (ValueError, ConvergenceError):
        return None
