"""Saving figures byte-for-byte reproducibly (fixed size and dpi, no dates in the metadata)."""

from __future__ import annotations

from pathlib import Path

from matplotlib.figure import Figure

from airship_cli.errors import RunError
from airship_cli.plotting.labels import separate_labels
from airship_cli.plotting.phase_labels import separate_phase_labels
from airship_cli.plotting.style import DPI, plot_context
from airship_cli.results.atomic import atomic_path

FORMATS = ("png", "svg", "pdf")

_METADATA = {
    "png": {"Software": None},
    "svg": {"Date": None, "Creator": None},
    "pdf": {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None},
}


def save_figure(fig: Figure, path: str | Path, fmt: str | None = None, *, overwrite: bool = True) -> Path:
    """Write ``fig`` to ``path`` as png, svg or pdf (default: the path's suffix, else png).

    The image is written under a temporary name beside ``path`` and renamed into place when it is
    complete. With ``overwrite=False`` an existing ``path`` raises
    :class:`~airship_cli.errors.OutputExistsError`; a failed write raises
    :class:`~airship_cli.errors.RunError` and leaves no file behind.
    """
    path = Path(path)
    fmt = (fmt or path.suffix.lstrip(".") or "png").lower()
    if fmt not in FORMATS:
        raise ValueError(f"unknown figure format {fmt!r}; use one of {', '.join(FORMATS)}")
    with plot_context():
        separate_labels(fig)
        separate_phase_labels(fig)
        try:
            with atomic_path(path, overwrite) as tmp:
                # the temporary name ends in .tmp: the format is given, never guessed from it
                fig.savefig(tmp, format=fmt, dpi=DPI, metadata=_METADATA[fmt])
        except OSError as exc:
            raise RunError(f"cannot write {path}: {exc.strerror or exc}") from None
    return path
