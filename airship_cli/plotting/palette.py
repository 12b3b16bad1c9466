"""One colour and one marker per series drawn in a figure: two saturations (V_max, throttle_max)
share a kind (SAT), hence its colour and marker in the table of kinds, but never a look in a figure."""

from __future__ import annotations

from collections.abc import Sequence

from airship_cli.plotting.style import COLORS

MARKERS = ("o", "s", "^", "D", "v", "P", "X", "<", ">", "*", "h", "p")


def distinct(preferred: Sequence[str | None], pool: Sequence[str]) -> list[str]:
    """For each series, its ``preferred`` look (a kind's colour or marker) when no earlier series took it,
    else the first of ``pool`` that no series takes or prefers (``pool`` cycles when all are taken)."""
    taken: list[str | None] = []
    for i, want in enumerate(preferred):
        taken.append(want if want is not None and want not in taken[:i] else None)
    reserved = {w for w in preferred if w is not None}
    out = []
    for look in taken:
        if look is None:
            free = [c for c in pool if c not in reserved and c not in out]
            look = free[0] if free else pool[len(out) % len(pool)]
        out.append(look)
    return out


def distinct_colours(preferred: Sequence[str | None]) -> list[str]:
    return distinct(preferred, COLORS)


def distinct_markers(preferred: Sequence[str | None]) -> list[str]:
    return distinct(preferred, MARKERS)
