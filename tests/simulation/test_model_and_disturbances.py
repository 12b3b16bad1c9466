"""The simulator's compiled right-hand side equals the numpy model; wind, gusts and turbulence enter as
documented."""

from __future__ import annotations

import dataclasses
import math
import types

import numpy as np
import pytest

from airship_cli.model import state_derivative_12
from airship_cli.model.atmosphere import density_from_altitude, isa_density
from airship_cli.model.params import AERO_DERIVATIVES
from airship_cli.resources import scenarios_dir
from airship_cli.scenario import load_scenario
from airship_cli.simulation.disturbances import dryden_psd, dryden_record, gust_velocity
from airship_cli.simulation.rhs import make_rhs
from airship_cli.simulation.spec import Gust, Turbulence
from tests.simulation.conftest import STABLE_LEVEL, fly, sim_text


def rhs_gap(vehicle, y, controls) -> float:
    """Largest relative difference between the simulator's rhs and the numpy ``state_derivative_12``."""
    fixed = tuple(float(v) for v in controls)
    fast = np.asarray(make_rhs(vehicle.params, lambda t, h, rho: fixed)(0.0, np.asarray(y, float)))
    ref = np.asarray(state_derivative_12(np.asarray(y, float), np.array(fixed), None, vehicle), dtype=float)
    scale = np.abs(ref) + np.max(np.abs(ref)) * 1e-3 + 1e-12
    return float(np.max(np.abs(fast - ref) / scale))


@pytest.fixture(scope="module")
def vehicles():
    return [load_scenario(scenarios_dir() / f"{n}.yaml").system.vehicle for n in ("ascend_helical", "level_turn")]


def test_isa_density_matches_the_atmosphere_module():
    for h in np.linspace(-900.0, 85_000.0, 401):
        assert isa_density(float(h)) == pytest.approx(float(density_from_altitude(h)), rel=1e-13)


def test_simulator_rhs_equals_the_numpy_model_for_both_propulsion_modes(vehicles):
    rng = np.random.default_rng(7)
    for vehicle in vehicles:
        for _ in range(20):
            y = np.array([14.0, 0.1, -0.2, 0.01, -0.02, 0.03, 0.1, 0.2, 1.0, 5.0, 6.0, -12_000.0])
            y += rng.normal(size=12) * np.r_[3.0, 0.1, 0.1, 0.01, 0.01, 0.01, 0.1, 0.1, 1.0, 10.0, 10.0, 5000.0]
            u = rng.uniform([0, -0.5, -0.5, -0.5, -1.0], [1, 0.5, 0.5, 0.5, 1.0])
            assert rhs_gap(vehicle, y, u) < 1e-12


def test_simulator_rhs_equals_the_numpy_model_for_a_derivative_table(vehicles):
    rng = np.random.default_rng(3)
    names = ("CD0 kL kY CL0 CLa CLq CLde CYb CYp CYr CYdr Clb Clp Clr Clda Cldr Cm0 Cma Cmq Cmde Cnb Cnp Cnr "
             "Cndr Cnda").split()
    params = dataclasses.replace(vehicles[0].params, aero_kind=AERO_DERIVATIVES, heaviness_N=500.0,
                                 **{n: float(v) for n, v in zip(names, rng.normal(size=len(names)), strict=True)})
    fake = types.SimpleNamespace(params=params)
    y = np.array([12.0, 0.05, 0.02, 0.01, 0.0, -0.01, 0.02, 0.03, 0.5, 0.0, 0.0, -5000.0])
    u = np.array([0.5, 0.1, 0.05, -0.1, 0.3])
    fast = np.array(make_rhs(params, lambda t, h, rho: tuple(u))(0.0, y))
    np.testing.assert_allclose(fast, state_derivative_12(y, u, None, fake), rtol=1e-12, atol=1e-14)


