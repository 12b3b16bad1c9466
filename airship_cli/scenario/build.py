"""From a parsed scenario file to a validated :class:`Scenario` (names resolved, SI units)."""

from __future__ import annotations

import math
from pathlib import Path

from airship_cli.errors import ScenarioError, VehicleError
from airship_cli.model import load_vehicle
from airship_cli.model.atmosphere import density_from_altitude
from airship_cli.model.domain import MIN_AIRSPEED, TRIM_ANGLE_LIMIT, trim_value_in_domain
from airship_cli.model.names import N_CONTROLS
from airship_cli.resources import shipped_vehicles, vehicles_dir
from airship_cli.scenario.callables import CheckedFunction, load_callable
from airship_cli.scenario.curves import curve_requests
from airship_cli.scenario.cycles import cycle_requests
from airship_cli.scenario.domains import check_altitudes, check_control_domain, check_densities
from airship_cli.scenario.model_checks import check_jacobian_output, check_model_output, not_imported, source_files
from airship_cli.scenario.names import AirshipNames, airship_names
from airship_cli.scenario.scenario import (
    AirshipSystem,
    Constraint,
    GenericSystem,
    Limit,
    Parameter,
    Quantity,
    Scenario,
    Steps,
)
from airship_cli.scenario.schema import PROBES_WITH_CURVES, ScenarioSpec
from airship_cli.units import UNITS, allowed_keys, split_key
from airship_cli.yamlio import KeyPath, YamlDocument, dotted, load_yaml, parse_yaml, validate_document

DEFAULT_VEHICLE = "stratospheric_gertler"
MAX_FREE = N_CONTROLS - 1  # the paper's rule: at most m - 1 of the m controls (the model's table)


class _Checker:
    """Raises ScenarioError at a key path of the document."""

    def __init__(self, doc: YamlDocument) -> None:
        self.doc = doc

    def fail(self, path: KeyPath, message: str) -> ScenarioError:
        return ScenarioError(message, source=self.doc.source, key=dotted(path) or None,
                             line=self.doc.line_of(path))

    def quantity(self, path: KeyPath, key: str, known: dict[str, str], what: str) -> Quantity:
        parsed = split_key(key, known)
        if parsed is None:
            name = key.rpartition("_")[0] if key not in known else key
            if name in known:
                spell = ", ".join(allowed_keys(name, known[name]))
                raise self.fail(path, f"'{key}' has no valid unit; write one of: {spell}")
            choices = ", ".join(k for n, d in sorted(known.items()) for k in allowed_keys(n, d)[:1])
            raise self.fail(path, f"unknown {what} '{key}'; expected one of: {choices}")
        name, unit = parsed
        return Quantity(name, known[name], unit)


def load_scenario(path: str | Path) -> Scenario:
    """Read, parse and validate a scenario file."""
    doc = load_yaml(path, ScenarioError)
    return scenario_from_document(doc)


def scenario_from_text(text: str, source: str = "<scenario>", base_dir: Path | None = None,
                       vehicle=None) -> Scenario:
    """Validate scenario YAML text (``base_dir`` resolves relative paths inside it).

    ``vehicle`` (a :class:`~airship_cli.model.Vehicle`) replaces the file's ``vehicle`` for an airship
    scenario: its ``condition.vehicle`` overrides and its default limits then come from that vehicle."""
    return scenario_from_document(parse_yaml(text, source, ScenarioError), base_dir, vehicle)


def scenario_from_document(doc: YamlDocument, base_dir: Path | None = None, vehicle=None) -> Scenario:
    _refuse_other_kinds(doc)
    spec = validate_document(ScenarioSpec, doc, ScenarioError)
    base = base_dir if base_dir is not None else Path(doc.source).resolve().parent
    check = _Checker(doc)
    if spec.model is not None:
        if spec.vehicle is not None:
            raise check.fail(("vehicle",), "give either 'vehicle' (the airship) or 'model' (a generic ODE), not both")
        return _generic_scenario(spec, doc, check, base)
    return _airship_scenario(spec, doc, check, base, vehicle)


def _refuse_other_kinds(doc: YamlDocument) -> None:
    """A simulation or sweep file given where a continuation scenario is expected: say which it is."""
    data = doc.data if isinstance(doc.data, dict) else {}
    if data.get("kind") == "simulation":
        raise ScenarioError("this is a simulation file (kind: simulation), not a continuation scenario; "
                            "fly it with 'airship simulate'", source=doc.source, key="kind",
                            line=doc.line_of(("kind",)))
    if "base" in data and "vary" in data:
        raise ScenarioError("this is a sweep file (base + vary), not a continuation scenario; run it with "
                            "'airship batch'", source=doc.source, key="vary", line=doc.line_of(("vary",)))


