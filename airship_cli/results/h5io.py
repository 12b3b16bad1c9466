"""The HDF5 conventions every result file shares, in one place (below every writer and reader of results/).

- **header attributes**: ``schema_version``, ``kind``, ``tool_version``, ``created_utc`` in every file
  (:func:`write_tool_attrs`); a run's file adds the run header (:class:`~airship_cli.results.records.RunHeader`:
  scenario and vehicle text, warnings, elapsed time, completeness; :func:`write_run_header`,
  :func:`read_run_header`);
- **string datasets and attributes**: variable-length UTF-8 (:func:`strings`, read back by :func:`text_list`
  and :func:`attr_text`);
- **named columns**: a float table with one ``names`` and one ``units`` entry per column
  (:func:`write_named`, :func:`read_named`); a single column with a ``units`` attribute (:func:`write_column`);
- **a record's group**: its :class:`~airship_cli.results.layout.Layout` (tables of named columns, single
  datasets, attributes; declared beside the record type) that :func:`write_record` writes and
  :func:`read_record` reads back;
- **the generic file writer** :func:`write_file`: header, then ``/<group>/<name>`` per member record
  (optional groups only when they have members), all inside one atomic write
  (:mod:`airship_cli.results.atomic`); the generic reader :func:`read_file`;
- **opening and guarding reads**: :func:`open_result` checks the schema version (and kind); inside
  :func:`guarded`, a missing or malformed item becomes a :class:`ResultFileError` naming the file.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterable, Iterator, Mapping
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from airship_cli.errors import ResultFileError
from airship_cli.results.atomic import atomic_path
from airship_cli.results.layout import Layout
from airship_cli.results.records import RunHeader

SCHEMA_VERSION = 1              # the base layout: files without /curves and /cycles (older readers read them)
EXTENDED_SCHEMA_VERSION = 2     # continuation files with /curves or /cycles
READABLE_SCHEMA_VERSIONS = (SCHEMA_VERSION, EXTENDED_SCHEMA_VERSION)


class Corrupt(Exception):
    """A result file's content contradicts its schema (turned into a ResultFileError by :func:`guarded`)."""


# -- strings ----------------------------------------------------------------------------------


def strings(values: Iterable) -> np.ndarray:
    """Variable-length UTF-8 strings (a dataset or an attribute)."""
    return np.array([str(v) for v in values], dtype=h5py.string_dtype())


def text_list(values) -> tuple[str, ...]:
    return tuple(v.decode() if isinstance(v, bytes) else str(v) for v in values)


def attr_text(obj, key: str, default: str = "") -> str:
    value = obj.attrs.get(key, default)
    return value.decode() if isinstance(value, bytes) else str(value)


def write_strings(group: h5py.Group, key: str, values: Iterable) -> h5py.Dataset:
    return group.create_dataset(key, data=strings(values))


# -- columns ----------------------------------------------------------------------------------


def write_named(group: h5py.Group, key: str, data, names, units) -> h5py.Dataset:
    """A float table whose columns carry ``names`` and ``units`` attributes."""
    ds = group.create_dataset(key, data=np.asarray(data, dtype=float))
    ds.attrs["names"] = strings(names)
    ds.attrs["units"] = strings(units)
    return ds


def write_column(group: h5py.Group, key: str, data, unit: str | None = None, dtype=float) -> h5py.Dataset:
    """One column (or array) of ``dtype`` with a ``units`` attribute when ``unit`` is given."""
    ds = group.create_dataset(key, data=np.asarray(data, dtype=dtype))
    if unit is not None:
        ds.attrs["units"] = unit
    return ds


def dataset(group: h5py.Group, key: str) -> h5py.Dataset:
    obj = group[key]
    if not isinstance(obj, h5py.Dataset):
        raise Corrupt(f"{obj.name} is a {type(obj).__name__.lower()}, expected a dataset")
    return obj


def read_named(group: h5py.Group, key: str) -> tuple[np.ndarray, tuple[str, ...], tuple[str, ...]]:
    ds = dataset(group, key)
    data, names, units = ds[()], text_list(ds.attrs["names"]), text_list(ds.attrs["units"])
    width = 1 if np.ndim(data) == 1 else (np.shape(data)[1] if np.ndim(data) == 2 else None)
    if width is None:
        raise Corrupt(f"{ds.name} has shape {np.shape(data)}, expected a table (rows, columns)")
    if len(names) != width or len(units) != width:
        raise Corrupt(f"{ds.name} has {width} column(s) but {len(names)} names and {len(units)} units")
    return data, names, units


