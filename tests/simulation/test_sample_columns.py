"""The output columns of a flight are computed for all samples at once and equal, to the bit, what one
call per sample gives: the compiled law, the ISA density and the right-hand side's ground velocity."""

from __future__ import annotations

import numpy as np
import pytest

from airship_cli.model.atmosphere import isa_density
from airship_cli.model.names import X_E, Y_E, Z_E
from airship_cli.resources import scenarios_dir
from airship_cli.scenario import load_scenario
from airship_cli.simulation import controls, simulation_from_text
from airship_cli.simulation.law_samples import law_samples
from airship_cli.simulation.rhs import compiled_rhs
from airship_cli.simulation.samples import ground_velocity, sample_densities
from airship_cli.simulation.trims import resolve_trim
from tests.simulation.conftest import STABLE_LEVEL, fly, sim_text

LIMITS = (np.array([0.0, -0.4, -0.4, -0.4, -1.0]), np.array([1.0, 0.4, 0.4, 0.4, 1.5]))


def _bits(a) -> bytes:
    return np.ascontiguousarray(a, float).tobytes()


@pytest.mark.parametrize("against", ["density", "altitude", "time"])
@pytest.mark.parametrize("clipped", [False, True])
def test_the_law_at_many_samples_gives_the_compiled_laws_values_to_the_bit(against, clipped):
    rng = np.random.default_rng(3)
    axis = np.sort(rng.uniform(0.05, 1.3, 7))
    rows = rng.normal(size=(7, 5))
    rows[2, 1] = -0.0                                   # a signed zero at a limit of the clipping
    table = controls.Table(against, axis, rows, 0.3)
    law = controls.applied_law(table, LIMITS if clipped else None)
    x = np.concatenate([rng.uniform(-0.2, 1.7, 400), axis, axis + 0.3, [np.nan, -np.inf, np.inf, 0.3]])
    t, h, rho = rng.uniform(0.0, 2.0, x.size), rng.uniform(0.0, 2.0, x.size), rng.uniform(0.0, 2.0, x.size)
    {"density": rho, "altitude": h, "time": t}[against][:] = x + (0.3 if against == "time" else 0.0)
    got = law_samples(law.vector, t, h, rho)
    expected = np.array([controls.law_controls(law.vector, a, b, c) for a, b, c in zip(t, h, rho, strict=True)])
    assert got.shape == (x.size, 5) and _bits(got) == _bits(expected)
    assert np.all(np.isnan(got[np.isnan(x)]))


def test_a_constant_law_at_many_samples_is_its_clipped_row():
    law = controls.applied_law(controls.constant_table([1.5, 0.1, -0.9, 0.2, 2.0]), LIMITS)
    got = law_samples(law.vector, np.arange(4.0), np.zeros(4), np.ones(4))
    assert got.tolist() == [[1.0, 0.1, -0.4, 0.2, 1.5]] * 4
    assert law_samples(law.vector, np.zeros(0), np.zeros(0), np.zeros(0)).shape == (0, 5)


def test_the_densities_of_many_samples_are_the_simulators_isa_density_to_the_bit():
    altitude = np.concatenate([np.linspace(-500.0, 30_000.0, 997), [0.0, 11_000.0, 20_000.0]])
    assert _bits(sample_densities(altitude)) == _bits([isa_density(h) for h in altitude])


def test_the_ground_velocity_of_many_samples_is_the_right_hand_sides_to_the_bit():
    vehicle = load_scenario(scenarios_dir() / "ascend_helical.yaml").system.vehicle
    law = controls.applied_law(controls.constant_table([0.6, 0.05, 0.0, -0.02, 0.3]), None)
    wind = (2.0, -1.5, 0.25)
    rhs = compiled_rhs(vehicle.params, law.vector, wind)
    rng = np.random.default_rng(8)
    states = np.array([14.0, 0.1, -0.2, 0.01, -0.02, 0.03, 0.1, 0.2, 1.0, 5.0, 6.0, -8_000.0]) + rng.normal(
        size=(300, 12)) * np.r_[3.0, 0.1, 0.1, 0.01, 0.01, 0.01, 0.1, 0.1, 1.0, 10.0, 10.0, 3000.0]
    expected = np.array([rhs(0.0, y)[[X_E, Y_E, Z_E]] for y in states])
    assert _bits(ground_velocity(states, wind)) == _bits(expected)


def test_a_windy_flights_ground_speed_and_climb_rate_are_those_of_its_right_hand_side():
    text = sim_text(STABLE_LEVEL, "- {name: hold, hold: {}, until: {time_s: 120}}\n",
                    extra="disturbances:\n  wind: {velocity_mps: [3.0, -2.0, 0.5]}\n")
    result, run = fly(text)
    names = list(run.output_names)
    ground, climb = run.outputs[:, names.index("ground_speed")], run.outputs[:, names.index("climb_rate")]
    vehicle = resolve_trim(simulation_from_text(text, "t.yaml", base_dir=scenarios_dir()).initial_trim)[0].vehicle
    law = controls.applied_law(controls.constant_table(run.controls[0]), None)    # the hold's controls
    rhs = compiled_rhs(vehicle.params, law.vector, (3.0, -2.0, 0.5))
    rates = np.array([rhs(t, y) for t, y in zip(run.time, run.states, strict=True)])
    assert result.runs[run.name].status == "ok" and run.time.size == 121
    assert _bits(ground) == _bits(np.hypot(rates[:, X_E], rates[:, Y_E]))
    assert _bits(climb) == _bits(-rates[:, Z_E])
    assert np.all(np.abs(ground - run.states[:, 0]) > 0.5)        # the wind shows in the ground speed
