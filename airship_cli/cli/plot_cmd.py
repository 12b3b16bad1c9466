"""`airship plot RESULT.h5 ...`: bifurcation diagrams, trajectories and chosen quantities as images."""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Annotated

import typer

from airship_cli.cli.common import app, check_verbosity, err_console, report_errors
from airship_cli.errors import InputError

FORMATS = ("png", "svg", "pdf")


def _split(values: list[str] | None) -> list[str]:
    """``--y V --y alpha,beta`` -> ``["V", "alpha", "beta"]``."""
    return [part.strip() for value in values or [] for part in value.split(",") if part.strip()]


def _limits(text: str | None, option: str) -> tuple[float, float] | None:
    """``--xlim 0.05,0.2`` -> (0.05, 0.2); a clear InputError naming the option for anything else."""
    if text is None:
        return None
    try:
        lo, hi = (float(part) for part in text.split(","))
    except ValueError:
        raise InputError(f"expected LO,HI: two numbers in the axis's display units (e.g. 0.05,0.2), "
                         f"got '{text}'", key=option) from None
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise InputError(f"expected finite LO < HI, got '{text}'", key=option)
    return lo, hi


def _as_path(output: str | None) -> tuple[Path | None, bool]:
    """(-o as a path, whether it names a folder): a trailing ``/`` means a folder, existing or not."""
    if output is None:
        return None, False
    return Path(output), output.endswith(("/", os.sep)) or Path(output).is_dir()


def _format(fmt: str | None, output: Path | None, is_folder: bool = False) -> str:
    suffix = output.suffix.lstrip(".").lower() if output is not None and not is_folder else ""
    if fmt is not None and fmt.lower() not in FORMATS:
        raise InputError(f"unknown format '{fmt}'; use one of {', '.join(FORMATS)}", key="--format")
    if fmt and suffix in FORMATS and suffix != fmt.lower():
        raise InputError(f"--format {fmt} contradicts the output file's suffix .{suffix}", key="--format")
    return (fmt or (suffix if suffix in FORMATS else "png")).lower()


def _one_target(output: Path | None, default_name: str, fmt: str, is_folder: bool = False) -> Path:
    if output is None:
        return Path(f"{default_name}.{fmt}")
    if is_folder:
        return _create(output) / f"{default_name}.{fmt}"
    has_suffix = output.suffix.lstrip(".").lower() in FORMATS
    target = output if has_suffix else output.with_name(f"{output.name}.{fmt}")
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.is_dir():
        raise InputError("the output folder does not exist", source=str(parent))
    return target


def _folder(output: Path | None, count: int) -> Path:
    folder = output if output is not None else Path(".")
    if folder.suffix.lstrip(".").lower() in FORMATS or folder.is_file():
        raise InputError(f"-o must be a folder for the default set ({count} figures); choose one figure "
                         "with --figure or --y to write a single file", source=str(folder))
    return _create(folder)