# ---------------------------------------------------------------------------------------------
# shared pieces


def _steps(spec: ScenarioSpec, span: float, check: _Checker) -> Steps:
    """Pseudo-arclength steps, measured in the raw SI space of [unknowns, parameter]."""
    step = spec.continuation.step
    if step is None:
        largest = 0.2 + 0.02 * span
        return Steps(initial=0.1 * largest, min=1e-6 * largest, max=largest)
    if not step.min <= step.initial <= step.max:
        raise check.fail(("continuation", "step"), "expected min <= initial <= max")
    return Steps(step.initial, step.min, step.max)


def _parameter(spec: ScenarioSpec, quantity: Quantity, kind: str, check: _Checker) -> Parameter:
    cont = spec.continuation
    factor = quantity.unit.to_si
    low, high = sorted(cont.range)
    if not low < high:
        raise check.fail(("continuation", "range"), "expected two different bounds [min, max]")
    if not low <= cont.start <= high:
        raise check.fail(("continuation", "start"),
                         f"start {cont.start:g}{_label(quantity)} lies outside the range "
                         f"[{low:g}, {high:g}]{_label(quantity)}")
    return Parameter(quantity, kind, cont.start * factor, low * factor, high * factor)


def _label(quantity: Quantity) -> str:
    """The unit people wrote a quantity in, as it follows a number (" deg"; nothing when dimensionless)."""
    return "" if quantity.unit.label == "-" else f" {quantity.unit.label}"


def _check_stop_at(scenario: Scenario, check: _Checker) -> Scenario:
    known = scenario.limit_event_names()
    for index, name in enumerate(scenario.stop_at):
        if name not in known:
            raise check.fail(("continuation", "stop_at", index),
                             f"unknown limit event '{name}'; expected one of: {', '.join(known) or '(no limits)'}")
    return scenario


def _common(spec: ScenarioSpec, doc: YamlDocument, parameter: Parameter, check: _Checker,
            base: Path | None = None) -> dict:
    span = parameter.maximum - parameter.minimum
    return dict(
        name=spec.name, description=spec.description, source=doc.source, text=doc.text,
        parameter=parameter, direction=spec.continuation.direction,
        steps=_steps(spec, span, check),
        max_points=spec.continuation.max_points, newton_tol=spec.continuation.newton_tol,
        detect=tuple(dict.fromkeys(spec.continuation.detect)), stop_at=tuple(spec.continuation.stop_at),
        switch_branches=spec.continuation.switch_branches, max_wall_s=spec.continuation.max_wall_s,
        min_damping_ratio=spec.design.min_damping_ratio,
        min_decay_rate=float("nan") if spec.design.min_decay_rate_per_s is None
        else spec.design.min_decay_rate_per_s,
        curves=curve_requests(spec, parameter, check, airship_names()),
        cycles=cycle_requests(spec, parameter, check, base or Path(doc.source).resolve().parent),
        probes=_probe_count(spec),
    )


def _probe_count(spec: ScenarioSpec) -> int:
    """Probe branches per plane of curves: ``envelope.probes``, default 4 when the file asks for curves."""
    if not spec.curves:
        return 0
    return PROBES_WITH_CURVES if spec.envelope is None else spec.envelope.probes


def _once(seen: dict[str, str], quantity: Quantity, path: KeyPath, what: str, check: _Checker) -> None:
    """Refuse a quantity given twice in one mapping, in two units (``tilt_deg`` and ``tilt_rad``)."""
    key = path[-1]
    if quantity.name in seen:
        raise check.fail(path, f"'{quantity.name}' is {what} twice: as '{seen[quantity.name]}' and as "
                         f"'{key}'; keep one of them")
    seen[quantity.name] = str(key)


def _limits(spec: ScenarioSpec, known: dict[str, str], check: _Checker,
            defaults: dict[str, tuple[float, float]] | None = None,
            default_units: dict[str, str] | None = None) -> tuple[Limit, ...]:
    merged: dict[str, Limit] = {}
    for name, (low, high) in (defaults or {}).items():
        if name in known:
            unit = UNITS[(default_units or {}).get(name, "")]
            merged[name] = Limit(Quantity(name, known[name], unit), low, high)
    given: dict[str, str] = {}  # overriding a vehicle default is fine; limiting twice in the file is not
    for key, (low, high) in spec.limits.items():
        path = ("limits", key)
        quantity = check.quantity(path, key, known, "quantity")
        _once(given, quantity, path, "limited", check)
        lower = -math.inf if low is None else low * quantity.unit.to_si
        upper = math.inf if high is None else high * quantity.unit.to_si
        if not lower <= upper:
            raise check.fail(path, "expected [lower, upper] with lower <= upper")
        merged[quantity.name] = Limit(quantity, lower, upper)
    return tuple(merged.values())


