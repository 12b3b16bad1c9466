"""Scenario -> constrained continuation Problem.

For the airship the unknowns are u = [x (8 states), freed controls (k)] and the residual is
F = [f(x, controls, ρ), constrained outputs − targets]; the parameter λ is a control, the density,
the altitude (ρ from ISA) or the target of a constraint. For a generic model u = x and F = f(x, p).
This module knows the physics API and the engine API, and nothing about files or printing.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from airship_cli import model
from airship_cli.continuation import Event, Problem
from airship_cli.continuation.problem import FD_CENTRAL_STEP
from airship_cli.maneuver.constraints import SMOOTH_GAPS, Gap, output_gap
from airship_cli.model import equations as eq
from airship_cli.model import trim_equations as te
from airship_cli.model.atmosphere import density_from_altitude
from airship_cli.model.domain import trim_margin
from airship_cli.model.outputs import outputs as model_outputs
from airship_cli.scenario import AirshipSystem, GenericSystem, Scenario
from airship_cli.scenario.callables import CheckedFunction, ModelFunctionError, failure_text, where_text
from airship_cli.units import DisplayText, si_label

_FLOAT64 = np.dtype(float)


@dataclass(frozen=True)
class ConstraintRow:
    """One constraint equation: a state minus its target, or a smooth output gap."""

    name: str
    target: float
    swept: bool = False             # the target is the continuation parameter λ
    state_index: int | None = None  # constrained state (x[state_index] − target)
    gap: Gap | None = None          # (x, controls, density, vehicle, target) -> residual
    smooth: bool = True             # complex-step safe


@dataclass(frozen=True)
class AirshipLayout:
    """How u and λ map onto the airship's states, controls and density."""

    vehicle: Any
    base_controls: np.ndarray          # (5,) fixed values, zeros where free or swept
    free_index: np.ndarray             # indices into the 5 controls of the freed ones
    parameter_kind: str
    parameter_index: int               # control index when the parameter is a control
    density: float | None              # fixed density, when not swept
    rows: tuple[ConstraintRow, ...]
    n_states: int = 8

    def controls(self, u: np.ndarray, lam: Any) -> np.ndarray:
        """All 5 controls for u of shape (N,) or (N, K) and λ scalar or (K,) (complex allowed)."""
        shape = (self.base_controls.size, *u.shape[1:])
        controls = np.empty(shape, dtype=np.result_type(u, lam, self.base_controls))
        controls[...] = self.base_controls.reshape((-1,) + (1,) * (u.ndim - 1))
        controls[self.free_index] = u[self.n_states:]
        if self.parameter_kind == "control":
            controls[self.parameter_index] = lam
        return controls

    def density_of(self, lam: Any) -> Any:
        if self.parameter_kind == "density":
            return lam
        if self.parameter_kind == "altitude":
            return density_from_altitude(lam)
        return self.density

    def split(self, u: np.ndarray, lam: Any) -> tuple[np.ndarray, np.ndarray, Any]:
        return u[: self.n_states], self.controls(u, lam), self.density_of(lam)

    @property
    def complex_step_safe(self) -> bool:
        return self.parameter_kind != "altitude" and all(row.smooth for row in self.rows)


@dataclass(frozen=True)
class ManeuverProblem:
    """The engine's Problem plus what is needed to read its unknowns back."""

    problem: Problem
    scenario: Scenario
    layout: AirshipLayout | None
    events: tuple[Event, ...]


def build_problem(scenario: Scenario) -> ManeuverProblem:
    """Build the constrained (airship) or plain (generic) continuation problem of a scenario."""
    if isinstance(scenario.system, GenericSystem):
        return _generic_problem(scenario)
    return _airship_problem(scenario)


# ---------------------------------------------------------------------------------------------


