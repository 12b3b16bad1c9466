"""`airship simulate scenarios/ascend.yaml` (the full §5.2 ascend, about 3.7 h of flight): the command end to
end, its pieces, and each piece against a baseline measured in the same run.

1. End to end: the command in a fresh process (warm caches: compiled kernels and Python's bytecode, as
   an installed package has them; best of a few; wall and CPU), as a ratio to the floor of a fresh
   `python -c "import numpy"` and against the issue's target (1.5 s).
2. Its pieces, in one fresh process that does what the command does (CPU s; share of the whole): the
   interpreter, the imports (``scipy.integrate`` with the scipy.optimize, sparse, special, fft, spatial
   it loads, apart; scipy.linalg is the continuation's), loading the scenario, the trims and schedules
   (their continuations), the flight's step loop, the output columns, the rest of the flight
   (summaries, notes), the HDF5 file.
3. Baselines, in this process, on the same flight (CPU s, best of a few; the machine is shared); each must
   give the same numbers to the bit (checked):
   - the whole flight (trims and schedules cached): the previous path, ``scipy.integrate.solve_ivp`` with
     one Python function per event (the domain bounds too) and the control law as a Python call around the
     compiled model;
   - the step loop: ``stepping.solve`` as it was, the right-hand side a Python function (with scipy's
     wrappers around it) and scipy's dense-output objects for the samples, against the loop that hands
     LSODA the compiled kernel and reads the samples from LSODA's Nordsieck array;
   - the output columns: one Python call per sample (law, raw law, density, right-hand side) against the
     columns for all samples at once;
   - the numpy execution of the same equations (``integrator.rhs: reference``), and that reference with
     RK45 at rtol = atol = 1e-10 (the accuracy check).
"""

from __future__ import annotations

import importlib
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from unittest import mock

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
SCENARIO = ROOT / "scenarios" / "ascend.yaml"
TARGET_S = 1.5
PIECES = ("interpreter + numpy", "imports: scipy.integrate and its own", "imports: CLI, simulation, HDF5",
          "load the scenario", "trims and schedules", "flight step loop", "output columns", "rest of the flight",
          "HDF5 file")


