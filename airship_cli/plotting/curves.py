"""Drawing primitives shared by every figure: styled branch curves, special points, phases, legends.

Every data line carries a label beginning with ``_`` (so that no automatic legend shows it) that
says what it is: ``_curve <source> <quantity> <first>:<stop>`` for a run of branch points
``first..stop`` (the last one shared with the next run so that the curve stays connected),
``_run <source> <quantity>`` for a simulated history and ``_point <kind> <name>`` for a special
point. Tests and tools read the figures back through these labels.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.lines import Line2D

from airship_cli.continuation.kinds import kind as kind_row
from airship_cli.continuation.kinds import kinds
from airship_cli.plotting import style
from airship_cli.plotting.labels import LABEL_GID
from airship_cli.plotting.phase_labels import PHASE_LABEL_GID
from airship_cli.plotting.sources import Quantity, Source, point_value


def runs(stable: np.ndarray, feasible: np.ndarray) -> list[tuple[int, int, bool, bool]]:
    """Maximal runs ``[first, stop)`` of equal (stable, feasible) flags."""
    stable = np.asarray(stable, dtype=bool)
    feasible = np.asarray(feasible, dtype=bool)
    n = stable.size
    if n == 0:
        return []
    code = stable.astype(np.int8) * 2 + feasible.astype(np.int8)
    cuts = [0, *(np.flatnonzero(np.diff(code)) + 1).tolist(), n]
    return [(a, b, bool(stable[a]), bool(feasible[a])) for a, b in zip(cuts[:-1], cuts[1:], strict=True)]


def draw_branch(ax, source: Source, x: Quantity, y: Quantity, color: str, marker: str | None = None) -> set[str]:
    """A branch as runs: stable solid, unstable dashed; infeasible runs thin and grey.

    Returns the styles used (``stable``, ``unstable``, ``infeasible``) for the legend.
    """
    branch = source.data
    n = len(x.values)
    used: set[str] = set()
    for first, stop, stable, feasible in runs(branch.stable, branch.feasible):
        used |= {"stable" if stable else "unstable"} | (set() if feasible else {"infeasible"})
        end = min(stop + 1, n)          # share the next run's first point: no gap in the curve
        ax.plot(x.values[first:end], y.values[first:end],
                linestyle=style.STABLE_STYLE if stable else style.UNSTABLE_STYLE,
                color=color if feasible else style.INFEASIBLE_COLOR,
                linewidth=style.LINE_WIDTH if feasible else style.INFEASIBLE_WIDTH,
                marker=marker, markevery=max(1, (end - first) // 4) if marker else None, markersize=4,
                label=f"_curve {source.label} {y.name} {first}:{stop}", zorder=3 if feasible else 2)
    return used | draw_fixed_density_only(ax, source, x, y)


def draw_fixed_density_only(ax, source: Source, x: Quantity, y: Quantity) -> set[str]:
    """A pale band under the runs of trims stable at fixed density but not with the altitude mode."""
    only = np.asarray(getattr(source.data, "stable_fixed_density_only", ()), dtype=bool)
    if not only.any():
        return set()
    for first, stop, flagged, _ in runs(only, np.ones_like(only)):
        if flagged:
            ax.plot(x.values[first:stop], y.values[first:stop], color=style.FIXED_DENSITY_ONLY_COLOR,
                    linewidth=style.FIXED_DENSITY_ONLY_WIDTH, alpha=0.45, solid_capstyle="butt", zorder=1,
                    label=f"_fixed_density_only {source.label} {y.name} {first}:{stop}")
    return {"fixed_density_only"}


CRITICALITY = {"subcritical": "sub", "supercritical": "super"}


def point_text(point) -> str:
    """A marker's text: the name for kinds told apart by name (events: ``Kind.named``), else the
    kind; a point with a criticality (a Hopf point's first Lyapunov coefficient) says it: "H sub"."""
    if kind_row(point.kind).named:
        return point.name or point.kind
    crit = CRITICALITY.get(getattr(point, "criticality", "") or "")
    return f"{point.kind} {crit}" if crit else point.kind


def draw_points(ax, source: Source, x: Quantity, y: Quantity, labelled: set | None = None) -> set[str]:
    """Special points of a branch as markers with text labels; returns the kinds drawn.

    ``labelled`` (shared by the sources of one panel) holds the labels already written: the same
    label at the same place (to 1e-6 of the values) is written once, however many files show it."""
    branch = source.data
    drawn: set[str] = set()
    labelled = set() if labelled is None else labelled
    for point in branch.special_points:
        px = x.to_shown([point_value(branch, point, x.name)])[0]
        py = y.to_shown([point_value(branch, point, y.name)])[0]
        if not (np.isfinite(px) and np.isfinite(py)):
            continue
        marker, color = style.point_style(point.kind)
        ax.plot([px], [py], linestyle="none", marker=marker, markersize=7, markerfacecolor=color,
                markeredgecolor="black", markeredgewidth=0.6, zorder=5,
                label=f"_point {point.kind} {point.name}")
        drawn.add(point.kind)
        key = (point_text(point), float(f"{px:.6g}"), float(f"{py:.6g}"))
        if key in labelled:
            continue
        labelled.add(key)
        label = ax.annotate(point_text(point), (px, py), xytext=(4, 4), textcoords="offset points",
                            fontsize=7, zorder=6, gid=LABEL_GID)
        label.set_in_layout(False)      # placed after the layout (labels.separate_labels): keep it fixed
    return drawn


def draw_eigenvalues(ax, source: Source, x: Quantity, y: Quantity, color: str) -> set[str]:
    """Eigenvalue columns (a root locus) as dots: filled where the trim is stable, open where not."""
    xs, ys = np.broadcast_arrays(np.asarray(x.values, float).reshape(len(x.values), -1),
                                 np.asarray(y.values, float).reshape(len(y.values), -1))
    stable = np.asarray(source.data.stable, bool)
    for rows, fill, kind in ((stable, color, "stable"), (~stable, "none", "unstable")):
        if rows.any():
            ax.plot(xs[rows].ravel(), ys[rows].ravel(), linestyle="none", marker="o", markersize=2.5,
                    markerfacecolor=fill, markeredgecolor=color, markeredgewidth=0.6,
                    label=f"_eigen {source.label} {y.name} {kind}")
    if y.name == "eig_real":
        ax.axhline(0.0, color="black", linewidth=0.8, zorder=1)
    if x.name == "eig_real":
        ax.axvline(0.0, color="black", linewidth=0.8, zorder=1)
    return {"eigen_stable", "eigen_unstable"}


def draw_run(ax, source: Source, x: Quantity, y: Quantity, color: str, marker: str | None = None) -> None:
    ax.plot(x.values, y.values, color=color, linewidth=1.5, label=f"_run {source.label} {y.name}",
            marker=marker, markevery=max(1, len(x.values) // 8) if marker else None, markersize=4)


GUST_COLOR = "#9ecae1"


def draw_phases(ax, source: Source, color: str, names: bool) -> None:
    """Dotted vertical lines at the start of every phase after the first, the gust windows shaded and
    the end of the flight marked (time axes only); phase names above the axes, off the curves."""
    phases = source.data.phases
    for i, phase in enumerate(phases):
        if i > 0:
            ax.axvline(phase.t_start, color=color, linestyle=":", linewidth=1.0, zorder=1,
                       label=f"_phase {phase.name}")
        if names:
            ax.text(phase.t_start, 1.01, f" {phase.name}", transform=ax.get_xaxis_transform(),
                    ha="left", va="bottom", fontsize=7, color=color, clip_on=False, gid=PHASE_LABEL_GID)
    for start, end in source.gusts:
        ax.axvspan(start, end, color=GUST_COLOR, alpha=0.35, linewidth=0, zorder=0, label="_gust")


def draw_end(ax, x: Quantity, y: Quantity, color: str) -> None:
    """The last sample of a flight: a square marker."""
    xs, ys = np.asarray(x.values, float), np.asarray(y.values, float)
    if xs.size and np.isfinite(xs[-1]) and np.isfinite(ys[-1]):
        ax.plot([xs[-1]], [ys[-1]], linestyle="none", marker="s", markersize=5, markerfacecolor=color,
                markeredgecolor="black", markeredgewidth=0.6, zorder=5, label="_end")


_STYLE_HANDLES = (
    ("stable", dict(color="black", linestyle=style.STABLE_STYLE, label="stable")),
    ("unstable", dict(color="black", linestyle=style.UNSTABLE_STYLE, label="unstable")),
    ("infeasible", dict(color=style.INFEASIBLE_COLOR, linewidth=style.INFEASIBLE_WIDTH,
                        label="infeasible (limits violated)")),
    ("fixed_density_only", dict(color=style.FIXED_DENSITY_ONLY_COLOR, linewidth=style.FIXED_DENSITY_ONLY_WIDTH,
                                alpha=0.45, label="stable only at fixed ρ (altitude mode unstable)")),
    ("end", dict(color="black", linestyle="none", marker="s", markersize=5, label="end of the flight")),
    ("gust", dict(color=GUST_COLOR, linewidth=6, alpha=0.6, label="gust window")),
    ("eigen_stable", dict(color="black", linestyle="none", marker="o", markersize=4,
                          label="eigenvalue, stable trim")),
    ("eigen_unstable", dict(color="black", linestyle="none", marker="o", markersize=4, markerfacecolor="none",
                            label="eigenvalue, unstable trim")),
)
LEGEND_COLUMNS = 5      # the legend sits outside the axes, below them, in rows of this many entries


def legend(fig, srcs: Sequence[Source], colors: Sequence[str], used: set[str] = frozenset()) -> None:
    """One legend for the whole figure, outside and below the axes: sources by colour (and marker
    beyond ten), then the line styles and markers used.

    ``used`` holds the branch styles (stable, unstable, infeasible) and point kinds drawn.
    """
    handles = []
    branch_styles = bool(used & {"stable", "unstable", "infeasible"})
    if len(srcs) > 1 or not branch_styles:
        handles += [Line2D([], [], color=c, linewidth=style.LINE_WIDTH, marker=style.marker(i), label=s.label)
                    for i, (s, c) in enumerate(zip(srcs, colors, strict=True))]
    handles += [Line2D([], [], **kwargs) for key, kwargs in _STYLE_HANDLES if key in used]
    for row in _kinds_used(used):
        handles.append(Line2D([], [], linestyle="none", marker=row.marker, markerfacecolor=row.color,
                              markeredgecolor="black", markeredgewidth=0.6, label=row.legend_text))
    if handles:
        fitting_legend(fig, handles)


def _kinds_used(used: set[str]) -> list:
    """The rows of the table of kinds drawn (in its order), then those of other kinds drawn."""
    styles = {key for key, _ in _STYLE_HANDLES}
    rows = [row for row in kinds() if row.label in used]
    known = {row.label for row in rows}
    return rows + [kind_row(label) for label in sorted(used - styles - known)]


def fitting_legend(fig, handles) -> None:
    """The legend in as many columns (at most LEGEND_COLUMNS) as fit the figure's width: never clipped."""
    renderer = fig.canvas.get_renderer()
    width = fig.get_window_extent(renderer).width
    for ncols in range(min(len(handles), LEGEND_COLUMNS), 0, -1):
        legend = fig.legend(handles=handles, loc="outside lower center", ncols=ncols, frameon=False)
        if ncols == 1 or legend.get_window_extent(renderer).width <= 0.98 * width:
            return
        legend.remove()

