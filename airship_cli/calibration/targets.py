"""Calibration targets files: trims and Hopf locations to fit a vehicle to (pydantic schema + loader).

A targets file (YAML) lists what a vehicle must reproduce::

    name: paper_calibration
    fit:                                   # the constants to fit; bounds default to the vehicle's
      aerodynamics.rudder_effectiveness: {min: 0.05, max: 1.0}   # own `calibration:` block
      mass.pendulum_arm_m: {}
      aerodynamics.hull_yaw_damping: {prior: {value: -1.0, sigma: 0.5}}   # optional Gaussian prior
    targets:
      - name: level_cruise
        kind: trim
        scenario: ../scenarios/straight_level.yaml   # or an inline scenario mapping
        at: {elevator_deg: 1.3145}                   # the scenario's continuation parameter
        match:                                       # measured values (unit-suffixed keys)
          V_mps: {value: 14.6671, sigma: 0.15}
          throttle: {value: 0.1913, sigma: 0.005}
        stable: true                                 # optional: all 8 eigenvalues in the left half plane
      - name: climb_hopf
        kind: hopf
        scenario: ../scenarios/ascend_min_time.yaml
        at: {density_kgpm3: 0.1557}
        sigma: 0.005                                 # of the Hopf location, in the parameter's unit
        search: [0.09, 0.40]                         # where the Hopf is looked for

A trim target is solved with the scenario's constraints, freed and fixed controls and flight condition
at the given parameter value, by the same constrained solver as ``airship continue``. A Hopf target is
the parameter value where an oscillatory eigenvalue pair of the same constrained branch crosses the
imaginary axis. Every residual is (model − value)/sigma; a prior adds (x − value)/sigma for its key.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, model_validator

from airship_cli.errors import InputError
from airship_cli.scenario import scenario_from_text
from airship_cli.scenario.names import airship_names
from airship_cli.units import split_key
from airship_cli.yamlio import KeyPath, YamlDocument, dotted, load_yaml, parse_yaml, read_input_text, validate_document


class CalibrationError(InputError):
    """A calibration targets file is invalid."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class Measured(_Strict):
    value: float
    sigma: float = Field(gt=0)


class Bound(_Strict):
    min: float | None = None
    max: float | None = None
    prior: Measured | None = None      # Gaussian prior {value, sigma}: adds (x − value)/sigma to the fit


class TargetSpec(_Strict):
    name: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.\-]+$")
    kind: Literal["trim", "hopf"]
    scenario: str | dict[str, Any]
    at: dict[str, float] = Field(min_length=1, max_length=1)
    match: dict[str, Measured] = {}
    stable: bool | None = None          # trim only
    sigma: float | None = Field(default=None, gt=0)           # hopf only: of the location
    search: tuple[float, float] | None = None                 # hopf only
    weight: float = Field(default=1.0, gt=0)
    note: str = ""

    @model_validator(mode="after")
    def _kind_fields(self) -> TargetSpec:
        if self.kind == "trim":
            if self.sigma is not None or self.search is not None:
                raise ValueError("'sigma' and 'search' belong to hopf targets")
            if not self.match and self.stable is None:
                raise ValueError("a trim target needs 'match' values or 'stable'")
        else:
            if self.sigma is None:
                raise ValueError("a hopf target needs 'sigma' (of the location, in the parameter's unit)")
            if self.search is None:
                raise ValueError("a hopf target needs 'search': [from, to] in the parameter's unit")
            if self.stable is not None:
                raise ValueError("'stable' belongs to trim targets")
        return self


class TargetsFile(_Strict):
    name: str = Field(min_length=1)
    description: str = ""
    vehicle: str | None = None
    fit: dict[str, Bound] = {}
    targets: list[TargetSpec] = Field(min_length=1)


@dataclass(frozen=True)
class Target:
    """One validated target: its scenario (built for any vehicle by :mod:`.solve`) and its values."""

    name: str
    kind: str
    index: int
    scenario_text: str               # the scenario YAML (from a file or the inline mapping)
    scenario_source: str
    scenario_dir: Path
    at_key: str
    at_si: float
    match: dict[str, tuple[str, float, float, float]]   # key -> (quantity name, value SI, sigma SI, to_si)
    stable: bool | None
    sigma_si: float | None
    search_si: tuple[float, float] | None
    weight: float
    note: str = ""
    scenario: Any = field(default=None, repr=False, compare=False)   # airship_cli.scenario.Scenario
    overrides: dict[str, Any] = field(default_factory=dict)            # the scenario's condition.vehicle


@dataclass(frozen=True)
class Targets:
    name: str
    description: str
    source: str
    vehicle: str | None               # path (resolved) or shipped name, None when not given
    fit: dict[str, tuple[float | None, float | None]]
    targets: tuple[Target, ...] = field(default_factory=tuple)
    priors: dict[str, tuple[float, float]] = field(default_factory=dict)   # key -> (value, sigma)


def load_targets(path: str | Path) -> Targets:
    doc = load_yaml(path, CalibrationError)
    return targets_from_document(doc, Path(path).resolve().parent)


