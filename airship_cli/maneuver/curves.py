"""Two-parameter curves of a constrained maneuver: a located fold (LP), Hopf (H) or saturation
(SAT) point of a branch continued in a second parameter with the constraints still imposed (the
freed controls keep holding γ, β, φ … along the curve).

The second parameter is a fixed control, the density, the altitude, a constraint's target
(``beta_deg``) or, for a generic model, another model parameter. LP and H curves are the engine's
minimally augmented systems (:mod:`airship_cli.continuation.codim2`); a SAT curve, on which one
limit is active, is the same constrained problem with the limit's equation added and the branch's
swept parameter freed: an ordinary one-parameter branch in the second parameter. Every curve
records where it crosses the scenario's limits (SAT points: the corners of an envelope).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from airship_cli import model
from airship_cli.continuation import HOPF, ContinuationSettings, Event, Problem, continue_branch
from airship_cli.continuation.codim2 import TwoParameterProblem, continue_fold_curve, continue_hopf_curve
from airship_cli.continuation.codim2.curve import bound_events
from airship_cli.errors import ConvergenceError
from airship_cli.maneuver.convert import names_and_units
from airship_cli.maneuver.problem import (
    COMPLEX_STEP,
    ManeuverProblem,
    SecondSlot,
    TrimSpec,
    _columns_in_domain,
    build_problem,
    trim_spec,
    two_parameter_residual,
)
from airship_cli.maneuver.result import ContinuationResult, SpecialPointRecord
from airship_cli.model import trim_equations as te
from airship_cli.model.atmosphere import altitude_from_density, density_from_altitude
from airship_cli.model.outputs import outputs as model_outputs
from airship_cli.results.records_curves import CurvePoint, ManeuverCurve  # the records, re-exported here
from airship_cli.scenario import GenericSystem, Scenario, scenario_from_text
from airship_cli.scenario.curves import parse_source
from airship_cli.scenario.names import airship_names
from airship_cli.units import DisplayText, si_label, split_key

CURVE_KINDS = ("LP", "H", "SAT")


@dataclass(frozen=True)
class SecondParameter:
    """The second parameter of a curve: ``kind`` control | density | altitude | constraint | model,
    ``index`` the control index or the constraint row, ``value`` its value in the scenario (SI)."""

    key: str
    name: str
    kind: str
    index: int
    to_si: float
    value: float
    unit: str


# -- the second parameter ---------------------------------------------------------------------
def second_parameter(mp: ManeuverProblem, key: str) -> SecondParameter:
    """Resolve ``key`` (``density_kgpm3``, ``elevator_deg``, ``beta_deg``, a model parameter)."""
    scenario = mp.scenario
    if isinstance(scenario.system, GenericSystem):
        params = scenario.system.parameters
        if key not in params or key == scenario.parameter.name:
            raise ValueError(f"the second parameter {key!r} is not a model parameter other than the swept "
                             f"one; expected one of: {', '.join(k for k in params if k != scenario.parameter.name)}")
        return SecondParameter(key, key, "model", -1, 1.0, float(params[key]), "1")
    return _airship_second(mp, key)


def _airship_second(mp: ManeuverProblem, key: str) -> SecondParameter:
    names, scenario, layout = airship_names(), mp.scenario, mp.layout
    swept = scenario.parameter
    constraints = {c.quantity.name: c for c in scenario.constraints}
    known = {**names.controls, "density": "density", "altitude": "length",
             **{k: v for k, v in {**names.states, **names.outputs}.items() if k in constraints}}
    parsed = split_key(key, known)
    if parsed is None:
        raise ValueError(f"unknown second parameter {key!r}; expected a fixed control, density, altitude "
                         f"or a constrained quantity ({', '.join(constraints) or 'none'}) with its unit")
    name, unit = parsed
    if name == swept.name or (name in ("density", "altitude") and swept.kind in ("density", "altitude")):
        raise ValueError(f"the second parameter {key!r} is the branch's own parameter")
    dim = si_label(known[name])
    if name in names.controls:
        if name in scenario.free:
            raise ValueError(f"the second parameter {key!r} is a freed control; fix it to continue in it")
        index = list(model.CONTROL_NAMES).index(name)
        return SecondParameter(key, name, "control", index, unit.to_si, float(layout.base_controls[index]), dim)
    if name == "density":
        return SecondParameter(key, name, "density", -1, unit.to_si, float(layout.density), dim)
    if name == "altitude":
        return SecondParameter(key, name, "altitude", -1, unit.to_si,
                               float(altitude_from_density(layout.density)), dim)
    row = [r.name for r in layout.rows].index(name)
    # named <quantity>_target: the quantity itself (β) is an unknown or an output of the problem
    return SecondParameter(key, f"{name}_target", "constraint", row, unit.to_si, float(layout.rows[row].target), dim)


# -- the two-parameter problem ------------------------------------------------------------------
def two_parameter_problem(mp: ManeuverProblem, second: SecondParameter) -> TwoParameterProblem:
    """F(u, p1, p2): the scenario's constrained residual with p1 its swept parameter and p2 ``second``."""
    problem = mp.problem
    if mp.layout is None:
        residual = _generic_residual(mp, second)
        jacobian = spec = None
    else:
        slot = SecondSlot(second.kind, second.index)
        residual = two_parameter_residual(mp.layout, slot)
        spec = trim_spec(mp.layout, slot)
        safe = mp.layout.complex_step_safe and second.kind != "altitude"
        jacobian = _complex_step(residual) if safe else None
    value_and_jacobian = None if jacobian is None else _value_and_complex_step(residual)
    directional = None if jacobian is None else _directional_complex_step(residual)
    if spec is not None:  # the compiled trim equations: one kernel call each
        jacobian, value_and_jacobian = _compiled_jacobians(spec)
        directional = _compiled_directional(spec)
    return TwoParameterProblem(residual=residual, n_unknowns=problem.n_unknowns, n_states=problem.n_states,
                               jacobian=jacobian, value_and_jacobian=value_and_jacobian, directional=directional,
                               batched=problem.batched, batched_jacobian=jacobian is not None,
                               unknown_names=problem.unknown_names,
                               parameter_names=(problem.parameter_name, second.name),
                               parameter_texts=(problem.parameter_text, DisplayText(second.unit)),
                               unknown_scales=problem.unknown_scales,
                               parameter_scales=(problem.parameter_scale, max(abs(second.value), 1e-3)))