def check_rows(group: h5py.Group, rows: int, columns: Mapping[str, np.ndarray]) -> None:
    """Every column set of a branch or run has ``rows`` rows (the length of its parameter or time)."""
    for key, data in columns.items():
        if np.ndim(data) == 0 or np.shape(data)[0] != rows:
            raise Corrupt(f"{group.name}/{key} has shape {np.shape(data)}, expected {rows} row(s) "
                          "like the other datasets of the group")


# -- a record's group: its layout ----------------------------------------------------------------


def write_record(group: h5py.Group, record, layout: Layout) -> None:
    """The generic writer: ``record``'s fields into ``group`` as ``layout`` says."""
    rows = len(record)
    for t in layout.tables:
        names = getattr(record, t.names)
        data = np.asarray(getattr(record, t.key), dtype=float).reshape(rows, len(names))
        write_named(group, t.key, data, names, getattr(record, t.units))
    for c in layout.columns:
        value = getattr(record, c.key)
        if not (c.optional and value is None):
            write_column(group, c.key, value, c.unit, c.dtype)
    for a in layout.attrs:
        value = getattr(record, a.key)
        group.attrs[a.key] = strings(value) if a.kind is tuple else a.kind(value)


def read_record(group: h5py.Group, layout: Layout, rows: int | None = None) -> dict:
    """The generic reader: the fields ``layout`` stores, by name (keyword arguments of the record type),
    every table and column of ``rows`` rows (default: the first table's; a Corrupt error otherwise)."""
    fields: dict[str, Any] = {}
    for t in layout.tables:
        fields[t.key], fields[t.names], fields[t.units] = read_named(group, t.key)
    for c in layout.columns:
        if c.optional and c.key not in group:
            continue
        data = dataset(group, c.key)[()]
        fields[c.key] = data.astype(bool) if c.dtype is bool else data
    if rows is None and layout.tables:
        rows = np.shape(fields[layout.tables[0].key])[0]
    if rows is not None:
        check_rows(group, rows, {key: fields[key] for key in (*(t.key for t in layout.tables),
                                                              *(c.key for c in layout.columns)) if key in fields})
    for a in layout.attrs:
        if a.kind is tuple:
            fields[a.key] = text_list(group.attrs.get(a.key, a.default))
        elif a.kind is str:
            fields[a.key] = attr_text(group, a.key, a.default)
        else:
            fields[a.key] = a.kind(group.attrs.get(a.key, a.default))
    return fields


# -- the header -------------------------------------------------------------------------------


def write_tool_attrs(f: h5py.File, kind: str, schema_version: int, tool_version: str, created_utc: str) -> None:
    """The attributes of every file: its schema version and kind, the tool and the time that wrote it."""
    f.attrs["schema_version"] = schema_version
    f.attrs["kind"] = kind
    f.attrs["tool_version"] = tool_version
    f.attrs["created_utc"] = created_utc


def write_run_header(f: h5py.File, kind: str, header: RunHeader, schema_version: int = SCHEMA_VERSION) -> None:
    """The file attributes of a run (continuation, simulation): tool attributes plus the run header."""
    write_tool_attrs(f, kind, schema_version, header.tool_version, header.created_utc)
    f.attrs["scenario_name"] = header.scenario_name
    f.attrs["scenario_yaml"] = header.scenario_text
    f.attrs["vehicle_yaml"] = header.vehicle_text
    f.attrs["warnings"] = strings(header.warnings)
    f.attrs["elapsed_s"] = float(header.elapsed_s)
    f.attrs["complete"] = bool(header.complete)
    f.attrs["incomplete_reason"] = str(header.incomplete_reason)


def read_run_header(f: h5py.File) -> dict:
    """The run header's fields (keyword arguments of every :class:`RunHeader`)."""
    complete = bool(f.attrs.get("complete", True))      # files written before these attributes: complete
    return dict(scenario_name=attr_text(f, "scenario_name"), scenario_text=attr_text(f, "scenario_yaml"),
                vehicle_text=attr_text(f, "vehicle_yaml"), tool_version=attr_text(f, "tool_version"),
                created_utc=attr_text(f, "created_utc"), warnings=text_list(f.attrs.get("warnings", [])),
                elapsed_s=float(f.attrs.get("elapsed_s", 0.0)), complete=complete,
                incomplete_reason=attr_text(f, "incomplete_reason") if not complete else "")


def write_file(header: RunHeader, path: str | Path, overwrite: bool, kind: str, members: Mapping[str, Mapping],
               writers: Mapping[str, Callable], schema_version: int = SCHEMA_VERSION,
               optional: Iterable[str] = ()) -> Path:
    """The one writer of a run's file, atomically: the header, then for each ``group: records`` of
    ``members`` the group ``/<group>`` with ``writers[group](/<group>/<name>, record)`` per record; an
    ``optional`` group without records is left out."""
    optional = set(optional)
    with atomic_path(path, overwrite) as tmp, h5py.File(tmp, "w") as f:
        write_run_header(f, kind, header, schema_version)
        for group_name, records in members.items():
            if group_name in optional and not records:
                continue
            group = f.create_group(group_name)
            for name, record in records.items():
                writers[group_name](group.create_group(name), record)
    return Path(path)


