"""Trims per second of the level turn (the engine's continuation with eigenvalues) and the generic-model
interface, each against a baseline measured in the same run.

Level turn: ``run_continuation`` (start search and the branch's derived data included) and the engine's
two branches alone (``continue_branch``, the trims the engine computes), on

- the compiled trim equations (``model.equations.trim_*``: residual and complex-step Jacobian in one call),
- the previous engine path (the constrained residual assembled with numpy around the compiled model, the
  complex-step Jacobian by one batched residual call: ``maneuver.problem._numpy_residual``),
- the old pure-numpy path (that assembly with the model itself run as numpy).

Generic models: Lorenz from its scenario (the user's plain numpy f, finite-difference Jacobian by one batched
call) against the same f with its ``model.jacobian`` and against the engine's Lorenz with its analytic
Jacobian. The shipped f (``examples/models.lorenz``) returns ``np.array`` of its three expressions; the
``np.stack`` of the same expressions (the example before issue 14, :func:`lorenz_stack` here, the same
numbers) costs ~4 µs more a call on one point and is reported beside it, and so is the bound: the user
f's own calls alone (one point per residual, one call on the 8 stencil columns per Jacobian, no wrapper,
no stencil, no differences; the example's analytic Jacobian gives the numbers), what the generic path
would reach with zero overhead. The Brusselator chain likewise: the shipped f (A_i once per N, x²y once,
the Laplacian from one difference) beside the plain f of before (:func:`brusselator_chain_plain`, the
same numbers), and its zero-overhead bound. The problems of each model are timed in interleaved rounds
(the best of each), so that a change of the machine's load hits them alike.

Times are CPU seconds of this process (single-threaded BLAS), best of a few runs: on the shared 2-core
machine they track the unloaded wall time far better than the wall clock does."""

from __future__ import annotations

import os
import subprocess
import sys
import time

import numpy as np

_THREAD_VARS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
REPEATS = 5
TRIMS_TARGET = 5000.0
GENERIC_TARGET = 0.9


def _numpy_columns(pv, X, out):
    """The compiled kernel's contract, run as numpy on all columns at once (the baseline)."""
    from airship_cli.model import equations as eq

    out[:] = np.stack(eq.rates(pv, *X))


def _best(run, repeats=REPEATS):
    run()
    best, value = float("inf"), None
    for _ in range(repeats):
        started = time.process_time()
        value = run()
        best = min(best, time.process_time() - started)
    return best, value


def _paths():
    """(label, context manager) of the three level-turn paths."""
    import contextlib

    from airship_cli.maneuver import problem as mprob
    from airship_cli.model import equations as eq

    @contextlib.contextmanager
    def patched(numpy_assembly: bool, numpy_model: bool):
        spec, kernel = mprob.trim_spec, eq.derivative_columns
        if numpy_assembly:
            mprob.trim_spec = lambda layout, second=None: None
        if numpy_model:
            eq.derivative_columns = _numpy_columns
        try:
            yield
        finally:
            mprob.trim_spec, eq.derivative_columns = spec, kernel

    return [("compiled trim equations", lambda: patched(False, False)),
            ("previous engine path", lambda: patched(True, False)),
            ("old pure-numpy path", lambda: patched(True, True))]


def _engine_branches(scenario):
    """A function that runs the engine's branches of the scenario from its corrected start."""
    from airship_cli.continuation import continue_branch
    from airship_cli.maneuver import run as mrun
    from airship_cli.maneuver.problem import build_problem

    mp = build_problem(scenario)
    u0, lam0 = mrun.start_point(mp)
    settings = [mrun.settings_for(scenario, mp, d) for d in (-1, 1)]
    return lambda: [continue_branch(mp.problem, u0, lam0, s) for s in settings]


def level_turn() -> list[tuple[str, float, float, int, int]]:
    """(path, run_continuation s, engine s, trims of the run, trims of the engine) on scenarios/level_turn.yaml."""
    from airship_cli.api import load_scenario, run_continuation
    from airship_cli.resources import scenarios_dir

    scenario = load_scenario(scenarios_dir() / "level_turn.yaml")
    rows = []
    for label, context in _paths():
        with context():
            repeats = REPEATS if not rows else 3
            whole, result = _best(lambda: run_continuation(scenario), repeats)
            engine, branches = _best(_engine_branches(scenario), repeats)
        rows.append((label, whole, engine, len(result.branches["main"]), sum(b.n_points for b in branches)))
    assert len({r[3] for r in rows}) == 1 and len({r[4] for r in rows}) == 1, "the paths gave different branches"
    return rows


