"""A grid of panels, one quantity each, against a common x: the building block of most figures.

Branches are drawn with their stability/feasibility styling and special points; simulated runs
as plain histories with their phase boundaries when x is time.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from airship_cli.plotting import curves, style
from airship_cli.plotting.framing import FLAT, resolution_span, shown_resolution, steady_span
from airship_cli.plotting.sources import BRANCH, CYCLES, EIGEN, Source, has, quantity


def _panel(ax, srcs: Sequence[Source], xname: str | None, yname: str, first_row: bool) -> set[str]:
    kinds: set[str] = set()
    ylabel = None
    xlabel = None
    shown = None
    labelled: set = set()
    for i, src in enumerate(srcs):
        xn = xname or src.default_x
        if not (has(src, yname) and has(src, xn)):
            continue
        x = quantity(src, xn, "--x")
        y = quantity(src, yname, "--y")
        shown = y
        xlabel, ylabel = xlabel or x.label, ylabel or y.label
        if src.kind == BRANCH and (x.name in EIGEN or y.name in EIGEN):
            kinds |= curves.draw_eigenvalues(ax, src, x, y, style.color(i))
        elif src.kind in (BRANCH, CYCLES):   # a branch of cycles: styled as a branch, its LPC/PD/NS marked
            kinds |= curves.draw_branch(ax, src, x, y, style.color(i), style.marker(i))
            kinds |= curves.draw_points(ax, src, x, y, labelled)
        else:
            curves.draw_run(ax, src, x, y, style.color(i), style.marker(i))
            curves.draw_end(ax, x, y, style.color(i))
            kinds.add("end")
            if x.name == "time":
                curves.draw_phases(ax, src, style.color(i), names=first_row and i == 0)
                kinds |= {"gust"} if src.gusts else set()
    if ylabel is None:
        ax.text(0.5, 0.5, f"no {yname} stored", transform=ax.transAxes, ha="center", va="center")
    ax.set_xlabel(xlabel or "")
    ax.set_ylabel(ylabel or yname)
    if not _steady_axis(ax) and shown is not None:   # noise-level (1e-8 deg): on a minimum span, said so
        resolution_span(ax, shown_resolution(shown), shown.label.partition(" [")[2].rstrip("]"))
    return kinds




def _steady_axis(ax) -> bool:
    """Show a constant quantity (e.g. p = r = 0 to rounding) as a flat line around its value (True)."""
    steady = steady_span(*ax.dataLim.intervaly)
    if steady is not None:
        ax.set_ylim(*steady)
    return steady is not None


def constant_value(srcs: Sequence[Source], name: str) -> tuple[float, str] | None:
    """(value, axis label) when ``name`` has one value (to FLAT) in every source that has it, else None."""
    found, label = [], ""
    for src in srcs:
        if not has(src, name):
            continue
        q = quantity(src, name)
        values = np.asarray(q.values, float)
        values = values[np.isfinite(values)]
        if values.size == 0:
            return None
        found.append(values)
        label = label or q.label
    if not found:
        return None
    every = np.concatenate(found)
    lo, hi = float(every.min()), float(every.max())
    if hi - lo > FLAT * max(1.0, abs(lo), abs(hi)):
        return None
    return (0.0 if abs(lo) < FLAT else 0.5 * (lo + hi)), label


def collapse_constants(srcs: Sequence[Source], ynames: Sequence[str]) -> tuple[list[str], list[str]]:
    """(names that vary, notes ``β [deg] = −25`` for those constant in every source) for a default figure.

    A figure keeps at least one panel: when everything is constant, nothing is collapsed."""
    keep, notes = [], []
    for name in ynames:
        const = constant_value(srcs, name)
        if const is None:
            keep.append(name)
        else:
            value, label = const
            sym, _, unit = label.partition(" [")
            unit = unit.rstrip("]")
            notes.append(f"{sym} = {value:.6g}" + (f" {unit}" if unit not in ("", "-") else ""))
    if not keep:
        return list(ynames), []
    return keep, (["(constant: " + ", ".join(notes) + ")"] if notes else [])


def panel_figure(srcs: Sequence[Source], xname: str | None, ynames: Sequence[str], title: str,
                 ncols: int, collapse: bool = False) -> Figure:
    """Figure with one panel per name of ``ynames`` (x: ``xname`` or each source's own default).

    ``collapse``: quantities constant in every source get no panel but a note in the legend."""
    notes: list[str] = []
    if collapse:
        ynames, notes = collapse_constants(srcs, ynames)
    ncols = max(1, min(ncols, len(ynames)))
    fig = style.new_figure(style.grid_height(len(ynames), ncols))
    axes = style.grid(fig, len(ynames), ncols)
    kinds: set[str] = set()
    for k, (ax, yname) in enumerate(zip(axes, ynames, strict=True)):
        kinds |= _panel(ax, srcs, xname, yname, first_row=k < ncols)
    fig.suptitle("\n".join([title, *notes]))      # the note on a line of its own under the title
    curves.legend(fig, srcs, [style.color(i) for i in range(len(srcs))], kinds)
    return fig


def ordered_union(lists: Sequence[Sequence[str]]) -> list[str]:
    """Names in order of first appearance across ``lists``."""
    out: list[str] = []
    for names in lists:
        out += [n for n in names if n not in out]
    return out
