"""Cost of the model: one f (single point, batch of 14) and the 8x13 Jacobian, compiled (numba) against
the numpy execution of the same equations (the reference path), measured in the same run."""

from __future__ import annotations

import timeit

import numpy as np

from airship_cli.model import load_vehicle, state_derivative, state_jacobian
from airship_cli.model.dynamics import state_derivative_reference
from airship_cli.model.jacobian import state_jacobian_reference


def _best_us(fn, number):
    return min(timeit.repeat(fn, number=number, repeat=5)) / number * 1e6


def main() -> None:
    v = load_vehicle("stratospheric_gertler")
    rng = np.random.default_rng(0)
    x = np.array([14.6671, -0.0084, 0.0, 0.0, 0.0, 0.0, 0.0, -0.0084])
    u = np.array([0.19, 0.023, 0.0, 0.0, 0.0])
    xb = x[:, None] + 1e-3 * rng.normal(size=(8, 14))
    ub = u[:, None] + 1e-3 * rng.normal(size=(5, 14))
    state_jacobian(x, u, 0.075, v)                      # load the compiled kernels from the cache
    rows = [
        ("f, one point", lambda: state_derivative(x, u, 0.075, v),
         lambda: state_derivative_reference(x, u, 0.075, v), 2000),
        ("f, batch of 14", lambda: state_derivative(xb, ub, 0.075, v),
         lambda: state_derivative_reference(xb, ub, 0.075, v), 2000),
        ("Jacobian 8x13, complex step", lambda: state_jacobian(x, u, 0.075, v),
         lambda: state_jacobian_reference(x, u, 0.075, v), 1000),
        ("Jacobian 8x13 at 14 points", lambda: state_jacobian(xb, ub, 0.075, v),
         lambda: state_jacobian_reference(xb, ub, 0.075, v), 500),
    ]
    print(f"{'':30s} {'compiled us':>12s} {'numpy us':>10s} {'speed-up':>9s}")
    for name, compiled, numpy_path, number in rows:
        a, b = _best_us(compiled, number), _best_us(numpy_path, number)
        print(f"{name:30s} {a:12.1f} {b:10.1f} {b / a:8.1f}x")
    print("compiled: model.state_derivative / state_jacobian (numba, in-kernel complex step, wrapper included);"
          " numpy: the same equations run as numpy (state_derivative_reference, state_jacobian_reference)")
    trim_rows()


def trim_rows() -> None:
    """The level turn's constrained residual F(u, λ) and its (11, 12) Jacobian: the compiled trim equations
    (one call) against the previous numpy assembly around the compiled model, in the same run."""
    from airship_cli.maneuver import problem as mprob
    from airship_cli.resources import scenarios_dir
    from airship_cli.scenario import load_scenario

    mp = mprob.build_problem(load_scenario(scenarios_dir() / "level_turn.yaml"))
    layout, problem = mp.layout, mp.problem
    old = mprob._numpy_residual(layout)
    old_jacobian = mprob.complex_step_jacobian(old)
    u = np.array([14.6, -0.01, -0.436, 0.0, 0.0, 0.02, 0.0, -0.01, 0.2, 0.1, 0.01])
    lam = 0.3
    rows = [("F(u, lambda), one point", lambda: problem.residual(u, lam), lambda: old(u, lam), 5000),
            ("[F_u | F_lambda] 11x12, complex step", lambda: problem.jacobian(u, lam),
             lambda: old_jacobian(u, lam), 2000)]
    print(f"{'level_turn constrained problem':36s} {'compiled us':>12s} {'numpy asm us':>12s} {'speed-up':>9s}")
    for name, compiled, numpy_path, number in rows:
        a, b = _best_us(compiled, number), _best_us(numpy_path, number)
        print(f"{name:36s} {a:12.1f} {b:12.1f} {b / a:8.1f}x")
    print("compiled: model.equations.trim_point / trim_jacobian (maneuver.problem's residual and Jacobian);"
          " numpy asm: the rows assembled with numpy around the compiled model (maneuver.problem._numpy_residual)")


if __name__ == "__main__":
    main()
