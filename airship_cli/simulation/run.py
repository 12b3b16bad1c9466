"""Fly a simulation scenario: initial trim, then each phase with one solver call (paper §5, Fig. 12)."""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass, field
from datetime import UTC, datetime

import numpy as np

from airship_cli import __version__
from airship_cli.continuation.threads import one_blas_thread
from airship_cli.errors import ScenarioError
from airship_cli.model.atmosphere import altitude_from_density, density_from_altitude, isa_density
from airship_cli.model.names import CONTROL_NAMES, CONTROL_UNITS, STATE12_NAMES, STATE12_UNITS, Z_E
from airship_cli.simulation import controls as laws
from airship_cli.simulation.disturbances import gust_function, max_step_plan
from airship_cli.simulation.integrate import ALTITUDE_RANGE, INTERRUPTED, PhaseRun, integrate_phase
from airship_cli.simulation.interrupt import sigint_stops
from airship_cli.simulation.result import PhaseRecord, SimulationResult, SimulationRun
from airship_cli.simulation.rhs import compiled_rhs, make_rhs, reference_rhs
from airship_cli.simulation.samples import run_metrics, sampled_columns
from airship_cli.simulation.spec import PhaseSpec, Simulation
from airship_cli.simulation.summary import DEPARTED, limit_notes, phase_metrics, saturation_notes, schedule_notes
from airship_cli.simulation.trims import Trim, resolve_schedule, resolve_trim


@dataclass
class _Flight:
    """What carries over from one phase to the next."""

    t: float
    y: np.ndarray
    vehicle: object
    controls: tuple
    trim: Trim | None
    airspeed0: float
    warnings: list[str] = field(default_factory=list)
    next_sample: int = 0          # the next index of the output grid k / sample_rate_hz to emit


def _input_error(where, message: str) -> ScenarioError:
    return ScenarioError(message, source=where.source, key=where.key, line=where.line)


def _altitude_of_trim(sim: Simulation, trim: Trim) -> float:
    """The altitude of the trim's density; a density outside the flown atmosphere is an input error."""
    lo, hi = ALTITUDE_RANGE
    try:
        altitude = float(altitude_from_density(trim.density))
    except ValueError:
        altitude = math.nan
    if not lo <= altitude <= hi:
        rho_lo, rho_hi = (float(density_from_altitude(h)) for h in (hi, lo))
        raise _input_error(sim.initial_trim.where, f"the trim's density {trim.density:.6g} kg/m^3 is outside the "
                           f"standard atmosphere flown ({rho_lo:.4g} .. {rho_hi:.4g} kg/m^3, altitude {lo:g} m .. "
                           f"{hi / 1000:g} km); give initial.altitude_m to fly the trim at another altitude")
    return altitude


def initial_state(sim: Simulation, trim: Trim, warnings: list[str]) -> np.ndarray:
    """Trim's 8 states, heading, position and altitude (from the trim's density unless given), + offsets.

    An initial altitude outside the standard atmosphere flown (from the trim's density or after a z_E
    offset) is a :class:`ScenarioError` naming the key."""
    altitude = sim.altitude_m if sim.altitude_m is not None else _altitude_of_trim(sim, trim)
    if sim.altitude_m is not None:
        rho = float(density_from_altitude(altitude))
        if abs(rho / trim.density - 1.0) > 1e-6:
            warnings.append(f"the initial altitude {altitude:g} m has density {rho:.5g} kg/m^3 but the trim is "
                            f"at {trim.density:.5g} kg/m^3: the flight does not start in trim")
    y = np.concatenate([trim.states, [sim.heading_rad, sim.position_m[0], sim.position_m[1], -altitude]])
    for name, value in sim.offset.items():
        y[STATE12_NAMES.index(name)] += value
    lo, hi = ALTITUDE_RANGE
    if not lo <= -y[Z_E] <= hi:
        where = sim.offset_where.get("z_E", sim.initial_trim.where)
        raise _input_error(where, f"the initial altitude after the offset is {-y[Z_E]:.6g} m (z_E = {y[Z_E]:.6g} m), "
                           f"outside the standard atmosphere flown ({lo:g} m .. {hi / 1000:g} km)")
    return y


