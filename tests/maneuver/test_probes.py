"""Probe branches of an envelope (issue 15, the user trial's wrong envelope): after the curves, a few branches
in the branch parameter at other values of each plane's second parameter, started from the curves' exact trims;
the limits they reach that no curve follows are followed as curves ("discovered"); the region is decided by the
branch and the probes together (they must agree on a cell)."""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path

import h5py
import numpy as np
import pytest

from airship_cli import api
from airship_cli.maneuver.probes import probe_targets
from airship_cli.plotting import default_figures
from airship_cli.plotting.envelope_cells import BAD, GOOD, MIXED, agreed
from airship_cli.plotting.two_parameter import _figure_data, _own_first, plane_probes
from airship_cli.results.hdf5 import read_continuation, write_result

DATA = Path(__file__).parent / "data"
TURN = DATA / "descend_turn_rho.yaml"


def scenario(extra: str = "", text: str | None = None):
    return api.scenario_from_text((text or TURN.read_text()) + extra, source=str(TURN), base_dir=DATA)


@cache
def descend_turn(extra: str = ""):
    return api.run_continuation(scenario(extra))


def one_parameter_run(density: float):
    """The user's one-parameter run at ``density`` (SI), no curves: the independent answer."""
    text = TURN.read_text().split("curves:")[0].replace("density_kgpm3: 0.1", f"density_kgpm3: {density!r}")
    return api.run_continuation(scenario(text=text))


def region(result):
    group = _own_first(list(result.curves.values()), plane_probes(list(result.curves.values()), result))
    return _figure_data(group, result)[0]


def test_probe_values_are_spread_over_the_range_away_from_the_branch_on_both_sides_by_length():
    values = probe_targets(0.06, 0.2, 0.1, 4)
    assert values == pytest.approx([0.08, 0.1 + 0.1 / 6, 0.15, 0.1 + 0.5 / 6], abs=1e-15)
    assert probe_targets(0.0, 1.0, 0.0, 2) == pytest.approx([0.25, 0.75])
    assert probe_targets(0.0, 1.0, 0.5, 0) == []


def test_cells_are_decided_only_where_every_line_through_them_agrees():
    assert agreed([{1: GOOD, 2: BAD}, {1: GOOD, 3: BAD}]) == {1: GOOD, 2: BAD, 3: BAD}
    assert agreed([{1: GOOD}, {1: BAD}]) == {1: MIXED}
    assert agreed([{1: MIXED}, {1: GOOD}]) == {1: MIXED}
    assert agreed([{1: GOOD}, {1: GOOD}, {1: BAD}]) == {1: MIXED}


def test_a_probe_branch_discovers_the_rudder_saturation_curve_the_branch_never_reaches():
    """At ρ = 0.1 the rudder never saturates, so no curve can start from the branch; the probe near ρ = 0.15
    reaches SAT rudder_min and its curve in ρ is followed. Against one-parameter runs at the densities of the
    curve's own samples near 0.15 (not its start), the saturation elevator agrees to 1e-6 deg; interpolated at
    ρ = 0.15 it is the user's 21.16 deg (the one-parameter run's, to the curve's chord error)."""
    result = descend_turn()
    assert not [p for p in result.branches["main"].special_points if p.name == "rudder_min"]
    curve = result.curves["rudder_min_density"]
    assert curve.kind == "SAT-rudder_min" and "discovered on the probe branch at density" in curve.source
    assert any("the limit rudder_min is reached" in w and "rudder_min_density" in w for w in result.warnings)
    start = curve.start_parameters[1]
    rows = [i for i in np.argsort(np.abs(curve.parameters[:, 1] - 0.15))
            if abs(curve.parameters[i, 1] - start) > 1e-9][:2]
    for i in rows:
        density, elevator = float(curve.parameters[i, 1]), float(curve.parameters[i, 0])
        (sat,) = [p for p in one_parameter_run(density).branches["main"].special_points if p.name == "rudder_min"]
        assert math.degrees(sat.parameter) == pytest.approx(math.degrees(elevator), abs=1e-6)
    (at_015,) = [p for p in one_parameter_run(0.15).branches["main"].special_points if p.name == "rudder_min"]
    assert math.degrees(at_015.parameter) == pytest.approx(21.16, abs=5e-3)
    order = np.argsort(curve.parameters[:, 1])
    on_curve = np.interp(0.15, curve.parameters[order, 1], curve.parameters[order, 0])
    assert math.degrees(on_curve) == pytest.approx(math.degrees(at_015.parameter), abs=2e-2)


def test_the_envelope_no_longer_claims_the_rudder_saturated_trims_at_rho_0_17_as_stable_feasible():
    """The user's figure shaded (ρ 0.17, δe 22°) stable and feasible; the one-parameter run at ρ = 0.17 is
    infeasible there (rudder past −30°) and stable feasible at 10°: so is the region now."""
    check = one_parameter_run(0.17).branches["main"]
    row = int(np.argmin(np.abs(check.parameter - math.radians(22.0))))
    assert not check.feasible[row]
    row = int(np.argmin(np.abs(check.parameter - math.radians(10.0))))
    assert check.stable[row] and check.feasible[row]
    intervals = region(descend_turn()).interval_at(0.17)
    assert not any(a <= math.radians(22.0) <= b for a, b in intervals)
    assert any(a <= math.radians(10.0) <= b for a, b in intervals)
    without = region(descend_turn("envelope: {probes: 0}\n")).interval_at(0.17)   # what the user saw
    assert any(a <= math.radians(22.0) <= b for a, b in without)


