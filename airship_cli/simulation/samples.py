"""Columns stored at the output samples: applied controls and outputs (γ, μ, ψ̇, h, ρ, ground speed …).

Every column is computed for all samples of a phase at once: the density by the compiled loop of the
atmosphere, the applied and raw controls by :func:`~airship_cli.simulation.law_samples.law_samples`, the
model outputs by ``model.outputs`` and the ground velocity by the model's kinematics (Eqs. 4-6, numpy)
plus the steady wind: the numbers the right-hand side gives at the samples, without one call per sample.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from airship_cli.model import atmosphere
from airship_cli.model.atmosphere import isa_density
from airship_cli.model.equations import kinematics
from airship_cli.model.names import CONTROL_NAMES, N_CONTROLS, N_STATES, OUTPUT_NAMES, OUTPUT_UNITS, Z_E
from airship_cli.model.outputs import outputs
from airship_cli.simulation.controls import saturation_fraction
from airship_cli.simulation.disturbances import gust_samples
from airship_cli.simulation.law_samples import law_samples
from airship_cli.simulation.summary import track_metrics

EXTRA_OUTPUTS = (("ground_speed", "m/s"), ("climb_rate", "m/s"), ("gust_u", "m/s"), ("gust_v", "m/s"),
                 ("gust_w", "m/s"))


@dataclass(frozen=True)
class Columns:
    controls: np.ndarray        # (n, N_CONTROLS) applied
    saturated: np.ndarray       # (N_CONTROLS,) fraction of samples clipped
    density: np.ndarray         # (n,)
    outputs: np.ndarray         # (n, k)
    control_names: tuple[str, ...]
    output_names: tuple[str, ...]
    output_units: tuple[str, ...]


def sample_densities(altitude: np.ndarray) -> np.ndarray:
    """ISA density at each altitude (n,): the compiled loop over the one-point formulas the right-hand
    side evaluates (``atmosphere.isa_point``), without the range check (the flight's domain bounds it)."""
    z = np.ascontiguousarray(altitude, float).reshape(-1)
    out = np.empty((3, z.size))
    atmosphere.compiled()[1](z, out)
    return out[2]


def ground_velocity(states: np.ndarray, wind) -> np.ndarray:
    """(n, 3) earth-axis velocity (north, east, down) of the states (n, 12): Eqs. 4-6 (the model's
    ``kinematics``) plus the steady wind, as the right-hand side's ẋ_E, ẏ_E, ż_E."""
    s = states.T
    _, north, east, down = kinematics(s[0], s[1], s[2], s[4], s[5], s[6], s[7], s[8])
    wn, we, wd = (float(w) for w in wind)
    return np.column_stack([north + wn, east + we, down + wd])


def sampled_columns(run, raw, law, vehicle, disturbances, airspeed0: float) -> Columns:
    """The columns of a phase's samples ``run.t``, ``run.y``; ``raw``, ``law`` the phase's laws (packed
    vectors in ``.vector``) before and after clipping."""
    n = run.t.size
    names = tuple(OUTPUT_NAMES) + tuple(e[0] for e in EXTRA_OUTPUTS)
    units = tuple(OUTPUT_UNITS) + tuple(e[1] for e in EXTRA_OUTPUTS)
    if n == 0:
        return Columns(np.zeros((0, N_CONTROLS)), np.zeros(N_CONTROLS), np.zeros(0), np.zeros((0, len(names))),
                       tuple(CONTROL_NAMES), names, units)
    altitude = -run.y[:, Z_E]
    density = sample_densities(altitude)
    applied = law_samples(law.vector, run.t, altitude, density)
    unclipped = law_samples(raw.vector, run.t, altitude, density)
    model_out = np.asarray(outputs(run.y.T[:N_STATES], applied.T, density, vehicle), float).T
    ground = ground_velocity(run.y, disturbances.wind_mps)
    gusts = gust_samples(disturbances, airspeed0, run.t, run.y)
    extra = np.column_stack([np.hypot(ground[:, 0], ground[:, 1]), -ground[:, 2], gusts])
    return Columns(applied, saturation_fraction(unclipped, applied), density, np.hstack([model_out, extra]),
                   tuple(CONTROL_NAMES), names, units)


def run_metrics(states: np.ndarray, y0: np.ndarray, y_end: np.ndarray, t_end: float) -> dict[str, float]:
    """Whole-flight numbers: duration, final altitude and density, excursions from the start (lateral:
    cross-track; along-track; horizontal, see :func:`~airship_cli.simulation.summary.track_metrics`)."""
    every = np.vstack([y0[None, :], states.reshape(-1, 12), y_end[None, :]])
    horizontal = np.hypot(every[:, 9] - y0[9], every[:, 10] - y0[10])
    return {"duration": float(t_end), "altitude_start": float(-y0[11]), "altitude_end": float(-y_end[11]),
            "density_end": float(isa_density(-y_end[11])), **track_metrics(every, y0),
            "distance_end": float(horizontal[-1]),
            "mean_airspeed": float(np.mean(every[:, 0])) if every.size else math.nan}
