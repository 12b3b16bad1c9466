"""`airship batch SCENARIOS|SWEEP ... -o DIR`: many scenario runs on Dask, resumable, with a summary."""

from __future__ import annotations

import contextlib
import math
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.table import Table

from airship_cli.cli.common import (
    EXIT_RUN_FAILED,
    app,
    check_verbosity,
    err_console,
    out_console,
    report_errors,
    styled,
)
from airship_cli.continuation.kinds import kind as kind_row
from airship_cli.errors import InputError

EXIT_INTERRUPTED = 130
STATUS_STYLE = {"ok": "green", "cached": "cyan", "failed": "bold red", "not run": "yellow"}


@contextlib.contextmanager
def _task_progress(console: Console, total: int, bar_enabled: bool, lines: bool) -> Iterator[object]:
    """A notify callback: a progress bar on a terminal, else one line per finished task (or nothing)."""
    if not bar_enabled:
        def line(outcome, done, n):
            if lines:
                console.print(f"[{done}/{n}] {outcome.name}: {outcome.status} ({outcome.elapsed_s:.2f} s)"
                              + (f" — {outcome.error}" if outcome.error else ""), markup=False)
        yield line
        return
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn  # a bar only

    columns = (TextColumn("[bold]tasks"), BarColumn(), MofNCompleteColumn(), TextColumn("{task.fields[last]}"),
               TimeElapsedColumn())
    with Progress(*columns, console=console, transient=True) as bar:
        task = bar.add_task("tasks", total=total, last="")

        def advance(outcome, done, n):
            bar.update(task, completed=done, last=f"{outcome.name}: {outcome.status}")
        yield advance


def _points_text(digest) -> str:
    if digest is None:
        return ""
    if hasattr(digest, "note"):
        return digest.note()
    from airship_cli.cli.display import fmt, to_display  # numpy: loaded when a batch's table is shown

    parts = []
    for p in digest.special_points:
        value, _ = to_display(p.parameter, digest.parameter_unit)
        parts.append(f"{p.kind if p.kind == p.name else f'{p.kind} {p.name}'} {fmt(value)}")
    return ", ".join(parts)


def tasks_table(report, error_width: int | None = 200) -> Table:
    table = Table(title=f"batch — {len(report.outcomes)} tasks in {report.out_dir}", title_justify="left")
    for name, justify in (("task", "left"), ("status", "left"), ("time (s)", "right"), ("points", "right"),
                          ("special points (at the parameter, display units)", "left"),
                          ("designed", "right"), ("error", "left")):
        table.add_column(name, justify=justify, overflow="fold")
    for outcome in report.outcomes:
        d = report.digests.get(outcome.name)
        style = STATUS_STYLE.get(outcome.status, "")
        points = getattr(d, "n_points", getattr(d, "n_samples", None))
        designed = getattr(d, "designed", None)
        table.add_row(outcome.name, styled(style, outcome.status), f"{outcome.elapsed_s:.2f}",
                      "–" if points is None else str(points), _points_text(d),
                      "–" if designed is None else str(len(designed)), outcome.error[:error_width])
    return table


def _value_text(value: float, si_unit: str) -> str:
    from airship_cli.cli.display import fmt, to_display

    if math.isnan(value):
        return "–"
    return fmt(to_display(value, si_unit)[0])


def envelope_table(report) -> Table:
    """Per sweep value: max |turn rate| and min |turn radius| among stable feasible (and feasible) trims."""
    keys = report.plan.sweep_keys
    table = Table(title="turn envelope — among stable feasible trims (feasible only in brackets)",
                  title_justify="left")
    for key in keys:
        table.add_column(key, justify="right")
    from airship_cli.batch.summary import continuation_rows  # h5py: loaded when a batch runs
    from airship_cli.cli.display import fmt, label

    digests = continuation_rows(report)
    unit = next((d.parameter_unit for d in digests if d is not None), "")
    pname = next((d.parameter_name for d in digests if d is not None), "parameter")
    for name in (label("turn_rate", "rad/s") + " max", f"at {label(pname, unit)}",
                 label("turn_radius", "m") + " min", f"at {label(pname, unit)} ", "stable feasible pts"):
        table.add_column(name, justify="right")
    for task, d in zip(report.plan.tasks, digests, strict=True):
        values = dict(task.values)
        row = [fmt(values[k]) if isinstance(values.get(k), int | float) else str(values.get(k, "")) for k in keys]
        if d is None:
            table.add_row(*row, "–", "–", "–", "–", "–")
            continue
        e = d.envelope
        rate, radius = (f"{_extreme_text(e[f], si)} ({_extreme_text(e[f + '_feasible'], si)})"
                        for f, si in (("max_turn_rate", "rad/s"), ("min_turn_radius", "m")))
        row += [rate, _value_text(e["max_turn_rate"].parameter, unit),
                radius, _value_text(e["min_turn_radius"].parameter, unit), str(d.n_stable_feasible)]
        table.add_row(*row)
    return table


