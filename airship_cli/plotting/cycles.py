"""Figures of limit cycles (issue 16), in MATCONT's manner:

- ``amplitude``: for every state that oscillates, the open-loop equilibria the cycles surround
  (same fixed controls, stable solid, unstable dashed; black) against the parameter and the
  cycles' max/min envelope (stable solid, unstable dashed; infeasible cycles grey), with the Hopf
  point and the LPC/PD/NS points of the cycles; the normal form's predicted amplitude about each
  cycle's mid-range dotted (cycles from a Hopf point); the constrained branch (whose controls vary) faint;
  a record without equilibria (an older file) draws the constrained trims as before;
- ``orbits``: a few cycles of the branch in the plane of the two states that oscillate most
  (relative to their range), and the same cycles against time over one period.

Figures are :class:`matplotlib.figure.Figure` objects (no pyplot state); the caller saves them.
"""

from __future__ import annotations

import re

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from airship_cli.plotting.curves import fitting_legend
from airship_cli.plotting.framing import frame_window
from airship_cli.plotting.style import (
    INFEASIBLE_COLOR,
    LINE_WIDTH,
    STABLE_STYLE,
    UNSTABLE_STYLE,
    axis_label,
    color,
    display_values,
    grid,
    grid_height,
    new_figure,
    point_style,
    symbol,
    unit_label,
)

CYCLE_COLOR = "#2ca02c"
EQUILIBRIA_COLOR = "k"
TRIMS_ALPHA = 0.2   # the constrained branch, faint: its controls vary, the cycles' do not
N_ORBITS = 6


def _runs(mask: np.ndarray):
    """(start, stop) of the runs of equal values of ``mask``, overlapping by one point."""
    edges = np.flatnonzero(np.diff(mask.astype(int))) + 1
    bounds = [0, *edges.tolist(), mask.size]
    for a, b in zip(bounds[:-1], bounds[1:], strict=True):
        yield a, min(b + 1, mask.size), bool(mask[a])


def _oscillating(record) -> list[int]:
    b = record.branch
    amp = np.asarray(b.amplitude)
    scale = 1.0 + np.abs(np.asarray(b.state_max)).max(axis=0)
    return [k for k in range(amp.shape[1]) if amp[:, k].max() > 1e-9 * scale[k]]


def _styled_lines(ax, x, y, stable, feasible, colour) -> None:
    for a, z, ok in _runs(np.asarray(stable, dtype=bool)):
        for c, d, fe in _runs(np.asarray(feasible[a:z], dtype=bool)):
            ax.plot(x[a:z][c:d], y[a:z][c:d], STABLE_STYLE if ok else UNSTABLE_STYLE, lw=LINE_WIDTH,
                    color=colour if fe else INFEASIBLE_COLOR)


