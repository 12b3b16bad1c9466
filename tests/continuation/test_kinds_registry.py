"""The table of special-point kinds and the detector protocol (issue 13)."""

from __future__ import annotations

import math

import pytest

from airship_cli.continuation import (
    BRANCH_POINT,
    FOLD,
    HOPF,
    ContinuationSettings,
    Event,
    Field,
    Kind,
    continue_branch,
    register_kind,
)
from airship_cli.continuation import examples as ex
from airship_cli.continuation import kinds as table
from airship_cli.continuation.detectors import BUILTIN_DETECTORS, detectors_for


@pytest.fixture
def scratch_kind():
    yield "ZZ"
    table.unregister_kind("ZZ")


def test_the_builtin_rows_say_what_the_layers_read():
    assert table.selectable_labels() == ("LP", "H", "BP") == table.default_detect()
    assert table.counted_labels() == ("LP", "H", "BP", "SAT", "USER")      # special_counts columns, in order
    assert {k.label for k in table.kinds() if k.ends_stability} == {"LP", "H", "BP"}
    assert {k.label for k in table.kinds() if k.ends_feasibility} == {"SAT"}
    assert [f.name for f in table.branch_fields()] == ["frequency", "period", "lyapunov"]   # the HDF5 columns
    assert {k.label for k in table.kinds(table.LEVEL_CURVE)} == {"CP", "BT", "ZH", "GH", "HH"}
    assert {k.label for k in table.kinds(table.LEVEL_CYCLE)} == {"LPC", "PD", "NS"}
    assert table.kind("GH").field_names() == ("l2", "l2_error", "omega")


def test_an_unknown_label_gets_a_named_fallback_row():
    row = table.kind("SOMETHING")
    assert (row.label, row.named, row.marker, row.color, row.selectable) == ("SOMETHING", True, "o", "black", False)


def test_a_builtin_row_cannot_be_replaced_nor_removed():
    with pytest.raises(ValueError, match="built in"):
        register_kind(Kind("LP", "my fold"))
    with pytest.raises(ValueError, match="built in"):
        table.unregister_kind("H")


def test_a_registered_label_is_replaced_only_on_request(scratch_kind):
    register_kind(Kind(scratch_kind, "first"))
    with pytest.raises(ValueError, match="already registered"):
        register_kind(Kind(scratch_kind, "second"))
    register_kind(Kind(scratch_kind, "second"), replace=True)
    assert table.kind(scratch_kind).name == "second"


def test_fields_of_a_registered_kind_join_the_branch_columns_only_where_its_points_are(scratch_kind):
    register_kind(Kind(scratch_kind, "toy", records=(Field("gain", "1/s"),)))
    assert [f.name for f in table.branch_fields()] == ["frequency", "period", "lyapunov"]
    assert [f.name for f in table.branch_fields([scratch_kind])][-1] == "gain"


def test_detect_selects_the_engine_detectors_in_the_engine_order():
    assert detectors_for(["H", "LP"], problem=None) == (FOLD, HOPF)
    assert detectors_for([], problem=None) == ()
    assert BUILTIN_DETECTORS == (FOLD, BRANCH_POINT, HOPF)


def test_a_kind_without_a_detector_cannot_be_selected(scratch_kind):
    register_kind(Kind(scratch_kind, "display only"))
    with pytest.raises(ValueError, match="no detector"):
        detectors_for([scratch_kind], problem=None)


def test_a_detector_factory_must_return_a_detector(scratch_kind):
    register_kind(Kind(scratch_kind, "bad", selectable=True, detector=lambda problem: "not a detector"))
    with pytest.raises(ValueError, match="expected a Detector"):
        detectors_for([scratch_kind], problem=None)


def test_an_event_may_not_take_an_engine_kind():
    with pytest.raises(ValueError, match="reserved"):
        Event("x", lambda u, lam: 0.0, kind="BP")


def test_settings_take_only_detectors():
    with pytest.raises(ValueError, match="sequence of Detector"):
        ContinuationSettings(detectors=("LP",))


def test_without_detectors_the_engine_finds_only_events():
    problem, u0, r0 = ex.fold()
    settings = ContinuationSettings(initial_step=0.05, max_step=0.05, max_points=100)
    with_fold = continue_branch(problem, u0, r0, settings)
    assert [p.kind for p in with_fold.special_points] == ["LP"]
    level = float(with_fold.special_points[0].unknowns[0]) * 0.5
    event = Event("half", lambda u, lam: float(u[0]), value=level, kind="HALF")
    quiet = continue_branch(problem, u0, r0, ContinuationSettings(initial_step=0.05, max_step=0.05, max_points=100,
                                                                  detectors=(), events=(event,)))
    assert [p.kind for p in quiet.special_points] == ["HALF"]
    assert math.isclose(float(quiet.special_points[0].unknowns[0]), level, abs_tol=1e-8)
    assert math.isclose(quiet.special_points[0].parameter, level * math.exp(-level), abs_tol=1e-9)  # r = x e^-x
    assert quiet.special_points[0].data == {}
