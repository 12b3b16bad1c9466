"""Maneuver curves: a located point of a constrained branch continued in a second parameter with
the constraints still imposed, checked against one-parameter continuations."""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from airship_cli import api
from airship_cli.continuation import ContinuationSettings, Event
from airship_cli.maneuver import curves
from airship_cli.maneuver.curves import follow_curve
from airship_cli.maneuver.problem import SecondSlot, build_problem, two_parameter_residual

ROOT = Path(__file__).resolve().parents[2]
STRAIGHT_LEVEL = ROOT / "scenarios" / "straight_level.yaml"
DENSITIES = (0.08, 0.1, 0.12, 0.15, 0.18)


@cache
def level_branch(density: float = 0.075, stop_at_vmax: bool = True):
    text = STRAIGHT_LEVEL.read_text().replace("density_kgpm3: 0.075", f"density_kgpm3: {density!r}")
    if not stop_at_vmax:
        text = text.replace("stop_at: [V_max]", "stop_at: []")
    scenario = api.scenario_from_text(text, source=str(STRAIGHT_LEVEL), base_dir=STRAIGHT_LEVEL.parent)
    return scenario, api.run_continuation(scenario)


def hopf_of(result):
    (h,) = [p for p in result.branches["main"].special_points if p.kind == "H"]
    return h


def test_straight_level_hopf_curve_in_density_agrees_with_branches_at_5_densities():
    scenario, result = level_branch()
    events = tuple(Event(f"rho_{k}", (lambda U, p2, r=r: p2 - r), kind="AT") for k, r in enumerate(DENSITIES))
    st = ContinuationSettings(initial_step=0.01, min_step=1e-7, max_step=0.1, max_points=400,
                              parameter_min=0.06, parameter_max=0.4, events=events)
    curve = follow_curve(result, hopf_of(result), "density_kgpm3", (0.06, 0.4), scenario=scenario, settings=st)
    assert curve.kind == "H" and curve.parameter_names == ("elevator", "density")
    at = {p.name: p for p in curve.special("AT")}
    assert sorted(at) == [f"rho_{k}" for k in range(len(DENSITIES))]
    for k, rho in enumerate(DENSITIES):
        point = at[f"rho_{k}"]
        assert point.parameters[1] == pytest.approx(rho, abs=1e-12)
        branch_h = hopf_of(level_branch(rho)[1])
        assert point.parameters[0] == pytest.approx(branch_h.parameter, abs=1e-6)  # elevator, rad
        row = point.index
        assert curve.omega[row] == pytest.approx(branch_h.frequency, abs=1e-6)
        assert np.max(np.abs(curve.states[row] - branch_h.states)) <= 1e-6 * max(1.0, np.max(np.abs(branch_h.states)))
        assert np.max(np.abs(curve.controls[row] - branch_h.controls)) <= 1e-6
    # the constraints γ = β = φ = 0 hold along the whole curve
    for name in ("gamma", "beta", "phi"):
        values = curve.outputs[:, curve.output_names.index(name)] if name in curve.output_names else \
            curve.states[:, curve.state_names.index(name)]
        assert np.max(np.abs(values)) <= 1e-8
    # the scenario's stop_at: [V_max] ends the curve too, before the GH point
    assert curve.stop_reason == "event" and curve.special_points[-1].name == "V_max"
    assert not curve.special("GH")


def test_straight_level_hopf_curve_has_its_generalized_hopf_point_between_021_and_0215():
    """The issue's finding from three batch sweeps: l1 of the level Hopf changes sign between
    ρ = 0.21 and 0.215 (beyond V_max: the scenario's stop_at is lifted)."""
    scenario, result = level_branch(stop_at_vmax=False)
    curve = follow_curve(result, hopf_of(result), "density_kgpm3", (0.06, 0.4), scenario=scenario, max_points=300)
    (gh,) = curve.special("GH")
    assert 0.21 < gh.parameters[1] < 0.215 and gh.converged
    assert math.isfinite(gh.coefficients["l2"]) and gh.coefficients["omega"] == pytest.approx(0.0471, abs=1e-4)
    # l1 has opposite signs on the two sides of GH: the branch's Hopf at the two densities
    below = hopf_of(level_branch(0.205, stop_at_vmax=False)[1]).lyapunov
    above = hopf_of(level_branch(0.22, stop_at_vmax=False)[1]).lyapunov
    assert below * above < 0


