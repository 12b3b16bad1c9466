"""Phase names above a time history's axes stay readable: a name that would run into the one before it
(a short phase: "level" at 0 s and "turn" at 300 s of a 3300 s flight read "levelturn") or into the y
axis's offset text ("1e-8") goes up one row, to the lowest row where it meets neither.
Works on the figure as laid out, just before it is saved.
"""

from __future__ import annotations

PHASE_LABEL_GID = "phase-label"
GAP_PX = 3.0    # least horizontal room between two names on a row (pixels)


def _rows(extents: list[tuple[float, float]], taken: tuple[tuple[float, float], ...] = ()) -> list[int]:
    """The row of each (x0, x1) extent, in the given order: the lowest where it overlaps none placed
    (nor, on the first row, the ``taken`` extents)."""
    placed: list[list[tuple[float, float]]] = [list(taken)] if taken else []
    rows = []
    for x0, x1 in extents:
        row = next((k for k, taken in enumerate(placed)
                    if all(x1 + GAP_PX <= a or b + GAP_PX <= x0 for a, b in taken)), len(placed))
        if row == len(placed):
            placed.append([])
        placed[row].append((x0, x1))
        rows.append(row)
    return rows


def _offset_extent(ax, renderer) -> tuple[tuple[float, float], ...]:
    """The (x0, x1) of the y axis's offset text ("1e-8", at the top left, where the first phase's name
    goes), when it shows one."""
    offset = ax.yaxis.get_offset_text()
    if not (offset.get_visible() and offset.get_text()):
        return ()
    box = offset.get_window_extent(renderer)
    return ((box.x0, box.x1),)


def separate_phase_labels(fig) -> int:
    """Lift the phase names of every axes of ``fig`` that would overlap (see the module doc); returns how
    many moved."""
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    moved = 0
    for ax in fig.axes:
        labels = sorted((t for t in ax.texts if t.get_gid() == PHASE_LABEL_GID and t.get_visible()),
                        key=lambda t: t.get_position()[0])
        taken = _offset_extent(ax, renderer)
        if len(labels) < 2 and not (labels and taken):
            continue
        boxes = [t.get_window_extent(renderer) for t in labels]
        height = (max(b.height for b in boxes) + 1.0) / max(ax.get_window_extent(renderer).height, 1.0)   # a row
        for text, row in zip(labels, _rows([(b.x0, b.x1) for b in boxes], taken), strict=True):
            if row:
                x, y = text.get_position()
                text.set_position((x, y + row * height))
                moved += 1
    return moved
