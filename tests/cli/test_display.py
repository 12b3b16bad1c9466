"""Tables and lines people read (issue 18): named stop events, generic names kept, no column dropped."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from airship_cli.cli.display import branch_summary_line, stop_text
from tests.plotting.synthetic import airship_branch


def test_summary_line_names_the_stop_event():
    branch = replace(airship_branch(), stop_reason="down: EVENT; up: PARAMETER_MAX",
                     message="down: stopped at event 'V_max'; 40 points, 1 H; up: reached the bound; 20 points")
    assert stop_text(branch) == "down: V_max; up: PARAMETER_MAX"
    assert branch_summary_line(branch).endswith("stop: down: V_max; up: PARAMETER_MAX")
    one = replace(airship_branch(), stop_reason="EVENT", message="stopped at event 'rudder_min'; 12 points")
    assert stop_text(one) == "rudder_min"


def _generic(n: int = 30):
    """A 5-state generic model whose states happen to be called like airship quantities."""
    import numpy as np

    from airship_cli.maneuver.result import SpecialPointRecord

    branch = airship_branch()
    branch = replace(branch, parameter=branch.parameter[:n])
    names = ("alpha", "aileron", "x3", "x4", "x5")
    states = np.arange(n * 5, dtype=float).reshape(n, 5)
    hopf = SpecialPointRecord(kind="H", name="H", index=5, parameter=float(branch.parameter[6]), states=states[6],
                              controls=np.zeros(0), outputs=np.zeros(0), converged=True)
    return replace(branch, state_names=names, state_units=("",) * 5, states=states, control_names=(),
                   control_units=(), controls=np.zeros((n, 0)), output_names=(), output_units=(),
                   outputs=np.zeros((n, 0)), free=(), special_points=(hopf,), stable=np.arange(n) < 6,
                   feasible=np.ones(n, bool))


def _text(renderable, width: int = 80) -> str:
    from rich.console import Console

    console = Console(width=width, record=True, markup=False, file=open("/dev/null", "w"))  # noqa: SIM115
    console.print(renderable)
    return console.export_text()


def test_a_generic_model_s_names_are_not_relabelled_as_airship_symbols():
    from airship_cli.cli.display import special_points_table

    text = _text(special_points_table(_generic()), width=200)
    assert "alpha" in text and "aileron" in text and "α" not in text and "δa" not in text
    assert "elevator" in text     # the synthetic parameter keeps its name too (no δe)


def test_the_special_points_table_never_drops_a_state():
    from airship_cli.cli.display import special_points_table

    text = _text(special_points_table(_generic()), width=80)
    for name in ("alpha", "aileron", "x3", "x4", "x5", "ω [rad/"):
        assert name in text, name
    assert "ω [rad/time unit]" in _text(special_points_table(_generic()), width=200)   # a generic model's own time
    narrow = _text(special_points_table(_generic()), width=40)
    assert "…" not in narrow and "34" in text              # too narrow: cells wrap, nothing is cut


def test_more_states_than_fit_continue_in_a_second_table():
    import numpy as np

    from airship_cli.cli.display import MAX_VALUE_COLUMNS, special_points_table

    n = MAX_VALUE_COLUMNS + 3
    branch = _generic()
    names = tuple(f"u{i}" for i in range(n))
    states = np.zeros((len(branch), n))
    point = replace(branch.special_points[0], states=states[6])
    wide = replace(branch, state_names=names, state_units=("",) * n, states=states, special_points=(point,))
    text = _text(special_points_table(wide), width=200)
    assert "(1 of 2: u0 … u7)" in text and "(2 of 2: u8 … u10)" in text
    assert all(f"u{i}" in text for i in range(n))


def test_a_stable_interval_starts_at_the_located_hopf_when_the_hopf_row_is_unstable():
    from airship_cli.maneuver.intervals import located_intervals

    branch = _generic()          # rows 0..5 stable; the Hopf is row 6 (index 5 + 1), flagged unstable
    [first] = located_intervals(branch, "stable")
    assert (first.first, first.last, first.to_point) == (0, 5, "H")
    assert first.parameter_to == branch.parameter[6] and first.unit == branch.parameter_unit
    flipped = replace(branch, stable=~branch.stable)          # unstable first: stable from the Hopf on
    [second] = located_intervals(flipped, "stable")
    assert second.first == 6 and second.from_point == "H" and second.parameter_from == branch.parameter[6]
    later = replace(branch, stable=np.arange(len(branch)) >= 7)   # the Hopf row just before the run
    [third] = located_intervals(later, "stable")
    assert third.first == 7 and third.from_point == "H" and third.parameter_from == branch.parameter[6]