def _generic_problem(scenario: Scenario) -> ManeuverProblem:
    system: GenericSystem = scenario.system
    params = dict(system.parameters)
    pname = scenario.parameter.name
    function = system.function
    if isinstance(function, CheckedFunction):
        residual = function.residual(params, pname)   # the checks and the float64 result, in one frame
    else:
        def residual(u: np.ndarray, lam: Any) -> np.ndarray:
            return np.asarray(function(u, {**params, pname: lam}), dtype=float)

    names = system.state_names
    jacobian = None if system.jacobian is None else _generic_jacobian(system, params, pname, residual)
    problem = Problem(residual=residual, n_unknowns=len(names), n_states=len(names), jacobian=jacobian,
                      batched=system.batched, unknown_names=tuple(names), parameter_name=pname)
    events = tuple(_limit_events_generic(scenario))
    return ManeuverProblem(problem=problem, scenario=scenario, layout=None, events=events)


def _generic_jacobian(system: GenericSystem, params: dict, pname: str, residual):
    """[∂f/∂x | ∂f/∂λ] from the user's ``model.jacobian``: taken as is when it returns (n, n + 1); for
    (n, n) the λ column is a central difference of f (the engine's step, both sides in one batched call)."""
    n = len(system.state_names)
    user, reference = system.jacobian, system.jacobian_ref

    def jacobian(u: np.ndarray, lam: float) -> np.ndarray:
        local = {**params, pname: lam}
        try:
            J = user(u, local)
            if type(J) is not np.ndarray or J.dtype is not _FLOAT64:
                J = np.asarray(J, dtype=float)
        except KeyboardInterrupt:
            raise
        except BaseException as exc:  # user code: the model's failure, named
            raise ModelFunctionError(f"model.jacobian '{reference}' raised {failure_text(exc)} "
                                     f"(at {where_text(u, local)})") from exc
        if J.shape == (n, n + 1):
            return J
        if J.shape != (n, n):
            raise ModelFunctionError(f"model.jacobian '{reference}' returned shape {J.shape}, expected ({n}, {n})"
                                     f" or ({n}, {n + 1}) (at {where_text(u, local)})")
        h = FD_CENTRAL_STEP * (abs(lam) + 1.0)
        up, down = lam + h, lam - h
        if system.batched:
            both = residual(np.column_stack([u, u]), np.array([up, down]))
            column = (both[:, 0] - both[:, 1]) / (up - down)
        else:
            column = (residual(u, up) - residual(u, down)) / (up - down)
        return np.column_stack([J, column])

    return jacobian


def _limit_events_generic(scenario: Scenario):
    names = scenario.system.state_names
    for limit in scenario.limits:
        index = names.index(limit.quantity.name)
        yield from _bound_events(limit, None, scenario.stop_at, unknown=index)


def _bound_events(limit, value_of, stop_at=(), unknown: int | None = None):
    """Saturation events at the finite bounds of a limit (terminal when named in ``stop_at``): of
    ``value_of(u, lam)``, or of the unknown ``u[unknown]`` (tested with the others in one array operation)."""
    for suffix, bound in (("min", limit.lower), ("max", limit.upper)):
        if np.isfinite(bound):
            name = f"{limit.quantity.name}_{suffix}"
            yield Event(name=name, function=value_of, kind="SAT", value=float(bound), stop=name in stop_at,
                        unknown=unknown)


# ---------------------------------------------------------------------------------------------


def _constraint_row(name: str, target: float, swept: bool) -> ConstraintRow:
    if name in model.STATE_NAMES:
        return ConstraintRow(name, target, swept, state_index=model.STATE_NAMES.index(name))
    if name in SMOOTH_GAPS:
        return ConstraintRow(name, target, swept, gap=SMOOTH_GAPS[name])
    return ConstraintRow(name, target, swept, gap=output_gap(model.OUTPUT_NAMES.index(name)), smooth=False)


def _airship_layout(scenario: Scenario) -> AirshipLayout:
    system: AirshipSystem = scenario.system
    controls = list(model.CONTROL_NAMES)
    base = np.zeros(len(controls))
    for name, value in system.fixed_controls.items():
        base[controls.index(name)] = value
    rows = [_constraint_row(c.quantity.name, c.value, False) for c in scenario.constraints]
    parameter = scenario.parameter
    if parameter.kind == "constraint":
        rows.append(_constraint_row(parameter.name, parameter.start, True))
    return AirshipLayout(
        vehicle=system.vehicle, base_controls=base,
        free_index=np.array([controls.index(n) for n in scenario.free], dtype=int),
        parameter_kind=parameter.kind,
        parameter_index=controls.index(parameter.name) if parameter.kind == "control" else -1,
        density=system.density, rows=tuple(rows),
    )


