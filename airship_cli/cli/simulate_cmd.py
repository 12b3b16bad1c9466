"""`airship simulate SCENARIO.yaml`: fly a designed maneuver in open loop and write it to HDF5."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from airship_cli.cli.common import (
    EXIT_INTERRUPTED,
    OutputOption,
    OverwriteOption,
    QuietOption,
    VerboseOption,
    app,
    check_verbosity,
    err_console,
    out_console,
    report_errors,
    styled,
)

STATUS_STYLE = {"ok": "green", "incomplete": "yellow", "failed": "bold red", "departed": "bold red"}


def _km(value: float) -> str:
    from airship_cli.cli.display import fmt  # numpy: loaded when a table is shown, not for --help

    return fmt(value / 1000.0) if math.isfinite(value) else "–"


def _departure(m: dict) -> str:
    """Scaled deviation from the trim, max and at the end (1 = the departure threshold)."""
    peak, tail = m.get("departure_max", math.nan), m.get("departure_end", math.nan)
    return "–" if not math.isfinite(peak) else f"{peak:.3g} / {tail:.3g}"


def phase_table(run) -> Table:
    """One row per phase: what it did and how it ended."""
    from airship_cli.cli.display import fmt

    table = Table(title=f"phases — {run.name}", title_justify="left")
    for column in ("phase", "kind", "duration [s]", "Δh [m]", "h end [m]", "ρ end [kg/m^3]",
                   "mean V [m/s]", "R fit [m]", "R trim [m]", "along [km]", "cross max [km]", "departure max/end",
                   "status"):
        table.add_column(column, justify="left" if column in ("phase", "kind", "status") else "right")
    for p in run.phases:
        m = p.metrics
        style = STATUS_STYLE.get(p.status, "")
        table.add_row(p.name, p.kind, fmt(m.get("duration", math.nan)),
                      fmt(m.get("altitude_change", math.nan)), fmt(m.get("altitude_end", math.nan)),
                      fmt(m.get("density_end", math.nan)), fmt(m.get("mean_airspeed", math.nan)),
                      fmt(m.get("radius_measured", math.nan)), fmt(m.get("radius_trim", math.nan)),
                      _km(m.get("along_track_distance", math.nan)), _km(m.get("lateral_excursion", math.nan)),
                      _departure(m),
                      styled(style, p.status))
    return table


def summary_lines(run) -> list:
    from airship_cli.cli.display import fmt

    lines = []
    for p in run.phases:
        m = p.metrics
        lines.append(f"{p.name}: t = {p.t_start:.1f} .. {p.t_end:.1f} s, ended by {p.end_reason}")
        fit, trim = m.get("radius_measured", math.nan), m.get("radius_trim", math.nan)
        if math.isfinite(fit) and math.isfinite(trim) and trim > 0:
            lines.append(f"{p.name}: turn radius from the ground track {fit:.1f} m vs V cos γ/ψ̇ of the trim "
                         f"{trim:.1f} m ({100 * (fit / trim - 1):+.2f} %)")
        lines.extend(f"{p.name}: {note}" for note in p.notes)
    m = run.metrics
    style = STATUS_STYLE.get(run.status, "")
    lines.append(styled(style, run.status, f": {run.message}"))
    lines.append(f"flight: {fmt(m.get('duration', math.nan))} s, altitude {fmt(m.get('altitude_start', math.nan))} "
                 f"→ {fmt(m.get('altitude_end', math.nan))} m, final density {fmt(m.get('density_end', math.nan))} "
                 f"kg/m^3, {_km(m.get('along_track_distance', math.nan))} km along the initial flight direction "
                 f"at the end, lateral excursion (cross-track) {_km(m.get('lateral_excursion', math.nan))} km, "
                 f"{_km(m.get('distance_end', math.nan))} km from the start at the end")
    return lines


def metric_lines(run) -> list[str]:
    """Every stored metric of every phase, SI with its unit (what -v adds)."""
    from airship_cli.simulation.summary import METRIC_UNITS

    return [f"{p.name}: {key} = {value:.6g} {METRIC_UNITS.get(key, '')}".rstrip()
            for p in run.phases for key, value in p.metrics.items()]


@app.command("simulate")
@report_errors
def simulate_command(
    scenario: Annotated[Path, typer.Argument(help="Simulation scenario YAML file (kind: simulation).",
                                             metavar="SIMULATION.yaml")],
    output: OutputOption = None,
    overwrite: OverwriteOption = False,
    quiet: QuietOption = False,
    verbose: VerboseOption = False,
) -> None:
    """Fly the scenario's phases in open loop (12-state model, ISA density); write HDF5 and a summary."""
    check_verbosity(verbose, quiet)
    from airship_cli.results.atomic import check_output

    console = out_console()
    if output is not None:  # refused before the flight's modules load and its trims are computed
        check_output(output, overwrite)
    from airship_cli.results.hdf5_sim import write_simulation
    from airship_cli.simulation import load_simulation, run_simulation

    sim = load_simulation(scenario)
    target = output if output is not None else Path(f"{sim.name}.h5")
    check_output(target, overwrite)
    result = run_simulation(sim)
    write_simulation(result, target, overwrite=overwrite)
    for warning in result.warnings:
        console.print(styled("yellow", "warning:", f" {warning}"))
    if not quiet:
        for run in result.runs.values():
            console.print(phase_table(run))
            for line in summary_lines(run) + (metric_lines(run) if verbose else []):
                console.print(line)
    console.print(f"wrote {target} ({result.elapsed_s:.2f} s)")
    if not result.complete:  # Ctrl-C: what was flown until then was written, marked incomplete
        err_console.print(f"interrupted: {target} holds the flight until then (marked incomplete)")
        raise typer.Exit(EXIT_INTERRUPTED)
    if any(run.status != "ok" for run in result.runs.values()):
        raise typer.Exit(1)
