"""Default figures of simulation results, in the manner of the paper's Figs. 10-11 and 13-14.

- ``trajectory``: 3-D flight path (x_E, y_E, h = -z_E), ground track and altitude profile;
- ``time_histories``: the attitude/velocity states and the controls against time, with the
  phase boundaries of each run.
"""

from __future__ import annotations

from collections.abc import Sequence

import mpl_toolkits.mplot3d  # noqa: F401  (registers the "3d" projection)
import numpy as np
from matplotlib.figure import Figure

from airship_cli.plotting import curves, style
from airship_cli.plotting.framing import MIN_SPAN_RESOLUTIONS, RESOLUTION_SI, resolution_span
from airship_cli.plotting.panels import ordered_union, panel_figure
from airship_cli.plotting.sources import Source, has

POSITIONS = ("x_E", "y_E", "z_E")
TRAJECTORY_HEIGHT_IN = 7.5
LABEL_NORTH = "x_E (north) [m]"
LABEL_EAST = "y_E (east) [m]"
LABEL_ALTITUDE = "h = −z_E [m]"


def _positions(src: Source) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    run = src.data
    north, _ = run.column("x_E")
    east, _ = run.column("y_E")
    down, _ = run.column("z_E")
    return (np.asarray(run.time, float), np.asarray(north, float), np.asarray(east, float),
            -np.asarray(down, float))


def _phase_starts(src: Source) -> list[tuple[int, str]]:
    """Sample index and name of the start of every phase after the first."""
    time = np.asarray(src.data.time, float)
    out = []
    for phase in src.data.phases[1:]:
        i = int(np.searchsorted(time, phase.t_start))
        if i < time.size:
            out.append((i, phase.name))
    return out


def _draw_run(axes, src: Source, color: str) -> None:
    ax3d, track, profile = axes
    t, north, east, h = _positions(src)
    ax3d.plot(north, east, h, color=color, linewidth=1.5, label=f"_run {src.label} xyh")
    track.plot(east, north, color=color, linewidth=1.5, label=f"_run {src.label} track")
    profile.plot(t, h, color=color, linewidth=1.5, label=f"_run {src.label} altitude")
    ax3d.plot([north[0]], [east[0]], [h[0]], marker="o", color=color, linestyle="none")
    track.plot([east[0]], [north[0]], marker="o", color=color, linestyle="none", label="_start")
    track.plot([east[-1]], [north[-1]], marker="s", color=color, markeredgecolor="black", linestyle="none",
               label="_end")
    ax3d.plot([north[-1]], [east[-1]], [h[-1]], marker="s", color=color, linestyle="none")
    profile.plot([t[-1]], [h[-1]], marker="s", color=color, markeredgecolor="black", linestyle="none",
                 label="_end")
    for i, name in _phase_starts(src):
        track.plot([east[i]], [north[i]], marker="D", markersize=5, color="black", linestyle="none",
                   label=f"_phase {name}")
        label = track.annotate(name, (east[i], north[i]), xytext=(6, -12), textcoords="offset points", fontsize=7,
                               bbox=dict(boxstyle="round,pad=0.15", facecolor="white", edgecolor="none", alpha=0.8))
        label.set_in_layout(False)
        ax3d.plot([north[i]], [east[i]], [h[i]], marker="o", markersize=4, color="black", linestyle="none")
    curves.draw_phases(profile, src, color, names=False)


def _equal_ground_spans(ax3d, srcs: Sequence[Source]) -> None:
    """North and east on one span (the larger, at least ten position resolutions) around their middles:
    a straight path with noise-level sideways drift (1e-8 m) is drawn straight, not magnified to jags."""
    north = np.concatenate([_positions(s)[1] for s in srcs])
    east = np.concatenate([_positions(s)[2] for s in srcs])
    spans = [float(np.ptp(v[np.isfinite(v)])) if np.isfinite(v).any() else 0.0 for v in (north, east)]
    half = 0.5 * max(*spans, MIN_SPAN_RESOLUTIONS * RESOLUTION_SI["m"])
    for values, set_lim in ((north, ax3d.set_xlim), (east, ax3d.set_ylim)):
        finite = values[np.isfinite(values)]
        mid = 0.5 * (float(finite.min()) + float(finite.max())) if finite.size else 0.0
        set_lim(mid - half, mid + half)


