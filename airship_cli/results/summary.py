"""Reading the batch summary file ``summary.h5`` (``kind`` = ``batch``; its layout and writer are in
:mod:`airship_cli.batch.summary`, which builds the columns from a batch report with the helpers of
:mod:`airship_cli.results.h5io`)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import h5py
import numpy as np

from airship_cli.errors import ResultFileError
from airship_cli.results.h5io import dataset, group_of, guarded
from airship_cli.results.records import BatchSummary

KIND_BATCH = "batch"
SUMMARY_GROUPS = ("tasks", "special_points", "designed_points", "envelope")


def _decode(value: Any) -> Any:
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray) and value.dtype.kind in "OS":
        return np.array([_decode(v) for v in value.ravel()], dtype=object).reshape(value.shape)
    return value


def read_summary(path: str | Path) -> BatchSummary:
    """Read a ``summary.h5`` back (ResultFileError when it is not one)."""
    path = Path(path)
    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise ResultFileError(f"cannot open the batch summary: {exc}", source=str(path)) from None
    with f:
        if _decode(f.attrs.get("kind")) != KIND_BATCH:
            raise ResultFileError("not a batch summary file", source=str(path))
        with guarded(path):
            units: dict[str, Any] = {}
            groups = {}
            for name in SUMMARY_GROUPS:
                group = group_of(f, name)
                groups[name] = {k: _decode(dataset(group, k)[()]) for k in list(group.keys())}
                for k in groups[name]:
                    if "units" in group[k].attrs:
                        units[f"{name}/{k}"] = _decode(group[k].attrs["units"])
            return BatchSummary(attrs={k: _decode(v) for k, v in f.attrs.items()}, units=units, **groups)