# --- 1. end to end -------------------------------------------------------------------------------


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _user_env() -> dict[str, str]:
    """The environment of a user's run: Python may write its bytecode (the warm-up run does), as an installed
    package has it (``PYTHONDONTWRITEBYTECODE`` would recompile every module edited since its last .pyc);
    one BLAS thread unless the caller says otherwise, which the command's entry point (``airship_cli.cli``)
    sets before numpy loads, and so must the pieces' process, which loads numpy first (with two threads
    on a busy machine, the vehicle's Gauss-Legendre ``eigvalsh`` took 0.7-1.5 s instead of milliseconds)."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    for variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        env.setdefault(variable, "1")
    return env


def _best_process(argv: list[str], repeats: int) -> tuple[float, float]:
    """(best wall s, best CPU s) of a fresh process running ``argv`` (after one warm-up run)."""
    subprocess.run(argv, check=True, capture_output=True, env=_user_env())
    wall = cpu = float("inf")
    for _ in range(repeats):
        started, cpu0 = time.perf_counter(), _children_cpu()
        subprocess.run(argv, check=True, capture_output=True, env=_user_env())
        wall = min(wall, time.perf_counter() - started)
        cpu = min(cpu, _children_cpu() - cpu0)
    return wall, cpu


# --- 2. the pieces (run in a child: python benchmarks/bench_simulate.py --pieces OUT.h5) ------------


def _pieces_child(out: str) -> None:
    """Do what the command does, timing each piece (CPU s); print them as JSON."""
    seconds = {PIECES[0]: time.process_time()}          # this process so far: python, numpy, this file
    started = time.process_time()
    importlib.import_module("airship_cli.cli.commands")     # the CLI the command loads, in its order
    importlib.import_module("scipy.linalg")                 # the continuation's, loaded anyway
    imports = time.process_time() - started
    started = time.process_time()
    importlib.import_module("scipy.integrate")              # the flight's: scipy.optimize, sparse, special ...
    seconds[PIECES[1]] = time.process_time() - started
    started = time.process_time()
    from airship_cli.results.hdf5_sim import write_simulation
    from airship_cli.simulation import load_simulation, run_simulation
    from airship_cli.simulation import run as flight_run

    seconds[PIECES[2]] = imports + time.process_time() - started
    started = time.process_time()
    sim = load_simulation(SCENARIO)
    seconds[PIECES[3]] = time.process_time() - started
    spent = dict.fromkeys(PIECES[4:7], 0.0)

    def timed(piece, function):
        def wrapper(*args, **kwargs):
            began = time.process_time()
            try:
                return function(*args, **kwargs)
            finally:
                spent[piece] += time.process_time() - began
        return wrapper

    started = time.process_time()
    with mock.patch.object(flight_run, "resolve_trim", timed(PIECES[4], flight_run.resolve_trim)), \
            mock.patch.object(flight_run, "resolve_schedule", timed(PIECES[4], flight_run.resolve_schedule)), \
            mock.patch.object(flight_run, "integrate_phase", timed(PIECES[5], flight_run.integrate_phase)), \
            mock.patch.object(flight_run, "sampled_columns", timed(PIECES[6], flight_run.sampled_columns)):
        result = run_simulation(sim)
    seconds.update(spent)
    seconds[PIECES[7]] = time.process_time() - started - sum(spent.values())
    started = time.process_time()
    write_simulation(result, out, overwrite=True)
    seconds[PIECES[8]] = time.process_time() - started
    print(json.dumps(seconds))


def _pieces(out: str, repeats: int = 3) -> dict[str, float]:
    """The pieces of the run with the least total CPU among ``repeats`` fresh processes."""
    best: dict[str, float] | None = None
    for _ in range(repeats):
        done = subprocess.run([sys.executable, __file__, "--pieces", out], check=True, capture_output=True,
                              text=True, env=_user_env())
        seconds = json.loads(done.stdout.strip().splitlines()[-1])
        if best is None or sum(seconds.values()) < sum(best.values()):
            best = seconds
    return best


# --- 3. baselines in this process ------------------------------------------------------------------


def _best(function, repeat: int):
    best, value = float("inf"), None
    for _ in range(repeat):
        started = time.process_time()
        value = function()
        best = min(best, time.process_time() - started)
    return best, value


def _event(function, direction: float):
    function.terminal, function.direction = True, direction
    return function


def _solve_ivp(fun, t_span, y0, *, bounds=None, events=(), **options):
    """``stepping.solve`` through scipy's solve_ivp: every bound a Python event function."""
    from scipy.integrate import solve_ivp

    n = 0 if bounds is None else bounds.index.size
    functions = list(events) + [_event(bounds.function(k), float(bounds.direction[k])) for k in range(n)]
    return solve_ivp(fun, t_span, y0, events=functions, **options)


def _previous_path():
    """The flight path before the compiled one: solve_ivp, Python events, the law called from Python."""
    from airship_cli.simulation import run as flight_run
    from airship_cli.simulation import stepping
    from airship_cli.simulation.controls import Law
    from airship_cli.simulation.rhs import make_rhs

    return (mock.patch.object(stepping, "solve", _solve_ivp),
            mock.patch.object(flight_run, "compiled_rhs", lambda P, vector, wind: make_rhs(P, Law(vector), wind)))


