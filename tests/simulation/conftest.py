"""Helpers for simulation tests: small scenario texts flown against the shipped continuation scenarios."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from airship_cli.resources import scenarios_dir
from airship_cli.simulation import run_simulation, simulation_from_text

DATA = Path(__file__).resolve().parent / "data"
GENTLE_TURN = DATA / "gentle_turn.yaml"
STABLE_LEVEL = "{scenario: straight_level.yaml, pick: {parameter_deg: 1.3145}}"
UNSTABLE_LEVEL = "{scenario: straight_level.yaml, pick: {parameter_deg: 0.6}}"   # Hopf at 0.78 deg


def sim_text(initial: str, phases: str, extra: str = "", name: str = "t") -> str:
    """A simulation scenario from an initial trim reference and a YAML list of phases."""
    return (f"kind: simulation\nname: {name}\ninitial:\n  trim: {initial}\n"
            + extra + "phases:\n" + textwrap.indent(textwrap.dedent(phases), "  "))


def fly(text: str, base: Path | None = None):
    """Validate and fly; returns (result, the run)."""
    sim = simulation_from_text(text, "t.yaml", base_dir=base or scenarios_dir())
    result = run_simulation(sim)
    return result, result.runs[sim.name]


@pytest.fixture(scope="session")
def level_hold_1000():
    """The stable level trim of Eqs. 40-41 held for 1000 s."""
    return fly(sim_text(STABLE_LEVEL, "- {name: hold, hold: {}, until: {time_s: 1000}}\n"))
