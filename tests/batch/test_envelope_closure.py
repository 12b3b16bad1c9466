"""The turn envelope of a sweep is taken over the closure of the stable feasible set: the located Hopf
row (Re λ = ±1e-17) is its edge and belongs to it whatever the sign of rounding (issue 15, new-user
trial: the mirror pair β = ±5° had 0.28071 and 0.27993 deg/s for the same Hopf elevator, and β = −15°
reported 0.8406 deg/s beside its Hopf row's 0.8438)."""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from airship_cli import api
from airship_cli.batch.digest import envelope
from airship_cli.maneuver.intervals import closure, located_intervals

LEVEL_TURN = Path(__file__).resolve().parents[2] / "scenarios" / "level_turn.yaml"


@cache
def branch_at(beta_deg: float):
    text = LEVEL_TURN.read_text().replace("beta_deg: -25.0", f"beta_deg: {beta_deg!r}")
    scenario = api.scenario_from_text(text, source=str(LEVEL_TURN), base_dir=LEVEL_TURN.parent)
    return api.run_continuation(scenario).branches["main"]


def _hopf(branch):
    (hopf,) = [p for p in branch.special_points if p.kind == "H"]
    return hopf, hopf.index + 1


def test_mirror_sideslips_have_the_same_turn_envelope_reached_at_their_hopf_point():
    """The level turn is mirror symmetric in β (β, δr, ψ̇ change sign): the same best turn at ±5°, at the
    same located Hopf elevator, whichever sign rounding gives Re λ there."""
    minus, plus = (envelope([branch_at(b)])["max_turn_rate"] for b in (-5.0, 5.0))
    assert plus.value == pytest.approx(minus.value, rel=1e-12)
    assert plus.parameter == pytest.approx(minus.parameter, abs=1e-12)
    for beta in (-5.0, 5.0):
        hopf, row = _hopf(branch_at(beta))
        assert envelope([branch_at(beta)])["max_turn_rate"].parameter == hopf.parameter
        assert abs(np.max(branch_at(beta).eigenvalues[row].real)) < 1e-12   # the row is on the edge


def test_turn_envelope_at_minus_15_deg_is_the_turn_at_the_located_hopf_point():
    branch = branch_at(-15.0)
    hopf, row = _hopf(branch)
    rate = abs(branch.column("turn_rate")[0][row])
    best = envelope([branch])["max_turn_rate"]
    assert best.value == rate and best.parameter == hopf.parameter
    assert math.degrees(rate) == pytest.approx(0.8438, abs=1e-4)
    # the stable feasible interval the CLI reports ends at the same located point
    (interval,) = located_intervals(branch, "stable and feasible")
    assert interval.parameter_from == hopf.parameter and interval.from_point == "H"
    assert closure(branch, "stable and feasible")[row]
