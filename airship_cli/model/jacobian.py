"""Jacobians ∂ẋ/∂[x, controls] of the 8-state model, each as one batched evaluation of f."""

from __future__ import annotations

import numpy as np

from airship_cli.model import equations as eq
from airship_cli.model.dynamics import model_inputs, state_derivative, state_derivative_reference
from airship_cli.model.names import N_CONTROLS, N_INPUTS, N_STATES

COMPLEX_STEP = eq.COMPLEX_STEP


def state_jacobian(x, controls, density, vehicle, *, with_density=False):
    """(8, 13, ...) = (N_STATES, N_STATES + N_CONTROLS, ...) complex-step Jacobian [∂f/∂x | ∂f/∂u], exact
    to rounding, compiled (complex step inside the kernel); ``with_density`` adds ∂f/∂ρ as a last column.

    x (8, ...), controls (5, ...): the trailing axes (a batch of points) are kept after the columns.
    """
    X, shape = model_inputs(x, controls, density)
    if X.dtype != np.dtype(float):
        raise TypeError("state_jacobian needs real states, controls and density")
    out = np.empty((N_STATES, N_INPUTS, X.shape[1]))
    eq.jacobian_columns(eq.pack(vehicle.params), X, out)
    n = N_INPUTS if with_density else N_STATES + N_CONTROLS
    return out[:, :n].reshape((N_STATES, n) + shape)


def state_jacobian_reference(x, controls, density, vehicle):
    """(8, 13, ...) complex-step Jacobian by one call of the plain numpy model on 13 points."""
    z = _perturbed(x, controls, 1j * COMPLEX_STEP, complex)
    f = state_derivative_reference(z[:N_STATES], z[N_STATES:], _expand(density), vehicle)
    return np.imag(f) / COMPLEX_STEP


def fd_jacobian(x, controls, density, vehicle, rel_step=1e-6):
    """(8, 13, ...) central-difference Jacobian from one call of f on 26 points (steps relative to |x|)."""
    base = np.concatenate([np.asarray(x, float), np.asarray(controls, float)])
    h = rel_step * np.maximum(np.abs(base), 1.0)
    plus = _perturbed(x, controls, h, float)
    minus = _perturbed(x, controls, -h, float)
    z = np.concatenate([plus, minus], axis=1)
    f = state_derivative(z[:N_STATES], z[N_STATES:], _expand(density), vehicle)
    n = N_STATES + N_CONTROLS
    return (f[:, :n] - f[:, n:]) / (2.0 * h[None, ...])


def _expand(density):
    d = np.asarray(density)
    return d[None, ...] if d.ndim else d


def _perturbed(x, controls, step, dtype):
    base = np.concatenate([np.asarray(x), np.asarray(controls)]).astype(dtype)   # (13, ...)
    n = base.shape[0]
    z = np.repeat(base[:, None, ...], n, axis=1)                                   # (13, 13, ...)
    eye = np.eye(n).reshape((n, n) + (1,) * (base.ndim - 1))
    return z + eye * (step if np.ndim(step) == 0 else step[None, ...])
