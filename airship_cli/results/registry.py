"""The readers of result files by the file's ``kind`` attribute: ``read_result(path)`` reads a continuation
result (and says so when the file is another kind); ``read_result(path, kind=None)`` or ``read_any(path)``
reads whichever kind the file is; a kind without a reader is a clear ResultFileError naming the file.

A continuation file's parts (``/branches``, and ``/cycles`` and ``/curves`` when present) have their own
readers, :data:`airship_cli.results.hdf5.READERS` (one per member of each group): :data:`PARTS`.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from airship_cli.errors import ResultFileError
from airship_cli.results import hdf5
from airship_cli.results.h5io import file_kind
from airship_cli.results.simulation_file import KIND_SIMULATION, read_simulation
from airship_cli.results.summary import KIND_BATCH, read_summary

READERS: dict[str, Callable[[str | Path], object]] = {
    hdf5.KIND_CONTINUATION: hdf5.read_continuation,     # ContinuationResult (branches, cycles, curves)
    KIND_SIMULATION: read_simulation,                   # SimulationResult
    KIND_BATCH: read_summary,                           # BatchSummary
}
PARTS = {hdf5.KIND_CONTINUATION: hdf5.READERS}


def read_result(path: str | Path, kind: str | None = hdf5.KIND_CONTINUATION):
    """The record a result file holds: of ``kind`` (a file of another kind is a ResultFileError), or,
    with ``kind=None``, of the file's own kind."""
    found = file_kind(path) if kind is None else kind
    reader = READERS.get(found)
    if reader is None:
        known = ", ".join(READERS)
        raise ResultFileError(f"unknown result kind {found!r} (readable kinds: {known})", source=str(path))
    return reader(path)


def read_any(path: str | Path):
    """Read a continuation, simulation or batch summary file, whichever it is."""
    return read_result(path, kind=None)
