"""The full §5.2 ascend (sea level to 0.075 kg/m^3, about 3.7 h of flight) against the previous flight path
and a reference integration.

Trims and schedules are resolved first (their continuations run once and are cached), so the figures are
the flight itself. Baselines in the same run, each on the same flight and integrator (CPU seconds, best of
a few; the machine is shared):

- the previous path: ``scipy.integrate.solve_ivp`` with one Python function per event (the domain bounds
  too) and the control law as a Python call around the compiled model; it must give the same numbers to
  the bit (checked here: the flight's samples are compared);
- the numpy execution of the same equations (``integrator.rhs: reference``), and that reference with RK45
  at rtol = atol = 1e-10 (the accuracy check).
"""

from __future__ import annotations

import time
from dataclasses import replace
from unittest import mock

import numpy as np
from scipy.integrate import solve_ivp

from airship_cli.resources import scenarios_dir
from airship_cli.simulation import load_simulation, run_simulation, stepping
from airship_cli.simulation import run as flight_run
from airship_cli.simulation.controls import Law
from airship_cli.simulation.rhs import make_rhs


def _timed(sim, repeat: int):
    best, result = float("inf"), None
    for _ in range(repeat):
        started = time.process_time()
        result = run_simulation(sim)
        best = min(best, time.process_time() - started)
    return best, result.runs[sim.name]


def _event(function, direction: float):
    function.terminal, function.direction = True, direction
    return function


def _solve_ivp(fun, t_span, y0, *, bounds=None, events=(), **options):
    """``stepping.solve`` through scipy's solve_ivp: every bound a Python event function."""
    n = 0 if bounds is None else bounds.index.size
    functions = list(events) + [_event(bounds.function(k), float(bounds.direction[k])) for k in range(n)]
    return solve_ivp(fun, t_span, y0, events=functions, **options)


def _previous_path():
    """The flight path before the compiled one: solve_ivp, Python events, the law called from Python."""
    return (mock.patch.object(stepping, "solve", _solve_ivp),
            mock.patch.object(flight_run, "compiled_rhs",
                              lambda P, vector, wind: make_rhs(P, Law(vector), wind)))


def main() -> None:
    sim = load_simulation(scenarios_dir() / "ascend.yaml")
    started = time.perf_counter()
    run_simulation(sim)                      # continuations of the two schedules, cached
    cold = time.perf_counter() - started
    fast, run = _timed(sim, 3)
    patches = _previous_path()
    with patches[0], patches[1]:
        previous, old = _timed(sim, 3)
    same = np.array_equal(run.states, old.states) and np.array_equal(run.time, old.time)
    reference = replace(sim, integrator=replace(sim.integrator, method="RK45", rtol=1e-10, atol=1e-10,
                                                rhs="reference"))
    slow, ref = _timed(reference, 1)
    numpy_rhs, _ = _timed(replace(sim, integrator=replace(sim.integrator, rhs="reference")), 1)
    flight = run.metrics["duration"]
    gap_t = abs(flight - ref.metrics["duration"])
    gap_x = max(abs(a.metrics["lateral_excursion"] - b.metrics["lateral_excursion"])
                for a, b in zip(run.phases, ref.phases, strict=True))
    print(f"ascend, {flight / 3600:.2f} h of flight, {run.time.size} samples; first run with continuations"
          f" {cold:.2f} s wall")
    print(f"compiled path (default), CPU s          {fast:8.3f}")
    print(f"previous path (solve_ivp, Python events) {previous:8.3f}   ({previous / fast:5.2f}x the compiled;"
          f" same samples to the bit: {same})")
    print(f"numpy rhs, default integrator            {numpy_rhs:8.3f}   ({numpy_rhs / fast:5.1f}x the compiled)")
    print(f"numpy rhs + RK45 rtol 1e-10              {slow:8.3f}   ({slow / fast:5.1f}x slower; flight time differs"
          f" by {gap_t:.2e} s, lateral excursion by {gap_x:.2e} m)")


if __name__ == "__main__":
    main()
