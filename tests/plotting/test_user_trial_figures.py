"""Figures a new user found wanting (issue 15's user trial): the damping ratio's symbol, the cycle
amplitude figure's legend and Hopf marker, the two-parameter diagram's title, crossing legend and text
box, and sweeps over a key given in km or over two keys."""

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
from airship_cli.plotting import quantity_figure
from airship_cli.plotting.box_place import _vertices, covered
from airship_cli.plotting.cycles import amplitude_figure, hopf_point
from airship_cli.plotting.envelope import envelope_figure
from airship_cli.plotting.loci import loci_figure
from airship_cli.plotting.style import axis_label, symbol
from airship_cli.plotting.two_parameter import _figure_data, curve_figures, curves_figure
from tests.plotting.synthetic import airship_branch, continuation

ROOT = Path(__file__).resolve().parents[2]


@cache
def level_turn_envelope():
    return api.run_continuation(api.load_scenario(ROOT / "scenarios" / "envelopes" / "level_turn_beta.yaml"))


def test_damping_ratio_and_thrust_tilt_get_distinct_symbols_in_figures():
    assert symbol("tilt") == "ζ"                          # the paper's thrust tilt (Eq. 14)
    assert symbol("eig_damping") != symbol("tilt")
    assert "ζ" not in axis_label("eig_damping", "1")
    fig = quantity_figure(continuation([airship_branch()]), "eig_real", ["eig_damping"])
    assert fig.axes[0].get_ylabel() == "damping ratio [-]"


def test_two_parameter_title_names_the_parameters_by_their_symbols_not_internal_names():
    (fig,) = curve_figures(level_turn_envelope(), "level_turn_beta").values()
    title = fig._suptitle.get_text()
    assert "beta_target" not in title and title.endswith("curves in (β, δe)")
    assert fig.axes[0].get_xlabel() == "β [deg]"


def test_two_parameter_legend_names_every_limit_the_curves_cross():
    result = level_turn_envelope()
    (fig,) = curve_figures(result, "level_turn_beta").values()
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    crossed = {p.name for c in result.curves.values() for p in c.special_points if p.kind == "SAT"}
    assert crossed == {"beta_min", "throttle_max", "V_max"}
    for name in crossed:
        assert f"crosses the limit {name}" in labels
    # every crossing is drawn with its limit's marker: as many markers of a limit as points crossing it
    ax = fig.axes[0]
    entry = {t.get_text(): h for t, h in zip(fig.legends[0].get_texts(), fig.legends[0].legend_handles,
                                              strict=True)}
    beta_marker = entry["crosses the limit beta_min"].get_marker()
    drawn = [ln for ln in ax.get_lines() if ln.get_marker() == beta_marker and len(ln.get_xdata()) == 1
             and ln.get_markerfacecolor() == "none"]
    on_curves = sum(1 for c in result.curves.values() for p in c.special_points if p.name == "beta_min")
    assert len(drawn) == on_curves


def test_envelope_edge_text_box_is_placed_where_it_covers_no_curve_even_one_along_the_bottom_axis():
    """A curve running along the bottom of the axes (here the V_max curve moved to δe = −1°, the axes'
    lowest values) used to be covered by the box in the lower-left corner."""
    result = level_turn_envelope()
    curves = list(result.curves.values())
    region, turns = _figure_data(curves, result)
    low = next(c for c in curves if c.name == "vmax_beta")
    flat = replace(low, parameters=np.column_stack([np.full(len(low), math.radians(-1.0)), low.parameters[:, 1]]),
                   special_points=())
    drawn = [flat if c is low else c for c in curves]
    fig = curves_figure(drawn, result.branches, "t", region, turns)
    ax = fig.axes[0]
    (box_text,) = [t for t in ax.texts if t.get_text().startswith("envelope edge")]
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    box = box_text.get_bbox_patch().get_window_extent(renderer)
    assert covered(box, _vertices(ax)) == 0
    assert not box.overlaps(fig.legends[0].get_window_extent(renderer))
    assert box_text.get_position() != (0.01, 0.01)   # not the lower-left corner the flat curve runs through


