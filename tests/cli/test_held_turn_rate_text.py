"""A curve of trims at a constrained turn rate says the rate is held (new-user trial, issue 15: the
envelope note read '|turn rate| 0.8 to 0.8 deg/s')."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np

from airship_cli.cli.curves_display import _turns


def _curve(rates):
    rates = np.asarray(rates, float)
    return SimpleNamespace(output_names=("turn_rate", "turn_radius"), output_units=("rad/s", "m"),
                           outputs=np.column_stack([rates, 12.0 / rates]))


def test_a_held_turn_rate_along_a_curve_reads_held_at_its_value():
    held = math.radians(0.8) * (1 + np.array([0.0, 3e-15, -2e-15]))
    assert _turns(_curve(held)) == ["|turn rate| held at 0.8 deg/s", "|turn radius| held at 859.437 m"]


def test_a_varying_turn_rate_along_a_curve_reads_as_a_range():
    assert _turns(_curve(np.radians([0.5, 0.8])))[0] == "|turn rate| 0.5 to 0.8 deg/s"


def test_the_envelope_figures_edge_box_says_held_at_for_a_constrained_turn_rate():
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    from airship_cli.plotting.two_parameter import _write_turns

    ax = Figure().add_subplot()
    rates = math.radians(0.8) * (1 + np.array([0.0, 2e-15]))
    turns = {"corners": [], "edges": {"hopf": (rates, np.array([900.0, 950.0])),
                                      "vmax": (np.radians([0.5, 0.8]), np.array([700.0, 800.0]))}}
    box = _write_turns(ax, turns, SimpleNamespace(parameter_units=("rad", "kg/m^3")))
    assert box.get_text().splitlines()[1:] == ["hopf: held at 0.8 deg/s, 900 to 950 m",
                                               "vmax: 0.5 to 0.8 deg/s, 700 to 800 m"]


def test_the_edge_box_says_held_only_for_a_rate_constant_to_rounding_and_shows_a_small_spread():
    # regression (review, session 6): 'held at' was decided by the ends' first 3 digits: 1.1312 to 1.1348 deg/s
    # (the turn rate varying along the edge) read "held at 1.13 deg/s"
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    from airship_cli.plotting.two_parameter import _write_turns

    ax = Figure().add_subplot()
    turns = {"corners": [], "edges": {"e": (np.radians([1.1312, 1.1348]), np.array([700.0, 720.0]))}}
    box = _write_turns(ax, turns, SimpleNamespace(parameter_units=("rad", "rad")))
    assert box.get_text().splitlines()[1] == "e: 1.1312 to 1.1348 deg/s, 700 to 720 m"
