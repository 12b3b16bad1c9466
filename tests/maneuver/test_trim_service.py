"""The trim service (maneuver/trims.py): the trim it returns is the branch's own, and calibration's Hopf
location is the engine's located H; the start search takes Newton's trim and needs no scipy.optimize."""

from __future__ import annotations

import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest

from airship_cli import api
from airship_cli.calibration.solve import TargetSolver, scenario_for
from airship_cli.calibration.targets import targets_from_text
from airship_cli.maneuver import build_problem
from airship_cli.maneuver.start import _guesses, newton_from_guesses, newton_start, search
from airship_cli.maneuver.trims import (
    at_parameter,
    branch_unknowns,
    correct_trim,
    hopf_near,
    trim_at,
    trim_at_point,
    trim_at_special,
    trim_near,
)
from airship_cli.model import load_vehicle
from airship_cli.model.domain import MIN_AIRSPEED, TRIM_ANGLE_LIMIT, trim_box, trim_in_domain
from airship_cli.resources import REPO_DIR, scenarios_dir

SAME = 1e-10   # relative: two Newton corrections of the same root (newton_tol 1e-10)


def _close(a, b, tol=SAME):
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert np.max(np.abs(a - b) / (1.0 + np.abs(b))) <= tol


@pytest.fixture(scope="module")
def turn():
    scenario = api.load_scenario(scenarios_dir() / "level_turn.yaml")
    result = api.run_continuation(scenario)
    return build_problem(scenario), result.branches["main"]


def test_the_trim_at_a_stored_point_is_the_branch_point(turn):
    mp, branch = turn
    for i in (0, len(branch) // 3, len(branch) - 1):
        u, lam = trim_at_point(mp, branch, i)
        assert lam == float(branch.parameter[i])
        _close(u, branch_unknowns(mp, branch.states[i], branch.controls[i]))


def test_the_trim_at_a_special_point_is_the_located_point(turn):
    mp, branch = turn
    assert branch.special_points
    for sp in branch.special_points:
        u, lam = trim_at_special(mp, sp)
        assert lam == sp.parameter
        _close(u[:8], sp.states)
        _close(u[8:], np.asarray(sp.controls)[mp.layout.free_index])


def test_the_trim_at_the_start_value_is_the_branchs_first_trim(turn):
    mp, branch = turn
    lam0 = mp.scenario.parameter.start
    i = int(np.argmin(np.abs(np.asarray(branch.parameter) - lam0)))
    assert branch.parameter[i] == pytest.approx(lam0, abs=1e-15)
    _, u = trim_at(mp.scenario, lam0)
    _close(u, branch_unknowns(mp, branch.states[i], branch.controls[i]))


def test_a_warm_start_is_corrected_onto_the_same_trim(turn):
    mp, branch = turn
    i = len(branch) // 2
    lam = float(branch.parameter[i])
    stored = branch_unknowns(mp, branch.states[i], branch.controls[i])
    # each of the two is within newton_tol (1e-10, relative) of the root: they agree to twice that
    _close(trim_near(mp, lam, [stored * (1.0 + 1e-4)], search=False), stored, 2 * SAME)
    _close(correct_trim(mp, stored + 1e-6, lam), stored, 2 * SAME)


def test_newton_from_the_guesses_reaches_the_root_the_search_finds_without_scipy_optimize():
    # every shipped airship scenario: Newton's first plausible trim is the search's root, to rounding
    for name in ("straight_level", "level_turn", "ascend_helical", "ascend_min_time", "descend_speed"):
        scenario = api.load_scenario(scenarios_dir() / f"{name}.yaml")
        mp = build_problem(scenario)
        lam = scenario.parameter.start
        newton = newton_from_guesses(mp, lam)
        found = search(mp, lam)
        assert newton is not None and found.found, name
        _close(newton, correct_trim(mp, found.point, lam), 1e-12)
    code = ("import sys; from airship_cli import api; "
            f"api.run_continuation(api.load_scenario({str(scenarios_dir() / 'level_turn.yaml')!r})); "
            "print('scipy.optimize' in sys.modules)")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, check=True)
    assert run.stdout.strip() == "False"