def _extreme_text(extreme, si_unit: str) -> str:
    """An envelope value, or ``held at 0.8`` for a quantity held along the branch (no extreme to name)."""
    text = _value_text(extreme.value, si_unit)
    return f"held at {text}" if extreme.held else text


def _turns(digest) -> bool:
    """Whether a task's branches have a turning trim (a turn envelope means something)."""
    from airship_cli.batch.digest import TURN_RATE_FLOOR

    rates = [digest.envelope[f].value for f in ("max_turn_rate", "max_turn_rate_feasible")]
    return any(math.isfinite(r) and abs(r) > TURN_RATE_FLOOR for r in rates)


def sweep_points_table(report) -> Table:
    """Per sweep value: where each kind of special point lies on the task's branch (display units)."""
    from airship_cli.batch.summary import continuation_rows  # h5py: loaded when a batch runs
    from airship_cli.cli.display import fmt, label

    keys = report.plan.sweep_keys
    digests = continuation_rows(report)
    unit = next((d.parameter_unit for d in digests if d is not None), "")
    pname = next((d.parameter_name for d in digests if d is not None), "parameter")
    symbols = any(d is not None and d.is_airship for d in digests)
    table = Table(title=f"special points against {', '.join(keys)} — at {label(pname, unit, symbols)}",
                  title_justify="left")
    for key in keys:
        table.add_column(key, justify="right")
    kinds = list(dict.fromkeys(_column(p) for d in digests if d is not None for p in d.special_points))
    for kind in kinds:
        table.add_column(kind, justify="right", overflow="fold")
    for task, d in zip(report.plan.tasks, digests, strict=True):
        values = dict(task.values)
        row = [fmt(values[k]) if isinstance(values.get(k), int | float) else str(values.get(k, "")) for k in keys]
        for kind in kinds:
            found = [] if d is None else [p for p in d.special_points
                                          if _column(p) == kind]
            row.append(", ".join(_value_text(p.parameter, unit) + (f" ({p.criticality[:-8]})" if p.criticality
                                                                   else "") for p in found) or "–")
        table.add_row(*row)
    return table


def _column(point) -> str:
    """The sweep table's column of a special point: its kind, or its name for kinds told apart by
    name (``Kind.named``: saturations and events)."""
    return point.name if kind_row(point.kind).named else point.kind


def _default_output(paths: list[Path]) -> Path:
    return Path(paths[0].stem) if len(paths) == 1 else Path("batch")


def _check(console: Console, report, expected: dict, expected_path: Path) -> int:
    from airship_cli.batch.expected import check_report

    problems = check_report(report, expected)
    for name, found in problems.items():
        for problem in found:
            console.print(styled("bold red", "check failed:", f" {name}: {problem}"))
    checked = len(report.outcomes)
    console.print(f"checked {checked} task(s) against {expected_path}: "
                  f"{checked - len(problems)} match, {len(problems)} differ")
    return len(problems)


