"""Stability with the altitude mode (issue 17): the 9×9 Jacobian of [x, h], the datasets, the drift it predicts."""

from __future__ import annotations

import h5py
import numpy as np
import pytest

from airship_cli.maneuver.stability import altitude_jacobians, altitude_spectra, with_altitude_mode
from airship_cli.model import load_vehicle, state_derivative_12
from airship_cli.model.atmosphere import density_from_altitude
from airship_cli.resources import scenarios_dir
from airship_cli.results import read_result, write_result
from tests.maneuver.synthetic import synthetic_result

# the paper's tight turn (Eqs. 42-43) as our vehicle trims it is close enough for a Jacobian check
TURN_STATE = np.array([12.72, -4.76 * np.pi / 180, -25 * np.pi / 180, 0.0014, 0.0, 0.017, 0.0,
                       -4.76 * np.pi / 180])
TURN_CONTROLS = np.array([0.82, 18.06 * np.pi / 180, -15.97 * np.pi / 180, -27.64 * np.pi / 180, 0.0])
ALTITUDE_M = 21_000.0


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle("stratospheric_gertler")


@pytest.fixture(scope="module")
def level_turn():
    from airship_cli.api import load_scenario, run_continuation

    return run_continuation(load_scenario(scenarios_dir() / "level_turn.yaml"))


def _x12(state, altitude):
    return np.concatenate([state, [0.3, 0.0, 0.0, -altitude]])


def test_altitude_column_and_row_equal_the_12_state_model_differentiated_in_altitude(vehicle):
    """J9[:8, 8] = ∂f/∂h and J9[8, :8] = ∂ḣ/∂x from the 12-state model (ρ from −z_E), by central
    differences of its own ISA coupling: an independent path to the same derivatives."""
    rho = float(density_from_altitude(ALTITUDE_M))
    J = altitude_jacobians(TURN_STATE[None], TURN_CONTROLS[None], np.array([rho]), vehicle)[0]
    dz = 1.0
    up = state_derivative_12(_x12(TURN_STATE, ALTITUDE_M + dz), TURN_CONTROLS, None, vehicle)
    down = state_derivative_12(_x12(TURN_STATE, ALTITUDE_M - dz), TURN_CONTROLS, None, vehicle)
    np.testing.assert_allclose(J[:8, 8], (up[:8] - down[:8]) / (2 * dz), rtol=1e-6, atol=1e-15)
    h_dot = []
    for i in range(8):
        step = 1e-6 * max(1.0, abs(TURN_STATE[i]))
        e = np.zeros(8)
        e[i] = step
        plus = state_derivative_12(_x12(TURN_STATE + e, ALTITUDE_M), TURN_CONTROLS, rho, vehicle)[11]
        minus = state_derivative_12(_x12(TURN_STATE - e, ALTITUDE_M), TURN_CONTROLS, rho, vehicle)[11]
        h_dot.append(-(plus - minus) / (2 * step))
    np.testing.assert_allclose(J[8, :8], h_dot, rtol=1e-6, atol=1e-9)
    assert J[8, 8] == 0.0


def test_fixed_density_block_gives_the_branch_eigenvalues(level_turn, vehicle):
    b = level_turn.branches["main"]
    J = altitude_jacobians(b.states, b.controls, b.column("density")[0], vehicle)
    ours = np.sort_complex(np.linalg.eigvals(J[:, :8, :8]))
    np.testing.assert_allclose(ours, np.sort_complex(b.eigenvalues), atol=1e-10)


def test_level_turn_trims_stable_at_fixed_density_are_unstable_with_the_altitude_mode(level_turn):
    b = level_turn.branches["main"]
    assert b.has_altitude_mode
    stable = np.asarray(b.stable, bool)
    assert stable.sum() > 20
    np.testing.assert_array_equal(b.stable_fixed_density_only, stable & ~b.stable_altitude)
    assert np.all(b.stable_fixed_density_only[stable])            # every one: the height mode diverges
    lead = np.max(b.eigenvalues_altitude[stable].real, axis=1)
    # issue 17's independent check: +4.2e-4 … +8.2e-4 1/s, +8.24e-4 at δe = 30°
    assert 4.0e-4 < lead.min() < lead.max() < 8.5e-4
    top = int(np.argmax(b.parameter))
    assert b.eigenvalues_altitude[top, 0].real == pytest.approx(8.24e-4, abs=0.01e-4)


