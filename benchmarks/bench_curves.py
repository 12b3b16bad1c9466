"""Two-parameter curves against one-parameter branches: the cost of a curve point as a ratio to
the cost of a branch point of the same problem, both at the same fixed step and number of points,
run alternately so that both see the same load (issue 15 asks for at most 3×). Times are process
CPU time (the best of REPEATS), so that other work on the machine inflates them less; the last
lines give the largest ratio per curve kind (H: Hopf, LP: fold, SAT: saturation).

- straight_level_density, level_turn_beta (scenarios/envelopes/): the constrained airship problem
  (8 states + 3 freed controls): the branch in the elevator against the scenario's Hopf curve (in
  density, in β) and a saturation curve;
- generic scenarios (scenarios/examples/, the model a Python function without a Jacobian: finite
  differences): the Brusselator cell's branch in B against its Hopf curve B = 1 + A², the cusp
  normal form's branch against its fold curve;
- bratu: u'' + λeᵘ + μ = 0 on 24 grid points (analytic Jacobian): the branch in λ against the fold
  curve in (λ, μ).
"""

from __future__ import annotations

import math
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from airship_cli import api
from airship_cli.continuation import BRANCH_POINT, FOLD, ContinuationSettings, continue_branch
from airship_cli.continuation import examples as ex
from airship_cli.continuation.codim2 import TwoParameterProblem, continue_fold_curve
from airship_cli.maneuver.curves import find_point, follow_curve, second_parameter
from airship_cli.maneuver.problem import build_problem
from airship_cli.maneuver.run import start_point

ROOT = Path(__file__).resolve().parent.parent
REPEATS = 9
POINTS = 60


def _fixed(h: float, **kw) -> ContinuationSettings:
    return ContinuationSettings(initial_step=h, min_step=h * 1e-3, max_step=h, max_points=POINTS, **kw)


def _alternating(runs) -> list[tuple[float, int]]:
    """(best seconds, points) of each run, the runs taken in turn REPEATS times after a warm-up."""
    for run in runs:
        run()
    best, points = [math.inf] * len(runs), [0] * len(runs)
    for _ in range(REPEATS):
        for i, run in enumerate(runs):
            t0 = time.process_time()
            points[i] = run()
            best[i] = min(best[i], time.process_time() - t0)
    return list(zip(best, points, strict=True))


def _scenario_rows(path: str, curves: tuple[str, ...], h: float = 0.01) -> list[tuple[str, str, float, int]]:
    """The scenario's branch and the named curves of its ``curves:`` (fixed steps, POINTS points)."""
    scenario = api.load_scenario(ROOT / "scenarios" / path)
    stem = scenario.name
    result = api.run_continuation(scenario)
    mp = build_problem(scenario)
    u0, lam0 = start_point(mp)
    swept = scenario.parameter
    branch_settings = _fixed(h, parameter_min=swept.minimum, parameter_max=swept.maximum, events=mp.events)
    runs, names = [lambda: len(continue_branch(mp.problem, u0, lam0, branch_settings))], [(f"{stem} branch", "")]
    for request in (r for r in scenario.curves if r.name in curves):
        point = find_point(result, request.source)
        to_si = second_parameter(mp, request.parameter).to_si
        lo, hi = sorted(v * to_si for v in request.range)
        settings = _fixed(h, parameter_min=lo, parameter_max=hi, direction=-1 if request.direction == "down" else 1)

        def curve(point=point, request=request, settings=settings):
            return len(follow_curve(result, point, request.parameter, request.range, scenario=scenario,
                                    settings=settings))

        runs.append(curve)
        names.append((f"{stem} {request.name}", point.kind))
    return [(*name, *row) for name, row in zip(names, _alternating(runs), strict=True)]


def _bratu_rows() -> list[tuple[str, str, float, int]]:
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

    rows = _alternating([branch, curve])
    return [("bratu branch", "", *rows[0]), ("bratu LP curve", "LP", *rows[1])]


def main() -> None:
    print(f"{'run':40s} {'kind':>4s} {'points':>6s} {'s':>8s} {'ms/point':>9s} {'ratio':>6s}")
    worst: dict[str, tuple[float, str]] = {}
    for rows in (_scenario_rows("envelopes/straight_level_density.yaml", ("hopf_density", "vmax_density")),
                 _scenario_rows("envelopes/level_turn_beta.yaml", ("hopf_beta", "throttle_max_beta")),
                 _scenario_rows("examples/brusselator_cell.yaml", ("hopf",), h=0.02),
                 _scenario_rows("examples/cusp.yaml", ("fold_ab",), h=0.02), _bratu_rows()):
        base = rows[0][2] / rows[0][3]
        for name, kind, seconds, points in rows:
            per = seconds / points
            print(f"{name:40s} {kind:>4s} {points:6d} {seconds:8.3f} {1e3 * per:9.2f} {per / base:6.2f}")
            if kind and per / base > worst.get(kind, (0.0, ""))[0]:
                worst[kind] = (per / base, name)
    for kind, (ratio, name) in worst.items():
        print(f"curve point / branch point, {kind:>3s} curves: at most {ratio:5.2f}x ({name}; target 3x)")


if __name__ == "__main__":
    main()
