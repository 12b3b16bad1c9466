"""Simulation scenario files: parse, validate (syntax and meaning) and resolve to SI.

Errors are :class:`~airship_cli.errors.ScenarioError` naming the file, the dotted key and the line.
Referenced continuation scenarios are validated too (but not run); result files are opened to check
the branch. Nothing here integrates or continues anything.
"""

from __future__ import annotations

import difflib
import math
from pathlib import Path

from pydantic import ValidationError

from airship_cli.errors import InputError, ScenarioError
from airship_cli.maneuver.analysis import _CRITERIA
from airship_cli.model.atmosphere import density_from_altitude
from airship_cli.scenario.names import airship_names
from airship_cli.simulation import schema
from airship_cli.simulation.scenario_cache import cached_scenario
from airship_cli.simulation.spec import (
    BranchSource,
    CyclePick,
    Disturbances,
    EndCondition,
    Gust,
    Integrator,
    PhaseSpec,
    Pick,
    ScheduleRef,
    Simulation,
    TrimRef,
    Turbulence,
    Where,
)
from airship_cli.units import allowed_keys, dimension_of, split_key
from airship_cli.yamlio import (
    KeyPath,
    YamlDocument,
    dotted,
    input_error_from_validation,
    load_yaml,
    parse_yaml,
    validate_document,
)

KIND = "simulation"
MAX_DURATION_S = schema.MAX_DURATION_S
SELECTORS = ("special", "designed", "point")


def is_simulation_document(doc: YamlDocument) -> bool:
    """True when the parsed file declares ``kind: simulation`` at the top."""
    return isinstance(doc.data, dict) and doc.data.get("kind") == KIND


def is_simulation_file(path: str | Path) -> bool:
    try:
        return is_simulation_document(load_yaml(path, ScenarioError))
    except InputError:
        return False


def load_simulation(path: str | Path) -> Simulation:
    """Read, parse and validate a simulation scenario file."""
    return simulation_from_document(load_yaml(path, ScenarioError))


def simulation_from_text(text: str, source: str = "<simulation>", base_dir: Path | None = None) -> Simulation:
    return simulation_from_document(parse_yaml(text, source, ScenarioError), base_dir)


def simulation_from_document(doc: YamlDocument, base_dir: Path | None = None) -> Simulation:
    _refuse_other_kinds(doc)
    spec = validate_document(schema.SimulationSpec, doc, ScenarioError)
    base = base_dir if base_dir is not None else Path(doc.source).resolve().parent
    return _Builder(doc, base).build(spec)


def _refuse_other_kinds(doc: YamlDocument) -> None:
    """A continuation scenario or a sweep file given to ``airship simulate``: say which it is (the reverse
    of the continuation loader's 'fly it with airship simulate'), not that 'kind' is missing."""
    data = doc.data if isinstance(doc.data, dict) else {}
    if "kind" in data:
        return
    if "base" in data and "vary" in data:
        raise ScenarioError("this is a sweep file (base + vary), not a simulation file; run it with "
                            "'airship batch'", source=doc.source, key="vary", line=doc.line_of(("vary",)))
    if "continuation" in data:
        raise ScenarioError("this is a continuation scenario (it has a 'continuation' section), not a "
                            "simulation file (kind: simulation); run it with 'airship continue'",
                            source=doc.source, key="continuation", line=doc.line_of(("continuation",)))


def state_quantities() -> dict[str, str]:
    """Quantity -> dimension of the 12 states."""
    return {**airship_names().states, "psi": "angle", "x_E": "length", "y_E": "length", "z_E": "length"}


def end_quantities() -> dict[str, str]:
    """Quantities an end condition may watch: the 12 states and the model outputs."""
    return {**state_quantities(), **airship_names().outputs}


