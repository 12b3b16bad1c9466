"""The golden net in `make test`: every shipped scenario (in-process) against its golden copy, and the
comparison itself against changes of known size. `make regress` runs the whole net (sweeps and batch
summaries through the Dask runner too)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.golden.canonical import MAX_ROWS, canonical, column_stats, decimation
from tests.golden.cases import ROOT, quick_tasks, run_in_process
from tests.golden.compare import compare, table
from tests.golden.store import describe, load_golden, same


@pytest.mark.parametrize("case", [t.name for t in quick_tasks()])
def test_every_shipped_scenario_matches_its_golden(case, tmp_path):
    golden = load_golden(case)
    assert golden is not None, f"no golden for {case}: run make regress-update"
    (task,) = quick_tasks(names=(case,))
    differences = compare(case, canonical(run_in_process(task, tmp_path)), golden)
    assert not differences, "results moved (if intended: make regress-update)\n" + table(differences)


def _straight_level_with_drag(tmp_path: Path, factor: float) -> Path:
    """straight_level with the vehicle's axial drag coefficient scaled (a copy of the vehicle file)."""
    vehicle = (ROOT / "vehicles" / "stratospheric_gertler.yaml").read_text()
    key = "axial_drag_coefficient:"
    line = next(x for x in vehicle.splitlines() if x.strip().startswith(key))
    value = float(line.split(key)[1].split("#")[0])
    (tmp_path / "vehicle.yaml").write_text(vehicle.replace(line, f"  {key} {value * factor!r}", 1))
    scenario = (ROOT / "scenarios" / "straight_level.yaml").read_text()
    lines = [f"vehicle: {tmp_path / 'vehicle.yaml'}" if x.startswith("vehicle:") else x for x in scenario.splitlines()]
    path = tmp_path / "straight_level.yaml"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_a_relative_change_of_1e_6_in_the_axial_drag_fails_and_names_the_datasets(tmp_path):
    from airship_cli.batch.plan import plan_batch

    (task,) = plan_batch([_straight_level_with_drag(tmp_path, 1 + 1e-6)]).tasks
    found = compare("straight_level", canonical(run_in_process(task, tmp_path)), load_golden("straight_level"))
    moved = {d.key.split("[")[0] for d in found if d.change == "value"}
    assert {"/branches/main/states", "/branches/main/controls", "/branches/main/eigenvalues",
            "/branches/main/special_points/parameter"} <= moved, table(found)
    assert "/@vehicle_yaml" in {d.key for d in found}
    assert all(d.size > 1e-9 for d in found if d.change == "value")


def _flat(**arrays) -> dict[str, np.ndarray]:
    return {k.replace("__", "/"): np.asarray(v) for k, v in arrays.items()}


def test_changes_below_1e_9_relative_pass_and_above_fail():
    golden = _flat(x=np.array([[15.0, 0.02], [16.0, 0.03]]))
    assert not compare("c", _flat(x=golden["x"] * (1 + 5e-10)), golden)
    (d,) = compare("c", _flat(x=golden["x"] * np.array([[1, 1], [1, 1 + 2e-9]])), golden)
    assert d.key == "x" and d.where == "row 1,1" and d.size == pytest.approx(2e-9, rel=1e-6)


def test_rounding_noise_on_an_exact_zero_is_not_a_change_but_a_real_small_value_is():
    golden = _flat(p=np.array([1e-17, 0.0, 0.3]))
    assert not compare("c", _flat(p=np.array([-3e-17, 2e-16, 0.3])), golden)
    assert compare("c", _flat(p=np.array([1e-13, 0.0, 0.3])), golden)


def test_nan_matches_nan_and_infinities_match_only_by_sign():
    golden = _flat(r=np.array([np.nan, np.inf, 1.0]))
    assert not compare("c", _flat(r=np.array([np.nan, np.inf, 1.0])), golden)
    assert compare("c", _flat(r=np.array([np.nan, -np.inf, 1.0])), golden)
    assert compare("c", _flat(r=np.array([0.0, np.inf, 1.0])), golden)


def test_special_point_kinds_shapes_strings_and_flags_must_match_exactly():
    golden = _flat(special_points__kind=np.array(["H", "LP"]), s=np.array("down: EVENT"), f=np.array([True, False]))
    found = compare("c", _flat(special_points__kind=np.array(["H", "LP", "H"]), s=np.array("down: V_max"),
                               f=np.array([True, True])), golden)
    changes = {d.key: d for d in found}
    assert changes["special_points"].change == "special points" and changes["special_points"].now == "H×2, LP×1"
    assert changes["s"].change == "text" and changes["f"].change == "value"
    assert {d.change for d in compare("c", _flat(s=np.array("x")), _flat(s=np.array("x"), t=np.array(1)))} == {
        "missing"}


