"""A packed control law (``controls.law_vector``) at many samples at once, in numpy: the flight's output
columns take the applied and the raw controls at every sample from one call instead of one compiled call
per sample.

The arithmetic is that of ``controls.law_controls``, operation for operation (the row below the axis
value ``r + s·dx``, the end rows held exactly outside the table, then ``min(max(c, lower), upper)``, NaN
controls at a NaN axis value), so the values are the same to the bit
(``tests/simulation/test_sample_columns.py``).
"""

from __future__ import annotations

import numpy as np

from airship_cli.model.names import N_CONTROLS
from airship_cli.simulation.controls import ALTITUDE, CONSTANT, DENSITY, HEADER, TIME


def law_samples(law: np.ndarray, t: np.ndarray, h: np.ndarray, rho: np.ndarray) -> np.ndarray:
    """The controls (n, N_CONTROLS) of the packed ``law`` at the samples (t, h, ρ), each (n,)."""
    kind, m = law[0], int(law[3])
    n = np.size(t)
    axis = law[HEADER:HEADER + m]
    rows = law[HEADER + m:HEADER + m + m * N_CONTROLS].reshape(m, N_CONTROLS)
    if kind == CONSTANT:                       # its one row, stored clipped
        return np.repeat(rows[:1], n, axis=0)
    x = {DENSITY: rho, ALTITUDE: h, TIME: np.asarray(t, float) - law[1]}[kind]
    x = np.asarray(x, float).reshape(n)
    slopes = law[HEADER + m + m * N_CONTROLS:HEADER + m + (2 * m - 1) * N_CONTROLS].reshape(m - 1, N_CONTROLS)
    i = np.clip(np.searchsorted(axis, x, side="right") - 1, 0, m - 2)
    inside = rows[i] + slopes[i] * (x - axis[i])[:, None]
    below, above = x <= axis[0], x >= axis[m - 1]
    out = np.where(below[:, None], rows[0], np.where(above[:, None], rows[m - 1], inside))
    if law[2] != 0.0:
        lower, upper = law[4:4 + N_CONTROLS], law[4 + N_CONTROLS:4 + 2 * N_CONTROLS]
        out = np.where(lower > out, lower, out)        # the comparisons of law_controls (signed zeros, NaN)
        out = np.where(upper < out, upper, out)
    out[np.isnan(x)] = np.nan
    return out
