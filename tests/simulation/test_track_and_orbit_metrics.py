"""Excursions along and across the initial flight direction, and a flight from a stored cycle judged by its
distance from that orbit (user trial: 'lateral excursion 21.78 km' was the along-track distance of a straight
flight; 'stays at the trim (max 0.341 in theta)' was measured from the cycle's start point)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from airship_cli.simulation.summary import departure_note, departure_verdict, scaled_deviation, track_metrics


def _samples(north: np.ndarray, east: np.ndarray, V=12.0, psi=0.0) -> np.ndarray:
    """(N, 12) level, unbanked states at airspeed V, heading psi (no sideslip: the flight direction), on a track."""
    y = np.zeros((north.size, 12))
    y[:, 0], y[:, 8], y[:, 9], y[:, 10], y[:, 11] = V, psi, north, east, -18000.0
    return y


def test_a_straight_flight_has_no_lateral_excursion_and_its_distance_is_along_track():
    psi = math.radians(30.0)
    s = np.linspace(0.0, 21780.0, 200)
    y = _samples(100.0 + s * math.cos(psi), -50.0 + s * math.sin(psi), psi=psi)
    m = track_metrics(y, y[0])
    assert m["lateral_excursion"] == pytest.approx(0.0, abs=1e-9)
    assert m["along_track_distance"] == pytest.approx(21780.0, rel=1e-12)
    assert m["horizontal_excursion"] == pytest.approx(21780.0, rel=1e-12)


def test_a_drift_across_the_initial_direction_is_the_lateral_excursion():
    s = np.linspace(0.0, 1000.0, 101)
    y = _samples(s, 0.02 * s**1.5 / 1000.0**0.5)                 # heading north, drifting east to 20 m
    m = track_metrics(y, y[0])
    assert m["lateral_excursion"] == pytest.approx(20.0, rel=1e-12) and m["along_track_distance"] == 1000.0


def test_a_circle_from_its_edge_has_a_lateral_excursion_of_its_diameter_and_returns_along_track():
    R, a = 900.0, np.linspace(0.0, 2 * math.pi, 721)              # heading north at (0, 0), turning right
    y = _samples(R * np.sin(a), R * (1.0 - np.cos(a)))
    m = track_metrics(y, y[0])
    assert m["lateral_excursion"] == pytest.approx(2 * R, rel=1e-9)
    assert m["along_track_distance"] == pytest.approx(0.0, abs=1e-9)
    assert m["horizontal_excursion"] == pytest.approx(2 * R, rel=1e-9)


def _orbit(phases: np.ndarray) -> np.ndarray:
    """A pendulum-like cycle: theta ±2.24 deg and alpha ±0.43 deg about a trim, V 12 m/s."""
    x = np.zeros((phases.size, 12))
    x[:, 0] = 12.0
    x[:, 1] = math.radians(0.43) * np.sin(2 * math.pi * phases + 0.3)
    x[:, 7] = math.radians(2.24) * np.sin(2 * math.pi * phases)
    return x


def test_a_flight_on_its_orbit_is_at_distance_zero_from_it_though_far_from_its_start_point():
    orbit = _orbit(np.linspace(0.0, 1.0, 256, endpoint=False))[:, :8]
    flight = _orbit(np.linspace(0.0, 3.0, 1337))                  # three periods, between the orbit's samples
    start = flight[0]
    from_start = scaled_deviation(flight, start)
    assert from_start.max() == pytest.approx(2.24 / 5.0, rel=1e-3)   # what the trim comparison said
    assert scaled_deviation(flight, start, orbit).max() < 0.01             # 2.24 deg x pi / 256 / 5 deg
    t = np.linspace(0.0, 400.0, flight.shape[0])
    peak, tail, _ = departure_verdict(t, flight, start, orbit)
    assert peak < 0.01 and tail < 0.01
    assert departure_note(peak, tail, "theta", False, on_cycle=True).startswith(
        "stays on the cycle (scaled distance from the orbit: max ")


def test_a_flight_off_its_orbit_by_0_3_mps_is_at_half_the_threshold_in_V():
    orbit = _orbit(np.linspace(0.0, 1.0, 256, endpoint=False))[:, :8]
    flight = _orbit(np.linspace(0.0, 1.0, 64, endpoint=False))
    flight[:, 0] += 0.3                                             # the threshold: 5 % of 12 m/s = 0.6 m/s
    dev = scaled_deviation(flight, _orbit(np.zeros(1))[0], orbit)
    np.testing.assert_allclose(dev[:, 0], 0.5, rtol=1e-12)
    assert dev[:, 1:].max() < 0.01
    assert departure_note(1.4, 1.2, "V", False, on_cycle=True).startswith("departs from the cycle")
    assert departure_note(1.4, 0.2, "V", False).startswith("returns to the trim")