def _per_sample_columns(run, rhs, raw, law, vehicle, disturbances, airspeed0):
    """The output columns with one Python call per sample (the columns before they were batched)."""
    from airship_cli.model.atmosphere import isa_density
    from airship_cli.model.names import N_STATES, X_E, Y_E, Z_E
    from airship_cli.model.outputs import outputs
    from airship_cli.simulation.controls import saturation_fraction
    from airship_cli.simulation.disturbances import gust_samples

    altitude = -run.y[:, Z_E]
    density = np.array([isa_density(h) for h in altitude])
    args = list(zip(run.t.tolist(), altitude.tolist(), density.tolist(), strict=True))
    applied = np.array([law(*a) for a in args], float)
    unclipped = np.array([raw(*a) for a in args], float)
    model_out = np.asarray(outputs(run.y.T[:N_STATES], applied.T, density, vehicle), float).T
    rates = np.array([rhs(t, y) for t, y in zip(run.t, run.y, strict=True)], float)
    gusts = gust_samples(disturbances, airspeed0, run.t, run.y)
    extra = np.column_stack([np.hypot(rates[:, X_E], rates[:, Y_E]), -rates[:, Z_E], gusts])
    return applied, saturation_fraction(unclipped, applied), density, np.hstack([model_out, extra])


def _recorded_phases(sim):
    """Fly once, recording each phase's step-loop calls and its columns' inputs."""
    from airship_cli.simulation import run as flight_run
    from airship_cli.simulation import run_simulation, stepping

    solves, columns = [], []
    solve, sampled = stepping.solve, flight_run.sampled_columns

    def record_solve(fun, t_span, y0, **options):
        solves.append((fun, t_span, y0, options))
        return solve(fun, t_span, y0, **options)

    def record_columns(run, raw, law, vehicle, disturbances, airspeed0):
        columns.append((run, raw, law, vehicle, disturbances, airspeed0))
        return sampled(run, raw, law, vehicle, disturbances, airspeed0)

    with mock.patch.object(stepping, "solve", record_solve), \
            mock.patch.object(flight_run, "sampled_columns", record_columns):
        run_simulation(sim)
    return solves, columns


def _python_rhs(fun):
    """The compiled right-hand side as a plain Python function (what LSODA called before)."""
    return lambda t, y: fun(t, y)


def _step_loop_baseline(solves, repeat: int):
    from airship_cli.simulation import stepping

    def flown(wrap):
        return [stepping.solve(wrap(f), span, y0, **options) for f, span, y0, options in solves]

    fast, new = _best(lambda: flown(lambda f: f), repeat)
    with mock.patch.object(stepping, "_lsoda_samples", lambda solver, times: solver.dense_output()(times)):
        slow, old = _best(lambda: flown(_python_rhs), repeat)
    same = all(a.t.tobytes() == b.t.tobytes() and a.y.tobytes() == b.y.tobytes() and a.nfev == b.nfev
               for a, b in zip(new, old, strict=True))
    return fast, slow, same


def _columns_baseline(columns, repeat: int):
    from airship_cli.simulation.rhs import compiled_rhs
    from airship_cli.simulation.samples import sampled_columns

    fast, new = _best(lambda: [sampled_columns(*c) for c in columns], repeat)
    inputs = [(run, compiled_rhs(vehicle.params, law.vector, dist.wind_mps), raw, law, vehicle, dist, speed)
              for run, raw, law, vehicle, dist, speed in columns]
    slow, old = _best(lambda: [_per_sample_columns(*c) for c in inputs], repeat)
    same = all(a.controls.tobytes() == b[0].tobytes() and a.saturated.tobytes() == b[1].tobytes()
               and a.density.tobytes() == b[2].tobytes() and a.outputs.tobytes() == b[3].tobytes()
               for a, b in zip(new, old, strict=True))
    return fast, slow, same


def _flight_baselines(sim):
    from airship_cli.simulation import run_simulation

    fast, run = _best(lambda: run_simulation(sim).runs[sim.name], 3)
    patches = _previous_path()
    with patches[0], patches[1]:
        previous, old = _best(lambda: run_simulation(sim).runs[sim.name], 3)
    same = run.states.tobytes() == old.states.tobytes() and run.time.tobytes() == old.time.tobytes()
    return fast, run, previous, same