def test_a_zero_gust_changes_nothing(vehicles):
    params = vehicles[1].params
    y = np.array([14.0, 0.01, -0.4, 0.0, 0.0, 0.01, 0.0, 0.01, 0.0, 0.0, 0.0, -20_000.0])
    law = lambda t, h, rho: (0.5, 0.2, -0.1, -0.3, 0.0)  # noqa: E731
    still = make_rhs(params, law)(0.0, y)
    gusted = make_rhs(params, law, gust_of=lambda t, p, q, r: (0.0, 0.0, 0.0))(0.0, y)
    np.testing.assert_allclose(gusted, still, rtol=1e-13, atol=1e-15)


def test_steady_wind_translates_the_ground_track_only():
    phases = "- {name: hold, hold: {}, until: {time_s: 400}}\n"
    _, still = fly(sim_text(STABLE_LEVEL, phases))
    _, windy = fly(sim_text(STABLE_LEVEL, phases, "disturbances: {wind: {velocity_mps: [1.0, 5.0, 0.0]}}\n"))
    np.testing.assert_allclose(windy.states[:, :9], still.states[:, :9], atol=1e-9)
    np.testing.assert_allclose(windy.states[:, 9] - still.states[:, 9], 1.0 * windy.time, atol=1e-6)
    np.testing.assert_allclose(windy.states[:, 10] - still.states[:, 10], 5.0 * windy.time, atol=1e-6)
    ground, _ = windy.column("ground_speed")
    assert ground[10] == pytest.approx(math.hypot(still.states[10, 0] + 1.0, 5.0), rel=1e-9)


def test_a_one_minus_cosine_gust_has_its_shape():
    gust = Gust(start_s=10.0, duration_s=20.0, velocity_mps=(0.0, 0.0, -4.0))
    assert gust_velocity(gust, 5.0) == (0.0, 0.0, 0.0)
    assert gust_velocity(gust, 20.0)[2] == pytest.approx(-4.0)
    assert gust_velocity(gust, 15.0)[2] == pytest.approx(-2.0)
    assert gust_velocity(gust, 31.0) == (0.0, 0.0, 0.0)


def test_a_vertical_gust_disturbs_a_stable_trim_which_then_recovers():
    extra = "disturbances:\n  gusts: [{start_s: 50, duration_s: 20, velocity_mps: [0, 0, -3.0]}]\n"
    _, run = fly(sim_text(STABLE_LEVEL, "- {name: hold, hold: {}, until: {time_s: 1500}}\n", extra))
    alpha = run.states[:, 1]
    trim_alpha = alpha[0]
    peak = np.abs(alpha - trim_alpha).max()
    assert peak > 1e-3                                   # an upward 3 m/s gust changes α by ~0.2 rad at most
    assert np.abs(alpha[-100:] - trim_alpha).max() < 0.2 * peak
    gust_w, _ = run.column("gust_w")
    assert np.abs(gust_w).max() == pytest.approx(3.0, rel=0.05)


def test_dryden_spectra_integrate_to_the_variance():
    omega = np.linspace(0.0, 200.0, 2_000_001)
    for psd in dryden_psd(omega, 2.0, 533.0, 15.0):
        assert np.trapezoid(psd, omega) == pytest.approx(4.0, rel=0.01)


def test_turbulence_is_seeded_and_has_its_intensity():
    turb = Turbulence(intensity_mps=1.5, scale_length_m=533.0, seed=4, step_s=0.5)
    a, b = dryden_record(turb, 15.0), dryden_record(turb, 15.0)
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, dryden_record(dataclasses.replace(turb, seed=5), 15.0))
    np.testing.assert_allclose(a.std(axis=0), 1.5, rtol=0.15)


def test_a_turbulent_flight_is_reproducible():
    extra = "disturbances: {turbulence: {intensity_mps: 1.0, seed: 2}}\n"
    phases = "- {name: hold, hold: {}, until: {time_s: 120}}\n"
    _, one = fly(sim_text(STABLE_LEVEL, phases, extra))
    _, two = fly(sim_text(STABLE_LEVEL, phases, extra))
    np.testing.assert_array_equal(one.states, two.states)
    assert np.abs(one.states[:, 1] - one.states[0, 1]).max() > 1e-4