@dataclass(frozen=True)
class SecondSlot:
    """Where a curve's second parameter μ enters F(u, λ, μ) (issue 15): ``kind`` "control" (``index``
    into the 5 controls, a fixed one), "density", "altitude" or "constraint" (``index`` of the row)."""

    kind: str
    index: int = -1


def two_parameter_residual(layout: AirshipLayout, second: SecondSlot):
    """F(u, λ, μ): :func:`_airship_residual` with the second parameter μ in ``second``."""
    return _airship_residual(layout, second)


# the constraint rows the compiled trim equations know (model.equations.constraint_gap)
_ROW_KINDS = {"gamma": te.ROW_GAMMA, "mu": te.ROW_MU, "turn_rate": te.ROW_TURN_RATE,
              "turn_radius": te.ROW_TURN_RADIUS, "thrust": te.ROW_THRUST, "power": te.ROW_POWER}


@dataclass(frozen=True)
class TrimSpec:
    """Where the packed column [u, λ (, μ)] enters the compiled trim equations (``eq.trim_*``)."""

    pv: np.ndarray
    base: np.ndarray    # (14 + rows,) model inputs and row targets that no unknown or parameter sets
    slots: np.ndarray   # (M,) model input (< 14) or 14 + row of each packed entry
    rows: np.ndarray    # (2, rows) kind (eq.ROW_*) and constrained state of each row


def _parameter_slot(layout: AirshipLayout, kind: str, index: int) -> int | None:
    if kind == "control":
        return eq.N_STATES + index
    if kind == "density":
        return eq.N_INPUTS - 1
    if kind == "constraint":
        return eq.N_INPUTS + index
    return None  # the altitude: ρ(h) is not part of the compiled trim equations


def trim_spec(layout: AirshipLayout, second: SecondSlot | None = None) -> TrimSpec | None:
    """The compiled form of the layout's residual, or None when a row is a non-smooth output, or a
    parameter the altitude (those run :func:`_numpy_residual`)."""
    if any(row.state_index is None and row.name not in _ROW_KINDS for row in layout.rows):
        return None
    swept = [i for i, row in enumerate(layout.rows) if row.swept]
    first = _parameter_slot(layout, layout.parameter_kind, swept[0] if swept else layout.parameter_index)
    slots = [*range(eq.N_STATES), *(eq.N_STATES + layout.free_index), first]
    if second is not None:
        slots.append(_parameter_slot(layout, second.kind, second.index))
    if None in slots:
        return None
    rows = np.array([[te.ROW_STATE if row.state_index is not None else _ROW_KINDS[row.name] for row in layout.rows],
                     [row.state_index or 0 for row in layout.rows]], dtype=np.int64).reshape(2, -1)
    base = np.zeros(eq.N_INPUTS + len(layout.rows))
    base[eq.N_STATES:eq.N_STATES + eq.N_CONTROLS] = layout.base_controls
    base[eq.N_INPUTS - 1] = layout.density if layout.density is not None else 0.0
    base[eq.N_INPUTS:] = [row.target for row in layout.rows]
    return TrimSpec(eq.pack(layout.vehicle.params), base, np.array(slots, dtype=np.int64), rows)


def _airship_residual(layout: AirshipLayout, second: SecondSlot | None = None):
    """F(u, λ) = [f(x, controls, ρ), constraint gaps] (with ``second``, F(u, λ, μ)) of one point or of
    columns, real or complex: the compiled trim equations where the layout has a :func:`trim_spec`."""
    spec = trim_spec(layout, second)
    return _numpy_residual(layout, second) if spec is None else _compiled_residual(spec, second is not None)