def amplitude_figure(record, trims, title: str) -> Figure:
    """The envelope figure of one branch of cycles over its open-loop equilibria, with the trims
    ``trims`` (a TrimBranch) it came from faint."""
    b = record.branch
    states = _oscillating(record) or list(range(len(b.state_names)))
    symbols = bool(trims.control_names)
    fig = new_figure(grid_height(len(states), 2))
    fig.suptitle(f"{title}: cycles {record.name} from {record.source} (max/min envelope)")
    px_cycles = display_values(b.parameter, record.parameter_unit)
    px_trims = display_values(trims.parameter, trims.parameter_unit)
    eq = record.equilibria
    px_eq = None if eq is None else display_values(eq.parameter, record.parameter_unit)
    hopf = hopf_point(record, trims)
    hopf_mark, hopf_colour = point_style("H")
    for ax, k in zip(grid(fig, len(states), 2), states, strict=True):
        unit = record.state_units[k]
        name = b.state_names[k]
        trim_index = list(trims.state_names).index(name) if name in trims.state_names else None
        if trim_index is not None and eq is None:
            _styled_lines(ax, px_trims, display_values(trims.states[:, trim_index], unit), trims.stable,
                          np.ones(len(trims), dtype=bool), color(0))
        if eq is not None:
            _styled_lines(ax, px_eq, display_values(eq.states[:, k], unit), eq.stable,
                          np.ones(len(eq), dtype=bool), EQUILIBRIA_COLOR)
        for key in ("state_max", "state_min"):
            _styled_lines(ax, px_cycles, display_values(getattr(b, key)[:, k], unit), b.stable, b.feasible,
                          CYCLE_COLOR)
        for sp in b.special_points:
            mark, colour = point_style(sp.kind)   # LPC, PD, NS: rows of the table of kinds
            for key in ("state_max", "state_min"):
                ax.plot(px_cycles[sp.index], display_values(getattr(b, key)[sp.index, k], unit), mark,
                        color=colour, ms=6)
        if hopf is not None and trim_index is not None:   # the Hopf trim the cycles are born at
            ax.plot(display_values(hopf.parameter, trims.parameter_unit),
                    display_values(hopf.states[trim_index], unit), hopf_mark, color=hopf_colour, ms=8,
                    mec="black", mew=0.8, zorder=5)
        frame_window(ax, px_cycles, display_values(np.r_[b.state_max[:, k], b.state_min[:, k]], unit))   # the cycles
        _predicted(ax, px_cycles, b, k, unit)
        if trim_index is not None and eq is not None:
            _faint(ax, px_trims, display_values(trims.states[:, trim_index], unit))
        ax.set_xlabel(axis_label(b.parameter_name, record.parameter_unit, symbols))
        ax.set_ylabel(axis_label(name, unit, symbols))
    fitting_legend(fig, _amplitude_handles(record, eq is not None, hopf, symbols))
    return fig


_SOURCE = re.compile(r"^(?:(?P<branch>[^:]+):)?H(?P<number>\d*)$")


def hopf_point(record, trims):
    """The located Hopf point of ``trims`` the cycles start from (``source`` ``main:H1``: the first H of
    branch main), or None (cycles from a flight, or a file without it)."""
    match = _SOURCE.match(record.source.strip())
    if match is None or (match["branch"] or "main") != trims.name:
        return None
    hopfs = [p for p in trims.special_points if p.kind == "H"]
    number = int(match["number"] or 1)
    return hopfs[number - 1] if 0 < number <= len(hopfs) else None


def _amplitude_handles(record, with_equilibria: bool, hopf, airship: bool) -> list[Line2D]:
    """The legend of the amplitude figure: what each line style, colour and marker is."""
    lines = []
    if with_equilibria:
        lines += [Line2D([], [], color=EQUILIBRIA_COLOR, ls=STABLE_STYLE,
                         label="equilibria at the Hopf controls, stable" if airship else "equilibria, stable"),
                  Line2D([], [], color=EQUILIBRIA_COLOR, ls=UNSTABLE_STYLE, label="… unstable")]
    lines += [Line2D([], [], color=CYCLE_COLOR, ls=STABLE_STYLE, label="cycles: max and min, stable"),
              Line2D([], [], color=CYCLE_COLOR, ls=UNSTABLE_STYLE, label="… unstable"),
              Line2D([], [], color=INFEASIBLE_COLOR, ls=STABLE_STYLE, label="… infeasible")]
    if airship or not with_equilibria:   # a generic model's branch is its equilibria: drawn once
        lines.append(Line2D([], [], color=color(0), alpha=1.0 if not with_equilibria else 0.35, lw=LINE_WIDTH,
                            label="constrained trims" + (" (controls vary)" if with_equilibria else "")))
    if record.branch.normal_form is not None:
        lines.append(Line2D([], [], color=PREDICTED_COLOR, ls=":", lw=1.4,
                            label="normal form at the Hopf point: predicted amplitude about each cycle's mid-range"))
    if hopf is not None:
        mark, colour = point_style("H")
        lines.append(Line2D([], [], ls="none", marker=mark, color=colour, mec="black", mew=0.8, ms=8,
                            label=f"{record.source.split(':')[-1]}: the Hopf point the cycles start from"))
    for kind in dict.fromkeys(sp.kind for sp in record.branch.special_points):
        mark, colour = point_style(kind)
        lines.append(Line2D([], [], ls="none", marker=mark, color=colour, ms=6, label=kind))
    return lines


