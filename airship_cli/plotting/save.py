"""Saving figures byte-for-byte reproducibly (fixed size and dpi, no dates in the metadata)."""

from __future__ import annotations

from pathlib import Path

from matplotlib.figure import Figure

from airship_cli.plotting.labels import separate_labels
from airship_cli.plotting.style import DPI, plot_context

FORMATS = ("png", "svg", "pdf")

_METADATA = {
    "png": {"Software": None},
    "svg": {"Date": None, "Creator": None},
    "pdf": {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None},
}


def save_figure(fig: Figure, path: str | Path, fmt: str | None = None) -> Path:
    """Write ``fig`` to ``path`` as png, svg or pdf (default: the path's suffix, else png)."""
    path = Path(path)
    fmt = (fmt or path.suffix.lstrip(".") or "png").lower()
    if fmt not in FORMATS:
        raise ValueError(f"unknown figure format {fmt!r}; use one of {', '.join(FORMATS)}")
    with plot_context():
        separate_labels(fig)
        fig.savefig(path, format=fmt, dpi=DPI, metadata=_METADATA[fmt])
    return path