def _compiled_residual(spec: TrimSpec, two: bool):
    """The residual by one call of ``te.trim_point`` (one real point) or ``te.trim_columns``."""
    pv, base, slots, rows = spec.pv, spec.base, spec.slots, spec.rows
    point, columns = te.trim_point, te.trim_columns
    M = slots.size
    N = M - 1 - two
    float_ = np.dtype(float)

    def residual(u: np.ndarray, lam: Any, mu: Any = 0.0) -> np.ndarray:
        if u.ndim == 1 and u.dtype == float_ and isinstance(lam, float) and isinstance(mu, float):
            try:
                return point(pv, base, slots, rows, u, lam, mu)
            except ZeroDivisionError:   # out of the model's domain (V = 0, cos θ = 0, ...): a failed trial
                return np.full(N, np.nan)
        trailing = u.shape[1:]
        u2 = u.reshape(N, -1)
        dtype = float_ if np.result_type(u, lam, mu, float) == float_ else np.dtype(complex)
        P = np.empty((M, u2.shape[1]), dtype=dtype)
        P[:N] = u2
        P[N] = np.reshape(lam, -1)
        if two:
            P[N + 1] = np.reshape(mu, -1)
        out = np.empty((N, u2.shape[1]), dtype=dtype)
        try:
            columns(pv, base, slots, rows, P, out)
        except ZeroDivisionError:
            _columns_in_domain(lambda Pj, oj: columns(pv, base, slots, rows, Pj, oj), P, out)
        return out.reshape((N,) + trailing)

    return residual


def _compiled_jacobian(spec: TrimSpec):
    """[∂F/∂u | ∂F/∂λ] at one point by ``te.trim_jacobian`` (complex step inside the kernel)."""
    pv, base, slots, rows = spec.pv, spec.base, spec.slots, spec.rows
    jac = te.trim_jacobian
    M = slots.size

    def jacobian(u: np.ndarray, lam: float) -> np.ndarray:
        try:
            return jac(pv, base, slots, rows, np.asarray(u, dtype=float), float(lam), 0.0, M)
        except ZeroDivisionError:   # out of the model's domain: NaN, which the engine takes as a failed trial
            return np.full((M - 1, M), np.nan)

    return jacobian


def _columns_in_domain(kernel, P: np.ndarray, out: np.ndarray) -> None:
    """``kernel(P, out)`` column by column where a column of ``P`` left the model's domain (a
    division by zero in the compiled kernel): NaN in the columns that did, the values in the others."""
    for j in range(P.shape[1]):
        column = np.empty((out.shape[0], 1), dtype=out.dtype)
        try:
            kernel(np.ascontiguousarray(P[:, j:j + 1]), column)
            out[:, j] = column[:, 0]
        except ZeroDivisionError:
            out[:, j] = np.nan


def _numpy_residual(layout: AirshipLayout, second: SecondSlot | None = None):
    """:func:`_airship_residual` assembled with numpy: the dynamics by one call of the compiled model on
    all columns, the constraint rows by their numpy gaps (any row, and the altitude as a parameter)."""
    vehicle = layout.vehicle
    rows = layout.rows
    pv = eq.pack(vehicle.params)
    n = layout.n_states
    free_rows = n + layout.free_index
    parameter_row = n + layout.parameter_index if layout.parameter_kind == "control" else None
    base = layout.base_controls[:, None]
    kind2 = second.kind if second is not None else ""
    second_row = n + second.index if kind2 == "control" else None
    target_row = second.index if kind2 == "constraint" else -1

    def residual(u: np.ndarray, lam: Any, mu: Any = 0.0) -> np.ndarray:
        trailing = u.shape[1:]
        u2 = u.reshape(u.shape[0], -1)
        k = u2.shape[1]
        X = np.empty((eq.N_INPUTS, k), dtype=np.result_type(u, lam, mu, float))
        X[:n] = u2[:n]
        X[n:n + eq.N_CONTROLS] = base
        X[free_rows] = u2[n:]
        if parameter_row is not None:
            X[parameter_row] = lam
        X[-1] = layout.density_of(lam)
        if second_row is not None:
            X[second_row] = mu
        elif kind2 in ("density", "altitude"):
            X[-1] = mu if kind2 == "density" else density_from_altitude(mu)
        out = np.empty((n + len(rows), k), dtype=X.dtype)
        try:
            eq.derivative_columns(pv, X, out[:n])
        except ZeroDivisionError:   # out of the model's domain: NaN in those columns (failed trials)
            _columns_in_domain(lambda Xj, oj: eq.derivative_columns(pv, Xj, oj), X, out[:n])
        x, controls, density = X[:n], X[n:n + eq.N_CONTROLS], X[-1]
        for i, row in enumerate(rows):
            target = lam if row.swept else (mu if i == target_row else row.target)
            if row.state_index is not None:
                out[n + i] = x[row.state_index] - target
            else:
                out[n + i] = row.gap(x, controls, density, vehicle, target)
        return out.reshape((n + len(rows),) + trailing)

    return residual