def run_parts() -> dict[str, float]:
    """Where level_turn's ``run_continuation`` spends its time on the compiled path (CPU s, best of a few):
    the whole run, the start trim, the engine's two branches, their derived data (controls, outputs,
    feasibility, special points, stitched), the spectra with the altitude mode, the one-BLAS-thread guard
    around the run, and the rest of the whole run (warnings, design data, the result record)."""
    from airship_cli.api import load_scenario, run_continuation
    from airship_cli.continuation.threads import one_blas_thread
    from airship_cli.maneuver import run as mrun
    from airship_cli.maneuver.convert import to_trim_branch
    from airship_cli.maneuver.problem import build_problem
    from airship_cli.maneuver.stability import with_altitude_mode
    from airship_cli.maneuver.stitch import stitch
    from airship_cli.resources import scenarios_dir

    scenario = load_scenario(scenarios_dir() / "level_turn.yaml")
    mp = build_problem(scenario)
    vehicle = mp.layout.vehicle
    start, (u0, lam0) = _best(lambda: mrun.start_point(mp))
    engine, branches = _best(_engine_branches(scenario))
    derived, pieces = _best(lambda: [to_trim_branch(mp, b, label) for b, label in zip(branches, ("down", "up"),
                                                                                        strict=True)])
    stitched, main = _best(lambda: stitch(pieces, "main"))
    altitude, _ = _best(lambda: with_altitude_mode(main, vehicle))
    guard, _ = _best(one_blas_thread(lambda: None))
    whole, _ = _best(lambda: run_continuation(scenario))
    parts = {"start trim": start, "engine branches": engine, "derived data": derived + stitched,
             "altitude spectra": altitude, "BLAS guard": guard}
    return {"whole run": whole, **parts, "the rest": max(whole - sum(parts.values()), 0.0)}


def _scenario_problem(name: str, extra: str = "", function: str | None = None):
    """The engine's problem of a shipped example scenario, with ``extra`` lines added to its model (and its
    ``model.function`` line replaced by ``function``)."""
    from airship_cli.maneuver.problem import build_problem
    from airship_cli.resources import scenarios_dir
    from airship_cli.scenario import scenario_from_text

    path = scenarios_dir() / "examples" / name
    text = path.read_text().replace("  batched: true\n", "  batched: true\n" + extra)
    if function is not None:
        lines = text.splitlines(keepends=True)
        text = "".join(function if line.startswith("  function:") else line for line in lines)
    return build_problem(scenario_from_text(text, str(path))).problem


_LORENZ = {"sigma": 10.0, "rho": 2.0, "beta": 8.0 / 3.0}   # examples/lorenz.yaml's parameters


def lorenz_stack(x, params):
    """The Lorenz f as ``np.stack`` of its expressions (examples/models.lorenz before issue 14)."""
    sigma, rho, beta = params["sigma"], params["rho"], params["beta"]
    return np.stack([sigma * (x[1] - x[0]), x[0] * (rho - x[2]) - x[1], x[0] * x[1] - beta * x[2]])


def _zero_overhead_bound(engine, f, params: dict, name: str, u0, lam0: float):
    """The generic model with zero overhead: its residual is the user f called with its parameters
    (``params[name]`` = λ), its Jacobian one call of the user f on the 2(N + 1) stencil columns (the cost
    of the stencil's values) and then the engine example's analytic Jacobian (the numbers, so that the
    branch is the same; it costs about what a table look-up of the Jacobians would)."""
    from airship_cli.continuation import Problem

    stencil = np.repeat(np.append(u0, lam0)[:, None], 2 * (u0.size + 1), axis=1)
    columns, column_params = stencil[:-1], {**params, name: stencil[-1]}
    analytic = engine.jacobian

    def jacobian(u, lam):
        f(columns, column_params)
        return analytic(u, lam)

    return Problem(residual=lambda u, lam: f(u, {**params, name: lam}), n_unknowns=engine.n_unknowns,
                   jacobian=jacobian, batched=True, unknown_names=engine.unknown_names, parameter_name=name)


def _best_interleaved(runs: dict, rounds: int) -> dict:
    """{name: (best CPU s, last value)} of the runs, timed in turn, ``rounds`` times each."""
    best = {name: (float("inf"), None) for name in runs}
    for _ in range(rounds + 1):   # the first round warms up (and counts: a best is a best)
        for name, run in runs.items():
            started = time.process_time()
            value = run()
            best[name] = (min(best[name][0], time.process_time() - started), value)
    return best