def _complex_step(residual):
    """[∂F/∂u | ∂F/∂p1 | ∂F/∂p2] by complex steps, of one point or batched over columns (k, N, N+2),
    all in one residual call."""
    def jacobian(u, p1, p2):
        u2 = np.reshape(u, (np.shape(u)[0], -1))
        k, m = u2.shape[1], u2.shape[0] + 2
        Z = np.empty((m, k, m), dtype=complex)  # (m, k, m): point, then direction
        Z[:-2] = u2[:, :, None]
        Z[-2] = np.reshape(p1, (-1, 1))
        Z[-1] = np.reshape(p2, (-1, 1))
        diagonal = np.arange(m)
        Z[diagonal, :, diagonal] += 1j * COMPLEX_STEP
        flat = Z.reshape(m, k * m)
        out = residual(flat[:-2], flat[-2], flat[-1]).imag.reshape(-1, k, m) / COMPLEX_STEP
        out = out.transpose(1, 0, 2)
        return out[0] if np.ndim(u) == 1 else out

    return jacobian


def _compiled_jacobians(spec: TrimSpec):
    """(jacobian, value_and_jacobian) of the compiled trim equations: per point one call of
    ``te.trim_jacobian`` (complex steps inside the kernel, the numbers of :func:`_complex_step`),
    the value by ``te.trim_point``."""
    pv, base, slots, rows = spec.pv, spec.base, spec.slots, spec.rows
    M = slots.size
    point, jac = te.trim_point, te.trim_jacobian

    def jacobian(u, p1, p2):
        if np.ndim(u) == 1:
            return jac(pv, base, slots, rows, np.asarray(u, dtype=float), float(p1), float(p2), M)
        U = np.ascontiguousarray(u.T, dtype=float)
        k = U.shape[0]
        p1 = [float(p1)] * k if np.ndim(p1) == 0 else np.asarray(p1, dtype=float).tolist()
        p2 = [float(p2)] * k if np.ndim(p2) == 0 else np.asarray(p2, dtype=float).tolist()
        out = np.empty((k, M - 2, M))
        for j in range(k):
            out[j] = jac(pv, base, slots, rows, U[j], p1[j], p2[j], M)
        return out

    def value_and_jacobian(u, p1, p2):
        u, p1, p2 = np.asarray(u, dtype=float), float(p1), float(p2)
        return point(pv, base, slots, rows, u, p1, p2), jac(pv, base, slots, rows, u, p1, p2, M)

    return jacobian, value_and_jacobian


