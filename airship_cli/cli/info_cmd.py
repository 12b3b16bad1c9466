"""`airship info`: the version and what this installation ships."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

import airship_cli
from airship_cli.cli.common import VerboseOption, app, check_verbosity, report_errors


@app.command("info")
@report_errors
def info(
    quiet: Annotated[bool, typer.Option("-q", "--quiet", help="Print only the version.")] = False,
    verbose: VerboseOption = False,
) -> None:
    """Print the version, the compiled kernels in use and the shipped scenarios and vehicles."""
    from airship_cli.kernels.loader import describe
    from airship_cli.resources import scenarios_dir, shipped_scenarios, shipped_vehicles

    check_verbosity(verbose, quiet)
    typer.echo(f"airship {airship_cli.__version__}")
    if quiet:
        return
    if verbose:
        typer.echo(f"installed in {Path(__file__).resolve().parents[1]}")
    path, why = describe()
    typer.echo(f"kernels: {path} — {why}")   # a dash: a reason may hold parentheses of its own
    typer.echo("vehicles: " + (", ".join(shipped_vehicles()) or "(none)"))
    typer.echo(f"scenarios (in {scenarios_dir()}): " + (", ".join(shipped_scenarios()) or "(none)"))
