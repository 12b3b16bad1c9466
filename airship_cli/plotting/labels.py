"""Keep the text labels of nearby special points apart (a fold and a Hopf a few points apart, two
saturations at one density …): each label that would overlap one already placed is lifted by whole
label heights until it is free. Works on the figure as laid out, just before it is saved.
"""

from __future__ import annotations

from collections.abc import Sequence

LABEL_GID = "special-point-label"
Box = tuple[float, float, float, float]   # x0, y0, x1, y1 in display units (pixels)


def _overlaps(a: Box, b: Box, gap: float) -> bool:
    return a[0] < b[2] + gap and b[0] < a[2] + gap and a[1] < b[3] + gap and b[1] < a[3] + gap


def stack_offsets(boxes: Sequence[Box], gap: float = 1.0, max_lifts: int = 50) -> list[float]:
    """Upward shifts (display units) that leave no two boxes overlapping, placing them greedily in
    order of their left edge (then bottom): a box that meets a placed one moves up by its height
    plus ``gap`` until it meets none."""
    order = sorted(range(len(boxes)), key=lambda i: (boxes[i][0], boxes[i][1]))
    placed: list[Box] = []
    shifts = [0.0] * len(boxes)
    for i in order:
        x0, y0, x1, y1 = boxes[i]
        step = (y1 - y0) + gap
        lift = 0.0
        for _ in range(max_lifts):
            box = (x0, y0 + lift, x1, y1 + lift)
            if not any(_overlaps(box, other, gap) for other in placed):
                break
            lift += step
        placed.append((x0, y0 + lift, x1, y1 + lift))
        shifts[i] = lift
    return shifts


def separate_labels(fig) -> int:
    """Lift overlapping special-point labels in every axes of ``fig``; returns how many moved."""
    fig.draw_without_rendering()            # final layout: positions and text extents
    renderer = fig.canvas.get_renderer()
    moved = 0
    for ax in fig.axes:
        labels = [t for t in ax.texts if t.get_gid() == LABEL_GID and t.get_visible()]
        if len(labels) < 2:
            continue
        boxes = [tuple(t.get_window_extent(renderer).extents) for t in labels]
        for text, lift in zip(labels, stack_offsets(boxes), strict=True):
            if lift > 0.0:
                dx, dy = text.xyann
                text.xyann = (dx, dy + lift * 72.0 / fig.dpi)   # offsets are in points
                moved += 1
    return moved
