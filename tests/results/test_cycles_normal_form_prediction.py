"""The normal form's amplitude prediction that checks a cycle start from a Hopf point (periodic/start.py) is
kept with the branch of cycles, written to HDF5 with its units (an optional dataset: older files read as
before) and drawn over the computed amplitude in the cycle figure (issue 15, last user trial)."""

from __future__ import annotations

import math
import shutil
from functools import cache
from pathlib import Path

import h5py
import numpy as np
import pytest

from airship_cli import api
from airship_cli.plotting.cycles import PREDICTED_COLOR, amplitude_figure

ROOT = Path(__file__).resolve().parents[2]


@cache
def normal_form_file(folder: str) -> Path:
    result = api.run_continuation(api.load_scenario(ROOT / "scenarios" / "cycles" / "hopf_normal_form.yaml"))
    path = Path(folder) / "hopf_normal_form.h5"
    api.write_result(result, path)
    return path


@pytest.fixture(scope="module")
def stored(tmp_path_factory):
    return normal_form_file(str(tmp_path_factory.mktemp("nf")))


def test_the_normal_form_amplitude_prediction_is_stored_with_the_cycles_and_read_back(stored):
    """z' = (μ + iω) z + l z|z|² (ω = 3, l = −0.5): the cycles are circles of radius √(−μ/l) = √(2μ) exactly, so
    the normal form predicts x's and y's amplitude √(2μ) at every μ; the computed ones agree to the mesh's
    accuracy. Stored as /cycles/circles/predicted_amplitude with names, units and the coefficients."""
    record = api.read_result(stored).cycles["circles"]
    b = record.branch
    exact = np.sqrt(2.0 * b.parameter)
    np.testing.assert_allclose(b.predicted_amplitude, np.column_stack([exact, exact]), rtol=1e-7)
    np.testing.assert_allclose(b.amplitude, np.column_stack([exact, exact]), rtol=1e-5)
    nf = b.normal_form
    assert nf.parameter == pytest.approx(0.0, abs=1e-10)
    assert nf.frequency == pytest.approx(3.0, rel=1e-10)
    assert nf.lyapunov == pytest.approx(2 * -0.5 / 3.0, rel=1e-6)   # ω l₁ z|z|² with w = √2 z: l₁ = 2l/ω
    assert nf.crossing_speed == pytest.approx(1.0, rel=1e-6)
    np.testing.assert_allclose(nf.eigenvector_modulus, [math.sqrt(0.5)] * 2, rtol=1e-12)
    with h5py.File(stored, "r") as f:
        ds = f["cycles/circles/predicted_amplitude"]
        assert list(ds.attrs["names"]) == ["x", "y"] and list(ds.attrs["units"]) == ["1", "1"]
        assert ds.attrs["frequency_units"] == "rad/s" and ds.attrs["hopf_parameter_units"] == "1"
        assert ds.attrs["crossing_speed_units"] == "1/s per 1" and ds.attrs["lyapunov_units"] == "1"


def test_a_file_without_the_prediction_still_reads_and_draws(stored, tmp_path):
    """Files written before the prediction was stored (the dataset removed here) read as before: no normal
    form, the figure without its dotted lines."""
    old = tmp_path / "old.h5"
    shutil.copy(stored, old)
    with h5py.File(old, "r+") as f:
        del f["cycles/circles/predicted_amplitude"]
    result = api.read_result(old)
    record = result.cycles["circles"]
    assert record.branch.normal_form is None and record.branch.predicted_amplitude is None
    fig = amplitude_figure(record, result.branches["main"], "old")
    assert not [ln for ax in fig.axes for ln in ax.get_lines() if ln.get_color() == PREDICTED_COLOR]


def test_the_cycle_figure_draws_the_prediction_over_the_computed_amplitude(stored):
    """Each panel dots the predicted amplitude about each cycle's mid-range: here on the computed max and min."""
    result = api.read_result(stored)
    record = result.cycles["circles"]
    fig = amplitude_figure(record, result.branches["main"], "nf")
    labels = [t.get_text() for legend in fig.legends for t in legend.get_texts()]
    assert any(t.startswith("normal form at the Hopf point: predicted amplitude") for t in labels)
    b = record.branch
    for k, ax in enumerate(fig.axes):
        dotted = [ln for ln in ax.get_lines() if ln.get_color() == PREDICTED_COLOR]
        assert len(dotted) == 2
        np.testing.assert_allclose(sorted(dotted, key=lambda ln: -ln.get_ydata()[-1])[0].get_ydata(),
                                   b.state_max[:, k], rtol=1e-5, atol=1e-9)


def test_an_airship_cycle_start_agrees_with_its_stored_prediction():
    """The straight-level pendulum cycles: the first cycle (0.01° from the Hopf point) has the predicted
    amplitude in every oscillating state to the start's check (25 %), here to 5 %; far from the Hopf
    point the prediction is stored as it is (it grows like √|λ − λ₀|, the cycles do not)."""
    result = api.run_continuation(api.load_scenario(ROOT / "scenarios" / "cycles" / "straight_level.yaml"))
    b = result.cycles["pendulum"].branch
    predicted, computed = b.predicted_amplitude, b.amplitude
    oscillating = predicted[0] > 1e-6 * np.abs(b.state_max[0]).max()
    assert oscillating.sum() >= 3   # V, alpha, q, theta
    np.testing.assert_allclose(computed[0, oscillating], predicted[0, oscillating], rtol=0.05)