def _create(folder: Path) -> Path:
    """The folder -o names, made (with its parents) when it does not exist yet."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot create the output folder: {exc.strerror or exc}", source=str(folder)) from None
    return folder


def _check_targets(targets: list[Path], overwrite: bool) -> None:
    """Before any image is written: none exists unless --overwrite, and every folder takes new files."""
    from airship_cli.results.atomic import check_output

    for target in targets:
        check_output(target, overwrite)
        parent = target.parent if str(target.parent) else Path(".")
        if not os.access(parent, os.W_OK | os.X_OK):
            raise InputError("the output folder is not writable", source=str(parent))


@app.command("plot")
@report_errors
def plot_command(
    results: Annotated[list[Path], typer.Argument(help="Result files of `continue`/`simulate`.")],
    output: Annotated[str | None, typer.Option(
        "-o", "--output", help="Folder for the default set (default: .), or file for one figure.")] = None,
    x: Annotated[str | None, typer.Option(
        "--x", help="Quantity on the x axis (default: the parameter, or time).")] = None,
    y: Annotated[list[str] | None, typer.Option(
        "--y", help="Quantity to plot against x; repeat or comma-separate (cycles: period, "
                   "amplitude_<state>).")] = None,
    figure: Annotated[str | None, typer.Option(
        "--figure", help="Write only this figure of the default set.")] = None,
    branch: Annotated[list[str] | None, typer.Option(
        "--branch", help="Plot only these branches/runs; repeatable.")] = None,
    fmt: Annotated[str | None, typer.Option(
        "--format", help="png, svg or pdf (default: the -o suffix, else png).")] = None,
    overwrite: Annotated[bool, typer.Option("--overwrite", help="Replace existing images.")] = False,
    quiet: Annotated[bool, typer.Option("-q", "--quiet", help="Print nothing (the exit code tells).")] = False,
    verbose: Annotated[bool, typer.Option("-v", "--verbose", help="Also print each figure's title.")] = False,
    xlim: Annotated[str | None, typer.Option(
        "--xlim", metavar="LO,HI", help="x-axis limits of every panel, in the units the axis is labelled in "
        "(deg, kg/m³, s …), e.g. --xlim=-1,1.")] = None,
    ylim: Annotated[str | None, typer.Option(
        "--ylim", metavar="LO,HI", help="y-axis limits of every panel, in the units the axis is labelled in; "
        "best with --figure or --y.")] = None,
) -> None:
    """Plot result files: the default figures for their content, or chosen quantities overlaid."""
    from airship_cli.plotting import default_figures, quantity_figure, save_figure
    from airship_cli.results.hdf5_sim import read_any

    check_verbosity(verbose, quiet)
    limits = {"xlim": _limits(xlim, "--xlim"), "ylim": _limits(ylim, "--ylim")}
    names = _split(y)
    if x is not None and not names:
        raise InputError("--x needs at least one --y", key="--x")
    if figure is not None and names:
        raise InputError("--figure chooses from the default set; it cannot be combined with --y",
                         key="--figure")
    output, is_folder = _as_path(output)
    fmt = _format(fmt, output, is_folder)
    loaded = [read_any(path) for path in results]
    for path, result in zip(results, loaded, strict=True):
        if not getattr(result, "complete", True):
            err_console.print(f"warning: {path} is incomplete ({result.incomplete_reason}): it holds the points "
                              "computed until then")
    labels = [path.stem for path in results] if len(results) > 1 else None
    prefix = results[0].stem if len(results) == 1 else "overlay"
    select = _split(branch) or None
    if names:
        fig = quantity_figure(loaded, x, names, labels, select, **limits)
        xname = x or ("time" if hasattr(loaded[0], "runs") else "parameter")
        jobs = [(fig, _one_target(output, f"{prefix}_{'-'.join(names)}_vs_{xname}", fmt, is_folder))]
    else:
        figures = default_figures(loaded, labels, select, **limits)
        if not figures:
            raise InputError("the files hold nothing to plot (no branch or run with data)")
        if figure is not None:
            if figure not in figures:
                raise InputError(f"unknown figure '{figure}'; this file gives: {', '.join(figures)}",
                                 key="--figure")
            jobs = [(figures[figure], _one_target(output, f"{prefix}_{figure}", fmt, is_folder))]
        else:
            folder = _folder(output, len(figures))
            jobs = [(f, folder / f"{prefix}_{key}.{fmt}") for key, f in figures.items()]
    _check_targets([target for _, target in jobs], overwrite)
    for fig, target in jobs:
        title = fig._suptitle.get_text().replace(r"$\dot{\psi}$", "ψ̇") if fig._suptitle is not None else ""
        written = save_figure(fig, target, fmt, overwrite=overwrite)
        if not quiet:
            typer.echo(f"wrote {written}" + (f": {title}" if verbose and title else ""))
