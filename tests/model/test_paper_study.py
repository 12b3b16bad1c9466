"""The default vehicle against the paper's qualitative results (numbers from study_paper.py)."""

from __future__ import annotations

import numpy as np
import pytest
from paper_trims import DEG, PAPER, eigenvalues, gamma_of, solve_trim, vehicle_for

LEVEL = [lambda x, u: gamma_of(x), lambda x, u: x[2], lambda x, u: x[6]]


def level_trim(vehicle, elevator_deg):
    t = PAPER["level_cruise"]
    x, u, ok = solve_trim(vehicle, 0.075, t["x"], t["u"], {1: elevator_deg * DEG, 4: 0.0}, [0, 2, 3], LEVEL)
    assert ok
    return x, u


def max_oscillatory_real(ev):
    return max(e.real for e in ev if abs(e.imag) > 1e-5)


def test_level_cruise_trim_is_near_the_paper_and_stable(vehicle):
    x, u = level_trim(vehicle, 1.3145)
    # tolerances: the goal of issue 6 (5 %, angles 0.5°); the plain calibration gives 14.71, -0.53°, 0.193
    assert x[0] == pytest.approx(14.667, rel=0.05)
    assert x[1] / DEG == pytest.approx(-0.481, abs=0.5)
    assert u[0] == pytest.approx(0.1913, rel=0.05)
    assert eigenvalues(vehicle, x, u, 0.075).real.max() < 0


def test_level_speed_rises_as_the_elevator_falls_into_a_pendulum_hopf(vehicle):
    speeds = [level_trim(vehicle, de)[0][0] for de in (6.0, 3.0, 1.3145)]
    assert np.all(np.diff(speeds) > 0)
    before = level_trim(vehicle, 0.85)
    after = level_trim(vehicle, 0.70)
    assert max_oscillatory_real(eigenvalues(vehicle, *before, 0.075)) < 0
    assert max_oscillatory_real(eigenvalues(vehicle, *after, 0.075)) > 0
    # paper: Hopf at 15.77 m/s, δe = 1.07°; ours (plain calibration): δe = 0.78°, within 5 % of the range
    assert 15.0 < before[0][0] < after[0][0] < 19.0


def test_tight_turn_needs_the_paper_controls(vehicle):
    t = PAPER["turn_tight"]
    cons = [lambda x, u: gamma_of(x), lambda x, u: x[2] + 25 * DEG, lambda x, u: x[6]]
    x, u, ok = solve_trim(vehicle, 0.075, t["x"], t["u"], {1: t["u"][1], 4: 0.0}, [0, 2, 3], cons)
    assert ok
    # a calibration trim: the goal tolerances of issue 6 (5 %, angles 0.5°)
    assert u[0] == pytest.approx(0.8216, rel=0.05)   # 0.79 (plain calibration); 0.71 with the old file
    assert u[3] / DEG == pytest.approx(-27.64, abs=0.5)
    assert u[2] / DEG == pytest.approx(-15.97, abs=0.5)
    assert x[1] / DEG == pytest.approx(-4.76, abs=0.5)
    assert x[0] == pytest.approx(12.72, rel=0.05)    # 12.62; 12.01 with the old file


def test_min_time_climb_has_a_hopf_near_the_paper_density(vehicle):
    t = PAPER["climb_hopf"]
    v = vehicle_for(vehicle, "power")
    cons = [lambda x, u: gamma_of(x) - 10 * DEG, lambda x, u: x[2], lambda x, u: x[6]]
    res = {}
    for rho in (0.17, 0.145):
        x, u, ok = solve_trim(v, rho, t["x"], t["u"], {0: 1.0, 4: 45 * DEG}, [1, 2, 3], cons)
        assert ok
        res[rho] = max_oscillatory_real(eigenvalues(v, x, u, rho))
    assert res[0.17] < 0 < res[0.145]


