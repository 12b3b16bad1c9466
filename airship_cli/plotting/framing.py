"""What an axes frames: the data a figure is about, not everything it also draws.

- :func:`frame_window`: the x window of the data a figure is about (the cycles of a cycle figure)
  padded, the y range of every line inside that window (the part of the branch around them);
- :func:`frame_y`: a y range around given values (the curves and codimension-2 points of a
  two-parameter diagram), only ever narrowing what autoscaling chose;
- :func:`resolution_span`: a channel that varies less than a physical resolution (noise-level
  lateral states of a longitudinal flight, ~1e-8 deg) drawn on a minimum span, said so on the axis;
- :func:`apply_limits`: the limits a user asks for (``airship plot --xlim/--ylim``, display units).

Plotting never computes results: these only read what the axes or the records already hold.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

import numpy as np
from matplotlib.text import Annotation

from airship_cli.display_names import to_display
from airship_cli.plotting.box_place import place_box, place_labels
from airship_cli.plotting.style import display_values
from airship_cli.plotting.sweep_overlay import sweep_locus

WINDOW_PAD = 0.35      # the cycles' window widened by this fraction of its width on each side
Y_PAD = 0.08           # y ranges widened by this fraction of their height on each side
FLAT_NOTE_GID = "below-resolution-note"

# The smallest variation of a channel worth showing (SI): a tenth of what a flight-test sensor
# resolves (1e-3 deg, 1e-3 deg/s, 1 mm/s, 1 cm). A channel varying less is noise-level.
RESOLUTION_SI = {"rad": np.radians(1e-3), "rad/s": np.radians(1e-3), "m/s": 1e-3, "m": 1e-2}
MIN_SPAN_RESOLUTIONS = 10.0   # a below-resolution channel is drawn on ten resolutions
FLAT = 1e-9   # values varying less than this fraction of their magnitude (at least 1) are rounding noise


def _finite(values) -> np.ndarray:
    v = np.asarray(values, dtype=float).ravel()
    return v[np.isfinite(v)]


def padded(lo: float, hi: float, pad: float, floor: float = 0.0) -> tuple[float, float]:
    """(lo, hi) widened by ``pad`` of its width on each side (a zero width: by ``floor``, else 1)."""
    width = hi - lo
    margin = pad * width if width > 0 else (floor or max(1.0, abs(lo)) * 0.05)
    return lo - margin, hi + margin


def _data_lines(ax) -> list:
    """The axes' lines in data coordinates (not an axvline's phase boundary, in axes coordinates)."""
    return [line for line in ax.get_lines() if line.get_transform() == ax.transData]


def frame_window(ax, x_values, y_values=None, pad: float = WINDOW_PAD) -> None:
    """x: the span of ``x_values`` widened by ``pad`` on each side (no further than any line is drawn);
    y: the range of every line's points inside that x window (padded by Y_PAD). With ``y_values`` (the
    cycles' max and min): their range, and the other lines' points in the window only as far as one
    such range beyond it (the branch around the cycles, not a far equilibrium at -90 deg)."""
    x = _finite(x_values)
    if x.size == 0:
        return
    lo, hi = padded(float(x.min()), float(x.max()), pad)
    drawn = _finite(np.concatenate([np.asarray(line.get_xdata(), dtype=float).ravel() for line in _data_lines(ax)]
                                   or [x]))
    lo, hi = max(lo, min(float(drawn.min()), float(x.min()))), min(hi, max(float(drawn.max()), float(x.max())))
    ax.set_xlim(lo, hi)
    y = _window_y(ax, lo, hi)
    core = _finite(y_values) if y_values is not None else np.empty(0)
    if core.size:
        c_lo, c_hi = padded(float(core.min()), float(core.max()), 1.0)
        y = np.concatenate([core, y[(y >= c_lo) & (y <= c_hi)]])
    if y.size:
        ax.set_ylim(*padded(float(y.min()), float(y.max()), Y_PAD))


def _window_y(ax, lo: float, hi: float) -> np.ndarray:
    """The y of every point of the axes' lines with lo <= x <= hi."""
    ys = [np.empty(0)]
    for line in _data_lines(ax):
        lx = np.asarray(line.get_xdata(), dtype=float)
        ly = np.asarray(line.get_ydata(), dtype=float)
        if lx.shape == ly.shape and lx.size:
            ys.append(ly[(lx >= lo) & (lx <= hi) & np.isfinite(ly)])
    return np.concatenate(ys)


