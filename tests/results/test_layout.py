"""The generic record writer (issue 13): a record type's Layout is what write_record writes and read_record
reads back; a dataset added later (optional) leaves older files readable."""

from __future__ import annotations

from dataclasses import dataclass

import h5py
import numpy as np
import pytest

from airship_cli.results.h5io import Corrupt, read_record, write_record
from airship_cli.results.layout import Attr, Column, Layout, Table
from airship_cli.results.records import BRANCH_LAYOUT, RUN_LAYOUT, SimulationRun, TrimBranch
from airship_cli.results.records_curves import CURVE_LAYOUT, ManeuverCurve


@dataclass(frozen=True)
class Probe:
    """A toy record: a table, a column, a later optional column and three attributes."""

    states: np.ndarray
    state_names: tuple[str, ...]
    state_units: tuple[str, ...]
    time: np.ndarray
    flag: np.ndarray | None = None
    status: str = "ok"
    tags: tuple[str, ...] = ()
    count: int = 0

    def __len__(self) -> int:
        return len(self.time)


LAYOUT = Layout(tables=(Table("states", "state_names", "state_units"),),
                columns=(Column("time", float, "s"), Column("flag", bool, optional=True)),
                attrs=(Attr("status", str, "ok"), Attr("tags", tuple, ()), Attr("count", int, 0)))


def _probe(flag=True) -> Probe:
    return Probe(states=np.arange(6.0).reshape(3, 2), state_names=("V", "alpha"), state_units=("m/s", "rad"),
                 time=np.array([0.0, 0.5, 1.0]), flag=np.array([True, False, True]) if flag else None,
                 status="departed", tags=("a", "bé"), count=7)


def test_a_record_round_trips_through_its_layout(tmp_path):
    with h5py.File(tmp_path / "p.h5", "w") as f:
        write_record(f.create_group("p"), _probe(), LAYOUT)
    with h5py.File(tmp_path / "p.h5") as f:
        g = f["p"]
        assert list(g["states"].attrs["names"].astype(str)) == ["V", "alpha"]
        assert list(g["states"].attrs["units"].astype(str)) == ["m/s", "rad"]
        assert g["time"].attrs["units"] == "s" and "units" not in g["flag"].attrs
        assert g["flag"].dtype == bool and g.attrs["count"] == 7
        back = Probe(**read_record(g, LAYOUT))
    want = _probe()
    np.testing.assert_array_equal(back.states, want.states)
    np.testing.assert_array_equal(back.flag, want.flag)
    assert (back.state_names, back.state_units, back.status, back.tags, back.count) == \
        (want.state_names, want.state_units, "departed", ("a", "bé"), 7)


def test_an_optional_dataset_absent_from_an_older_file_reads_as_the_records_default(tmp_path):
    with h5py.File(tmp_path / "p.h5", "w") as f:
        write_record(f.create_group("p"), _probe(flag=False), LAYOUT)
        for key in ("status", "tags", "count"):
            del f["p"].attrs[key]                    # a file written before these attributes existed
    with h5py.File(tmp_path / "p.h5") as f:
        assert "flag" not in f["p"]                  # None is not written
        back = Probe(**read_record(f["p"], LAYOUT))
    assert back.flag is None and (back.status, back.tags, back.count) == ("ok", (), 0)


def test_a_column_of_another_length_is_corrupt_naming_it(tmp_path):
    with h5py.File(tmp_path / "p.h5", "w") as f:
        write_record(f.create_group("p"), _probe(), LAYOUT)
        del f["p/time"]
        f["p/time"] = np.zeros(2)
    with h5py.File(tmp_path / "p.h5") as f, pytest.raises(Corrupt, match=r"/p/time has shape \(2,\), expected 3"):
        read_record(f["p"], LAYOUT)


@pytest.mark.parametrize("record, layout", [(TrimBranch, BRANCH_LAYOUT), (SimulationRun, RUN_LAYOUT),
                                            (ManeuverCurve, CURVE_LAYOUT)])
def test_every_layout_row_names_a_field_of_its_record(record, layout):
    fields = set(record.__dataclass_fields__)
    named = {t.key for t in layout.tables} | {t.names for t in layout.tables} | {t.units for t in layout.tables}
    named |= {c.key for c in layout.columns} | {a.key for a in layout.attrs}
    assert named <= fields, named - fields