def test_the_start_search_never_takes_newtons_zero_airspeed_root():
    # straight_level from V = 12 m/s, α = 0: Newton runs to the trivial V = 0 root; the next guess flies
    scenario = api.load_scenario(scenarios_dir() / "straight_level.yaml")
    mp = build_problem(scenario)
    u = newton_from_guesses(mp, scenario.parameter.start)
    assert u[0] == pytest.approx(14.67, abs=0.5) and trim_in_domain(u[:8])


def test_newton_never_takes_a_trim_with_a_surface_deflected_past_90_degrees():
    # the tight turn (paper Eqs. 42-43) of the fins vehicle from V = 12 m/s, α = 0: Newton's full steps run
    # to a "trim" with the rudder at −143° and the aileron at −121°; the next guess gives the turn the
    # search finds (V = 13.02 m/s)
    scenario = api.load_scenario(scenarios_dir() / "level_turn.yaml")
    fins = load_vehicle("stratospheric_gertler_fins")
    scenario = replace(scenario, system=replace(scenario.system, vehicle=fins))
    mp = at_parameter(scenario, np.radians(18.0558))
    names = list(mp.problem.unknown_names)
    first = newton_start(mp, mp.scenario.parameter.start, _guesses(mp)[0])
    assert first is None
    u = newton_from_guesses(mp, mp.scenario.parameter.start)
    assert u[0] == pytest.approx(13.0, abs=0.3)
    assert np.degrees(u[names.index("aileron")]) == pytest.approx(-16.0, abs=1.0)
    assert np.degrees(u[names.index("rudder")]) == pytest.approx(-27.6, abs=1.0)


def test_the_valid_domain_is_one_definition_of_box_and_plausibility():
    names = ("V", "alpha", "beta", "p", "q", "r", "phi", "theta", "throttle")
    lower, upper = trim_box(names)
    assert lower[0] == MIN_AIRSPEED and np.isinf(upper[0])
    assert np.all(lower[[1, 2, 6, 7]] == -TRIM_ANGLE_LIMIT) and np.all(upper[[1, 2, 6, 7]] == TRIM_ANGLE_LIMIT)
    assert np.all(np.isinf(lower[[3, 4, 5, 8]]))
    x = np.array([10.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.2, 0.1])
    assert trim_in_domain(x)
    for i, value in ((0, 0.4), (1, 1.6), (2, -1.6), (6, 1.6), (7, -1.6), (3, np.nan)):
        bad = x.copy()
        bad[i] = value
        assert not trim_in_domain(bad)
    controls = np.radians([0.0, 30.0, -89.9, 90.0, 180.0])     # throttle, elevator, aileron, rudder, tilt
    controls[0] = 5.0                                            # the throttle has no domain of its own
    assert trim_in_domain(x, controls)
    for i, degrees in ((1, 90.01), (2, -95.0), (4, 181.0)):
        bad = controls.copy()
        bad[i] = np.radians(degrees)
        assert not trim_in_domain(x, bad) and trim_in_domain(x)


def test_calibrations_hopf_location_is_the_engines_located_h():
    path = REPO_DIR / "reference" / "calibration.yaml"
    targets = targets_from_text(path.read_text(), str(path), path.parent)
    (target,) = [t for t in targets.targets if t.kind == "hopf"]
    vehicle = load_vehicle("stratospheric_gertler")
    where, sol = TargetSolver().hopf(target, vehicle)
    # independently: the H points of the whole branch of the target's scenario (airship continue)
    branch = api.run_continuation(scenario_for(target, vehicle)).branches["main"]
    hopfs = [sp.parameter for sp in branch.special_points if sp.kind == "H"]
    nearest = min(hopfs, key=lambda lam: abs(lam - target.at_si))
    assert where == pytest.approx(nearest, rel=2e-10)    # two locations, each to location_tol = 1e-10
    osc = sol.eigenvalues[np.abs(sol.eigenvalues.imag) > 1e-4]
    assert np.max(osc.real) == pytest.approx(0.0, abs=1e-8)
    assert sol.parameter == where


def test_no_hopf_in_the_range_is_none(turn):
    mp, branch = turn
    lam0 = mp.scenario.parameter.start
    mp0, u = trim_at(mp.scenario, lam0)
    hopfs = [sp.parameter for sp in branch.special_points if sp.kind == "H"]
    width = 1e-3 * abs(lam0) + 1e-6
    assert not any(abs(h - lam0) < width for h in hopfs)
    assert hopf_near(mp0, u, lam0, lam0 - width, lam0 + width) is None
