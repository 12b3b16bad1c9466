"""How a record type is stored in its HDF5 group, as data: a :class:`Layout` names the record's tables of
named columns, its single datasets and its attributes. It is declared beside the record type
(:mod:`airship_cli.results.records`); :func:`airship_cli.results.h5io.write_record` writes a record by it and
:func:`~airship_cli.results.h5io.read_record` reads one back. A new dataset of a record is one more row."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Table:
    """A table of named columns: the record's field ``key`` (rows × columns) with the fields ``names``
    and ``units`` (one entry per column) as the dataset's ``names`` and ``units`` attributes."""

    key: str
    names: str
    units: str


@dataclass(frozen=True)
class Column:
    """The record's field ``key`` as a dataset of ``dtype`` (a ``units`` attribute when ``unit`` is given).
    ``optional``: not written while the field is None, and a file without it (one written before the
    dataset existed) reads back with the record's default."""

    key: str
    dtype: Any = float
    unit: str | None = None
    optional: bool = False


@dataclass(frozen=True)
class Attr:
    """The record's field ``key`` as a group attribute of type ``kind`` (``tuple``: strings); ``default``
    when a file has none (files written before it)."""

    key: str
    kind: type = str
    default: Any = ""


@dataclass(frozen=True)
class Layout:
    """How a record type is stored in its group: what :func:`write_record` writes and :func:`read_record`
    reads back. A dataset of a new field is one more row here."""

    tables: tuple[Table, ...] = ()
    columns: tuple[Column, ...] = ()
    attrs: tuple[Attr, ...] = ()
