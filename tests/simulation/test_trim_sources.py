"""Trim references: from a scenario (continued once, cached) or a result file; by parameter, special point,
designed point, branch point; or solved on the spot. All give exact trims of their own vehicle."""

from __future__ import annotations

import math

import numpy as np
import pytest

from airship_cli.errors import ScenarioError
from airship_cli.resources import scenarios_dir
from airship_cli.simulation import simulation_from_text
from airship_cli.simulation.trims import resolve_trim
from tests.simulation.conftest import sim_text


def trim_of(reference: str, base=None):
    sim = simulation_from_text(sim_text(reference, "- {name: h, hold: {}, until: {time_s: 1}}\n"), "t.yaml",
                               base_dir=base or scenarios_dir())
    return resolve_trim(sim.initial_trim)


def residual(trim) -> float:
    from airship_cli.model import state_derivative

    return float(np.max(np.abs(state_derivative(trim.states, trim.controls, trim.density, trim.vehicle))))


def test_a_parameter_pick_is_an_exact_trim_at_that_value():
    trim, warnings = trim_of("{scenario: straight_level.yaml, pick: {parameter_deg: 1.3145}}")
    assert residual(trim) < 1e-9 and trim.stable and trim.feasible and not warnings
    assert trim.controls[1] == pytest.approx(math.radians(1.3145), abs=1e-12)
    assert trim.states[0] == pytest.approx(14.76, abs=0.05)          # the paper's Eq. 40: 14.6671 m/s


def test_solving_on_the_spot_gives_the_same_trim():
    picked, _ = trim_of("{scenario: straight_level.yaml, pick: {parameter_deg: 1.3145}}")
    solved, _ = trim_of("{scenario: straight_level.yaml, at: {parameter_deg: 1.3145}}")
    np.testing.assert_allclose(solved.states, picked.states, atol=1e-8)
    np.testing.assert_allclose(solved.controls, picked.controls, atol=1e-8)


def test_a_special_point_pick_is_the_located_hopf():
    trim, _ = trim_of("{scenario: straight_level.yaml, pick: {special: H}}")
    assert residual(trim) < 1e-9
    assert np.max(trim.eigenvalues.real) == pytest.approx(0.0, abs=1e-4)


def test_designed_and_point_picks():
    trim, _ = trim_of("{scenario: straight_level.yaml, pick: {designed: minimum energy}}")
    assert trim.stable and residual(trim) < 1e-9
    first, _ = trim_of("{scenario: straight_level.yaml, pick: {point: 0}}")
    assert residual(first) < 1e-9


def test_a_result_file_gives_the_same_trim_as_its_scenario(tmp_path):
    from airship_cli import api

    result = api.run_continuation(api.load_scenario(scenarios_dir() / "straight_level.yaml"))
    api.write_result(result, tmp_path / "sl.h5")
    stored, _ = trim_of("{result: sl.h5, branch: main, pick: {parameter_deg: 1.3145}}", base=tmp_path)
    fresh, _ = trim_of("{scenario: straight_level.yaml, pick: {parameter_deg: 1.3145}}")
    np.testing.assert_allclose(stored.states, fresh.states, atol=1e-9)
    with pytest.raises(ScenarioError, match="no branch 'side'"):
        trim_of("{result: sl.h5, branch: side, pick: {parameter_deg: 1.3145}}", base=tmp_path)


def test_a_value_off_the_branch_is_an_error_naming_the_reference():
    with pytest.raises(ScenarioError) as info:
        trim_of("{scenario: straight_level.yaml, pick: {parameter_deg: 80}}")
    assert info.value.key == "initial.trim" and "not on the branch" in info.value.message


def test_without_a_stable_designed_turn_allow_unstable_picks_among_feasible_trims():
    strict = "{scenario: level_turn.yaml, pick: {designed: tightest turn}}"
    try:
        trim, _ = trim_of(strict)
    except ScenarioError as exc:        # the present calibration (issue 6): no stable level turn at beta = -25
        assert "allow_unstable" in exc.message
        trim, warnings = trim_of(strict.replace("turn}", "turn, allow_unstable: true}"))
        assert any("among the feasible" in w for w in warnings)
    else:
        assert trim.stable
    assert trim.feasible and trim.output("turn_radius") != 0.0


def _fake_source(parameter):
    from types import SimpleNamespace

    p = np.asarray(parameter, float)
    branch = SimpleNamespace(parameter=p, parameter_name="elevator", parameter_unit="rad",
                             states=np.arange(p.size, dtype=float)[:, None] * np.ones((1, 8)),
                             controls=np.zeros((p.size, 5)))
    return SimpleNamespace(branch=branch, problem=SimpleNamespace(layout=SimpleNamespace(free_index=[0])))


def test_a_pick_at_a_stored_branch_point_counts_that_passage_once():
    from airship_cli.simulation.spec import Where
    from airship_cli.simulation.trims import _at_parameter

    where = Where("t.yaml", "initial.trim", 4)
    monotone = _fake_source([0.0, 1.0, 2.0, 3.0])
    u, lam = _at_parameter(monotone, 1.0, 0, where)
    assert lam == 1.0 and u[0] == 1.0                       # the stored point itself
    with pytest.raises(ScenarioError, match="passes elevator = 57.2958 deg 1 time"):
        _at_parameter(monotone, 1.0, 1, where)
    folded = _fake_source([0.0, 1.0, 2.0, 1.0, 0.0])         # passes 1.0 twice, at points 1 and 3
    assert [_at_parameter(folded, 1.0, k, where)[0][0] for k in (0, 1)] == [1.0, 3.0]
    assert [_at_parameter(folded, 1.5, k, where)[0][0] for k in (0, 1)] == [1.5, 2.5]
    with pytest.raises(ScenarioError, match="2 time"):
        _at_parameter(folded, 1.0, 2, where)
    with pytest.raises(ScenarioError, match="not on the branch"):
        _at_parameter(folded, 5.0, 0, where)


def test_a_pick_off_the_branch_names_its_parameter_in_degrees_with_the_unit():
    # regression (user trial): "elevator = 0.785398 (rad) is not on the branch (it spans 0.040594 .. 0.523599)"
    from airship_cli.simulation.spec import Where
    from airship_cli.simulation.trims import _at_parameter

    where = Where("t.yaml", "initial.trim", 4)
    source = _fake_source(np.radians([2.5, 10.0, 30.0]))
    with pytest.raises(ScenarioError) as info:
        _at_parameter(source, np.radians(45.0), 0, where)
    assert "elevator = 45 deg is not on the branch (it spans 2.5 deg .. 30 deg)" in str(info.value)
