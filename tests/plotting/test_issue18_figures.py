"""What new users tripped on in the figures (issue 18), each read back from the artists."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from airship_cli.errors import InputError
from airship_cli.plotting import default_figures, quantity_figure
from tests.plotting import synthetic as syn

DEG = math.pi / 180


def _ylabels(fig) -> list[str]:
    return [ax.get_ylabel() for ax in fig.axes]


def test_constant_states_get_no_panel_but_a_note_under_the_title():
    fig = default_figures(syn.continuation([syn.airship_branch()], "t"))["states"]
    assert not any(label.startswith(("β", "q [", "φ")) for label in _ylabels(fig))
    assert len(fig.axes) == 5
    assert "(constant: β = -25 deg, q = 0 deg/s, φ = 0 deg)" in fig._suptitle.get_text()


def test_a_quantity_asked_for_is_drawn_even_when_constant():
    fig = quantity_figure(syn.continuation([syn.airship_branch()], "t"), None, ["beta"])
    assert _ylabels(fig) == ["β [deg]"]


def test_a_generic_model_keeps_its_names_and_is_not_called_a_trim():
    branch = dataclasses.replace(syn.generic_branch(), state_names=("alpha", "aileron", "z"))
    fig = default_figures(syn.continuation([branch], "user"))["states"]
    assert "trim" not in fig._suptitle.get_text() and "equilibria" in fig._suptitle.get_text()
    assert {label.split(" [")[0] for label in _ylabels(fig)} <= {"alpha", "aileron", "z"}
    assert "α" not in " ".join(_ylabels(fig))


def test_hopf_labels_say_their_criticality():
    branch = syn.airship_branch()
    points = tuple(dataclasses.replace(p, data={**p.data, "lyapunov": 0.3}) if p.kind == "H" else p
                   for p in branch.special_points)
    fig = default_figures(syn.continuation([dataclasses.replace(branch, special_points=points)], "t"))["states"]
    texts = {t.get_text() for ax in fig.axes for t in ax.texts}
    assert "H sub" in texts and "H" not in texts


def test_psi_dot_keeps_its_dot_in_labels_and_titles():
    fig = quantity_figure(syn.continuation([syn.airship_branch()], "t"), None, ["turn_rate"])
    assert fig.axes[0].get_ylabel() == r"$\dot{\psi}$ [deg/s]"
    assert r"$\dot{\psi}$" in fig._suptitle.get_text()


def test_y_takes_the_unit_suffixed_names_scenarios_use():
    branch = syn.airship_branch()
    result = syn.continuation([branch], "t")
    fig = quantity_figure(result, None, ["turn_rate_degps", "alpha_rad"])
    rate, alpha = (np.concatenate([ln.get_ydata() for ln in ax.get_lines() if ln.get_label().startswith("_curve")])
                   for ax in fig.axes)
    assert fig.axes[1].get_ylabel() == "α [rad]"
    assert np.nanmax(rate) == pytest.approx(np.max(branch.column("turn_rate")[0]) / DEG, rel=1e-12)
    assert np.nanmin(alpha) == pytest.approx(np.min(branch.column("alpha")[0]), rel=1e-12)


def test_the_list_of_valid_names_names_each_quantity_once():
    with pytest.raises(InputError) as exc:
        quantity_figure(syn.continuation([syn.airship_branch()], "t"), None, ["elevtor"])
    valid = exc.value.message.split("valid names: ")[1].split(" (also")[0].split(", ")
    assert valid.count("elevator") == 1 and len(valid) == len(set(valid)) and "eig_real" in valid


def test_eigenvalues_plot_as_a_root_locus():
    branch = syn.airship_branch()
    eig = np.tile(np.array([-0.1 + 0.5j, -0.1 - 0.5j, -0.02, -1.0, 0.01 + 0.2j, 0.01 - 0.2j, -0.3, -0.4]),
                  (len(branch), 1))
    result = syn.continuation([dataclasses.replace(branch, eigenvalues=eig)], "t")
    fig = quantity_figure(result, "eig_real", ["eig_frequency", "eig_damping"])
    dots = [ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith("_eigen")]
    xs = np.concatenate([ln.get_xdata() for ln in dots])
    ys = np.concatenate([ln.get_ydata() for ln in dots])
    assert set(np.round(xs, 12)) == set(np.round(eig.real[0], 12))
    assert set(np.round(ys, 12)) == set(np.round(np.abs(eig.imag[0]), 12))
    zeta = np.concatenate([ln.get_ydata() for ln in fig.axes[1].get_lines() if ln.get_label().startswith("_eigen")])
    assert np.nanmin(zeta) == pytest.approx(-0.01 / abs(0.01 + 0.2j), rel=1e-12)
    assert fig.axes[0].get_xlabel() == "Re λ [1/s]" and fig.axes[0].get_ylabel() == "Im λ [1/s]"


def test_an_overlay_of_many_files_has_a_short_title_and_no_repeated_style():
    results = [syn.continuation([syn.airship_branch()], f"file_{i:02d}") for i in range(12)]
    labels = [f"a_long_scenario_file_name_{i:02d}" for i in range(12)]
    fig = quantity_figure(results, None, ["V"], labels=labels)
    assert fig._suptitle.get_text().startswith("12 files (a_long_scenario_file_name_00 … a_long_scenario_file_name_11)")
    styles = {}
    for line in fig.axes[0].get_lines():
        parts = line.get_label().split(" ")
        if parts[0] == "_curve" and line.get_color() != "#a0a0a0":      # feasible runs carry the colour
            styles.setdefault(parts[1], (line.get_color(), line.get_marker()))
    assert len(styles) == 12 and len(set(styles.values())) == 12
    legend = fig.legends[0]
    assert fig.get_window_extent().contains(*legend.get_window_extent(fig.canvas.get_renderer()).p1)


def test_a_flight_marks_its_gust_window_and_end_and_wraps_the_heading():
    run = syn.helix_run()
    result = dataclasses.replace(syn.simulation([run], "t"), scenario_text=(
        "disturbances:\n  gusts: [{start_s: 100, duration_s: 20, velocity_mps: [0, 1, 0]}]\n"))
    fig = default_figures(result)["time_histories"]
    ax = next(a for a in fig.axes if a.get_ylabel().startswith("ψ"))
    psi = np.concatenate([ln.get_ydata() for ln in ax.get_lines() if ln.get_label().startswith("_run")])
    assert np.nanmax(psi) <= 180.0 and np.nanmin(psi) > -180.0 and np.isnan(psi).any()   # wrapped, with gaps
    spans = [p for p in ax.patches if p.get_label() == "_gust"]
    assert len(spans) == 1 and spans[0].get_x() == pytest.approx(100.0) and spans[0].get_width() == pytest.approx(20.0)
    end = [ln for ln in ax.get_lines() if ln.get_label() == "_end"]
    assert len(end) == 1 and end[0].get_xdata()[0] == pytest.approx(run.time[-1])
    names = [t for a in fig.axes for t in a.texts if t.get_text().strip() in {p.name for p in run.phases}]
    assert names and all(t.get_position()[1] > 1.0 for t in names)        # above the axes, off the curves


def test_an_overlay_writes_each_special_point_label_once_where_files_agree():
    results = [syn.continuation([syn.airship_branch()], f"f{i}") for i in range(6)]
    fig = quantity_figure(results, None, ["V"], labels=[f"f{i}" for i in range(6)])
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert sorted(texts) == ["H", "LP", "rudder_min"]
    markers = [ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith("_point")]
    assert len(markers) == 18          # every file keeps its markers


def test_the_altitude_profile_shades_the_gust_window_and_marks_the_end():
    result = dataclasses.replace(syn.simulation([syn.helix_run()], "t"), scenario_text=(
        "disturbances:\n  gusts: [{start_s: 100, duration_s: 20, velocity_mps: [0, 1, 0]}]\n"))
    fig = default_figures(result)["trajectory"]
    profile = next(ax for ax in fig.axes if ax.get_title().startswith("altitude profile"))
    assert "shaded: gust" in profile.get_title()
    assert [p.get_x() for p in profile.patches if p.get_label() == "_gust"] == [pytest.approx(100.0)]
    track = next(ax for ax in fig.axes if ax.get_title().startswith("ground track"))
    assert len([ln for ln in track.get_lines() if ln.get_label() == "_end"]) == 1
