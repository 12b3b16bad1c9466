"""Continuation scenarios loaded once per file text in this process: the loader checks a flight's
references with them and ``simulation.trims`` continues them. Light on purpose (no solver, compiler or
HDF5 module): ``airship validate`` of a flight goes through here."""

from __future__ import annotations

from pathlib import Path

from airship_cli.errors import InputError
from airship_cli.scenario import load_scenario
from airship_cli.yamlio import read_input_text

_SCENARIOS: dict[tuple, tuple] = {}


def _input_texts(scenario) -> tuple[bytes | None, ...]:
    out = []
    for path in getattr(scenario.system, "input_files", ()):
        try:
            out.append(Path(path).read_bytes())
        except OSError:
            out.append(None)
    return tuple(out)


def cached_scenario(path):
    """``load_scenario`` once per file text in this process (building a vehicle is not free); an
    entry is reused only while the files the scenario was built from (its vehicle file) are unchanged."""
    try:
        text = read_input_text(path)      # bounded, and never blocks on a pipe
    except InputError:
        return load_scenario(path)        # raises the loader's own error
    key = ("file", str(path), text)
    hit = _SCENARIOS.get(key)
    if hit is not None and _input_texts(hit[0]) == hit[1]:
        return hit[0]
    scenario = load_scenario(path)
    _SCENARIOS[key] = (scenario, _input_texts(scenario))
    return scenario
