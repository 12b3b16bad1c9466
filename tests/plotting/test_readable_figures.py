"""Figures a demanding new user found hard to read (issue 15's user trial, publication quality): what the
axes frame (the cycles, the curves, a noise-level channel on a minimum span), zoom limits from the CLI,
one colour per limit in a sweep's special points, readable phase names, legends off the data and the
x labels, and a generic model's unitless time. Each test inspects the matplotlib artists."""

from __future__ import annotations

import math
from dataclasses import replace
from functools import cache
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from matplotlib.colors import to_hex
from typer.testing import CliRunner

from airship_cli.api import load_scenario, run_continuation
from airship_cli.plotting import default_figures, quantity_figure, save_figure
from airship_cli.plotting.cycles import _oscillating, amplitude_figure, orbits_figure
from airship_cli.plotting.envelope import envelope_figure
from airship_cli.plotting.framing import (
    FLAT_NOTE_GID,
    MIN_SPAN_RESOLUTIONS,
    WINDOW_PAD,
    Y_PAD,
    frame_curve_figures,
    frame_window,
)
from airship_cli.plotting.loci import loci_figure
from airship_cli.plotting.palette import distinct_colours
from airship_cli.plotting.phase_labels import PHASE_LABEL_GID, separate_phase_labels
from airship_cli.plotting.style import new_figure, plot_context, point_style
from airship_cli.simulation.result import PhaseRecord
from tests.plotting import synthetic as syn

ROOT = Path(__file__).resolve().parents[2]


@cache
def straight_level_cycles():
    return run_continuation(load_scenario(ROOT / "scenarios/cycles/straight_level.yaml"))


@cache
def normal_form_cycles():
    return run_continuation(load_scenario(ROOT / "scenarios/cycles/hopf_normal_form.yaml"))


# 1. the cycle amplitude figure frames the cycles, not the whole branch
def test_cycle_amplitude_axes_frame_the_cycles_and_the_branch_around_them():
    result = straight_level_cycles()
    record = next(iter(result.cycles.values()))
    trims = result.branches[record.source.split(":")[0]]
    with plot_context():
        fig = amplitude_figure(record, trims, "t")
    px = np.degrees(record.branch.parameter)   # elevator, deg
    width = px.max() - px.min()
    branch = np.degrees(trims.parameter)
    drawn = np.concatenate([branch, np.degrees(record.equilibria.parameter)])   # no frame beyond any line
    lo = max(px.min() - WINDOW_PAD * width, drawn.min())
    hi = min(px.max() + WINDOW_PAD * width, drawn.max())
    for ax, k in zip(fig.axes, _oscillating(record), strict=True):
        assert ax.get_xlim() == pytest.approx((lo, hi), rel=1e-12)
        assert hi - lo < 0.5 * (branch.max() - branch.min())     # the whole branch is far wider
        scale = math.degrees(1.0) if record.state_units[k] in ("rad", "rad/s") else 1.0
        y0, y1 = ax.get_ylim()   # every cycle's max and min inside the frame
        assert y0 <= scale * record.branch.state_min[:, k].min() and scale * record.branch.state_max[:, k].max() <= y1


def test_cycle_frame_keeps_the_branch_near_the_cycles_and_leaves_out_a_far_equilibrium():
    x = np.linspace(-0.55, 0.4, 40)
    top, bottom = 1.0 + 10.0 * np.sin(np.linspace(0.0, np.pi, 40)), np.zeros(40)   # the cycles: 0 to 11 deg
    fig = new_figure(3.0)
    ax = fig.add_subplot(1, 1, 1)
    for y in (top, bottom):
        ax.plot(x, y)
    ax.plot(np.linspace(-2.0, 25.0, 200), np.linspace(14.0, -40.0, 200))   # the branch through them
    ax.plot(x, np.full(40, -190.0))                                       # an equilibrium far below
    frame_window(ax, x, np.r_[top, bottom])
    lo, hi = ax.get_ylim()
    assert lo > -190.0 and hi < 25.0                      # not squashed by the far equilibrium
    assert lo <= 0.0 and 11.0 <= hi                       # every cycle inside
    width = x.max() - x.min()
    assert ax.get_xlim() == pytest.approx((x.min() - WINDOW_PAD * width, x.max() + WINDOW_PAD * width))
    branch_y = 14.0 - 54.0 * (np.array(ax.get_xlim()) + 2.0) / 27.0   # the branch at the frame's edges
    assert lo <= branch_y.min() and branch_y.max() <= hi  # the branch around the cycles is in the frame


