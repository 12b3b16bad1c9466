"""The turn envelope of an `airship batch` sweep over two keys: one series per value of the second
key (legend: key and value with unit), each against the first key, instead of one zig-zag line."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from airship_cli.plotting.envelope import envelope_figure

BETAS_DEG = (-20.0, -10.0)
DENSITIES = (0.07, 0.075, 0.08)


def _summary(keys, values, rates):
    """A summary as `read_summary` gives it: tasks in the batch's order, the envelope per task."""
    rates = np.asarray(rates, float)
    return SimpleNamespace(
        attrs={"sweep_keys": np.array(keys)},
        tasks={"sweep_values": np.asarray(values, float), "status": np.array(["ok"] * len(rates))},
        units={"tasks/sweep_values": np.array(["rad", "kg/m^3"][:len(keys)])},
        envelope={"max_turn_rate": rates, "max_turn_rate_feasible": 1.5 * rates,
                  "min_turn_radius": 8.0 / rates, "min_turn_radius_feasible": 6.0 / rates})


def _rate(beta_deg, rho):   # distinct for every task, so that a mixed-up series shows
    return 0.01 * (1.0 + abs(beta_deg) / 10.0) * rho / 0.07


def test_a_two_key_sweep_envelope_draws_one_series_per_value_of_the_second_key():
    tasks = [(b, r) for r in DENSITIES for b in reversed(BETAS_DEG)]   # not in the order of the first key
    values = [(np.radians(b), r) for b, r in tasks]
    summary = _summary(["constraints.beta_deg", "condition.density_kgpm3"], values,
                       [_rate(b, r) for b, r in tasks])
    fig = envelope_figure(summary, "sweep")
    rate_ax = fig.axes[0]
    stable = [line for line in rate_ax.get_lines() if line.get_label().startswith("_envelope stable")]
    assert len(stable) == len(DENSITIES)
    legend = [t.get_text() for t in rate_ax.get_legend().get_texts()]
    assert legend == [f"ρ = {r:g} kg/m³" for r in DENSITIES]
    for line, rho in zip(stable, DENSITIES, strict=True):
        np.testing.assert_allclose(line.get_xdata(), BETAS_DEG, rtol=0, atol=1e-12)
        expected = [np.degrees(_rate(b, rho)) for b in BETAS_DEG]   # deg/s
        np.testing.assert_allclose(line.get_ydata(), expected, rtol=1e-12)
    assert rate_ax.get_xlabel() == "β [deg]"


def test_a_one_key_sweep_envelope_stays_one_series_without_a_panel_legend():
    summary = _summary(["constraints.beta_deg"], [(np.radians(b),) for b in (-10.0, -30.0, -20.0)],
                       [_rate(b, 0.07) for b in (-10.0, -30.0, -20.0)])
    fig = envelope_figure(summary, "sweep")
    stable = [line for line in fig.axes[0].get_lines() if line.get_label().startswith("_envelope stable")]
    assert len(stable) == 1 and fig.axes[0].get_legend() is None
    np.testing.assert_allclose(stable[0].get_xdata(), [-30.0, -20.0, -10.0], rtol=0, atol=1e-12)