class _Builder:
    def __init__(self, doc: YamlDocument, base: Path) -> None:
        self.doc = doc
        self.base = base

    def fail(self, path: KeyPath, message: str) -> ScenarioError:
        return ScenarioError(message, source=self.doc.source, key=dotted(path) or None,
                             line=self.doc.line_of(path))

    def where(self, path: KeyPath) -> Where:
        return Where(self.doc.source, dotted(path), self.doc.line_of(path))

    def quantity(self, path: KeyPath, key: str, known: dict[str, str], what: str, extra: tuple[str, ...] = ()):
        """``extra``: keys also accepted at ``path`` but handled by the caller (``time_s`` of an end)."""
        parsed = split_key(key, known)
        if parsed is not None:
            return parsed[0], parsed[1].to_si, known[parsed[0]]
        name = key.rpartition("_")[0]
        if name in known:
            raise self.fail(path, f"'{key}' has no valid unit; write one of: "
                            f"{', '.join(allowed_keys(name, known[name]))}")
        choices = [*extra, *(allowed_keys(n, d)[0] for n, d in known.items())]
        spellings = [*extra, *(k for n, d in known.items() for k in allowed_keys(n, d))]
        close = difflib.get_close_matches(key, spellings, n=1)
        hint = f"did you mean '{close[0]}'? " if close else ""
        raise self.fail(path, f"unknown {what} '{key}'; {hint}expected one of: {', '.join(choices)}")

    # ------------------------------------------------------------------------------------------

    def build(self, spec: schema.SimulationSpec) -> Simulation:
        initial = spec.initial
        names = [p.name for p in spec.phases]
        for i, name in enumerate(names):
            if names.index(name) != i:
                raise self.fail(("phases", i, "name"), f"phase name '{name}' is used twice")
        integ = spec.integrator
        disturbances = self.disturbances(spec.disturbances)
        if integ.rhs == "reference" and disturbances.any:
            raise self.fail(("integrator", "rhs"), "wind, gusts and turbulence need the fast right-hand side: "
                            "remove 'rhs: reference' (or the disturbances)")
        offset, offset_where = self.offset(initial.offset)
        phases = tuple(self.phase(("phases", i), p) for i, p in enumerate(spec.phases))
        self.check_samples(phases, spec.output.sample_rate_hz)
        return Simulation(
            name=spec.name, description=spec.description, source=self.doc.source, text=self.doc.text,
            initial_trim=self.trim(("initial", "trim"), initial.trim),
            phases=phases,
            altitude_m=initial.altitude_m, heading_rad=math.radians(initial.heading_deg),
            position_m=tuple(initial.position_m), offset=offset, offset_where=offset_where,
            disturbances=disturbances, sample_rate_hz=spec.output.sample_rate_hz,
            integrator=Integrator(integ.method, integ.rtol, integ.atol, integ.max_step_s, integ.rhs,
                                  integ.max_wall_s),
            saturate=spec.saturate)

    def check_samples(self, phases: tuple[PhaseSpec, ...], rate_hz: float) -> None:
        """Refuse, before the flight, an output larger than MAX_SAMPLES samples: the longest each phase
        can last (its time_s, else its max_duration_s) times the sample rate."""
        longest = sum(min([p.max_duration_s, *(c.value for c in p.until if c.quantity == "time")]) for p in phases)
        samples = longest * rate_hz
        if samples > schema.MAX_SAMPLES:
            raise self.fail(("output", "sample_rate_hz"),
                            f"{rate_hz:g} Hz over up to {longest:g} s of flight (each phase's time_s or "
                            f"max_duration_s) is up to {samples:.3g} samples, more than {schema.MAX_SAMPLES}; "
                            "lower the rate or the phases' max_duration_s")

    def offset(self, values: dict) -> tuple[dict[str, float], dict[str, Where]]:
        """(state name -> SI offset, state name -> where it is written)."""
        out, where = {}, {}
        for key, value in values.items():
            path = ("initial", "offset", key)
            name, factor, _ = self.quantity(path, key, state_quantities(), "state")
            out[name] = float(value) * factor
            where[name] = self.where(path)
        return out, where

    def source(self, path: KeyPath, spec) -> BranchSource:
        given = [k for k in ("scenario", "result") if getattr(spec, k)]
        if len(given) != 1:
            raise self.fail(path, "give exactly one of 'scenario' (a continuation scenario, run on the spot) "
                            "or 'result' (a continuation result file)")
        kind = given[0]
        ref = Path(getattr(spec, kind))
        target = ref if ref.is_absolute() else self.base / ref
        if not target.is_file():
            raise self.fail((*path, kind), f"file not found: {target}")
        source = BranchSource(kind, target.resolve(), spec.branch)
        if kind == "result":
            self._check_result(path, source)
        return source

    def _check_result(self, path: KeyPath, source: BranchSource) -> None:
        from airship_cli.results.hdf5 import KIND_CONTINUATION, open_result  # h5py: only for a result file

        try:
            with open_result(source.path, KIND_CONTINUATION) as f:
                branches = sorted(f["branches"]) if "branches" in f else []
        except InputError as exc:
            raise self.fail((*path, "result"), exc.message) from None
        if source.branch not in branches:
            raise self.fail((*path, "branch"), f"no branch '{source.branch}' in {source.path.name}; "
                            f"found: {', '.join(branches) or '(none)'}")

    def _parameter_of(self, path: KeyPath, source: BranchSource) -> tuple[str, str]:
        """(name, dimension) of the branch parameter, reading the scenario or the file."""
        if source.kind == "scenario":
            try:
                scenario = cached_scenario(source.path)
            except InputError as exc:
                raise self.fail((*path, "scenario"), f"the referenced scenario is invalid: {exc.describe()}") from None
            if not scenario.is_airship:
                raise self.fail((*path, "scenario"), "the referenced scenario is not an airship scenario")
            return scenario.parameter.name, scenario.parameter.quantity.dimension
        from airship_cli.results.hdf5 import _attr_text, open_result

        try:
            with open_result(source.path) as f:
                group = f["branches"][source.branch]
                units = [u.decode() if isinstance(u, bytes) else str(u) for u in group["parameter"].attrs["units"]]
                return _attr_text(group, "parameter_name"), dimension_of(units[0])
        except (KeyError, IndexError, ValueError) as exc:
            raise self.fail((*path, "result"), f"incomplete result file: {exc}") from None

    def trim(self, path: KeyPath, spec: schema.TrimSpec) -> TrimRef:
        source = self.source(path, spec)
        if spec.cycle is not None:
            return self.cycle_start(path, spec, source)
        pname, dim = self._parameter_of(path, source)
        if (spec.pick is None) == (spec.at is None):
            raise self.fail(path, "give exactly one of 'pick' (a trim of the continued branch) or 'at' "
                            "(solve the trim on the spot at a parameter value)")
        if spec.at is not None:
            if source.kind != "scenario":
                raise self.fail((*path, "at"), "'at' solves a trim from a scenario's constraints; "
                                "use 'pick' with a result file")
            pick = self.parameter_pick((*path, "at"), dict(spec.at), pname, dim)
            return TrimRef(source, self.where(path), at=float(pick.value))
        return TrimRef(source, self.where(path), pick=self.pick((*path, "pick"), spec.pick, pname, dim))

    def cycle_start(self, path: KeyPath, spec: schema.TrimSpec, source: BranchSource) -> TrimRef:
        """A point of a stored limit cycle (``result`` + ``cycle``; no ``pick`` or ``at``)."""
        from airship_cli.results.hdf5 import KIND_CONTINUATION, open_result

        if source.kind != "result" or spec.pick is not None or spec.at is not None:
            raise self.fail((*path, "cycle"), "a cycle start needs 'result' (a file with /cycles) and no "
                            "'pick' or 'at'")
        c = spec.cycle
        with open_result(source.path, KIND_CONTINUATION) as f:
            names = sorted(f["cycles"]) if "cycles" in f else []
            rows = int(f[f"cycles/{c.name}/parameter"].shape[0]) if c.name in names else 0
        if c.name not in names:
            raise self.fail((*path, "cycle", "name"), f"no cycles '{c.name}' in {source.path.name}; "
                            f"found: {', '.join(names) or '(none)'}")
        if c.index >= rows:
            raise self.fail((*path, "cycle", "index"), f"cycles '{c.name}' has {rows} cycles (index 0 … {rows - 1})")
        return TrimRef(source, self.where(path), cycle=CyclePick(c.name, c.index, c.phase))

    def pick(self, path: KeyPath, spec: schema.PickSpec, pname: str, dim: str) -> Pick:
        extra = dict(spec.model_extra or {})
        chosen = [k for k in SELECTORS if getattr(spec, k) is not None] + (["parameter"] if extra else [])
        if len(chosen) != 1:
            raise self.fail(path, "give exactly one of: parameter (or parameter_<unit>), special, designed, point")
        if extra:
            p = self.parameter_pick(path, extra, pname, dim)
            return Pick("parameter", p.value, allow_unstable=spec.allow_unstable, text=p.text)
        kind = chosen[0]
        value = getattr(spec, kind)
        if kind == "designed":
            value = self.designed_label((*path, "designed"), value)
        text = f"{kind} {value}" + (f" #{spec.index}" if kind == "special" and spec.index else "")
        return Pick(kind, value, index=spec.index, allow_unstable=spec.allow_unstable, text=text)

    def designed_label(self, path: KeyPath, value: str) -> str:
        for criterion, label, *_ in _CRITERIA:
            if value.strip().lower() in (criterion, label):
                return label
        known = ", ".join(f"'{label}'" for label in dict.fromkeys(c[1] for c in _CRITERIA))   # each label once
        raise self.fail(path, f"unknown designed point '{value}'; expected one of: {known}")

    def parameter_pick(self, path: KeyPath, values: dict, pname: str, dim: str) -> Pick:
        if len(values) != 1:
            raise self.fail(path, "give one parameter value, e.g. parameter_deg: 1.3")
        key, value = next(iter(values.items()))
        keypath = (*path, key)
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise self.fail(keypath, f"expected a finite number (got {value!r})")
        known = {"parameter": dim, pname: dim}
        if pname == "density":
            known["altitude"] = "length"
        name, factor, _ = self.quantity(keypath, key, known, "pick key")
        si = float(value) * factor
        if name == "altitude":
            if not -900.0 <= si <= 85_000.0:
                raise self.fail(keypath, "altitude outside the standard atmosphere (-900 m to 85 km)")
            si = float(density_from_altitude(si))
        return Pick("parameter", si, text=f"{key} = {value:g}")

    # ------------------------------------------------------------------------------------------

    def phase(self, path: KeyPath, spec: schema.PhaseSpec) -> PhaseSpec:
        given = [k for k in ("hold", "switch", "schedule") if getattr(spec, k) is not None]
        if len(given) != 1:
            raise self.fail(path, "a phase needs exactly one of: hold, switch, schedule")
        kind = given[0]
        trim = self.trim((*path, "switch"), spec.switch) if kind == "switch" else None
        sched = self.schedule((*path, "schedule"), spec.schedule) if kind == "schedule" else None
        until = tuple(self.end((*path, "until", k), k, v) for k, v in spec.until.items())
        cap, default_cap = spec.max_duration_s, "max_duration_s" not in spec.model_fields_set
        for cond in until:
            if cond.quantity != "time" or cond.value <= cap:
                continue
            if not default_cap:
                raise self.fail((*path, "until", cond.key), f"time_s = {cond.value:g} is longer than the phase's "
                                f"max_duration_s = {cap:g}: the phase would stop incomplete at max_duration_s; "
                                "raise max_duration_s or shorten time_s")
            cap = cond.value                  # the default cap never cuts a phase's own duration short
        return PhaseSpec(name=spec.name, kind=kind, until=until, max_duration_s=cap, settle_s=spec.settle_s,
                         trim=trim, schedule=sched, max_duration_default=default_cap)

    def end(self, path: KeyPath, key: str, value) -> EndCondition:
        direction = None
        if isinstance(value, dict):
            try:
                crossing = schema.CrossingSpec.model_validate(value)
            except ValidationError as exc:
                raise input_error_from_validation(exc, self.doc, ScenarioError, prefix=path) from None
            value, direction = crossing.value, crossing.direction
        elif isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise self.fail(path, f"expected a finite number or {{value: ..., direction: up|down|any}} "
                            f"(got {value!r})")
        if key == "time_s":
            if not schema.MIN_DURATION_S <= value <= MAX_DURATION_S or direction is not None:
                raise self.fail(path, f"time_s is the phase's duration: a positive number of seconds, at least "
                                f"{schema.MIN_DURATION_S:g} and at most {MAX_DURATION_S:g}")
            return EndCondition(key, "time", float(value), display=float(value))
        name, factor, _ = self.quantity(path, key, end_quantities(), "end condition", extra=("time_s",))
        return EndCondition(key, name, float(value) * factor, direction, float(value))

    def schedule(self, path: KeyPath, spec: schema.ScheduleSpec) -> ScheduleRef:
        if spec.table is not None:
            if spec.scenario or spec.result or spec.against != "time":
                raise self.fail(path, "a 'table' schedule is against time alone (against: time; no "
                                "scenario or result)")
            return self.table(path, spec.table)
        if spec.against == "time":
            raise self.fail((*path, "against"), "a branch schedule is against density or altitude; "
                            "give a 'table' for controls against time")
        source = self.source(path, spec)
        rng = None
        if spec.range is not None:
            lo, hi = sorted(float(v) for v in spec.range)
            if not lo < hi:
                raise self.fail((*path, "range"), "expected two different bounds [min, max]")
            rng = (lo, hi)
        return ScheduleRef(spec.against, self.where(path), source=source, range=rng)

    def table(self, path: KeyPath, table: dict) -> ScheduleRef:
        if "time_s" not in table:
            raise self.fail((*path, "table"), "a table needs a time_s column (s from the phase start)")
        times = [float(v) for v in table["time_s"]]
        if len(times) < 2 or any(b <= a for a, b in zip(times, times[1:], strict=False)) or times[0] < 0:
            raise self.fail((*path, "table", "time_s"), "expected at least two increasing times >= 0")
        columns = {}
        for key, values in table.items():
            if key == "time_s":
                continue
            name, factor, _ = self.quantity((*path, "table", key), key, airship_names().controls, "control")
            if len(values) != len(times):
                raise self.fail((*path, "table", key), f"expected {len(times)} values (as many as time_s)")
            columns[name] = tuple(float(v) * factor for v in values)
        if not columns:
            raise self.fail((*path, "table"), "a table needs at least one control column")
        return ScheduleRef("time", self.where(path), table_time=tuple(times), table=columns)

    def disturbances(self, spec: schema.DisturbanceSpec) -> Disturbances:
        gusts = tuple(Gust(g.start_s, g.duration_s, tuple(g.velocity_mps)) for g in spec.gusts)
        turb = spec.turbulence
        turbulence = None if turb is None else Turbulence(turb.intensity_mps, turb.scale_length_m, turb.seed,
                                                          turb.step_s)
        wind = tuple(spec.wind.velocity_mps) if spec.wind is not None else (0.0, 0.0, 0.0)
        return Disturbances(wind_mps=wind, gusts=gusts, turbulence=turbulence)


__all__ = ["is_simulation_document", "is_simulation_file", "load_simulation", "simulation_from_text"]