def _rhs(sim: Simulation, flight: _Flight, vehicle, law: laws.Law):
    """The flight's right-hand side: one compiled call in still air or a steady wind, the compiled model
    around Python gust and law closures with gusts, or its numpy execution (``integrator.rhs: reference``)."""
    if sim.integrator.rhs == "reference":      # the loader refuses disturbances with it
        return reference_rhs(vehicle, law)
    gusts = gust_function(sim.disturbances, flight.airspeed0)
    if gusts is None:
        return compiled_rhs(vehicle.params, law.vector, sim.disturbances.wind_mps)
    return make_rhs(vehicle.params, law, sim.disturbances.wind_mps, gusts)


def _plan(phase: PhaseSpec, flight: _Flight):
    """(raw law table, vehicle, reference trim, schedule) of a phase."""
    if phase.kind == "hold":
        return laws.constant_table(flight.controls), flight.vehicle, flight.trim, None
    if phase.kind == "switch":
        trim, warnings = resolve_trim(phase.trim)
        flight.warnings.extend(f"phase {phase.name}: {w}" for w in warnings)
        return laws.constant_table(trim.controls), trim.vehicle, trim, None
    schedule = resolve_schedule(phase.schedule)
    vehicle = schedule.vehicle or flight.vehicle
    return laws.schedule_table(schedule, flight.t, flight.controls), vehicle, None, schedule


def _fly_phase(sim: Simulation, phase: PhaseSpec, flight: _Flight, stop: threading.Event | None = None):
    table, vehicle, trim, schedule = _plan(phase, flight)
    limits = laws.bounds(vehicle, sim.saturate)
    raw, law = laws.raw_law(table), laws.applied_law(table, limits)
    rhs = _rhs(sim, flight, vehicle, law)
    max_step = max_step_plan(sim.disturbances, sim.integrator.max_step_s)
    dt = 1.0 / sim.sample_rate_hz
    run = integrate_phase(rhs, flight.t, flight.y, phase.until, phase.max_duration_s, dt, sim.integrator,
                          max_step, law, vehicle, first_sample=flight.next_sample,
                          cap_is_default=phase.max_duration_default, stop=stop)
    next_sample = round(float(run.t[-1]) / dt) + 1 if run.t.size else flight.next_sample
    columns = sampled_columns(run, raw, law, vehicle, sim.disturbances, flight.airspeed0)
    metrics, notes = phase_metrics(run.t, run.y, flight.y, run.y_end, flight.t, run.t_end, phase.settle_s,
                                   phase.kind, trim, schedule)
    notes += saturation_notes(columns.control_names, columns.saturated) + limit_notes(vehicle, run.y)
    if schedule is not None and schedule.against != "time":
        flown = columns.density if schedule.against == "density" else -run.y[:, Z_E]
        notes += schedule_notes(schedule, np.append(flown, _axis_value(schedule.against, run.y_end)))
    record = PhaseRecord(name=phase.name, kind=phase.kind, t_start=flight.t, t_end=run.t_end,
                         end_reason=run.reason, status=run.status, metrics=metrics, notes=tuple(notes))
    end_controls = law(run.t_end, -run.y_end[Z_E], _axis_value("density", run.y_end))
    return record, run, columns, _Flight(run.t_end, run.y_end, vehicle, end_controls,
                                         trim if phase.kind != "schedule" else None, flight.airspeed0,
                                         flight.warnings, next_sample)


def _axis_value(against: str, y: np.ndarray) -> float:
    return isa_density(-y[Z_E]) if against == "density" else -y[Z_E]