@app.command("batch")
@report_errors
def batch_command(
    inputs: Annotated[list[Path], typer.Argument(help="Scenario files and/or sweep files (base + vary).",
                                                 metavar="SCENARIO_OR_SWEEP...")],
    output: Annotated[Path | None, typer.Option(
        "-o", "--output", help="Folder of the result files and summary.h5 (default: the sweep's name, "
        "or ./batch).")] = None,
    workers: Annotated[int | None, typer.Option(
        "--workers", help="Workers of the local Dask cluster (default: one per core).")] = None,
    scheduler: Annotated[str | None, typer.Option(
        "--scheduler", help="Address of an existing Dask scheduler, tcp://host:port or tls://host:port (TLS "
        "from Dask's config). It receives the tasks pickled and its workers run them: trusted schedulers only."
    )] = None,
    tls_ca_file: Annotated[Path | None, typer.Option(
        "--tls-ca-file", help="With --scheduler tls://…: PEM file of the CA that signed the scheduler's "
        "certificate (default: Dask's TLS config, DASK_DISTRIBUTED__COMM__TLS__CA_FILE).")] = None,
    tls_cert: Annotated[Path | None, typer.Option(
        "--tls-cert", help="With --tls-ca-file: this client's PEM certificate (may hold the key too).")] = None,
    tls_key: Annotated[Path | None, typer.Option(
        "--tls-key", help="With --tls-cert: the PEM private key of the client certificate.")] = None,
    rerun: Annotated[bool, typer.Option("--rerun", help="Run every task again, even complete ones.")] = False,
    check: Annotated[Path | None, typer.Option(
        "--check", help="Check the results against an expected-results file (scenarios/expected.yaml).")] = None,
    write_expected: Annotated[Path | None, typer.Option(
        "--write-expected", help="Write an expected-results file from this batch's results.")] = None,
    overwrite: Annotated[bool, typer.Option(
        "--overwrite", help="Replace an existing --write-expected file.")] = False,
    quiet: Annotated[bool, typer.Option("-q", "--quiet", help="Print only the final line.")] = False,
    verbose: Annotated[bool, typer.Option(
        "-v", "--verbose", help="One line per finished task (no progress bar), errors in full.")] = False,
    no_code: Annotated[bool, typer.Option(
        "--no-code", help="Refuse scenarios that name Python code (model.function) instead of running it.")] = False,
) -> None:
    """Run many scenarios (or every combination of a sweep) on Dask; write one HDF5 file per task and
    summary.h5. A re-run skips tasks whose complete result exists and was made from the same inputs
    (tool version, scenario text, vehicle file, the scenarios and result files a flight uses)."""
    from airship_cli.batch import TlsFiles, plan_batch, run_batch
    from airship_cli.batch.expected import expected_from_report, load_expected
    from airship_cli.batch.expected import write_expected as write_entries
    from airship_cli.results.atomic import check_output
    from airship_cli.scenario.callables import CodePolicy, code_policy

    check_verbosity(verbose, quiet)
    console = out_console()
    if tls_ca_file is None and (tls_cert is not None or tls_key is not None):
        raise InputError("--tls-cert and --tls-key need --tls-ca-file (the CA of the scheduler's certificate)",
                         key="--tls-ca-file")
    tls = None if tls_ca_file is None else TlsFiles(tls_ca_file, tls_cert, tls_key)
    if write_expected is not None:  # a bad or existing target is told before the batch runs, not after
        check_output(write_expected, overwrite)
    expected = load_expected(check) if check is not None else None   # a missing --check file too
    with code_policy(CodePolicy.REFUSE if no_code else CodePolicy.IMPORT):
        plan = plan_batch(list(inputs))
    target = output if output is not None else _default_output(list(inputs))
    show_bar = console.is_terminal and not quiet and not verbose and not os.environ.get("CI")
    with _task_progress(console, len(plan.tasks), show_bar, lines=not quiet) as notify:
        report = run_batch(plan, target, workers=workers, scheduler=scheduler, rerun=rerun, notify=notify,
                           tls=tls)
    if not quiet:
        console.print(tasks_table(report, error_width=None if verbose else 200))
        from airship_cli.batch.summary import continuation_rows

        rows = [d for d in continuation_rows(report) if d is not None]
        if plan.sweep_keys and any(d.is_airship for d in rows) and any(_turns(d) for d in rows):
            console.print(envelope_table(report))
        elif plan.sweep_keys and rows:
            console.print(sweep_points_table(report))
    n_mismatch = _check(console, report, expected, check) if check is not None and expected is not None else 0
    if write_expected is not None:
        written = write_entries(expected_from_report(report), write_expected, overwrite=overwrite)
        console.print(f"wrote {written} ({len(report.digests)} scenario(s))")
    counts = ", ".join(f"{report.count(s)} {s}" for s in ("ok", "cached", "failed", "not run") if report.count(s))
    console.print(f"{len(plan.tasks)} task(s): {counts}; wrote {report.summary_path} ({report.elapsed_s:.1f} s, "
                  f"{report.cluster or 'nothing to run'})")
    if report.interrupted:
        err_console.print("[bold red]interrupted[/]: finished results are kept; run the same command again "
                          "to resume", markup=True)
        raise typer.Exit(EXIT_INTERRUPTED)
    if report.failed or n_mismatch:
        raise typer.Exit(EXIT_RUN_FAILED)
