"""What a batch result was made from: a SHA-256 over the tool version, the scenario text and every
file the run reads besides it (the vehicle file, the scenarios and result files a simulation flies).

A cached result is reused only when its stored fingerprint equals the task's: editing the vehicle
file, a referenced scenario or result file, or upgrading the tool makes the task run again.
"""

from __future__ import annotations

import dataclasses
import hashlib
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from airship_cli import __version__
from airship_cli.scenario import load_scenario
from airship_cli.simulation.spec import BranchSource

ATTRIBUTE = "batch_inputs_sha256"


def fingerprint(text: str, blobs: list[bytes]) -> str:
    """SHA-256 (hex) of the tool version, the scenario text and the input blobs, each length-prefixed."""
    h = hashlib.sha256()
    for part in [__version__.encode(), text.encode()] + list(blobs):
        h.update(len(part).to_bytes(8, "little"))
        h.update(part)
    return h.hexdigest()


def continuation_inputs(scenario) -> list[bytes]:
    """What a continuation scenario runs with besides its text: the vehicle (as built, overrides
    included) and every file its system was built from (the vehicle file, a generic model's .py)."""
    vehicle = getattr(scenario.system, "vehicle", None)
    blobs = [(getattr(vehicle, "source_text", "") or "").encode()]
    for path in getattr(scenario.system, "input_files", ()):
        blobs.append(Path(path).read_bytes())       # contents, not paths: a moved project stays cached
    return blobs


def branch_sources(obj: Any) -> Iterator[Any]:
    """Every BranchSource inside a (nested) dataclass, tuple or dict, in order."""
    if isinstance(obj, BranchSource):
        yield obj
    elif dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        for f in dataclasses.fields(obj):
            yield from branch_sources(getattr(obj, f.name))
    elif isinstance(obj, tuple | list):
        for item in obj:
            yield from branch_sources(item)
    elif isinstance(obj, dict):
        for item in obj.values():
            yield from branch_sources(item)


def simulation_inputs(sim) -> list[bytes]:
    """Each referenced scenario or result file (its bytes) and, for a scenario, its vehicle's text."""
    blobs: list[bytes] = []
    seen: set[tuple[str, Path]] = set()
    for src in branch_sources(sim):
        if (src.kind, src.path) in seen:
            continue
        seen.add((src.kind, src.path))
        blobs.append(src.kind.encode() + b":" + src.branch.encode())
        blobs.append(Path(src.path).read_bytes())
        if src.kind == "scenario":
            blobs.extend(continuation_inputs(load_scenario(src.path)))
    return blobs


def stored_fingerprint(path: Path) -> str | None:
    """The fingerprint a batch stored in a result file (None when absent or unreadable)."""
    try:
        import h5py  # only where a result file is read: planning a sweep of scenario files loads no HDF5

        with h5py.File(path, "r") as f:
            value = f.attrs.get(ATTRIBUTE)
    except (OSError, ValueError):
        return None
    if isinstance(value, bytes):
        value = value.decode()
    return str(value) if value is not None else None


def store_fingerprint(path: Path, value: str) -> None:
    """Write the fingerprint into a result file (the batch's temporary copy, before its rename)."""
    import h5py

    with h5py.File(path, "r+") as f:
        f.attrs[ATTRIBUTE] = value