# 2. the two-parameter diagram frames its curves; --xlim/--ylim zoom any figure
def _curve(p1_deg, p2, special=()):
    return SimpleNamespace(parameter_names=("elevator", "density"), parameter_units=("rad", "kg/m^3"),
                           parameters=np.column_stack([np.radians(p1_deg), p2]), special_points=special)


def test_curves_diagram_y_axis_frames_the_curves_and_codim2_points_not_the_branch():
    p2 = np.linspace(0.05, 0.25, 30)
    gh = SimpleNamespace(kind="GH", parameters=np.array([math.radians(0.9), 0.19]))
    curves = [_curve(np.linspace(2.9, 1.0, 30), p2), _curve(np.linspace(1.9, 1.2, 30), p2, (gh,))]
    fig = new_figure(4.0)
    ax = fig.add_subplot(1, 1, 1)
    ax.plot([0.09, 0.09], [-2.0, 30.0])          # the branch's trims: -2 to 30 deg
    frame_curve_figures([fig], curves)
    lo, hi = 0.9, 2.9                            # the lowest: the GH point
    assert ax.get_ylim() == pytest.approx((lo - Y_PAD * (hi - lo), hi + Y_PAD * (hi - lo)), rel=1e-12)


def test_xlim_and_ylim_set_every_panel_in_display_units():
    result = syn.continuation([syn.airship_branch()])
    fig = quantity_figure(result, None, ["V", "alpha"], xlim=(1.0, 5.0), ylim=(-0.5, 13.0))
    assert [ax.get_xlim() for ax in fig.axes] == [(1.0, 5.0)] * 2
    assert [ax.get_ylim() for ax in fig.axes] == [(-0.5, 13.0)] * 2
    figures = default_figures(result, xlim=(0.0, 10.0))
    assert all(ax.get_xlim() == (0.0, 10.0) for fig in figures.values() for ax in fig.axes)


@pytest.mark.parametrize("text", ["1", "a,b", "3,1", "0,inf"])
def test_bad_xlim_is_refused_naming_the_option_with_exit_code_2(tmp_path, text):
    from airship_cli.cli.app import _register_commands, app

    _register_commands()
    out = CliRunner().invoke(app, ["plot", str(tmp_path / "none.h5"), f"--xlim={text}"])
    assert out.exit_code == 2
    assert "--xlim" in out.output and "LO" in out.output


# 3. every kind and limit of a sweep's special points its own colour and marker
def test_sweep_special_points_give_every_limit_its_own_colour_and_marker():
    points = [(t, kind, name, math.radians(p)) for t in range(3)
              for kind, name, p in (("H", "H", 0.8 - 0.1 * t), ("SAT", "V_max", 0.55 - 0.05 * t),
                                    ("SAT", "throttle_max", 0.45))]
    summary = SimpleNamespace(
        attrs={"sweep_keys": np.array(["condition.density_kgpm3"])},
        tasks={"sweep_values": np.array([[0.06], [0.1], [0.14]]), "status": np.array(["ok"] * 3),
               "parameter_name": np.array(["elevator"] * 3)},
        units={"tasks/sweep_values": np.array(["kg/m^3"])},
        envelope={"max_turn_rate": np.zeros(3), "max_turn_rate_feasible": np.zeros(3)},
        special_points={"task": np.array([p[0] for p in points]), "kind": np.array([p[1] for p in points]),
                        "name": np.array([p[2] for p in points]), "parameter": np.array([p[3] for p in points]),
                        "criticality": np.array(["supercritical"] * len(points)),
                        "parameter_unit": np.array(["rad"] * len(points))})
    fig = loci_figure(summary, "sweep", ["condition.density_kgpm3"], "density")
    loci = {ln.get_label(): ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith("_locus")}
    assert len(loci) == 3
    assert len({to_hex(ln.get_color()) for ln in loci.values()}) == 3
    assert to_hex(loci["_locus H H 0"].get_color()) == to_hex(point_style("H")[1])   # the kind's own colour kept
    handles = {t.get_text(): h for t, h in zip(fig.legends[0].get_texts(), fig.legends[0].legend_handles,
                                               strict=True)}
    assert to_hex(handles["V_max"].get_color()) != to_hex(handles["throttle_max"].get_color())
    assert handles["V_max"].get_marker() != handles["throttle_max"].get_marker()