def _compiled_directional(spec: TrimSpec):
    """:func:`_directional_complex_step` of the compiled trim equations by one call of
    ``te.trim_columns`` on the packed complex columns [u + i·h·v, p1, p2] (the same numbers)."""
    pv, base, slots, rows = spec.pv, spec.base, spec.slots, spec.rows
    columns = te.trim_columns
    M = slots.size
    N = M - 2

    def directional(u, p1, p2, v):
        P = np.empty((M, u.shape[1]), dtype=complex)
        P.real[:N], P.imag[:N] = u, COMPLEX_STEP * v
        P[N], P[N + 1] = p1, p2
        out = np.empty((N, u.shape[1]), dtype=complex)
        try:
            columns(pv, base, slots, rows, P, out)
        except ZeroDivisionError:
            _columns_in_domain(lambda Pj, oj: columns(pv, base, slots, rows, Pj, oj), P, out)
        return out.imag / COMPLEX_STEP

    return directional


def _directional_complex_step(residual):
    """∂F/∂u · v of columns by one residual call on the complex columns u + i·h·v."""
    def directional(u, p1, p2, v):
        return residual(u + (1j * COMPLEX_STEP) * v, p1, p2).imag / COMPLEX_STEP

    return directional


def _value_and_complex_step(residual):
    """(F, [∂F/∂u | ∂F/∂p1 | ∂F/∂p2]) at one point from the one residual call of its complex
    steps: F is the real part of a column (the step 1e-30 i changes it by 1e-60 relative)."""
    def value_and_jacobian(u, p1, p2):
        m = u.shape[0] + 2
        Z = np.empty((m, m), dtype=complex)
        Z[:-2] = u[:, None]
        Z[-2], Z[-1] = p1, p2
        Z.flat[::m + 1] += 1j * COMPLEX_STEP
        out = residual(Z[:-2], Z[-2], Z[-1])
        return out[:, 0].real.copy(), out.imag / COMPLEX_STEP

    return value_and_jacobian


def _generic_residual(mp: ManeuverProblem, second: SecondParameter):
    system = mp.scenario.system
    params, pname, function = dict(system.parameters), mp.scenario.parameter.name, system.function

    def residual(u, p1, p2):
        local = dict(params)
        local[pname], local[second.name] = p1, p2
        return np.asarray(function(u, local))

    return residual


def _airship_inputs(mp: ManeuverProblem, second: SecondParameter, u, p1, p2):
    """(x, controls, density) with p2 applied (controls copied, batched columns allowed)."""
    x, controls, density = mp.layout.split(u, p1)
    if second.kind == "control":
        controls = np.array(controls, dtype=np.result_type(controls, p2))
        controls[second.index] = p2
    elif second.kind == "density":
        density = p2
    elif second.kind == "altitude":
        density = density_from_altitude(p2)
    return x, controls, density


