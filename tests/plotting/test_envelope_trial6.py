"""Envelope figures after the last user trial (issue 15): the plane beyond where the computation stopped is
blank and called "not computed" (MATCONT's plane), apart from the cells inside it that no branch point
decides ("undecided"); a hatched cell names the limit without a curve; the legend sits below the axes, the
edge text box and the point labels where they cover no curve, also after ``--xlim/--ylim``; shading that
runs past the frame is said so in the figure."""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from airship_cli import api
from airship_cli.plotting import default_figures
from airship_cli.plotting.box_place import LABEL_GID, _vertices, covered
from airship_cli.plotting.envelope_region import stable_feasible_region
from airship_cli.plotting.framing import CROPPED_NOTE_GID
from airship_cli.plotting.two_parameter import _limits

ROOT = Path(__file__).resolve().parents[2]
ENVELOPES = ROOT / "scenarios" / "envelopes"
THROTTLE_CURVE = "  - {from: SAT throttle_max, parameter: density_kgpm3, range: [0.06, 0.4], name: throttle_density}\n"
NO_PROBES = "envelope: {probes: 0}\n"   # the scenario's own curves only (no probe branches, issue 15)


@cache
def run(name: str, extra: str = ""):
    text = (ENVELOPES / f"{name}.yaml").read_text() + extra
    return api.run_continuation(api.scenario_from_text(text, source=str(ENVELOPES / f"{name}.yaml"),
                                                       base_dir=ENVELOPES))


def region_of(result):
    curves = list(result.curves.values())
    return stable_feasible_region(curves, result.branches["main"], float(curves[0].start_parameters[1]),
                                  _limits(result))


def layers_at(region, which: str, p2: float) -> list[tuple[float, float]]:
    """The (lower, upper) p1 of the region's layers ``which`` at ``p2``."""
    out = []
    for lo, hi in getattr(region, which):
        a, b = float(np.interp(p2, region.p2, lo)), float(np.interp(p2, region.p2, hi))
        if math.isfinite(a) and math.isfinite(b):
            out.append((a, b))
    return out


def inside(intervals, value: float) -> bool:
    return any(a < value < b for a, b in intervals)


def curves_figure_of(result, **limits):
    figures = default_figures(result, **limits)
    return figures["curves"]


def test_the_plane_beyond_the_branchs_stop_at_v_max_is_blank_not_computed_not_undecided():
    """level_turn_beta stops its branch at V_max (stop_at, δe = 3.42° at β = −25°): below the V_max curve no
    trim was computed. That cell is "not computed" (blank, the legend says so), no longer dotted
    "undecided"; the sliver between the throttle and V_max curves right of their crossing, which the
    branch's line never meets, stays undecided."""
    result = run("level_turn_beta")
    region = region_of(result)
    beta = math.radians(-25.0)
    (vmax,) = [p.parameter for p in result.branches["main"].special_points if p.name == "V_max"]
    below = 0.5 * (vmax + region.bottom)
    assert inside(layers_at(region, "not_computed", beta), below)
    assert not inside(layers_at(region, "undecided", beta), below)
    assert region.beyond == ("branch:V_max",)
    assert layers_at(region, "undecided", math.radians(-12.0))   # inside the computed range: undecided
    fig = curves_figure_of(result)
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "not computed (blank): beyond the branch's end at V_max" in labels


def test_past_the_end_of_a_curve_stopped_by_max_points_the_plane_is_not_computed():
    """straight_level_density's Hopf curve stops at max_points at ρ = 0.2204 on the bottom of the plane (its
    lowest δe makes the bottom): past its end nothing is carried (it was hatched to ρ = 0.4), it is blank
    and named by the curve and its stop."""
    region = region_of(run("straight_level_density"))
    for p1_deg in (0.5, 0.8, 5.0):
        assert inside(layers_at(region, "not_computed", 0.3), math.radians(p1_deg))
        assert not inside(layers_at(region, "unresolved", 0.3), math.radians(p1_deg))
    assert "curve:hopf_density (max_points)" in region.beyond