def test_distinct_colours_keep_each_preferred_colour_once_and_avoid_the_others():
    red, orange = point_style("H")[1], point_style("SAT")[1]
    colours = distinct_colours([red, orange, orange, None])
    assert colours[:2] == [red, orange]
    assert len(set(colours)) == 4 and not {colours[2], colours[3]} & {red, orange}


# 4. flight time histories: noise-level channels, the 3-D path, phase names
def _noisy_run():
    run = syn.helix_run()
    states = run.states.copy()
    t = run.time
    states[:, 2] = 1e-10 * np.sin(0.3 * t)            # beta: noise, 6e-9 deg
    states[:, 3] = 3e-9 * np.cos(0.2 * t)             # p: noise
    states[:, 10] = 1e-8 * np.sin(0.1 * t)            # y_E: 1e-8 m sideways
    states[:, 9] = 14.0 * t                           # a straight leg north
    return replace(run, states=states)


def test_noise_level_channel_is_drawn_on_a_minimum_span_and_says_so():
    figures = default_figures(syn.simulation([_noisy_run()]))
    fig = figures["time_histories"]
    beta = next(ax for ax in fig.axes if ax.get_ylabel() == "β [deg]")
    lo, hi = beta.get_ylim()
    assert hi - lo == pytest.approx(MIN_SPAN_RESOLUTIONS * 1e-3, rel=1e-9)   # ten times 0.001 deg
    (note,) = [t for t in beta.texts if t.get_gid() == FLAT_NOTE_GID]
    assert "below the resolution 0.001 deg" in note.get_text()
    r = next(ax for ax in fig.axes if ax.get_ylabel() == "r [deg/s]")   # a real change keeps its scale
    assert not [t for t in r.texts if t.get_gid() == FLAT_NOTE_GID] and np.ptp(r.get_ylim()) > 1.0


def test_a_straight_path_with_noise_level_drift_is_drawn_on_equal_north_and_east_spans():
    fig = default_figures(syn.simulation([_noisy_run()]))["trajectory"]
    ax3d = next(ax for ax in fig.axes if getattr(ax, "name", "") == "3d")
    (x0, x1), (y0, y1) = ax3d.get_xlim(), ax3d.get_ylim()
    assert y1 - y0 == pytest.approx(x1 - x0, rel=1e-9)
    assert x1 - x0 == pytest.approx(14.0 * 600.0, rel=0.05)


def test_phase_names_of_a_short_phase_go_up_a_row_instead_of_running_together():
    run = syn.helix_run()
    run = replace(run, phases=(PhaseRecord("level", "hold", 0.0, 10.0, "time"),
                               PhaseRecord("turn", "switch", 10.0, 600.0, "time")))
    fig = default_figures(syn.simulation([run]))["time_histories"]
    with plot_context():
        assert separate_phase_labels(fig) >= 1
        fig.draw_without_rendering()
        renderer = fig.canvas.get_renderer()
        for ax in fig.axes:
            boxes = [t.get_window_extent(renderer) for t in ax.texts if t.get_gid() == PHASE_LABEL_GID]
            assert all(not a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1:])


def test_the_first_phase_name_goes_above_the_y_axis_offset_text_it_would_run_into():
    run = syn.helix_run()
    states, controls = run.states.copy(), run.controls.copy()
    states[:, [2, 5, 8]] = 0.0                             # beta, r, psi constant: the controls fill the first row
    controls[:, 0] = 2e-8 * np.sin(0.05 * run.time)       # a channel drawn with a "1e-8" offset text
    fig = default_figures(syn.simulation([replace(run, states=states, controls=controls)]))["time_histories"]
    with plot_context():
        separate_phase_labels(fig)
        fig.draw_without_rendering()
        renderer = fig.canvas.get_renderer()
        eta = next(ax for ax in fig.axes if ax.get_ylabel() == "η [-]")
        offset = eta.yaxis.get_offset_text()
        assert offset.get_text()
        names = [t for t in eta.texts if t.get_gid() == PHASE_LABEL_GID]
        assert names and not any(t.get_window_extent(renderer).overlaps(offset.get_window_extent(renderer))
                                 for t in names)