# -- following a point ----------------------------------------------------------------------------
def follow_curve(result: ContinuationResult | Scenario, point: SpecialPointRecord, parameter: str,
                 range: tuple[float, float], *, direction: int = 1, max_points: int | None = None,
                 name: str | None = None, scenario: Scenario | None = None,
                 settings: ContinuationSettings | None = None) -> ManeuverCurve:
    """Continue the LP, H or SAT ``point`` of a branch of ``result`` (or of the scenario that made
    it) in the second parameter ``parameter`` (a key with its unit, e.g. ``density_kgpm3``) over
    ``range`` (in that key's unit), in ``direction`` (+1: the second parameter grows). The branch's
    parameter stays within the scenario's range; the curve records CP/BT/ZH/GH/HH points and where
    it crosses the scenario's limits."""
    scenario = scenario or scenario_of(result)
    mp = build_problem(scenario)
    second = second_parameter(mp, parameter)
    problem = two_parameter_problem(mp, second)
    lo, hi = sorted(float(v) * second.to_si for v in range)
    if not lo < hi:
        raise ValueError(f"the range of {parameter!r} needs two different values, got {range!r}")
    st = settings or _settings(scenario, lo, hi, direction, max_points)
    u0 = _unknowns(mp, point)
    p1_bounds = (scenario.parameter.minimum, scenario.parameter.maximum)
    events = tuple(_curve_event(e, problem.n_unknowns) for e in mp.events if e.kind == "SAT")
    kind = point.kind
    what = point.kind if point.name == point.kind else f"{point.kind} {point.name}"
    unit = _si_unit(scenario)
    source = f"{what} at {scenario.parameter.name} = {point.parameter:.10g}" + (f" {unit}" if unit != "1" else "")
    label = name or f"{kind if kind != 'SAT' else 'SAT_' + point.name}_{second.name}"
    start = (float(point.parameter), float(second.value))
    if kind == "LP":
        st = _with_events(st, events)
        curve = continue_fold_curve(problem, u0, point.parameter, second.value, st, p1_bounds=p1_bounds)
        return replace(_from_curve(mp, second, curve, label, "LP", source), start_parameters=start)
    if kind == "H":
        if not (math.isfinite(point.frequency) and point.frequency > 0):
            raise ValueError("the Hopf point has no frequency (unconverged); cannot follow it")
        st = _with_events(st, events)
        curve = continue_hopf_curve(problem, u0, point.parameter, second.value, point.frequency, st,
                                    p1_bounds=p1_bounds)
        return replace(_from_curve(mp, second, curve, label, "H", source), start_parameters=start)
    if kind == "SAT":
        return replace(_saturation_curve(mp, second, problem, point, u0, st, label, source), start_parameters=start)
    raise ValueError(f"can follow LP, H and SAT points, not {kind!r}")


def _si_unit(scenario: Scenario) -> str:
    return si_label(scenario.parameter.quantity.dimension)


def scenario_of(result) -> Scenario:
    """The scenario of a result (parsed from the scenario text it carries), or the scenario itself."""
    if isinstance(result, Scenario):
        return result
    return scenario_from_text(result.scenario_text, source=f"<{result.scenario_name} scenario>", base_dir=Path.cwd())


def _settings(scenario: Scenario, lo: float, hi: float, direction: int, max_points) -> ContinuationSettings:
    steps = scenario.steps
    return ContinuationSettings(initial_step=steps.initial, min_step=steps.min, max_step=steps.max,
                                max_points=max_points or scenario.max_points, parameter_min=lo,
                                parameter_max=hi, direction=direction, newton_tol=scenario.newton_tol)


def _with_events(st: ContinuationSettings, events) -> ContinuationSettings:
    return replace(st, events=(*st.events, *events))


def _unknowns(mp: ManeuverProblem, point: SpecialPointRecord) -> np.ndarray:
    if mp.layout is None:
        return np.asarray(point.states, dtype=float).copy()
    return np.concatenate([point.states, np.asarray(point.controls)[mp.layout.free_index]])


def _curve_event(event: Event, N: int) -> Event:
    """A branch's limit event on a curve, whose unknowns are U = [u, p1, …] and parameter p2 (terminal
    there too when the scenario names it in ``stop_at``)."""
    if event.unknown is not None:  # u[i] is U[i]: still tested with the others in one array operation
        return Event(name=event.name, kind=event.kind, value=event.value, stop=event.stop, unknown=event.unknown)
    function = event.function
    return Event(name=event.name, function=lambda U, p2: function(U[:N], U[N]), kind=event.kind,
                 value=event.value, stop=event.stop)