def frame_y(ax, y_values, pad: float = Y_PAD) -> None:
    """y: the range of ``y_values`` padded, when that is narrower than the current limits."""
    y = _finite(y_values)
    if y.size == 0:
        return
    lo, hi = padded(float(y.min()), float(y.max()), pad)
    now_lo, now_hi = ax.get_ylim()
    ax.set_ylim(max(lo, min(now_lo, now_hi)), min(hi, max(now_lo, now_hi)))


def shown_resolution(quantity) -> float:
    """RESOLUTION_SI of a drawn quantity's unit in the units it is drawn in (0: no resolution known)."""
    res = RESOLUTION_SI.get(quantity.si_unit)
    if res is None:
        return 0.0
    zero, one = quantity.to_shown(np.array([0.0, res]))
    return float(abs(one - zero))


def steady_span(lo: float, hi: float) -> tuple[float, float] | None:
    """The frame of values from ``lo`` to ``hi`` that vary less than FLAT of their magnitude (at least 1):
    rounding noise, drawn flat around their middle on ±10 % of it (at least ±1); None when they vary more."""
    scale = max(abs(lo), abs(hi))
    if not (np.isfinite(lo) and np.isfinite(hi)) or hi - lo > FLAT * max(1.0, scale):
        return None
    mid = 0.0 if scale < FLAT else 0.5 * (lo + hi)
    half = max(1.0, 0.1 * abs(mid))
    return mid - half, mid + half


def _flat_note(ax, text: str, axis: str) -> None:
    x, y, ha, va, rotation = (0.5, 0.97, "center", "top", 0) if axis == "y" else (0.99, 0.5, "right", "center", 90)
    ax.text(x, y, text, transform=ax.transAxes, ha=ha, va=va, rotation=rotation, fontsize=7, color="0.35",
            gid=FLAT_NOTE_GID)


def minimum_span(ax, values, shown_resolution: float, unit_text: str, axis: str = "y") -> bool:
    """An axis (``axis``: "x" or "y") whose ``values`` vary less than ``shown_resolution`` (display units;
    0: none known) is drawn on MIN_SPAN_RESOLUTIONS of it around their mean; values varying less than FLAT
    of their magnitude (rounding noise, e.g. a Hopf line mu = 1 to 1e-11) on :func:`steady_span`. Either
    is said in the axes; True when the axis was set."""
    v = _finite(values)
    if v.size == 0:
        return False
    lo, hi = float(v.min()), float(v.max())
    set_lim = ax.set_ylim if axis == "y" else ax.set_xlim
    unit = "" if unit_text in ("", "-", "1") else f" {unit_text}"
    if shown_resolution > 0 and hi - lo < shown_resolution:
        half = 0.5 * MIN_SPAN_RESOLUTIONS * shown_resolution
        set_lim(0.5 * (lo + hi) - half, 0.5 * (lo + hi) + half)
        _flat_note(ax, f"varies {hi - lo:.1g}{unit}: below the resolution {shown_resolution:g}{unit}", axis)
        return True
    steady = steady_span(lo, hi)
    if steady is None:
        return False
    set_lim(*steady)
    _flat_note(ax, f"{'x' if axis == 'x' else 'y'} constant to rounding (varies {hi - lo:.1g}{unit})", axis)
    return True


def resolution_span(ax, shown_resolution: float, unit_text: str) -> bool:
    """A channel whose drawn values vary less than ``shown_resolution`` (display units) is drawn on
    MIN_SPAN_RESOLUTIONS of it around its mean, with a note in the axes (:func:`minimum_span` of the y of
    its lines); True when it was."""
    ys = [_finite(line.get_ydata()) for line in _data_lines(ax) if np.size(line.get_ydata()) > 1]
    return minimum_span(ax, np.concatenate(ys) if ys else np.empty(0), shown_resolution, unit_text)


def curve_groups(curves) -> list[list]:
    """The curves by their pair of parameters, in the order :func:`.two_parameter.curve_figures` draws
    them (``curves``, ``curves_2`` …)."""
    pairs: dict[tuple[str, str], list] = {}
    for curve in curves:
        pairs.setdefault(tuple(curve.parameter_names), []).append(curve)
    return list(pairs.values())