# 5. legends off the data and the x labels; a generic model's time has no unit
def test_orbits_legend_sits_below_the_panels_and_a_generic_models_time_is_unitless():
    result = normal_form_cycles()
    record = next(iter(result.cycles.values()))
    with plot_context():
        fig = orbits_figure(record, "t", symbols=False)
        fig.draw_without_rendering()
        renderer = fig.canvas.get_renderer()
        plane, times = fig.axes
        assert plane.get_legend() is None
        (legend,) = fig.legends
        assert legend.get_window_extent(renderer).y1 < times.xaxis.label.get_window_extent(renderer).y0
        assert times.get_xlabel() == "t"
        assert all(not t.get_text().endswith(" s") for t in legend.get_texts())


def test_orbits_of_the_airship_keep_time_in_seconds():
    result = straight_level_cycles()
    record = next(iter(result.cycles.values()))
    fig = orbits_figure(record, "t", symbols=True)
    assert fig.axes[1].get_xlabel() == "t [s]"
    assert all(t.get_text().endswith(" s") for t in fig.legends[0].get_texts())


def test_turn_envelope_legend_sits_below_the_x_labels(tmp_path):
    betas = np.radians([-30.0, -15.0, 0.0, 15.0, 30.0])
    rates = np.array([0.02, 0.015, 1e-9, 0.015, 0.02])
    summary = SimpleNamespace(
        attrs={"sweep_keys": np.array(["constraints.beta_deg"])},
        tasks={"sweep_values": betas[:, None], "status": np.array(["ok"] * 5)},
        units={"tasks/sweep_values": np.array(["rad"])},
        envelope={"max_turn_rate": rates, "max_turn_rate_feasible": 1.2 * rates,
                  "min_turn_radius": 12.0 / rates, "min_turn_radius_feasible": 10.0 / rates})
    with plot_context():
        fig = envelope_figure(summary, "sweep")
        save_figure(fig, tmp_path / "e.png")
        renderer = fig.canvas.get_renderer()
        (legend,) = fig.legends
        top = legend.get_window_extent(renderer).y1
        assert all(top < ax.xaxis.label.get_window_extent(renderer).y0 for ax in fig.axes)


def test_a_level_flights_altitude_noise_is_drawn_on_a_minimum_span_in_profile_and_3d_path():
    run = _noisy_run()
    states = run.states.copy()
    states[:, 11] = -21059.096 + 1e-8 * np.sin(0.05 * run.time)      # z_E: level at 21 km, 1e-8 m noise
    fig = default_figures(syn.simulation([replace(run, states=states)]))["trajectory"]
    profile = next(ax for ax in fig.axes if ax.get_title().startswith("altitude profile"))
    lo, hi = profile.get_ylim()
    assert hi - lo == pytest.approx(MIN_SPAN_RESOLUTIONS * 1e-2, rel=1e-6)          # ten times 1 cm
    assert 0.5 * (lo + hi) == pytest.approx(21059.096, abs=1e-6)
    (note,) = [t for t in profile.texts if t.get_gid() == FLAT_NOTE_GID]
    assert "below the resolution 0.01 m" in note.get_text()
    ax3d = next(ax for ax in fig.axes if getattr(ax, "name", "") == "3d")
    assert ax3d.get_zlim() == pytest.approx((lo, hi), rel=1e-12)


def test_a_climbing_flights_altitude_keeps_its_scale():
    fig = default_figures(syn.simulation([syn.helix_run()]))["trajectory"]
    profile = next(ax for ax in fig.axes if ax.get_title().startswith("altitude profile"))
    assert not [t for t in profile.texts if t.get_gid() == FLAT_NOTE_GID]


def test_turn_envelope_title_names_the_swept_quantity_by_its_symbol_not_its_key():
    betas = np.radians([-30.0, 0.0, 30.0])
    rates = np.array([0.02, 1e-9, 0.02])
    summary = SimpleNamespace(
        attrs={"sweep_keys": np.array(["constraints.beta_deg"])},
        tasks={"sweep_values": betas[:, None], "status": np.array(["ok"] * 3)},
        units={"tasks/sweep_values": np.array(["rad"])},
        envelope={"max_turn_rate": rates, "max_turn_rate_feasible": rates,
                  "min_turn_radius": 12.0 / rates, "min_turn_radius_feasible": 12.0 / rates})
    with plot_context():
        title = envelope_figure(summary, "sweep")._suptitle.get_text()
    assert title == "sweep: turn envelope against β"