def test_straight_level_density_hatched_cells_are_undecided_because_no_throttle_curve_bounds_them():
    """At ρ = 0.2 the cell above the Hopf curve is stable, but its lower edge (the Hopf curve below
    δe = 0.445°) needs throttle > 1: hatched undecided, naming throttle_max. Right, not a fault: with the
    throttle_max curve followed as well, the same cell splits at δe = 0.44504°, the throttle_max point of the
    branch at ρ = 0.075 (the throttle saturates at the same δe at every density here, as the located points
    on the Hopf curve, 0.4450431807°, and on the V_max curve show), and is stable feasible above it only."""
    plain = run("straight_level_density", NO_PROBES)   # probes would discover the throttle_max curve (below)
    region = region_of(plain)
    hatched = layers_at(region, "unresolved", 0.2)
    assert inside(hatched, math.radians(0.44)) and inside(hatched, math.radians(0.6))
    assert region.broken == ("throttle_max",)
    assert region.interval_at(0.2) == []
    fig = curves_figure_of(plain)
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert any("breaks throttle_max, which no curve follows here" in t and "SAT throttle_max" in t for t in labels)

    (throttle,) = [p.parameter for p in plain.branches["main"].special_points if p.name == "throttle_max"]
    decided = region_of(run("straight_level_density", THROTTLE_CURVE))
    ((lo, hi),) = decided.interval_at(0.2)
    assert math.degrees(lo) == pytest.approx(math.degrees(throttle), abs=1e-6)
    assert math.degrees(hi) == pytest.approx(25.0, abs=1e-9)
    probed = run("straight_level_density")   # the default probes reach throttle_max and follow its curve
    assert "throttle_max_density" in probed.curves
    ((lo, hi),) = region_of(probed).interval_at(0.2)
    assert math.degrees(lo) == pytest.approx(math.degrees(throttle), abs=1e-6)
    assert not layers_at(decided, "unresolved", 0.2)


def _free_of_curves(fig, ax, artist) -> bool:
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    patch = artist.get_bbox_patch()
    box = patch.get_window_extent(renderer) if patch is not None else artist.get_window_extent(renderer)
    return covered(box, _vertices(ax)) == 0


def test_envelope_legend_is_below_the_axes_over_no_data():
    fig = curves_figure_of(run("level_turn_beta"))
    ax = fig.axes[0]
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    assert ax.get_legend() is None
    assert fig.legends[0].get_window_extent(renderer).y1 <= ax.get_window_extent(renderer).y0


@pytest.mark.parametrize("limits", [{}, {"xlim": (-28.0, -15.0), "ylim": (0.0, 12.0)},
                                    {"xlim": (-35.0, -20.0), "ylim": (2.0, 10.0)}])
def test_edge_text_box_and_corner_labels_cover_no_curve_also_after_xlim_ylim(limits):
    """The turn box (placed when the figure was made) was left over the curves by --xlim/--ylim; the
    corner's turn labels and the codimension-2 labels were written over curves at a fixed offset."""
    fig = curves_figure_of(run("level_turn_beta"), **limits)
    ax = fig.axes[0]
    (box,) = [t for t in ax.texts if t.get_text().startswith("envelope edge")]
    assert _free_of_curves(fig, ax, box)
    labels = [t for t in ax.texts if t.get_gid() == LABEL_GID]
    assert len(labels) == 4   # GH, ZH and the turn at two corners
    x0, x1 = sorted(ax.get_xlim())
    y0, y1 = sorted(ax.get_ylim())
    for label in labels:
        x, y = label.xy
        if x0 <= x <= x1 and y0 <= y <= y1:
            assert _free_of_curves(fig, ax, label), label.get_text()


def test_shading_that_runs_past_the_top_of_the_frame_is_said_in_the_figure():
    """The frame is the curves' (δe 0.4 .. 0.9°), the shading the branch's whole span (up to its range end
    25°): a note says so; with --ylim covering the whole shading there is none."""
    result = run("straight_level_density")
    fig = curves_figure_of(result)
    (note,) = [t for t in fig.axes[0].texts if t.get_gid() == CROPPED_NOTE_GID]
    assert note.get_text() == "the shading goes on above the frame up to δe = 25 deg"
    whole = curves_figure_of(result, ylim=(0.0, 26.0))
    assert not [t for t in whole.axes[0].texts if t.get_gid() == CROPPED_NOTE_GID]