def test_probe_branches_are_ordinary_branches_at_their_own_value_of_the_second_parameter():
    result = descend_turn()
    assert len(result.probes) == 4
    for probe in result.probes.values():
        assert probe.second_name == "density" and probe.second_unit == "kg/m^3"
        assert 0.06 <= probe.second_value <= 0.2 and probe.second_value != 0.1
        density = probe.outputs[:, list(probe.output_names).index("density")] if "density" in probe.output_names \
            else None
        if density is not None:
            assert np.allclose(density, probe.second_value, rtol=0, atol=1e-15)
        assert probe.stop_reason and len(probe) > 10 and "hopf_rho point" in probe.source
    assert descend_turn("envelope: {probes: 0}\n").probes == {}
    assert scenario().probes == 4 and scenario("envelope: {probes: 2}\n").probes == 2


def test_probes_are_written_and_read_back_and_a_file_without_them_still_reads_and_plots(tmp_path):
    result = descend_turn()
    path = write_result(result, tmp_path / "probes.h5")
    back = read_continuation(path)
    assert list(back.probes) == list(result.probes) or set(back.probes) == set(result.probes)
    for name, probe in result.probes.items():
        other = back.probes[name]
        assert other.second_value == probe.second_value and other.second_unit == probe.second_unit
        assert other.source == probe.source and np.array_equal(other.parameter, probe.parameter)
        assert np.array_equal(other.feasible, probe.feasible)
    with h5py.File(path) as f:
        group = f["probes"][next(iter(result.probes))]
        assert group.attrs["second_unit"] == "kg/m^3" and "parameter" in group and "special_points" in group
    assert region(back).interval_at(0.17) == region(result).interval_at(0.17)
    old = write_result(descend_turn("envelope: {probes: 0}\n"), tmp_path / "old.h5")
    with h5py.File(old) as f:
        assert "probes" not in f
    assert read_continuation(old).probes == {}
    assert "curves" in default_figures(read_continuation(old)) and "curves" in default_figures(back)


def test_probes_start_off_stop_at_curves_and_leave_the_plane_below_v_max_not_computed():
    """level_turn_beta stops its branches at V_max: a probe is not started on the V_max curve (it would end
    there at once on one side and run beyond the limit on the other), and its located V_max point (the first
    row of its down half, stitched in reverse) ends its visit there: the cell below the V_max curve, which no
    line enters, stays "not computed" as without probes."""
    root = Path(__file__).resolve().parents[2] / "scenarios" / "envelopes"
    path = root / "level_turn_beta.yaml"
    result = api.run_continuation(api.scenario_from_text(path.read_text(), source=str(path), base_dir=root))
    assert len(result.probes) == 4
    assert all("vmax_beta" not in probe.source for probe in result.probes.values())
    assert all(probe.special_points[0].name == "V_max" for probe in result.probes.values())
    assert region(result).beyond == ("branch:V_max",)


def test_a_hopf_point_of_a_probe_that_no_hopf_curve_passes_near_is_a_warning():
    from types import SimpleNamespace

    from airship_cli.maneuver.curves import SecondParameter
    from airship_cli.maneuver.probes import Plane, _unfollowed

    curve = descend_turn().curves["hopf_rho"]
    second = SecondParameter("density_kgpm3", "density", "density", -1, 1.0, 0.1, "kg/m^3")
    plane = Plane(second, "density_kgpm3", 0.06, 0.2, (curve,))
    row = int(np.argmin(np.abs(curve.parameters[:, 1] - 0.15)))
    on, off = float(curve.parameters[row, 0]), float(curve.parameters[row, 0]) + math.radians(5.0)

    def probe(p1):
        point = SimpleNamespace(kind="H", parameter=p1)
        return SimpleNamespace(name="density_kgpm3=0.15", parameter=np.linspace(0.0, 0.5, 11), second_value=0.15,
                               special_points=(point,), parameter_name="elevator", parameter_unit="rad")

    assert _unfollowed(plane, probe(on)) == []
    (warning,) = _unfollowed(plane, probe(off))
    assert "no H curve in the plane passes near" in warning and "density_kgpm3=0.15" in warning


def test_continue_prints_one_line_per_probe_with_its_value_and_located_points_in_display_units():
    # regression (lead's trial, session 6): `airship continue` printed the discovered curves but nothing of the
    # probes that found them
    from airship_cli.cli.curves_display import probe_summary_line

    result = descend_turn()
    probe = min(result.probes.values(), key=lambda p: abs(p.second_value - 0.15))
    line = probe_summary_line(probe)
    assert line.startswith(f"probe at density = {probe.second_value:.6g} kg/m^3: {len(probe)} points, elevator from ")
    rudder = next(sp for sp in probe.special_points if sp.name == "rudder_min")
    assert f"SAT rudder_min at {math.degrees(rudder.parameter):.6g} deg" in line
    assert "; stop: " in line and "rad" not in line


def test_a_ctrl_c_during_a_curve_leaves_the_result_incomplete_and_starts_no_probe(monkeypatch):
    # regression (review, session 6): an interrupted curve gave complete = True, then all four probes and their
    # discovered curves ran anyway
    from airship_cli.continuation.codim2 import hopf

    calls = {"n": 0}
    residual = hopf.HopfSystem.residual

    def interrupted(self, U, p2):
        calls["n"] += 1
        if calls["n"] == 40:
            raise KeyboardInterrupt
        return residual(self, U, p2)

    monkeypatch.setattr(hopf.HopfSystem, "residual", interrupted)
    result = api.run_continuation(scenario())
    assert calls["n"] >= 40
    assert not result.complete and result.incomplete_reason == "interrupted", result.incomplete_reason
    assert "interrupted" in result.curves["hopf_rho"].stop_reason
    assert result.probes == {}
