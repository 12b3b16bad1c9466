"""Figure glitches of the sixth new-user trial (issues 14/15): a Hopf line constant to rounding drawn on its
noise, the branch's stable feasible bar past the located points, the 3-D panel's height label on the ground
track's. Each test inspects the matplotlib artists."""

from __future__ import annotations

import math
from dataclasses import replace
from functools import cache
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from matplotlib.colors import to_hex

from airship_cli import api
from airship_cli.plotting import default_figures
from airship_cli.plotting.framing import FLAT_NOTE_GID, MIN_SPAN_RESOLUTIONS, RESOLUTION_SI, frame_curve_figures
from airship_cli.plotting.loci import loci_figure
from airship_cli.plotting.style import new_figure, plot_context
from airship_cli.plotting.two_parameter import STABLE_FEASIBLE_COLOR, curve_figures, stable_feasible_stretches
from tests.plotting import synthetic as syn

ROOT = Path(__file__).resolve().parents[2]


def _framed(p1, p2, units=("1", "1")):
    curve = SimpleNamespace(parameter_names=("mu", "l"), parameter_units=units,
                            parameters=np.column_stack([p1, p2]), special_points=())
    fig = new_figure(4.0)
    ax = fig.add_subplot(1, 1, 1)
    ax.plot(p2, p1)
    ax.plot([0.5, 0.5], [0.0, 1.0])      # the branch's trims on their line: mu 0 to 1
    frame_curve_figures([fig], [curve])
    return ax


def test_hopf_line_constant_to_rounding_is_drawn_flat_on_a_minimum_span():
    """mu = 1 along the Hopf curve to 7e-11 (the subcritical normal form's hopf_l): ±1 around 1, said so,
    not a slanted line with ticks like 1.00000000004."""
    l = np.linspace(-1.0, 1.0, 41)
    ax = _framed(1.0 - 3.7e-11 * l + 1e-12 * np.sin(9 * l), l)
    lo, hi = ax.get_ylim()
    assert (lo, hi) == pytest.approx((0.0, 2.0), rel=1e-9)
    assert ax.get_xlim()[1] - ax.get_xlim()[0] > 1.9      # the varying axis keeps its frame
    (note,) = [t for t in ax.texts if t.get_gid() == FLAT_NOTE_GID]
    assert "constant to rounding" in note.get_text()


def test_curve_below_an_angle_resolution_is_drawn_on_ten_resolutions():
    """An elevator constant to 1e-9 deg along a curve: ten times the 1e-3 deg resolution around it."""
    l = np.linspace(0.05, 0.25, 30)
    ax = _framed(np.radians(5.0 + 1e-9 * l), l, units=("rad", "kg/m^3"))
    lo, hi = ax.get_ylim()
    assert hi - lo == pytest.approx(MIN_SPAN_RESOLUTIONS * math.degrees(RESOLUTION_SI["rad"]), rel=1e-9)
    assert 0.5 * (lo + hi) == pytest.approx(5.0, abs=1e-8)


def test_curve_varying_beyond_rounding_keeps_its_frame():
    l = np.linspace(-1.0, 1.0, 41)
    ax = _framed(1.0 + 1e-6 * l, l)
    assert ax.get_ylim()[1] - ax.get_ylim()[0] < 1e-5
    assert not [t for t in ax.texts if t.get_gid() == FLAT_NOTE_GID]


def _branch(stable, points):
    n = len(stable)
    return SimpleNamespace(parameter=np.linspace(0.0, 1.0, n), stable=np.asarray(stable, bool),
                           feasible=np.ones(n, bool),
                           special_points=[SimpleNamespace(kind=k, index=i - 1) for k, i in points])


def test_stable_feasible_stretch_ends_at_the_located_point_not_the_sample_past_it():
    # H located at row 4 and flagged stable; row 5 (the next sample) unstable: the stretch is rows 0..4
    assert stable_feasible_stretches(_branch([1, 1, 1, 1, 1, 0, 0, 0], [("H", 4)])) == [(0, 5)]
    # the located point flagged outside its stretch (LP at row 5, unstable): it still ends the stretch
    assert stable_feasible_stretches(_branch([1, 1, 1, 1, 1, 0, 0, 0], [("LP", 5)])) == [(0, 6)]
    # a stretch beginning past a located SAT point (row 2, flagged infeasible) begins at it
    assert stable_feasible_stretches(_branch([0, 0, 0, 1, 1, 1], [("SAT", 2)])) == [(2, 6)]
    # no located point next to a change of flags (a neighbouring sample is not one): the last stable sample
    assert stable_feasible_stretches(_branch([1, 1, 0, 0, 1, 1], [])) == [(0, 2), (4, 6)]


@cache
def _envelope():
    return api.run_continuation(api.load_scenario(ROOT / "scenarios/envelopes/level_turn_beta.yaml"))


