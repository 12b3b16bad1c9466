"""HDF5 result files: written atomically, read back into equal objects, foreign files refused."""

from __future__ import annotations

import h5py
import numpy as np
import pytest

from airship_cli.errors import OutputExistsError, ResultFileError
from airship_cli.results import SCHEMA_VERSION, read_result, write_result
from airship_cli.results.atomic import atomic_path
from tests.maneuver.synthetic import synthetic_result


def test_round_trip_gives_equal_branches(tmp_path):
    result = synthetic_result()
    path = write_result(result, tmp_path / "r.h5")
    back = read_result(path)
    a, b = result.branches["main"], back.branches["main"]
    for key in ("parameter", "states", "controls", "outputs", "eigenvalues", "n_unstable", "stable", "feasible"):
        np.testing.assert_array_equal(getattr(a, key), getattr(b, key))
    for key in ("state_names", "state_units", "control_names", "output_units", "free", "stop_reason"):
        assert getattr(a, key) == getattr(b, key)
    assert len(b.special_points) == 2
    h = b.special_points[0]
    assert (h.kind, h.index, h.frequency, h.lyapunov, h.converged) == ("H", 4, 0.5, -0.1, True)
    np.testing.assert_array_equal(h.states, a.special_points[0].states)
    assert back.scenario_text == result.scenario_text and back.warnings == ("careful",)


def test_file_attributes_follow_the_schema(tmp_path):
    path = write_result(synthetic_result(), tmp_path / "r.h5")
    with h5py.File(path) as f:
        assert f.attrs["schema_version"] == SCHEMA_VERSION
        assert f.attrs["kind"] == "continuation"
        states = f["branches/main/states"]
        assert list(states.attrs["units"]) == ["m/s", "rad", "rad"]
        assert f["branches/main/eigenvalues"].dtype.kind == "c"


def test_existing_output_is_not_overwritten_without_flag(tmp_path):
    path = tmp_path / "r.h5"
    write_result(synthetic_result(), path)
    with pytest.raises(OutputExistsError):
        write_result(synthetic_result(), path)
    write_result(synthetic_result(), path, overwrite=True)


def test_interrupted_write_leaves_no_file(tmp_path):
    path = tmp_path / "r.h5"
    with pytest.raises(KeyboardInterrupt):
        with atomic_path(path, overwrite=False) as tmp:
            tmp.write_bytes(b"partial")
            raise KeyboardInterrupt
    assert list(tmp_path.iterdir()) == []


def test_foreign_hdf5_file_is_refused(tmp_path):
    path = tmp_path / "other.h5"
    with h5py.File(path, "w") as f:
        f["x"] = 1
    with pytest.raises(ResultFileError, match="schema version"):
        read_result(path)


def test_non_hdf5_file_is_refused(tmp_path):
    path = tmp_path / "text.h5"
    path.write_text("hello")
    with pytest.raises(ResultFileError, match="not an HDF5"):
        read_result(path)


def test_result_files_get_the_ordinary_file_mode(tmp_path):
    # regression: mkstemp creates 0600 files; a result is an ordinary file (0666 less the umask)
    import os

    mask = os.umask(0)
    os.umask(mask)
    path = write_result(synthetic_result(), tmp_path / "r.h5")
    assert path.stat().st_mode & 0o777 == 0o666 & ~mask


def test_an_output_under_a_file_or_in_an_unwritable_folder_is_refused_before_the_run(tmp_path, monkeypatch):
    from airship_cli.errors import InputError
    from airship_cli.results.atomic import check_output

    (tmp_path / "plain").write_text("x")
    with pytest.raises(InputError) as err:
        check_output(tmp_path / "plain" / "out.h5", overwrite=False)
    assert "not a folder" in err.value.message
    monkeypatch.setattr("os.access", lambda path, mode: False)        # root may write anywhere: simulate
    with pytest.raises(InputError) as err:
        check_output(tmp_path / "out.h5", overwrite=False)
    assert "not writable" in err.value.message and err.value.source == str(tmp_path)
