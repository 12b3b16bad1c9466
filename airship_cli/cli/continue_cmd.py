"""`airship continue SCENARIO.yaml`: continue a maneuver's branch of trims and write it to HDF5."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated

import typer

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


def _print_result(console, result, verbose: bool, limits=()) -> None:
    """Each branch's summary and tables, then its cycles and curves (numpy: loaded here, not for --help)."""
    from airship_cli.cli.curves_display import curve_summary_line, probe_summary_line
    from airship_cli.cli.cycles_display import cycles_summary_line
    from airship_cli.cli.display import (
        branch_statistics_line,
        branch_summary_line,
        designed_table,
        intervals_table,
        special_points_table,
    )

    for branch in result.branches.values():
        console.print(branch_summary_line(branch, limits))
        if verbose:
            console.print(branch_statistics_line(branch))
        console.print(special_points_table(branch))
        console.print(intervals_table(branch))
        if branch.control_names:
            console.print(designed_table(branch))
    for record in result.cycles.values():
        console.print(cycles_summary_line(record))
    for curve in result.curves.values():
        console.print(curve_summary_line(curve))
    for probe in getattr(result, "probes", {}).values():
        console.print(probe_summary_line(probe, limits))


@app.command("continue")
@report_errors
def continue_command(
    scenario: Annotated[Path, typer.Argument(help="Scenario YAML file.", metavar="SCENARIO.yaml")],
    output: OutputOption = None,
    overwrite: OverwriteOption = False,
    quiet: QuietOption = False,
    verbose: VerboseOption = False,
) -> None:
    """Continue the scenario's branch of trims; locate folds, Hopf and branch points; write HDF5."""
    check_verbosity(verbose, quiet)
    from airship_cli import api
    from airship_cli.cli.progress import branch_progress
    from airship_cli.results.atomic import check_output

    console = out_console()
    if output is not None:  # refused before the scenario is validated and its start searched
        check_output(output, overwrite)
    loaded = api.load_scenario(scenario)
    target = output if output is not None else Path(f"{loaded.name}.h5")
    check_output(target, overwrite)
    show_progress = console.is_terminal and not quiet and not os.environ.get("CI")
    with branch_progress(console, loaded, enabled=show_progress) as progress:
        result = api.run_continuation(loaded, progress=progress)
    api.write_result(result, target, overwrite=overwrite)
    for warning in result.warnings:
        console.print(styled("yellow", "warning:", f" {warning}"))
    if not quiet:
        _print_result(console, result, verbose, getattr(loaded, "limits", ()))
    console.print(f"wrote {target} ({result.elapsed_s:.2f} s)")
    if result.incomplete_reason == "max_wall":   # a branch used up continuation.max_wall_s: like max_points
        err_console.print(f"warning: a branch used up its wall-clock budget (continuation.max_wall_s): {target} "
                          "holds the points computed until then (marked incomplete, stop reason MAX_WALL)")
    elif not result.complete:  # Ctrl-C: the points computed so far were written, marked incomplete
        err_console.print(f"interrupted: {target} holds the points computed until then (marked incomplete)")
        raise typer.Exit(EXIT_INTERRUPTED)