def frame_curves(ax, group: Sequence, sweeps: Sequence = ()) -> None:
    """The two-parameter diagram's y axis (the branch parameter) on its curves, their codimension-2
    points and the sweeps' points laid over them, not the whole branch the shaded envelope spans."""
    unit = group[0].parameter_units[0]
    values = [np.asarray(c.parameters, float)[:, 0] for c in group]
    values += [np.asarray(p.parameters, float)[:1] for c in group for p in c.special_points]
    for summary in sweeps:
        for curve in group:
            locus = sweep_locus(summary, curve)
            if locus is not None:
                values.append(np.asarray(locus.p1, float))
    y = display_values(np.concatenate(values), unit)
    frame_y(ax, y)
    minimum_span(ax, y, *unit_resolution(unit))
    x_unit = group[0].parameter_units[1]
    minimum_span(ax, display_values(np.concatenate([np.asarray(c.parameters, float)[:, 1] for c in group]), x_unit),
                 *unit_resolution(x_unit), axis="x")


def unit_resolution(si_unit: str) -> tuple[float, str]:
    """(RESOLUTION_SI of an SI unit in its display unit (0: none known), the display unit's text)."""
    (zero, one), shown = to_display(np.array([0.0, RESOLUTION_SI.get(si_unit, 0.0)]), si_unit)
    return float(abs(one - zero)), shown


def frame_curve_figures(figures: Sequence, curves, sweeps: Sequence = ()) -> None:
    """:func:`frame_curves` on every diagram of :func:`.two_parameter.curve_figures` (its one axes)."""
    for fig, group in zip(figures, curve_groups(curves), strict=True):
        ax = fig.axes[0]
        frame_curves(ax, group, sweeps)
        reframed(fig, ax)


SHADE_GID = "envelope-shade"      # the envelope's fills (drawn by two_parameter._shade), found again here
CROPPED_NOTE_GID = "cropped-shading-note"
_LABEL = re.compile(r"^(?P<name>.*?) \[(?P<unit>[^\]]*)\]$")


def _shade_span(ax) -> tuple[float, float] | None:
    """(bottom, top) of the envelope's fills in data coordinates, None without any."""
    ys = [path.vertices[:, 1] for c in ax.collections if c.get_gid() == SHADE_GID for path in c.get_paths()]
    ys = [y[np.isfinite(y)] for y in ys]
    ys = [y for y in ys if y.size]
    if not ys:
        return None
    values = np.concatenate(ys)
    return float(values.min()), float(values.max())


def _value_text(ax, value: float) -> str:
    match = _LABEL.match(ax.get_ylabel())
    name, unit = (match["name"], f" {match['unit']}") if match else (ax.get_ylabel() or "y", "")
    unit = "" if unit.strip() in ("-", "1") else unit
    return f"{name} = {value:.4g}{unit}"


def note_cropped_shading(ax) -> bool:
    """Say, in the axes' title line (over no data), where the envelope's shading goes on beyond the frame's
    top or bottom (the frame is the curves', the shading the branch's whole span); True if it does."""
    for old in [t for t in ax.texts if t.get_gid() == CROPPED_NOTE_GID]:
        old.remove()
    span = _shade_span(ax)
    if span is None:
        return False
    lo, hi = ax.get_ylim()
    tol = 1e-6 * max(abs(hi - lo), 1e-300)
    parts = []
    if span[1] > max(lo, hi) + tol:
        parts.append(f"above the frame up to {_value_text(ax, span[1])}")
    if span[0] < min(lo, hi) - tol:
        parts.append(f"below the frame down to {_value_text(ax, span[0])}")
    if not parts:
        return False
    ax.text(1.0, 1.005, "the shading goes on " + " and ".join(parts), transform=ax.transAxes, ha="right",
            va="bottom", fontsize=8, color="0.3", gid=CROPPED_NOTE_GID)
    return True


def reframed(fig, ax) -> None:
    """After an axes' limits changed: its text boxes and point labels placed again where they cover no
    line, and a note where the envelope's shading runs past the new frame."""
    for box in [t for t in ax.texts if t.get_bbox_patch() is not None and not isinstance(t, Annotation)
                and t.get_transform() == ax.transAxes]:   # a box of the axes (a point's label stays by its point)
        place_box(fig, ax, box, ax.get_legend())
    place_labels(fig, ax)
    note_cropped_shading(ax)


def apply_limits(figures: Sequence, xlim: tuple[float, float] | None, ylim: tuple[float, float] | None) -> None:
    """The user's limits on every 2-D panel of ``figures`` (3-D axes keep theirs); their text boxes and
    labels placed again in the new frame."""
    if xlim is None and ylim is None:
        return
    for fig in figures:
        for ax in fig.axes:
            if getattr(ax, "name", "") == "3d":
                continue
            if xlim is not None:
                ax.set_xlim(*xlim)
            if ylim is not None:
                ax.set_ylim(*ylim)
            reframed(fig, ax)