def test_a_stability_flag_may_flip_only_where_a_golden_real_part_is_zero_within_tolerance():
    eig = np.array([[-1e-17 + 0.05j, -1e-17 - 0.05j], [-0.01 + 0.05j, -0.01 - 0.05j]])
    golden = _flat(b__eigenvalues=eig, b__stable=np.array([True, True]), b__n_unstable=np.array([0, 0]))
    at_hopf = _flat(b__eigenvalues=eig + np.array([[2e-17, 2e-17], [0, 0]]), b__stable=np.array([False, True]),
                    b__n_unstable=np.array([2, 0]))
    assert not compare("c", at_hopf, golden)
    elsewhere = dict(at_hopf, **{"b/stable": np.array([True, False]), "b/n_unstable": np.array([0, 2])})
    assert {d.key for d in compare("c", elsewhere, golden)} == {"b/stable", "b/n_unstable"}


def test_stable_fixed_density_only_may_flip_where_the_fixed_density_spectrum_is_on_the_boundary():
    # stable_fixed_density_only = stable and not stable_altitude: a located Hopf row of the 8×8 spectrum
    # flips it with `stable`, whatever the altitude spectrum says
    eig = np.array([[-1e-17 + 0.05j, -1e-17 - 0.05j], [-0.01 + 0.05j, -0.01 - 0.05j]])
    alt = np.array([[-1e-5 + 0.05j, -1e-5 - 0.05j, -0.2], [-0.01 + 0.05j, -0.01 - 0.05j, -0.2]])
    golden = _flat(b__eigenvalues=eig, b__eigenvalues_altitude=alt,
                   b__stable_fixed_density_only=np.array([False, False]))
    at_hopf = dict(golden, **{"b/stable_fixed_density_only": np.array([True, False])})
    assert not compare("c", at_hopf, golden)
    elsewhere = dict(golden, **{"b/stable_fixed_density_only": np.array([False, True])})
    assert {d.key for d in compare("c", elsewhere, golden)} == {"b/stable_fixed_density_only"}


def test_the_checkout_folder_in_a_text_is_not_part_of_the_result(tmp_path):
    import h5py

    from tests.golden.canonical import REPO

    for name, folder in (("a.h5", REPO), ("b.h5", "/elsewhere/clone")):
        with h5py.File(tmp_path / name, "w") as f:
            f.attrs["message"] = f"read {folder}/vehicles/x.yaml"
    assert same(canonical(tmp_path / "a.h5"), {"/@message": np.array("read <repo>/vehicles/x.yaml")})


def test_complex_eigenvalues_are_compared_in_real_and_imaginary_parts():
    golden = _flat(e=np.array([[-0.01 + 0.4j, -0.01 - 0.4j]]))
    assert compare("c", _flat(e=np.array([[-0.01 + 0.4000001j, -0.01 - 0.4j]])), golden)
    assert not compare("c", _flat(e=golden["e"].copy()), golden)


def test_long_time_series_keep_decimated_rows_and_statistics_over_every_row():
    rows = decimation(MAX_ROWS * 3 + 7)
    assert rows[0] == 0 and rows[-1] == MAX_ROWS * 3 + 6 and len(rows) <= MAX_ROWS + 2
    series = np.linspace(0.0, 1.0, MAX_ROWS * 3 + 7)[:, None]
    moved = series.copy()
    moved[1, 0] += 1e-6   # a row the decimation drops: the statistics still see it
    assert 1 not in rows
    assert not np.array_equal(column_stats(series), column_stats(moved))


def test_the_index_lists_every_key_and_shows_flag_runs():
    text = describe(_flat(stable=np.array([False] * 3 + [True] * 5), V=np.array([[1.0], [2.0], [3.0], [4.0], [5.0]])))
    assert "true 5 of 8: F 0-2, T 3-7" in text and "min 1 max 5 mean 3" in text


def _run_with_threads(n: int, out: Path) -> dict:
    env = {**os.environ, "OMP_NUM_THREADS": str(n), "OPENBLAS_NUM_THREADS": str(n), "MKL_NUM_THREADS": str(n)}
    code = ("import sys; from pathlib import Path; from tests.golden.cases import quick_tasks, run_in_process; "
            "run_in_process(quick_tasks(names=('level_turn',))[0], Path(sys.argv[1]))")
    out.mkdir()
    subprocess.run([sys.executable, "-c", code, str(out)], check=True, env=env, cwd=ROOT, timeout=300)
    return canonical(out / "level_turn.h5")


def test_results_are_bit_identical_under_one_and_two_blas_threads(tmp_path):
    assert same(_run_with_threads(1, tmp_path / "one"), _run_with_threads(2, tmp_path / "two"))