def _saturation_curve(mp, second, problem: TwoParameterProblem, point, u0, st, label, source) -> ManeuverCurve:
    """The curve on which the limit of ``point`` stays active: [F(u, p1, p2); limit(u, p1)] = 0 in
    U = [u, p1] and p2, an ordinary branch (Hopf crossings and other limits recorded on it)."""
    events = {e.name: e for e in mp.events}
    if point.name not in events:
        raise ValueError(f"no limit event named {point.name!r} in the scenario")
    limit = events[point.name]
    N, residual2 = problem.n_unknowns, problem.residual

    def residual(U, p2):  # batched over columns like the scenario's residual
        u, p1 = U[:N], U[N]
        gap = np.asarray(limit.function(u, p1), dtype=float) - limit.value
        return np.concatenate([np.asarray(residual2(u, p1, p2)), gap[None]])

    scales = problem.scale_vector()
    engine = Problem(residual=residual, n_unknowns=N + 1, n_states=problem.n_states, batched=problem.batched,
                     unknown_names=(*problem.unknown_names, problem.parameter_names[0]),
                     parameter_name=second.name, unknown_scales=tuple(scales[:N + 1]),
                     parameter_scale=float(scales[N + 1]), parameter_text=DisplayText(second.unit))
    others = tuple(_curve_event(e, N) for e in mp.events if e.kind == "SAT" and e.name != point.name)
    p1 = mp.scenario.parameter
    others += tuple(bound_events(N, (p1.minimum, p1.maximum), problem.parameter_names[0]))
    st = replace(st, detectors=(HOPF,) if HOPF in st.detectors else (), compute_lyapunov=True,
                 events=(*st.events, *others))
    branch = continue_branch(engine, np.append(u0, point.parameter), second.value, st)
    parameters = np.column_stack([branch.unknowns[:, N], branch.parameter])
    specials = tuple(CurvePoint(sp.kind, sp.name, sp.index + 1, (float(sp.unknowns[N]), sp.parameter),
                                sp.converged, {"omega": sp.frequency} if sp.frequency else {})
                     for sp in branch.special_points)
    M = len(branch)
    return _record(mp, second, label, f"SAT-{point.name}", source, branch.unknowns[:, :N], parameters,
                   branch.eigenvalues, np.full(M, np.nan), np.zeros(M, dtype=bool), branch.special_mask,
                   specials, branch.stop_reason.value, branch.message)


def _from_curve(mp, second, curve, label: str, kind: str, source: str) -> ManeuverCurve:
    points = tuple(CurvePoint(p.kind, p.name, p.index, p.parameters, p.converged, dict(p.coefficients))
                   for p in curve.points)
    return _record(mp, second, label, kind, source, curve.unknowns, curve.parameters, curve.eigenvalues,
                   curve.omega, curve.neutral_saddle, curve.special_mask, points, curve.stop_reason.value,
                   curve.message)


def _record(mp, second, label, kind, source, unknowns, parameters, eigenvalues, omega, neutral, mask,
            points, stop_reason, message) -> ManeuverCurve:
    snames, sunits, cnames, cunits, onames, ounits = names_and_units(mp)
    states, controls, outputs = _columns(mp, second, unknowns, parameters)
    p = mp.scenario.parameter
    return ManeuverCurve(name=label, kind=kind, source=source, parameter_names=(p.name, second.name),
                         parameter_units=(si_label(p.quantity.dimension), second.unit),
                         parameters=np.asarray(parameters, dtype=float), state_names=snames, state_units=sunits,
                         states=states, control_names=cnames, control_units=cunits, controls=controls,
                         output_names=onames, output_units=ounits, outputs=outputs,
                         eigenvalues=np.asarray(eigenvalues), omega=np.asarray(omega, dtype=float),
                         neutral_saddle=np.asarray(neutral, dtype=bool), special_mask=np.asarray(mask, dtype=bool),
                         special_points=points, stop_reason=stop_reason, message=message)


def _columns(mp, second, unknowns: np.ndarray, parameters: np.ndarray):
    """(states, controls, outputs), rows = points, with the second parameter applied."""
    if mp.layout is None:
        n = unknowns.shape[0]
        return unknowns.copy(), np.zeros((n, 0)), np.zeros((n, 0))
    x, controls, density = _airship_inputs(mp, second, unknowns.T, parameters[:, 0], parameters[:, 1])
    density = np.broadcast_to(np.asarray(density, dtype=float), parameters[:, 0].shape)
    out = model_outputs(x, controls, density, mp.layout.vehicle)
    return x.T.copy(), np.asarray(controls).T.copy(), np.asarray(out).T.copy()