def lorenz() -> dict[str, tuple[float, int]]:
    """{path: (CPU s, points)} of the Lorenz branch: the generic scenario with the shipped f (FD Jacobian),
    with the np.stack f, the shipped f with ``model.jacobian``, the zero-overhead bound, and the engine's
    example with its analytic Jacobian."""
    from airship_cli.continuation import ContinuationSettings, continue_branch
    from airship_cli.continuation import examples as ex
    from airship_cli.examples import models

    settings = ContinuationSettings(initial_step=0.38, max_step=0.38, max_points=200, parameter_max=30.0)
    engine, u0, rho0 = ex.lorenz(rho0=2.0)
    stack = f"  function: {os.path.abspath(__file__)}:lorenz_stack\n"
    problems = {"generic": _scenario_problem("lorenz.yaml"),
                "generic, np.stack f": _scenario_problem("lorenz.yaml", function=stack),
                "with model.jacobian": _scenario_problem(
                    "lorenz.yaml", "  jacobian: airship_cli.examples.models:lorenz_jacobian\n"),
                "zero-overhead bound": _zero_overhead_bound(engine, models.lorenz, _LORENZ, "rho", u0, rho0),
                "example": engine}
    assert problems["with model.jacobian"].jacobian is not None and problems["generic"].jacobian is None
    best = _best_interleaved({name: (lambda p=p: continue_branch(p, u0, rho0, settings))
                              for name, p in problems.items()}, 15)
    assert len({b.n_points for _, b in best.values()}) == 1, "the Lorenz paths gave different branches"
    return {name: (seconds, branch.n_points) for name, (seconds, branch) in best.items()}


def _per_call_us(function, number: int = 2000) -> float:
    """Best of 5 of ``number`` calls, in microseconds of CPU per call."""
    function()
    best = float("inf")
    for _ in range(5):
        started = time.process_time()
        for _ in range(number):
            function()
        best = min(best, time.process_time() - started)
    return best / number * 1e6


def lorenz_call_costs() -> dict[str, float]:
    """What one call costs (µs) on the Lorenz branch's start: the user's f alone (np.array of its expressions;
    np.stack of them) and through the generic scenario's residual (its checks) on one point and on the
    central-difference stencil (2·4 columns, one batched call), the generic FD Jacobian through the engine's
    evaluator, and the engine example's residual and analytic Jacobian. The example's residual builds one
    small array from scalars, its Jacobian one 3×4 array: the user's f on 8 columns alone costs more than
    the analytic Jacobian, whatever the overhead around it."""
    from airship_cli.continuation import examples as ex
    from airship_cli.continuation.problem import Evaluator
    from airship_cli.examples.models import lorenz as f

    engine, u0, rho0 = ex.lorenz(rho0=2.0)
    generic = _scenario_problem("lorenz.yaml")
    X = np.append(u0, rho0)
    stencil = np.repeat(X[:, None], 2 * X.size, axis=1)
    params = {**_LORENZ, "rho": rho0}
    columns, column_params = stencil[:-1], {**params, "rho": stencil[-1]}
    ev_generic, ev_engine = Evaluator(generic), Evaluator(engine)
    return {"raw f, one point": _per_call_us(lambda: f(u0, params)),
            "raw f, 8 columns": _per_call_us(lambda: f(columns, column_params)),
            "raw np.stack f, one point": _per_call_us(lambda: lorenz_stack(u0, params)),
            "raw np.stack f, 8 columns": _per_call_us(lambda: lorenz_stack(columns, column_params)),
            "user f, one point": _per_call_us(lambda: generic.residual(u0, rho0)),
            "user f, 8 stencil columns": _per_call_us(lambda: generic.residual(columns, stencil[-1])),
            "generic FD Jacobian": _per_call_us(lambda: ev_generic.jacobian(X)),
            "example residual": _per_call_us(lambda: engine.residual(u0, rho0)),
            "example analytic Jacobian": _per_call_us(lambda: ev_engine.jacobian(X))}


def brusselator_chain_plain(x, params):
    """examples/models.brusselator_chain before issue 14 (the same numbers): A_i and x²y computed at every
    call, the Laplacian by two in-place sums."""
    b, dx, dy = params["B"], params.get("Dx", 0.008), params.get("Dy", 0.016)
    n = x.shape[0] // 2
    u, v = x[:n], x[n:]
    a = (1.0 + 0.2 * np.cos(np.pi * np.arange(n) / (n - 1))).reshape((n,) + (1,) * (x.ndim - 1))
    scale = (n - 1) ** 2
    return np.concatenate([a - (b + 1.0) * u + u * u * v + dx * scale * _laplacian_plain(u),
                           b * u - u * u * v + dy * scale * _laplacian_plain(v)])