def test_saturation_curve_holds_the_limit_and_agrees_with_branches():
    """The V_max saturation of straight-level flight followed in density: V = V_max along it, and
    at two densities the elevator equals the one-parameter branch's SAT V_max point."""
    scenario, result = level_branch()
    (sat,) = [p for p in result.branches["main"].special_points if p.name == "V_max"]
    rhos = (0.1, 0.15)
    events = tuple(Event(f"rho_{k}", (lambda U, p2, r=r: p2 - r), kind="AT") for k, r in enumerate(rhos))
    st = ContinuationSettings(initial_step=0.01, min_step=1e-7, max_step=0.1, max_points=200,
                              parameter_min=0.06, parameter_max=0.2, events=events)
    curve = follow_curve(result, sat, "density_kgpm3", (0.06, 0.2), scenario=scenario, settings=st)
    assert curve.kind == "SAT-V_max" and curve.stop_reason == "parameter_max"
    v = curve.states[:, curve.state_names.index("V")]
    assert np.max(np.abs(v - sat.states[curve.state_names.index("V")])) <= 1e-9
    at = {p.name: p for p in curve.special("AT")}
    for k, rho in enumerate(rhos):
        (branch_sat,) = [p for p in level_branch(rho)[1].branches["main"].special_points if p.name == "V_max"]
        assert at[f"rho_{k}"].parameters[0] == pytest.approx(branch_sat.parameter, abs=1e-6)
    assert [p.name for p in curve.special("SAT")] == ["throttle_max"]  # a corner: another limit crossed


def test_curve_records_round_trip_through_hdf5(tmp_path):
    import h5py

    from airship_cli.results.curves import read_curves, write_curves

    scenario, result = level_branch(stop_at_vmax=False)
    curve = follow_curve(result, hopf_of(result), "density_kgpm3", (0.06, 0.25), scenario=scenario, max_points=300)
    path = tmp_path / "curves.h5"
    with h5py.File(path, "w") as f:
        write_curves(f.create_group("curves"), {curve.name: curve})
    with h5py.File(path, "r") as f:
        stored = f["curves"][curve.name]["parameters"].attrs["units"]
        units = [u.decode() if isinstance(u, bytes) else u for u in stored]
        assert units == list(curve.parameter_units)
        back = read_curves(f["curves"])[curve.name]
    assert back.kind == "H" and back.source == curve.source and back.parameter_names == curve.parameter_names
    for key in ("parameters", "states", "controls", "outputs", "eigenvalues", "neutral_saddle", "special_mask"):
        np.testing.assert_array_equal(getattr(back, key), getattr(curve, key))
    np.testing.assert_array_equal(np.isnan(back.omega), np.isnan(curve.omega))
    assert back.state_units == curve.state_units and back.output_names == curve.output_names
    assert [(p.kind, p.name, p.index, p.parameters, p.coefficients) for p in back.special_points] == \
        [(p.kind, p.name, p.index, p.parameters, p.coefficients) for p in curve.special_points]
    assert "GH" in [p.kind for p in back.special_points]
    assert all(p.coefficients["l2_error"] > 0.0 for p in back.special_points if p.kind == "GH")  # by differences


LEVEL_TURN = ROOT / "scenarios" / "level_turn.yaml"


@cache
def turn_branch(beta_deg: float = -25.0):
    text = LEVEL_TURN.read_text().replace("beta_deg: -25.0", f"beta_deg: {beta_deg!r}")
    scenario = api.scenario_from_text(text, source=str(LEVEL_TURN), base_dir=LEVEL_TURN.parent)
    return scenario, api.run_continuation(scenario)


