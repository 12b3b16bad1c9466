"""The trim equations, compiled: the 8 state equations and a scenario's constraint rows on packed columns.

The continuation of a constrained maneuver evaluates [ẋ (8), constraint gaps] of a packed column
[u, λ (, μ)] in one numba call, and its Jacobian by complex step inside the kernel. The equations are
those of :mod:`airship_cli.model.equations` (compiled in); this module only places the unknowns and
parameters and adds the constraint rows. Placed by ``maneuver.problem.TrimSpec``.
"""

from __future__ import annotations

import numpy as np

from airship_cli.kernels.loader import kernel
from airship_cli.kernels.marks import jitable
from airship_cli.model import equations, names
from airship_cli.model.equations import (
    COMPLEX_STEP,
    N_INPUTS,
    N_STATES,
    cosine,
    rates,
    sine,
    thrust,
    turn_rate,
    wind_angles,
)

# A trim's unknowns and parameters are the entries of a packed column p (length M). The spec places
# each entry: ``slots[m]`` < 14 is a model input (8 states, 5 controls, density), 14 + i the target of
# constraint row i; ``base`` (14 + rows) holds the inputs and targets that no entry sets. Row i is
# ``rows[0, i]`` (a ROW_* kind) on state ``rows[1, i]`` (ROW_STATE only). The result is
# [ẋ (8), the rows' gaps]; a pointwise, complex-step safe function of p.

ROW_STATE, ROW_GAMMA, ROW_MU, ROW_TURN_RATE, ROW_TURN_RADIUS, ROW_THRUST, ROW_POWER = range(7)


@jitable
def constraint_gap(pv, kind, state, v, target):
    """The gap of one constraint row at the inputs ``v`` [8 states, 5 controls, density]: a state
    minus its target, sin γ − sin γ_t, cos γ sin(μ − μ_t) (as cos γ sin μ cos μ_t − cos γ cos μ sin μ_t),
    ψ̇ − ψ̇_t, V cos γ − R_t ψ̇ (a turn radius R_t), T − T_t, T·V − P_t."""
    if kind == ROW_STATE:
        return v[state] - target
    if kind == ROW_THRUST:
        return thrust(pv, v[8], v[0]) - target
    if kind == ROW_POWER:
        return thrust(pv, v[8], v[0]) * v[0] - target
    if kind == ROW_TURN_RATE:
        return turn_rate(v[4], v[5], v[6], v[7]) - target
    sin_gamma, cg_smu, cg_cmu = wind_angles(v[1], v[2], v[6], v[7])
    if kind == ROW_GAMMA:
        return sin_gamma - (sine(target.real) if target.imag == 0.0 else sine(target))
    if kind == ROW_MU:
        if target.imag == 0.0:   # a real target (as the numpy gaps take it): real cos and sin
            return cg_smu * cosine(target.real) - cg_cmu * sine(target.real)
        return cg_smu * cosine(target) - cg_cmu * sine(target)
    return v[0] * np.sqrt(cg_smu * cg_smu + cg_cmu * cg_cmu) - target * turn_rate(v[4], v[5], v[6], v[7])


@jitable
def _trim_column(pv, base, slots, rows, P, j, v, out):
    for i in range(base.size):
        v[i] = base[i]
    for m in range(slots.size):
        v[slots[m]] = P[m, j]
    f = rates(pv, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11], v[12], v[13])
    for i in range(N_STATES):
        out[i, j] = f[i]
    for i in range(rows.shape[1]):
        out[N_STATES + i, j] = constraint_gap(pv, rows[0, i], rows[1, i], v, v[N_INPUTS + i])


@kernel(keyed_on=(equations, names))   # the equations are compiled in: key on them too
def trim_columns(pv, base, slots, rows, P, out):
    """out[:, j] = [ẋ, gaps] (8 + rows) of the packed column P[:, j] (P (M, K), float or complex)."""
    v = np.empty(base.size, dtype=P.dtype)
    for j in range(P.shape[1]):
        _trim_column(pv, base, slots, rows, P, j, v, out)


@jitable
def _packed(u, lam, mu, size, dtype):
    """The packed column [u, λ (, μ)] (size, 1) of one point."""
    P = np.empty((size, 1), dtype=dtype)
    for m in range(u.size):
        P[m, 0] = u[m]
    P[u.size, 0] = lam
    if size > u.size + 1:
        P[u.size + 1, 0] = mu
    return P


@kernel(keyed_on=(equations, names))   # the equations are compiled in: key on them too
def trim_point(pv, base, slots, rows, u, lam, mu):
    """[ẋ, gaps] of one real point: unknowns u (M − 1 or M − 2), parameter λ (and μ where the slots have
    a second parameter)."""
    out = np.empty((N_STATES + rows.shape[1], 1))
    v = np.empty(base.size)
    _trim_column(pv, base, slots, rows, _packed(u, lam, mu, slots.size, np.float64), 0, v, out)
    return out[:, 0]


@kernel(keyed_on=(equations, names))   # the equations are compiled in: key on them too
def trim_jacobian(pv, base, slots, rows, u, lam, mu, n_dirs):
    """∂[ẋ, gaps]/∂p[:n_dirs] ((8 + rows, n_dirs)) of the packed column p = [u, λ (, μ)] of one real point:
    complex step, exact to rounding (one complex evaluation per direction)."""
    out = np.empty((N_STATES + rows.shape[1], n_dirs))
    f = np.empty((N_STATES + rows.shape[1], 1), dtype=np.complex128)
    Z = _packed(u, lam, mu, slots.size, np.complex128)
    v = np.empty(base.size, dtype=np.complex128)
    for k in range(n_dirs):
        x = Z[k, 0]
        Z[k, 0] = x + 1j * COMPLEX_STEP
        _trim_column(pv, base, slots, rows, Z, 0, v, f)
        for i in range(f.shape[0]):
            out[i, k] = f[i, 0].imag / COMPLEX_STEP
        Z[k, 0] = x
    return out