# ---------------------------------------------------------------------------------------------
# generic ODE models


def _generic_scenario(spec: ScenarioSpec, doc: YamlDocument, check: _Checker, base: Path) -> Scenario:
    model = spec.model
    try:
        function = load_callable(model.function, base)
    except ValueError as exc:
        raise check.fail(("model", "function"), str(exc)) from None
    try:
        jacobian = load_callable(model.jacobian, base) if model.jacobian is not None else None
    except ValueError as exc:
        raise check.fail(("model", "jacobian"), str(exc)) from None
    for key in ("constraints", "free"):
        if getattr(spec, key):
            raise check.fail((key,), "constraints and freed controls apply to the airship only")
    if spec.condition.controls or spec.condition.vehicle or spec.condition.density_kgpm3 is not None:
        raise check.fail(("condition",), "a flight condition applies to the airship only")
    params = {name: "dimensionless" for name in model.parameters}
    states = {name: "dimensionless" for name in model.states}
    pname = spec.continuation.parameter
    if pname not in params:
        raise check.fail(("continuation", "parameter"),
                         f"unknown parameter '{pname}'; expected one of: {', '.join(params) or '(none)'}"
                         " (declare it under model.parameters)")
    parameter = _parameter(spec, Quantity(pname, "dimensionless", UNITS[""]), "model", check)
    start_states = {}
    if spec.start is not None:
        if spec.start.controls:
            raise check.fail(("start", "controls"), "a generic model has no controls")
        for key, value in spec.start.states.items():
            if key not in states:
                raise check.fail(("start", "states", key),
                                 f"unknown state '{key}'; expected one of: {', '.join(model.states)}")
            start_states[key] = value
    system = GenericSystem(function=CheckedFunction(function or not_imported, model.function),
                           function_ref=model.function,
                           state_names=tuple(model.states), parameters=dict(model.parameters),
                           batched=model.batched, jacobian=jacobian, jacobian_ref=model.jacobian,
                           input_files=tuple(dict.fromkeys(source_files(function) + source_files(jacobian))))
    scenario = _check_stop_at(Scenario(system=system, limits=_limits(spec, states, check),
                                       start_states=start_states, **_common(spec, doc, parameter, check, base)), check)
    if function is not None:  # None: loaded without importing code (airship validate --no-code)
        check_model_output(function, model.function, tuple(model.states), start_states,
                            {**model.parameters, pname: spec.continuation.start}, check)
    if jacobian is not None:
        check_jacobian_output(jacobian, model.jacobian, tuple(model.states), start_states,
                               {**model.parameters, pname: spec.continuation.start}, check)
    return scenario


# ---------------------------------------------------------------------------------------------
# the airship


def _resolve_vehicle(spec: ScenarioSpec, check: _Checker, base: Path, given=None):
    if given is not None:
        source = str(getattr(given, "source", ""))
        return _with_overrides(given, spec, check), source if Path(source).is_file() else None
    ref = spec.vehicle or DEFAULT_VEHICLE
    looks_like_path = ref.endswith((".yaml", ".yml")) or "/" in ref
    if looks_like_path:
        path = Path(ref) if Path(ref).is_absolute() else base / ref
        if not path.is_file():
            raise check.fail(("vehicle",), f"vehicle file not found: {path}")
        target = str(path)
    elif ref in shipped_vehicles():
        target = str(vehicles_dir() / f"{ref}.yaml")
    else:
        raise check.fail(("vehicle",), f"unknown vehicle '{ref}'; expected a path to a vehicle file or "
                         f"one of: {', '.join(shipped_vehicles())}")
    try:
        vehicle = load_vehicle(target)
    except VehicleError as exc:  # the vehicle file's own place, and the scenario key that names it
        raise check.fail(("vehicle",), f"the vehicle file is invalid: {exc.describe()}") from None
    return _with_overrides(vehicle, spec, check), target


def _with_overrides(vehicle, spec: ScenarioSpec, check: _Checker):
    overrides = spec.condition.vehicle
    if overrides:
        try:
            vehicle = vehicle.with_values(dict(overrides))
        except VehicleError as exc:
            key = ("condition", "vehicle", exc.key) if exc.key in overrides else ("condition", "vehicle")
            raise check.fail(key, exc.message) from None
    return vehicle