def test_level_turn_envelope_corner_is_where_a_branch_at_that_beta_meets_hopf_and_throttle_saturation():
    """The Hopf curve in (δe, β) crosses the throttle saturation; the throttle saturation curve has its
    Hopf point at the same corner; and the one-parameter branch at the corner's β has its Hopf point and
    its throttle_max saturation at that same elevator."""
    scenario, result = turn_branch()
    points = result.branches["main"].special_points
    hopf = next(p for p in points if p.kind == "H")
    throttle = next(p for p in points if p.name == "throttle_max")
    h_curve = follow_curve(result, hopf, "beta_deg", (-35.0, -5.0), scenario=scenario)
    sat_curve = follow_curve(result, throttle, "beta_deg", (-35.0, -5.0), scenario=scenario)
    assert h_curve.parameter_names == ("elevator", "beta_target") and sat_curve.kind == "SAT-throttle_max"
    (corner,) = [p for p in h_curve.special("SAT") if p.name == "throttle_max"]
    (other,) = sat_curve.special("H")
    assert other.parameters == pytest.approx(corner.parameters, abs=1e-7)
    beta = math.degrees(corner.parameters[1])
    branch_points = turn_branch(beta)[1].branches["main"].special_points
    h_at = next(p for p in branch_points if p.kind == "H")
    sat_at = next(p for p in branch_points if p.name == "throttle_max")
    assert h_at.parameter == pytest.approx(corner.parameters[0], abs=1e-6)
    assert sat_at.parameter == pytest.approx(corner.parameters[0], abs=1e-6)
    # β is held along the curve at its target (the freed rudder holds it)
    beta_col = h_curve.states[:, h_curve.state_names.index("beta")]
    np.testing.assert_allclose(beta_col, h_curve.parameters[:, 1], atol=1e-9)


def _with_curve(tmp_path):
    from dataclasses import replace

    from airship_cli.results.hdf5 import write_result

    scenario, result = level_branch(stop_at_vmax=False)
    curve = follow_curve(result, hopf_of(result), "density_kgpm3", (0.06, 0.1), scenario=scenario, max_points=20)
    return result, write_result(replace(result, curves={curve.name: curve}), tmp_path / "with_curves.h5")


def test_files_with_curves_are_schema_version_2_and_files_without_stay_1(tmp_path):
    import h5py

    from airship_cli.results.hdf5 import EXTENDED_SCHEMA_VERSION, SCHEMA_VERSION, write_result

    result, path = _with_curve(tmp_path)
    plain = write_result(result, tmp_path / "plain.h5")
    with h5py.File(path) as f, h5py.File(plain) as g:
        assert (int(f.attrs["schema_version"]), int(g.attrs["schema_version"])) == (2, 1)
    assert (EXTENDED_SCHEMA_VERSION, SCHEMA_VERSION) == (2, 1)
    back = api.read_result(path).curves
    assert len(back) == 1 and len(next(iter(back.values()))) > 1


def test_a_version_1_file_with_curves_still_reads_and_version_3_is_refused(tmp_path):
    import h5py

    from airship_cli.errors import ResultFileError

    _, path = _with_curve(tmp_path)
    expected = api.read_result(path).curves
    with h5py.File(path, "r+") as f:
        f.attrs["schema_version"] = 1  # written before the bump
    back = api.read_result(path).curves
    assert list(back) == list(expected)
    for name, curve in expected.items():
        np.testing.assert_array_equal(back[name].parameters, curve.parameters)
    with h5py.File(path, "r+") as f:
        f.attrs["schema_version"] = 3
    with pytest.raises(ResultFileError, match="schema version 1 or 2"):
        api.read_result(path)


def test_compiled_curve_jacobians_equal_complex_steps_of_the_residual_to_the_bit():
    """The curve problem's value, Jacobian (one point, batched) and Jacobian-vector products from the
    compiled trim kernels are the numbers of complex steps of its residual (issue 15's speed)."""
    scenario, result = level_branch()
    mp = build_problem(scenario)
    second = curves.second_parameter(mp, "density_kgpm3")
    problem = curves.two_parameter_problem(mp, second)
    residual = two_parameter_residual(mp.layout, SecondSlot(second.kind, second.index))
    X = np.concatenate([curves._unknowns(mp, hopf_of(result)), [hopf_of(result).parameter, second.value]])
    reference = curves._complex_step(residual)
    u, p1, p2 = X[:-2], X[-2], X[-1]
    F, J = problem.value_and_jacobian(u, p1, p2)
    assert np.array_equal(J, reference(u, p1, p2)) and np.array_equal(problem.jacobian(u, p1, p2), J)
    assert np.array_equal(F, residual(u, float(p1), float(p2)))
    cols = X[:, None] * (1.0 + 1e-3 * np.arange(3))[None, :]
    assert np.array_equal(problem.jacobian(cols[:-2], cols[-2], cols[-1]), reference(cols[:-2], cols[-2], cols[-1]))
    v = np.random.default_rng(2).standard_normal((u.size, 3))
    products = problem.directional(cols[:-2], cols[-2], cols[-1], v)
    expected = np.einsum("kij,jk->ik", reference(cols[:-2], cols[-2], cols[-1])[:, :, :u.size], v)
    assert np.max(np.abs(products - expected)) <= 1e-12 * np.max(np.abs(expected))
