"""A synthetic TrimBranch with known arrays, for I/O and analysis tests."""

from __future__ import annotations

import numpy as np

from airship_cli.maneuver.result import ContinuationResult, SpecialPointRecord, TrimBranch


def synthetic_branch(n_points: int = 11, name: str = "main") -> TrimBranch:
    lam = np.linspace(0.0, 1.0, n_points)
    states = np.column_stack([10 + lam, 0.01 * lam, -0.4 + 0 * lam])
    controls = np.column_stack([0.2 + 0.8 * lam, -0.1 * lam])
    outputs = np.column_stack([np.zeros_like(lam), 1e-2 * (1 + lam), 1.0 / (1e-2 * (1 + lam))])
    eig = np.column_stack([-1 + 2 * lam + 0.5j, -1 + 2 * lam - 0.5j, -3 + 0 * lam]).astype(complex)
    n_unstable = (eig.real > 0).sum(axis=1)
    sp = SpecialPointRecord(kind="H", name="H", index=4, parameter=0.5, states=states[5], controls=controls[5],
                            outputs=outputs[5], data={"frequency": 0.5, "period": 2 * np.pi / 0.5, "lyapunov": -0.1},
                            precision=1e-12, converged=True, n_unstable_before=0, n_unstable_after=2)
    sat = SpecialPointRecord(kind="SAT", name="throttle_max", index=8, parameter=0.9, states=states[9],
                             controls=controls[9], outputs=outputs[9], converged=True, n_unstable_before=2,
                             n_unstable_after=2)
    return TrimBranch(
        name=name, parameter_name="elevator", parameter_unit="rad", parameter=lam,
        state_names=("V", "alpha", "beta"), state_units=("m/s", "rad", "rad"), states=states,
        control_names=("throttle", "elevator"), control_units=("1", "rad"), controls=controls,
        output_names=("gamma", "turn_rate", "turn_radius"), output_units=("rad", "rad/s", "m"), outputs=outputs,
        eigenvalues=eig, n_unstable=n_unstable, stable=n_unstable == 0, feasible=controls[:, 0] <= 0.96,
        special_points=(sp, sat), free=("throttle",), stop_reason="PARAMETER_BOUND", message="reached 1",
        n_function_evals=123, n_newton_iterations=45, elapsed_s=0.5,
    )


def synthetic_result() -> ContinuationResult:
    return ContinuationResult(scenario_name="synthetic", scenario_text="name: synthetic\n",
                              vehicle_text="vehicle: none\n", tool_version="0.0", created_utc="2026-01-01T00:00:00",
                              branches={"main": synthetic_branch()}, warnings=("careful",), elapsed_s=1.0)