COMPLEX_STEP = 1e-30


def complex_step_jacobian(residual):
    """[∂F/∂u | ∂F/∂λ] exact to rounding, by one batched call of a complex-step safe residual."""

    def jacobian(u: np.ndarray, lam: float) -> np.ndarray:
        n = u.size + 1
        X = np.append(u, lam).astype(complex)
        Z = np.repeat(X[:, None], n, axis=1)
        Z[np.arange(n), np.arange(n)] += 1j * COMPLEX_STEP
        return residual(Z[:-1], Z[-1]).imag / COMPLEX_STEP

    return jacobian


def _airship_problem(scenario: Scenario) -> ManeuverProblem:
    layout = _airship_layout(scenario)
    names = tuple(model.STATE_NAMES) + tuple(scenario.free)
    spec = trim_spec(layout)
    if spec is None:
        residual = _numpy_residual(layout)
        jacobian = complex_step_jacobian(residual) if layout.complex_step_safe else None
    else:
        residual, jacobian = _compiled_residual(spec, False), _compiled_jacobian(spec)
    problem = Problem(residual=residual, n_unknowns=len(names), n_states=layout.n_states, jacobian=jacobian,
                      batched=True, unknown_names=names, parameter_name=scenario.parameter.name,
                      parameter_text=DisplayText(si_label(scenario.parameter.quantity.dimension)))
    events = tuple(_limit_events_airship(scenario, layout))
    return ManeuverProblem(problem=problem, scenario=scenario, layout=layout, events=events)


DOMAIN_EVENT = "model_domain"


def domain_event() -> Event:
    """The terminal event at the edge of the model's domain (model/domain.trim_margin: V = 0.5 m/s or an angle
    at 90°): a branch ends there, and does not go on through roots that are no flight (V ≈ 0)."""
    return Event(name=DOMAIN_EVENT, function=lambda u, lam: trim_margin(u), kind="DOMAIN", stop=True)


def _limit_events_airship(scenario: Scenario, layout: AirshipLayout):
    """Saturation events for limits on freed controls, states and outputs (not fixed controls), and the
    terminal event at the edge of the model's domain (last: the saturations keep their order)."""
    states, outputs_ = model.STATE_NAMES, model.OUTPUT_NAMES
    for limit in scenario.limits:
        name = limit.quantity.name
        if name in states:
            yield from _bound_events(limit, None, scenario.stop_at, unknown=states.index(name))
        elif name in scenario.free:
            index = layout.n_states + scenario.free.index(name)
            yield from _bound_events(limit, None, scenario.stop_at, unknown=index)
        elif name in outputs_ and name in _EVENT_OUTPUTS:
            index = outputs_.index(name)

            def value(u, lam, i=index):
                x, c, rho = layout.split(u, lam)
                return float(model_outputs(x, c, rho, layout.vehicle)[i])

            yield from _bound_events(limit, value, scenario.stop_at)
    yield domain_event()


# outputs whose limits make saturation events (smooth along a branch)
_EVENT_OUTPUTS = ("gamma", "mu", "thrust", "power", "altitude", "turn_rate")
