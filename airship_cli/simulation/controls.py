"""Control laws of a phase: ``f(t, h, ρ) -> controls`` (in the order of ``model.names.CONTROL_NAMES``).

A law is data (:class:`Table`): constant controls, or a schedule piecewise linear in its axis (density,
altitude or time since the phase start) with the end values held outside the table, as the paper's
Fig. 12 feeds them; with ``saturate`` every control is clipped to the vehicle's limits (the actuators'
travel). A law is packed into one float vector (:func:`law_vector`) and evaluated by one compiled
function (:func:`law_controls`), inside the compiled right-hand side (``simulation.rhs``) and, as a
:class:`Law` callable, for the samples and the end conditions.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from airship_cli.kernels.loader import kernel
from airship_cli.model import names
from airship_cli.model.names import N_CONTROLS
from airship_cli.simulation.trims import Schedule

# the axis of a law (the first entry of its packed vector)
CONSTANT, DENSITY, ALTITUDE, TIME = 0, 1, 2, 3
AXES = {"constant": CONSTANT, "density": DENSITY, "altitude": ALTITUDE, "time": TIME}
# layout of the packed vector: [axis, t0, clip, m, lower (N_CONTROLS), upper (N_CONTROLS), axis values (m),
# rows (m · N_CONTROLS), slopes ((m − 1) · N_CONTROLS)]
HEADER = 4 + 2 * N_CONTROLS


@dataclass(frozen=True)
class Table:
    """A raw (unclipped) law: ``rows`` (m, N_CONTROLS) at increasing ``axis`` values; one row when
    ``against`` is ``constant``; ``t0`` the phase start (a time table's origin)."""

    against: str
    axis: np.ndarray
    rows: np.ndarray
    t0: float = 0.0


def constant_table(controls) -> Table:
    return Table("constant", np.zeros(1), np.asarray(controls, float).reshape(1, N_CONTROLS))


def schedule_table(schedule: Schedule, t0: float, previous) -> Table:
    """The raw law of a schedule; NaN columns of a time table keep the ``previous`` controls."""
    table = np.array(schedule.controls, float)
    missing = np.isnan(table)
    if missing.any():
        table = np.where(missing, np.asarray(previous, float)[None, :], table)
    return Table(schedule.against, np.asarray(schedule.axis, float), table, float(t0))


def bounds(vehicle, saturate: bool) -> tuple[np.ndarray, np.ndarray] | None:
    """(lower, upper) control limits of the clipping, or None without ``saturate``."""
    if not saturate or vehicle is None:
        return None
    lo, hi = vehicle.limits.control_bounds()
    return np.asarray(lo, float), np.asarray(hi, float)


def _slopes(axis: np.ndarray, rows: np.ndarray) -> np.ndarray:
    return (rows[1:] - rows[:-1]) / (axis[1:] - axis[:-1])[:, None]


def law_vector(table: Table, limits) -> np.ndarray:
    """The law packed for :func:`law_controls` (layout: :data:`HEADER`); ``limits`` (lower, upper) or None
    (the raw law). A constant law is stored clipped (it is evaluated once)."""
    rows = np.asarray(table.rows, float)
    if table.against == "constant":
        rows = law_controls(law_vector(replace(table, against="time"), limits), 0.0, 0.0, 0.0).reshape(1, -1)
        limits = None
    lo, hi = limits if limits is not None else (np.full(N_CONTROLS, -np.inf), np.full(N_CONTROLS, np.inf))
    axis = np.asarray(table.axis, float)
    head = [AXES[table.against], table.t0, 0.0 if limits is None else 1.0, axis.size]
    return np.concatenate([head, lo, hi, axis, rows.ravel(), _slopes(axis, rows).ravel()])


@kernel(keyed_on=(names,))
def law_controls(law, t, h, rho):
    """The controls (N_CONTROLS,) of the packed law at (t, h, ρ): ``r + s·dx`` on the row below the axis
    value (the end rows held outside the table), then ``min(max(c, lower), upper)``; NaN controls at a
    NaN axis value (a non-finite state)."""
    kind, m = law[0], int(law[3])
    out = np.empty(N_CONTROLS)
    rows = HEADER + m
    if kind == DENSITY:
        x = rho
    elif kind == ALTITUDE:
        x = h
    elif kind == TIME:
        x = t - law[1]
    else:
        x = law[HEADER]                   # a constant law: its one row, stored clipped
    if x != x:
        out[:] = np.nan
        return out
    if x <= law[HEADER]:
        base, dx, slope = rows, 0.0, -1
    elif x >= law[HEADER + m - 1]:
        base, dx, slope = rows + (m - 1) * N_CONTROLS, 0.0, -1
    else:
        i = np.searchsorted(law[HEADER:HEADER + m], x, side="right") - 1
        base, dx, slope = rows + i * N_CONTROLS, x - law[HEADER + i], rows + m * N_CONTROLS + i * N_CONTROLS
    for k in range(N_CONTROLS):
        c = law[base + k] if slope < 0 else law[base + k] + law[slope + k] * dx
        if law[2] != 0.0:
            lo, hi = law[4 + k], law[4 + N_CONTROLS + k]
            if lo > c:
                c = lo
            if hi < c:
                c = hi
        out[k] = c
    return out



class Law:
    """A packed law as the callable ``f(t, h, ρ) -> tuple`` of its controls (a constant law's tuple is
    computed once)."""

    __slots__ = ("fixed", "vector")

    def __init__(self, vector: np.ndarray):
        self.vector = vector
        self.fixed = tuple(law_controls(vector, 0.0, 0.0, 0.0).tolist()) if vector[0] == CONSTANT else None

    def __call__(self, t, h, rho) -> tuple:
        if self.fixed is not None:
            return self.fixed
        return tuple(law_controls(self.vector, float(t), float(h), float(rho)).tolist())


def raw_law(table: Table) -> Law:
    """The law before clipping."""
    return Law(law_vector(table, None))


def applied_law(table: Table, limits) -> Law:
    """The applied law: the raw law clipped to ``limits`` = (lower, upper), or unclipped for None."""
    return Law(law_vector(table, limits))


def saturation_fraction(raw: np.ndarray, applied: np.ndarray) -> np.ndarray:
    """Per control, the fraction of samples where the law's value was clipped."""
    if raw.size == 0:
        return np.zeros(raw.shape[1] if raw.ndim == 2 else 0)
    return np.mean(np.abs(raw - applied) > 1e-12, axis=0)

