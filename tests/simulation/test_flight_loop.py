"""The flight's step loop with LSODA: the compiled right-hand side is called from LSODA's C loop (no
Python frame per evaluation, counted by LSODA itself) and a step's samples come from LSODA's Nordsieck
array without scipy's dense-output objects; both give scipy's numbers to the bit."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import LSODA, solve_ivp

from airship_cli.resources import scenarios_dir
from airship_cli.scenario import load_scenario
from airship_cli.simulation import controls, stepping
from airship_cli.simulation.rhs import CompiledRhs, compiled_rhs

Y0 = np.array([14.0, 0.05, 0.02, 0.0, 0.0, 0.0, 0.02, 0.05, 0.0, 0.0, 0.0, -3000.0])


class CountingRhs(CompiledRhs):
    """A compiled right-hand side that counts its Python calls."""

    __slots__ = ("calls",)

    def __init__(self, kernel, args):
        super().__init__(kernel, args)
        self.calls = 0

    def __call__(self, t, y):
        self.calls += 1
        return super().__call__(t, y)


@pytest.fixture(scope="module")
def flight_rhs():
    vehicle = load_scenario(scenarios_dir() / "ascend_helical.yaml").system.vehicle
    table = controls.Table("density", np.array([0.3, 0.8, 1.3]), np.array(
        [[0.7, 0.02, 0.0, -0.01, 0.2], [0.5, -0.03, 0.01, 0.0, 0.4], [0.6, 0.0, 0.0, 0.02, 0.1]]))
    return compiled_rhs(vehicle.params, controls.applied_law(table, None).vector, (1.0, -0.5, 0.0))


@pytest.mark.parametrize("method", ["LSODA", "RK45"])
def test_lsoda_calls_the_compiled_kernel_from_c_and_counts_its_evaluations(flight_rhs, method):
    rhs = CountingRhs(flight_rhs.kernel, flight_rhs.args)
    options = dict(method=method, t_eval=np.arange(0.0, 301.0, 1.0), rtol=1e-8, atol=1e-9, max_step=60.0)
    got = stepping.solve(rhs, (0.0, 300.0), Y0, **options)
    ref = solve_ivp(flight_rhs, (0.0, 300.0), Y0, **options)
    assert np.array_equal(got.t, ref.t) and got.y.tobytes() == ref.y.tobytes()
    assert got.nfev == ref.nfev > 100
    assert rhs.calls == (0 if method == "LSODA" else ref.nfev)      # LSODA: no Python frame per evaluation


def test_a_steps_samples_from_the_nordsieck_array_are_scipys_dense_output_to_the_bit(flight_rhs):
    solver = LSODA(flight_rhs, 0.0, Y0, 2000.0, rtol=1e-8, atol=1e-9, max_step=60.0)
    rng = np.random.default_rng(4)
    lowered = 0
    for _ in range(300):
        solver.step()
        if solver.status != "running":
            break
        times = np.sort(rng.uniform(solver.t_old, solver.t, 3))
        times[-1] = solver.t
        expected = solver.dense_output()(times)
        assert stepping._lsoda_samples(solver, times).tobytes() == expected.tobytes()
        iwork = solver._lsoda_solver._integrator.iwork
        lowered += int(iwork[14] < iwork[13])          # the order drops next step: the rescaled column
    assert lowered > 0
