"""Constraint equations g(x, controls) = 0 for constrained outputs, smooth and complex-step safe.

Angles are constrained through their sines so that no arctan2 enters the residual:
γ = γ_t ⇔ sin γ − sin γ_t = 0 and μ = μ_t ⇔ cos γ·sin(μ − μ_t) = 0 (|γ|, |μ| < 90°); a turn
radius R_t (horizontal, V cos γ / ψ̇) is
V cos γ − R_t·ψ̇ = 0. Outputs without such a form fall back to the model's ``outputs``
(then the problem has no complex-step Jacobian and the engine uses finite differences).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from airship_cli.model.dynamics import thrust_N, wind_angles
from airship_cli.model.outputs import outputs as model_outputs
from airship_cli.model.outputs import turn_rate_radps

Gap = Callable[..., object]  # (x, controls, density, vehicle, target) -> residual


def _gamma(x, c, rho, vehicle, target):
    sin_gamma, _, _ = wind_angles(x[1], x[2], x[6], x[7])
    return sin_gamma - np.sin(target)


def _mu(x, c, rho, vehicle, target):
    _, cg_smu, cg_cmu = wind_angles(x[1], x[2], x[6], x[7])
    return cg_smu * np.cos(target) - cg_cmu * np.sin(target)


def _turn_rate(x, c, rho, vehicle, target):
    return turn_rate_radps(x[4], x[5], x[6], x[7]) - target


def _turn_radius(x, c, rho, vehicle, target):
    """R_t = V cos γ / ψ̇ (the horizontal radius of model.outputs.turn_radius_m) as V cos γ − R_t ψ̇ = 0."""
    _, cg_smu, cg_cmu = wind_angles(x[1], x[2], x[6], x[7])
    cos_gamma = np.sqrt(cg_smu * cg_smu + cg_cmu * cg_cmu)
    return x[0] * cos_gamma - target * turn_rate_radps(x[4], x[5], x[6], x[7])


def _thrust(x, c, rho, vehicle, target):
    return thrust_N(vehicle.params, c[0], x[0]) - target


def _power(x, c, rho, vehicle, target):
    return thrust_N(vehicle.params, c[0], x[0]) * x[0] - target


SMOOTH_GAPS: dict[str, Gap] = {
    "gamma": _gamma, "mu": _mu, "turn_rate": _turn_rate, "turn_radius": _turn_radius,
    "thrust": _thrust, "power": _power,
}


def output_gap(index: int) -> Gap:
    """Fallback for any other output: the model's outputs row ``index`` minus the target (float only)."""
    def gap(x, c, rho, vehicle, target):
        return model_outputs(x, c, rho, vehicle)[index] - target

    return gap
