"""The ``cycles:`` entries of a scenario (issue 16): which Hopf point (or settled flight) the limit
cycles start from, with their mesh and steps; checked here, run by :mod:`airship_cli.maneuver.cycles`."""

from __future__ import annotations

from pathlib import Path

from airship_cli.scenario.requests import claim_name, request_steps
from airship_cli.scenario.scenario import CycleRequest, Parameter


def cycle_requests(spec, parameter: Parameter, check, base: Path) -> tuple[CycleRequest, ...]:
    """The ``cycles:`` entries in SI, named ``<branch>_H<k>`` unless named; names distinct; open-loop
    cycles need a parameter that is an input of the equations (not a constraint target)."""
    out, seen = [], {}
    for i, c in enumerate(spec.cycles):
        if parameter.kind == "constraint":
            raise check.fail(("cycles", i, "from"), f"open-loop cycles need a control, the density or the altitude "
                             f"as the continuation parameter, not the constraint target '{parameter.quantity.key}'")
        if c.from_flight is not None:
            source = f"flight:{Path(c.from_flight).name}"
        else:
            branch, _, number = c.from_.rpartition(":")
            source = f"{branch or 'main'}:{number if number[1:] else 'H1'}"
        name = c.name or source.replace(":", "_")
        claim_name(seen, name, "cycles", i, "cycles", check)
        steps = request_steps(c.step, "cycles", i, check)
        offset = float("nan") if c.offset is None else c.offset * parameter.quantity.unit.to_si
        flight = "" if c.from_flight is None else _flight_file(base / c.from_flight, i, check, c.run, c.phase)
        out.append(CycleRequest(source, name, c.ntst, c.ncol, c.max_points, offset, steps, c.max_period_factor,
                                flight, c.run or "", c.phase or "", f"cycles[{i}]"))
    return tuple(out)


def _flight_file(path: Path, i: int, check, run: str | None = None, phase: str | None = None) -> str:
    """The resolved path of a ``from_flight`` file, refused at validation (file, line, key) when it is
    missing or not an ``airship simulate`` result, as ``initial.trim.result`` is, or when its ``run`` or
    ``phase`` is not in it (or it has several runs and none is named), not after the run."""
    from airship_cli.errors import InputError
    from airship_cli.results.h5io import open_result  # h5py: only for a scenario that names a flight
    from airship_cli.results.simulation_file import KIND_SIMULATION

    path = path.resolve()
    key = ("cycles", i, "from_flight")
    if not path.is_file():
        raise check.fail(key, f"flight file not found: {path} (an 'airship simulate' result)")
    try:
        with open_result(path, KIND_SIMULATION) as f:
            if "simulations" not in f:
                raise check.fail(key, f"{path} is not an 'airship simulate' file (no /simulations)")
            _check_run_and_phase(f["simulations"], path, i, check, run, phase)
    except InputError as exc:
        if exc.key:
            raise
        raise check.fail(key, f"{path}: {exc.message}") from None
    return str(path)


def _check_run_and_phase(simulations, path: Path, i: int, check, run: str | None, phase: str | None) -> None:
    """``run`` among the file's runs (or its only run) and ``phase`` among that run's phases."""
    runs = sorted(simulations)
    if run is None and len(runs) > 1:
        raise check.fail(("cycles", i, "from_flight"), f"{path} has runs {', '.join(runs)}; name one with 'run'")
    name = run or (runs[0] if runs else "")
    if name not in runs:
        raise check.fail(("cycles", i, "run"), f"no run '{name}' in {path} (runs: {', '.join(runs) or 'none'})")
    stored = simulations[name]["phases/name"][()] if "phases/name" in simulations[name] else []
    names = [v.decode() if isinstance(v, bytes) else str(v) for v in stored]
    if phase is not None and phase not in names:
        raise check.fail(("cycles", i, "phase"), f"no phase '{phase}' in run '{name}' of {path} "
                         f"(phases: {', '.join(names) or 'none'})")