@cache
def cycles_result():
    return api.run_continuation(api.load_scenario(ROOT / "scenarios" / "cycles" / "hopf_normal_form.yaml"))


def test_cycle_amplitude_figure_has_a_legend_and_marks_the_hopf_point_it_starts_from():
    result = cycles_result()
    (record,) = result.cycles.values()
    trims = result.branches["main"]
    hopf = hopf_point(record, trims)
    (located,) = [p for p in trims.special_points if p.kind == "H"]
    assert hopf is located
    fig = amplitude_figure(record, trims, "hopf")
    texts = [t.get_text() for legend in fig.legends for t in legend.get_texts()]
    assert any("the Hopf point the cycles start from" in t for t in texts)
    assert any(t.startswith("cycles: max and min") for t in texts)
    for ax, k in zip(fig.axes, range(len(record.branch.state_names)), strict=False):
        markers = [ln for ln in ax.get_lines() if ln.get_marker() == "s" and len(ln.get_xdata()) == 1
                   and ln.get_markersize() == 8]
        (mark,) = markers
        assert float(mark.get_xdata()[0]) == pytest.approx(hopf.parameter, abs=1e-12)   # generic: no unit change
        name = record.branch.state_names[k]
        assert float(mark.get_ydata()[0]) == pytest.approx(hopf.states[trims.state_names.index(name)], abs=1e-12)


def _loci_summary(keys, values, units, points):
    """A batch summary as read back: tasks with their sweep values, special points per task."""
    task, kind, name, parameter = zip(*points, strict=True)
    return SimpleNamespace(
        attrs={"sweep_keys": np.array(keys)},
        tasks={"sweep_values": np.asarray(values, float), "status": np.array(["ok"] * len(values)),
               "parameter_name": np.array(["elevator"] * len(values))},
        units={"tasks/sweep_values": np.array(units)},
        envelope={"max_turn_rate": np.zeros(len(values)), "max_turn_rate_feasible": np.zeros(len(values))},
        special_points={"task": np.array(task), "kind": np.array(kind), "name": np.array(name),
                        "parameter": np.array(parameter, float), "criticality": np.array(["supercritical"] * len(task)),
                        "parameter_unit": np.array(["rad"] * len(task))})


ALTITUDES_KM = (18.0, 19.0, 20.0, 21.0)


def _hopf_at(h_km, tilt_deg=0.0):   # distinct per task, so that mixed-up series show
    return math.radians(0.6 + 0.06 * (h_km - 18.0) - 0.07 * tilt_deg)


def test_sweep_over_an_altitude_in_km_is_plotted_in_km():
    values = [(1000.0 * h,) for h in ALTITUDES_KM]
    summary = _loci_summary(["condition.altitude_km"], values, ["m"],
                            [(i, "H", "H", _hopf_at(h)) for i, h in enumerate(ALTITUDES_KM)])
    fig = loci_figure(summary, "sweep", ["condition.altitude_km"], "altitude")
    ax = fig.axes[0]
    assert ax.get_xlabel() == "h [km]"
    (locus,) = [ln for ln in ax.get_lines() if ln.get_label().startswith("_locus")]
    np.testing.assert_allclose(locus.get_xdata(), ALTITUDES_KM, rtol=0, atol=1e-12)
    np.testing.assert_allclose(locus.get_ydata(), [math.degrees(_hopf_at(h)) for h in ALTITUDES_KM], rtol=1e-12)


def test_turn_envelope_of_a_sweep_in_km_is_plotted_in_km():
    rates = np.array([0.01, 0.012, 0.013, 0.015])
    summary = SimpleNamespace(
        attrs={"sweep_keys": np.array(["condition.altitude_km"])},
        tasks={"sweep_values": np.array([[1000.0 * h] for h in ALTITUDES_KM]), "status": np.array(["ok"] * 4)},
        units={"tasks/sweep_values": np.array(["m"])},
        envelope={"max_turn_rate": rates, "max_turn_rate_feasible": rates, "min_turn_radius": 8 / rates,
                  "min_turn_radius_feasible": 8 / rates})
    fig = envelope_figure(summary, "sweep")
    assert fig.axes[0].get_xlabel() == "h [km]"
    np.testing.assert_allclose(fig.axes[0].get_lines()[1].get_xdata(), ALTITUDES_KM, rtol=0, atol=1e-12)