def main() -> None:
    from airship_cli.continuation.threads import one_blas_thread
    from airship_cli.kernels.loader import selection
    from airship_cli.simulation import load_simulation, run_simulation

    chosen = selection()
    print(f"kernels: {chosen.path} ({chosen.reason})")
    airship = str(Path(sys.executable).with_name("airship"))
    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "ascend.h5")
        floor_wall, floor = _best_process([sys.executable, "-c", "import numpy"], 5)
        wall, cpu = _best_process([airship, "simulate", str(SCENARIO), "-o", out, "--overwrite", "-q"], 3)
        pieces = _pieces(out)
    print(f"`airship simulate scenarios/ascend.yaml` end to end (fresh process, best of 3): wall {wall:.3f} s, "
          f"CPU {cpu:.3f} s = {cpu / floor:.1f}x the floor `python -c 'import numpy'` ({floor:.3f} s CPU, "
          f"{floor_wall:.3f} s wall); target {TARGET_S:g} s: {'met' if cpu <= TARGET_S else 'MISSED'} (CPU)")
    total = sum(pieces.values())
    print(f"its pieces (one fresh process doing the same, CPU s; {total:.3f} s in all):")
    for name in PIECES:
        print(f"  {name:38s} {pieces[name]:7.3f}   {100 * pieces[name] / total:5.1f} %")

    sim = load_simulation(SCENARIO)
    started = time.perf_counter()
    run_simulation(sim)                      # continuations of the two schedules, cached from here on
    cold = time.perf_counter() - started
    fast, run, previous, same = _flight_baselines(sim)
    solves, columns = _recorded_phases(sim)
    loop_fast, loop_slow, loop_same = one_blas_thread(_step_loop_baseline)(solves, 5)
    col_fast, col_slow, col_same = one_blas_thread(_columns_baseline)(columns, 5)
    reference = replace(sim, integrator=replace(sim.integrator, method="RK45", rtol=1e-10, atol=1e-10,
                                                rhs="reference"))
    slow, ref = _best(lambda: run_simulation(reference).runs[sim.name], 1)
    numpy_rhs, _ = _best(lambda: run_simulation(replace(sim, integrator=replace(sim.integrator, rhs="reference"))), 1)
    flight = run.metrics["duration"]
    gap_t = abs(flight - ref.metrics["duration"])
    gap_x = max(abs(a.metrics["lateral_excursion"] - b.metrics["lateral_excursion"])
                for a, b in zip(run.phases, ref.phases, strict=True))
    print(f"baselines in this process: ascend, {flight / 3600:.2f} h of flight, {run.time.size} samples; first "
          f"flight with continuations {cold:.2f} s wall; CPU s, best of a few")
    print(f"  whole flight, compiled path (default)      {fast:8.3f}")
    print(f"  whole flight, previous path (solve_ivp)    {previous:8.3f}   ({previous / fast:5.2f}x the compiled;"
          f" same samples to the bit: {same})")
    print(f"  step loop, LSODA calls the kernel          {loop_fast:8.3f}")
    print(f"  step loop, Python rhs + dense-output objs  {loop_slow:8.3f}   ({loop_slow / loop_fast:5.2f}x; same to "
          f"the bit: {loop_same})")
    print(f"  output columns, all samples at once        {col_fast:8.3f}")
    print(f"  output columns, one call per sample        {col_slow:8.3f}   ({col_slow / col_fast:5.1f}x; same to "
          f"the bit: {col_same})")
    print(f"  whole flight, numpy rhs                    {numpy_rhs:8.3f}   ({numpy_rhs / fast:5.1f}x the compiled)")
    print(f"  whole flight, numpy rhs + RK45 rtol 1e-10  {slow:8.3f}   ({slow / fast:5.1f}x; flight time differs"
          f" by {gap_t:.2e} s, lateral excursion by {gap_x:.2e} m)")


if __name__ == "__main__":
    if sys.argv[1:2] == ["--pieces"]:
        _pieces_child(sys.argv[2])
    else:
        main()
