"""Keep the text labels of special points readable: a label that would cross the top of its axes is
put below its marker, and each label that would overlap one already placed (a fold and a Hopf a few
points apart, two saturations at one density …) or another point's marker moves by whole label
heights, up or down, to the nearest free place inside the axes.
Works on the figure as laid out, just before it is saved.
"""

from __future__ import annotations

from collections.abc import Sequence

LABEL_GID = "special-point-label"
Box = tuple[float, float, float, float]   # x0, y0, x1, y1 in display units (pixels)


def _overlaps(a: Box, b: Box, gap: float) -> bool:
    return a[0] < b[2] + gap and b[0] < a[2] + gap and a[1] < b[3] + gap and b[1] < a[3] + gap


def _free(box: Box, placed: Sequence[Box], obstacles: Sequence[Box], gap: float,
          bounds: tuple[float, float] | None) -> bool:
    if bounds is not None and not (bounds[0] <= box[1] and box[3] <= bounds[1]):
        return False
    return not any(_overlaps(box, b, gap) for b in placed) and not any(_overlaps(box, b, 0.0) for b in obstacles)


def stack_offsets(boxes: Sequence[Box], gap: float = 1.0, max_lifts: int = 50,
                  obstacles: Sequence[Box] = (), own: Sequence[int | None] | None = None,
                  bounds: tuple[float, float] | None = None) -> list[float]:
    """Vertical shifts (display units) that leave no two boxes overlapping, placing them greedily in
    order of their left edge (then bottom). A box that meets a placed one, or an obstacle (a marker)
    other than its own (``own[i]``, an index into ``obstacles``), tries shifts of whole heights plus
    ``gap``: up 1, down 1, up 2, down 2 …, keeping within ``bounds`` (bottom, top) when given."""
    order = sorted(range(len(boxes)), key=lambda i: (boxes[i][0], boxes[i][1]))
    placed: list[Box] = []
    shifts = [0.0] * len(boxes)
    for i in order:
        x0, y0, x1, y1 = boxes[i]
        others = [b for j, b in enumerate(obstacles) if own is None or own[i] != j]
        step = (y1 - y0) + gap

        candidates = [0.0] + [k * step * sign for k in range(1, max_lifts + 1) for sign in (1.0, -1.0)]
        shifted = [((x0, y0 + c, x1, y1 + c), c) for c in candidates]
        lift = next((c for box, c in shifted if _free(box, placed, others, gap, bounds)),
                    next((c for box, c in shifted if c >= 0.0 and _free(box, placed, others, gap, None)), 0.0))
        placed.append((x0, y0 + lift, x1, y1 + lift))
        shifts[i] = lift
    return shifts


def _marker_box(ax, line, dpi: float) -> Box:
    x, y = ax.transData.transform((line.get_xdata()[0], line.get_ydata()[0]))
    half = 0.5 * line.get_markersize() * dpi / 72.0
    return (x - half, y - half, x + half, y + half)


def separate_labels(fig) -> int:
    """Place the special-point labels of every axes of ``fig`` (see the module doc); returns how many moved."""
    fig.draw_without_rendering()            # final layout: positions and text extents
    renderer = fig.canvas.get_renderer()
    moved = 0
    points = 72.0 / fig.dpi                 # display units (pixels) to points
    for ax in fig.axes:
        labels = [t for t in ax.texts if t.get_gid() == LABEL_GID and t.get_visible()]
        frame = ax.get_window_extent(renderer)
        for text in labels:                 # a label that would cross the top of the axes goes below
            box = text.get_window_extent(renderer)
            if box.y1 > frame.y1:
                dx, dy = text.xyann
                text.xyann = (dx, -dy - box.height * points)
                moved += 1
        if len(labels) < 2:
            continue
        boxes = [tuple(t.get_window_extent(renderer).extents) for t in labels]
        lines = [line for line in ax.get_lines() if line.get_label().startswith("_point")]
        markers = [_marker_box(ax, line, fig.dpi) for line in lines]
        anchors = [(line.get_xdata()[0], line.get_ydata()[0]) for line in lines]
        own = [anchors.index(tuple(t.xy)) if tuple(t.xy) in anchors else None for t in labels]
        lifts = stack_offsets(boxes, obstacles=markers, own=own, bounds=(frame.y0, frame.y1))
        for text, lift in zip(labels, lifts, strict=True):
            if lift != 0.0:
                dx, dy = text.xyann
                text.xyann = (dx, dy + lift * points)          # offsets are in points
                moved += 1
    return moved