PREDICTED_COLOR = "#9467bd"


def _predicted(ax, x, branch, k: int, unit: str) -> None:
    """The normal form's amplitude of state ``k`` about each cycle's mid-range, dotted over the computed max and
    min (they meet near the Hopf point, where the prediction holds); within the axes the cycles set."""
    predicted = branch.predicted_amplitude
    if predicted is None:
        return
    xlim, ylim = ax.get_xlim(), ax.get_ylim()
    middle = 0.5 * (branch.state_max[:, k] + branch.state_min[:, k])
    for sign in (1.0, -1.0):
        ax.plot(x, display_values(middle + sign * predicted[:, k], unit), ":", lw=1.4, color=PREDICTED_COLOR)
    ax.set_xlim(xlim)
    ax.set_ylim(ylim)


def _faint(ax, x, y) -> None:
    """The constrained trims, faint and within the axes the equilibria and cycles set."""
    xlim, ylim = ax.get_xlim(), ax.get_ylim()
    ax.plot(x, y, "-", lw=LINE_WIDTH, color=color(0), alpha=TRIMS_ALPHA)
    ax.set_xlim(xlim)
    ax.set_ylim(ylim)


def _picked(n: int) -> np.ndarray:
    return np.unique(np.linspace(0, n - 1, min(N_ORBITS, n)).round().astype(int))


def orbits_figure(record, title: str, symbols: bool = True) -> Figure:
    """A few cycles in the plane of the two states that oscillate most (in display units), and the
    first of them against time."""
    b = record.branch
    states = _oscillating(record)
    shown = [float(np.nanmax(display_values(np.asarray(b.amplitude)[:, k], record.state_units[k])))
             for k in range(len(b.state_names))]   # amplitudes as people read them (deg, m/s …)
    order = sorted(states or range(len(b.state_names)), key=lambda k: -shown[k])
    i, j = (order + order)[:2] if len(order) == 1 else order[:2]
    fig = new_figure(grid_height(2, 2))
    fig.suptitle(f"{title}: cycles {record.name} in phase space and over one period")
    plane, times = grid(fig, 2, 2)
    time_unit = " s" if symbols else ""   # the airship's time is in seconds; a generic model's has no unit
    for c, row in enumerate(_picked(len(b))):
        U = b.profiles[row]
        lam = display_values(b.parameter[row], record.parameter_unit)
        style = STABLE_STYLE if b.stable[row] else UNSTABLE_STYLE
        unit = unit_label(record.parameter_unit)
        label = (f"{symbol(b.parameter_name, symbols)} = {float(lam):.4g}{'' if unit == '-' else ' ' + unit}, "
                 f"T = {b.period[row]:.4g}{time_unit}")
        plane.plot(display_values(U[:, i], record.state_units[i]), display_values(U[:, j], record.state_units[j]),
                   style, color=color(c), lw=1.2, label=label)
        times.plot(b.node_times[row] * b.period[row], display_values(U[:, i], record.state_units[i]), style,
                   color=color(c), lw=1.2)
    plane.set_xlabel(axis_label(b.state_names[i], record.state_units[i], symbols))
    plane.set_ylabel(axis_label(b.state_names[j], record.state_units[j], symbols))
    fitting_legend(fig, plane.get_lines())   # below the panels: never over an orbit
    times.set_xlabel("t [s]" if symbols else "t")   # a generic model declares no time unit: t, unitless
    times.set_ylabel(axis_label(b.state_names[i], record.state_units[i], symbols))
    return fig


def cycle_figures(result, title: str) -> dict[str, Figure]:
    """``cycles_<name>`` and ``orbits_<name>`` for every branch of cycles of a ContinuationResult."""
    figures: dict[str, Figure] = {}
    for name, record in result.cycles.items():
        source = record.source.split(":")[0]
        trims = result.branches.get(source) or next(iter(result.branches.values()))   # flight: the main branch
        figures[f"cycles_{name}"] = amplitude_figure(record, trims, title)
        figures[f"orbits_{name}"] = orbits_figure(record, title, bool(trims.control_names))
    return figures