def test_two_key_sweep_special_points_draw_one_locus_per_value_of_the_second_key():
    tilts = (0.0, 10.0)
    combos = [(h, t) for h in ALTITUDES_KM for t in tilts]          # first key slowest, as the batch orders
    values = [(1000.0 * h, math.radians(t)) for h, t in combos]
    summary = _loci_summary(["condition.altitude_km", "condition.controls.tilt_deg"], values, ["m", "rad"],
                            [(i, "H", "H", _hopf_at(h, t)) for i, (h, t) in enumerate(combos)])
    fig = loci_figure(summary, "sweep", list(summary.attrs["sweep_keys"]), "altitude")
    loci = [ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith("_locus")]
    assert len(loci) == len(tilts)
    for line, tilt in zip(loci, tilts, strict=True):
        np.testing.assert_allclose(line.get_xdata(), ALTITUDES_KM, rtol=0, atol=1e-12)
        np.testing.assert_allclose(line.get_ydata(), [math.degrees(_hopf_at(h, tilt)) for h in ALTITUDES_KM],
                                   rtol=1e-12)
    texts = [t.get_text() for legend in fig.legends for t in legend.get_texts()]
    assert "ζ = 0 deg" in texts and "ζ = 10 deg" in texts


def _curve_look(fig, curve_name):
    """(colour of the curve's line, {limit: (marker, edge colour)} of its legend's crossings) of a figure."""
    entry = {t.get_text(): h for t, h in zip(fig.legends[0].get_texts(), fig.legends[0].legend_handles,
                                              strict=True)}
    line = next(h for text, h in entry.items() if text.startswith(f"{curve_name} ("))
    crossings = {text.removeprefix("crosses the limit "): (h.get_marker(), to_hex(h.get_markeredgecolor()))
                 for text, h in entry.items() if text.startswith("crosses the limit ")}
    return to_hex(line.get_color()), crossings, entry


def test_a_limit_keeps_its_colour_and_marker_whichever_other_curves_a_figure_shows():
    # regression (user trial): throttle_max was orange squares in level_turn_beta and brown triangles in
    # level_turn_beta_rudder (looks taken in order of appearance)
    from airship_cli.plotting.palette import limit_style
    from airship_cli.plotting.sweep_overlay import SweepLocus

    result = level_turn_envelope()
    curves = list(result.curves.values())
    throttle = next(c for c in curves if c.kind == "SAT-throttle_max")
    alone = curves_figure([throttle], result.branches, "t")
    reordered = curves_figure(curves[::-1], result.branches, "t")
    marker, colour = limit_style("throttle_max")
    for fig in (alone, reordered):
        line, crossings, _ = _curve_look(fig, throttle.name)
        assert line == to_hex(colour)
        assert crossings["throttle_max"] == (marker, to_hex(colour))
    full = _curve_look(reordered, throttle.name)[1]
    assert len(set(full.values())) == len(full) >= 3          # every limit crossed its own look
    # a sweep's limit points: each its limit's look, not one black "+" for all
    loci = tuple(SweepLocus("SAT", n, np.array([-0.3]), np.array([0.1])) for n in ("V_max", "throttle_max"))
    with_sweep = curves_figure([throttle], result.branches, "t", loci=loci)
    entry = _curve_look(with_sweep, throttle.name)[2]
    for name in ("V_max", "throttle_max"):
        handle = entry[f"sweep: {name} of each run"]
        assert (handle.get_marker(), to_hex(handle.get_color())) == (limit_style(name)[0], to_hex(limit_style(name)[1]))


def test_limit_styles_are_fixed_by_the_name_and_distinct_for_the_known_limits():
    from airship_cli.plotting.palette import _KNOWN_LIMITS, limit_style

    looks = [limit_style(n) for n in _KNOWN_LIMITS]
    assert len(set(looks)) == len(looks)
    assert limit_style("rudder_min")[1] == limit_style("rudder_max")[1]  # one colour per quantity