def _airship_parameter(spec: ScenarioSpec, names: AirshipNames, check: _Checker) -> Parameter:
    path = ("continuation", "parameter")
    key = spec.continuation.parameter
    sweepable = {**names.controls, "density": "density", "altitude": "length"}
    constrained = {**names.states, **names.outputs}
    parsed = split_key(key, sweepable)
    if parsed is not None:
        name, unit = parsed
        kind = "control" if name in names.controls else name
        if kind == "altitude":
            check_altitudes(("continuation", "range"), key, tuple(spec.continuation.range), unit.to_si, check)
        parameter = _parameter(spec, Quantity(name, sweepable[name], unit), kind, check)
        _check_parameter_domain(spec, parameter, check)
        return parameter
    parsed = split_key(key, constrained)
    if parsed is not None:
        name, unit = parsed
        return _parameter(spec, Quantity(name, constrained[name], unit), "constraint", check)
    check.quantity(path, key, {**sweepable, **constrained}, "continuation parameter")
    raise AssertionError("unreachable")  # pragma: no cover


def _airship_constraints(spec: ScenarioSpec, names: AirshipNames, parameter: Parameter,
                         check: _Checker) -> tuple[Constraint, ...]:
    known = {**names.states, **names.outputs}
    out: dict[str, Constraint] = {}
    keys: dict[str, str] = {}
    for key, value in spec.constraints.items():
        path = ("constraints", key)
        quantity = check.quantity(path, key, known, "constrained quantity")
        if parameter.kind == "constraint" and quantity.name == parameter.name:
            raise check.fail(path, f"'{quantity.name}' is constrained twice: as '{key}' and as the "
                             f"continuation parameter '{parameter.quantity.key}'")
        _once(keys, quantity, path, "constrained", check)
        _check_in_domain(path, quantity, value, check)
        out[quantity.name] = Constraint(quantity, value * quantity.unit.to_si)
    return tuple(out.values())


def _check_in_domain(path: KeyPath, quantity: Quantity, value: float, check: _Checker) -> None:
    """A held value outside the model's domain (model/domain.py) has no trim: refuse it here, not after a
    failed start search."""
    if trim_value_in_domain(quantity.name, value * quantity.unit.to_si):
        return
    if quantity.name == "V":
        bound = f"V ≥ {quantity.to_user(MIN_AIRSPEED):g} {quantity.unit.label}"
    else:
        bound = f"|{quantity.name}| < {quantity.to_user(TRIM_ANGLE_LIMIT):g} {quantity.unit.label}"
    raise check.fail(path, f"{value:g} is outside the model's domain: a trim has {bound} "
                     f"(model/domain.py); no trim holds this value")


def _airship_free(spec: ScenarioSpec, names: AirshipNames, parameter: Parameter, n_constraints: int,
                  fixed: dict[str, float], check: _Checker) -> tuple[str, ...]:
    free: list[str] = []
    for index, name in enumerate(spec.free):
        path = ("free", index)
        if name not in names.controls:
            raise check.fail(path, f"unknown control '{name}'; expected one of: {', '.join(names.controls)}")
        if name in free:
            raise check.fail(path, f"control '{name}' is freed twice")
        if parameter.kind == "control" and name == parameter.name:
            raise check.fail(path, f"'{name}' is the continuation parameter and cannot also be freed")
        if name in fixed:
            raise check.fail(path, f"'{name}' is fixed under condition.controls and cannot also be freed")
        free.append(name)
    if len(free) > MAX_FREE:
        raise check.fail(("free",), f"at most {MAX_FREE} controls can be freed (m - 1 of the "
                         f"{len(names.controls)} controls), got {len(free)}")
    if len(free) != n_constraints:
        raise check.fail(("free",), f"as many controls must be freed as there are constraints: "
                         f"{n_constraints} constraint(s) but {len(free)} freed control(s)")
    return tuple(free)


def _airship_fixed(spec: ScenarioSpec, names: AirshipNames, parameter: Parameter,
                   check: _Checker) -> dict[str, float]:
    fixed: dict[str, float] = {}
    keys: dict[str, str] = {}
    for key, value in spec.condition.controls.items():
        path = ("condition", "controls", key)
        quantity = check.quantity(path, key, names.controls, "control")
        if parameter.kind == "control" and quantity.name == parameter.name:
            raise check.fail(path, f"'{quantity.name}' is the continuation parameter and cannot be fixed")
        _once(keys, quantity, path, "fixed", check)
        check_control_domain(path, key, quantity.name, (value,), quantity.unit.to_si, quantity.unit.label, check)
        fixed[quantity.name] = value * quantity.unit.to_si
    return fixed