# -- reading ----------------------------------------------------------------------------------


def version_number(value) -> int | None:
    """The integer schema version of an attribute value (None when it is missing or not an integer)."""
    if value is None or isinstance(value, (str, bytes)) or np.asarray(value).dtype.kind not in "iuf" \
            or np.ndim(value) != 0:
        return None  # text ("1", "abc"), booleans and arrays are not a schema version
    number = float(value)
    return int(number) if number.is_integer() else None


def open_result(path: str | Path, kind: str | None = None) -> h5py.File:
    """Open a result file of ours for reading, checking its schema version (and kind)."""
    path = Path(path)
    if not path.is_file():
        raise ResultFileError("result file not found", source=str(path))
    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise ResultFileError(f"not an HDF5 file: {exc}", source=str(path)) from None
    version = f.attrs.get("schema_version")
    if version_number(version) not in READABLE_SCHEMA_VERSIONS:
        f.close()
        shown = version.item() if isinstance(version, np.generic) else version
        readable = " or ".join(str(v) for v in READABLE_SCHEMA_VERSIONS)
        raise ResultFileError(f"not an airship result file of schema version {readable} "
                              f"(found {shown!r})", source=str(path))
    if kind is not None and attr_text(f, "kind") != kind:
        found = attr_text(f, "kind")
        f.close()
        raise ResultFileError(f"expected a {kind} result, found a {found} result", source=str(path))
    return f


def file_kind(path: str | Path) -> str:
    """The ``kind`` attribute of a result file of ours (after the checks of :func:`open_result`)."""
    with open_result(path) as f:
        return attr_text(f, "kind")


@contextlib.contextmanager
def guarded(path: str | Path) -> Iterator[None]:
    """Turn what a missing or malformed item of a file raises into a ResultFileError naming the file."""
    try:
        yield
    except KeyError as exc:
        missing = exc.args[0] if exc.args else exc
        raise ResultFileError(f"incomplete result file: missing {missing}", source=str(path)) from None
    except Corrupt as exc:
        raise ResultFileError(f"corrupt result file: {exc}", source=str(path)) from None
    except (AttributeError, TypeError, ValueError, IndexError, OSError, RuntimeError) as exc:
        raise ResultFileError(f"corrupt result file: {type(exc).__name__}: {exc}", source=str(path)) from None


def group_of(f: h5py.File, name: str) -> h5py.Group:
    """``/<name>``, which must be a group (KeyError when absent, Corrupt when a dataset)."""
    if name not in f:
        raise KeyError(f"the /{name} group")
    group = f[name]
    if not isinstance(group, h5py.Group):
        raise Corrupt(f"/{name} is a dataset, expected a group")
    return group


def read_group_members(container: h5py.Group, read_member: Callable) -> dict:
    """``read_member(name, container[name])`` for every member, by name."""
    # names first: h5py's items() generator holds h5py's global lock while suspended, and one
    # abandoned by a failing read_member releases it (or not) whenever it is collected, on
    # whatever thread that is: a corrupt file could then hang another thread's h5py call
    names = list(container.keys())
    return {name: read_member(name, container[name]) for name in names}


def read_file(path: str | Path, kind: str, members: Mapping[str, Callable],
              optional: Iterable[str] = ()) -> tuple[dict, dict[str, dict]]:
    """The one reader of a run's file: its run header (keyword arguments of a :class:`RunHeader`) and, for
    each ``group: read_member`` of ``members``, ``{name: read_member(name, /<group>/<name>)}`` ({} for an
    absent ``optional`` group). A missing or malformed item is a ResultFileError naming the file."""
    optional = set(optional)
    with open_result(path, kind) as f, guarded(path):
        groups = {}
        for group_name, read_member in members.items():
            if group_name in optional and group_name not in f:
                groups[group_name] = {}
                continue
            groups[group_name] = read_group_members(group_of(f, group_name), read_member)
        return read_run_header(f), groups


def completeness(path: str | Path) -> tuple[bool, str]:
    """(complete, reason) of a result file: a run interrupted by Ctrl-C writes what it computed with
    ``complete`` = False and ``incomplete_reason`` = "interrupted" (files without them are complete)."""
    with open_result(path) as f:
        header = read_run_header(f)
        return header["complete"], header["incomplete_reason"]