def test_stable_feasible_bar_of_the_branch_spans_exactly_its_located_end_to_its_last_trim():
    """level_turn_beta: stable and feasible from the located throttle_max point to the branch's end
    (δe = 30°), butt-capped (no line-width pad past either end)."""
    result = _envelope()
    branch = result.branches["main"]
    start = next(p.parameter for p in branch.special_points if p.name == "throttle_max")
    with plot_context():
        (fig,) = curve_figures(result, "t").values()
    (bar,) = [line for line in fig.axes[0].get_lines() if line.get_color() == STABLE_FEASIBLE_COLOR
              and line.get_linewidth() > 3]
    y = np.asarray(bar.get_ydata(), float)
    assert (y.min(), y.max()) == pytest.approx((math.degrees(start), math.degrees(branch.parameter.max())),
                                               rel=1e-12)
    assert bar.get_solid_capstyle() == "butt"


def _helix_at(altitude: float):
    run = syn.helix_run()
    states = run.states.copy()
    states[:, -1] -= altitude - 1000.0       # z_E: a descent from ~altitude, tick labels like 19250
    return syn.simulation([replace(run, states=states)])


@pytest.mark.parametrize("altitude", [1000.0, 19250.0])
def test_trajectory_height_label_of_the_3d_panel_is_clear_of_the_ground_track_y_label(altitude):
    with plot_context():
        fig = default_figures(_helix_at(altitude))["trajectory"]
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    ax3d, track, profile = fig.axes[:3]
    label = ax3d.zaxis.label.get_window_extent(renderer)
    assert label.x1 < track.yaxis.label.get_window_extent(renderer).x0
    assert label.x1 < min(track.get_tightbbox(renderer).x0, profile.get_tightbbox(renderer).x0)


def test_clearing_the_height_label_takes_two_layout_passes_not_every_pass(monkeypatch):
    # regression (lead, session 6): the widening converged to 0 from above and never met "overlap <= 0", so every
    # flight's trajectory figure drew four times (1.6 s of a 2 s figure; the plot tests' slowest)
    from matplotlib.figure import Figure

    draws = []
    original = Figure.draw_without_rendering
    monkeypatch.setattr(Figure, "draw_without_rendering", lambda self: draws.append(1) or original(self))
    with plot_context():
        default_figures(_helix_at(19250.0))
    assert len(draws) <= 2, len(draws)


def _loci_summary(points):
    """A one-key batch summary as read back: (task, kind, parameter SI, criticality) per special point."""
    task, kind, parameter, crit = zip(*points, strict=True)
    n = max(task) + 1
    return SimpleNamespace(
        attrs={"sweep_keys": np.array(["model.parameters.a"])},
        tasks={"sweep_values": np.linspace(0.02, 0.12, n)[:, None], "status": np.array(["ok"] * n),
               "parameter_name": np.array(["b"] * n)},
        units={"tasks/sweep_values": np.array(["1"])},
        envelope={"max_turn_rate": np.zeros(n), "max_turn_rate_feasible": np.zeros(n)},
        special_points={"task": np.array(task), "kind": np.array(kind), "name": np.array(kind),
                        "parameter": np.array(parameter, float), "criticality": np.array(crit),
                        "parameter_unit": np.array(["1"] * len(task))})


def test_special_points_legend_markers_are_open_where_the_locus_points_are_supercritical():
    """Selkov's sweep: both Hopf loci supercritical, drawn open; the key says open = supercritical, so the
    legend's markers are open too (a mixed locus half open, a fold, without criticality, filled)."""
    sup, sub = "supercritical", "subcritical"
    points = [(t, "H", 0.1 + 0.1 * t, sup) for t in range(3)] + [(t, "H", 0.9 - 0.1 * t, sup) for t in range(3)]
    mixed = [(t, "H", 1.5 + t, sub if t else sup) for t in range(3)] + [(t, "LP", 3.0 + t, "") for t in range(3)]
    with plot_context():
        fig = loci_figure(_loci_summary(points), "sweep", ["model.parameters.a"], "a")
        fig_mixed = loci_figure(_loci_summary(points + mixed), "sweep", ["model.parameters.a"], "a")
    handles = {h.get_label(): h for h in fig.legends[0].legend_handles}
    assert {k for k in handles if "locus" in k} == {"Hopf locus", "Hopf locus (2)"}
    drawn = {to_hex(ln.get_markerfacecolor()) for ln in fig.axes[0].get_lines() if ln.get_label().startswith("_point")}
    assert drawn == {"#ffffff"}
    for label in ("Hopf locus", "Hopf locus (2)"):
        assert to_hex(handles[label].get_markerfacecolor()) == "#ffffff" and handles[label].get_fillstyle() == "full"
    handles = {h.get_label(): h for h in fig_mixed.legends[0].legend_handles}
    third = handles["Hopf locus (3)"]
    assert third.get_fillstyle() == "left" and to_hex(third.get_markerfacecoloralt()) == "#ffffff"
    assert to_hex(third.get_markerfacecolor()) == to_hex(third.get_color())
    fold = next(h for k, h in handles.items() if "fold" in k.lower() or k.startswith("LP"))
    assert to_hex(fold.get_markerfacecolor()) == to_hex(fold.get_color()) and fold.get_fillstyle() == "full"
