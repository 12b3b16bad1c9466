"""What a figure draws from: branches of continuation results and runs of simulation results.

A :class:`Source` is one branch or one run with the label its curves carry in a legend. Results are
recognised by their content (``branches`` or ``runs``) so that this module needs neither the
engine nor the simulator.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import yaml

from airship_cli.errors import InputError
from airship_cli.plotting.style import axis_label, display_values
from airship_cli.units import DIMENSIONS, UNITS, dimension_of

BRANCH = "branch"
RUN = "run"
CYCLES = "cycles"     # a branch of limit cycles (:class:`.cycle_source.CycleColumns`): drawn as a branch
# along a branch, from the eigenvalues of the state Jacobian: one column per eigenvalue (a root locus)
EIGEN = {"eig_real": "1/s", "eig_frequency": "1/s", "eig_damping": "1"}   # Re λ and Im λ in one unit


@dataclass(frozen=True)
class Source:
    """One branch (continuation) or one run (simulation) and its legend label."""

    kind: str          # BRANCH, RUN or CYCLES
    label: str
    data: Any          # TrimBranch, SimulationRun or CycleColumns
    file_label: str
    gusts: tuple[tuple[float, float], ...] = ()   # (start, end) s of the flight's gust windows

    @property
    def default_x(self) -> str:
        return "time" if self.kind == RUN else self.data.parameter_name

    @property
    def symbols(self) -> bool:
        """Airship symbols (α, δe, ψ̇) for the airship's branches and every flight; names for a generic model."""
        return self.kind == RUN or bool(self.data.control_names)


@dataclass(frozen=True)
class Quantity:
    """A column ready to draw: values in display units and its axis label."""

    name: str
    values: np.ndarray
    si_unit: str
    label: str
    asked_to_si: float | None = None     # the factor of a unit asked for by suffix (None: display units)

    def to_shown(self, values) -> np.ndarray:
        """SI values in the units this quantity is drawn in."""
        if self.asked_to_si is None:
            return display_values(values, self.si_unit)
        shown = np.asarray(values, dtype=float) / self.asked_to_si
        return np.where(np.isfinite(shown), shown, np.nan)


def result_kind(result: Any) -> str:
    if hasattr(result, "branches"):
        return BRANCH
    if hasattr(result, "runs"):
        return RUN
    raise TypeError(f"not a continuation or simulation result: {type(result).__name__}")


def _members(result: Any) -> dict[str, Any]:
    return result.branches if result_kind(result) == BRANCH else result.runs


def sources(results: Sequence[Any], labels: Sequence[str] | None = None,
            select: Sequence[str] | None = None) -> list[Source]:
    """Every branch / run of ``results`` (optionally only those named in ``select``), labelled.

    A member is labelled by its name for a single result, by ``file`` (one member) or
    ``file:member`` for several results.
    """
    labels = list(labels) if labels is not None else [r.scenario_name or f"result {i + 1}"
                                                     for i, r in enumerate(results)]
    if len(labels) != len(results):
        raise ValueError("one label per result is needed")
    found: list[Source] = []
    for result, file_label in zip(results, labels, strict=True):
        members = _members(result)
        for name, member in members.items():
            if select and name not in select:
                continue
            if len(results) == 1:
                label = name
            else:
                label = file_label if len(members) == 1 else f"{file_label}:{name}"
            kind = result_kind(result)
            found.append(Source(kind, label, member, file_label, gust_windows(result) if kind == RUN else ()))
    if select:
        known = sorted({name for r in results for name in [*_members(r), *(getattr(r, "cycles", None) or {})]})
        missing = [s for s in select if s not in known]
        if missing:
            raise InputError(f"unknown branch/run {', '.join(missing)}; the files hold: {', '.join(known)}",
                             key="--branch")
    return found


def cycle_sources(results: Sequence[Any], labels: Sequence[str] | None = None,
                  select: Sequence[str] | None = None) -> list[Source]:
    """Every branch of limit cycles of ``results`` (only those named in ``select``, if given), labelled
    as :func:`sources` labels branches."""
    from airship_cli.plotting.cycle_source import CycleColumns

    labels = list(labels) if labels is not None else [r.scenario_name or f"result {i + 1}"
                                                     for i, r in enumerate(results)]
    found = []
    for result, file_label in zip(results, labels, strict=True):
        for name, record in (getattr(result, "cycles", None) or {}).items():
            if not select or name in select:
                label = name if len(results) == 1 else f"{file_label}:{name}"
                found.append(Source(CYCLES, label, CycleColumns(record), file_label))
    return found