# -- the scenario's curves: entries ---------------------------------------------------------------
def find_point(result: ContinuationResult, source: str) -> SpecialPointRecord:
    """The point ``source`` (``main:H1``, ``main:LP2``, ``main:SAT throttle_max``) of ``result``."""
    parsed = parse_source(source)
    if parsed is None:
        raise ValueError(f"not a point reference: {source!r}")
    branch_name, kind, ref = parsed
    if branch_name not in result.branches:
        raise ValueError(f"no branch {branch_name!r} in the result (have {', '.join(result.branches)})")
    points = result.branches[branch_name].special_points
    if kind == "SAT":
        found = [p for p in points if p.kind == "SAT" and p.name == ref]
        if not found:
            raise ValueError(f"branch {branch_name!r} does not reach the limit {ref!r}")
        return found[0]
    found = [p for p in points if p.kind == kind]
    if len(found) < ref:
        raise ValueError(f"branch {branch_name!r} has {len(found)} {kind} point(s), not {ref}")
    return found[ref - 1]


def with_curves(mp: ManeuverProblem, result: ContinuationResult) -> tuple[dict[str, ManeuverCurve], list[str]]:
    """The curves the scenario asks for (``curves:``) and warnings: a point the run did not find or a
    curve that cannot start is a warning, not a failure of the run."""
    scenario = mp.scenario
    curves, warnings = {}, []
    for request in scenario.curves:
        try:
            point = find_point(result, request.source)
            pieces = []
            for direction in ((1, -1) if request.direction == "both" else
                              ((1,) if request.direction == "up" else (-1,))):
                st = _request_settings(scenario, request, direction)
                pieces.append(follow_curve(scenario, point, request.parameter, request.range, name=request.name,
                                           settings=st))
                if stopped_early(pieces[-1]):
                    break      # Ctrl-C or the wall-clock budget: keep what was computed, start nothing new
        except (ValueError, ConvergenceError) as exc:
            warnings.append(f"curve '{request.name}' from {request.source}: {exc}")
            continue
        curves[request.name] = pieces[0] if len(pieces) == 1 else joined(pieces[1], pieces[0])
        if stopped_early(pieces[-1]):
            break
    return curves, warnings


def stopped_early(curve) -> str:
    """``"interrupted"`` (Ctrl-C) or ``"max_wall"`` (the wall-clock budget) where a curve (or either of its
    halves) stopped so, else ``""``: the run is then incomplete and starts nothing new."""
    reasons = {r.strip() for r in str(getattr(curve, "stop_reason", "")).split(",")}
    return next((r for r in ("interrupted", "max_wall") if r in reasons), "")


def _request_settings(scenario: Scenario, request, direction: int) -> ContinuationSettings:
    mp_second = second_parameter(build_problem(scenario), request.parameter)
    lo, hi = sorted(v * mp_second.to_si for v in request.range)
    st = _settings(scenario, lo, hi, direction, request.max_points)
    if request.steps is not None:
        st = replace(st, initial_step=request.steps.initial, min_step=request.steps.min, max_step=request.steps.max)
    return st


def joined(down: ManeuverCurve, up: ManeuverCurve) -> ManeuverCurve:
    """One curve from its two halves from the same start: ``down`` reversed, then ``up`` without the
    shared start point."""
    M = len(down)

    def cat(a, b):
        return np.concatenate([np.asarray(a)[::-1], np.asarray(b)[1:]])

    points = tuple(replace(p, index=M - 1 - p.index) for p in reversed(down.special_points)) + \
        tuple(replace(p, index=p.index + M - 1) for p in up.special_points)
    arrays = {key: cat(getattr(down, key), getattr(up, key))
              for key in ("parameters", "states", "controls", "outputs", "eigenvalues", "omega", "neutral_saddle",
                          "special_mask")}
    return replace(up, **arrays, special_points=points, stop_reason=f"{down.stop_reason}, {up.stop_reason}",
                   message=f"down: {down.message}; up: {up.message}")
