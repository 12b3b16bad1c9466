"""The batch summary file ``summary.h5`` (``kind`` = ``batch``), written atomically by the client.

Layout (schema_version 1; SI units with angles in radians, every numeric dataset has ``units``:
counts and row indices ``1``):
- file attributes: ``kind``, ``tool_version``, ``created_utc``, ``elapsed_s``, ``cluster``,
  ``interrupted``, ``n_tasks`` and ``n_ok``/``n_cached``/``n_failed``/``n_not_run``, ``sweep_keys``,
  ``sweep_yaml`` (the sweep files' text);
- ``/tasks``: one row per task: ``name``, ``kind``, ``status``, ``file``, ``error``, ``error_type``,
  ``worker``, ``note`` (a simulation's flight status and phases), ``elapsed_s``, ``n_points``,
  ``n_stable_feasible``, ``special_counts`` (N, K; ``names`` the counted kinds of the table of
  kinds: LP, H, BP, SAT, USER),
  ``parameter_name``, ``parameter_unit``; for sweeps ``sweep_values`` (N, K; SI, ``names`` the sweep
  keys, ``units``), ``sweep_values_as_written`` (the file's units) and ``sweep_text`` (N, K strings);
- ``/special_points`` and ``/designed_points``: one row per point, ``task`` the row in ``/tasks``;
- ``/envelope``: per task, ``max_turn_rate`` (rad/s) and ``min_turn_radius`` (m) among stable feasible
  trims with the ``*_parameter`` where each is reached, the same among feasible trims
  (``*_feasible``), and ``n_stable_feasible``; NaN where no trim qualifies or the task failed;
  ``*_held`` (0/1): the quantity is the same at every qualifying trim (a constrained turn rate): the
  value is that one, the parameter NaN (no extreme, as no designed point is taken over a held quantity).
"""

from __future__ import annotations

import math
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import yaml

from airship_cli import __version__
from airship_cli.batch.digest import ENVELOPE, ENVELOPE_UNITS, TaskDigest
from airship_cli.continuation.kinds import counted_labels
from airship_cli.results.atomic import atomic_path
from airship_cli.results.h5io import SCHEMA_VERSION, strings, write_column, write_strings, write_tool_attrs
from airship_cli.results.records import BatchSummary  # re-exported: the record (results/ is the sink)
from airship_cli.results.summary import KIND_BATCH, read_summary  # re-exported (the reader of summary.h5)
from airship_cli.units import DIMENSIONS, UNITS

__all__ = ["KIND_BATCH", "SCHEMA_VERSION", "BatchSummary", "continuation_rows", "key_unit",
           "read_summary", "write_summary"]

COUNT = "1"        # the unit of counts and row indices


def key_unit(key: str, task_text: str) -> tuple[float, str, str]:
    """(factor to SI, SI label, label as written) of a sweep key, from its unit suffix.

    ``continuation.start`` and ``continuation.range`` take the unit of ``continuation.parameter``.
    """
    last = key.rpartition(".")[2]
    if key.startswith(("continuation.start", "continuation.range")):
        try:
            last = str(yaml.safe_load(task_text)["continuation"]["parameter"])
        except (yaml.YAMLError, KeyError, TypeError):
            pass
    suffix = last.rpartition("_")[2] if "_" in last else ""
    for si, suffixes in DIMENSIONS.values():
        if suffix and suffix in suffixes:
            return UNITS[suffix].to_si, si, UNITS[suffix].label
    return 1.0, "1", "-"