PER_FIN_LEVEL = "{scenario: straight_level_per_fin.yaml, pick: {parameter_deg: 1.3145}}"


def test_simulator_rhs_equals_the_numpy_model_for_the_per_fin_tail(vehicles):
    rng = np.random.default_rng(11)
    for vehicle in vehicles:
        per_fin = vehicle.with_values({"aerodynamics.fins.model": "per_fin"})
        assert per_fin.params.per_fin
        for _ in range(200):
            y = np.r_[rng.uniform(2.0, 30.0), rng.uniform(-0.5, 0.5, 2), rng.uniform(-0.05, 0.05, 3),
                      rng.uniform(-0.6, 0.6, 2), rng.uniform(-3.0, 3.0), rng.uniform(-1e4, 1e4, 2),
                      -rng.uniform(0.0, 30_000.0)]
            u = rng.uniform([0, -0.5, -0.5, -0.5, -1.5], [1, 0.5, 0.5, 0.5, 1.5])
            assert rhs_gap(per_fin, y, u) < 1e-12


def test_a_per_fin_vehicle_flies_the_compiled_rhs_with_disturbances():
    from tests.simulation.conftest import DATA

    phases = "- {name: hold, hold: {}, until: {time_s: 200}}\n"
    extra = ("disturbances:\n  wind: {velocity_mps: [0, 2, 0]}\n"
             "  gusts: [{start_s: 50, duration_s: 20, velocity_mps: [0, 0, -2.0]}]\n")
    result, run = fly(sim_text(PER_FIN_LEVEL, phases, extra), base=DATA)
    assert run.status == "ok" and not any("right-hand side" in w for w in result.warnings), result.warnings
    gust_w, _ = run.column("gust_w")
    assert np.abs(gust_w).max() == pytest.approx(2.0, rel=0.05)
    # still air: the compiled rhs flies the same trajectory as the reference (the same equations in numpy)
    fast_result, fast = fly(sim_text(PER_FIN_LEVEL, phases, "output: {sample_rate_hz: 0.1}\n"), base=DATA)
    _, ref = fly(sim_text(PER_FIN_LEVEL, phases, "output: {sample_rate_hz: 0.1}\nintegrator: {rhs: reference}\n"),
                 base=DATA)
    assert not fast_result.warnings
    np.testing.assert_allclose(fast.states, ref.states, rtol=1e-6, atol=1e-6)


def test_a_gust_bounds_the_solver_step_only_inside_its_window(monkeypatch):
    import airship_cli.simulation.stepping as stepping

    calls = []

    def recording(fun, t_span, y0, **kwargs):
        calls.append((float(t_span[0]), float(t_span[1]), kwargs["max_step"]))
        return real(fun, t_span, y0, **kwargs)

    real = stepping.solve
    monkeypatch.setattr(stepping, "solve", recording)
    phases = "- {name: hold, hold: {}, until: {time_s: 600}}\n"
    never = "disturbances:\n  gusts: [{start_s: 1000000, duration_s: 0.5, velocity_mps: [0, 1, 0]}]\n"
    fly(sim_text(STABLE_LEVEL, phases, never))
    assert calls == [(0.0, 600.0, 60.0)]                    # a gust the phase never meets costs nothing
    calls.clear()
    gust = ("disturbances:\n  gusts: [{start_s: 10.3, duration_s: 0.5, velocity_mps: [0, 1, 0]}]\n"
            "output: {sample_rate_hz: 4}\n")
    _, run = fly(sim_text(STABLE_LEVEL, phases, gust))
    assert calls == [(0.0, 10.3, 60.0), (10.3, 10.8, 0.0625), (10.8, 600.0, 60.0)]
    np.testing.assert_allclose(np.diff(run.time), 0.25)     # the pieces neither drop nor repeat a sample
    gust_v, _ = run.column("gust_v")
    assert np.abs(gust_v).max() > 0.5