def test_straight_level_cruise_keeps_its_stability_with_the_altitude_mode():
    """The level cruise of Eqs. 40-41 is stable either way: the flag marks only what the altitude changes."""
    from airship_cli.api import load_scenario, run_continuation

    b = run_continuation(load_scenario(scenarios_dir() / "straight_level.yaml")).branches["main"]
    i = int(np.argmin(np.abs(b.parameter - 1.3145 * np.pi / 180)))
    assert b.stable[i] and b.stable_altitude[i] and not b.stable_fixed_density_only[i]
    assert np.max(b.eigenvalues_altitude[i].real) < 0


def test_trim_stable_only_at_fixed_density_drifts_in_altitude_at_the_predicted_rate(vehicle):
    """Open loop for 2000 s from the δe = 20° turn trim, 5 m above it: the height error grows at the
    altitude mode's eigenvalue (within 5 %) while the fixed-density modes (Re λ ≤ −0.0118 1/s) die out."""
    from airship_cli.simulation import run_simulation, simulation_from_text

    text = ("kind: simulation\nname: drift\ninitial:\n"
            "  trim: {scenario: level_turn.yaml, pick: {parameter_deg: 20}}\n  offset: {z_E_m: -5.0}\n"
            "phases:\n  - {name: hold, hold: {}, until: {time_s: 2000}}\noutput: {sample_rate_hz: 0.2}\n")
    sim = simulation_from_text(text, "drift.yaml", base_dir=scenarios_dir())
    run = run_simulation(sim).runs["drift"]
    t, y, u = run.time, run.states, run.controls
    assert t[-1] == pytest.approx(2000.0)
    altitude = -y[:, 11]
    trim_altitude = altitude[0] - 5.0
    rho = np.array([float(density_from_altitude(trim_altitude))])
    eig8 = np.linalg.eigvals(altitude_jacobians(y[:1, :8], u[:1], rho, vehicle)[0, :8, :8])
    assert np.max(eig8.real) < -0.01                                      # stable at fixed density
    predicted = float(altitude_spectra(y[:1, :8], u[:1], rho, vehicle)[0, 0].real)
    assert predicted > 4e-4
    late = t >= 1000.0
    measured = np.polyfit(t[late], np.log(altitude[late] - trim_altitude), 1)[0]
    assert measured == pytest.approx(predicted, rel=0.05)
    assert altitude[-1] - trim_altitude > 5.0 * np.exp(0.9 * predicted * 2000.0)    # it did drift


def test_altitude_mode_datasets_round_trip_through_hdf5(level_turn, tmp_path):
    path = write_result(level_turn, tmp_path / "turn.h5")
    a, b = level_turn.branches["main"], read_result(path).branches["main"]
    np.testing.assert_array_equal(a.eigenvalues_altitude, b.eigenvalues_altitude)
    np.testing.assert_array_equal(a.stable_altitude, b.stable_altitude)
    with h5py.File(path) as f:
        group = f["branches/main"]
        assert group["eigenvalues_altitude"].shape == (len(a), 9)
        assert group["eigenvalues_altitude"].attrs["units"] == "1/s"
        assert list(group["eigenvalues_altitude"].attrs["states"])[-1] == "altitude"
        np.testing.assert_array_equal(group["stable_fixed_density_only"][()], a.stable_fixed_density_only)


def test_file_without_altitude_mode_datasets_still_reads(tmp_path):
    """Files written before the altitude mode (and generic models) read back with None, flags all False."""
    path = write_result(synthetic_result(), tmp_path / "old.h5")
    with h5py.File(path) as f:
        assert "eigenvalues_altitude" not in f["branches/main"]
    b = read_result(path).branches["main"]
    assert not b.has_altitude_mode and b.eigenvalues_altitude is None
    assert not b.stable_fixed_density_only.any()


def test_trims_outside_the_atmosphere_get_no_altitude_spectrum(level_turn, vehicle):
    from dataclasses import replace

    b = level_turn.branches["main"]
    outputs = b.outputs.copy()
    outputs[0, b.output_names.index("density")] = 2.0              # denser than the sea-level ISA
    out = with_altitude_mode(replace(b, outputs=outputs), vehicle)
    assert np.all(np.isnan(out.eigenvalues_altitude[0])) and not out.stable_altitude[0]
    assert np.isfinite(out.eigenvalues_altitude[1:]).all()


