"""Special points of a sweep against its swept key (`airship batch` summary): the Hopf locus as a curve.

For a sweep whose scenarios do not turn, a turn envelope would be zeros and infinities; what the
tasks have are their special points. Each kind (and event name) gives one curve per rank: the k-th
Hopf point of every task (by its parameter) joined across the swept values — the Hopf locus in the
(swept key, continuation parameter) plane, as a two-parameter continuation would draw it. Subcritical
Hopf points are filled, supercritical ones open.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from airship_cli.continuation.kinds import kind as kind_row
from airship_cli.plotting import style
from airship_cli.plotting.curves import fitting_legend
from airship_cli.plotting.palette import distinct_colours, distinct_markers, limit_style
from airship_cli.plotting.sweep_series import key_axis_label, key_values, sweep_series

TURN_RATE_FLOOR = 1e-6   # rad/s: a sweep with no |ψ̇| above this anywhere does not turn


def turns(summary: Any) -> bool:
    """Whether any task of the sweep has a turning trim (then its envelope is the summary to show)."""
    for field in ("max_turn_rate", "max_turn_rate_feasible"):
        rate = np.abs(np.asarray(summary.envelope.get(field, []), float))
        if np.any(np.isfinite(rate) & (rate > TURN_RATE_FLOOR)):
            return True
    return False


def _series(summary: Any) -> dict[tuple[str, str, int], list[tuple[int, float, str]]]:
    """(kind, name, rank) -> [(task row, parameter SI, criticality)] for every special point."""
    sp = summary.special_points
    tasks = np.asarray(sp.get("task", []), int)
    out: dict[tuple[str, str, int], list[tuple[int, float, str]]] = {}
    for row in sorted(set(tasks.tolist())):
        idx = np.flatnonzero(tasks == row)
        by_kind: dict[tuple[str, str], list[int]] = {}
        for i in idx:
            kind, name = str(sp["kind"][i]), str(sp["name"][i])
            by_kind.setdefault((kind, name if kind_row(kind).named else kind), []).append(int(i))
        for (kind, name), rows in by_kind.items():
            rows.sort(key=lambda i: float(sp["parameter"][i]))
            for rank, i in enumerate(rows):
                crit = str(sp["criticality"][i]) if "criticality" in sp else ""
                out.setdefault((kind, name, rank), []).append((row, float(sp["parameter"][i]), crit))
    return out


def _parameter_unit(summary: Any) -> str:
    units = [str(u) for u in np.atleast_1d(summary.special_points.get("parameter_unit", [])) if str(u)]
    return units[0] if units else "1"


def loci_figure(summary: Any, title: str, keys: list[str], x_name: str) -> Figure:
    """The parameter of every special point against the first swept key, one curve per kind and rank;
    a sweep over more keys: one such curve per combination of the further keys' values (its colour)."""
    x_si = np.asarray(summary.tasks["sweep_values"], float)[:, 0]
    x_unit = str(np.atleast_1d(summary.units.get("tasks/sweep_values", ["1"]))[0])
    p_unit = _parameter_unit(summary)
    names = np.atleast_1d(summary.tasks.get("parameter_name", [""]))
    p_name = next((str(n) for n in names if str(n)), "parameter")
    fig = style.new_figure(style.grid_height(1, 1))
    [ax] = style.grid(fig, 1, 1)
    groups = sweep_series(summary, np.ones(x_si.shape, dtype=bool))
    series = sorted(_series(summary).items())
    # every kind and limit its own colour and marker (two SAT limits share the kind's in the table: a limit
    # has its own look, the same in every figure)
    looks = [_look(kind, name) for (kind, name, _), _ in series]
    colours = distinct_colours([look[1] if rank == 0 else None for look, ((_, _, rank), _) in zip(looks, series,
                                                                                                 strict=True)])
    markers = distinct_markers([look[0] for look in looks])
    handles = []
    for g, (_, rows) in enumerate(groups):
        members = set(rows.tolist())
        for k, ((kind, name, rank), every) in enumerate(series):
            points = sorted((p for p in every if p[0] in members), key=lambda p: x_si[p[0]])
            if not points:
                continue
            colour = colours[k] if len(groups) == 1 else style.color(g)   # more keys: a colour per group
            _draw_locus(ax, keys[0], x_si, x_unit, p_unit, points, kind, name, rank, (colour, markers[k]),
                        "-" if rank == 0 or len(groups) == 1 else ":")
            if g == 0 or len(groups) > 1 and not any(h.get_label() == _what(kind, name, rank) for h in handles):
                tint = colour if len(groups) == 1 else "black"
                handles.append(Line2D([], [], color=tint, marker=markers[k], markeredgecolor="black",
                                      label=_what(kind, name, rank), **_fill(tint, [c for _, _, c in every])))
    if len(groups) > 1:   # the colours name the further keys' values
        handles += [Line2D([], [], color=style.color(g), lw=2.0, label=text) for g, (text, _) in enumerate(groups)]
    critical = [kind for kind, _, _ in _series(summary) if "lyapunov" in kind_row(kind).field_names()]
    if critical:   # kinds with a criticality (Hopf points: the first Lyapunov coefficient)
        handles.append(Line2D([], [], linestyle="none", marker=style.point_style(critical[0])[0],
                              markerfacecolor="white", markeredgecolor="black",
                              label=f"open: supercritical {kind_row(critical[0]).name}, filled: subcritical"))
    ax.set_xlabel(key_axis_label(keys[0], x_unit))
    ax.set_ylabel(style.axis_label(p_name, p_unit))
    fig.suptitle(f"{title}: special points against {keys[0]}" + (f", one line per {', '.join(keys[1:])}"
                                                                 if len(groups) > 1 else ""))
    if handles:
        fitting_legend(fig, handles)
    else:
        ax.text(0.5, 0.5, "no special points in any task", transform=ax.transAxes, ha="center", va="center")
    return fig


def _fill(colour: str, criticalities: list[str]) -> dict:
    """A locus's legend marker filled as its points are drawn (the key: open supercritical, filled
    otherwise): open when every point is supercritical, half open when some are, else filled."""
    open_ = [c == "supercritical" for c in criticalities]
    if open_ and all(open_):
        return {"markerfacecolor": "white"}
    if any(open_):
        return {"markerfacecolor": colour, "fillstyle": "left", "markerfacecoloralt": "white"}
    return {"markerfacecolor": colour}


def _look(kind: str, name: str) -> tuple[str, str]:
    """(marker, colour) a series prefers: a saturation its limit's own, another kind the table's."""
    return limit_style(name) if kind == "SAT" else style.point_style(kind)


def _what(kind: str, name: str, rank: int) -> str:
    row = kind_row(kind)
    return (name if row.named else row.locus_text) + (f" ({rank + 1})" if rank else "")


def _draw_locus(ax, key, x_si, x_unit, p_unit, points, kind, name, rank, look, line) -> None:
    colour, marker = look
    xs, _ = key_values(key, [x_si[r] for r, _, _ in points], x_unit)
    ys = style.display_values([p for _, p, _ in points], p_unit)
    ax.plot(xs, ys, line, color=colour, linewidth=1.4, label=f"_locus {kind} {name} {rank}")
    for (_, _, crit), px, py in zip(points, xs, ys, strict=True):
        ax.plot([px], [py], linestyle="none", marker=marker, markersize=6, markeredgecolor="black",
                markerfacecolor="white" if crit == "supercritical" else colour, markeredgewidth=0.6,
                label=f"_point {kind} {name} {crit}")