def _laplacian_plain(w):
    out = np.zeros_like(w)
    out[1:] += w[:-1] - w[1:]
    out[:-1] += w[1:] - w[:-1]
    return out


def brusselator() -> dict[str, tuple[float, int]]:
    """{path: (CPU s, points)} of the chain of 8 cells: the generic scenario (FD Jacobian) with the shipped
    f and with the plain f of before, the zero-overhead bound, and the engine's example with its analytic
    Jacobian."""
    from airship_cli.continuation import ContinuationSettings, continue_branch
    from airship_cli.continuation import examples as ex
    from airship_cli.examples import models

    settings = ContinuationSettings(initial_step=0.012, max_step=0.012, max_points=500)
    engine, u0, b0 = ex.brusselator_chain(8)
    plain = f"  function: {os.path.abspath(__file__)}:brusselator_chain_plain\n"
    bound = _zero_overhead_bound(engine, models.brusselator_chain, {"B": b0, "Dx": 0.008, "Dy": 0.016}, "B", u0, b0)
    problems = {"generic": _scenario_problem("brusselator.yaml"),
                "generic, plain f": _scenario_problem("brusselator.yaml", function=plain),
                "zero-overhead bound": bound, "example": engine}
    best = _best_interleaved({name: (lambda p=p: continue_branch(p, u0, b0, settings))
                              for name, p in problems.items()}, 5)
    assert len({b.n_points for _, b in best.values()}) == 1, "the Brusselator paths gave different branches"
    return {name: (seconds, branch.n_points) for name, (seconds, branch) in best.items()}


def _print_lorenz(times: dict[str, tuple[float, int]]) -> None:
    n = times["example"][1]
    example = times["example"][0]
    print(f"Lorenz branch, {n} points: generic scenario (user f, FD Jacobian in one batched call) vs the engine's "
          "example with its analytic Jacobian (x example: its speed over the example's)")
    labels = {"generic": "generic, FD Jacobian", "generic, np.stack f": "generic, FD, np.stack f",
              "with model.jacobian": "same f + model.jacobian", "zero-overhead bound": "bound: user f calls only",
              "example": "engine example, analytic J"}
    for key, label in labels.items():
        seconds = times[key][0]
        target = f"   (target >= {GENERIC_TARGET})" if key == "generic" else ""
        print(f"  {label:28s} {n / seconds:7.0f} pts/s   {example / seconds:.2f} x example{target}")


def main() -> None:
    if os.environ.get("OPENBLAS_NUM_THREADS") != "1":
        env = dict(os.environ, **{v: "1" for v in _THREAD_VARS})
        subprocess.run([sys.executable, os.path.abspath(__file__)], env=env, check=True)
        return
    rows = level_turn()
    _, whole0, engine0, points, engine_points = rows[0]
    print(f"level_turn: {points} trims with eigenvalues by run_continuation (start search and derived data "
          f"included), {engine_points} by the engine's two branches")
    print(f"  {'path':26s} {'run s CPU':>10s} {'trims/s':>8s} {'engine s':>9s} {'trims/s':>8s}   compiled is")
    for label, whole, engine, _, _ in rows:
        print(f"  {label:26s} {whole:10.4f} {points / whole:8.0f} {engine:9.4f} {engine_points / engine:8.0f}"
              f"   {whole / whole0:4.1f}x (run) {engine / engine0:4.1f}x (engine)")
    print(f"  target >= {TRIMS_TARGET:.0f} trims/s")
    parts = run_parts()
    print("  the run's parts (ms CPU, compiled path, each its best): "
          + ", ".join(f"{k} {v * 1e3:.2f}" for k, v in parts.items()))
    _print_lorenz(lorenz())
    costs = lorenz_call_costs()
    print("  per call (us): " + ", ".join(f"{k} {v:.1f}" for k, v in costs.items()))
    times = brusselator()
    n, example = times["example"][1], times["example"][0]
    print(f"Brusselator chain N = 8, {n} points: generic scenario (FD Jacobian, 34 columns in one call) vs analytic")
    for key, label in (("generic", "generic, FD Jacobian"), ("generic, plain f", "generic, FD, plain f (before)"),
                       ("zero-overhead bound", "bound: user f calls only"), ("example", "engine example, analytic J")):
        seconds = times[key][0]
        print(f"  {label:29s} {n / seconds:7.0f} pts/s   {example / seconds:.2f} x example")


if __name__ == "__main__":
    for _var in _THREAD_VARS:
        os.environ.setdefault(_var, "1")
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    main()
