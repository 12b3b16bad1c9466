"""One colour and one marker per series drawn in a figure: two saturations (V_max, throttle_max)
share a kind (SAT), hence its colour and marker in the table of kinds, but never a look in a figure."""

from __future__ import annotations

import zlib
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


# -- a limit's own look, the same in every figure whatever else it shows ----------------------------
# colour per limited quantity (min and max share it; none is a kind's colour: H red, LP blue, BP green,
# USER purple, DOMAIN grey, HH brown, GH pink, nor the stable feasible band's green), marker per limit
_LIMIT_COLOURS = {"throttle": "#ff7f0e", "V": "#a65628", "rudder": "#e7298a", "elevator": "#17becf",
                  "aileron": "#bcbd22", "tilt": "#6a3d9a", "alpha": "#00a087", "beta": "#1b3a6b"}
_LIMIT_MARKERS = ("o", "v", "^", "<", ">", "P", "X", "h", "p", "d", "H", "8")
_KNOWN_LIMITS = tuple(f"{q}_{side}" for q in _LIMIT_COLOURS for side in ("min", "max"))
_SPARE_COLOURS = ("#ff7f0e", "#a65628", "#e7298a", "#17becf", "#bcbd22", "#6a3d9a", "#00a087", "#1b3a6b",
                  "#000000")


def limit_style(name: str) -> tuple[str, str]:
    """(marker, colour) of the limit event ``name`` (``throttle_max``, ``V_max``): fixed by the name alone,
    so a limit looks the same in every figure. The known limits each get their own pair; another name
    a pair picked by a checksum of the name (stable across runs, unlike ``hash``)."""
    quantity = name.rpartition("_")[0]
    if name in _KNOWN_LIMITS:
        return _LIMIT_MARKERS[_KNOWN_LIMITS.index(name) % len(_LIMIT_MARKERS)], _LIMIT_COLOURS[quantity]
    code = zlib.crc32(name.encode())
    colour = _LIMIT_COLOURS.get(quantity) or _SPARE_COLOURS[code % len(_SPARE_COLOURS)]
    return _LIMIT_MARKERS[(code // len(_SPARE_COLOURS)) % len(_LIMIT_MARKERS)], colour