@one_blas_thread
def run_simulation(sim: Simulation) -> SimulationResult:
    """Fly every phase in turn; a failed or incomplete phase ends the flight (status and message say so).

    The status is ``ok``, ``incomplete`` or ``failed`` (of the phase that ended the flight), or
    ``departed`` when every phase ended as planned but one left its trim (see ``summary.departure_note``).
    Ctrl-C while flying ends the flight at the solver's next step: the result holds what was flown,
    with ``complete`` = False and ``incomplete_reason`` = "interrupted" (see :mod:`.interrupt`)."""
    started = time.perf_counter()
    warnings: list[str] = []
    trim, found = resolve_trim(sim.initial_trim)
    warnings.extend(f"initial: {w}" for w in found)
    y0 = initial_state(sim, trim, warnings)
    flight = _Flight(0.0, y0, trim.vehicle, tuple(trim.controls), trim, float(trim.states[0]), warnings)
    records, runs, pieces = [], [], []
    status, message = "ok", "every phase reached its end condition"
    with sigint_stops(threading.Event()) as stop:
        for i, phase in enumerate(sim.phases):
            record, run, columns, flight = _fly_phase(sim, phase, flight, stop)
            records.append(record)
            runs.append(run)
            pieces.append(columns)
            ended = _ended(sim, i, run, stop.is_set())
            if ended is not None:
                status, message = ended
                break
    message += _verdicts(records)
    if status == "ok" and any(r.metrics.get("departure_end", 0.0) > DEPARTED for r in records):
        status = "departed"     # every phase ended as planned, but the aircraft left its trim (exit 1)
    result_run = _assemble(sim, records, runs, pieces, y0, status, message)
    return SimulationResult(
        scenario_name=sim.name, scenario_text=sim.text, vehicle_text=getattr(trim.vehicle, "source_text", ""),
        tool_version=__version__, created_utc=datetime.now(UTC).isoformat(timespec="seconds"),
        runs={sim.name: result_run}, warnings=tuple(dict.fromkeys(flight.warnings)),
        elapsed_s=time.perf_counter() - started, complete=not stop.is_set(),
        incomplete_reason="interrupted" if stop.is_set() else "")


def _ended(sim: Simulation, i: int, run: PhaseRun, interrupted: bool) -> tuple[str, str] | None:
    """(status, message) of a flight that ends after its phase ``i``, or None when it goes on."""
    if run.status == "ok" and not interrupted:
        return None
    reason = run.reason if run.reason == INTERRUPTED or not interrupted else f"{run.reason}; {INTERRUPTED}"
    message = f"phase {sim.phases[i].name}: {reason}"
    skipped = [p.name for p in sim.phases[i + 1:]]
    if skipped:
        message += f"; not flown: {', '.join(skipped)}"
    return (run.status if run.status != "ok" else "incomplete"), message


def _verdicts(records) -> str:
    """What the phases' notes say about feasibility, in one line for the file's message."""
    checks = (("controls saturated", "saturated"), ("departed from its trim", "departs from the trim"),
              ("left the state limits", "exceeds its limit"), ("flew an infeasible branch", "is infeasible"))
    parts = []
    for text, marker in checks:
        names = [r.name for r in records if any(marker in note for note in r.notes)]
        if names:
            parts.append(f"{text}: {', '.join(names)}")
    return "; " + "; ".join(parts) if parts else ""


def _assemble(sim, records, runs: list[PhaseRun], pieces, y0, status, message) -> SimulationRun:
    first = pieces[0]
    time_ = np.concatenate([r.t for r in runs])
    states = np.vstack([r.y for r in runs]).reshape(-1, 12)
    controls = np.vstack([p.controls for p in pieces]).reshape(-1, len(CONTROL_NAMES))
    outputs = np.vstack([p.outputs for p in pieces]).reshape(-1, len(first.output_names))
    metrics = run_metrics(states, y0, runs[-1].y_end, runs[-1].t_end)
    if not math.isfinite(metrics.get("duration", math.nan)):
        metrics["duration"] = 0.0
    return SimulationRun(name=sim.name, time=time_, state_names=tuple(STATE12_NAMES),
                         state_units=tuple(STATE12_UNITS), states=states, control_names=tuple(CONTROL_NAMES),
                         control_units=tuple(CONTROL_UNITS), controls=controls, output_names=first.output_names,
                         output_units=first.output_units, outputs=outputs, phases=tuple(records), status=status,
                         message=message, metrics=metrics)