def test_positive_rudder_gives_nose_left_yaw_and_starboard_side_force(vehicle):
    """Standard aircraft convention (C_nδr < 0, C_Yδr > 0), as in the paper: a sideslip is trimmed with a
    rudder of the same sign (β = −25° ↔ δr = −27.6°, β = +5° ↔ δr = +7°) by a vehicle whose net yaw
    moment at that sideslip is restoring. With the opposite convention the paper's δr forces the fit into
    a directionally divergent vehicle (the former +0.02 1/s real eigenvalue of every turn trim)."""
    from airship_cli.model.aero import coefficients

    P = vehicle.params
    args = (P, 14.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    _, cy0, _, _, _, cn0 = coefficients(*args, 0.0)
    _, cy1, _, _, _, cn1 = coefficients(*args, 10 * DEG)
    assert cn1 < cn0 and cy1 > cy0


def test_tight_turn_is_stable_with_the_rudder_sign_of_the_paper(vehicle):
    t = PAPER["turn_tight"]
    cons = [lambda x, u: gamma_of(x), lambda x, u: x[2] + 25 * DEG, lambda x, u: x[6]]
    x, u, ok = solve_trim(vehicle, 0.075, t["x"], t["u"], {1: t["u"][1], 4: 0.0}, [0, 2, 3], cons)
    assert ok
    assert u[3] < 0                                   # same sign as β, as the paper's −27.64°
    assert eigenvalues(vehicle, x, u, 0.075).real.max() < 0   # paper: a stable, achievable turn


def test_positive_elevator_gives_nose_down_moment_and_upward_force(vehicle):
    """The paper's elevator sign: the level branch speeds up as δe falls (Hopf at δe = 1.07°), and the
    power-limited climb holds θ = 11.4° against the pendulum with δe = −12.35°, i.e. a negative elevator
    gives the nose-up moment and downward tail force that climb needs (C_m > 0, C_L < 0 at that trim)."""
    from airship_cli.model.aero import coefficients

    P = vehicle.params
    args = (P, 14.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    _, _, cl0, _, cm0, _ = coefficients(*args, 0.0, 0.0, 0.0)
    _, _, cl1, _, cm1, _ = coefficients(*args, 10 * DEG, 0.0, 0.0)
    assert cm1 < cm0 and cl1 > cl0


def test_positive_aileron_gives_right_side_down_roll_and_nothing_else(vehicle):
    from airship_cli.model.aero import coefficients

    P = vehicle.params
    args = (P, 14.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    c0 = np.array(coefficients(*args, 0.0, 0.0))
    c1 = np.array(coefficients(*args, 10 * DEG, 0.0))
    assert c1[3] > c0[3]
    assert np.allclose(np.delete(c1 - c0, 3), 0.0)


def test_paper_trims_fix_only_the_ratio_of_roll_due_to_sideslip_to_aileron_not_the_aileron_sign(vehicle):
    """Every published trim has φ = q = 0, so Eq. 17 reduces to C_l = 0 and only C_lβ/C_lδa enters: flipping
    the aileron sign together with C_lβ leaves the turn and helix trims as they are (up to the small roll
    damping term at p ≈ 0.08 °/s). So the paper's numbers cannot tell its aileron sign, and a flip cannot
    improve the helix rows (δa there is set by β/C_lβ just like in the turn)."""
    import dataclasses

    P = vehicle.params
    flipped = dataclasses.replace(vehicle, params=dataclasses.replace(
        P, aileron_moment_m3=-P.aileron_moment_m3, clbeta_m3=-P.clbeta_m3))
    t = PAPER["helix_hopf"]
    cons = [lambda x, u: gamma_of(x) - 10 * DEG, lambda x, u: x[2] - 5 * DEG, lambda x, u: x[6]]
    runs = [solve_trim(vehicle_for(v, "power"), t["density"], t["x"], t["u"], {0: 1.0, 4: 45 * DEG},
                       [1, 2, 3], cons) for v in (vehicle, flipped)]
    t = PAPER["turn_tight"]
    cons = [lambda x, u: gamma_of(x), lambda x, u: x[2] + 25 * DEG, lambda x, u: x[6]]
    runs += [solve_trim(v, 0.075, t["x"], t["u"], {1: t["u"][1], 4: 0.0}, [0, 2, 3], cons)
             for v in (vehicle, flipped)]
    for (x0, u0, ok0), (x1, u1, ok1) in (runs[:2], runs[2:]):
        assert ok0 and ok1
        assert np.allclose(x1, x0, atol=1e-9) and np.allclose(np.delete(u1, 2), np.delete(u0, 2), atol=1e-9)
        assert abs(u1[2] - u0[2]) < 1.0 * DEG


def test_thrust_tilt_enters_exactly_as_equations_14_to_22(vehicle):
    """Tilted thrust (Eq. 14: body force (T cos ζ, 0, −T sin ζ), i.e. upward for ζ > 0; d_x = 0) in
    Eqs. 18 and 20-22: pitch only through T d_z cos ζ, the −T sin ζ z-force in α̇, no roll or yaw."""
    from airship_cli.model import state_derivative
    from airship_cli.model.dynamics import thrust_N

    P = vehicle.params
    V, a, b, z = 15.0, 3 * DEG, 4 * DEG, 45 * DEG
    x = np.array([V, a, b, 0.0, 0.0, 0.0, 0.0, 0.0])
    f = state_derivative(x, np.array([0.7, 0.0, 0.0, 0.0, z]), 0.0, vehicle)   # ρ = 0: thrust only
    T = thrust_N(P, 0.7, V)
    axial = T * (np.cos(z) * np.cos(a) - np.sin(z) * np.sin(a))
    assert f[0] == pytest.approx(axial * np.cos(b) / P.mx_kg, rel=1e-12)
    assert f[1] == pytest.approx(-T * (np.cos(z) * np.sin(a) + np.sin(z) * np.cos(a))
                                 / (V * P.mz_kg * np.cos(b)), rel=1e-12)
    assert f[2] == pytest.approx(-axial * np.sin(b) / (V * P.my_kg), rel=1e-12)
    assert f[4] == pytest.approx(T * P.dz_m * np.cos(z) / P.jy, rel=1e-12)
    assert f[3] == 0.0 and f[5] == 0.0
    f0 = state_derivative(x, np.array([0.7, 0.0, 0.0, 0.0, 0.0]), 0.0, vehicle)
    assert f[1] < f0[1] and f[4] < f0[4]      # tilting up lifts and takes away nose-up thrust moment