def _altitude_at_resolution(ax3d, profile, srcs: Sequence[Source]) -> None:
    """A flight whose altitude varies less than the position resolution (a level flight: 1e-8 m of
    rounding) is drawn on ten resolutions, in the profile (with its note) and on the 3-D path's height axis."""
    if not resolution_span(profile, RESOLUTION_SI["m"], "m"):
        return
    ax3d.set_zlim(*profile.get_ylim())


LABEL_GAP_PX = 8.0      # the least room between the 3-D panel's height label and the panels beside it


def _height_label_clear(fig, ax3d, beside: Sequence) -> None:
    """The 3-D panel's height label (mplot3d leaves it out of the box constrained layout places) clear of
    the panels ``beside`` it (their y labels): the space between the columns widened by the overlap until
    none is left, measured on the laid-out figure."""
    engine = fig.get_layout_engine()
    for _ in range(4):
        fig.draw_without_rendering()
        renderer = fig.canvas.get_renderer()
        right = ax3d.zaxis.label.get_window_extent(renderer).x1
        overlap = right + LABEL_GAP_PX - min(ax.get_tightbbox(renderer).x0 for ax in beside)
        if overlap <= 0.5:   # within half a pixel: the widening converges to 0 from above (it took every pass)
            return
        # both columns narrow; one pixel more than measured, so that one more pass confirms it
        engine.set(wspace=engine.get()["wspace"] + 2.0 * (overlap + 1.0) / fig.bbox.width)


def trajectory_figure(srcs: Sequence[Source], title: str) -> Figure:
    fig = style.new_figure(TRAJECTORY_HEIGHT_IN)
    spec = fig.add_gridspec(2, 2, width_ratios=(1.15, 1.0))
    ax3d = fig.add_subplot(spec[:, 0], projection="3d")
    track = fig.add_subplot(spec[0, 1])
    profile = fig.add_subplot(spec[1, 1])
    for i, src in enumerate(srcs):
        _draw_run((ax3d, track, profile), src, style.color(i))
    ax3d.set_xlabel(LABEL_NORTH)
    ax3d.set_ylabel(LABEL_EAST)
    ax3d.set_zlabel(LABEL_ALTITUDE, labelpad=14)   # clear of tick labels as long as 21059.14
    ax3d.set_title("flight path")
    _equal_ground_spans(ax3d, srcs)
    _altitude_at_resolution(ax3d, profile, srcs)
    ax3d.set_aspect("equalxy")
    ax3d.set_box_aspect(None, zoom=0.88)
    track.set_xlabel(LABEL_EAST)
    track.set_ylabel(LABEL_NORTH)
    track.set_aspect("equal", adjustable="datalim")
    track.set_title("ground track (● start, ◆ phase change, ■ end)")
    profile.set_xlabel("t [s]")
    profile.set_ylabel(LABEL_ALTITUDE)
    gusts = ", shaded: gust" if any(s.gusts for s in srcs) else ""
    profile.set_title(f"altitude profile (dotted: phase change{gusts}, ■ end)")
    fig.suptitle(f"{title}: position trajectories")
    curves.legend(fig, srcs, [style.color(i) for i in range(len(srcs))])
    _height_label_clear(fig, ax3d, (track, profile))
    return fig


def simulation_figures(srcs: Sequence[Source], title: str) -> dict[str, Figure]:
    """The default set for simulated runs."""
    figures: dict[str, Figure] = {}
    if all(has(s, q) for s in srcs for q in POSITIONS):
        figures["trajectory"] = trajectory_figure(srcs, title)
    names = ordered_union([[n for n in s.data.state_names if n not in POSITIONS] for s in srcs]
                          + [s.data.control_names for s in srcs])
    if names:
        figures["time_histories"] = panel_figure(srcs, "time", names, f"{title}: state and control histories",
                                                 ncols=3, collapse=True)
    return figures
