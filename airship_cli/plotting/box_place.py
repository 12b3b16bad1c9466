"""Put a text box of an axes where it covers no curve: of the corners and edge midpoints of the axes,
the first (in reading order of preference) whose box holds the fewest vertices of the axes' lines and
does not meet the legend. Works on the figure as laid out (called once it is complete)."""

from __future__ import annotations

import numpy as np

# (x, y, ha, va) in axes coordinates, in order of preference: the lower corners first (the old place)
PLACES = ((0.01, 0.01, "left", "bottom"), (0.99, 0.01, "right", "bottom"), (0.01, 0.99, "left", "top"),
          (0.99, 0.99, "right", "top"), (0.5, 0.01, "center", "bottom"), (0.5, 0.99, "center", "top"),
          (0.01, 0.5, "left", "center"), (0.99, 0.5, "right", "center"))


def _vertices(ax) -> np.ndarray:
    """Every drawn vertex of the axes' lines (markers included), in display coordinates."""
    chunks = []
    for line in ax.get_lines():
        xy = np.column_stack([np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float)])
        xy = xy[np.all(np.isfinite(xy), axis=1)]
        if xy.size:
            chunks.append(ax.transData.transform(xy))
        if len(xy) > 1 and line.get_linestyle() not in ("None", "none", ""):   # the segments, not only ends
            fine = np.linspace(0.0, 1.0, 9)[1:-1]
            mids = (xy[:-1, None, :] * (1 - fine[None, :, None]) + xy[1:, None, :] * fine[None, :, None])
            chunks.append(ax.transData.transform(mids.reshape(-1, 2)))
    return np.concatenate(chunks) if chunks else np.empty((0, 2))


def covered(box, points: np.ndarray) -> int:
    """How many of ``points`` (display coordinates) lie inside the extent ``box``."""
    if not points.size:
        return 0
    x, y = points[:, 0], points[:, 1]
    return int(np.count_nonzero((x >= box.x0) & (x <= box.x1) & (y >= box.y0) & (y <= box.y1)))


def place_box(fig, ax, text, legend=None) -> tuple[float, float]:
    """Move ``text`` (an axes-coordinate text with a box) to the free place (see the module doc);
    returns its (x, y) in axes coordinates."""
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    points = _vertices(ax)
    legend_box = legend.get_window_extent(renderer) if legend is not None else None
    best, best_cost = PLACES[0], None
    for place in PLACES:
        x, y, ha, va = place
        text.set_position((x, y))
        text.set_ha(ha)
        text.set_va(va)
        box = text.get_window_extent(renderer)
        patch = text.get_bbox_patch()
        if patch is not None:                  # the round box around the text
            text.update_bbox_position_size(renderer)
            box = patch.get_window_extent(renderer)
        overlaps_legend = legend_box is not None and box.overlaps(legend_box)
        cost = (covered(box, points), overlaps_legend)
        if best_cost is None or cost < best_cost:
            best, best_cost = place, cost
        if cost == (0, False):
            break
    x, y, ha, va = best
    text.set_position((x, y))
    text.set_ha(ha)
    text.set_va(va)
    return x, y


LABEL_GID = "point-label"   # an annotation beside a point (a codimension-2 point, a corner's turn) to keep clear
# (x, y) offsets in points from the labelled point, in order of preference: right-below (the old place) first
OFFSETS = ((6, -12), (6, 6), (-6, 6), (-6, -12), (8, -3), (-8, -3), (0, 10), (0, -16))


def _label_cost(ax, label, renderer, points: np.ndarray, taken: list) -> tuple[int, int]:
    box = label.get_window_extent(renderer)
    inside = ax.get_window_extent(renderer)
    outside = int(box.x0 < inside.x0 or box.x1 > inside.x1 or box.y0 < inside.y0 or box.y1 > inside.y1)
    return covered(box, points) + 1000 * outside + sum(1000 for other in taken if box.overlaps(other)), 0


def place_labels(fig, ax) -> None:
    """Move every annotation of ``ax`` marked ``LABEL_GID`` to the offset from its point (of ``OFFSETS``)
    whose text covers the fewest vertices of the axes' lines, stays inside the axes and meets no label
    placed before it."""
    labels = [t for t in ax.texts if t.get_gid() == LABEL_GID]
    if not labels:
        return
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    points = _vertices(ax)
    taken: list = []
    for label in labels:
        best, best_cost = OFFSETS[0], None
        for dx, dy in OFFSETS:
            label.set_position((dx, dy))
            label.set_ha("left" if dx >= 0 else "right")
            label.set_va("bottom" if dy > 0 else "top" if dy < -6 else "center")
            cost = _label_cost(ax, label, renderer, points, taken)
            if best_cost is None or cost < best_cost:
                best, best_cost = (dx, dy), cost
            if cost == (0, 0):
                break
        dx, dy = best
        label.set_position((dx, dy))
        label.set_ha("left" if dx >= 0 else "right")
        label.set_va("bottom" if dy > 0 else "top" if dy < -6 else "center")
        taken.append(label.get_window_extent(renderer))
