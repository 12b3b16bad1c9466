"""A rich progress display for continuation runs (only on a terminal)."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

from rich.console import Console

from airship_cli.units import si_label


@contextlib.contextmanager
def branch_progress(console: Console, scenario, enabled: bool) -> Iterator[object]:
    """Yield a progress callback ``(label, point)`` (None when disabled).

    The total is the scenario's ``max_points``, raised to the count when a branch passes it (the
    start point and located special points are points too): never "3001/3000"."""
    if not enabled:
        yield None
        return
    unit = si_label(scenario.parameter.quantity.dimension)
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn  # a bar only

    from airship_cli.cli.display import fmt, to_display  # the tables' module (rich.table): where a bar is shown

    columns = (TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
               TextColumn("{task.fields[status]}"), TimeElapsedColumn())
    with Progress(*columns, console=console, transient=True) as bar:
        tasks: dict[str, int] = {}
        counts: dict[str, int] = {}

        def callback(label: str, point) -> None:
            if label not in tasks:
                tasks[label] = bar.add_task(f"branch {label}", total=scenario.max_points, status="")
                counts[label] = 0
            counts[label] += 1
            value, shown = to_display(float(point.parameter), unit)
            status = "stable" if point.stable else "unstable"
            bar.update(tasks[label], completed=counts[label], total=max(scenario.max_points, counts[label]),
                       status=f"{scenario.parameter.name} = {fmt(value)} {shown}, {status}")

        yield callback