def targets_from_text(text: str, source: str = "<targets>", base_dir: Path | None = None) -> Targets:
    return targets_from_document(parse_yaml(text, source, CalibrationError), base_dir or Path.cwd())


def _fail(doc: YamlDocument, path: KeyPath, message: str) -> CalibrationError:
    return CalibrationError(message, source=doc.source, key=dotted(path) or None, line=doc.line_of(path))


def targets_from_document(doc: YamlDocument, base: Path) -> Targets:
    spec = validate_document(TargetsFile, doc, CalibrationError)
    names = airship_names()
    known = {**names.states, **names.controls, **names.outputs}
    seen: set[str] = set()
    out: list[Target] = []
    for i, t in enumerate(spec.targets):
        where: KeyPath = ("targets", i)
        if t.name in seen:
            raise _fail(doc, (*where, "name"), f"target name '{t.name}' is used twice")
        seen.add(t.name)
        if isinstance(t.scenario, str):
            path = Path(t.scenario) if Path(t.scenario).is_absolute() else base / t.scenario
            if not path.is_file():
                raise _fail(doc, (*where, "scenario"), f"scenario file not found: {path}")
            text, source, sdir = read_input_text(path, CalibrationError), str(path), path.parent
        else:
            data = dict(t.scenario)
            data.setdefault("name", t.name)
            text = yaml.safe_dump(data, sort_keys=False)
            source, sdir = f"{doc.source}: targets[{i}].scenario", base
        ((at_key, at_value),) = t.at.items()
        # a scenario needs a continuation block: synthesise it from 'at' when the inline one has none
        text = _with_continuation(text, at_key, at_value)
        try:
            scenario = scenario_from_text(text, source, sdir)
        except InputError as exc:
            raise _fail(doc, (*where, "scenario"), f"invalid scenario: {exc.describe()}") from None
        if not scenario.is_airship:
            raise _fail(doc, (*where, "scenario"), "calibration targets need an airship scenario")
        param = scenario.parameter
        parsed = split_key(at_key, {param.name: param.quantity.dimension})
        if parsed is None:
            raise _fail(doc, (*where, "at", at_key), f"'at' must give the scenario's continuation parameter "
                        f"'{param.quantity.key}' (any unit of it)")
        at_si = at_value * parsed[1].to_si
        match = {}
        for key, m in t.match.items():
            q = split_key(key, known)
            if q is None:
                raise _fail(doc, (*where, "match", key), f"unknown quantity '{key}'; write a state, control "
                            "or output with its unit (V_mps, alpha_deg, throttle, turn_radius_m ...)")
            match[key] = (q[0], m.value * q[1].to_si, m.sigma * q[1].to_si, q[1].to_si)
        search = None
        if t.search is not None:
            lo, hi = sorted(t.search)
            if not lo < hi:
                raise _fail(doc, (*where, "search"), "expected two different bounds [from, to]")
            if not lo <= at_value <= hi:
                raise _fail(doc, (*where, "search"), f"the Hopf location {at_value:g} lies outside the search "
                            f"range [{lo:g}, {hi:g}]")
            search = (lo * parsed[1].to_si, hi * parsed[1].to_si)
        out.append(Target(name=t.name, kind=t.kind, index=i, scenario_text=text, scenario_source=source,
                          scenario_dir=sdir, at_key=at_key, at_si=at_si, match=match, stable=t.stable,
                          sigma_si=None if t.sigma is None else t.sigma * parsed[1].to_si,
                          search_si=search, weight=t.weight, note=t.note, scenario=scenario,
                          overrides=dict(((yaml.safe_load(text).get("condition") or {}).get("vehicle")) or {})))
    fit, priors = {}, {}
    for key, bound in spec.fit.items():
        if bound.min is not None and bound.max is not None and not bound.min < bound.max:
            raise _fail(doc, ("fit", key), "min must be below max")
        fit[key] = (bound.min, bound.max)
        if bound.prior is not None:
            lo, hi = bound.min, bound.max
            if (lo is not None and bound.prior.value < lo) or (hi is not None and bound.prior.value > hi):
                raise _fail(doc, ("fit", key, "prior", "value"),
                            f"the prior value {bound.prior.value:g} lies outside [{lo}, {hi}]")
            priors[key] = (bound.prior.value, bound.prior.sigma)
    vehicle = spec.vehicle
    if vehicle is not None and (vehicle.endswith((".yaml", ".yml")) or "/" in vehicle):
        vehicle = str(Path(vehicle) if Path(vehicle).is_absolute() else base / vehicle)
    return Targets(name=spec.name, description=spec.description, source=doc.source, vehicle=vehicle,
                   fit=fit, targets=tuple(out), priors=priors)


def _with_continuation(text: str, key: str, value: float) -> str:
    data = yaml.safe_load(text)
    if not isinstance(data, dict) or "continuation" in data:
        return text
    span = max(1.0, abs(value))
    data["continuation"] = {"parameter": key, "start": value, "range": [value - span, value + span]}
    return yaml.safe_dump(data, sort_keys=False)
