"""The ``curves:`` entries of a scenario (issue 15): which located point of the run to follow, in
which second parameter and over which range; checked here, run by :mod:`airship_cli.maneuver.curves`.

An entry ``{from: H, parameter: density_kgpm3, range: [0.06, 0.4]}`` follows the first Hopf point
of branch ``main``; ``from`` is ``[<branch>:]LP<k>``, ``[<branch>:]H<k>`` (k = 1 when omitted) or
``[<branch>:]SAT <limit event>`` (``SAT throttle_max``, ``SAT V_max``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from airship_cli.scenario.domains import check_altitudes, check_control_domain, check_densities
from airship_cli.scenario.requests import claim_name, request_steps
from airship_cli.scenario.scenario import Steps
from airship_cli.units import allowed_keys, display_unit, split_key

SOURCE = re.compile(r"^(?:(?P<branch>[A-Za-z0-9_]+):)?(?:(?P<kind>LP|H)(?P<number>[1-9][0-9]*)?|SAT (?P<event>\S+))$")


@dataclass(frozen=True)
class CurveRequest:
    """One ``curves:`` entry: ``source`` (``main:H1``, ``main:LP2``, ``main:SAT throttle_max``), the
    second parameter's key, its range in the key's unit, the direction(s) and the run's limits;
    stored as ``/curves/<name>``."""

    source: str
    name: str
    parameter: str
    range: tuple[float, float]
    direction: str = "both"
    max_points: int = 400
    steps: Steps | None = None


def parse_source(text: str) -> tuple[str, str, int | str] | None:
    """(branch, kind, number or limit event name) of a ``from`` value, or None."""
    m = SOURCE.match(text.strip())
    if m is None:
        return None
    branch = m.group("branch") or "main"
    if m.group("event"):
        return branch, "SAT", m.group("event")
    return branch, m.group("kind"), int(m.group("number") or 1)


def canonical_source(text: str) -> str:
    branch, kind, ref = parse_source(text)
    return f"{branch}:SAT {ref}" if kind == "SAT" else f"{branch}:{kind}{ref}"


def curve_requests(spec, parameter, check, names) -> tuple[CurveRequest, ...]:
    """The ``curves:`` entries, checked: a valid source, a second parameter the scenario can vary
    (a fixed control, density, altitude or a constrained quantity; for a model, another of its
    parameters), two different range values, distinct names."""
    out, seen = [], {}
    for i, c in enumerate(spec.curves):
        if parse_source(c.from_) is None:
            raise check.fail(("curves", i, "from"), "expected LP<k>, H<k> or SAT <limit event>, optionally after "
                             f"'<branch>:' (e.g. H, main:H1, SAT throttle_max), got '{c.from_}'")
        _check_parameter(spec, parameter, names, c.parameter, ("curves", i, "parameter"), check)
        if not c.range[0] != c.range[1]:
            raise check.fail(("curves", i, "range"), "expected two different values [from, to]")
        if spec.model is None:
            _check_start_in_range(spec, names, c.parameter, c.range, ("curves", i, "range"), check)
            _check_domain(names, c.parameter, c.range, ("curves", i, "range"), check)
        else:
            _check_model_start_in_range(spec, c.parameter, c.range, ("curves", i, "range"), check)
        source = canonical_source(c.from_)
        name = c.name or f"{source.split(':')[1].replace(' ', '_')}_{c.parameter}"
        claim_name(seen, name, "curves", i, "curve", check)
        steps = request_steps(c.step, "curves", i, check)
        out.append(CurveRequest(source, name, c.parameter, (float(c.range[0]), float(c.range[1])), c.direction,
                                c.max_points, steps))
    return tuple(out)


def _check_parameter(spec, parameter, names, key: str, path, check) -> None:
    if spec.model is not None:
        allowed = [k for k in spec.model.parameters if k != parameter.quantity.name]
        if key not in allowed:
            raise check.fail(path, f"expected another parameter of the model ({', '.join(allowed) or 'none'}), "
                             f"got '{key}'")
        return
    constrained = {}
    for ckey in spec.constraints:
        parsed = split_key(ckey, {**names.states, **names.outputs})
        if parsed is not None:
            constrained[parsed[0]] = {**names.states, **names.outputs}[parsed[0]]
    fixed = {k: v for k, v in names.controls.items() if k not in spec.free}
    known = {**fixed, "density": "density", "altitude": "length", **constrained}
    parsed = split_key(key, known)
    if parsed is None or parsed[0] == parameter.quantity.name or (
            parsed[0] in ("density", "altitude") and parameter.kind in ("density", "altitude")):
        allowed = sorted({*fixed, "density", "altitude", *constrained} - {parameter.quantity.name})
        if key in allowed or key.rpartition("_")[0] in allowed:   # a right name with no or a wrong unit
            name = key if key in allowed else key.rpartition("_")[0]
            raise check.fail(path, f"'{key}' has no valid unit; write one of: "
                             f"{', '.join(allowed_keys(name, known[name]))}")
        spellings = ", ".join(k for name in allowed for k in allowed_keys(name, known[name]))
        raise check.fail(path, f"expected a fixed control, density, altitude or a constrained quantity other than "
                         f"the continuation parameter, with its unit (one of: {spellings}), got '{key}'")


def _check_start_in_range(spec, names, key: str, bounds, path, check) -> None:
    """Refuse a range that leaves out the value the curve starts from when the file gives that value
    (a constraint's target, a fixed control, the density): the run could only skip the curve."""
    known = _given_dimensions(names)
    parsed = split_key(key, known)
    start = _given_value(spec, known, parsed[0]) if parsed is not None else None
    if start is None:
        return
    name, unit = parsed
    low, high = sorted(v * unit.to_si for v in bounds)
    if not low <= start <= high:
        shown = display_unit(known[name])
        label = "" if shown.label == "-" else f" {shown.label}"
        raise check.fail(path, f"{name} = {start / shown.to_si:g}{label}, where the curve starts (given in this "
                         f"file), is outside [{low / shown.to_si:g}, {high / shown.to_si:g}]{label}; expected a "
                         "range [from, to] that contains it")


def _check_model_start_in_range(spec, key: str, bounds, path, check) -> None:
    """A generic model's curve starts at the value ``model.parameters`` gives its second parameter: a
    range that leaves it out is refused, as for an airship scenario."""
    start = spec.model.parameters.get(key)
    if not isinstance(start, int | float) or isinstance(start, bool):
        return
    low, high = sorted(float(v) for v in bounds)
    if not low <= start <= high:
        raise check.fail(path, f"{key} = {start:g}, where the curve starts (model.parameters in this file), is "
                         f"outside [{low:g}, {high:g}]; expected a range [from, to] that contains it")


def _check_domain(names, key: str, bounds, path, check) -> None:
    """A curve's range of a control, the density or the altitude inside the model's domain."""
    known = {**names.controls, "density": "density", "altitude": "length"}
    parsed = split_key(key, known)
    if parsed is None:
        return
    name, unit = parsed
    values = tuple(float(v) for v in bounds)
    if name == "altitude":
        check_altitudes(path, key, values, unit.to_si, check)
    elif name == "density":
        check_densities(path, key, values, unit.to_si, unit.label, check)
    else:
        check_control_domain(path, key, name, values, unit.to_si, unit.label, check)


def _given_dimensions(names) -> dict[str, str]:
    return {**names.states, **names.outputs, **names.controls, "density": "density"}


def _given_value(spec, known: dict[str, str], name: str) -> float | None:
    """The SI value of quantity ``name`` the file sets (constraints, condition.controls, the density)."""
    given = {**spec.condition.controls, **spec.constraints}
    if spec.condition.density_kgpm3 is not None:
        given["density_kgpm3"] = spec.condition.density_kgpm3
    for key, value in given.items():
        parsed = split_key(key, known)
        if parsed is not None and parsed[0] == name:
            return float(value) * parsed[1].to_si
    return None
