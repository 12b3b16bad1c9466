"""HDF5 files of `airship simulate`: ``/simulations/<name>`` (the conventions of :mod:`airship_cli.results.h5io`).

Per run: ``time`` (N, units s), ``states`` (N, 12), ``controls`` (N, m), ``outputs`` (N, k), each with
``names`` and ``units`` attributes; ``phases`` group with ``name``, ``kind``, ``t_start``, ``t_end``,
``end_reason``, ``status``, ``note_text`` (M) with ``note_phase`` (M, the index of each note's phase: one
string per note, so a note may contain any text), ``notes`` (one string per phase, "; "-joined, for
readers of older files; files written before ``note_text`` existed are read from it) and a ``metrics``
group (one column per phase metric, with ``units``); a ``summary`` group of whole-run metrics (scalars
with ``units``); attributes ``status`` and ``message``. File attributes ``complete`` and
``incomplete_reason`` ("interrupted": Ctrl-C, the file holds what was flown until then).
"""

from __future__ import annotations

from pathlib import Path

import h5py
import numpy as np

from airship_cli.results.h5io import (
    read_file,
    read_record,
    text_list,
    write_column,
    write_file,
    write_record,
    write_strings,
)
from airship_cli.results.records import METRIC_UNITS, RUN_LAYOUT, PhaseRecord, SimulationResult, SimulationRun

KIND_SIMULATION = "simulation"




def _write_run(group: h5py.Group, run: SimulationRun) -> None:
    write_record(group, run, RUN_LAYOUT)
    phases = group.create_group("phases")
    write_strings(phases, "name", (p.name for p in run.phases))
    write_strings(phases, "kind", (p.kind for p in run.phases))
    write_strings(phases, "end_reason", (p.end_reason for p in run.phases))
    write_strings(phases, "status", (p.status for p in run.phases))
    write_strings(phases, "notes", ("; ".join(p.notes) for p in run.phases))
    write_strings(phases, "note_text", (n for p in run.phases for n in p.notes))
    phases.create_dataset("note_phase", data=np.array([i for i, p in enumerate(run.phases) for _ in p.notes],
                                                      dtype=np.int64))
    for key in ("t_start", "t_end"):
        write_column(phases, key, [getattr(p, key) for p in run.phases], "s")
    metrics = phases.create_group("metrics")
    for key in dict.fromkeys(k for p in run.phases for k in p.metrics):
        d = metrics.create_dataset(key, data=np.array([p.metrics.get(key, np.nan) for p in run.phases], float))
        d.attrs["units"] = _unit_of(key)
    summary = group.create_group("summary")
    for key, value in run.metrics.items():
        summary.create_dataset(key, data=float(value)).attrs["units"] = _unit_of(key)


def _unit_of(key: str) -> str:
    return METRIC_UNITS.get(key, "")


def write_simulation(result: SimulationResult, path: str | Path, overwrite: bool = False) -> Path:
    """Write a simulation result atomically."""
    return write_file(result, path, overwrite, KIND_SIMULATION, {"simulations": result.runs},
                      {"simulations": _write_run})


def _read_run(name: str, group: h5py.Group) -> SimulationRun:
    fields = read_record(group, RUN_LAYOUT)
    ph = group["phases"]
    count = ph["name"].shape[0]
    status = text_list(ph["status"][()]) if "status" in ph else ("ok",) * count
    notes = _read_notes(ph, count)
    columns = {key: ph["metrics"][key][()] for key in ph["metrics"]} if "metrics" in ph else {}
    phases = tuple(
        PhaseRecord(name=n, kind=k, t_start=float(a), t_end=float(b), end_reason=r, status=s,
                    metrics={key: float(col[i]) for key, col in columns.items()},
                    notes=note)
        for i, (n, k, a, b, r, s, note) in enumerate(zip(
            text_list(ph["name"][()]), text_list(ph["kind"][()]), ph["t_start"][()], ph["t_end"][()],
            text_list(ph["end_reason"][()]), status, notes, strict=True)))
    summary = {key: float(group["summary"][key][()]) for key in group["summary"]} if "summary" in group else {}
    return SimulationRun(name=name, **fields, phases=phases, metrics=summary)


def _read_notes(ph: h5py.Group, count: int) -> list[tuple[str, ...]]:
    """The notes of each phase: one string per note (``note_text``, ``note_phase``), or split from the
    "; "-joined ``notes`` of a file written before those existed."""
    if "note_text" in ph and "note_phase" in ph:
        texts, owners = text_list(ph["note_text"][()]), np.asarray(ph["note_phase"][()], dtype=int)
        return [tuple(t for t, k in zip(texts, owners, strict=True) if k == i) for i in range(count)]
    joined = text_list(ph["notes"][()]) if "notes" in ph else ("",) * count
    return [tuple(x for x in note.split("; ") if x) for note in joined]


def read_simulation(path: str | Path) -> SimulationResult:
    """Read a simulation result file back into the objects `airship simulate` produces (``complete`` =
    False and ``incomplete_reason`` = "interrupted" for a flight stopped by Ctrl-C)."""
    header, groups = read_file(path, KIND_SIMULATION, {"simulations": _read_run})
    return SimulationResult(runs=groups["simulations"], **header)
