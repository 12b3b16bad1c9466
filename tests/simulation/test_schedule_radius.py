"""A schedule phase's turn radius is compared like for like (issue 14/15 user trial 6): the circle fit over
the settled part of the ground track against the branch's designed radius over the same samples, not
against the radius at the phase's end (975 m fitted vs 888 m at the end: "+9.77 %" on a 888..1074 m spiral)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from airship_cli.model.atmosphere import isa_density
from airship_cli.resources import scenarios_dir
from airship_cli.simulation import load_simulation, run_simulation
from airship_cli.simulation.summary import schedule_radius, settled_mask
from airship_cli.simulation.trims import Schedule


def _states(altitude: np.ndarray) -> np.ndarray:
    states = np.zeros((altitude.size, 12))
    states[:, 11] = -altitude
    return states


def test_schedule_radius_is_the_designed_radius_averaged_over_the_fitted_samples():
    """Against altitude: R = 500 + (h - 1000) m on 1000..2000 m, flown 1000 -> 2000 m in 101 samples; the
    fit is over the second half (h 1500..2000 m): the designed radius there averages 1250 m exactly, the
    end's 1500 m is not what the fit saw."""
    schedule = Schedule(label="s", against="altitude", axis=np.array([1000.0, 2000.0]), controls=np.zeros((2, 5)),
                        vehicle=None, turn_radius=np.array([-500.0, -1500.0]))   # signed as the branch stores it
    t = np.linspace(0.0, 100.0, 101)
    states = _states(np.linspace(1000.0, 2000.0, 101))
    radius, note = schedule_radius(schedule, t, states, states[-1], settled_mask(t, 0.0, 100.0, None))
    assert radius == pytest.approx(1250.0, rel=1e-12)
    assert "altitude 1500 .. 2000 m, t = 50 .. 100 s" in note and "1000.0 .. 1500.0 m, mean 1250.0 m" in note


def test_schedule_radius_against_density_reads_each_sample_density():
    axis = np.array([0.1, 0.2])
    schedule = Schedule(label="s", against="density", axis=axis, controls=np.zeros((2, 5)), vehicle=None,
                        turn_radius=np.array([900.0, 1100.0]))
    altitude = np.linspace(15000.0, 16000.0, 11)
    t = np.arange(11.0)
    settled = np.ones(11, bool)
    radius, _ = schedule_radius(schedule, t, _states(altitude), _states(altitude)[-1], settled)
    rho = np.array([isa_density(h) for h in altitude])
    assert np.all((rho > 0.1) & (rho < 0.2))
    assert radius == pytest.approx(float(np.mean(900.0 + 2000.0 * (rho - 0.1))), rel=1e-12)


def test_straight_schedule_has_no_trim_radius():
    schedule = Schedule(label="s", against="density", axis=np.array([0.1, 0.2]), controls=np.zeros((2, 5)),
                        vehicle=None, turn_radius=np.array([1e9, 2e9]))
    altitude = np.linspace(15000.0, 16000.0, 11)
    radius, note = schedule_radius(schedule, np.arange(11.0), _states(altitude), _states(altitude)[-1],
                                   np.ones(11, bool))
    assert math.isnan(radius) and note == ""


def test_helical_descent_fit_matches_the_designed_radius_where_it_was_fitted():
    """descend.yaml's helical descent (941 m at 1 km, 1114 m at its fit's top): the fitted radius agrees
    with the schedule's radius over the fitted samples to 0.5 %, while the end's radius is 7 % off."""
    sim = load_simulation(scenarios_dir() / "descend.yaml")
    run = run_simulation(sim).runs[sim.name]
    phase = next(p for p in run.phases if p.name == "helical_descent")
    fit, trim = phase.metrics["radius_measured"], phase.metrics["radius_trim"]
    assert fit == pytest.approx(trim, rel=5e-3)
    assert any(note.startswith("R trim: the schedule's designed radius over the fitted part") for note in phase.notes)
    end = next(n for n in phase.notes if n.startswith("R trim"))
    low = float(end.split("), ")[1].split(" .. ")[0])     # the designed radius at the fit's low end (1 km)
    assert abs(fit / low - 1.0) > 0.05