def _number(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        return math.nan
    return float(value)


def _write_sweep(group: h5py.Group, report) -> None:
    keys = list(report.plan.sweep_keys)
    tasks = report.plan.tasks
    written = np.full((len(tasks), len(keys)), np.nan)
    si = np.full_like(written, np.nan)
    units = [("1", "-")] * len(keys)
    texts = []
    for i, task in enumerate(tasks):
        values = dict(task.values)
        texts.append([str(values.get(k, "")) for k in keys])
        for j, key in enumerate(keys):
            if key in values:
                factor, si_label, label = key_unit(key, task.text)
                units[j] = (si_label, label)
                written[i, j] = _number(values[key])
                si[i, j] = written[i, j] * factor
    for name, data, which in (("sweep_values", si, 0), ("sweep_values_as_written", written, 1)):
        ds = group.create_dataset(name, data=data)
        ds.attrs["names"] = strings(keys)
        ds.attrs["units"] = strings(u[which] for u in units)
    group.create_dataset("sweep_text", data=np.array(texts, dtype=h5py.string_dtype()).reshape(len(tasks),
                                                                                                len(keys)))


def continuation_rows(report) -> list[TaskDigest | None]:
    """Each task's continuation digest in the plan's order (None: failed, not run, or not a continuation)."""
    rows = [report.digests.get(o.name) for o in report.outcomes]
    return [d if isinstance(d, TaskDigest) else None for d in rows]


def _note(digest: Any) -> str:
    return digest.note() if hasattr(digest, "note") else ""


def _write_tasks(f: h5py.File, report) -> None:
    g = f.create_group("tasks")
    outcomes = report.outcomes
    rows = continuation_rows(report)
    for key in ("name", "status", "error", "error_type", "worker"):
        write_strings(g, key, (getattr(o, key) for o in outcomes))
    write_strings(g, "kind", (t.kind for t in report.plan.tasks))
    write_strings(g, "file", (f"{o.name}.h5" if o.name in report.digests else "" for o in outcomes))
    write_strings(g, "note", (_note(report.digests.get(o.name)) for o in outcomes))
    write_column(g, "elapsed_s", [o.elapsed_s for o in outcomes], "s")
    write_column(g, "n_points", [d.n_points if d else -1 for d in rows], COUNT, dtype=np.int64)
    write_column(g, "n_stable_feasible", [d.n_stable_feasible if d else -1 for d in rows], COUNT, dtype=np.int64)
    counted = counted_labels()   # the counted kinds of the table of kinds: LP, H, BP, SAT, USER, …
    counts = [[sum(p.kind == k for p in d.special_points) if d else -1 for k in counted] for d in rows]
    ds = g.create_dataset("special_counts", data=np.array(counts, dtype=np.int64).reshape(len(rows), len(counted)))
    ds.attrs["names"] = strings(counted)
    ds.attrs["units"] = strings([COUNT] * len(counted))
    write_strings(g, "parameter_name", (d.parameter_name if d else "" for d in rows))
    write_strings(g, "parameter_unit", (d.parameter_unit if d else "" for d in rows))
    if report.plan.sweep_keys:
        _write_sweep(g, report)


def _one_unit(units) -> str:
    """The one unit of a column whose rows share it; "mixed (see parameter_unit / unit)" otherwise."""
    found = set(units)
    if len(found) <= 1:
        return found.pop() if found else "1"
    return "mixed: see the per-row unit column"


def _write_points(f: h5py.File, report) -> None:
    sp, dp = [], []
    for i, d in enumerate(continuation_rows(report)):
        if d is not None:
            sp += [(i, p, d.parameter_unit) for p in d.special_points]
            dp += [(i, p, d.parameter_unit) for p in d.designed]
    g = f.create_group("special_points")
    write_column(g, "task", [i for i, *_ in sp], COUNT, dtype=np.int64)
    for key in ("branch", "kind", "name", "criticality"):
        write_strings(g, key, (getattr(p, key) for _, p, _ in sp))
    write_column(g, "parameter", [p.parameter for _, p, _ in sp], _one_unit(u for *_, u in sp))
    write_strings(g, "parameter_unit", (u for *_, u in sp))
    g = f.create_group("designed_points")
    write_column(g, "task", [i for i, *_ in dp], COUNT, dtype=np.int64)
    for key in ("branch", "criterion", "label", "quantity", "unit"):
        write_strings(g, key, (getattr(p, key) for _, p, _ in dp))
    write_column(g, "value", [p.value for _, p, _ in dp], _one_unit(p.unit for _, p, _ in dp))
    write_column(g, "parameter", [p.parameter for _, p, _ in dp], _one_unit(u for *_, u in dp))
    write_strings(g, "parameter_unit", (u for *_, u in dp))


def _write_envelope(f: h5py.File, report) -> None:
    g = f.create_group("envelope")
    rows = continuation_rows(report)
    units = {d.parameter_unit for d in rows if d is not None}
    parameter_unit = units.pop() if len(units) == 1 else ""
    for field, quantity, _, which in ENVELOPE:
        write_column(g, field, [d.envelope[field].value if d else math.nan for d in rows], ENVELOPE_UNITS[quantity])
        write_column(g, f"{field}_parameter", [d.envelope[field].parameter if d else math.nan for d in rows],
                parameter_unit)
        g[field].attrs["among"] = which
        write_column(g, f"{field}_held", [bool(d and d.envelope[field].held) for d in rows], COUNT, dtype=np.int8)
    write_column(g, "n_stable_feasible", [d.n_stable_feasible if d else -1 for d in rows], COUNT, dtype=np.int64)
    g.attrs["description"] = ("turn envelope per task: max |turn rate| and min |turn radius| among stable "
                              "feasible trims (and among feasible trims: *_feasible); x axis: "
                              "/tasks/sweep_values")


def write_summary(report, path: str | Path) -> Path:
    """Write the summary of a batch report atomically."""
    with atomic_path(path, overwrite=True) as tmp, h5py.File(tmp, "w") as f:
        write_tool_attrs(f, KIND_BATCH, SCHEMA_VERSION, __version__, datetime.now(UTC).isoformat(timespec="seconds"))
        f.attrs["elapsed_s"] = float(report.elapsed_s)
        f.attrs["cluster"] = report.cluster
        f.attrs["interrupted"] = bool(report.interrupted)
        f.attrs["n_tasks"] = len(report.outcomes)
        for status in ("ok", "cached", "failed", "not run"):
            f.attrs[f"n_{status.replace(' ', '_')}"] = report.count(status)
        f.attrs["sweep_keys"] = strings(report.plan.sweep_keys)
        f.attrs["sweep_yaml"] = "\n---\n".join(report.plan.sweep_texts.values())
        _write_tasks(f, report)
        _write_points(f, report)
        _write_envelope(f, report)
    return Path(path)
