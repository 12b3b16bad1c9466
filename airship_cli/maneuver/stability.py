"""Stability with the altitude mode: the 9×9 Jacobian of the 8 states plus the altitude h.

The paper's stability is the 8×8 Jacobian ∂f/∂x at fixed controls and fixed density. In flight the
density follows the altitude (ISA) and ḣ = V sin γ, which adds a 9th state:

    J9 = [[∂f/∂x,  ∂f/∂ρ · dρ/dh],
          [∂ḣ/∂x,  0           ]]

at the same fixed controls (open loop: a constrained trim's controls stay where the trim put them).
∂f/∂x is the complex-step Jacobian of the model, ∂f/∂ρ a central difference (f is affine in ρ, so the
difference is exact to rounding), dρ/dh a central difference of the standard atmosphere over ±0.5 m
(relative error ~1e-9 inside a layer), ∂ḣ/∂x the complex-step derivative of V sin γ. On a climb or a
descent (γ ≠ 0) the trim is not an equilibrium of the 9 states (h changes): J9 is then the frozen-time
linearisation along it. Pure functions: arrays in, arrays out.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from airship_cli.maneuver.result import TrimBranch
from airship_cli.model import equations as eq
from airship_cli.model import state_derivative, wind_angles
from airship_cli.model.atmosphere import (
    MAX_ALTITUDE_M,
    MIN_ALTITUDE_M,
    altitude_from_density,
    density_from_altitude,
)
from airship_cli.model.dynamics import model_inputs

N_STATES = 8
COMPLEX_STEP = 1e-30
ALTITUDE_STEP_M = 0.5
DENSITY_REL_STEP = 1e-4
# |Re λ| at most this times the row's largest |λ| is a neutral mode, not an unstable one: where every force
# scales with ρV² (straight level flight), the trims at neighbouring altitudes form a family and the height
# mode's eigenvalue is zero; rounding gives it ±1e-18 1/s, whose sign means nothing
NEUTRAL_REL = 1e-10


def density_gradient(density: np.ndarray) -> np.ndarray:
    """dρ/dh [kg/m^4] of the standard atmosphere at the altitudes of the given densities."""
    h = altitude_from_density(np.asarray(density, dtype=float))
    return (density_from_altitude(h + ALTITUDE_STEP_M) - density_from_altitude(h - ALTITUDE_STEP_M)) \
        / (2.0 * ALTITUDE_STEP_M)


def _climb_rate_gradient(x: np.ndarray) -> np.ndarray:
    """∂(V sin γ)/∂x, (8, N), by complex step on each of the 8 states."""
    z = np.repeat(np.asarray(x, dtype=complex)[:, None, :], N_STATES, axis=1)    # (8 states, 8 steps, N)
    z[np.arange(N_STATES), np.arange(N_STATES)] += 1j * COMPLEX_STEP
    sin_gamma = wind_angles(z[1], z[2], z[6], z[7])[0]
    return np.imag(z[0] * sin_gamma) / COMPLEX_STEP


def _density_sensitivity(x: np.ndarray, controls: np.ndarray, density: np.ndarray, vehicle) -> np.ndarray:
    """∂f/∂ρ, (8, N), central difference (exact for f affine in ρ)."""
    d = DENSITY_REL_STEP * density
    up = state_derivative(x, controls, density + d, vehicle)
    down = state_derivative(x, controls, density - d, vehicle)
    return (np.real(up) - np.real(down)) / (2.0 * d)


def _state_block(x: np.ndarray, controls: np.ndarray, density: np.ndarray, vehicle) -> np.ndarray:
    """∂f/∂x (8, 8, N) at fixed controls and density: the complex step of the compiled model in the 8 state
    directions only (model.state_jacobian's first 8 columns, the same numbers)."""
    X, _ = model_inputs(x, controls, density)
    out = np.empty((N_STATES, N_STATES, X.shape[1]))
    eq.first_jacobian_columns(eq.pack(vehicle.params), X, N_STATES, out)
    return out


def altitude_jacobians(states: np.ndarray, controls: np.ndarray, density: np.ndarray, vehicle) -> np.ndarray:
    """(N, 9, 9) Jacobians of [x, h] at fixed controls; states (N, 8), controls (N, 5), density (N,)."""
    x = np.asarray(states, dtype=float).T
    u = np.asarray(controls, dtype=float).T
    rho = np.asarray(density, dtype=float).reshape(-1)
    n = rho.size
    out = np.zeros((n, N_STATES + 1, N_STATES + 1))
    out[:, :N_STATES, :N_STATES] = np.moveaxis(_state_block(x, u, rho, vehicle), -1, 0)
    out[:, :N_STATES, N_STATES] = (_density_sensitivity(x, u, rho, vehicle) * density_gradient(rho)).T
    out[:, N_STATES, :N_STATES] = _climb_rate_gradient(x).T
    return out


def altitude_spectra(states: np.ndarray, controls: np.ndarray, density: np.ndarray, vehicle) -> np.ndarray:
    """(N, 9) eigenvalues [1/s] of the Jacobians with the altitude mode, each row sorted by real part."""
    if np.asarray(states).shape[0] == 0:
        return np.zeros((0, N_STATES + 1), dtype=complex)
    eig = np.linalg.eigvals(altitude_jacobians(states, controls, density, vehicle))
    order = np.argsort(-eig.real, axis=1, kind="stable")
    return np.take_along_axis(eig, order, axis=1)


def count_unstable(eigenvalues: np.ndarray) -> np.ndarray:
    """(N,) number of unstable eigenvalues: complex ones with Re λ > 0 (the engine's rule, so a located Hopf
    pair counts as the paper's stability does), real ones with Re λ above :data:`NEUTRAL_REL` times the row's
    largest |λ| (a zero height mode computed as ±1e-18 is neutral, not unstable)."""
    eig = np.asarray(eigenvalues)
    scale = np.max(np.abs(eig), axis=-1, keepdims=True)
    real = eig.imag == 0.0
    unstable = np.where(real, eig.real > NEUTRAL_REL * scale, eig.real > 0.0)
    return np.sum(unstable, axis=-1).astype(int)


def _in_atmosphere(density: np.ndarray) -> np.ndarray:
    lo = float(density_from_altitude(MAX_ALTITUDE_M - 2 * ALTITUDE_STEP_M))
    hi = float(density_from_altitude(MIN_ALTITUDE_M + 2 * ALTITUDE_STEP_M))
    return np.isfinite(density) & (density >= lo) & (density <= hi)


def with_altitude_mode(branch: TrimBranch, vehicle) -> TrimBranch:
    """The branch with its spectra including the altitude mode (NaN and not stable where the trim's
    density lies outside the standard atmosphere); ``stable`` stays the paper's fixed-density one."""
    density = np.asarray(branch.column("density")[0], dtype=float)
    eig = np.full((len(branch), N_STATES + 1), np.nan + 0j)
    ok = _in_atmosphere(density)
    if ok.any():
        eig[ok] = altitude_spectra(branch.states[ok], branch.controls[ok], density[ok], vehicle)
    stable = ok & (count_unstable(np.where(ok[:, None], eig, 0.0)) == 0)
    return replace(branch, eigenvalues_altitude=eig, stable_altitude=stable)
