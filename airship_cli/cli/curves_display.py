"""The summary line of a two-parameter curve in `airship continue` (display units)."""

from __future__ import annotations

import re

import numpy as np

from airship_cli.cli.display import fmt, to_display

_COEFFICIENT_LABELS = {"c": "c", "a": "a", "b": "b", "l2": "l2", "omega": "ω", "omega1": "ω1", "omega2": "ω2"}
_COEFFICIENT_UNITS = {"omega": " rad/s", "omega1": " rad/s", "omega2": " rad/s"}   # angular frequencies


def coefficient_text(name: str, value: float, error: float | None = None) -> str:
    """One defining quantity with what its estimated absolute ``error`` (``<name>_error``; None:
    not estimated, e.g. an older file) leaves of it: the value (and the error when not 0) while
    the error is at most half of it; "≈ v (error e: sign only)" while the error is below |v|;
    "undetermined" once the error bar [v − e, v + e] contains 0 (in particular whenever the
    recomputations with scaled difference steps disagree in sign)."""
    label, unit = _COEFFICIENT_LABELS.get(name, name), _COEFFICIENT_UNITS.get(name, "")
    if error is None or error == 0.0:
        return f"{label} = {fmt(value)}{unit}"
    if error <= 0.5 * abs(value):
        return f"{label} = {fmt(value)}{unit} (error {error:.1g}{unit})"
    if error < abs(value):
        return f"{label} ≈ {value:.1g}{unit} (error {error:.1g}{unit}: sign only)"
    return f"{label} undetermined ({value:.1g}{unit}, error {error:.1g}{unit})"


def coefficient_texts(coefficients: dict[str, float]) -> list[str]:
    """:func:`coefficient_text` of every quantity of a codimension-2 point, each with its error."""
    return [coefficient_text(k, v, coefficients.get(f"{k}_error"))
            for k, v in coefficients.items() if not k.endswith("_error")]


_SOURCE = re.compile(r"^(?P<what>.+?) at (?P<name>\S+) = (?P<value>\S+)(?: (?P<unit>[^\s(]\S*))?(?P<note> \(.*\))?$")


def shown_name(name: str) -> str:
    """A curve's parameter as the scenario names it: a constraint's target ``beta_target`` is ``beta``."""
    return name.removesuffix("_target")


def source_text(curve) -> str:
    """The point a curve starts from, its parameter in display units (the file keeps SI:
    ``H at elevator = 0.0884712 rad`` reads ``H at elevator = 5.06903 deg``; a note in parentheses after it,
    such as where a probe branch discovered the point, is kept)."""
    match = _SOURCE.match(curve.source)
    if match is None:
        return curve.source
    try:
        value = float(match["value"])
    except ValueError:
        return curve.source
    shown, label = to_display(value, match["unit"] or "1")
    unit = "" if label in ("-", "1", "") else f" {label}"
    return f"{match['what']} at {match['name']} = {fmt(float(shown))}{unit}{match['note'] or ''}"


def _at(curve, values) -> str:
    parts = []
    for name, unit, value in zip(curve.parameter_names, curve.parameter_units, values, strict=True):
        shown, label = to_display(float(value), unit)
        parts.append(f"{shown_name(name)} {fmt(float(shown))}" + ("" if label in ("-", "1", "") else f" {label}"))
    return ", ".join(parts)


def curve_summary_line(curve) -> str:
    """``curve <name> (<kind>) from <source>: N points, <p1> a..b, <p2> c..d; <point> at (…) …; stop: …``
    (``curve``: a :class:`~airship_cli.maneuver.curves.ManeuverCurve`)."""
    ranges = []
    for k, (name, unit) in enumerate(zip(curve.parameter_names, curve.parameter_units, strict=True)):
        lo, label = to_display(float(np.min(curve.parameters[:, k])), unit)
        hi, _ = to_display(float(np.max(curve.parameters[:, k])), unit)
        unit_text = "" if label in ("-", "1", "") else f" {label}"
        ranges.append(f"{shown_name(name)} {fmt(float(lo))} to {fmt(float(hi))}{unit_text}")
    points = []
    for p in curve.special_points:
        extra = ", ".join(coefficient_texts(p.coefficients))
        what = p.kind if p.name == p.kind else f"{p.kind} {p.name}"
        points.append(f"{what} at ({_at(curve, p.parameters)})" + (f" [{extra}]" if extra else ""))
    neutral = int(np.count_nonzero(curve.neutral_saddle))
    notes = f", {neutral} neutral-saddle points" if neutral else ""
    ranges.extend(_turns(curve))
    return (f"curve {curve.name} ({curve.kind}) from {source_text(curve)}: {len(curve)} points{notes}, "
            f"{'; '.join(ranges)}; {'; '.join(points) or 'no special points'}; stop: {curve_stop_text(curve)}")


def curve_stop_text(curve) -> str:
    """The stop reasons of a curve's halves with every event named (``elevator_max, V_max``, not
    ``event, event``): the events' names are in the run's message, in the halves' order."""
    events = iter(re.findall(r"stopped at event '([^']+)'", curve.message or ""))
    return ", ".join(next(events, reason) if reason.lower() == "event" else reason
                     for reason in str(curve.stop_reason).split(", "))


def _turns(curve) -> list[str]:
    """Turn rate and radius along a curve of turning trims (the envelope's edge), in display units."""
    names = list(curve.output_names)
    if "turn_rate" not in names or "turn_radius" not in names:
        return []
    rate = curve.outputs[:, names.index("turn_rate")]
    radius = np.abs(curve.outputs[:, names.index("turn_radius")])
    if not np.any(np.abs(rate) > 1e-6):
        return []
    unit_rate = curve.output_units[names.index("turn_rate")]
    lo, label = to_display(float(np.min(np.abs(rate))), unit_rate)
    hi, _ = to_display(float(np.max(np.abs(rate))), unit_rate)
    finite = radius[np.isfinite(radius)]
    out = [f"|turn rate| {_span(float(lo), float(hi))} {label}"]
    if finite.size:
        out.append(f"|turn radius| {_span(float(finite.min()), float(finite.max()))} m")
    return out


def _span(lo: float, hi: float) -> str:
    """``0.5 to 0.8``, or ``held at 0.8`` where both ends read the same (a constrained turn rate)."""
    return f"held at {fmt(lo)}" if fmt(lo) == fmt(hi) else f"{fmt(lo)} to {fmt(hi)}"


def probe_summary_line(probe, limits=()) -> str:
    """``probe at beta = -15.022 deg: 142 points, elevator from … deg; 49 stable, 123 feasible; located: H
    at 11.3695 deg, SAT rudder_min at 21.165 deg; stop: …`` (a probe branch of an envelope, display units)."""
    from airship_cli.cli.display import branch_summary_line

    value, unit = to_display(float(probe.second_value), probe.second_unit or "1")
    unit = "" if unit in ("-", "1", "") else f" {unit}"
    body = branch_summary_line(probe, limits).split(": ", 1)[1]
    points = []
    for sp in probe.special_points:
        at, at_unit = to_display(float(sp.parameter), probe.parameter_unit)
        label = sp.kind if sp.name in ("", sp.kind) else f"{sp.kind} {sp.name}"
        points.append(f"{label} at {fmt(float(at))}" + ("" if at_unit in ("-", "1", "") else f" {at_unit}"))
    where = f"; located: {', '.join(points)}" if points else "; no special points"
    head, _, stop = body.rpartition("; stop: ")
    return f"probe at {shown_name(probe.second_name)} = {fmt(float(value))}{unit}: {head}{where}; stop: {stop}"
