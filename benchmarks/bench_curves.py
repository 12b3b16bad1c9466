"""Two-parameter curves against one-parameter branches: the cost of a curve point as a ratio to
the cost of a branch point of the same problem, both at the same fixed step and number of points
(issue 15 asks for at most 3×).

- straight_level: the constrained airship problem (8 states + 3 freed controls): the branch in the
  elevator against the Hopf curve in (elevator, density) and the V_max saturation curve;
- bratu: u'' + λeᵘ + μ = 0 on 24 grid points: the branch in λ against the fold curve in (λ, μ).
"""

from __future__ import annotations

import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
REPEATS = 3
POINTS = 60


def _best(run) -> tuple[float, int]:
    run()  # warm up
    best, points = float("inf"), 0
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        points = run()
        best = min(best, time.perf_counter() - t0)
    return best, points


def _fixed(h: float, **kw):
    from airship_cli.continuation import ContinuationSettings

    return ContinuationSettings(initial_step=h, min_step=h * 1e-3, max_step=h, max_points=POINTS, **kw)


def _airship_rows() -> list[tuple[str, float, int]]:
    from airship_cli import api
    from airship_cli.continuation import continue_branch
    from airship_cli.maneuver.curves import follow_curve
    from airship_cli.maneuver.problem import build_problem
    from airship_cli.maneuver.run import start_point

    scenario = api.load_scenario(ROOT / "scenarios" / "straight_level.yaml")
    result = api.run_continuation(scenario)
    points = result.branches["main"].special_points
    hopf = next(p for p in points if p.kind == "H")
    vmax = next(p for p in points if p.name == "V_max")
    mp = build_problem(scenario)
    u0, lam0 = start_point(mp)
    branch_settings = _fixed(0.01, parameter_min=-1.0, parameter_max=1.0, events=mp.events)
    curve_settings = _fixed(0.01, parameter_min=0.01, parameter_max=1.0)

    def branch():
        return len(continue_branch(mp.problem, u0, lam0, branch_settings))

    def curve(point):
        return lambda: len(follow_curve(result, point, "density_kgpm3", (0.01, 1.0), scenario=scenario,
                                        settings=curve_settings))

    return [("straight_level branch", *_best(branch)), ("straight_level H curve", *_best(curve(hopf))),
            ("straight_level SAT curve", *_best(curve(vmax)))]


def _bratu_rows() -> list[tuple[str, float, int]]:
    from airship_cli.continuation import BRANCH_POINT, FOLD, continue_branch
    from airship_cli.continuation import examples as ex
    from airship_cli.continuation.codim2 import TwoParameterProblem, continue_fold_curve

    problem, u0, lam0 = ex.bratu(24)
    n = problem.n_unknowns

    def residual(u, lam, mu):
        return problem.residual(u, lam) + mu

    def jacobian(u, lam, mu):
        return np.column_stack([problem.jacobian(u, lam), np.ones(n)])

    two = TwoParameterProblem(residual=residual, n_unknowns=n, jacobian=jacobian, batched=True,
                              parameter_names=("lambda", "mu"))
    branch_run = continue_branch(problem, u0, lam0, replace(_fixed(0.05), max_points=400))
    fold = next(p for p in branch_run.special_points if p.kind == "LP")

    def branch():
        return len(continue_branch(problem, u0, lam0, _fixed(0.05, detectors=(FOLD, BRANCH_POINT))))

    def curve():
        return len(continue_fold_curve(two, fold.unknowns, fold.parameter, 0.0, _fixed(0.05, parameter_max=5.0)))

    return [("bratu branch", *_best(branch)), ("bratu LP curve", *_best(curve))]


def main() -> None:
    print(f"{'run':26s} {'points':>6s} {'s':>8s} {'ms/point':>9s} {'ratio':>6s}")
    for rows in (_airship_rows(), _bratu_rows()):
        base = rows[0][1] / rows[0][2]
        for name, seconds, points in rows:
            per = seconds / points
            print(f"{name:26s} {points:6d} {seconds:8.3f} {1e3 * per:9.2f} {per / base:6.2f}")


if __name__ == "__main__":
    main()