def eigen_column(branch: Any, name: str) -> np.ndarray:
    """(N, n) real parts, frequencies |Im λ| or damping ratios −Re λ/|λ| of a branch's eigenvalues."""
    eig = np.asarray(branch.eigenvalues, dtype=complex)
    if name == "eig_real":
        return eig.real
    if name == "eig_frequency":
        return np.abs(eig.imag)
    size = np.abs(eig)
    return np.where(size > 0, -eig.real / np.where(size > 0, size, 1.0), np.nan)


def valid_names(source: Source) -> list[str]:
    """Every name ``quantity`` accepts (each once), without the unit-suffixed spellings."""
    names = list(dict.fromkeys(source.data.quantity_names()))
    return names + (list(EIGEN) if source.kind == BRANCH else [])


def _column(source: Source, name: str) -> tuple[str, np.ndarray, str, Any]:
    """(resolved name, SI values, SI unit, unit asked for or None): ``turn_rate_degps`` is turn_rate in deg/s."""
    if source.kind == BRANCH and name in EIGEN:
        return name, eigen_column(source.data, name), EIGEN[name], None
    try:
        values, si_unit = source.data.column(name)
        return name, values, si_unit, None
    except KeyError:
        base, _, suffix = name.rpartition("_")
        if not base or suffix not in UNITS:
            raise
        values, si_unit = source.data.column(base)
        try:
            allowed = DIMENSIONS[dimension_of(si_unit)][1]
        except (KeyError, ValueError):
            allowed = ()
        if suffix not in allowed:
            raise KeyError(name) from None
        return base, values, si_unit, UNITS[suffix]


def gust_windows(result: Any) -> tuple[tuple[float, float], ...]:
    """(start, end) in s of every gust of a flight, read from the scenario text the result keeps."""
    try:
        data = yaml.safe_load(getattr(result, "scenario_text", "") or "") or {}
        gusts = (data.get("disturbances") or {}).get("gusts") or []
        return tuple((float(g["start_s"]), float(g["start_s"]) + float(g["duration_s"])) for g in gusts)
    except (yaml.YAMLError, AttributeError, KeyError, TypeError, ValueError):
        return ()


def wrapped_heading(values: np.ndarray) -> np.ndarray:
    """ψ in (−π, π], with a gap (NaN) where it wraps so that no line crosses the panel."""
    psi = np.angle(np.exp(1j * np.asarray(values, dtype=float)))
    out = psi.copy()
    jumps = np.flatnonzero(np.abs(np.diff(psi)) > np.pi) + 1
    out[jumps] = np.nan
    return out


def quantity(source: Source, name: str, option: str = "--y") -> Quantity:
    """A stored quantity of ``source`` by name (also with a unit suffix: ``turn_rate_degps``, ``alpha_rad``),
    in display units (or the unit of the suffix); InputError listing the valid names."""
    try:
        resolved, values, unit, asked = _column(source, name)
    except KeyError:
        names = valid_names(source)
        hint = " (also with a unit suffix, e.g. turn_rate_degps, alpha_rad)" if source.symbols else ""
        raise InputError(f"unknown quantity '{name}' in {source.label}; valid names: {', '.join(names)}{hint}",
                         key=option) from None
    if source.kind != RUN and name == "parameter":
        resolved = source.data.parameter_name
    if source.kind == RUN and resolved == "psi":
        values = wrapped_heading(values)
    if asked is not None:
        label = axis_label(resolved, unit, source.symbols, asked.label.replace("^3", "³"))
        q = Quantity(resolved, np.empty(0), unit, label, asked.to_si)
        return Quantity(resolved, q.to_shown(values), unit, label, asked.to_si)
    return Quantity(resolved, display_values(values, unit), unit, axis_label(resolved, unit, source.symbols))


def has(source: Source, name: str) -> bool:
    try:
        _column(source, name)
    except KeyError:
        return False
    return True


def point_value(branch: Any, point: Any, name: str) -> float:
    """SI value of a quantity at a special point (NaN when the point does not carry it)."""
    if name in (branch.parameter_name, "parameter"):
        return float(point.parameter)
    for names, values in ((branch.state_names, point.states), (branch.control_names, point.controls),
                          (branch.output_names, point.outputs)):
        if name in names:
            i = names.index(name)
            return float(values[i]) if i < len(values) else float("nan")
    return float("nan")