def _check_parameter_domain(spec: ScenarioSpec, parameter: Parameter, check: _Checker) -> None:
    """A swept control's or density's range inside the model's domain (``continuation.range``)."""
    q, values = parameter.quantity, tuple(spec.continuation.range)
    if parameter.kind == "control":
        check_control_domain(("continuation", "range"), q.key, q.name, values, q.unit.to_si, q.unit.label, check)
    elif parameter.kind == "density":
        check_densities(("continuation", "range"), q.key, values, q.unit.to_si, q.unit.label, check)


def _airship_density(spec: ScenarioSpec, parameter: Parameter, check: _Checker) -> float | None:
    cond = spec.condition
    given = {k: v for k, v in (("density_kgpm3", cond.density_kgpm3), ("altitude_m", cond.altitude_m),
                               ("altitude_km", cond.altitude_km)) if v is not None}
    if parameter.kind in ("density", "altitude"):
        if given:
            key = next(iter(given))
            raise check.fail(("condition", key), f"the density is swept ({parameter.quantity.key}); "
                             "do not also fix it here")
        return None
    if len(given) != 1:
        raise check.fail(("condition",), "give exactly one of density_kgpm3, altitude_m, altitude_km")
    key, value = next(iter(given.items()))
    if key == "density_kgpm3":
        check_densities(("condition", key), key, (value,), 1.0, UNITS["kgpm3"].label, check)
        return float(value)
    factor = 1000.0 if key == "altitude_km" else 1.0
    check_altitudes(("condition", key), key, (value,), factor, check)
    return float(density_from_altitude(value * factor))


def _airship_start(spec: ScenarioSpec, names: AirshipNames, free: tuple[str, ...], check: _Checker,
                   parameter: Parameter) -> tuple[dict[str, float], dict[str, float]]:
    states: dict[str, float] = {}
    controls: dict[str, float] = {}
    if spec.start is None:
        return states, controls
    seen: dict[str, str] = {}
    for key, value in spec.start.states.items():
        path = ("start", "states", key)
        quantity = check.quantity(path, key, names.states, "state")
        _once(seen, quantity, path, "given a start value", check)
        states[quantity.name] = value * quantity.unit.to_si
    seen = {}
    for key, value in spec.start.controls.items():
        path = ("start", "controls", key)
        quantity = check.quantity(path, key, names.controls, "control")
        _once(seen, quantity, path, "given a start value", check)
        if parameter.kind == "control" and quantity.name == parameter.name:
            raise check.fail(path, f"'{quantity.name}' is the continuation parameter: its start value is "
                             f"continuation.start ({parameter.quantity.to_user(parameter.start):g}"
                             f"{_label(parameter.quantity)}); a start guess is for freed controls "
                             f"({', '.join(free) or 'none'})")
        if quantity.name not in free:
            raise check.fail(path, f"'{quantity.name}' is not freed; a start guess is for freed controls "
                             f"({', '.join(free) or 'none'})")
        check_control_domain(path, key, quantity.name, (value,), quantity.unit.to_si, quantity.unit.label, check)
        controls[quantity.name] = value * quantity.unit.to_si
    return states, controls


def _airship_scenario(spec: ScenarioSpec, doc: YamlDocument, check: _Checker, base: Path,
                      given_vehicle=None) -> Scenario:
    vehicle, vehicle_file = _resolve_vehicle(spec, check, base, given_vehicle)
    names = airship_names()
    parameter = _airship_parameter(spec, names, check)
    constraints = _airship_constraints(spec, names, parameter, check)
    fixed = _airship_fixed(spec, names, parameter, check)
    n_constraints = len(constraints) + (parameter.kind == "constraint")
    free = _airship_free(spec, names, parameter, n_constraints, fixed, check)
    density = _airship_density(spec, parameter, check)
    start_states, start_controls = _airship_start(spec, names, free, check, parameter)
    defaults, default_units = names.default_limits(vehicle)
    limits = _limits(spec, {**names.states, **names.controls, **names.outputs}, check, defaults, default_units)
    system = AirshipSystem(vehicle=vehicle, fixed_controls=fixed, density=density,
                           input_files=(vehicle_file,) if vehicle_file else ())
    return _check_stop_at(Scenario(system=system, constraints=constraints, free=free, limits=limits,
                                   start_states=start_states, start_controls=start_controls,
                                   **_common(spec, doc, parameter, check, base)), check)