def test_plots_band_the_trims_stable_only_at_fixed_density(level_turn):
    from airship_cli.plotting import quantity_figure

    fig = quantity_figure(level_turn, None, ["V"])
    bands = [line for ax in fig.axes for line in ax.get_lines()
             if line.get_label().startswith("_fixed_density_only")]
    b = level_turn.branches["main"]
    assert sum(line.get_xdata().size for line in bands) == int(b.stable_fixed_density_only.sum())
    legend = [t.get_text() for leg in fig.legends for t in leg.get_texts()]
    assert any("only at fixed ρ" in text for text in legend)
    plain = quantity_figure(synthetic_result(), None, ["V"])
    assert not [line for ax in plain.axes for line in ax.get_lines()
                if line.get_label().startswith("_fixed_density_only")]


def test_tables_count_the_trims_stable_only_at_fixed_density(level_turn):
    from rich.console import Console

    from airship_cli.cli.display import branch_summary_line, intervals_table

    b = level_turn.branches["main"]
    count = int(b.stable_fixed_density_only.sum())
    assert f"{count} of them only at fixed ρ" in branch_summary_line(b)
    console = Console(width=200, record=True)
    console.print(intervals_table(b))
    text = console.export_text()
    assert "stable only at fixed ρ (altitude mode unstable)" in text and f"│ {count:>6} │" in text


def test_designed_table_marks_points_stable_only_at_fixed_density(level_turn):
    from rich.console import Console

    from airship_cli.cli.display import designed_table
    from airship_cli.maneuver.analysis import designed_points

    b = level_turn.branches["main"]
    console = Console(width=250, record=True)
    console.print(designed_table(b))
    text = console.export_text()
    tight = {p.label: p for p in designed_points(b)}["tightest turn"]
    lead = float(np.max(b.eigenvalues_altitude[tight.index].real))
    assert f"{lead:+.2e} †" in text and "† stable only at fixed ρ" in text


def test_count_unstable_treats_a_rounding_zero_as_neutral():
    from airship_cli.maneuver.stability import count_unstable

    eig = np.array([[-0.3 + 0.1j, -0.3 - 0.1j, 5.3e-18 + 0j],     # a zero eigenvalue computed as +5e-18
                    [-0.3 + 0.1j, -0.3 - 0.1j, 4.2e-4 + 0j],      # the level turn's slow height divergence
                    [-0.3 + 0.1j, -0.3 - 0.1j, -2.2e-19 + 0j],
                    [1e-17 + 0.05j, 1e-17 - 0.05j, -0.2 + 0j]])   # a located Hopf pair: the paper's rule, Re > 0
    np.testing.assert_array_equal(count_unstable(eig), [0, 1, 0, 2])


def test_a_zero_height_mode_in_straight_level_flight_is_neutral_not_unstable():
    """Every force of straight level flight scales with ρV²: the trims at neighbouring altitudes form a family,
    and the height mode's eigenvalue is zero (computed as ±1e-18 1/s). Its sign decided stable_altitude row by
    row before (a rounding change flipped 4 rows of straight_level_density); now such a trim is stable with the
    altitude mode exactly when it is stable at fixed density."""
    from airship_cli.api import load_scenario, run_continuation

    b = run_continuation(load_scenario(scenarios_dir() / "straight_level.yaml")).branches["main"]
    eig = b.eigenvalues_altitude
    lead = eig.real.max(axis=1)
    neutral = np.abs(lead) <= 1e-12 * np.abs(eig).max(axis=1)
    assert neutral.sum() > 20            # the family: 71 of the 148 trims
    # not the located Hopf row, whose 8×8 pair (Re +2e-17) the altitude coupling damps to Re −1.4e-5
    clear = neutral & (np.abs(b.eigenvalues.real.max(axis=1)) > 1e-9)
    np.testing.assert_array_equal(b.stable_altitude[clear], b.stable[clear])
    assert b.stable[clear].any() and clear.sum() >= neutral.sum() - 1
